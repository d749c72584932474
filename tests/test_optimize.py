"""The optimiser against brute force, its results against `ride_metrics`, and bad requests.

The quarter car: the symmetric car (a = b, tf = tr, equal corners) with diagonal modal
matrices, the driver at the CG and both wheel paths alike. Its heave is then exactly a quarter
car (masses ms and 4 mu, spring KH, damper CH, tire 4 kT) and the driver feels heave only, so
comfort depends on the heave rates alone; the optimum over them is found by a grid search."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from reference import SYMMETRIC_C, SYMMETRIC_K, SYMMETRIC_NUMBERS

import vehicle_model as vm

QUARTER = vm.Vehicle(**{**SYMMETRIC_NUMBERS, "driver_x": 0.0, "driver_y": 0.0})
QUARTER_START = vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(SYMMETRIC_C)).to_modal_rates()
QUARTER_ROAD = vm.Road.iso8608("C", 22.0, coherence="full")
SKYHOOK = vm.FullCarPreset(
    "skyhook on full dampers",
    "The start these tests' limits were chosen for: the sedan's full passive dampers with skyhook.",
    vm.presets["sedan"].vehicle,
    vm.Suspension.from_modal(
        vm.presets["sedan"].suspension.stiffness,
        vm.presets["sedan"].suspension.damping,
        np.diag([9000.0, 16500.0, 5900.0, 0.0]),
    ),
)
ROAD = vm.Road.iso8608("C", 22.0)


def _grid_best(values: dict[str, np.ndarray], objective: str, limits: dict[str, float]):
    """The best feasible row of a grid of designs (brute force) and the grid's spacing."""
    frame = vm.design_sweep(QUARTER, vm.grid_designs(values), QUARTER_ROAD, base=QUARTER_START).frame
    feasible = frame["stable"].copy()
    for name, limit in limits.items():
        feasible &= frame[name] <= limit
    return frame[feasible].sort_values(objective).iloc[0]


def _refined_grid_best(box: dict[str, tuple[float, float]], objective: str, limits: dict[str, float], n: int):
    """Brute force in two stages: a grid over the box, then a grid ten times finer around its best."""
    coarse = {name: np.linspace(low, high, n) for name, (low, high) in box.items()}
    best = _grid_best(coarse, objective, limits)
    fine = {}
    for name, (low, high) in box.items():
        step = (high - low) / (n - 1)
        fine[name] = np.linspace(max(low, best[name] - step), min(high, best[name] + step), 21)
    return _grid_best(fine, objective, limits), {name: (v[1] - v[0]) for name, v in fine.items()}


def _check_ride(vehicle, design, road, limits):
    """The constraints, checked with `ride_metrics` and `stability` (not the batch)."""
    suspension = design.to_suspension()
    assert vm.stability(vehicle, suspension).stable
    eigenvalues = vm.full_car_system(vehicle, suspension).eigen()[0]
    values = vm.metric_values(vm.design_numbers(vm.ride_metrics(vehicle, suspension, road), eigenvalues))
    for name, limit in limits.items():
        assert vm.DESIGN_METRICS[name].satisfied(values[name], limit), (name, float(values[name]), limit)
    return values


def test_one_rate_with_a_binding_limit_finds_the_grid_optimum():
    box = {"heave_damping": (0.0, 30e3)}
    limits = {"worst_dynamic_load_coefficient": 0.24}
    result = vm.optimize(QUARTER, QUARTER_START, ["heave_damping"], QUARTER_ROAD, "weighted_accel_rms", limits)
    best, step = _refined_grid_best(box, "weighted_accel_rms", limits, 121)
    assert result.converged and result.active_constraints == ("worst_dynamic_load_coefficient",)
    assert abs(result.optimum.heave_damping - best["heave_damping"]) <= step["heave_damping"]
    assert result.optimum_metrics["weighted_accel_rms"] <= best["weighted_accel_rms"] * (1 + 1e-6)
    _check_ride(QUARTER, result.optimum, QUARTER_ROAD, limits)


