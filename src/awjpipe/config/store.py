"""Structured-config schemas registered with Hydra's ConfigStore (typed errors for a
wrong key or type in the groups that have a fixed shape)."""

from hydra.core.config_store import ConfigStore

from awjpipe.sph.numerics import Numerics


def register_schemas():
    ConfigStore.instance().store(group="sph", name="schema", node=Numerics)
