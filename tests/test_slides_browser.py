"""The slide zips in a real headless Chromium (one app and browser for the module): each tab's
"Slides (zip)" downloaded, opened with Python's zipfile, its pictures read with Pillow, and the
design file read back; the names and subtitles checked against what the page shows."""

from __future__ import annotations

import io
import json
import zipfile

import pytest
from PIL import Image
from test_app_browser import (
    assert_no_console_errors,
    by_id,
    click_radio,
    downloaded,
    open_page,
    plot,
    press_right,
    wait_until,
)
from test_exports_browser import QUARTER_25, open_quarter_tab, open_tab
from test_time_browser import SEDAN, graph

import vehicle_model as vm
from components.page import ids
from components.page.design import DEFAULT_DESIGN, Design, design_from_json
from components.page.figures import FIGURE_GROUPS

pytestmark = pytest.mark.browser

TIMEOUT_S = 60.0  # the server draws every plot of the tab anew, on a machine shared by several test runs
SLIDE_PX = (1920, 1080)  # a full-HD 16:9 picture
TIME_PLOTS = ("motion", "driver", "tires", "travel", "actuator", "force-velocity")
"""The time tab's plots for the sedan with its semi-active variant (the tab's default)."""


def slide_zip(duo, filename: str) -> zipfile.ZipFile:
    by_id(duo, ids.SLIDES_BUTTON).click()
    archive = zipfile.ZipFile(io.BytesIO(downloaded(duo, filename, TIMEOUT_S).read_bytes()))
    assert archive.testzip() is None  # every entry's CRC-32 as written
    return archive


def assert_slide_png(image: bytes, what: str) -> None:
    """A PNG that decodes whole, slide-sized, with a drawing on it (not one flat colour)."""
    picture = Image.open(io.BytesIO(image))
    assert picture.format == "PNG" and picture.size == SLIDE_PX, (what, picture.format, picture.size)
    picture.load()  # every row decoded
    colours = picture.convert("RGB").getcolors(maxcolors=1 << 20)
    assert colours is None or len(colours) > 50, f"{what} is nearly blank ({len(colours)} colours)"


def test_the_time_tabs_zip_holds_the_time_tabs_plots(dash_duo):
    dash_duo.driver.get(dash_duo.server_url + "/?tab=time")  # a fresh page that never opened the road tab
    wait_until(lambda: graph(dash_duo, ids.time_figure("force_velocity")), "the time tab was not drawn", TIMEOUT_S)
    archive = slide_zip(dash_duo, "ride-lab_time_sedan_slides.zip")
    stem = "ride-lab_time_sedan"
    assert sorted(archive.namelist()) == sorted([*(f"{stem}_{p}.png" for p in TIME_PLOTS), f"{stem}_design.json"])
    for name in TIME_PLOTS:
        assert_slide_png(archive.read(f"{stem}_{name}.png"), name)
    assert design_from_json(archive.read(f"{stem}_design.json")) == SEDAN
    assert_no_console_errors(dash_duo)


def test_the_road_tabs_zip_names_the_design_and_the_baseline(dash_duo):
    open_page(dash_duo)
    by_id(dash_duo, ids.PIN_BASELINE).click()
    wait_until(lambda: any("(baseline)" in t["name"] for t in plot(dash_duo, "body")["traces"]), "no baseline drawn")
    dash_duo.select_dcc_dropdown(f"#{ids.PRESET}", value="sedan_skyhook")
    skyhook = Design.from_preset(vm.presets["sedan_skyhook"])
    open_tab(dash_duo, "Road & comfort")
    archive = slide_zip(dash_duo, "ride-lab_road_sedan-skyhook_slides.zip")
    stem = "ride-lab_road_sedan-skyhook"
    names = ["tradeoff", "road-spectra"]
    assert sorted(archive.namelist()) == sorted([*(f"{stem}_{n}.png" for n in names), f"{stem}_design.json"])
    for name in names:
        assert_slide_png(archive.read(f"{stem}_{name}.png"), name)
    assert design_from_json(archive.read(f"{stem}_design.json")) == skyhook

    click_radio(dash_duo, ids.EXPORT_FORMAT, "svg")
    archive = slide_zip(dash_duo, "ride-lab_road_sedan-skyhook_slides.zip")
    svg = archive.read(f"{stem}_tradeoff.svg").decode()
    assert svg.startswith("<svg") and "design: sedan_skyhook · baseline: sedan" in svg
    click_radio(dash_duo, ids.EXPORT_FORMAT, "png")
    assert_no_console_errors(dash_duo)


def test_the_full_car_zip_leaves_out_empty_panels_and_names_the_edited_design(dash_duo):
    open_page(dash_duo)
    archive = slide_zip(dash_duo, "ride-lab_full_sedan_slides.zip")
    stem = "ride-lab_full_sedan"
    assert sorted(archive.namelist()) == sorted([*(f"{stem}_{g}.png" for g in FIGURE_GROUPS), f"{stem}_design.json"])
    for group in FIGURE_GROUPS:
        assert_slide_png(archive.read(f"{stem}_{group}.png"), group)
    assert design_from_json(archive.read(f"{stem}_design.json")) == DEFAULT_DESIGN  # the design a new page shows

    # The sedan is laterally symmetric: under road roll its heave is exactly zero, and the
    # page's body plot draws that panel empty; the slide leaves it out.
    click_radio(dash_duo, "input-mode", "roll")
    wait_until(lambda: plot(dash_duo, "body")["title"] == "Body motion due to road roll", "road roll not drawn")
    press_right(dash_duo, "heave_stiffness")
    wait_until(lambda: by_id(dash_duo, ids.PRESET).text == "sedan (edited)", "the menu does not say edited")
    click_radio(dash_duo, ids.EXPORT_FORMAT, "svg")
    archive = slide_zip(dash_duo, "ride-lab_full_sedan-edited_slides.zip")
    body = archive.read("ride-lab_full_sedan-edited_body.svg").decode()
    assert "Body pitch and roll" in body and "Body heave" not in body
    assert "design: sedan (edited)" in body and "baseline" not in body.split("Body pitch and roll")[0]
    click_radio(dash_duo, ids.EXPORT_FORMAT, "png")
    assert_no_console_errors(dash_duo)


def test_the_quarter_car_zip_holds_its_figure_and_its_car(dash_duo):
    open_page(dash_duo)
    click_radio(dash_duo, ids.EXPORT_FORMAT, "svg")
    open_quarter_tab(dash_duo)
    archive = slide_zip(dash_duo, "ride-lab_quarter_quarter-car-25_slides.zip")
    stem = "ride-lab_quarter_quarter-car-25"
    assert sorted(archive.namelist()) == [f"{stem}_quarter-car.json", f"{stem}_quarter-car.svg"]
    svg = archive.read(f"{stem}_quarter-car.svg").decode()
    assert svg.startswith("<svg") and "quarter car: quarter_car_25" in svg
    assert json.loads(archive.read(f"{stem}_quarter-car.json")) == QUARTER_25.__dict__
    click_radio(dash_duo, ids.EXPORT_FORMAT, "png")
    assert_no_console_errors(dash_duo)
