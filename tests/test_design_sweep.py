"""Design sweeps: the batched metrics against a loop over `ride_metrics` and the modes, the
road's rank-2 factor against its cross-spectrum, the design helpers and the bad requests."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest

import vehicle_model as vm
import vehicle_model.ride_batch as ride_batch
from vehicle_model.suspension import COUPLED_RATES, MODAL_RATE_FIELDS
from vehicle_model.unit_slips import unit_slip_warnings

SKYHOOK = vm.presets["sedan_skyhook"]
ROAD = vm.Road.iso8608("C", 22.0)
RATES = SKYHOOK.suspension.to_modal_rates()


def _loop_metrics(vehicle: vm.Vehicle, rates: vm.ModalRates, road: vm.Road) -> dict[str, float]:
    """Every named metric of one design the slow way: `ride_metrics`, and the eigenvalues of
    the assembled state matrix (scipy), read through the same table."""
    suspension = rates.to_suspension()
    eigenvalues = vm.full_car_system(vehicle, suspension).eigen()[0]
    numbers = vm.design_numbers(vm.ride_metrics(vehicle, suspension, road), eigenvalues)
    return {name: float(value) for name, value in vm.metric_values(numbers).items()}


@pytest.fixture(scope="module")
def mixed_designs() -> pd.DataFrame:
    """Stiffness, damping, a coupling and skyhook rates varied together, over wide ranges."""
    designs = vm.latin_hypercube_designs(
        {
            "heave_stiffness": (30e3, 150e3),
            "pitch_damping": (2e3, 20e3),
            "heave_pitch_stiffness": (-20e3, 20e3),
            "roll_absolute_damping": (0.0, 15e3),
            "heave_absolute_damping": (0.0, 25e3),
        },
        12,
        seed=3,
    )
    designs.index = [f"d{i}" for i in range(len(designs))]  # labels, not positions
    return designs


def test_batched_sweep_equals_a_loop_over_ride_metrics(mixed_designs):
    sweep = vm.design_sweep(SKYHOOK.vehicle, mixed_designs, ROAD, base=RATES)
    frame = sweep.frame
    assert list(frame.index) == list(mixed_designs.index)
    assert frame["stable"].all()
    for label in mixed_designs.index:
        expected = _loop_metrics(SKYHOOK.vehicle, sweep.design(label), ROAD)
        for name, value in expected.items():
            assert frame.at[label, name] == pytest.approx(value, rel=1e-9, abs=1e-15), (label, name)


def test_sweep_of_complete_rows_needs_no_base_and_matches_the_loop():
    names = ("sedan", "sedan_skyhook", "sedan_decoupled_skyhook", "sedan_warp_damped")
    rows = pd.DataFrame([dataclasses.asdict(vm.presets[name].suspension.to_modal_rates()) for name in names])
    sweep = vm.design_sweep(SKYHOOK.vehicle, rows, ROAD)
    for i in range(len(rows)):
        expected = _loop_metrics(SKYHOOK.vehicle, vm.ModalRates(**rows.iloc[i].to_dict()), ROAD)
        for name, value in expected.items():
            assert sweep.frame.at[i, name] == pytest.approx(value, rel=1e-9), name


def test_unstable_designs_are_flagged_as_the_modes_judge_them_and_have_no_ride_numbers():
    designs = pd.DataFrame({"heave_absolute_damping": [-60e3, -30e3, 0.0, 9000.0]})
    frame = vm.design_sweep(SKYHOOK.vehicle, designs, ROAD, base=RATES).frame
    verdicts = [vm.stability(SKYHOOK.vehicle, dataclasses.replace(RATES, heave_absolute_damping=v).to_suspension())
                for v in designs["heave_absolute_damping"]]  # fmt: skip
    np.testing.assert_array_equal(frame["stable"], [v.stable for v in verdicts])
    assert not frame["stable"].all() and frame["stable"].any()
    unstable = ~frame["stable"]
    assert frame.loc[unstable, "weighted_accel_rms"].isna().all()
    # The stability margin is still defined, and negative, where a mode grows.
    np.testing.assert_allclose(frame["stability_margin_per_s"], [-v.max_real_part_per_s for v in verdicts], rtol=1e-9)
    assert (frame.loc[unstable, "stability_margin_per_s"] < 0).all()


def test_chunking_does_not_change_the_numbers(mixed_designs, monkeypatch):
    whole = vm.design_sweep(SKYHOOK.vehicle, mixed_designs, ROAD, base=RATES).frame
    monkeypatch.setattr(ride_batch, "CHUNK_PAIRS", 1)  # one design per chunk
    one_by_one = vm.design_sweep(SKYHOOK.vehicle, mixed_designs, ROAD, base=RATES).frame
    pd.testing.assert_frame_equal(whole, one_by_one, rtol=1e-12)


@pytest.mark.parametrize("coherence", vm.COHERENCE_MODELS)
def test_road_factor_reproduces_the_modal_cross_spectrum(coherence):
    road = vm.Road.iso8608("B", 17.0, coherence=coherence)
    freq = np.geomspace(0.1, 100.0, 97)
    factor = road.modal_input_factor(SKYHOOK.vehicle, freq)
    assert factor.shape == (97, 4, 2)
    csd = road.modal_csd(SKYHOOK.vehicle, freq)
    product = factor @ factor.conj().transpose(0, 2, 1)
    np.testing.assert_allclose(product, csd, rtol=1e-12, atol=1e-12 * np.abs(csd).max())


def test_mode_metrics_agree_with_the_named_modes():
    """The body modes picked as the six slowest eigenvalues are the modes `modes` names body
    heave, pitch and roll by their energy."""
    for name in ("sedan", "sedan_skyhook", "sedan_decoupled_skyhook"):
        car = vm.presets[name]
        frame = vm.modes(car.vehicle, car.suspension).set_index("name")
        body = frame.loc[["body heave", "body pitch", "body roll"], "damping_ratio"]
        values = _loop_metrics(car.vehicle, car.suspension.to_modal_rates(), ROAD)
        assert values["min_body_damping_ratio"] == pytest.approx(min(body.min(), 1.0), rel=1e-9)
        verdict = frame.attrs["stability"]
        assert values["stability_margin_per_s"] == pytest.approx(-verdict.max_real_part_per_s, rel=1e-9)


def test_worst_of_metrics_read_the_worst_tire_and_corner():
    m = vm.ride_metrics(SKYHOOK.vehicle, RATES.to_suspension(), ROAD)
    values = _loop_metrics(SKYHOOK.vehicle, RATES, ROAD)
    assert values["worst_dynamic_load_coefficient"] == max(m.dynamic_load_coefficient)
    assert values["worst_suspension_travel_rms"] == max(m.suspension_travel_rms)
    assert values["weighted_accel_rms"] == m.weighted_accel_rms
    assert values["body_roll_rms"] == m.body_roll_rms


def test_grid_designs_is_every_combination():
    grid = vm.grid_designs({"heave_stiffness": [40e3, 60e3, 80e3], "heave_damping": [1e3, 2e3]})
    assert len(grid) == 6
    assert set(map(tuple, grid.to_numpy())) == {(k, c) for k in (40e3, 60e3, 80e3) for c in (1e3, 2e3)}


def test_latin_hypercube_uses_each_stratum_of_each_rate_once():
    n = 40
    designs = vm.latin_hypercube_designs({"heave_stiffness": (40e3, 80e3), "roll_damping": (0.0, 4e3)}, n, seed=1)
    assert designs.shape == (n, 2)
    for name, (low, high) in {"heave_stiffness": (40e3, 80e3), "roll_damping": (0.0, 4e3)}.items():
        strata = np.floor((designs[name].to_numpy() - low) / (high - low) * n).astype(int)
        assert sorted(strata) == list(range(n))


def test_sweep_repr_is_short_and_names_what_it_holds(mixed_designs):
    text = repr(vm.design_sweep(SKYHOOK.vehicle, mixed_designs.iloc[:3], ROAD, base=RATES))
    assert text.startswith("DesignSweep(3 designs over heave_stiffness")
    assert "3 stable" in text and "[" not in text and len(text) < 300


def test_bad_sweep_requests_are_refused_with_what_is_allowed(mixed_designs):
    vehicle = SKYHOOK.vehicle
    with pytest.raises(ValueError, match=r"heave_rate are not ModalRates fields: allowed heave_stiffness"):
        vm.design_sweep(vehicle, pd.DataFrame({"heave_rate": [1.0]}), ROAD, base=RATES)
    with pytest.raises(ValueError, match=r"lack the column\(s\) pitch_stiffness.*base design"):
        vm.design_sweep(vehicle, pd.DataFrame({"heave_stiffness": [50e3]}), ROAD)
    with pytest.raises(ValueError, match=r"designs row 'bad' is not a valid design: .*heave_stiffness"):
        vm.design_sweep(vehicle, pd.DataFrame({"heave_stiffness": [50e3, -1.0]}, index=["ok", "bad"]), ROAD, base=RATES)
    with pytest.raises(ValueError, match=r"row 1 is not a valid design: .*heave-pitch coupling"):
        vm.design_sweep(vehicle, pd.DataFrame({"heave_pitch_stiffness": [0.0, 1e6]}), ROAD, base=RATES)
    with pytest.raises(ValueError, match=r"12 rows: at most 5 designs per request \(the bound here is 100000\)"):
        vm.design_sweep(vehicle, mixed_designs, ROAD, base=RATES, max_designs=5)
    with pytest.raises(ValueError, match=r"designs column heave_damping must hold numbers in N s/m"):
        vm.design_sweep(vehicle, pd.DataFrame({"heave_damping": ["soft"]}), ROAD, base=RATES)
    with pytest.raises(ValueError, match="no rows"):
        vm.design_sweep(vehicle, mixed_designs.iloc[:0], ROAD, base=RATES)
    with pytest.raises(ValueError, match="pandas or Dask DataFrame"):
        vm.design_sweep(vehicle, {"heave_stiffness": [50e3]}, ROAD, base=RATES)
    with pytest.raises(ValueError, match=r"parameter = 'stiffness' is not a ModalRates field"):
        vm.grid_designs({"stiffness": [1.0]})
    with pytest.raises(ValueError, match=r"high must exceed low"):
        vm.latin_hypercube_designs({"heave_stiffness": (80e3, 40e3)}, 5)
    with pytest.raises(ValueError, match=r"n \(number of designs\) = 0 is out of range"):
        vm.latin_hypercube_designs({"heave_stiffness": (40e3, 80e3)}, 0)


def test_a_car_whose_outputs_depend_on_the_rates_is_refused(monkeypatch):
    """The batch shares the car's output maps; it must not share one that holds a rate."""
    real = ride_batch.full_car_system

    def with_rate_in_outputs(vehicle, suspension):
        system = real(vehicle, suspension)
        return dataclasses.replace(system, output_velocity=system.output_velocity + suspension.absolute_damping[0, 0])

    monkeypatch.setattr(ride_batch, "full_car_system", with_rate_in_outputs)
    ride_batch._terms.cache_clear()
    try:
        with pytest.raises(RuntimeError, match="output_velocity depends on the modal rates"):
            vm.design_sweep(SKYHOOK.vehicle, pd.DataFrame({"heave_damping": [2e3]}), ROAD, base=RATES)
    finally:
        ride_batch._terms.cache_clear()


