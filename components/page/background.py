"""The page's background-callback manager: long runs (an optimisation, a Pareto front, a
sweep) go to a process of their own, and their progress and results pass through a cache on
disk, so that any worker of a server with several (gunicorn -w 4) can answer the page's polls.

The cache directory is `$RIDE_LAB_BACKGROUND_DIR`, or `ride-lab-background` in the system's
temporary directory; every worker of one server must see the same one. It holds no state that
outlives a run: a run's result is deleted when the page has read it, one never read (the page
was closed) after a day (Dash's `UNCACHED_RESULT_EXPIRE`), a memoised result (`MEMO_MANAGER`)
an hour after it was last read, and diskcache culls the oldest entries past `CACHE_SIZE_BYTES`.
"""

from __future__ import annotations

import functools
import hashlib
import os
import tempfile
from pathlib import Path

import diskcache
from dash import DiskcacheManager, Input, Output

CACHE_DIR_ENV = "RIDE_LAB_BACKGROUND_DIR"
CACHE_SIZE_BYTES = 256 * 2**20


def cache_directory() -> Path:
    """Where the background runs' cache lives (see the module docstring)."""
    return Path(os.environ.get(CACHE_DIR_ENV) or Path(tempfile.gettempdir()) / "ride-lab-background")


CACHE = diskcache.Cache(str(cache_directory()), size_limit=CACHE_SIZE_BYTES)
MANAGER = DiskcacheManager(CACHE)
"""The manager of the page's runs (`manager=MANAGER`): each run's result is read once."""
MEMO_EXPIRE_S = 3600


@functools.cache
def code_version() -> str:
    """A digest of the library's and the page's source: a memoised result is keyed by it, so
    that a server running other code (an update, another checkout on the same cache) never
    serves a result the code it runs would not give. The same for every worker of one checkout."""
    digest = hashlib.sha256()
    root = Path(__file__).resolve().parents[1]
    for path in sorted([*root.glob("vehicle_model/*.py"), *root.glob("components/*.py")]):
        digest.update(path.name.encode() + path.read_bytes())
    return digest.hexdigest()[:16]


MEMO_MANAGER = DiskcacheManager(CACHE, cache_by=[code_version], expire=MEMO_EXPIRE_S)
"""The manager of a background callback whose result depends on its inputs alone (the road
tab's simulated drives): a result is kept for `MEMO_EXPIRE_S` after it was last read, for
every worker, so that a design seen again is not simulated again."""


PROGRESS_INTERVAL_MS = 250
"""How often the page asks a run for its progress."""


def cancellable_run(run_button: str, cancel_button: str, progress: list, progress_default: list) -> dict:
    """The keyword arguments of a background callback that `run_button` starts and
    `cancel_button` stops (with `MANAGER`): each button is disabled while the other is the one
    to press, and `progress` shows how far the run has come."""
    return {
        "background": True,
        "manager": MANAGER,
        "interval": PROGRESS_INTERVAL_MS,
        "progress": progress,
        "progress_default": progress_default,
        "running": [(Output(run_button, "disabled"), True, False), (Output(cancel_button, "disabled"), False, True)],
        "cancel": [Input(cancel_button, "n_clicks")],
        "prevent_initial_call": True,
    }
