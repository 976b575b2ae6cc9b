"""awjpipe: SPH simulation of abrasive-water-jet removal of thermal barrier coatings."""

__version__ = "0.1.0"