def _onset_of_overdamping(rates: vm.ModalRates, field: str, low: float, high: float) -> vm.ModalRates:
    """The design where raising `field` from `low` to `high` turns a mode pair real, found by
    bisection to the last bit: there the state matrix has a double eigenvalue with one
    eigenvector (defective), about the worst case for a modal form."""

    def oscillatory_modes(value: float) -> int:
        suspension = dataclasses.replace(rates, **{field: value}).to_suspension()
        return int(np.sum(np.abs(vm.full_car_system(SKYHOOK.vehicle, suspension).eigen()[0].imag) > 0))

    many = oscillatory_modes(low)
    assert oscillatory_modes(high) < many
    for _ in range(100):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if oscillatory_modes(middle) == many else (low, middle)
    return dataclasses.replace(rates, **{field: low})


def _solved_on_the_batch_grid(rates: vm.ModalRates, eigenvalues: np.ndarray) -> dict[str, np.ndarray]:
    """The numbers of one design by `road_response` (a solve at each frequency, all four modal
    inputs, H S_QR H^H), on the grid the batch integrates that design on."""
    grid = vm.ride.design_grids(SKYHOOK.vehicle, ROAD, eigenvalues[None])[0]
    response = vm.road_response(SKYHOOK.vehicle, rates.to_suspension(), ROAD, freq_hz=grid)
    numbers = vm.ride._metrics_from_rms(vm.ride.integrate_rms(response.psd, grid), SKYHOOK.vehicle)
    return {**numbers, "actuator_power_mean": response.actuator_power_mean}


