"""PeriGuru's packaged Hydra configs (`pkg://periguru.conf`).

Importing this package, as Hydra does to read it, stores the typed nodes the group files and
periguru.yaml's defaults list name (`periguru.config_store`): every way of composing these configs
(the CLI, tests, benchmarks) gets the same schemas.
"""

from periguru.config_store import store_schemas

store_schemas()
