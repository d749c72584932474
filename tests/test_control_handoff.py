"""The hand-off to python-control: the same system, its names intact, the signs stated."""

from __future__ import annotations

import sys

import control
import numpy as np
import pytest

import vehicle_model as vm

SEDAN = vm.presets["sedan_skyhook"]


@pytest.fixture(scope="module")
def plant():
    return vm.state_space(SEDAN.vehicle, SEDAN.suspension).to_control(name="sedan")


def test_names_are_carried_over(plant):
    ss = vm.state_space(SEDAN.vehicle, SEDAN.suspension)
    assert plant.state_labels == list(ss.state_names)
    assert plant.input_labels == list(vm.INPUT_NAMES)
    assert plant.output_labels == list(vm.OUTPUT_NAMES)
    assert plant.name == "sedan" and plant.isctime()


def test_python_controls_response_is_the_librarys(plant):
    """python-control evaluates C (sI - A)^-1 B + D; the library solves the second-order
    equations (s^2 M + s C + K) q = F u: two computations, one system."""
    freq = np.geomspace(0.1, 100, 60)
    theirs = control.frequency_response(plant, 2 * np.pi * freq).complex  # (n_out, n_in, n_freq)
    ours = vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, freq).values  # (n_freq, n_out, n_in)
    # Per output, to its largest value: a channel zero by symmetry is round-off in both.
    scale = np.max(np.abs(ours), axis=(0, 2))[None, :, None]
    np.testing.assert_allclose(np.moveaxis(theirs, -1, 0) / scale, ours / scale, rtol=0, atol=1e-11)
    one = plant["body_pitch", "heave"]
    np.testing.assert_allclose(
        control.frequency_response(one, 2 * np.pi * freq).complex.ravel(),
        vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, freq)["body_pitch", "heave"],
        rtol=1e-9,
    )


def test_step_of_road_heave_has_the_stated_signs(plant):
    """z down: a positive road heave lowers all four contact patches by 1 m. At once the tire
    springs stretch by 1 m (tire load -kt); in the end the whole car sits 1 m lower, every
    spring at its static length (body heave +1 m, tire loads 0)."""
    t = np.linspace(0, 20, 4001)
    step = control.step_response(plant[["body_heave", "tire_load_1", "tire_load_3"], "heave"], T=t)
    body, front, rear = step.outputs[0, 0], step.outputs[1, 0], step.outputs[2, 0]
    assert front[0] == pytest.approx(-SEDAN.vehicle.tire_rate_front, rel=1e-12)
    assert rear[0] == pytest.approx(-SEDAN.vehicle.tire_rate_rear, rel=1e-12)
    assert body[0] == 0.0
    assert body[-1] == pytest.approx(1.0, abs=1e-6)
    assert abs(front[-1]) < 1e-3 and abs(rear[-1]) < 1e-3


def test_a_missing_python_control_says_how_to_get_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "control", None)  # import control now raises ImportError
    with pytest.raises(ImportError, match="pip install control"):
        vm.state_space(SEDAN.vehicle, SEDAN.suspension).to_control()


def test_the_system_is_named_after_the_design():
    assert vm.state_space(SEDAN.vehicle, SEDAN.suspension).to_control().name == "sedan_skyhook"
    softer = SEDAN.suspension.to_modal_rates().replace(heave_stiffness=50e3).to_suspension()
    assert vm.state_space(SEDAN.vehicle, softer).to_control().name == "full_car"
    assert vm.state_space(SEDAN.vehicle, softer, name="softer").to_control().name == "softer"
    assert "'sedan_skyhook'" in repr(vm.state_space(SEDAN.vehicle, SEDAN.suspension))


def test_initial_deg_minus_180_draws_python_controls_bode_phase_and_the_default_starts_at_the_principal_value():
    """python-control's bode_plot is the independent reference for its own convention."""
    freq = np.geomspace(0.1, 100, 200)
    fr = vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, freq)
    plant = vm.state_space(SEDAN.vehicle, SEDAN.suspension).to_control()
    with pytest.warns(FutureWarning, match="return value of mag, phase, omega"):  # the data, not a figure
        _, phase_rad, _ = control.bode_plot(plant, 2 * np.pi * freq, plot=False)
    for i, output in enumerate(fr.outputs):
        for j, input in enumerate(fr.inputs):
            if np.max(np.abs(fr[output, input])) < 1e-9:  # zero by symmetry: its phase is round-off
                continue
            theirs = np.degrees(np.asarray(phase_rad)[i, j])
            np.testing.assert_allclose(fr.phase_deg(output, input, initial_deg=-180), theirs, atol=1e-6)
            ours = fr.phase_deg(output, input)
            assert -180 < ours[0] <= 180 and np.max(np.abs(np.diff(ours))) < 180
