r"""Constrained design optimisation: the best value of one metric over chosen modal rates.

`optimize` minimises (or, for a metric where higher is better, maximises) one metric of
`DESIGN_METRICS` over a subset of the 15 `ModalRates` fields, each within a box, subject to
limits on other metrics, by SLSQP (`scipy.optimize.minimize`). The rates are scaled to [0, 1]
over their box; the objective is scaled by its value at the start, each limit's slack by the
limit. A worst-of metric (the worst tire's DLC) has kinks where two of its pieces cross, which
SLSQP trips on; so each piece is constrained on its own, and the objective is taken in epigraph
form (minimise t with t >= every piece). Every coupling rate whose block has a free rate is
kept inside its coupling limit, |c| <= (1 - 1e-3) sqrt(a b), as a further constraint; a point
SLSQP tries outside it is evaluated at the nearest design inside (see `_Problem.rates`).

Gradients are forward differences, and the n + 1 designs of one gradient are computed as one
batch (`rates_ride`). A design that is not stable has no ride metrics; it is given a value
far worse than the start's, so that a line search steps back from it. The result is the best
design evaluated that meets every limit, so it is feasible and stable by construction.

A start that breaks a limit is first moved to a feasible design (phase one): the start, any
further designs the caller has on hand (`starts`: a Pareto front's, a sweep's) and a fixed
spread of points over the box (`_SPREAD_POINTS`, a Halton sequence) are evaluated as one batch;
if none meets every limit, the worst violation (the largest of the limits' relative excesses)
is minimised by SLSQP from the `_PHASE_ONE_STARTS` least violating of them, stopping at the
first design that meets every limit. So phase one is deterministic and costs at most
`_PHASE_ONE_STARTS` runs of `max_iterations`. If no design is found, `InfeasibleRequestError`
gives the smallest worst violation found and the design it was found at.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.optimize
import scipy.stats

from .design_metrics import BUILDABLE_LIMITS, DESIGN_METRICS, check_limits, metric, metric_values
from .parameters import Vehicle
from .rate_values import rate_spec
from .ride import RIDE_BAND_HZ, _check_band
from .ride_batch import rate_row, rates_ride, row_design
from .road import Road
from .suspension import COUPLED_RATES, MODAL_RATE_FIELDS, ModalRates, Suspension
from .unit_slips import unit_slip_warnings

MAX_ITERATIONS = 200
"""Most SLSQP iterations one request may ask for (each costs a batch of n_free + 1 designs)."""

DEFAULT_ITERATIONS = 100
"""`optimize`'s SLSQP iterations when the caller does not say (the page's default too)."""

FTOL = 1e-7
"""SLSQP's tolerance on the scaled objective (the objective over its value at the start)."""

_COUPLING_MARGIN = 1e-3
_LIMIT_MARGIN = 1e-6  # aim a hair inside each limit, so the design returned meets it exactly
_STEP = 1e-6  # forward-difference step in the scaled rates
_FEASIBLE_DEPTH = 1e-4  # how far inside its limits the search for a feasible start aims (scaled)
_UNSTABLE_PENALTY = 1e3  # a non-stable design's scaled metrics: far worse than the start's
_SPREAD_POINTS = 32  # points of the box phase one tries besides the start and the caller's designs
_PHASE_ONE_STARTS = 3  # local searches of phase one, from the least violating points tried


class InfeasibleRequestError(ValueError):
    """No design within the bounds was found that meets every limit of the request.

    closest : the design tried whose worst violation is smallest, `closest_metrics` its
    metrics, `worst_violation` that violation (> 0: the largest relative excess over a
    limit, 0.01 for 1 % past it), `designs_tried` how many designs phase one computed.
    """

    def __init__(
        self,
        message: str,
        closest: ModalRates,
        closest_metrics: dict[str, float],
        worst_violation: float,
        designs_tried: int,
    ) -> None:
        super().__init__(message)
        self.closest, self.closest_metrics = closest, closest_metrics
        self.worst_violation, self.designs_tried = worst_violation, designs_tried


