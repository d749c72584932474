"""Debian's headless Chromium as this project's browser tests and benchmarks start it."""

CHROMIUM_FLAGS = (
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
    "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE localhost , EXCLUDE 127.0.0.1",
    "--window-size=1400,1000",
)
"""No background requests (the last rule stops any look-up but this machine's), and a window
wide enough for the page's two-column layout."""

HEADLESS_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage")
"""What dash.testing adds by itself (from pytest's --headless); a script driving Chromium
directly needs them too (as root, Chromium needs --no-sandbox)."""
