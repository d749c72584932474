"""The page's own drawing of a rate move (assets/live_curves.js), run in the real Chromium and
checked step by step against independent methods: eigenvalues against LAPACK (numpy), the
frequency grid and responses against the library, and whole patches against the figures the
server draws for the same design. Then the page itself: a move drawn with no server request,
and the moves it must hand to the server (a value out of range, an unstable design).
"""

from __future__ import annotations

import base64
import dataclasses
import json

import numpy as np
import plotly.io
import pytest
import scipy.linalg
import scipy.optimize
from dash.testing.wait import until
from selenium.webdriver.common.keys import Keys

import vehicle_model as vm
from components.full_car.layout import comparison_curves, full_car_figures
from components.full_car.live import (
    LIVE_OUTPUTS,
    PAGE_DEFINITE_MARGIN_OF_BLOCK,
    PAGE_DEFINITE_MARGIN_OF_MATRIX,
    PAGE_DRAWING,
    PAGE_STABILITY_MARGIN,
    figures_key,
    live_model,
)
from components.page import ids
from components.page.design import DEFAULT_DESIGN, Design, View, design_to_query
from components.page.design_results import full_car_results
from components.page.figures import FIGURE_GROUPS, wire_figure
from vehicle_model.stability import ZERO_TOLERANCE
from vehicle_model.validation import DEFINITE_MARGIN

pytestmark = pytest.mark.browser

TIMEOUT = 30.0  # an upper bound: a cold page takes 4-5 s on a quiet machine, 15-40 s on one shared by several test runs
"""Seconds to wait for the page to react."""

SEDAN = DEFAULT_DESIGN
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
UNSTABLE = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_absolute_damping=-20000.0))


def coupled(design: Design, fraction: float) -> Design:
    """`design` with every coupling rate at `fraction` of its limit."""
    limits = design.rates.coupling_limits()
    return Design(design.vehicle, dataclasses.replace(design.rates, **{k: fraction * v for k, v in limits.items()}))


FORE_AFT_SYMMETRIC = Design(
    dataclasses.replace(SEDAN.vehicle, cg_to_front=1.3, cg_to_rear=1.3, unsprung_mass_rear=40.0, tire_rate_rear=200e3),
    dataclasses.replace(SEDAN.rates, heave_pitch_stiffness=0.0, heave_pitch_damping=0.0),
)
"""A car symmetric fore and aft, uncoupled: pitch and fore/aft transfer due to road heave are
exactly zero."""

with pytest.warns(vm.UnitSlipWarning, match="absolute_damping"):  # far more than any real car's
    OVERDAMPED = Design(
        SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_absolute_damping=3e6, pitch_absolute_damping=5e6)
    )

DESIGNS = {
    "sedan": SEDAN,
    "skyhook": SKYHOOK,
    "coupled": coupled(SKYHOOK, 0.6),
    "overdamped": OVERDAMPED,
    "odd car": Design(
        dataclasses.replace(SEDAN.vehicle, cg_to_front=0.9, cg_to_rear=1.9, half_track_front=0.85, driver_x=0.4),
        coupled(SKYHOOK, -0.4).rates,
    ),
}


@pytest.fixture(scope="module")
def page(dash_duo):
    """The app's page in Chromium, for calling `window.rideLab` (assets/live_curves.js)."""
    dash_duo.driver.get(dash_duo.server_url)
    until(lambda: dash_duo.driver.execute_script("return !!window.rideLab"), TIMEOUT, msg="live_curves.js not loaded")
    return dash_duo


def js(page, body: str, *args):
    """Run `body` (a function body; `lab` is window.rideLab) in the page with JSON arguments."""
    return page.driver.execute_script(f"const lab = window.rideLab; {body}", *args)


def as_float(values) -> np.ndarray:
    """An array from the page (NaN comes back as None) or from a figure (a base64 typed array)."""
    if isinstance(values, dict):
        return np.frombuffer(base64.b64decode(values["bdata"]), dtype=np.dtype(values["dtype"])).astype(float)
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def library_state_matrix(design: Design) -> np.ndarray:
    return vm.full_car_system(design.vehicle, design.suspension).state_space().A


def rates_of(design: Design) -> dict:
    return dataclasses.asdict(design.rates)


def model_of(design: Design, view: View, baseline: Design | None = None) -> dict:
    """The live model as the page receives it (through JSON)."""
    key = figures_key(view, baseline)
    return json.loads(json.dumps(live_model(design, view, comparison_curves(view, baseline), key)))


def design_patches(page, model: dict, rates: dict, held: dict | None = None) -> dict:
    """The page's patches of the figures of `model` for `rates`, or {problem}; the figures Dash
    holds (`held`: group -> figure, as JSON) are by default the model's traces alone, each by
    its meta."""
    if held is None:
        held = {
            group: {"data": [{"meta": trace["meta"]} for trace in recipe["traces"]]}
            for group, recipe in model["figures"].items()
        }
    return js(page, DESIGN_PATCHES, model, rates, held)


DESIGN_PATCHES = """
const [model, rates, held] = arguments;
const curves = lab.designCurves(model, rates);
if (curves.problem) { return curves; }
try {
    return lab.patchesFor(model, curves, lab.curvesKey(model, rates), held);
} catch (error) {  // an array the page cannot read
    return {problem: String(error.message || error)};
}
"""
"""The curves of the design with `rates` as patches of the figures `held`, or {problem}: the
pieces the page draws with (assets/live_drawing.js), put together as it does."""


# --- the numerical pieces -------------------------------------------------------------------


def sorted_eigenvalues(values) -> np.ndarray:
    values = np.asarray(values)
    return values[np.lexsort((values.imag, values.real))]


@pytest.mark.parametrize("name", DESIGNS)
def test_eigenvalues_of_the_full_car_agree_with_lapack(page, name):
    a = library_state_matrix(DESIGNS[name])
    eig = js(page, "return lab.eigenvalues(arguments[0]);", a.tolist())
    mine = sorted_eigenvalues(np.array(eig["re"]) + 1j * np.array(eig["im"]))
    lapack = sorted_eigenvalues(np.linalg.eigvals(a))
    scale = np.abs(lapack).max()
    assert np.abs(mine - lapack).max() < 1e-10 * scale


def test_eigenvalues_of_random_and_awkward_matrices_agree_with_lapack(page):
    rng = np.random.default_rng(7)
    matrices = [rng.normal(size=(n, n)) for n in (1, 2, 3, 6, 14)]
    matrices.append(np.diag([3.0, -1.0, 2.0]))  # already triangular
    matrices.append(np.array([[0.0, 1.0], [-4.0, 0.0]]))  # purely imaginary pair
    matrices.append(np.kron(np.eye(3), [[0.0, 1.0], [-1.0, -1e-3]]))  # repeated, lightly damped
    matrices.append(np.diag(10.0 ** np.arange(-4, 5)) @ rng.normal(size=(9, 9)))  # badly scaled
    for a in matrices:
        eig = js(page, "return lab.eigenvalues(arguments[0]);", a.tolist())
        mine = sorted_eigenvalues(np.array(eig["re"]) + 1j * np.array(eig["im"]))
        lapack = sorted_eigenvalues(np.linalg.eigvals(a))
        assert np.abs(mine - lapack).max() < 1e-9 * max(np.abs(lapack).max(), 1.0), a


def page_eigenvalues(page, a: np.ndarray) -> np.ndarray:
    eig = js(page, "return lab.eigenvalues(arguments[0]);", a.tolist())
    return np.array(eig["re"]) + 1j * np.array(eig["im"])


