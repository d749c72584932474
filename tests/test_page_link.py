"""The page link (components/page/link.py, page/link_callbacks.py): everything on screen, restored."""

from __future__ import annotations

import dataclasses
import urllib.parse

import pytest
from dash import no_update
from dash.exceptions import PreventUpdate
from test_callbacks import SEDAN, SKYHOOK, load, shuffled_ids, split_load, view_controls, with_trigger

import vehicle_model as vm
from components.full_car.settings import FULL_CAR_PRESETS
from components.page import ids, link_callbacks
from components.page.design import Design, DesignFormatError, View, design_from_dict, design_to_query
from components.page.inputs import view_to_controls
from components.page.link import PageState, RoadSettings, page_from_query, page_to_query
from components.page.presentation import presentation_value
from components.quarter_car.settings import DEFAULT_QUARTER_CAR, QUARTER_CAR_PRESETS
from components.time.settings import NUMBER_CONTROLS, TimeSettings

QUARTER_IDS = shuffled_ids(ids.QUARTER, vm.QuarterCar)
TIME_IDS = [ids.control(ids.TIME, name) for name in TimeSettings().to_dict() if name not in NUMBER_CONTROLS]
TIME_BOX_IDS = [ids.box(ids.TIME, name) for name in NUMBER_CONTROLS]
OVERLAY_NAMES = tuple(FULL_CAR_PRESETS)
QUARTER_OVERLAY_NAMES = tuple(QUARTER_CAR_PRESETS)
EVERYTHING = PageState(
    design=SKYHOOK,
    view=View("roll", "db", True, 0.2, 50.0, "fraction"),
    baseline=Design(SKYHOOK.vehicle, dataclasses.replace(SKYHOOK.rates, heave_damping=1234.5)),
    overlays=("sedan", "sedan_warp_damped"),
    tab="road",
    plot_tab="tires",
    road=RoadSettings("E", 57.5, "independent", "roll_absolute_damping"),
    quarter_car=dataclasses.replace(DEFAULT_QUARTER_CAR, absolute_damping=2345.6, tire_rate=2.5e6),
    quarter_view=View("heave", "db", True, 10**-0.5, 10**1.5),
    quarter_baseline=dataclasses.replace(DEFAULT_QUARTER_CAR, damping=1234.5),
    quarter_overlays=tuple(QUARTER_CAR_PRESETS)[:2],
    presenting=True,
)
"""A page with every part of the link away from its default."""


def test_the_link_restores_everything_on_the_page():
    state, missing = page_from_query(page_to_query(EVERYTHING), OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)
    assert state == EVERYTHING and missing == []


def test_a_baseline_is_carried_by_its_differences_from_the_design():
    query = dict(urllib.parse.parse_qsl(page_to_query(EVERYTHING).lstrip("?")))
    assert query["baseline"] == "1" and query["b.heave_damping"] == "1234.5"
    assert [key for key in query if key.startswith("b.")] == ["b.heave_damping"]
    same = dataclasses.replace(EVERYTHING, baseline=EVERYTHING.design)
    assert page_from_query(page_to_query(same), OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)[0].baseline == EVERYTHING.design


def test_a_link_of_the_design_and_view_alone_still_opens():
    """Links written before the page link carried more: the rest is the page's default."""
    state, missing = page_from_query(design_to_query(SKYHOOK, View("pitch")), OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)
    assert state == PageState(design=SKYHOOK, view=View("pitch")) and missing == []


def test_a_link_that_leaves_design_fields_out_names_them():
    state, missing = page_from_query("?heave_stiffness=50000&tab=quarter", OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)
    assert state.design.rates.heave_stiffness == 50000.0 and state.tab == "quarter"
    assert "sprung_mass" in missing and "heave_stiffness" not in missing
    assert len(missing) == len(dataclasses.fields(vm.Vehicle)) + len(dataclasses.fields(vm.ModalRates)) - 1