def test_a_defective_state_matrix_is_detected_and_its_design_solved():
    """Where the heave mode of the skyhook sedan turns overdamped (absolute heave damping near
    19.8 kN s/m), V is nearly singular: kappa(V) ~ 5e8, and the modal sum would be off by 2e-8.
    The batch sends such a design to the solve, which agrees with `road_response` on the same
    grid to round-off; 1e-9 is the tolerance of every batch-to-loop test here."""
    design = _onset_of_overdamping(RATES, "heave_absolute_damping", 10e3, 30e3)
    row = ride_batch.rate_row(design)[None]
    system, damping, stiffness = ride_batch.rate_stacks(SKYHOOK.vehicle, row)
    _, vectors = np.linalg.eig(vm.ride_modal.state_matrices(system.mass, damping, stiffness))
    kappa = vm.ride_modal.modal_condition(vectors, np.linalg.inv(vectors))[0]
    assert kappa > 1e3 * vm.ride_modal.MODAL_CONDITION_LIMIT
    batch = ride_batch.rates_ride(SKYHOOK.vehicle, row, ROAD)
    expected = _solved_on_the_batch_grid(design, batch.eigenvalues[0])
    for key, value in expected.items():
        np.testing.assert_allclose(batch.numbers[key][0], value, rtol=1e-9, atol=0.0, err_msg=key)


