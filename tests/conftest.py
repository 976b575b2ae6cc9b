"""Shared fixtures: configs composed exactly as `awjpipe-run` composes them."""

import warnings

import pytest

from awjpipe.config.compose import compose_config
from awjpipe.materials.catalog import load_material
from awjpipe.materials.library import MaterialConsistencyWarning


@pytest.fixture
def compose():
    return compose_config


@pytest.fixture
def material():
    def load(name, overrides=None):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", MaterialConsistencyWarning)
            return load_material(name, overrides)
    return load