@pytest.mark.parametrize(
    ("search", "names"),
    [
        ("?tab=garage", ["'tab'", "full, quarter, road", "'garage'"]),
        ("?plots=wheels", ["'plots'", "'wheels'"]),
        ("?overlays=sedan,hovercraft", ["'overlays'", "'hovercraft'"]),
        ("?baseline=yes", ["'baseline'", "'yes'"]),
        ("?b.heave_damping=100", ["baseline values", "baseline=1"]),
        ("?baseline=1&b.heave_damping=-1", ["baseline", "heave_damping"]),
        ("?baseline=1&b.colour=red", ["b.colour"]),
        ("?road=Z", ["'road'", "'Z'"]),
        ("?present=yes", ["'present'", "'yes'"]),
        ("?speed=fast", ["'speed'", "'fast'"]),
        ("?speed=900", ["'speed'"]),
        ("?coherence=some", ["'coherence'"]),
        ("?sweep=colour", ["'sweep'"]),
        ("?q.damping=-3", ["quarter car", "damping"]),
        ("?q.colour=red", ["q.colour"]),
        ("?tab=road&tab=full", ["tab", "more than once"]),
        ("?qscale=loud", ["scale", "'loud'"]),
        ("?qfmin=0.001", ["frequency range"]),
        ("?qoverlays=bicycle", ["'qoverlays'", "'bicycle'"]),
        ("?qbaseline=2", ["'qbaseline'"]),
        ("?qb.damping=100", ["qb.", "qbaseline=1"]),
        ("?qbaseline=1&qb.mass=3", ["qb.mass"]),
    ],
)
def test_a_bad_link_names_the_parameter_that_is_wrong(search, names):
    with pytest.raises(DesignFormatError) as error:
        page_from_query(search, OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)
    for name in names:
        assert name in str(error.value)


# --- the callbacks ----------------------------------------------------------------------------


def apply(search: str | None, applied=False) -> dict:
    return link_callbacks.apply_link(search, applied, QUARTER_IDS, TIME_IDS, TIME_BOX_IDS)


def controls_of(page: PageState) -> dict:
    road = page.road
    scale, phase, band = view_to_controls(page.quarter_view)[1:4]
    return {
        "quarter_baseline": dataclasses.asdict(page.quarter_baseline) if page.quarter_baseline else None,
        "quarter_overlays": list(page.quarter_overlays),
        "quarter_scale": scale,
        "quarter_phase": phase,
        "quarter_freq_range": band,
        "baseline": page.baseline.to_dict() if page.baseline else None,
        "overlays": list(page.overlays),
        "tab": page.tab,
        "plot_tab": page.plot_tab,
        "road_class": road.road_class,
        "speed_kmh": road.speed_kmh,
        "coherence": road.coherence,
        "sweep": road.sweep,
        "presenting": presentation_value(page.presenting),
    }


def quarter_values(car: vm.QuarterCar) -> list[float]:
    values = dataclasses.asdict(car)
    return [values[i["name"]] for i in QUARTER_IDS]


def write(page: PageState, applied=True, href: str | None = "", time_controls: tuple = ()) -> tuple[str, str]:
    """`write_link` for the page's controls; `time_controls`: the time tab's (values, ids, box
    texts, box ids), if any."""
    time = (
        dict(zip(("values", "control_ids", "box_texts", "box_ids"), time_controls, strict=True))
        if time_controls
        else {}
    )
    return link_callbacks.write_link(
        page.design.to_dict(),
        view_controls(page.view),
        applied,
        controls_of(page),
        quarter_values(page.quarter_car),
        QUARTER_IDS,
        href,
        time or None,
    )


