"""Shared designs for the tests: the issue's sedan, built here from its numbers, and a
symmetric car (a = b, tf = tr, equal corners) with diagonal modal matrices.

Also the real-browser tests' Chromium (see ../shared/docs/browser-tests.md): dash.testing drives
Debian's Chromium through Debian's chromedriver; Selenium Manager must not try the network, and
the browser must make no background requests and keep its profile out of the home folder."""

import atexit
import os
import shutil
import socket
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from chromium import CHROMIUM_FLAGS
from dash.testing.application_runners import ThreadedRunner
from dash.testing.composite import DashComposite
from reference import SEDAN_CORNERS, SEDAN_NUMBERS, SYMMETRIC_NUMBERS
from selenium.webdriver import ChromeOptions

import vehicle_model as vm


@pytest.fixture
def sedan() -> vm.Vehicle:
    return vm.Vehicle(**SEDAN_NUMBERS)


@pytest.fixture
def sedan_passive(sedan) -> vm.Suspension:
    return vm.Suspension.from_corners(sedan, **SEDAN_CORNERS)


@pytest.fixture
def symmetric_car() -> vm.Vehicle:
    return vm.Vehicle(**SYMMETRIC_NUMBERS)


@pytest.fixture
def coupled_suspension() -> vm.Suspension:
    """A laterally symmetric, fully interconnected design with every block coupling on."""
    stiffness = np.array([[95e3, 30e3, 0, 0], [30e3, 160e3, 0, 0], [0, 0, 85e3, -12e3], [0, 0, -12e3, 70e3]])
    damping = np.array([[7e3, 1.5e3, 0, 0], [1.5e3, 11e3, 0, 0], [0, 0, 4e3, 800], [0, 0, 800, 3e3]])
    absolute = np.diag([6e3, 9e3, 3e3, 0.0])
    return vm.Suspension.from_modal(stiffness, damping, absolute)


# --- the browser of the dash_duo tests ------------------------------------------------------

os.environ.setdefault("SE_CHROMEDRIVER", shutil.which("chromedriver") or "/usr/bin/chromedriver")
os.environ.setdefault("SE_AVOID_STATS", "true")

_BROWSER_HOME = tempfile.mkdtemp(prefix="ride-lab-browser-")
atexit.register(shutil.rmtree, _BROWSER_HOME, ignore_errors=True)
os.environ["XDG_CACHE_HOME"] = os.path.join(_BROWSER_HOME, "cache")
os.environ["XDG_CONFIG_HOME"] = os.path.join(_BROWSER_HOME, "config")


def pytest_setup_options():
    """dash.testing's hook: the ChromeOptions every `dash_duo` browser starts with (a new object
    each call, since dash.testing adds its own arguments to it: `chromium.HEADLESS_FLAGS`)."""
    options = ChromeOptions()
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    return options


ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:  # app.py is a script at the project root, not an installed module
    sys.path.insert(0, str(ROOT))


@pytest.fixture(scope="module")
def dash_duo(request, tmp_path_factory):
    """dash.testing's `dash_duo` (a `DashComposite`), started once for the module instead of
    once per test: the app in a threaded server and one Chromium with this project's options
    (`pytest_setup_options` above) and a download folder of its own."""
    from app import app

    config = request.config
    options = config.hook.pytest_setup_options()
    flags = options[0].arguments if options else []
    assert any(f.startswith("--host-resolver-rules") for f in flags), (
        "tests/conftest.py must give the browser its options (pytest_setup_options): see the browser-tests recipe"
    )
    with ThreadedRunner() as server:
        with DashComposite(
            server=server,
            browser=config.getoption("webdriver"),
            headless=config.getoption("headless"),
            options=options,
            download_path=str(tmp_path_factory.mktemp("download")),
            percy_run=False,
        ) as duo:
            duo.start_server(app, port=free_port())
            yield duo
        # The browser is closed; let the requests it left (a redraw the last test set off) end
        # before the server stops: stopping it kills their threads, which pytest then reports
        # as an unhandled exception of the last test.
        wait_for_requests_to_end(timeout_s=60.0)


def wait_for_requests_to_end(timeout_s: float) -> None:
    """Until no request thread of the test server (`socketserver`'s, one per connection) is alive."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and any(
        "process_request_thread" in thread.name for thread in threading.enumerate() if thread.is_alive()
    ):
        time.sleep(0.05)


def free_port() -> int:
    """A loopback port nobody listens on, so that several checkouts can run their browser tests at once."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]