def paired_distance(found, expected) -> float:
    """The largest distance between `found` and `expected` paired one to one at least total
    distance (a pairing by sorting fails where eigenvalues nearly coincide)."""
    distance = np.abs(np.asarray(found)[:, None] - np.asarray(expected)[None, :])
    rows, columns = scipy.optimize.linear_sum_assignment(distance)
    assert rows.size == len(expected) == len(found)
    return float(distance[rows, columns].max())


def orthogonal(n: int, seed: int) -> np.ndarray:
    return np.linalg.qr(np.random.default_rng(seed).normal(size=(n, n)))[0]


def test_eigenvalues_of_an_undamped_full_car_are_its_natural_frequencies(page):
    """No damping anywhere: the eigenvalues are +-i omega, omega^2 the eigenvalues of the
    symmetric-definite pencil (K, M), found by a different method (scipy's eigh)."""
    rates = {f.name: 0.0 for f in dataclasses.fields(SEDAN.rates) if "damping" in f.name}
    design = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, **rates))
    system = vm.full_car_system(design.vehicle, design.suspension)
    assert not system.damping.any()
    omega = np.sqrt(scipy.linalg.eigh(system.stiffness, system.mass, eigvals_only=True))
    expected = np.concatenate([1j * omega, -1j * omega])
    found = page_eigenvalues(page, library_state_matrix(design))
    assert paired_distance(found, expected) < 1e-10 * omega.max()


def test_defective_eigenvalues_are_as_accurate_as_their_conditioning_allows(page):
    """Jordan blocks of 2 and 3 (under an orthogonal similarity): a perturbation of size
    eps |A| moves a k-fold defective eigenvalue by about (eps |A|)^(1/k), so LAPACK's are that
    far off too; the page's must be no further, and its simple eigenvalue exact to round-off."""
    jordan = np.diag([2.0, 2.0, -1.0, -1.0, -1.0, 0.5]) + np.diag([1.0, 0.0, 1.0, 1.0, 0.0], 1)
    q = orthogonal(6, 5)
    a = q @ jordan @ q.T
    found = page_eigenvalues(page, a)
    size = np.linalg.norm(a, 2) * np.finfo(float).eps
    for value, multiplicity in ((2.0, 2), (-1.0, 3), (0.5, 1)):
        near = np.sort_complex(found[np.abs(found - value) < 0.1])
        assert near.size == multiplicity, found
        assert np.abs(near - value).max() < 10 * size ** (1 / multiplicity), (value, near)
        lapack = np.linalg.eigvals(a)
        lapack_error = np.abs(lapack[np.abs(lapack - value) < 0.1] - value).max()
        assert np.abs(near - value).max() < 10 * max(lapack_error, size), (value, near, lapack_error)


def test_nearly_repeated_eigenvalues_are_told_apart(page):
    """Lightly damped pairs 1e-9 apart and a real pair 1e-10 apart, under an orthogonal
    similarity (a normal matrix: each eigenvalue moves by at most eps |A|)."""
    pairs = [(-0.5, 10.0), (-0.5, 10.0 * (1 + 1e-9)), (-0.5, 10.0 * (1 + 2e-9)), (-0.02, 3.0)]
    reals = [-3.0, -3.0 * (1 + 1e-10)]
    blocks = [np.array([[re, im], [-im, re]]) for re, im in pairs] + [np.array([[r]]) for r in reals]
    q = orthogonal(10, 9)
    a = q @ scipy.linalg.block_diag(*blocks) @ q.T
    expected = [re + sign * 1j * im for re, im in pairs for sign in (1, -1)] + reals
    found = page_eigenvalues(page, a)
    assert paired_distance(found, expected) < 100 * np.finfo(float).eps * np.abs(expected).max()


@pytest.mark.parametrize(
    "a",
    [
        np.zeros((4, 4)),  # every subdiagonal element zero, and the norm too
        # reported on JAMA's mailing list (2010) as one its EigenvalueDecomposition did not
        # return on; its zero row is left out of the balancing
        np.array([[0, 0, 0, 0, 0], [0, 0, 0, 0, 1], [0, 0, 0, 1, 0], [1, 1, 0, 0, 1], [1, 0, 1, 0, 1]], float),
        np.array([[0.0, 1.0], [0.0, 0.0]]),  # nilpotent
    ],
    ids=["zero", "jama-report", "nilpotent"],
)
def test_eigenvalues_of_degenerate_matrices_agree_with_lapack(page, a):
    found = page_eigenvalues(page, a)
    lapack = np.linalg.eigvals(a)
    assert paired_distance(found, lapack) < 1e-9 * max(np.abs(lapack).max(), 1.0)


