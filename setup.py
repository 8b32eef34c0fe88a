"""Only the package list lives here: the top-level conf/ folder ships as the package periguru.conf."""
from setuptools import find_namespace_packages, setup

setup(packages=find_namespace_packages(include=["periguru", "periguru.*", "hydra_plugins.*"])
      + ["periguru.conf"])