def test_apply_link_puts_everything_where_the_page_keeps_it():
    out = apply(page_to_query(EVERYTHING))
    assert out["applied"] is True and out["message_class"] == "load-message ok"
    assert design_from_dict(out["pending"]["design"]) == SKYHOOK and out["pending"]["source"] == "link"
    assert View(**out["pending"]["view"]) == EVERYTHING.view
    assert design_from_dict(out["baseline"]) == EVERYTHING.baseline
    expected = controls_of(EVERYTHING)
    assert {key: out[key] for key in expected if key != "baseline"} == {
        k: v for k, v in expected.items() if k != "baseline"
    }
    assert out["quarter"] == quarter_values(EVERYTHING.quarter_car)
    assert all(
        low <= v <= high for low, v, high in zip(out["quarter_min"], out["quarter"], out["quarter_max"], strict=True)
    )


def test_apply_link_says_which_fields_a_link_left_out():
    out = apply("?heave_stiffness=50000")
    assert out["message"].startswith("Design restored from the link. The link does not give sprung_mass, ")
    assert "default design's" in out["message"] and out["message_class"] == "load-message warning"


@pytest.mark.parametrize(
    "search", ["?colour=red", "?sprung_mass=-1", "?input=yaw", "?v=2", "?tab=garage", "?tab=time&t.speed_kmh=-5"]
)
def test_a_bad_link_changes_nothing_and_keeps_the_address(search):
    out = apply(search)
    assert out["pending"] is no_update and out["baseline"] is no_update
    assert out["applied"] == link_callbacks.KEPT
    assert out["message"].startswith("The link could not be read: ") and "address is kept" in out["message"]
    # The page's first round does not overwrite the address, but the link box shows the page
    # (the default design); a change on the page writes both.
    trigger = [f"{ids.URL_APPLIED}.data", f"{ids.BASELINE}.data"]
    address, link = with_trigger(trigger, write, PageState(), link_callbacks.KEPT)
    assert address is no_update and link.endswith(page_to_query(PageState()))
    search_now, _ = with_trigger([f"{ids.TABS}.value"], write, PageState(tab="road"), link_callbacks.KEPT)
    assert "tab=road" in search_now


def test_apply_link_runs_once_and_waits_for_the_address():
    for applied in (True, link_callbacks.KEPT):
        with pytest.raises(PreventUpdate):
            apply(page_to_query(EVERYTHING), applied)
    with pytest.raises(PreventUpdate):
        apply(None)


def test_write_link_waits_until_the_link_was_read():
    with pytest.raises(PreventUpdate):
        write(EVERYTHING, applied=False)


def test_write_link_prefixes_the_address_and_parses_back():
    search, link = write(EVERYTHING, href="http://127.0.0.1:8050/?old=1")
    assert link == "http://127.0.0.1:8050/" + search
    assert page_from_query(search, OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)[0].design == EVERYTHING.design


def test_the_link_survives_the_round_trip_through_the_controls():
    """Sender's controls -> link -> receiver's controls -> link: the same page."""
    search, _ = write(EVERYTHING)
    out = apply(search)
    loaded = split_load(load(out["pending"]))
    design = Design.from_values(loaded["vehicle"], loaded["rates"])
    quarter = dict(zip([i["name"] for i in QUARTER_IDS], out["quarter"], strict=True))
    received = link_callbacks.write_link(
        design.to_dict(),
        loaded["view"],
        True,
        {key: out[key] for key in controls_of(EVERYTHING)},
        [quarter[i["name"]] for i in QUARTER_IDS],
        QUARTER_IDS,
        "",
    )
    assert received[0] == search


def test_every_frequency_slider_position_survives_the_link():
    for low in range(-20, 30):
        view_values = ["heave", "log", [], [round(low * 0.1, 10), 3.0], "N"]
        search, _ = link_callbacks.write_link(
            SEDAN.to_dict(),
            view_values,
            True,
            controls_of(PageState()),
            quarter_values(DEFAULT_QUARTER_CAR),
            QUARTER_IDS,
            "",
        )
        loaded = split_load(load(apply(search)["pending"]))
        assert loaded["view"][3] == view_values[3]