def test_complex_solve_agrees_with_numpy(page):
    rng = np.random.default_rng(3)
    a = rng.normal(size=(7, 7)) + 1j * rng.normal(size=(7, 7))
    b = rng.normal(size=(7, 4)) + 1j * rng.normal(size=(7, 4))
    x = js(
        page,
        """const [aRe, aIm, bRe, bIm] = arguments[0].map(v => Float64Array.from(v));
        lab.solveComplex(7, 4, aRe, aIm, bRe, bIm);
        return [Array.from(bRe), Array.from(bIm)];""",
        [a.real.ravel().tolist(), a.imag.ravel().tolist(), b.real.ravel().tolist(), b.imag.ravel().tolist()],
    )
    mine = (np.array(x[0]) + 1j * np.array(x[1])).reshape(7, 4)
    np.testing.assert_allclose(mine, np.linalg.solve(a, b), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", DESIGNS)
def test_grid_and_response_agree_with_the_library(page, name):
    """The page's frequency grid is the library's resonance grid for its design (to the
    round-off of the eigenvalues), and every channel's response is the library's there."""
    design = DESIGNS[name]
    view = View()
    model = model_of(SEDAN if name == "sedan" else design, view)
    result = js(
        page,
        """const [model, rates] = arguments;
        const matrices = lab.systemMatrices(model.system, rates);
        const eig = lab.eigenvalues(lab.stateMatrix(matrices));
        const grid = lab.resonanceGrid(model.grid, model.rules, eig);
        const response = lab.frequencyResponse(model.system, matrices, grid);
        return {grid: grid, re: Array.from(response.re), im: Array.from(response.im)};""",
        model,
        rates_of(design),
    )
    library = full_car_results(design, view.f_min_hz, view.f_max_hz).response
    np.testing.assert_allclose(result["grid"], library.freq_hz, rtol=1e-9)
    rows = [vm.OUTPUT_NAMES.index(name) for name in LIVE_OUTPUTS]  # the outputs the page redraws
    mine = (np.array(result["re"]) + 1j * np.array(result["im"])).reshape(library.freq_hz.size, len(rows), 4)
    expected = vm.frequency_response(design.vehicle, design.suspension, np.array(result["grid"])).values[:, rows]
    # Each output to within round-off of its largest response (over frequencies and inputs):
    # the two solves differ in pivoting only. The overdamped car's skyhook (5e6) makes the
    # dynamic stiffness the worst conditioned, hence the bound.
    scale = np.abs(expected).max(axis=(0, 2), keepdims=True)
    assert np.all(np.abs(mine - expected) <= 1e-8 * scale)


def test_the_page_takes_every_rule_from_the_model(page):
    """Each rule of the page's drawing comes with the model: changed there, the page follows
    (so the script holds no copy that could drift from Python's)."""
    model, rates = model_of(SEDAN, View()), rates_of(SEDAN)
    drawn = design_patches(page, model, rates)
    assert "problem" not in drawn

    def with_rule(name, value, grid=False):
        changed = json.loads(json.dumps(model))
        changed["grid" if grid else "rules"][name] = value
        return design_patches(page, changed, rates)

    # Every eigenvalue of the sedan lies within 10 % of the imaginary axis of its size.
    assert with_rule("stability_margin", 0.9)["problem"] == "not clearly stable"
    # A block-definiteness margin above the heave-pitch block's own eigenvalues refuses it.
    assert "limit of its block" in with_rule("definite_margin_of_block", 2.0)["problem"]
    # A round-off mask of 10 (every channel below ten times its output's largest) blanks all.
    assert "exactly zero" in with_rule("round_off", 10.0)["problem"]
    ranges = {
        name: patch_values(patch)[("layout", "yaxis", "range")]
        for name, patch in with_rule("range_margin", 3.0)["patches"].items()
        if ("layout", "yaxis", "range") in patch_values(patch)
    }
    usual = {name: patch_values(patch).get(("layout", "yaxis", "range")) for name, patch in drawn["patches"].items()}
    assert ranges and all(ranges[name][1] - ranges[name][0] > usual[name][1] - usual[name][0] for name in ranges)
    one_peak_point = with_rule("peak_offsets", [0.0], grid=True)
    freq = as_float(patch_values(one_peak_point["patches"]["body"])[("data", 0, "x")])
    assert freq.size < as_float(patch_values(drawn["patches"]["body"])[("data", 0, "x")]).size


def test_the_pages_margins_are_stricter_than_the_librarys():
    """What the page calls clearly stable or definite the library accepts too."""
    assert PAGE_STABILITY_MARGIN > ZERO_TOLERANCE
    assert min(PAGE_DEFINITE_MARGIN_OF_BLOCK, PAGE_DEFINITE_MARGIN_OF_MATRIX) > DEFINITE_MARGIN


def test_unwrap_agrees_with_numpy(page):
    phases = np.angle(np.exp(1j * np.cumsum(np.random.default_rng(5).normal(0, 1.4, size=400))))
    mine = js(page, "return lab.unwrap(arguments[0]);", phases.tolist())
    np.testing.assert_allclose(mine, np.unwrap(phases), rtol=0, atol=1e-12)


# --- whole patches against the server's figures ---------------------------------------------

VIEWS = {
    "default": View(),
    "dB, phase, roll input": View(input_mode="roll", scale="db", show_phase=True),
    "pitch input, tire loads per static load, narrow band": View(
        input_mode="pitch", tire_load_unit="fraction", f_min_hz=0.5, f_max_hz=30.0
    ),
    "warp input with phase": View(input_mode="warp", show_phase=True),
}


def patch_values(patch: dict) -> dict[tuple, object]:
    return {tuple(op["location"]): op["params"]["value"] for op in patch["operations"]}


def figures_json(figures: dict) -> dict[str, dict]:
    """The figures as the page gets them (figures.wire_figure, in Plotly's JSON)."""
    return {group: json.loads(plotly.io.to_json(wire_figure(figure))) for group, figure in figures.items()}


@pytest.mark.parametrize("order", ["as drawn", "reversed"])
@pytest.mark.parametrize("view_name", VIEWS)
def test_patches_show_what_the_server_would_draw(page, view_name, order):
    """The sedan drawn with the skyhook as baseline, then the sliders moved to a coupled
    design: the page's patch of every figure holds the current traces and y ranges the server
    draws for the coupled design with that baseline, each on the trace of its meta wherever
    the figure shown holds it (reversed: the baseline's traces first); every other trace keeps
    exactly the numbers the server sent, as plain arrays; and the figure's key says which
    curves it shows."""
    view = VIEWS[view_name]
    moved = coupled(SKYHOOK, 0.5)
    model = model_of(SEDAN, view, baseline=SKYHOOK)
    shown = figures_json(full_car_figures(SEDAN, view, baseline=SKYHOOK))
    if order == "reversed":
        shown = {group: {**figure, "data": figure["data"][::-1]} for group, figure in shown.items()}
    result = design_patches(page, model, rates_of(moved), shown)
    assert "problem" not in result, result.get("problem")
    server = figures_json(full_car_figures(moved, view, baseline=SKYHOOK))
    key = js(page, "return lab.curvesKey(arguments[0], arguments[1]);", model, rates_of(moved))
    for group, patch in result["patches"].items():
        figure, values = server[group], patch_values(patch)
        current = {trace["meta"] for trace in model["figures"][group]["traces"]}
        patched = sorted({location[1] for location in values if location[0] == "data"})
        metas = {shown[group]["data"][index]["meta"]: index for index in patched}
        assert current <= metas.keys()
        assert all(meta.startswith(f"{group}/current/") for meta in current)  # never the baseline's
        for meta, index in metas.items():
            trace = next(trace for trace in figure["data"] if trace["meta"] == meta)
            x, y = as_float(values[("data", index, "x")]), as_float(values[("data", index, "y")])
            if meta not in current:  # the baseline's: the numbers shown, no longer base64
                held = shown[group]["data"][index]
                assert isinstance(values[("data", index, "x")], list), meta
                assert np.array_equal(x, as_float(held["x"]), equal_nan=True), meta
                assert np.array_equal(y, as_float(held["y"]), equal_nan=True), meta
                continue
            np.testing.assert_allclose(x, as_float(trace["x"]), rtol=1e-9, err_msg=f"{group} {index}")
            expected = as_float(trace["y"])
            assert np.array_equal(np.isnan(y), np.isnan(expected)), f"{group} {index}: gaps differ"
            finite = ~np.isnan(expected)
            atol = 1e-7 if view.scale == "db" or trace["meta"].endswith("/phase") else 0.0
            np.testing.assert_allclose(y[finite], expected[finite], rtol=1e-7, atol=atol, err_msg=f"{group} {index}")
        ranges = {location[1]: value for location, value in values.items() if location[0] == "layout"}
        assert ranges.pop("datarevision") == key
        expected_ranges = {k: v["range"] for k, v in figure["layout"].items() if k.startswith("yaxis") and "range" in v}
        assert ranges.keys() == expected_ranges.keys(), group
        for axis, axis_range in ranges.items():
            assert axis_range == pytest.approx(list(expected_ranges[axis]), abs=1e-9), (group, axis)


def test_keys_tell_apart_every_design_and_figure_a_model_draws(page):
    """Plotly.react compares no data array while a figure's key stays: the key must change with
    every rate, with the vehicle (the model's system) and with what else the figures show."""
    model = model_of(SEDAN, View())
    keys = {js(page, "return lab.curvesKey(arguments[0], arguments[1]);", model, rates_of(SEDAN))}
    for name in rates_of(SEDAN):
        moved = {**rates_of(SEDAN), name: rates_of(SEDAN)[name] + 1.0}
        keys.add(js(page, "return lab.curvesKey(arguments[0], arguments[1]);", model, moved))
    heavier = Design(dataclasses.replace(SEDAN.vehicle, sprung_mass=1500.0), SEDAN.rates)
    for other in (model_of(heavier, View()), model_of(SEDAN, View(), baseline=SKYHOOK), model_of(SEDAN, View("roll"))):
        keys.add(js(page, "return lab.curvesKey(arguments[0], arguments[1]);", other, rates_of(SEDAN)))
    assert len(keys) == len(rates_of(SEDAN)) + 4


def test_a_base64_array_reads_back_exactly(page):
    """The server's float64 arrays (figures.wire_figure), read back as plain arrays: every bit."""
    values = np.concatenate([np.random.default_rng(3).normal(0, 1e5, 300), [np.nan, 0.0, -0.0, 5e-324, 1.7e308]])
    wired = wire_figure({"data": [{"x": values, "y": values[::-1].copy()}], "layout": {}})["data"][0]
    read = js(page, "return [lab.plainArray(arguments[0]), lab.plainTrace(arguments[1]).y];", wired["x"], wired)
    assert np.array_equal(as_float(read[0]), values, equal_nan=True)
    assert np.array_equal(as_float(read[1]), values[::-1], equal_nan=True)
    negative_zero = "return Object.is(lab.plainArray(arguments[0])[arguments[1]], -0);"  # not through JSON
    assert js(page, negative_zero, wired["x"], values.size - 3)


CALL_AS_RENDERER = """const [args, triggered, outputs, drawing, compare] = arguments;
const clientside = window.dash_clientside, saved = clientside.callback_context;
clientside.callback_context = {triggered: triggered.map((id) => ({prop_id: id + '.data'})), outputs_list: outputs};
try {
    const answer = clientside.liveCurves.draw(...args, {drawing: drawing});  // the page-rules store last
    return compare ? answer.map((value) => value === clientside.no_update) : answer;
} finally {
    clientside.callback_context = saved;
}"""
"""The page's callback called as the renderer calls it: `args` in the registration's order,
`triggered` the ids of the stores that set it off, `outputs` its outputs_list; with `compare`,
whether each answer is no update."""


def callback_args(model: dict, rates: dict, page_drawn=None) -> list:
    vehicle = model["design"]["vehicle"]
    return [
        model,
        page_drawn,
        list(rates.values()),
        [ids.control(ids.RATE, name) for name in rates],
        list(vehicle.values()),
        [ids.control(ids.VEHICLE, name) for name in vehicle],
        model["figures_key"],
        ids.LIVE_MODEL,
        ids.PAGE_DRAWN,
        ids.DRAWN_FIGURES,
        ids.SERVER_DRAW,
    ]


@pytest.mark.parametrize("order", ["as registered", "reversed"])
def test_the_callback_answers_each_output_by_its_id(page, order):
    """Set off by the page's hand-over, and its outputs listed in any order (as a reordered or
    added Output would list them), each output gets its own value: each figure its own patch,
    of the figures Dash holds, the design store the design moved to, the status line its text
    and class ("@..." marks allow_duplicate). Set off by a live model of the figures drawn, it
    answers nothing."""
    open_page(page)
    model = model_of(SEDAN, View())
    rates = {**rates_of(SEDAN), "heave_stiffness": 1.1 * SEDAN.rates.heave_stiffness}
    held = page.driver.execute_script(
        "const api = window.dash_component_api;"
        "return Object.fromEntries(arguments[0].map((g) => [g, api.getLayout(arguments[1][g]).props.figure]));",
        list(FIGURE_GROUPS),
        {group: ids.figure(group) for group in FIGURE_GROUPS},
    )
    outputs = [
        *({"id": ids.figure(group), "property": "figure@1a2b"} for group in FIGURE_GROUPS),
        {"id": ids.DESIGN, "property": "data@1a2b"},
        {"id": ids.DESIGN_STATUS, "property": "children@1a2b"},
        {"id": ids.DESIGN_STATUS, "property": "className@1a2b"},
    ]
    if order == "reversed":
        outputs = outputs[::-1]
    answer = js(page, CALL_AS_RENDERER, callback_args(model, rates, {"at": 1}), [ids.PAGE_DRAWN], outputs, PAGE_DRAWING)
    expected = design_patches(page, model, rates, held)["patches"]
    assert len(answer) == len(outputs)
    for output, value in zip(outputs, answer, strict=True):
        prop = output["property"].split("@")[0]
        if prop == "figure":
            assert value == expected[output["id"]["name"]], output
        elif prop == "data":
            assert value["modal_rates"] == rates
        elif prop == "children":
            assert value == "Design is stable."
        else:
            assert value == model["stable_status"]["class_name"]
    unchanged = js(
        page, CALL_AS_RENDERER, callback_args(model, rates_of(SEDAN)), [ids.LIVE_MODEL], outputs, PAGE_DRAWING, True
    )
    assert unchanged == [True] * len(outputs)


def test_the_page_hands_over_what_it_cannot_draw_as_the_server_would(page):
    model = model_of(SEDAN, View())
    cases = {
        "unstable": rates_of(UNSTABLE),
        "heave-pitch coupling at its limit": {
            **rates_of(SEDAN),
            "heave_pitch_stiffness": SEDAN.rates.coupling_limits()["heave_pitch_stiffness"],
        },
        "heave stiffness of zero": {**rates_of(SEDAN), "heave_stiffness": 0.0},
        "a rate that is not a number": {**rates_of(SEDAN), "roll_damping": None},
        "negative damping": {**rates_of(SEDAN), "warp_damping": -1.0},
        # a block a hair inside its limit, which the library measures against the stiffest
        # rate of the whole matrix (here 3e9 N/m) and refuses
        "roll-warp coupling within round-off of a stiff heave": {
            **rates_of(SEDAN),
            "heave_stiffness": 3e9,
            "roll_warp_stiffness": SEDAN.rates.coupling_limits()["roll_warp_stiffness"] - 0.0015,
        },
    }
    for name, rates in cases.items():
        assert design_patches(page, model, rates).get("problem"), name
    with pytest.raises(ValueError, match="smallest eigenvalue"):
        vm.ModalRates(**cases["roll-warp coupling within round-off of a stiff heave"])
    # Coupling the car symmetric fore/aft makes pitch due to heave no longer exactly zero: a
    # legend name ("≡ 0") changes, which only a whole figure redraws.
    now_coupled = {**rates_of(FORE_AFT_SYMMETRIC), "heave_pitch_stiffness": 20e3}
    result = design_patches(page, model_of(FORE_AFT_SYMMETRIC, View()), now_coupled)
    assert "exactly zero" in result["problem"]


def test_a_symmetric_car_keeps_its_exact_zeros_through_the_page(page):
    """Pitch and fore/aft transfer due to road heave are exactly zero on a car symmetric fore
    and aft: summed from the rate terms in the page they must stay round-off over a wide band,
    or every move would be handed to the server for a legend that does not change."""
    view = View(f_min_hz=0.01, f_max_hz=1000.0)
    model = model_of(FORE_AFT_SYMMETRIC, view)
    assert model["figures"]["transfer"]["traces"][0]["exact_zero"]
    rates = rates_of(FORE_AFT_SYMMETRIC)
    for name, factor in (("heave_stiffness", 1.3), ("pitch_damping", 0.5), ("roll_warp_stiffness", 0.0)):
        result = design_patches(page, model, {**rates, name: rates[name] * factor})
        assert "problem" not in result, (name, result.get("problem"))


def test_the_page_draws_only_designs_the_library_accepts(page):
    """Random designs near the limits of every check: whatever the page would draw, the
    library builds (the page's checks are the stricter)."""
    rng = np.random.default_rng(11)
    specs = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}
    candidates = []
    for _ in range(300):
        # off the gap above 0 that no damper slider reaches (`usual_least_nonzero`, test_unit_slips)
        rates = {
            name: float(rng.uniform(max(spec.slider_min, spec.usual_least_nonzero), spec.slider_max))
            for name, spec in specs.items()
        }
        limits = {
            "heave_pitch_stiffness": np.sqrt(rates["heave_stiffness"] * rates["pitch_stiffness"]),
            "roll_warp_stiffness": np.sqrt(rates["roll_stiffness"] * rates["warp_stiffness"]),
            "heave_pitch_damping": np.sqrt(rates["heave_damping"] * rates["pitch_damping"]),
            "roll_warp_damping": np.sqrt(rates["roll_damping"] * rates["warp_damping"]),
        }
        for name, limit in limits.items():  # at a hair's breadth from the limit, or well inside
            fraction = 1 - 10.0 ** rng.uniform(-15, -1) if rng.random() < 0.3 else rng.uniform(0, 0.95)
            rates[name] = float(limit * rng.choice([-1, 1]) * fraction)
        if rng.random() < 0.2:
            rates[rng.choice(["heave_damping", "roll_damping"])] = 0.0
        candidates.append(rates)
    problems = js(
        page,
        "return arguments[1].map(r => lab.rateProblem(arguments[0], r));",
        model_of(SEDAN, View()),
        candidates,
    )
    drawn = 0
    for rates, problem in zip(candidates, problems, strict=True):
        if problem is None:
            vm.ModalRates(**rates)  # raises if the library refuses it
            drawn += 1
    assert 30 < drawn < len(candidates) - 30, drawn  # both outcomes were exercised


