"""The calibration's solver for eta (awjpipe.twoscale.stages.solve_eta): it meets the
datum to its tolerance in far fewer evaluations than bisection, also where the datum is
undefined below some eta (no crossing yet), and it refuses a datum never reached."""

import math

import pytest

from awjpipe.analysis.stages import InputError
from awjpipe.twoscale.stages import solve_eta

TARGET = 120e-6   # m, the crossing depth of the paper's text


def power_law(eta):
    return 3.7e2 * eta**0.93, []


def no_crossing_below(eta):
    """A datum that needs eta above 2e-7 before the profiles cross at all."""
    if eta < 2e-7:
        return math.nan, []
    return 60e-6 * (eta / 2e-7) ** 0.8, []


@pytest.mark.parametrize("measure", [power_law, no_crossing_below])
def test_eta_meets_the_datum_in_a_few_evaluations(measure):
    eta, history = solve_eta(measure, TARGET)
    assert measure(eta)[0] == pytest.approx(TARGET, rel=1e-6)
    # the bracket (factors of 10 from 1e-9) takes up to 5 here; bisection then took 21
    assert len(history) <= 14, history


def test_a_datum_never_reached_is_refused():
    with pytest.raises(InputError, match="not reached"):
        solve_eta(lambda eta: (math.nan, []), TARGET)
