"""The lesson steps as data, and the lessons bar's callbacks called as plain functions."""

from __future__ import annotations

import dataclasses
import re

import pytest
from dash import no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.settings import PLOT_TABS
from components.lessons import bar as lesson_bar
from components.lessons import steps as lesson_steps
from components.page import ids, payload
from components.page.design import DesignFormatError
from components.page.link import PageState, page_from_query, page_to_query
from components.page.tabs import TAB_IDS
from components.quarter_car.settings import QUARTER_FIELDS
from components.road.settings import DEFAULT_ROAD, make_road

QUARTER_IDS = [{"type": ids.QUARTER, "name": name} for name in QUARTER_FIELDS]
ROAD_CONTROLS = (DEFAULT_ROAD["road_class"], DEFAULT_ROAD["speed_kmh"], DEFAULT_ROAD["coherence"])


@pytest.mark.parametrize("lesson", lesson_steps.STEPS, ids=lambda s: s.title)
def test_a_step_says_what_to_look_at_in_two_to_four_sentences_without_a_number(lesson):
    assert not re.search(r"\d", lesson.text + lesson.title), "every number on the page comes from the model"
    sentences = [s for s in re.split(r"(?<=[.!?])\s+", lesson.text.strip()) if s]
    assert 2 <= len(sentences) <= 4


@pytest.mark.parametrize("lesson", lesson_steps.STEPS, ids=lambda s: s.title)
def test_a_step_names_designs_and_a_view_the_page_has(lesson):
    assert lesson.view.tab in TAB_IDS
    assert lesson.view.plot_tab in {value for value, _, _ in PLOT_TABS}
    assert lesson.view.input_mode in vm.MODAL_NAMES
    if lesson.quarter:
        assert isinstance(lesson.a.quarter_car(), vm.QuarterCar) and lesson.a != lesson.b
    else:
        assert vm.stability(lesson.a.full_car().vehicle, lesson.a.full_car().suspension).stable
        assert lesson.a.full_car() != lesson.b.full_car()


def test_rate_factors_multiply_the_presets_rates_after_the_absolute_damping_is_taken_from_its_donor():
    design = lesson_steps.LessonDesign(
        "sedan", {"heave_absolute_damping": 0.0, "roll_damping": 2.0}, absolute_damping_of="sedan_skyhook"
    ).full_car()
    sedan = vm.presets["sedan"].suspension.to_modal_rates()
    skyhook = vm.presets["sedan_skyhook"].suspension.to_modal_rates()
    assert design.rates.roll_damping == pytest.approx(2.0 * sedan.roll_damping)
    assert design.rates.heave_damping == sedan.heave_damping
    assert design.rates.heave_absolute_damping == 0.0
    assert design.rates.pitch_absolute_damping == skyhook.pitch_absolute_damping
    with pytest.raises(ValueError, match="lesson step = 7"):
        lesson_steps.step(7)


def test_opening_a_full_car_step_loads_a_as_the_design_and_b_as_the_baseline_in_its_view():
    lesson = lesson_steps.step(4)
    pending, baseline, tab, plot_tab, quarter, quarter_baseline, message, flipped = lesson_bar.open_step(4, QUARTER_IDS)
    assert flipped is False
    assert pending["source"] == "lesson" and pending["design"] == lesson.a.full_car().to_dict()
    assert pending["view"]["input_mode"] == "roll"
    assert baseline == lesson.b.full_car().to_dict()
    assert (tab, plot_tab) == ("full", "transfer")
    assert quarter == [no_update] * len(QUARTER_IDS) and quarter_baseline is no_update and message == ""


def test_opening_the_quarter_car_step_sets_its_controls_and_its_own_baseline():
    pending, baseline, tab, _, quarter, quarter_baseline, _, _ = lesson_bar.open_step(1, QUARTER_IDS)
    assert pending is no_update and baseline is no_update and tab == "quarter"
    a = vm.presets["quarter_car_skyhook"].quarter_car
    assert quarter == [getattr(a, name) for name in QUARTER_FIELDS]
    assert quarter_baseline == dataclasses.asdict(vm.presets["quarter_car_50"].quarter_car)


def test_next_and_previous_stop_at_the_ends(monkeypatch):
    def pressed(button, number):
        monkeypatch.setattr(lesson_bar, "ctx", type("Ctx", (), {"triggered_id": button})())
        return lesson_bar.step_by_button(1, 1, number)

    assert pressed(ids.LESSON_NEXT, None) == 1
    assert pressed(ids.LESSON_NEXT, 3) == 4
    assert pressed(ids.LESSON_PREV, 3) == 2
    for button, end in ((ids.LESSON_NEXT, len(lesson_steps.STEPS)), (ids.LESSON_PREV, 1)):
        with pytest.raises(PreventUpdate):
            pressed(button, end)
    with pytest.raises(payload.BadRequestPayload):
        pressed(ids.LESSON_NEXT, 99)