def test_one_rate_unconstrained_finds_the_interior_minimum():
    best, _ = _refined_grid_best({"heave_damping": (0.0, 30e3)}, "weighted_accel_rms", {}, 121)
    result = vm.optimize(QUARTER, QUARTER_START, ["heave_damping"], QUARTER_ROAD, "weighted_accel_rms")
    assert 0 < best["heave_damping"] < 30e3 and result.rates_at_bounds == ()
    assert result.optimum_metrics["weighted_accel_rms"] <= best["weighted_accel_rms"] * (1 + 1e-9)
    # A flat minimum: the objective pins it better than the position does.
    assert result.optimum.heave_damping == pytest.approx(best["heave_damping"], rel=0.01)


def test_two_rates_with_two_limits_find_the_grid_optimum():
    box = {"heave_stiffness": (20e3, 300e3), "heave_damping": (0.0, 30e3)}
    limits = {"worst_suspension_travel_rms": 0.015, "worst_dynamic_load_coefficient": 0.25}
    result = vm.optimize(QUARTER, QUARTER_START, list(box), QUARTER_ROAD, "weighted_accel_rms", limits, box)
    best, _ = _refined_grid_best(box, "weighted_accel_rms", limits, 21)
    found, grid = result.optimum_metrics["weighted_accel_rms"], best["weighted_accel_rms"]
    # No worse than the finest grid's best feasible design, and not better than it by more
    # than that grid's resolution could hide (a better one would have to break a limit).
    assert grid * (1 - 2e-3) <= found <= grid * (1 + 1e-6)
    assert "worst_suspension_travel_rms" in result.active_constraints
    _check_ride(QUARTER, result.optimum, QUARTER_ROAD, limits)


@pytest.mark.parametrize(
    ("free", "objective", "limits"),
    [
        (["heave_stiffness", "heave_damping", "heave_absolute_damping", "pitch_damping"], "weighted_accel_rms",
         {"worst_dynamic_load_coefficient": 0.25}),
        (["heave_damping", "pitch_damping", "heave_pitch_damping", "roll_absolute_damping"], "weighted_accel_rms",
         {"worst_dynamic_load_coefficient": 0.26, "min_body_damping_ratio": 0.4, "body_roll_rms": 0.004}),
        (["heave_absolute_damping", "pitch_absolute_damping"], "worst_dynamic_load_coefficient",
         {"weighted_accel_rms": 0.8, "stability_margin_per_s": 2.0}),
        (["roll_stiffness", "warp_stiffness", "roll_warp_stiffness"], "body_roll_rms",
         {"worst_suspension_travel_rms": 0.012}),
    ],
)  # fmt: skip
def test_every_returned_design_meets_its_limits_and_is_stable(free, objective, limits):
    result = vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, objective, limits, max_iterations=60)
    values = _check_ride(SKYHOOK.vehicle, result.optimum, ROAD, limits)
    assert values[objective] == pytest.approx(result.optimum_metrics[objective], rel=1e-9)
    assert values[objective] <= result.start_metrics[objective] * (1 + 1e-12)
    for name, (low, high) in result.bounds.items():
        assert low <= getattr(result.optimum, name) <= high
    fixed = [n for n in vm.suspension.MODAL_RATE_FIELDS if n not in free]
    assert all(getattr(result.optimum, n) == getattr(result.start, n) for n in fixed)


def test_an_infeasible_start_is_moved_to_a_feasible_design():
    limits = {"worst_dynamic_load_coefficient": 0.242}
    free = ["heave_damping", "pitch_damping", "heave_absolute_damping", "pitch_absolute_damping"]
    start = vm.ride_metrics(SKYHOOK.vehicle, SKYHOOK.suspension, ROAD)
    assert max(start.dynamic_load_coefficient) > 0.242  # the start breaks the limit
    result = vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, "weighted_accel_rms", limits)
    _check_ride(SKYHOOK.vehicle, result.optimum, ROAD, limits)


def test_an_infeasible_request_gives_the_smallest_violation_found_and_where():
    limits = {"worst_dynamic_load_coefficient": 0.05}
    with pytest.raises(vm.InfeasibleRequestError) as caught:
        vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, ["heave_damping", "heave_stiffness"], ROAD,
                    "weighted_accel_rms", limits, max_iterations=20)  # fmt: skip
    error = caught.value
    # The closest design, evaluated here, breaks the limit by the violation the error gives.
    dlc = max(vm.ride_metrics(SKYHOOK.vehicle, error.closest.to_suspension(), ROAD).dynamic_load_coefficient)
    assert error.worst_violation == pytest.approx((dlc - 0.05) / 0.05, rel=1e-9) and error.worst_violation > 0
    start_dlc = max(vm.ride_metrics(SKYHOOK.vehicle, SKYHOOK.suspension, ROAD).dynamic_load_coefficient)
    assert dlc <= start_dlc  # no further from the limit than the start
    text = str(error)
    assert f"breaks Worst dynamic load coefficient ≤ 0.05: it has {dlc:.4g}, " in text, text
    assert " % past the limit" in text and "e+" not in text  # numbers written out, not as 3.6e+02
    assert f"heave damping {error.closest.heave_damping:.4g} N s/m" in text
    assert "worst_dynamic_load_coefficient" not in text and "heave_damping" not in text  # words, not identifiers


