"""Slides and presentation mode, without a browser: the camera's configuration, the names put
on slides, the presentation switch's values, and what the slide zip's answer holds."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from test_time_tab import controls_of

import vehicle_model as vm
from components.page import ids, payload, slides
from components.page.design import DEFAULT_DESIGN, Design, View, design_from_json
from components.page.figures import FIGURE_GROUPS
from components.page.graphs import SLIDE_SIZE, graph_config, slide_options
from components.page.inputs import view_to_controls
from components.page.presentation import presentation_value, presenting
from components.time.settings import DEFAULT_SETTINGS, TimeSettings

QUARTER_25 = vm.presets["quarter_car_25"].quarter_car


def test_every_camera_exports_a_16_by_9_slide_unless_told_the_size_on_screen():
    options = graph_config("body")["toImageButtonOptions"]
    width, height = options["width"], options["height"]
    assert width * 9 == height * 16
    assert (options["slide"]["width"], options["slide"]["height"]) == (width, height) == SLIDE_SIZE
    assert options["slide"]["request"] == ids.EXPORT_REQUEST
    assert options["slide"]["scale"] * width == 1920  # a full-HD picture
    assert "slide" not in graph_config("road-spectra", size=None)["toImageButtonOptions"]
    with pytest.raises(ValueError, match="image format must be one of png, svg, got 'gif'"):
        graph_config("body", "gif")
    with pytest.raises(ValueError, match="slide size must be positive"):
        slide_options((0, 720))


def test_a_slide_names_the_design_as_the_page_does_and_its_baseline():
    skyhook = Design.from_preset(vm.full_car_presets["sedan_skyhook"])
    assert slides.design_label(skyhook) == "sedan_skyhook"
    edited = dataclasses.replace(DEFAULT_DESIGN, rates=dataclasses.replace(DEFAULT_DESIGN.rates, heave_damping=1234.0))
    assert slides.design_label(edited, "sedan (edited)") == "sedan (edited)"  # as the preset menu says
    assert slides.design_label(edited) == "custom (no preset)"
    assert slides.design_label(edited, "<b>sedan</b> (edited)") == "custom (no preset)"  # not a preset's name
    assert slides.design_label(skyhook, "sedan (edited)") == "sedan_skyhook"  # the design itself wins
    assert slides.design_caption(edited, "sedan (edited)", DEFAULT_DESIGN) == "design: sedan (edited) · baseline: sedan"
    assert slides.design_caption(skyhook, None, None, "kerb at 20 km/h") == "design: sedan_skyhook · kerb at 20 km/h"
    assert slides.quarter_car_label(QUARTER_25) == "quarter_car_25"
    assert slides.quarter_car_label(dataclasses.replace(QUARTER_25, damping=1234.0)) == "custom (no preset)"


def test_a_tabs_files_are_named_by_the_tab_and_the_design():
    assert slides.file_stem("time", "sedan (edited)") == "ride-lab_time_sedan-edited"
    assert slides.file_stem("road", "sedan_skyhook") == "ride-lab_road_sedan-skyhook"
    assert slides.file_stem("full", "custom (no preset)") == "ride-lab_full_custom-no-preset"


def test_the_presentation_switch_holds_on_or_nothing():
    assert presenting(presentation_value(True)) is True
    assert presenting(presentation_value(False)) is False
    assert presenting(None) is False
    for bad in (["yes"], "on", [1]):
        with pytest.raises(payload.BadRequestPayload, match=ids.PRESENTATION):
            presenting(bad)


DEFAULT_VIEW = View()
TIME_SLIDES = ("motion", "driver", "tires", "travel", "actuator", "force-velocity")
"""The time tab's plots (its car picture is drawn in the browser, from frames; its camera exports it)."""


def _deck(
    tab: str,
    design: Design = DEFAULT_DESIGN,
    image_format: str = "svg",
    sweep="heave_absolute_damping",
    view: View = DEFAULT_VIEW,
    baseline: Design | None = None,
    time_settings: TimeSettings = DEFAULT_SETTINGS,
) -> dict:
    quarter_ids = [{"type": ids.QUARTER, "name": f.name} for f in dataclasses.fields(vm.QuarterCar)]
    quarter_values = [getattr(QUARTER_25, i["name"]) for i in quarter_ids]
    scale, phase, band = view_to_controls(View())[1:4]
    return slides.prepare_slide_deck(
        1,
        tab,
        image_format,
        design.to_dict(),
        [None, baseline and baseline.to_dict()],
        [],
        view_to_controls(view),
        ["C", 90.0, "isotropic"],
        sweep,
        [quarter_values, quarter_ids, None, [], scale, phase, band],
        list(controls_of(time_settings)),
    )