@dataclass(frozen=True)
class OptimizationProgress:
    """What `optimize` passes its `progress` callable after each SLSQP iteration.

    phase : 'feasible' (moving an infeasible start inside the limits; iteration 0 once its
    first batch, the start and the designs spread over the box, is computed) or 'optimum'.
    best_objective : the objective of the best design so far that meets every limit, in its
    unit (None while there is none).
    """

    phase: str
    iteration: int
    max_iterations: int
    best_objective: float | None
    evaluations: int


@dataclass(frozen=True, eq=False)
class OptimizationResult:
    """What `optimize` found.

    start, optimum : the designs; `start_metrics`, `optimum_metrics` every metric of
    `DESIGN_METRICS` at each (NaN ride metrics for an unstable start). `active_constraints`
    are the limits the optimum sits on (within 0.1 %), `rates_at_bounds` the free rates on
    an edge of their box. `iterations` SLSQP iterations, `evaluations` designs computed.
    """

    objective: str
    constraints: dict[str, float]
    free_rates: tuple[str, ...]
    bounds: dict[str, tuple[float, float]]
    start: ModalRates
    optimum: ModalRates
    start_metrics: dict[str, float]
    optimum_metrics: dict[str, float]
    active_constraints: tuple[str, ...]
    rates_at_bounds: tuple[str, ...]
    iterations: int
    evaluations: int
    converged: bool
    message: str

    @property
    def limits_broken_at_start(self) -> tuple[str, ...]:
        """The limits the start did not meet (NaN metrics of an unstable start meet none): the
        optimum then had to meet them first, which may cost objective (a result worse than the start)."""
        return tuple(
            n for n, limit in self.constraints.items() if not metric(n).satisfied(self.start_metrics[n], limit)
        )

    @property
    def objective_change(self) -> float:
        """Relative change of the objective from start to optimum (negative: smaller)."""
        before, after = self.start_metrics[self.objective], self.optimum_metrics[self.objective]
        return (after - before) / abs(before) if before else math.nan

    def __repr__(self) -> str:
        unit = DESIGN_METRICS[self.objective].unit
        active = ", ".join(metric(n).describe(self.constraints[n]) for n in self.active_constraints) or "none"
        return (
            f"OptimizationResult({self.objective} {self.start_metrics[self.objective]:.4g} -> "
            f"{self.optimum_metrics[self.objective]:.4g} {unit} ({100 * self.objective_change:+.1f} %) over "
            f"{len(self.free_rates)} rates in {self.iterations} iterations; active: {active}; "
            f"{'converged' if self.converged else 'not converged: ' + self.message})"
        )


def _rates_of(design: ModalRates | Suspension) -> ModalRates:
    if isinstance(design, ModalRates):
        return design
    if isinstance(design, Suspension):
        return design.to_modal_rates()
    raise ValueError(f"start must be a ModalRates or a Suspension, got {type(design).__name__}")


def check_free_rates(free_rates: Iterable[str]) -> tuple[str, ...]:
    """The free rates as a tuple, or `ValueError` for an unknown, repeated or empty choice."""
    names = (free_rates,) if isinstance(free_rates, str) else tuple(free_rates)
    for name in names:
        if name not in MODAL_RATE_FIELDS:
            raise ValueError(f"free rate {name!r} is not a ModalRates field: allowed {', '.join(MODAL_RATE_FIELDS)}")
    if not names or len(set(names)) != len(names):
        raise ValueError(f"free_rates must name each rate once, at least one: got {list(names)}")
    return names