def test_a_feasible_request_is_not_called_infeasible():
    """Issue 20, item 1: the sedan on the road tab's road, worst DLC <= 0.25 and travel <= 15 mm,
    over its dampers and skyhook gains. The sedan breaks the DLC limit; a design with firmer
    dampers and some heave skyhook meets both (checked here), so the request is feasible."""
    car = vm.presets["sedan"]
    road = vm.Road.iso8608("C", speed=90.0 / 3.6)
    free = ["heave_damping", "pitch_damping", "roll_damping", "heave_absolute_damping", "pitch_absolute_damping",
            "roll_absolute_damping"]  # fmt: skip
    limits = {"worst_dynamic_load_coefficient": 0.25, "worst_suspension_travel_rms": 0.015}
    start = car.suspension.to_modal_rates()
    known = dataclasses.replace(start, heave_damping=20e3, pitch_damping=14e3, roll_damping=12e3,
                                heave_absolute_damping=15e3)  # fmt: skip
    known_values = _check_ride(car.vehicle, known, road, limits)
    start_dlc = max(vm.ride_metrics(car.vehicle, car.suspension, road).dynamic_load_coefficient)
    assert start_dlc > 0.25
    result = vm.optimize(car.vehicle, car.suspension, free, road, "weighted_accel_rms", limits)
    values = _check_ride(car.vehicle, result.optimum, road, limits)
    assert values["weighted_accel_rms"] <= known_values["weighted_accel_rms"]
    assert result.limits_broken_at_start == ("worst_dynamic_load_coefficient",)
    # Phase one is deterministic: the same request is the same run.
    again = vm.optimize(car.vehicle, car.suspension, free, road, "weighted_accel_rms", limits)
    assert again.optimum == result.optimum and again.iterations == result.iterations


def test_designs_on_hand_are_tried_as_starts():
    """A travel limit only designs at the top of the box meet (the travel falls as the heave
    damping rises), which neither the start nor the fixed spread of points reaches: a design
    given in `starts` there is found without a search (no iteration of phase one), where
    without it phase one has to search."""
    car = vm.presets["sedan"]
    road = vm.Road.iso8608("C", speed=90.0 / 3.6)
    start = car.suspension.to_modal_rates()
    free = ["heave_damping"]
    box = {"heave_damping": (1e3, 30e3)}
    given = dataclasses.replace(start, heave_damping=30e3)
    travel = max(vm.ride_metrics(car.vehicle, given.to_suspension(), road).suspension_travel_rms)
    limits = {"worst_suspension_travel_rms": travel * (1 + 1e-5)}
    phases = {"with": [], "without": []}
    for which, starts in (("with", [given]), ("without", [])):
        result = vm.optimize(car.vehicle, start, free, road, "weighted_accel_rms", limits, box, starts=starts,
                             progress=lambda report, seen=phases[which]: seen.append(report))  # fmt: skip
        _check_ride(car.vehicle, result.optimum, road, limits)
    searched = {which: [r.iteration for r in seen if r.phase == "feasible"] for which, seen in phases.items()}
    assert searched["with"] == [0] and len(searched["without"]) > 1  # iteration 0: the first batch