# --- the page ----------------------------------------------------------------------------------

SHARE_LINK = "const el = document.getElementById('share-link'); return el && el.value;"

RECORD_UPDATES = """
window.__updates = [];
const fetch0 = window.fetch;
window.fetch = function(resource, init) {
    if (String(resource).includes('_dash-update-component') && init && typeof init.body === 'string') {
        window.__updates.push(JSON.parse(init.body).output);
    }
    return fetch0.apply(this, arguments);
};
"""
"""Keep the output of every callback request the page posts from now on."""


def open_page(page, query: str = "") -> None:
    """Load the page afresh and wait for its first round of callbacks (the share link is
    written once the page has read its URL) and for its controls and figures."""
    page.driver.get(page.server_url + query.lstrip("/"))
    loaded = "return !!document.querySelector('[role=slider]') && !!document.querySelector('.js-plotly-plot');"
    until(lambda: page.driver.execute_script(loaded), TIMEOUT, msg="the page did not load")
    until(lambda: "?v=" in (page.driver.execute_script(SHARE_LINK) or ""), TIMEOUT, msg="the link was not written")


def open_sections(page) -> None:
    """Open the collapsed control sections (the vehicle's), so that their sliders take keys."""
    page.driver.execute_script("document.querySelectorAll('details').forEach(d => d.open = true);")


