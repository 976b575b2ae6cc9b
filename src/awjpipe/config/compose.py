"""Compose the repository's Hydra config from Python (tests, benchmarks, Snakemake)."""

from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from awjpipe.config.store import register_schemas
from awjpipe.config import CONF_DIR


def compose_config(overrides=()):
    """Resolved config (plain dict) for the given Hydra overrides."""
    register_schemas()
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        cfg = compose("config", list(overrides))
    return OmegaConf.to_container(cfg, resolve=True)