def test_bad_requests_name_what_is_wrong_and_what_is_allowed():
    args = (SKYHOOK.vehicle, SKYHOOK.suspension)
    with pytest.raises(ValueError, match=r"unknown metric 'comfort': allowed weighted_accel_rms, .*stability_margin"):
        vm.optimize(*args, ["heave_damping"], ROAD, "comfort")
    with pytest.raises(ValueError, match=r"unknown metric 'dlc'"):
        vm.optimize(*args, ["heave_damping"], ROAD, "weighted_accel_rms", {"dlc": 0.2})
    with pytest.raises(ValueError, match=r"limit on worst_dynamic_load_coefficient .* = 20 is out of range: allowed"):
        vm.optimize(*args, ["heave_damping"], ROAD, "weighted_accel_rms", {"worst_dynamic_load_coefficient": 20})
    with pytest.raises(
        ValueError, match=r"limit on min_body_damping_ratio .* = -0.1 is out of range: allowed \(0, 1\]"
    ):
        vm.optimize(*args, ["heave_damping"], ROAD, "weighted_accel_rms", {"min_body_damping_ratio": -0.1})
    with pytest.raises(ValueError, match=r"free rate 'heave_rate' is not a ModalRates field: allowed heave_stiffness"):
        vm.optimize(*args, ["heave_rate"], ROAD, "weighted_accel_rms")
    with pytest.raises(ValueError, match=r"bounds given for 'pitch_damping', not free: free rates are heave_damping"):
        vm.optimize(*args, ["heave_damping"], ROAD, "weighted_accel_rms", None, {"pitch_damping": (0.0, 1e4)})
    with pytest.raises(ValueError, match=r"bounds\['heave_stiffness'\] = \(-5, 1000\) N/m: need low < high"):
        vm.optimize(*args, ["heave_stiffness"], ROAD, "weighted_accel_rms", None, {"heave_stiffness": (-5, 1e3)})
    with pytest.raises(ValueError, match=r"max_iterations = 1000: allowed an integer in \[1, 200\]"):
        vm.optimize(*args, ["heave_damping"], ROAD, "weighted_accel_rms", max_iterations=1000)
    with pytest.raises(ValueError, match=r"each rate once"):
        vm.optimize(*args, ["heave_damping", "heave_damping"], ROAD, "weighted_accel_rms")


def test_result_repr_is_a_short_summary():
    result = vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, ["heave_damping"], ROAD, "weighted_accel_rms",
                         {"worst_dynamic_load_coefficient": 0.26})  # fmt: skip
    text = repr(result)
    assert text.startswith("OptimizationResult(weighted_accel_rms ") and "m/s^2" in text
    assert "[" not in text and "ModalRates" not in text and len(text) < 300


def test_non_dominated_keeps_exactly_the_points_nothing_beats():
    x = np.array([1.0, 2.0, 3.0, 2.5, 1.0, 4.0])
    y = np.array([5.0, 3.0, 1.0, 3.5, 6.0, 1.0])
    # (2.5, 3.5) loses to (2, 3); (1, 6) to (1, 5); (4, 1) to (3, 1).
    np.testing.assert_array_equal(vm.pareto.non_dominated(x, y), [0, 1, 2])
    # Higher is better in y: (1, 6) is then best in both and beats every other point.
    np.testing.assert_array_equal(vm.pareto.non_dominated(x, y, 1.0, -1.0), [4])


def test_pareto_front_is_non_dominated_and_its_ends_are_the_single_optima():
    free = ["heave_stiffness", "heave_damping", "heave_absolute_damping"]
    metrics = ("weighted_accel_rms", "worst_dynamic_load_coefficient")
    front = vm.pareto_front(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, metrics, n_points=5)
    assert len(front.x) >= 3
    assert np.all(np.diff(front.x) > 0) and np.all(
        np.diff(front.y) < 0
    )  # a trade-off: better in one, worse in the other
    comfort = vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, metrics[0], max_iterations=60)
    grip = vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, metrics[1], max_iterations=60)
    assert front.x[0] == pytest.approx(comfort.optimum_metrics[metrics[0]], rel=1e-9)
    assert front.y[-1] == pytest.approx(grip.optimum_metrics[metrics[1]], rel=1e-9)
    for design, x, y in zip(front.designs, front.x, front.y, strict=True):
        values = _check_ride(SKYHOOK.vehicle, design, ROAD, {})
        assert values[metrics[0]] == pytest.approx(x, rel=1e-9) and values[metrics[1]] == pytest.approx(y, rel=1e-9)
    assert repr(front).startswith("ParetoFront(weighted_accel_rms vs worst_dynamic_load_coefficient: ")
    with pytest.raises(ValueError, match=r"n_points = 40: allowed an integer in \[3, 25\]"):
        vm.pareto_front(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, metrics, n_points=40)
    with pytest.raises(ValueError, match=r"metrics must differ"):
        vm.pareto_front(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, (metrics[0], metrics[0]))


