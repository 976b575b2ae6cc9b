"""Write the run's resolved config (the rule's params) to config.yaml."""
import json

from omegaconf import OmegaConf

from awjpipe.io.atomic import atomic_path

with atomic_path(snakemake.output[0]) as tmp:  # noqa: F821 (injected by Snakemake)
    OmegaConf.save(OmegaConf.create(json.loads(snakemake.params.resolved)), tmp)  # noqa: F821
