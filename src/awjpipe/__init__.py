"""awjpipe: SPH simulation of abrasive-water-jet removal of thermal barrier coatings."""

import os
from importlib.resources import files
from pathlib import Path

__version__ = "0.1.0"

# the Hydra configs travel with the package (src/awjpipe/conf links to the top-level
# conf/ and is package data), so an installed awjpipe finds them without a source tree;
# $AWJPIPE_CONF_DIR names another copy (the Snakefile sets it to its working folder's)
CONF_DIR = Path(os.environ.get("AWJPIPE_CONF_DIR") or str(files("awjpipe") / "conf"))