def choose_input_mode(page, mode: str) -> None:
    page.driver.find_element("xpath", f"//*[@id='{ids.INPUT_MODE}']//label[.//input[@value='{mode}']]").click()


def updates_posted(page) -> list[str]:
    """Which server callbacks the page has asked for since RECORD_UPDATES: "update_plots", "modes"
    (the read-outs), "link", or the output itself (one request may serve several: the read-outs
    and the link go together)."""
    names = {ids.LIVE_MODEL: "update_plots", ids.MODES_TABLE: "modes", ids.SHARE_LINK: "link"}
    posted = []
    for output in page.driver.execute_script("return window.__updates;"):
        posted += [name for key, name in names.items() if f"{key}." in output] or [output]
    return posted


def body_trace(page, index: int) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) of trace `index` of the body figure as drawn; empty if it is not drawn."""
    trace = page.driver.execute_script(
        "const el = document.getElementById(arguments[0]); const gd = el && el.querySelector('.js-plotly-plot');"
        "const t = gd && gd._fullData && gd._fullData[arguments[1]];"
        "return t ? {x: Array.from(t.x || []), y: Array.from(t.y || [])} : {x: [], y: []};",
        json.dumps(ids.figure("body"), sort_keys=True, separators=(",", ":")),
        index,
    )
    return as_float(trace["x"]), as_float(trace["y"])


def body_heave(page) -> tuple[np.ndarray, np.ndarray]:
    """The body figure's first trace: body heave (due to road heave in the default view)."""
    return body_trace(page, 0)


def status(page) -> str:
    script = "const el = document.getElementById(arguments[0]); return el && el.innerText;"
    text = page.driver.execute_script(script, ids.DESIGN_STATUS)
    return text or ""


def number_box(page, name: str):
    element_id = json.dumps(ids.box(ids.RATE, name), sort_keys=True, separators=(",", ":"))
    return page.driver.execute_script("return document.getElementById(arguments[0]);", element_id)


def slider_handle(page, name: str, kind: str = ids.RATE):
    """The handle of the slider of `name`, a control of type `kind` (arrow, Home and End keys
    move it), once it is drawn: the page draws its sliders in more than one render, the last
    ones after its first plot on a busy machine."""
    element_id = json.dumps(ids.control(kind, name), sort_keys=True, separators=(",", ":"))
    find = "const el = document.getElementById(arguments[0]); return el && el.querySelector('[role=slider]');"
    until(lambda: page.driver.execute_script(find, element_id), TIMEOUT, msg=f"the slider of {name} was not drawn")
    return page.driver.execute_script(find, element_id)


def type_value(page, name: str, value: float) -> None:
    box = number_box(page, name)
    box.send_keys(Keys.CONTROL, "a")
    box.send_keys(repr(float(value)), Keys.ENTER)


def test_a_move_is_drawn_with_no_update_request_and_hands_over_what_it_must(page):
    open_page(page)
    page.driver.execute_script(RECORD_UPDATES)
    before = body_heave(page)
    slider = slider_handle(page, "heave_stiffness")
    slider.send_keys(Keys.ARROW_RIGHT)
    until(lambda: not np.array_equal(body_heave(page)[1], before[1]), TIMEOUT, msg="the move was not drawn")
    x, y = body_heave(page)
    moved = float(slider.get_attribute("aria-valuenow"))
    design = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_stiffness=moved))
    expected = np.abs(vm.frequency_response(design.vehicle, design.suspension, x)["body_heave", "heave"])
    np.testing.assert_allclose(y, expected, rtol=1e-9)
    # Drawn in the page: what the server is asked after the move is the read-outs and the link.
    until(lambda: {"modes", "link"} <= set(updates_posted(page)), TIMEOUT, msg="the read-outs and link did not follow")
    assert "update_plots" not in updates_posted(page)
    assert status(page) == "Design is stable."

    # A design the library refuses: the heave-pitch coupling at the top of its slider, then
    # the heave rate at the bottom of its own, which shrinks the coupling's limit below it.
    # Handed to the server, which says why; the curves stay.
    slider_handle(page, "heave_pitch_stiffness").send_keys(Keys.END)
    until(lambda: not np.array_equal(body_heave(page)[1], y), TIMEOUT, msg="the coupling's move was not drawn")
    drawn = body_heave(page)
    slider_handle(page, "heave_stiffness").send_keys(Keys.HOME)
    until(lambda: status(page).startswith("Not applied: "), TIMEOUT, msg="no message for a design refused")
    assert "positive definite" in status(page)
    assert np.array_equal(body_heave(page)[1], drawn[1], equal_nan=True)

    # An unstable design (from a link: the slider cannot go below zero) is drawn by the server,
    # its figures empty; moving back to a stable one, the page hands the move over once (it
    # has no live model of an unstable design), and then draws again by itself.
    open_page(page, design_to_query(UNSTABLE, View()))
    until(lambda: "unstable" in status(page), TIMEOUT, msg="an unstable design was not reported")
    until(lambda: body_heave(page)[0].size == 0, TIMEOUT, msg="an unstable design still shows curves")
    type_value(page, "heave_absolute_damping", 0)
    until(lambda: status(page) == "Design is stable.", TIMEOUT, msg="the design did not come back")
    until(lambda: body_heave(page)[0].size > 100, TIMEOUT, msg="the curves did not come back")
    assert page.get_logs() == []


def body_title(page) -> str:
    return page.driver.execute_script(
        "const el = document.getElementById(arguments[0]); const gd = el && el.querySelector('.js-plotly-plot');"
        "return gd && gd.layout && gd.layout.title ? gd.layout.title.text : '';",
        json.dumps(ids.figure("body"), sort_keys=True, separators=(",", ":")),
    )


