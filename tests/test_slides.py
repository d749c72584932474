"""Slides and presentation mode, without a browser: the camera's configuration, the names put
on slides, the presentation switch's values, and what the slide zip's answer holds."""

from __future__ import annotations

import dataclasses
import json

import pytest

import vehicle_model as vm
from components.page import ids, payload, slides
from components.page.design import DEFAULT_DESIGN, Design, View, design_from_json
from components.page.figures import FIGURE_GROUPS
from components.page.graphs import SLIDE_SIZE, graph_config, slide_options
from components.page.inputs import view_to_controls
from components.page.presentation import presentation_value, presenting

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


def test_a_slide_names_the_preset_a_design_is_or_says_it_is_none():
    assert slides.design_name(Design.from_preset(vm.full_car_presets["sedan_skyhook"])) == "design: sedan_skyhook"
    edited = dataclasses.replace(DEFAULT_DESIGN, rates=dataclasses.replace(DEFAULT_DESIGN.rates, heave_damping=1234.0))
    assert slides.design_name(edited) == "design: custom (no preset)"
    assert slides.quarter_car_name(QUARTER_25) == "quarter car: quarter_car_25"
    assert slides.quarter_car_name(dataclasses.replace(QUARTER_25, damping=1.0)) == "quarter car: custom (no preset)"


def test_the_presentation_switch_holds_on_or_nothing():
    assert presenting(presentation_value(True)) is True
    assert presenting(presentation_value(False)) is False
    assert presenting(None) is False
    for bad in (["yes"], "on", [1]):
        with pytest.raises(payload.BadRequestPayload, match=ids.PRESENTATION):
            presenting(bad)


def _deck(tab: str, design: Design = DEFAULT_DESIGN, image_format: str = "svg", sweep="heave_absolute_damping") -> dict:
    quarter_ids = [{"type": ids.QUARTER, "name": f.name} for f in dataclasses.fields(vm.QuarterCar)]
    quarter_values = [getattr(QUARTER_25, i["name"]) for i in quarter_ids]
    scale, phase, band = view_to_controls(View())[1:4]
    return slides.prepare_slide_deck(
        1,
        tab,
        image_format,
        design.to_dict(),
        None,
        [],
        view_to_controls(View()),
        ["C", 90.0, "isotropic"],
        sweep,
        [quarter_values, quarter_ids, None, [], scale, phase, band],
    )


def test_the_full_car_deck_holds_every_bode_figure_and_the_design_file():
    deck = _deck("full")
    assert sorted(deck["figures"]) == sorted(f"ride-lab_{group}" for group in FIGURE_GROUPS)
    assert design_from_json(deck["files"]["ride-lab_design.json"]) == DEFAULT_DESIGN
    assert deck["name"] == slides.design_name(DEFAULT_DESIGN) and deck["format"] == "svg"
    json.dumps(deck)  # what the page receives is JSON


def test_the_quarter_car_deck_holds_its_figure_and_its_car():
    deck = _deck("quarter")
    assert list(deck["figures"]) == ["ride-lab_quarter-car"]
    assert json.loads(deck["files"]["ride-lab_quarter-car.json"]) == dataclasses.asdict(QUARTER_25)
    with pytest.raises(payload.BadRequestPayload):
        _deck("full", image_format="gif")


def test_the_road_deck_holds_its_two_figures_and_refuses_an_unknown_sweep():
    deck = _deck("road")
    assert sorted(deck["figures"]) == ["ride-lab_road-spectra", "ride-lab_tradeoff"]
    assert design_from_json(deck["files"]["ride-lab_design.json"]) == DEFAULT_DESIGN
    with pytest.raises(payload.BadRequestPayload, match="tradeoff-parameter"):
        _deck("road", sweep="colour")
