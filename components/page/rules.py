"""The rules the page's scripts follow, shipped to the page as data: the page-rules store's value
(`ids.PAGE_RULES`), which every clientside callback that needs a constant takes as its last
argument (assets/page_callbacks.js, assets/live_drawing.js), so that no script holds a constant
of its own and no JavaScript is written inside a Python string.
"""

from __future__ import annotations

from components.full_car.live import DRAWN_DESIGN_QUIET_MS, HIDDEN_PAGE_MS, PAGE_DRAWING
from components.page import ids, presentation, upload
from components.page.pass_on import PASS_ON_TABS
from components.page.tabs import FULL_CAR, TABS, TIME
from components.time.tab import GROUP_EVENTS, PASS_ON_QUIET_MS


def page_rules() -> dict:
    """The page-rules store's value."""
    return {
        "drawing": PAGE_DRAWING,
        "drawn_design_quiet_ms": DRAWN_DESIGN_QUIET_MS,
        "hidden_page_ms": HIDDEN_PAGE_MS,
        "full_car_tabs": [tab.id for tab in TABS if tab.car == FULL_CAR],
        "pass_on_tabs": PASS_ON_TABS,
        "upload": upload.upload_rules(),
        "presentation": {"on": presentation.ON, "rules": presentation.RULES},
        "time": {
            "tab": TIME,
            "pass_on_quiet_ms": PASS_ON_QUIET_MS,
            "event_groups": {ids.time_group(title): list(events) for title, events in GROUP_EVENTS.items()},
        },
    }
