"""Configuration: where the Hydra configs are, their schemas, checks and composition."""

from importlib.resources import files
from pathlib import Path

# the Hydra configs travel with the package (src/awjpipe/conf links to the top-level
# conf/ and is package data), so an installed awjpipe finds them without a source tree
CONF_DIR = Path(str(files("awjpipe") / "conf"))
