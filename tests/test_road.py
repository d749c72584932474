"""ISO 8608 road input: class roughness, speed conversion, coherence, the corner and modal CSDs."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.integrate

import vehicle_model as vm

SEDAN = vm.presets["sedan"].vehicle

# ISO 8608:1995 Table 1: geometric mean Gd(n0) [1e-6 m^3] of classes A-H at n0 = 0.1 cycles/m.
ISO8608_MEANS = {"A": 16, "B": 64, "C": 256, "D": 1024, "E": 4096, "F": 16384, "G": 65536, "H": 262144}


@pytest.mark.parametrize(("road_class", "mean"), ISO8608_MEANS.items())
def test_class_roughness_at_reference_frequency(road_class, mean):
    assert float(vm.iso8608_psd(0.1, road_class)) == pytest.approx(mean * 1e-6, rel=1e-12)
    assert vm.ROAD_CLASSES[road_class] == pytest.approx(mean * 1e-6, rel=1e-12)
    assert vm.Road.iso8608(road_class, 20.0).road_class == road_class


def test_psd_falls_as_the_waviness_power():
    n = np.array([0.01, 0.1, 1.0, 2.83])
    np.testing.assert_allclose(vm.iso8608_psd(n, "C"), 256e-6 * (n / 0.1) ** -2, rtol=1e-13)
    np.testing.assert_allclose(vm.iso8608_psd(n, roughness=1e-4, waviness=2.5), 1e-4 * (n / 0.1) ** -2.5, rtol=1e-13)
    assert vm.iso8608_psd(n, "c").shape == n.shape  # lower case is accepted


def test_class_of_a_custom_roughness():
    assert vm.Road(roughness=31e-6, speed=10.0).road_class == "A"
    assert vm.Road(roughness=33e-6, speed=10.0).road_class == "B"
    with pytest.warns(vm.UnitSlipWarning, match="roughness"):  # rougher than any class H road
        assert vm.Road(roughness=5.0, speed=10.0).road_class == "H"


def test_temporal_psd_conserves_the_road_variance():
    road = vm.Road.iso8608("D", 25.0)
    n_lo, n_hi = 0.05, 2.0
    spatial = scipy.integrate.quad(lambda n: float(road.spatial_psd(n)), n_lo, n_hi)[0]
    temporal = scipy.integrate.quad(lambda f: float(road.temporal_psd(f)), 25.0 * n_lo, 25.0 * n_hi)[0]
    assert temporal == pytest.approx(spatial, rel=1e-10)
    f = np.array([0.5, 5.0])
    np.testing.assert_allclose(road.temporal_psd(f), vm.iso8608_psd(f / 25.0, "D") / 25.0)


def test_unknown_class_names_the_parameter_value_and_allowed_classes():
    with pytest.raises(ValueError, match=r"road_class = 'Z'.*A, B, C, D, E, F, G, H"):
        vm.iso8608_psd(0.1, "Z")
    with pytest.raises(ValueError, match="road_class"):
        vm.Road.iso8608("I", 20.0)


@pytest.mark.parametrize("speed", [-5.0, 0.0, float("nan"), float("inf"), 500.0])
def test_bad_speed_names_the_parameter_value_and_range(speed):
    with pytest.raises(ValueError, match=r"speed.*(allowed|finite).*[\[(][0-9.e+-]+, 150\]"):
        vm.Road.iso8608("C", speed)


@pytest.mark.parametrize("n", [0.0, -0.1, float("nan")])
def test_bad_spatial_frequency_is_rejected(n):
    with pytest.raises(ValueError, match=r"spatial_freq.*\(0, inf\)"):
        vm.iso8608_psd([0.1, n], "C")


def test_other_bad_inputs_are_rejected():
    with pytest.raises(ValueError, match="exactly one"):
        vm.iso8608_psd(0.1, "C", roughness=1e-4)
    with pytest.raises(ValueError, match="exactly one"):
        vm.iso8608_psd(0.1)
    with pytest.raises(ValueError, match=r"waviness.*\(1, 4\]"):
        vm.iso8608_psd(0.1, "C", waviness=6.0)
    with pytest.raises(ValueError, match=r"roughness.*\(0, inf\)"):
        vm.iso8608_psd(0.1, roughness=-1e-4)
    with pytest.raises(ValueError, match=r"coherence = 'partial'.*isotropic, full, independent"):
        vm.Road.iso8608("C", 20.0, coherence="partial")
    with pytest.raises(ValueError, match=r"freq_hz.*\(0, inf\)"):
        vm.Road.iso8608("C", 20.0).temporal_psd([1.0, 0.0])


@pytest.mark.parametrize("waviness", [1.5, 2.0, 3.0])
@pytest.mark.parametrize("n", [0.02, 0.2, 1.0])
def test_isotropic_coherence_is_the_isotropic_surface_integral(waviness, n):
    """Cross-spectrum of two lines B apart on a surface with 2-D spectrum |k|^-(w+1), by quadrature."""
    separation = 1.46

    def spectrum(m: float) -> float:
        return (n**2 + m**2) ** (-(waviness + 1) / 2)

    cross = scipy.integrate.quad(spectrum, 0, np.inf, weight="cos", wvar=2 * np.pi * separation)[0]
    auto = scipy.integrate.quad(spectrum, 0, np.inf)[0]
    assert float(vm.isotropic_coherence(n, separation, waviness)) == pytest.approx(cross / auto, rel=1e-6, abs=1e-12)


def test_isotropic_coherence_limits():
    rho = vm.isotropic_coherence(np.array([1e-6, 1e-3, 0.1, 1.0, 100.0]), 1.5)
    assert rho[0] == pytest.approx(1.0, abs=1e-6)
    assert np.all(np.diff(rho) < 0)
    assert rho[-1] == 0.0


def test_corner_csd_is_hermitian_positive_semidefinite_with_the_track_psd_on_its_diagonal():
    road = vm.Road.iso8608("C", 20.0)
    f = np.geomspace(0.1, 100, 60)
    csd = road.corner_csd(SEDAN, f)
    assert csd.shape == (60, 4, 4)
    np.testing.assert_allclose(csd, csd.conj().transpose(0, 2, 1), atol=0)
    for i in range(4):
        np.testing.assert_allclose(csd[:, i, i].real, road.temporal_psd(f), rtol=1e-12)
    eig = np.linalg.eigvalsh(csd)
    assert np.all(eig > -1e-12 * np.max(eig, axis=1, keepdims=True))


def test_modal_csd_is_tf_corner_csd_tf_transposed():
    road = vm.Road.iso8608("B", 30.0)
    f = np.geomspace(0.1, 100, 40)
    tf = vm.modal_transform(SEDAN)
    expected = tf @ road.corner_csd(SEDAN, f) @ tf.T
    np.testing.assert_allclose(road.modal_csd(SEDAN, f), expected, rtol=1e-10, atol=1e-12 * np.max(np.abs(expected)))


def test_full_coherence_removes_road_roll_and_warp():
    road = vm.Road.iso8608("C", 20.0, coherence="full")
    s = road.modal_csd(SEDAN, np.geomspace(0.1, 100, 80))
    scale = np.max(np.abs(s[:, :2, :2]))
    assert np.max(np.abs(s[:, 2:, :])) < 1e-12 * scale
    assert np.max(np.abs(s[:, :, 2:])) < 1e-12 * scale
    # and partial coherence does not
    partial = vm.Road.iso8608("C", 20.0).modal_csd(SEDAN, np.geomspace(0.1, 100, 80))
    assert np.min(partial[:, 2, 2].real) > 0


@pytest.mark.parametrize("coherence", ["isotropic", "independent", "full"])
def test_wheelbase_delay_cancels_road_pitch_at_multiples_of_speed_over_wheelbase(coherence):
    """QR_pitch = (ZL + ZR)(e^{-j 2 pi f w/V} - 1) / 2w: zero where f w / V is a whole number."""
    road = vm.Road.iso8608("C", 20.0, coherence=coherence)
    k = np.arange(1, 6)
    zeros = k * road.speed / SEDAN.wheelbase
    halfway = (k - 0.5) * road.speed / SEDAN.wheelbase
    pitch = road.modal_csd(SEDAN, np.concatenate([zeros, halfway]))[:, 1, 1].real
    assert np.all(pitch[:5] < 1e-12 * pitch[5:])
    # with a = b, QR_heave = (ZL + ZR)(1 + e^{-j 2 pi f w/V}) b / 2w vanishes halfway instead
    even = dataclasses.replace(SEDAN, cg_to_front=1.3, cg_to_rear=1.3)
    heave_roll = road.modal_csd(even, halfway)
    assert np.all(heave_roll[:, 0, 0].real < 1e-12 * road.modal_csd(even, zeros)[:, 0, 0].real)


def test_speed_and_kmh():
    road = vm.Road.iso8608("C", 25.0)
    assert road.speed_kmh == pytest.approx(90.0)
    assert road.with_speed(10.0).speed == 10.0
    assert road.wheelbase_delay(SEDAN) == pytest.approx(SEDAN.wheelbase / 25.0)
