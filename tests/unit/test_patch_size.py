"""benchmarks/validation/patch_size.py: the seed mean, its standard error and the paired
change from the previous patch, on ratios whose statistics are known."""

import math

import pytest

from benchmarks.validation.patch_size import summary


def rows(width, depth, ratios):
    return [{"angle_deg": 90.0, "boundary": "absorbing", "grain_spacings": 4,
             "patch_width_d": width, "patch_depth_d": depth, "seed": seed, "ratio": r}
            for seed, r in ratios.items()]


def test_the_change_pairs_the_seeds_of_the_previous_patch():
    small = {1: 4.0, 2: 6.0, 3: 8.0}           # mean 6, sample sd 2
    large = {1: 5.0, 2: 6.5, 3: 9.5}           # differences 1, 0.5, 1.5: mean 1, sd 0.5
    out = summary(rows(24, 10, small) + rows(24, 20, large), [(24.0, 10.0), (24.0, 20.0)])
    first, second = out
    assert first["patch"] == "24x10" and first["mean"] == pytest.approx(6.0)
    assert first["sem"] == pytest.approx(2.0 / math.sqrt(3))
    assert math.isnan(first["change"])
    assert second["mean"] == pytest.approx(7.0)
    assert second["change"] == pytest.approx(1.0 / 6.0)
    assert second["change_sem"] == pytest.approx(0.5 / math.sqrt(3) / 6.0)