def test_flip_swaps_the_current_design_and_the_baseline():
    lesson = lesson_steps.step(3)
    a, b = lesson.a.full_car(), lesson.b.full_car()
    quarter = [getattr(vm.presets["quarter_car_25"].quarter_car, n) for n in QUARTER_FIELDS]
    pending, baseline, _, _, flipped = lesson_bar.flip_designs(
        1, "full", a.to_dict(), b.to_dict(), quarter, QUARTER_IDS, None, False, 3
    )
    assert pending["design"] == b.to_dict() and pending["view"] is None and baseline == a.to_dict()
    assert flipped is True  # step 3's own designs: the verdict goes on judging its A against its B
    assert (
        lesson_bar.flip_designs(1, "full", b.to_dict(), a.to_dict(), quarter, QUARTER_IDS, None, True, 3)[-1] is False
    )
    with pytest.raises(PreventUpdate):  # no baseline: nothing to flip
        lesson_bar.flip_designs(1, "full", a.to_dict(), None, quarter, QUARTER_IDS, None, False, 3)
    other = dataclasses.asdict(vm.presets["quarter_car_50"].quarter_car)
    _, _, values, quarter_baseline, flipped = lesson_bar.flip_designs(
        1, "quarter", a.to_dict(), None, quarter, QUARTER_IDS, other, False, 3
    )
    assert values == [other[n] for n in QUARTER_FIELDS]
    assert quarter_baseline == dict(zip(QUARTER_FIELDS, quarter, strict=True))
    assert flipped is lesson_bar.no_update  # the quarter cars are not step 3's designs
    assert lesson_bar.flip_designs(1, "quarter", a.to_dict(), None, quarter, QUARTER_IDS, other, False, 1)[-1] is True


def _table(panel) -> dict[str, str]:
    rows = panel[2].children[1].children
    return {row.children[0].children: row.children[1].children for row in rows}


@pytest.mark.parametrize("number", [2, 3, 5])
def test_the_verdict_panel_shows_the_librarys_numbers_for_the_designs_shown(number):
    lesson = lesson_steps.step(number)
    a, b = lesson.a.full_car(), lesson.b.full_car()
    panel, search_style = lesson_bar.show_verdict(
        number, None, b.to_dict(), [], None, False, *ROAD_CONTROLS, [], a.to_dict()
    )
    cars = (vm.Car(a.vehicle, a.suspension), vm.Car(b.vehicle, b.suspension))
    road = make_road(*ROAD_CONTROLS)
    expected = lesson.verdict(*cars, road) if lesson.uses_road else lesson.verdict(*cars)
    shown = _table(panel)
    assert shown == {n.label: lesson_bar.format_number(n.value, 4) for n in expected.numbers}
    assert expected.wording in str(panel[3])
    assert (search_style == lesson_bar.HIDDEN) == expected.holds  # the search is offered where it fails
    # Flipped (B shown as the current design, A pinned), the verdict still judges A against B
    flipped, _ = lesson_bar.show_verdict(number, None, a.to_dict(), [], None, True, *ROAD_CONTROLS, [], b.to_dict())
    assert _table(flipped) == shown
    assert "is the pinned baseline" in str(flipped[0]) and "(flipped)" in str(flipped[0])


def test_the_step_text_says_when_a_and_b_are_flipped():
    text = lesson_bar.show_step_text(3, False)
    assert "Step 3" in str(text) and lesson_steps.step(3).text in str(text)
    assert lesson_bar.FLIPPED_NOTE not in str(text)
    assert lesson_bar.FLIPPED_NOTE in str(lesson_bar.show_step_text(3, True))
    assert lesson_bar.show_step_text(None, False) == []


def test_without_a_baseline_the_verdict_asks_for_one():
    a = lesson_steps.step(3).a.full_car()
    panel, _ = lesson_bar.show_verdict(3, None, None, [], None, False, *ROAD_CONTROLS, [], a.to_dict())
    assert "Pin a baseline" in str(panel)


def test_the_page_link_carries_the_step():
    state = PageState(lesson=4)
    restored, _ = page_from_query(page_to_query(state), (), ())
    assert restored.lesson == 4
    assert page_from_query("?lesson=2", (), ())[0].lesson == 2
    assert page_from_query("?tab=road", (), ())[0].lesson is None
    for bad in ("0", "7", "two", "-1"):
        with pytest.raises(DesignFormatError, match="lesson"):
            page_from_query(f"?lesson={bad}", (), ())


def test_find_car_loads_a_and_b_on_a_car_where_the_claim_holds():
    lesson = lesson_steps.step(4)
    a, b = lesson.a.full_car(), lesson.b.full_car()
    pending, baseline, message, flipped = lesson_bar.find_car(1, 4, a.to_dict(), b.to_dict(), False, *ROAD_CONTROLS)
    assert flipped is False
    # flipped (B shown, A pinned), the search still changes the step's A and B and loads A
    again = lesson_bar.find_car(1, 4, b.to_dict(), a.to_dict(), True, *ROAD_CONTROLS)
    assert again[:3] == (pending, baseline, message)
    loaded_a = payload.stored_design("a", pending["design"])
    loaded_b = payload.stored_design("b", baseline)
    assert loaded_a.rates == a.rates and loaded_b.rates == b.rates and loaded_a.vehicle == loaded_b.vehicle
    changed = [
        f.name
        for f in dataclasses.fields(vm.Vehicle)
        if getattr(loaded_a.vehicle, f.name) != getattr(a.vehicle, f.name)
    ]
    assert len(changed) == 1 and "×" in message
    cars = (vm.Car(d.vehicle, d.suspension) for d in (loaded_a, loaded_b))
    assert lesson.verdict(*cars, make_road(*ROAD_CONTROLS)).holds