def test_a_view_changed_while_the_design_is_refused_is_drawn_once_it_is_not(page):
    """The server keeps the figures of a design it refuses; a view change then is refused too.
    Back to a design it accepts, the page must not patch the figures of the old view: the move
    goes to the server, which draws the new view."""
    open_page(page)
    held = float(slider_handle(page, "heave_stiffness").get_attribute("aria-valuenow"))
    slider_handle(page, "heave_pitch_stiffness").send_keys(Keys.END)
    slider_handle(page, "heave_stiffness").send_keys(Keys.HOME)
    until(lambda: status(page).startswith("Not applied: "), TIMEOUT, msg="the design was not refused")
    choose_input_mode(page, "roll")
    until(lambda: "road roll" not in body_title(page) and status(page).startswith("Not applied"), TIMEOUT)
    type_value(page, "heave_stiffness", held)
    until(lambda: status(page) == "Design is stable.", TIMEOUT, msg="the design did not come back")
    until(lambda: "road roll" in body_title(page), TIMEOUT, msg="the figures still show the old view")
    assert page.get_logs() == []


def test_a_vehicle_move_is_drawn_by_the_page_from_the_servers_model(page):
    """A vehicle slider's move asks the server for the new vehicle's live model only (the
    labels stay), and the page draws the curves from it: the library's for the new car."""
    open_page(page)
    open_sections(page)
    page.driver.execute_script(RECORD_UPDATES)
    before = body_heave(page)
    handle = slider_handle(page, "sprung_mass", ids.VEHICLE)
    handle.send_keys(Keys.ARROW_RIGHT)
    until(lambda: not np.array_equal(body_heave(page)[1], before[1]), TIMEOUT, msg="the move was not drawn")
    mass = float(handle.get_attribute("aria-valuenow"))
    assert mass != SEDAN.vehicle.sprung_mass
    vehicle = dataclasses.replace(SEDAN.vehicle, sprung_mass=mass)
    x, y = body_heave(page)
    expected = np.abs(vm.frequency_response(vehicle, SEDAN.suspension, x)["body_heave", "heave"])
    np.testing.assert_allclose(y, expected, rtol=1e-9)
    np.testing.assert_allclose(
        x, full_car_results(Design(vehicle, SEDAN.rates), 0.1, 100.0).response.freq_hz, rtol=1e-9
    )
    until(lambda: {"modes", "link"} <= set(updates_posted(page)), TIMEOUT, msg="the read-outs and link did not follow")
    assert updates_posted(page).count("update_plots") == 1
    assert f"sprung_mass={mass!r}" in page.driver.execute_script(SHARE_LINK)
    assert status(page) == "Design is stable."
    assert page.get_logs() == []


def test_a_vehicle_move_onto_figures_the_server_kept_is_drawn_whole(page):
    """A car too short for its driver's seat is refused, and a view change then too, so the
    figures shown are still of the old view. Lengthening the car again is a vehicle move that
    keeps every label, but the page must not patch those figures from the new view's model:
    it hands the move back, and the server draws the new view."""
    open_page(page)
    open_sections(page)
    slider_handle(page, "driver_x", ids.VEHICLE).send_keys(Keys.END)  # the seat forward, 1.5 m
    slider_handle(page, "cg_to_front", ids.VEHICLE).send_keys(Keys.HOME)
    until(lambda: status(page) == "Design is stable.", TIMEOUT)
    slider_handle(page, "cg_to_rear", ids.VEHICLE).send_keys(Keys.HOME)  # wheelbase 1.2 m: no seat at 1.5 m
    until(lambda: status(page).startswith("Not applied: "), TIMEOUT, msg="the seat off the car was not refused")
    assert "driver_x" in status(page)
    choose_input_mode(page, "roll")
    until(lambda: "road roll" not in body_title(page) and status(page).startswith("Not applied"), TIMEOUT)
    slider_handle(page, "cg_to_rear", ids.VEHICLE).send_keys(Keys.END)
    until(lambda: status(page) == "Design is stable.", TIMEOUT, msg="the design did not come back")
    until(lambda: "road roll" in body_title(page), TIMEOUT, msg="the figures still show the old view")
    assert page.get_logs() == []


DELAY_ANSWERS = """
const [changed, delayMs] = arguments;
const fetch0 = window.fetch;
window.fetch = function(resource, init) {
    const body = init && typeof init.body === 'string' ? init.body : '';
    const slow = body && JSON.parse(body).changedPropIds.some(p => p.startsWith(changed));
    const answer = fetch0.apply(this, arguments);
    return slow ? answer.then(r => new Promise(resolve => setTimeout(() => resolve(r), delayMs))) : answer;
};
"""
"""Hold back the answers to requests set off by a prop id starting with arguments[0], as a slow
network would: the renderer then drops an answer that a newer request overtakes."""


def test_a_vehicle_move_overtaking_a_redraw_in_flight_ends_with_the_servers_figures(page):
    """A view change whose whole figures are still on their way, overtaken by a vehicle move:
    the renderer drops the older answer, so the figures shown are still of the old view and
    the vehicle move's model (of the new view) must not be drawn onto them. Then two vehicle
    moves in quick succession, the first answer held back: the second is not lost."""
    open_page(page)
    open_sections(page)
    page.driver.execute_script(DELAY_ANSWERS, ids.INPUT_MODE, 1500)
    choose_input_mode(page, "roll")
    mass = slider_handle(page, "sprung_mass", ids.VEHICLE)
    mass.send_keys(Keys.ARROW_RIGHT)
    until(lambda: "road roll" in body_title(page), TIMEOUT, msg="the figures still show the old view")
    until(lambda: status(page) == "Design is stable.", TIMEOUT)

    page.driver.execute_script(DELAY_ANSWERS, '{"name":"sprung_mass"', 800)
    mass.send_keys(Keys.ARROW_RIGHT)
    mass.send_keys(Keys.ARROW_RIGHT)
    final = float(mass.get_attribute("aria-valuenow"))
    vehicle = dataclasses.replace(SEDAN.vehicle, sprung_mass=final)
    design = Design(vehicle, SEDAN.rates)

    def shows_final() -> bool:
        x, y = body_trace(page, 2)  # body roll due to road roll
        if x.size == 0:
            return False
        expected = np.abs(vm.frequency_response(vehicle, design.suspension, x)["body_roll", "roll"])
        return bool(np.allclose(y, expected, rtol=1e-9))

    until(shows_final, TIMEOUT, msg="the last vehicle move was not drawn")
    assert "road roll" in body_title(page)
    assert page.get_logs() == []


def figure_trace(page, group: str, index: int) -> tuple[np.ndarray, np.ndarray, str]:
    """(x, y, meta) of trace `index` of figure `group` as drawn; empty if it is not drawn."""
    trace = page.driver.execute_script(
        "const el = document.getElementById(arguments[0]); const gd = el && el.querySelector('.js-plotly-plot');"
        "const t = gd && gd._fullData && gd._fullData[arguments[1]];"
        "return t ? {x: Array.from(t.x || []), y: Array.from(t.y || []), meta: t.meta} : {x: [], y: [], meta: ''};",
        json.dumps(ids.figure(group), sort_keys=True, separators=(",", ":")),
        index,
    )
    return as_float(trace["x"]), as_float(trace["y"]), trace["meta"]


def library_magnitude(design: Design, meta: str, freq_hz: np.ndarray) -> np.ndarray:
    """|output / input| of the library for the channel a trace's meta names (figures.trace_meta:
    group/design/row/output/input/quantity), at `freq_hz`."""
    _group, _design, _row, output, input_, quantity = meta.split("/")
    assert quantity == "magnitude", meta
    return np.abs(vm.frequency_response(design.vehicle, design.suspension, freq_hz)[output, input_])