def test_the_modal_form_agrees_with_a_solve_on_the_same_grid_for_ordinary_designs(mixed_designs):
    """kappa(V) is a few hundred here, so the modal sum is within about eps kappa ~ 1e-13 of a solve."""
    for label in mixed_designs.index[:4]:
        design = dataclasses.replace(RATES, **mixed_designs.loc[label].to_dict())
        batch = ride_batch.rates_ride(SKYHOOK.vehicle, ride_batch.rate_row(design)[None], ROAD)
        expected = _solved_on_the_batch_grid(design, batch.eigenvalues[0])
        for key, value in expected.items():
            np.testing.assert_allclose(batch.numbers[key][0], value, rtol=1e-11, atol=0.0, err_msg=key)


def test_rows_the_sweep_passes_without_modal_rates_are_rows_modal_rates_accepts():
    """The sweep checks its rows vectorised and hands only rows near a limit to `ModalRates`:
    rows drawn across and beyond every range, couplings up to and past their limits."""
    rng = np.random.default_rng(5)
    specs = [vm.rate_values.rate_spec(name) for name in MODAL_RATE_FIELDS]
    rows = np.zeros((3000, len(specs)))
    for k, spec in enumerate(specs):
        if spec.name in COUPLED_RATES:  # drawn against their limits below
            continue
        low = spec.low if spec.low != 0 else -0.01 * spec.high
        rows[:, k] = rng.uniform(low - 0.02 * (spec.high - low), 1.02 * spec.high, rows.shape[0])
        rows[rng.random(rows.shape[0]) < 0.05, k] = spec.low  # at the bound itself
    column = {name: k for k, name in enumerate(MODAL_RATE_FIELDS)}
    for coupling, (a, b) in COUPLED_RATES.items():
        limit = np.sqrt(np.abs(rows[:, column[a]] * rows[:, column[b]]))
        rows[:, column[coupling]] = (
            limit * rng.choice([-1.0, 1.0], rows.shape[0]) * rng.uniform(0.99, 1.0 + 1e-7, rows.shape[0])
        )
    passed = vm.sweep._clearly_valid(rows)
    assert 0 < passed.sum() < len(rows)  # the draw reaches both sides
    with unit_slip_warnings(False):  # unusual values are the point here
        for row in rows[passed]:
            ride_batch.row_design(row)  # raises if the screen let a bad row through