def check_bounds(
    free: tuple[str, ...], bounds: Mapping[str, tuple[float, float]] | None, start: ModalRates
) -> dict[str, tuple[float, float]]:
    """The box of each free rate: `bounds[name]` if given, else its slider range widened to hold
    the start's value; each within the rate's physical range."""
    given = dict(bounds or {})
    not_free = [name for name in given if name not in free]
    if not_free:
        raise ValueError(
            f"bounds given for {', '.join(map(repr, not_free))}, not free: free rates are {', '.join(free)}"
        )
    box = {}
    for name in free:
        spec = rate_spec(name)
        value = getattr(start, name)
        default = (min(spec.slider_min, value), max(spec.slider_max, value))
        try:
            low, high = (float(x) for x in given.get(name, default))
        except (TypeError, ValueError):
            raise ValueError(f"bounds[{name!r}] must be (low, high) in {spec.unit}, got {given[name]!r}") from None
        too_low = low < spec.low if spec.low_inclusive else low <= spec.low
        if not (math.isfinite(low) and math.isfinite(high)) or too_low or high > spec.high or not high > low:
            raise ValueError(
                f"bounds[{name!r}] = ({low:g}, {high:g}) {spec.unit}: need low < high within the allowed "
                f"{'[' if spec.low_inclusive else '('}{spec.low:g}, {spec.high:g}]"
            )
        box[name] = (low, high)
    return box