def mouse(page, kind: str, x: float, y: float) -> None:
    """A real mouse event (CDP Input.dispatchMouseEvent), left button held but on release."""
    event = {"type": kind, "x": x, "y": y, "button": "left", "buttons": 0 if kind == "mouseReleased" else 1}
    page.driver.execute_cdp_cmd("Input.dispatchMouseEvent", {**event, "clickCount": 1})


COUNT_REDRAWS = """
window.__redraws = 0;
const gd = document.getElementById(arguments[0]).querySelector('.js-plotly-plot');
gd.on('plotly_animated', () => { window.__redraws += 1; });
"""


def test_a_drag_redraws_as_it_goes_and_leaves_the_dragged_design_in_every_store(page):
    """Drag the heave stiffness with the mouse: the body figure redraws during the drag, not
    only at its end; once the pointer is up the curves are the library's for the slider's final
    value; the read-outs follow once (not per redraw). Then what the page's stores hold is the
    dragged design: the suspension tab, hidden during the drag, opens on its curves (its figure
    store was patched too), and pinning the baseline (which reads the design store) draws the
    dragged design as the baseline, on the server's whole figures."""
    open_page(page)
    page.driver.execute_script(RECORD_UPDATES)
    page.driver.execute_script(COUNT_REDRAWS, json.dumps(ids.figure("body"), sort_keys=True, separators=(",", ":")))
    handle = slider_handle(page, "heave_stiffness")
    x0, y0, width = page.driver.execute_script(
        "const h = arguments[0].getBoundingClientRect();"
        "const t = arguments[0].closest('.param-slider').getBoundingClientRect();"
        "return [h.x + h.width / 2, h.y + h.height / 2, t.width];",
        handle,
    )
    mouse(page, "mousePressed", x0, y0)
    for step in range(1, 31):
        mouse(page, "mouseMoved", x0 + width / 4 * step / 30, y0)
    mouse(page, "mouseReleased", x0 + width / 4, y0)
    dragged = float(handle.get_attribute("aria-valuenow"))
    assert dragged > SEDAN.rates.heave_stiffness
    design = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_stiffness=dragged))

    def drawn_as_dragged() -> bool:
        x, y, meta = figure_trace(page, "body", 0)
        return x.size > 0 and np.allclose(y, library_magnitude(design, meta, x), rtol=1e-9)

    until(drawn_as_dragged, TIMEOUT, msg="the final value of the drag was not drawn")
    assert page.driver.execute_script("return window.__redraws;") >= 3, "the drag was not drawn as it went"
    until(lambda: {"modes", "link"} <= set(updates_posted(page)), TIMEOUT, msg="the read-outs did not follow")
    assert "update_plots" not in updates_posted(page)
    assert updates_posted(page).count("modes") <= 2, "the read-outs followed every redraw of the drag"

    assert figure_trace(page, "suspension", 0)[0].size == 0, "a hidden tab's figure is drawn (Plotly redraws it)"
    page.driver.find_element("id", ids.plot_tab("suspension")).click()
    until(lambda: figure_trace(page, "suspension", 0)[0].size > 0, TIMEOUT, msg="the suspension tab did not open")
    x, y, meta = figure_trace(page, "suspension", 0)
    np.testing.assert_allclose(y, library_magnitude(design, meta, x), rtol=1e-9)
    page.driver.find_element("id", ids.plot_tab("body")).click()

    page.driver.find_element("id", ids.PIN_BASELINE).click()

    def baseline_trace():
        for index in range(40):
            x, y, meta = figure_trace(page, "body", index)
            if meta.startswith("body/baseline/") and meta.endswith("/magnitude"):
                return x, y, meta
        return None

    until(lambda: baseline_trace() is not None, TIMEOUT, msg="no baseline was drawn")
    x, y, meta = baseline_trace()
    np.testing.assert_allclose(y, library_magnitude(design, meta, x), rtol=1e-9)
    assert page.get_logs() == []


WATCH_REDRAWS = """
// Every redraw event of each figure on screen, and whether anything in the figure changed
// since its previous one (a MutationObserver; not the figure's own element, whose class
// dcc.Graph toggles around each Plotly call).
window.__events = [];
for (const group of arguments[0]) {
    const root = document.getElementById(JSON.stringify({name: group, type: 'figure'}));
    const gd = root && root.querySelector('.js-plotly-plot');
    if (!gd) { continue; } // a hidden tab's
    let changed = false;
    const inside = (records) => records.some((record) => record.target !== gd);
    const observer = new MutationObserver((records) => { changed = changed || inside(records); });
    observer.observe(gd, {subtree: true, childList: true, attributes: true, characterData: true});
    for (const event of ['plotly_afterplot', 'plotly_animated']) {
        gd.on(event, () => {
            changed = changed || inside(observer.takeRecords());
            window.__events.push({group: group, event: event, changed: changed});
            changed = false;
        });
    }
}
"""

HELD = """
const api = window.dash_component_api;
const figure = api.getLayout(arguments[0]).props.figure;
return {data: figure.data.map((t) => ({meta: t.meta, x: t.x, y: t.y})), key: figure.layout.datarevision};
"""


def held_figure(page, group: str) -> dict:
    """The figure Dash holds for `group` (what the exports, the report and the next patch start
    from): each trace's meta, x and y, and its key."""
    return page.driver.execute_script(HELD, ids.figure(group))


def held_value(page, kind: str, name: str):
    script = "return window.dash_component_api.getLayout(arguments[0]).props.value;"
    return page.driver.execute_script(script, ids.control(kind, name))


def held_design(page) -> dict:
    return page.driver.execute_script(
        "return window.dash_component_api.getLayout(arguments[0]).props.data;", ids.DESIGN
    )


def screen_key(page, group: str):
    script = (
        "const gd = document.getElementById(arguments[0]).querySelector('.js-plotly-plot');"
        "return gd._fullLayout.datarevision === undefined ? null : gd._fullLayout.datarevision;"
    )
    return page.driver.execute_script(script, json.dumps(ids.figure(group), sort_keys=True, separators=(",", ":")))


def holds_library_curves(page, design: Design) -> bool:
    """Whether every figure Dash holds (the open tab's and the hidden ones) has, on each current
    magnitude trace, the library's curve of `design`."""
    for group in FIGURE_GROUPS:
        for trace in held_figure(page, group)["data"]:
            meta = trace["meta"] or ""
            if "/current/" not in meta or not meta.endswith("/magnitude"):
                continue
            x, y = as_float(trace["x"]), as_float(trace["y"])
            finite = ~np.isnan(y)
            if x.size == 0 or not np.allclose(y[finite], library_magnitude(design, meta, x)[finite], rtol=1e-9):
                return False
    return True


