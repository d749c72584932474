"""ISO 2631-1 W_k weighting and comfort wording, against the standards' printed values."""

from __future__ import annotations

import numpy as np
import pytest

import vehicle_model as vm

# ISO 8041-1:2017 Annex B, Table B.8: design-goal W_k factor per one-third-octave band number n,
# at the exact band centre 10^(n/10) Hz, printed to 4 significant figures.
ISO8041_WK = {
    -10: 0.03121, -9: 0.04931, -8: 0.07756, -7: 0.1207, -6: 0.1832, -5: 0.2644, -4: 0.3504,
    -3: 0.4188, -2: 0.4588, -1: 0.4767, 0: 0.4825, 1: 0.4846, 2: 0.4935, 3: 0.5308, 4: 0.6335,
    5: 0.8071, 6: 0.9648, 7: 1.039, 8: 1.054, 9: 1.037, 10: 0.9884, 11: 0.8989, 12: 0.7743,
    13: 0.6373, 14: 0.5103, 15: 0.4031, 16: 0.316, 17: 0.2451, 18: 0.1857, 19: 0.1339,
    20: 0.08873, 21: 0.05311, 22: 0.02922, 23: 0.01528, 24: 0.007795, 25: 0.003935, 26: 0.001978,
}  # fmt: skip

# ISO 2631-1:1997 Table 3, W_k x 1000 at the nominal one-third-octave centres 0.5-80 Hz
# (band numbers -3 to 19).
ISO2631_WK = {
    0.5: 418, 0.63: 459, 0.8: 477, 1.0: 482, 1.25: 484, 1.6: 494, 2.0: 531, 2.5: 631, 3.15: 804,
    4.0: 967, 5.0: 1039, 6.3: 1054, 8.0: 1036, 10.0: 988, 12.5: 902, 16.0: 768, 20.0: 636,
    25.0: 513, 31.5: 405, 40.0: 314, 50.0: 246, 63.0: 186, 80.0: 132,
}  # fmt: skip


def _band_centre(nominal_hz: float) -> float:
    """Exact one-third-octave centre 10^(n/10) Hz of a nominal frequency."""
    return 10 ** (round(10 * np.log10(nominal_hz)) / 10)


def _iso8041_tolerance(freq_hz: float) -> tuple[float, float]:
    """ISO 8041-1:2017 Tables 4 and 5 for W_k: (upper, lower) allowed relative deviation."""
    ft1, ft2, ft3, ft4 = 10**-0.6, 10**-0.2, 10**1.8, 10**2.2
    if ft2 <= freq_hz <= ft3:
        return 0.12, 0.11
    if ft1 < freq_hz < ft4:
        return 0.26, 0.21
    return 0.26, 1.0


def test_wk_matches_iso8041_design_goal_to_print_precision():
    bands = np.array(sorted(ISO8041_WK))
    expected = np.array([ISO8041_WK[n] for n in bands])
    got = vm.wk_weighting(10 ** (bands / 10))
    # printed to 4 significant figures: within half a unit in the last printed place
    half_unit = 0.5 * 10.0 ** (np.floor(np.log10(expected)) - 3)
    assert np.all(np.abs(got - expected) <= half_unit * (1 + 1e-9)), np.abs(got - expected) / half_unit


def test_wk_matches_iso2631_table_within_the_standard_tolerance():
    for nominal, per_mille in ISO2631_WK.items():
        centre = _band_centre(nominal)
        got = float(vm.wk_weighting(centre))
        expected = per_mille / 1000
        upper, lower = _iso8041_tolerance(centre)
        assert expected * (1 - lower) <= got <= expected * (1 + upper), (nominal, got, expected)
        # and much closer than the tolerance: the table is the same filter, rounded
        assert got == pytest.approx(expected, rel=0.015), (nominal, got, expected)


def test_wk_shape_limits_and_peak():
    assert float(vm.wk_weighting(0.0)) == 0.0
    assert float(vm.wk_weighting(1e4)) < 1e-4
    f = np.geomspace(0.1, 400, 2000)
    w = vm.wk_weighting(f)
    assert w.shape == f.shape
    assert 5.0 < f[np.argmax(w)] < 7.5  # the peak of W_k, 1.054 near 6.3 Hz
    assert np.max(w) == pytest.approx(1.05, abs=0.01)
    np.testing.assert_allclose(np.abs(vm.wk_response(f)), w)


@pytest.mark.parametrize("bad", [np.nan, -1.0, np.inf, "x"])
def test_wk_rejects_bad_frequencies(bad):
    with pytest.raises(ValueError, match="freq_hz"):
        vm.wk_weighting([1.0, bad])


def test_wk_parameters_are_the_standards():
    p = vm.WK_PARAMETERS
    assert (p["f1"], p["f2"], p["f3"], p["f4"], p["f5"], p["f6"]) == (0.4, 100.0, 12.5, 12.5, 2.37, 3.35)
    assert (p["Q4"], p["Q5"], p["Q6"], p["K"]) == (0.63, 0.91, 0.91, 1.0)
    assert p["Q1"] == p["Q2"] == pytest.approx(2**-0.5)


@pytest.mark.parametrize(
    ("a_w", "wording"),
    [
        (0.0, "not uncomfortable"),
        (0.2, "not uncomfortable"),
        (0.315, "a little uncomfortable"),
        (0.4, "a little uncomfortable"),
        (0.55, "a little uncomfortable to fairly uncomfortable"),
        (0.7, "fairly uncomfortable"),
        (0.9, "fairly uncomfortable to uncomfortable"),
        (1.0, "uncomfortable"),
        (1.4, "uncomfortable to very uncomfortable"),
        (1.8, "very uncomfortable"),
        (2.2, "very uncomfortable to extremely uncomfortable"),
        (3.0, "extremely uncomfortable"),
    ],
)
def test_comfort_reaction_follows_iso2631_annex_c(a_w, wording):
    assert vm.comfort_reaction(a_w) == wording


@pytest.mark.parametrize("bad", [-0.1, float("nan"), None])
def test_comfort_reaction_rejects_bad_values(bad):
    with pytest.raises(ValueError, match="a_w"):
        vm.comfort_reaction(bad)