def test_a_higher_is_better_objective_is_maximised():
    """Maximising the smallest body damping ratio lifts the weakest body modes until two of
    them share it (a max-min optimum), as the named modes of the result show."""
    car = vm.presets["sedan"]
    limits = {"weighted_accel_rms": 0.8, "worst_dynamic_load_coefficient": 0.26}
    free = ["heave_damping", "pitch_damping", "roll_damping"]
    result = vm.optimize(car.vehicle, car.suspension, free, ROAD, "min_body_damping_ratio", limits)
    _check_ride(car.vehicle, result.optimum, ROAD, limits)
    ratios = vm.modes(car.vehicle, result.optimum.to_suspension()).set_index("name")["damping_ratio"]
    body = ratios[["body heave", "body pitch", "body roll"]].sort_values()
    assert body.iloc[0] == pytest.approx(result.optimum_metrics["min_body_damping_ratio"], rel=1e-9)
    assert body.iloc[0] > result.start_metrics["min_body_damping_ratio"] * 1.02
    assert body.iloc[1] == pytest.approx(body.iloc[0], rel=1e-3)


class _Cancelled(Exception):
    pass


def test_progress_is_reported_each_iteration_and_can_cancel():
    reports = []
    free, limits = ["heave_damping", "heave_absolute_damping"], {"worst_dynamic_load_coefficient": 0.242}
    result = vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, "weighted_accel_rms", limits,
                         progress=reports.append)  # fmt: skip
    optimum = [r for r in reports if r.phase == "optimum"]
    assert [r.iteration for r in optimum] == list(range(1, result.iterations + 1))
    assert {r.phase for r in reports} == {"feasible", "optimum"}  # the start breaks the limit
    best = [r.best_objective for r in optimum]
    assert all(b is not None for b in best) and best == sorted(best, reverse=True)
    assert best[-1] == pytest.approx(result.optimum_metrics["weighted_accel_rms"], rel=1e-12)

    def cancel(report):
        if report.iteration == 2:
            raise _Cancelled

    with pytest.raises(_Cancelled):
        vm.optimize(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, "weighted_accel_rms", progress=cancel)
    done = []

    def cancel_front(k, n):
        done.append((k, n))
        if k == 2:
            raise _Cancelled

    with pytest.raises(_Cancelled):
        metrics = ("weighted_accel_rms", "worst_dynamic_load_coefficient")
        vm.pareto_front(SKYHOOK.vehicle, SKYHOOK.suspension, free, ROAD, metrics, n_points=4, progress=cancel_front)
    assert done == [(1, 4), (2, 4)]


def test_an_optimum_is_buildable_by_default():
    """Free to soften the springs for comfort, the optimiser took the sedan's heave stiffness to
    about 40 kN/m: 0.48 m of sag at the worst corner. By default the buildable limits hold (at most
    0.25 m of sag, body modes at 0.8 Hz or more); `buildable=False` shows what they prevent."""
    free = ["heave_stiffness", "pitch_stiffness"]
    car = vm.presets["sedan_skyhook"]
    kept = vm.optimize(car.vehicle, car.suspension, free, ROAD, "weighted_accel_rms", max_iterations=60)
    values = _check_ride(car.vehicle, kept.optimum, ROAD, vm.BUILDABLE_LIMITS)
    sag = vm.static_deflection(car.vehicle, kept.optimum.to_suspension()).max()
    assert values["worst_static_deflection"] == pytest.approx(sag, rel=1e-9) and sag <= 0.25
    assert "worst_static_deflection" in kept.active_constraints and kept.constraints == vm.BUILDABLE_LIMITS
    free_run = vm.optimize(car.vehicle, car.suspension, free, ROAD, "weighted_accel_rms", max_iterations=60,
                           buildable=False)  # fmt: skip
    assert free_run.optimum_metrics["worst_static_deflection"] > 0.25
    assert free_run.optimum_metrics["weighted_accel_rms"] < kept.optimum_metrics["weighted_accel_rms"]
    # a limit of the user's replaces the default on the same metric
    looser = vm.optimize(car.vehicle, car.suspension, free, ROAD, "weighted_accel_rms",
                         {"worst_static_deflection": 0.3}, max_iterations=60)  # fmt: skip
    assert looser.constraints["worst_static_deflection"] == 0.3