def test_a_drag_ends_with_dash_holding_the_curves_the_page_drew(page):
    """Drag the pitch damping with the mouse. While the pointer is down, Dash still holds the
    value from before the drag (it gets the value when the drag ends), but the figures on screen
    follow the handle, and so does its box. Let go, and the figures Dash holds (what an export,
    the report and the next patch start from; the hidden tabs' too), the design store and the
    link are the library's for the final value; the figures on screen carry the key of the
    curves Dash holds, and dcc.Graph's redraw of them changed nothing on screen. No request
    asks the server to draw."""
    open_page(page)
    slider_handle(page, "heave_stiffness").send_keys(Keys.ARROW_RIGHT)  # a first hand-over, after loading
    until(lambda: held_design(page)["modal_rates"]["heave_stiffness"] != SEDAN.rates.heave_stiffness, TIMEOUT)
    page.driver.execute_script(RECORD_UPDATES)
    start = float(held_value(page, ids.RATE, "pitch_damping"))
    handle = slider_handle(page, "pitch_damping")
    x0, y0, width = page.driver.execute_script(
        "arguments[0].scrollIntoView({block: 'center'});"
        "const h = arguments[0].getBoundingClientRect();"
        "const t = arguments[0].closest('.param-slider').getBoundingClientRect();"
        "return [h.x + h.width / 2, h.y + h.height / 2, t.width];",
        handle,
    )
    page.driver.execute_script(WATCH_REDRAWS, list(FIGURE_GROUPS))
    before = body_heave(page)[1]
    mouse(page, "mousePressed", x0, y0)
    for step in range(1, 21):
        mouse(page, "mouseMoved", x0 + width / 5 * step / 20, y0)
    dragging = float(handle.get_attribute("aria-valuenow"))
    assert dragging > start
    assert held_value(page, ids.RATE, "pitch_damping") == start, "Dash got the value before the drag ended"
    until(
        lambda: not np.array_equal(body_heave(page)[1], before, equal_nan=True), TIMEOUT, msg="the drag was not drawn"
    )
    box = number_box(page, "pitch_damping").get_attribute("value")
    assert box == js(page, "return lab.boxText(arguments[0], '');", dragging), "the box did not follow the handle"
    mouse(page, "mouseReleased", x0 + width / 5, y0)
    final = float(handle.get_attribute("aria-valuenow"))
    design = Design(SEDAN.vehicle, dataclasses.replace(held_rates(page), pitch_damping=final))

    until(
        lambda: held_design(page)["modal_rates"]["pitch_damping"] == final, TIMEOUT, msg="Dash was not handed the drag"
    )
    assert held_value(page, ids.RATE, "pitch_damping") == final
    until(lambda: holds_library_curves(page, design), TIMEOUT, msg="the figures Dash holds are not the final value's")
    for group in ("body", "driver"):  # the open tab's
        assert screen_key(page, group) == held_figure(page, group)["key"] is not None, group
    until(lambda: f"pitch_damping={final!r}" in page.driver.execute_script(SHARE_LINK), TIMEOUT, msg="no link")
    # The page draws the curves as the drag goes, on the y axes drawn before it; dcc.Graph then
    # draws the figures Dash holds: nothing on screen changes, but a y range the drag moved.
    start_design = Design(SEDAN.vehicle, dataclasses.replace(design.rates, pitch_damping=start))
    events = page.driver.execute_script("return window.__events;")
    for group in ("body", "driver"):
        mine = [e for e in events if e["group"] == group]
        assert [e for e in mine if e["event"] == "plotly_animated" and e["changed"]], f"{group}: not drawn as it went"
        last = max(i for i, e in enumerate(mine) if e["event"] == "plotly_animated")
        after = mine[last + 1 :]
        assert after and all(e["event"] == "plotly_afterplot" for e in after), (group, after)
        moved = y_ranges_of(start_design, group) != y_ranges_of(design, group)
        assert any(e["changed"] for e in after) == moved, (group, moved, after)
    assert "update_plots" not in updates_posted(page)
    assert page.get_logs() == []


def y_ranges_of(design: Design, group: str) -> dict:
    """The y ranges the server draws figure `group` of `design` with, in the default view."""
    layout = full_car_figures(design, View())[group]["layout"]
    return {
        axis: list(value["range"]) for axis, value in layout.items() if axis.startswith("yaxis") and "range" in value
    }


def held_rates(page) -> vm.ModalRates:
    return vm.ModalRates(**held_design(page)["modal_rates"])


def test_key_presses_are_handed_to_dash_as_drawn(page):
    """Arrow keys on a rate slider: each press drawn by the page; the figures and the design
    Dash holds end at the last press's value, the library's curves."""
    open_page(page)
    handle = slider_handle(page, "roll_damping")
    for _ in range(3):
        handle.send_keys(Keys.ARROW_LEFT)
    final = float(handle.get_attribute("aria-valuenow"))
    assert final < SEDAN.rates.roll_damping
    design = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, roll_damping=final))
    until(
        lambda: held_design(page)["modal_rates"]["roll_damping"] == final, TIMEOUT, msg="Dash was not handed the keys"
    )
    until(lambda: holds_library_curves(page, design), TIMEOUT, msg="the figures Dash holds are not the last press's")
    assert screen_key(page, "body") == held_figure(page, "body")["key"] is not None
    x, y = body_heave(page)
    np.testing.assert_allclose(y, library_magnitude(design, "body/current/0/body_heave/heave/magnitude", x), rtol=1e-9)
    assert page.get_logs() == []


RESOLVED_LAYOUT = """
// The layout as Plotly resolves it for `figure` (drawn off screen): every attribute but
// Plotly's own (_...), functions and the template itself.
const [figure] = arguments;
const div = document.createElement('div');
div.style.width = '700px';
document.body.appendChild(div);
const clean = (value) => {
    if (Array.isArray(value)) { return value.map(clean); }
    if (!value || typeof value !== 'object') { return value; }
    const out = {};
    for (const key of Object.keys(value).sort()) {
        if (key.startsWith('_') || key === 'template' || typeof value[key] === 'function') { continue; }
        out[key] = clean(value[key]);
    }
    return out;
};
return Plotly.newPlot(div, figure.data, figure.layout).then(() => {
    const resolved = clean(div._fullLayout);
    Plotly.purge(div);
    div.remove();
    return resolved;
});
"""


def test_the_theme_written_in_draws_as_the_template_does(page):
    """The full car's figures carry their theme written in (theme.with_theme; a template would
    make every Plotly.react of them a whole redraw): Plotly resolves such a figure's layout
    exactly as it resolves the same layout with the theme's template."""
    from components.page.theme import AXIS_STYLE, TEMPLATE, THEME_LAYOUT, with_theme

    open_page(page)  # Plotly, which the page loads with its first graph
    # as Dash sends it (plotly.io.to_json would add plotly.py's default template)
    sent = wire_figure(full_car_figures(SKYHOOK, View(show_phase=True))["body"])
    figure = json.loads(json.dumps(sent, cls=plotly.utils.PlotlyJSONEncoder))
    assert "template" not in figure["layout"]
    bare = {key: value for key, value in figure["layout"].items() if key not in THEME_LAYOUT}
    for name in [key for key in bare if key.startswith(("xaxis", "yaxis"))]:
        bare[name] = {key: value for key, value in bare[name].items() if key not in AXIS_STYLE}
    themed = {**figure, "layout": with_theme(bare)}
    templated = {**figure, "layout": {**bare, "template": TEMPLATE.to_plotly_json()}}
    assert themed["layout"] == figure["layout"]  # what the server sends
    drawn = page.driver.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        f"const draw = (figure) => (function () {{ {RESOLVED_LAYOUT} }}).call(null, figure);"
        "Promise.all([draw(arguments[0]), draw(arguments[1])]).then(done);",
        themed,
        templated,
    )
    differ = {
        (key, sub): (drawn[0][key].get(sub), drawn[1][key].get(sub))
        for key in drawn[0]
        if isinstance(drawn[0][key], dict) and drawn[0][key] != drawn[1].get(key)
        for sub in set(drawn[0][key]) | set(drawn[1][key])
        if drawn[0][key].get(sub) != drawn[1][key].get(sub)
    }
    assert drawn[0] == drawn[1], differ
    assert drawn[0]["xaxis"]["gridcolor"] == AXIS_STYLE["gridcolor"] == drawn[1]["yaxis2"]["gridcolor"]