class _Problem:
    """The scaled problem: u in [0, 1]^n <-> the free rates; metric pieces by batch, cached by u."""

    def __init__(
        self,
        vehicle: Vehicle,
        road: Road,
        band: tuple[float, float],
        start: ModalRates,
        free: tuple[str, ...],
        box: dict[str, tuple[float, float]],
        objective: str,
        limits: dict[str, float],
    ) -> None:
        self.vehicle, self.road, self.band, self.start = vehicle, road, band, start
        self.free, self.objective, self.limits = free, objective, limits
        self.low = np.array([box[n][0] for n in free])
        self.span = np.array([box[n][1] - box[n][0] for n in free])
        self.base = rate_row(start)
        self.index = [MODAL_RATE_FIELDS.index(n) for n in free]
        self.couplings = [c for c, pair in COUPLED_RATES.items() if {c, *pair} & set(free)]
        self.cache: dict[bytes, dict[str, np.ndarray]] = {}
        self.evaluations = 0
        self.best: tuple[float, np.ndarray] | None = None  # (objective, u) of the best feasible design
        self.closest: tuple[float, np.ndarray | None] = (math.inf, None)  # (worst violation, u) least violating
        self.objective_scale = 1.0
        self.progress: Callable[[OptimizationProgress], None] | None = None
        self.phase, self.iteration, self.max_iterations = "optimum", 0, 0

    def report(self, _x: np.ndarray) -> None:
        """SLSQP's callback: count the iteration and tell `progress` (which may raise to cancel)."""
        self.iteration += 1
        self.tell()
        if self.phase == "feasible" and self.best is not None:
            raise _FeasibleFound

    def tell(self) -> None:
        """Tell `progress` where the search is (iteration 0: phase one's first batch, before any)."""
        if self.progress is not None:
            best = None if self.best is None else _sense(self.objective) * self.best[0]
            self.progress(OptimizationProgress(self.phase, self.iteration, self.max_iterations, best, self.evaluations))

    def box_rates(self, u: np.ndarray) -> np.ndarray:
        """Full rate rows (m, 15) of scaled points u (m, n), as they are (maybe past a coupling limit)."""
        rows = np.tile(self.base, (u.shape[0], 1))
        rows[:, self.index] = self.low + np.clip(u, 0.0, 1.0) * self.span
        return rows

    def rates(self, u: np.ndarray) -> np.ndarray:
        """Full rate rows (m, 15) of scaled points u (m, n), moved into the coupling limits.

        SLSQP may step outside a coupling limit between iterations; such a point is evaluated
        at the nearest design inside it that changes free rates only (a free coupling shrunk to
        its limit, else the free rates it couples raised to it), so that the metrics stay
        defined and continuous. Inside the limits this is the identity."""
        rows = self.box_rates(u)
        for coupling in self.couplings:
            k = MODAL_RATE_FIELDS.index(coupling)
            i, j = (MODAL_RATE_FIELDS.index(n) for n in COUPLED_RATES[coupling])
            limit2 = (1 - _COUPLING_MARGIN) * rows[:, i] * rows[:, j]
            over = rows[:, k] ** 2 > limit2
            if not np.any(over):
                continue
            if k in self.index:
                rows[over, k] = np.sign(rows[over, k]) * np.sqrt(limit2[over])
                continue
            need = rows[over, k] ** 2 / (1 - _COUPLING_MARGIN)  # the product a b must reach this
            free_pair = [n for n in (i, j) if n in self.index]
            if len(free_pair) == 2:
                factor = np.sqrt(need / np.maximum(rows[over, i] * rows[over, j], 1e-300))
                rows[over, i] *= factor
                rows[over, j] *= factor
            else:
                (n,) = free_pair
                other = j if n == i else i
                rows[over, n] = need / np.maximum(rows[over, other], 1e-300)
        return rows

    def design(self, u: np.ndarray) -> ModalRates:
        return row_design(self.rates(u[None])[0])

    def pieces(self, points: np.ndarray) -> list[dict[str, np.ndarray]]:
        """The components of every metric at each scaled point (m, n); NaN ride metrics where
        the design is not stable (or, should one slip through, not a valid design)."""
        keys = [np.round(p, 15).tobytes() for p in points]
        todo = [i for i, k in enumerate(keys) if k not in self.cache]
        if todo:
            rows = self.rates(points[todo])
            valid = np.array([_valid(row) for row in rows])
            batch = rates_ride(self.vehicle, rows[valid], self.road, band_hz=self.band)
            numbers = {**batch.numbers, "eigenvalues": batch.eigenvalues}
            pieces = {name: m.components(numbers) for name, m in DESIGN_METRICS.items()}
            self.evaluations += int(valid.sum())
            position = np.cumsum(valid) - 1
            for j, i in enumerate(todo):
                self.cache[keys[i]] = {
                    name: value[position[j]] if valid[j] else np.full(value.shape[1:], np.nan)
                    for name, value in pieces.items()
                }
                self._note(points[i], self.cache[keys[i]])
        return [self.cache[k] for k in keys]

    def values(self, u: np.ndarray) -> dict[str, float]:
        """Every metric at one scaled point u (n,)."""
        (pieces,) = self.pieces(u[None])
        return {name: _reduce(name, p) for name, p in pieces.items()}

    def _note(self, u: np.ndarray, pieces: dict[str, np.ndarray]) -> None:
        values = {name: _reduce(name, p) for name, p in pieces.items()}
        if not all(np.isfinite(list(values.values()))):
            return
        violation = _worst_violation(self.limits, values)
        if violation < self.closest[0]:
            self.closest = (violation, np.clip(u, 0.0, 1.0))
        if all(metric(n).satisfied(values[n], limit) for n, limit in self.limits.items()):
            score = _sense(self.objective) * values[self.objective]
            if self.best is None or score < self.best[0]:
                self.best = (score, np.clip(u, 0.0, 1.0))

    def scaled(self, pieces: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """The objective's pieces, scaled and signed to be minimised, and the slack of every
        piece of every limit (>= 0 where met), scaled by the limit."""
        f = _sense(self.objective) * pieces[self.objective] / self.objective_scale
        slacks = [
            _sense(n) * (limit - _sense(n) * _LIMIT_MARGIN * _limit_scale(limit) - pieces[n]) / _limit_scale(limit)
            for n, limit in self.limits.items()
        ]
        g = np.concatenate(slacks) if slacks else np.zeros(0)
        return np.where(np.isfinite(f), f, _UNSTABLE_PENALTY), np.where(np.isfinite(g), g, -_UNSTABLE_PENALTY)

    def coupling_slack(self, u: np.ndarray) -> np.ndarray:
        """(1 - margin) a b - c^2 per coupling, scaled by the start's a b; >= 0 inside the limit
        (of the point as SLSQP put it, before `rates` moves it inside)."""
        rows = self.box_rates(u[None])[0]
        out = []
        for coupling in self.couplings:
            i, j = (MODAL_RATE_FIELDS.index(n) for n in COUPLED_RATES[coupling])
            c = rows[MODAL_RATE_FIELDS.index(coupling)]
            out.append(((1 - _COUPLING_MARGIN) * rows[i] * rows[j] - c * c) / max(self.base[i] * self.base[j], 1.0))
        return np.array(out)

    def with_gradient(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Scaled objective pieces (k,), slacks (K,), and their forward-difference Jacobians
        (k, n) and (K, n), from one batch of n + 1 designs."""
        steps = np.where(u + _STEP <= 1.0, _STEP, -_STEP)
        scaled = [self.scaled(p) for p in self.pieces(np.vstack([u, u + np.diag(steps)]))]
        f0, g0 = scaled[0]
        df = np.array([f - f0 for f, _ in scaled[1:]]).T / steps
        dg = np.array([g - g0 for _, g in scaled[1:]]).T / steps
        return f0, g0, df.reshape(f0.size, u.size), dg.reshape(g0.size, u.size)


def _sense(name: str) -> float:
    return 1.0 if metric(name).better == "lower" else -1.0


def _reduce(name: str, pieces: np.ndarray) -> float:
    """The metric from its pieces: the worst of them."""
    return float(np.max(pieces) if metric(name).better == "lower" else np.min(pieces))


def _valid(row: np.ndarray) -> bool:
    try:
        row_design(row)
    except ValueError:
        return False
    return True


def _slsqp(
    problem: _Problem,
    x0: np.ndarray,
    objective: Callable[[np.ndarray], float],
    gradient: Callable[[np.ndarray], np.ndarray],
    constraints: list[dict],
    bounds: list[tuple[float, float]],
    max_iterations: int,
) -> scipy.optimize.OptimizeResult:
    n = len(problem.free)
    if problem.couplings:
        constraints = [*constraints, {"type": "ineq", "fun": lambda x: problem.coupling_slack(x[:n])}]
    problem.iteration, problem.max_iterations = 0, max_iterations
    return scipy.optimize.minimize(
        objective,
        x0,
        jac=gradient,
        method="SLSQP",
        bounds=bounds,
        constraints=constraints,
        callback=problem.report,
        options={"maxiter": max_iterations, "ftol": FTOL},
    )


class _FeasibleFound(Exception):
    """Raised by phase one's SLSQP callback to stop at the first design that meets every limit."""


def _spread(n: int) -> np.ndarray:
    """Fixed points spread over the scaled box [0, 1]^n: its centre and a Halton sequence
    (unscrambled, so the same every run; its first point, the all-low corner, left out)."""
    halton = scipy.stats.qmc.Halton(d=n, scramble=False).random(_SPREAD_POINTS + 1)[1:]
    return np.vstack([np.full(n, 0.5), halton])


def _find_feasible(problem: _Problem, candidates: np.ndarray, max_iterations: int) -> np.ndarray:
    """A scaled point that meets every limit: the best (by the objective) of `candidates`
    (m, n) that does, evaluated as one batch; else found by minimising the worst violation
    from the least violating candidates. `InfeasibleRequestError` when none is found."""
    problem.best = None
    problem.phase = "feasible"
    problem.pieces(candidates)
    problem.iteration, problem.max_iterations = 0, max_iterations
    problem.tell()
    if problem.best is None:
        order = np.argsort([_worst_violation(problem.limits, problem.values(u)) for u in candidates], kind="stable")
        for u in candidates[order[:_PHASE_ONE_STARTS]]:
            try:
                _minimise_violation(problem, u, max_iterations)
            except _FeasibleFound:
                break
    problem.phase = "optimum"
    if problem.best is None:
        raise _infeasible(problem, len(candidates))
    return problem.best[1]


def _minimise_violation(problem: _Problem, u0: np.ndarray, max_iterations: int) -> None:
    """Phase one from u0: minimise s subject to every scaled slack + s >= a small depth (the
    worst violation, in epigraph form so that its kinks do not trip SLSQP). Raises
    `_FeasibleFound` (from the iteration callback) once a design meets every limit."""
    n = u0.size

    def slack(x: np.ndarray) -> np.ndarray:
        return problem.with_gradient(x[:n])[1] + x[-1] - _FEASIBLE_DEPTH

    def slack_jacobian(x: np.ndarray) -> np.ndarray:
        dg = problem.with_gradient(x[:n])[3]
        return np.hstack([dg, np.ones((dg.shape[0], 1))])

    unit_s = np.zeros(n + 1)
    unit_s[-1] = 1.0
    s0 = float(np.max(_FEASIBLE_DEPTH - problem.with_gradient(u0)[1]))
    _slsqp(
        problem,
        np.append(u0, s0),
        lambda x: float(x[-1]),
        lambda x: unit_s,
        [{"type": "ineq", "fun": slack, "jac": slack_jacobian}],
        [(0.0, 1.0)] * n + [(-1.0, 2 * _UNSTABLE_PENALTY)],
        max_iterations,
    )


def _infeasible(problem: _Problem, candidates: int) -> InfeasibleRequestError:
    """The error for no design found: the closest design tried, the limits it breaks and by how much."""
    violation, u = problem.closest
    values = problem.values(u) if u is not None else {}
    design = problem.design(u) if u is not None else problem.start
    free = ", ".join(rate_spec(n).label.lower() for n in problem.free)
    if u is None:
        closest = "no design tried was stable"
    else:
        broken = [
            f"{limit_in_words(n, limit)}: it has {_readable(values[n], limit)}, "
            f"{_number(100 * _excess(n, values[n], limit), 2)} % past the limit"
            for n, limit in problem.limits.items()
            if not metric(n).satisfied(values[n], limit)
        ]
        rates = ", ".join(
            f"{rate_spec(n).label.lower()} {_number(getattr(design, n))} {rate_spec(n).unit}" for n in problem.free
        )
        closest = f"the closest design found breaks {'; '.join(broken)} (its rates: {rates})"
    message = (
        f"no design with the free rates {free} within their bounds was found that meets every limit: {closest} "
        f"({problem.evaluations} designs tried: the start, {candidates - 1} others spread over the bounds or given, "
        f"and local searches from the {_PHASE_ONE_STARTS} least violating)"
    )
    return InfeasibleRequestError(message, design, values, violation, problem.evaluations)


def limit_in_words(name: str, limit: float) -> str:
    """A limit as a person reads it: 'Worst dynamic load coefficient ≤ 0.25' (the unit after it
    where the metric has one)."""
    m = metric(name)
    unit = "" if m.unit == "-" else f" {m.unit}"
    return f"{m.label} {'≤' if m.better == 'lower' else '≥'} {limit:g}{unit}"


def _number(value: float, digits: int = 4) -> str:
    """`value` to `digits` significant figures, in fixed notation from 1e-4 to 1e6 ('164400',
    not '1.644e+05'), else as mantissa and exponent."""
    if value == 0 or not math.isfinite(value) or not 1e-4 <= abs(value) < 1e6:
        return f"{value:.{digits}g}"
    return np.format_float_positional(value, precision=digits, unique=True, fractional=False, trim="-")


def _readable(value: float, limit: float) -> str:
    """`value` to 4 significant figures, or as many more (up to 9) as tell it from `limit`."""
    for digits in range(4, 10):
        text = _number(value, digits)
        if text != _number(limit, digits):
            return text
    return text


def _limit_scale(limit: float) -> float:
    """What a limit's slack is measured against: the limit itself (1 for a limit of 0)."""
    return abs(limit) if limit else 1.0


def _excess(name: str, value: float, limit: float) -> float:
    """How far `value` is past `limit`, relative to it (0 where the limit is met)."""
    return max(_sense(name) * (value - limit) / _limit_scale(limit), 0.0)


def _worst_violation(limits: Mapping[str, float], values: Mapping[str, float]) -> float:
    """The largest relative excess over a limit (0: every limit met; inf: a metric undefined)."""
    if not all(math.isfinite(values[n]) for n in limits):
        return math.inf
    return max((_excess(n, values[n], limit) for n, limit in limits.items()), default=0.0)


@unit_slip_warnings(False)  # the designs it tries are its own, not the user's input
def optimize(
    vehicle: Vehicle,
    start: ModalRates | Suspension,
    free_rates: Sequence[str],
    road: Road,
    objective: str,
    constraints: Mapping[str, float] | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    *,
    max_iterations: int = DEFAULT_ITERATIONS,
    band_hz: object = RIDE_BAND_HZ,
    progress: Callable[[OptimizationProgress], None] | None = None,
    starts: Iterable[ModalRates | Suspension] = (),
    buildable: bool = True,
) -> OptimizationResult:
    """The design that minimises `objective` (maximises it where higher is better) over `free_rates`.

    Parameters
    ----------
    start : ModalRates or Suspension
        The design to start from; the rates not free keep its values.
    free_rates : sequence of str
        `ModalRates` fields the optimiser may move.
    objective : str
        A metric of `DESIGN_METRICS`.
    constraints : mapping of str to float, optional
        Limits on other metrics: an upper limit where lower is better, a lower limit where
        higher is better (`min_body_damping_ratio`, `stability_margin_per_s`), in their units.
    bounds : mapping of str to (float, float), optional
        The box of a free rate, in its unit; by default its slider range, widened to hold the
        start's value.
    max_iterations : int
        SLSQP iterations, 1 to `MAX_ITERATIONS` (for the optimum, and again for a feasible start
        when the start breaks a limit).
    progress : callable, optional
        Called with an `OptimizationProgress` after each iteration; an exception it raises
        ends the run (how a caller cancels) and propagates.
    starts : iterable of ModalRates or Suspension, optional
        Further designs on hand (a Pareto front's, a sweep's) for phase one to try when the
        start breaks a limit; only their free rates are taken, each clipped to its box.
    buildable : bool
        Also keep the design buildable: `BUILDABLE_LIMITS` (at most 0.25 m of static sag, body
        modes at 0.8 Hz or more) join `constraints`, which override them metric by metric.
        False searches every design the bounds allow (an optimiser free to soften the springs
        otherwise finds comfort in 0.4 m of sag).

    Raises `ValueError` for an unknown metric or rate, a limit out of its metric's range, bounds
    for a rate that is not free or out of its allowed range, too many iterations; and
    `InfeasibleRequestError` when no design meeting every limit is found.
    """
    rates = _rates_of(start)
    free = check_free_rates(free_rates)
    target = metric(objective).name
    defaults = {name: limit for name, limit in BUILDABLE_LIMITS.items() if buildable and name != target}
    given = {**defaults, **check_limits(constraints)}
    # In one order, whatever the caller's: the same request is the same run to the last digit.
    limits = {name: given[name] for name in DESIGN_METRICS if name in given}
    box = check_bounds(free, bounds, rates)
    if (
        isinstance(max_iterations, bool)
        or not isinstance(max_iterations, int)
        or not 1 <= max_iterations <= MAX_ITERATIONS
    ):
        raise ValueError(f"max_iterations = {max_iterations!r}: allowed an integer in [1, {MAX_ITERATIONS}]")
    others = [_rates_of(design) for design in starts]
    problem = _Problem(vehicle, road, _check_band(band_hz), rates, free, box, target, limits)
    problem.progress = progress

    def scaled(design: ModalRates) -> np.ndarray:
        return np.clip((np.array([getattr(design, n) for n in free]) - problem.low) / problem.span, 0.0, 1.0)

    u_start = scaled(rates)
    # The start as given (a start outside a user's box is not a design the search may return).
    start_values = _start_metrics(vehicle, rates, road, problem.band)

    if _meets(problem, u_start):
        u0 = u_start
    else:
        candidates = np.vstack([u_start, *map(scaled, others), _spread(len(free))])
        u0 = _find_feasible(problem, candidates, max_iterations)
    scale = problem.values(u0)[target]
    problem.objective_scale = abs(scale) if math.isfinite(scale) and scale != 0 else 1.0
    problem.best = None
    problem._note(u0, problem.pieces(u0[None])[0])

    # Epigraph form: minimise t subject to t >= every scaled piece of the objective, so that
    # a worst-of objective (the worst tire's DLC) has no kinks for SLSQP to trip on.
    n = u0.size
    unit_t = np.zeros(n + 1)
    unit_t[-1] = 1.0

    def epigraph(x: np.ndarray) -> np.ndarray:
        return x[-1] - problem.with_gradient(x[:n])[0]

    def epigraph_jacobian(x: np.ndarray) -> np.ndarray:
        df = problem.with_gradient(x[:n])[2]
        return np.hstack([-df, np.ones((df.shape[0], 1))])

    def slack(x: np.ndarray) -> np.ndarray:
        return problem.with_gradient(x[:n])[1]

    def slack_jacobian(x: np.ndarray) -> np.ndarray:
        dg = problem.with_gradient(x[:n])[3]
        return np.hstack([dg, np.zeros((dg.shape[0], 1))])

    constraints = [{"type": "ineq", "fun": epigraph, "jac": epigraph_jacobian}]
    if limits:
        constraints.append({"type": "ineq", "fun": slack, "jac": slack_jacobian})
    x0 = np.append(u0, np.max(problem.with_gradient(u0)[0]))
    outcome = _slsqp(
        problem,
        x0,
        lambda x: float(x[-1]),
        lambda x: unit_t,
        constraints,
        [(0.0, 1.0)] * n + [(-_UNSTABLE_PENALTY, _UNSTABLE_PENALTY)],
        max_iterations,
    )
    assert problem.best is not None  # u0 is feasible
    u_best = problem.best[1]
    optimum = problem.design(u_best)
    optimum_values = problem.values(u_best)
    active = tuple(n for n, limit in limits.items() if abs(optimum_values[n] - limit) <= 1e-3 * abs(limit))
    at_bounds = tuple(n for n, x in zip(free, u_best, strict=True) if x <= 1e-6 or x >= 1 - 1e-6)
    return OptimizationResult(
        objective=target,
        constraints=limits,
        free_rates=free,
        bounds=box,
        start=rates,
        optimum=optimum,
        start_metrics=start_values,
        optimum_metrics=optimum_values,
        active_constraints=active,
        rates_at_bounds=at_bounds,
        iterations=int(outcome.nit),
        evaluations=problem.evaluations,
        converged=bool(outcome.success),
        message=str(outcome.message),
    )


def _meets(problem: _Problem, u: np.ndarray) -> bool:
    values = problem.values(u)
    return all(np.isfinite(list(values.values()))) and all(
        metric(n).satisfied(values[n], limit) for n, limit in problem.limits.items()
    )


def _start_metrics(vehicle: Vehicle, rates: ModalRates, road: Road, band: tuple[float, float]) -> dict[str, float]:
    row = rate_row(rates)[None]
    batch = rates_ride(vehicle, row, road, band_hz=band)
    return {n: float(v[0]) for n, v in metric_values({**batch.numbers, "eigenvalues": batch.eigenvalues}).items()}