def test_the_full_car_deck_holds_every_bode_figure_and_the_design_file():
    deck = _deck("full")
    assert sorted(deck["figures"]) == sorted(f"ride-lab_full_sedan_{group}" for group in FIGURE_GROUPS)
    assert design_from_json(deck["files"]["ride-lab_full_sedan_design.json"]) == DEFAULT_DESIGN
    assert deck["name"] == "design: sedan" and deck["format"] == "svg"
    assert deck["filename"] == "ride-lab_full_sedan_slides.zip"
    json.dumps(deck)  # what the page receives is JSON


def test_the_quarter_car_deck_holds_its_figure_and_its_car():
    deck = _deck("quarter")
    assert list(deck["figures"]) == ["ride-lab_quarter_quarter-car-25_quarter-car"]
    assert deck["name"] == "quarter car: quarter_car_25"
    assert json.loads(deck["files"]["ride-lab_quarter_quarter-car-25_quarter-car.json"]) == dataclasses.asdict(
        QUARTER_25
    )
    with pytest.raises(payload.BadRequestPayload):
        _deck("full", image_format="gif")


def test_the_road_deck_holds_its_two_figures_and_refuses_an_unknown_sweep():
    deck = _deck("road")
    assert sorted(deck["figures"]) == ["ride-lab_road_sedan_road-spectra", "ride-lab_road_sedan_tradeoff"]
    assert design_from_json(deck["files"]["ride-lab_road_sedan_design.json"]) == DEFAULT_DESIGN
    with pytest.raises(payload.BadRequestPayload, match="tradeoff-parameter"):
        _deck("road", sweep="colour")


def test_a_road_roll_deck_leaves_out_the_panel_the_symmetric_car_leaves_empty():
    # The sedan is laterally symmetric: road roll moves no heave (the library agrees to round-off).
    freq_hz = np.array([1.0, 5.0, 12.0])
    response = vm.frequency_response(DEFAULT_DESIGN.vehicle, DEFAULT_DESIGN.suspension, freq_hz)
    assert np.all(np.abs(response["body_heave", "roll"]) < 1e-9 * np.abs(response["body_roll", "roll"]))
    body = _deck("full", view=View(input_mode="roll"))["figures"]["ride-lab_full_sedan_body"]
    titles = [a["text"] for a in body["layout"]["annotations"]]
    assert "Body pitch and roll" in titles and "Body heave" not in titles
    assert [t["name"] for t in body["data"] if t.get("showlegend")] == ["pitch (cross) ≡ 0", "roll"]
    heave = _deck("full")["figures"]["ride-lab_full_sedan_body"]  # under road heave the panel is drawn
    assert "Body heave" in [a["text"] for a in heave["layout"]["annotations"]]


def test_the_time_deck_holds_the_time_tabs_plots_and_names_the_event():
    deck = _deck("time", baseline=DEFAULT_DESIGN)
    stem = "ride-lab_time_sedan"
    assert deck["filename"] == f"{stem}_slides.zip"
    assert sorted(deck["figures"]) == sorted(f"{stem}_{name}" for name in TIME_SLIDES)
    assert deck["name"] == "design: sedan · baseline: sedan · cosine bump at 30 km/h"
    assert design_from_json(deck["files"][f"{stem}_design.json"]) == DEFAULT_DESIGN
    # Without the semi-active variant, the sedan's runs are passive: no actuator force, no
    # semi-active dampers; both plots would be empty and are left out.
    no_semi = _deck("time", time_settings=dataclasses.replace(DEFAULT_SETTINGS, semi=False))
    empty = {"actuator", "force-velocity"}
    assert sorted(no_semi["figures"]) == sorted(f"{stem}_{name}" for name in TIME_SLIDES if name not in empty)
    json.dumps(deck)
