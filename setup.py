"""Only the package list lives here: the top-level conf/ folder ships as the package periguru.conf
(with each config group a subpackage of it, so that setuptools knows where its YAML files go)."""

from setuptools import find_namespace_packages, setup

conf_groups = [f"periguru.conf.{group}" for group in find_namespace_packages(where="conf", exclude=["*__pycache__*"])]
setup(
    packages=find_namespace_packages(include=["periguru", "periguru.*", "hydra_plugins.*"])
    + ["periguru.conf"]
    + conf_groups
)
