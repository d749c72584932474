"""The page's tabs, in one list: what the shell builds its tab strip from, and what the page
link, the downloads (the action bar), the slides and the lessons read of each tab.

A tab is a package of `components` (its layout, callbacks, figures and settings together) with
a module `tab` whose `layout()` builds the tab's content and whose import registers the tab's
callbacks. Adding a tab is adding such a package and one entry here. Plain data: the page
link's codec reads it, and it imports nothing of the page.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

FULL_CAR, QUARTER_CAR = "full car", "quarter car"
"""The two kinds of car a tab shows: the full car (the design store, the page's action bar) or
the quarter car (its own controls and baseline)."""


@dataclass(frozen=True)
class Tab:
    """One tab of the page."""

    id: str
    """The tab strip's value, and the page link's `tab=`."""
    label: str
    package: str
    """Its package under `components`."""
    car: str
    """Which car it shows (`FULL_CAR` or `QUARTER_CAR`): the one its slides name and a lesson's
    Flip swaps, and whether the page's full-car actions apply while it is open."""
    link_keys: tuple[str, ...]
    """The page link's parameters it restores, beside the design and view (a key ending in "."
    is a prefix: `q.` for every `q.NAME`)."""

    def module(self):
        """The tab's `tab` module (importing it registers the tab's callbacks)."""
        return importlib.import_module(f"components.{self.package}.tab")


TABS = (
    Tab("full", "Full car", "full_car", FULL_CAR, ("plots", "overlays", "baseline", "b.")),
    Tab(
        "quarter",
        "Quarter car",
        "quarter_car",
        QUARTER_CAR,
        ("q.", "qscale", "qphase", "qfmin", "qfmax", "qoverlays", "qbaseline", "qb."),
    ),
    Tab("road", "Road & comfort", "road", FULL_CAR, ("road", "speed", "coherence", "sweep")),
    Tab("time", "Time response", "time", FULL_CAR, ("t.",)),
)

TAB_IDS = tuple(tab.id for tab in TABS)
PAGE_LINK_KEYS = ("tab", "lesson", "present")
"""The page link's parameters of the page itself, beside those of each tab and the design's."""

BY_ID = {tab.id: tab for tab in TABS}
FULL, QUARTER, ROAD, TIME = TAB_IDS
"""Each tab's id, for code that belongs to that tab (its pass-on of the design, its lessons)."""
