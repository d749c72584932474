"""How every graph of the page is configured: its modebar, and the image its camera exports.

One function for every `dcc.Graph` (full car, quarter car, road view), so that a rule set
here holds for all of them, and so that the export-format switch (components/page/downloads.py)
knows what it changes.

A graph exported at a set size is exported as a slide (16:9 by default): the page's camera
(assets/slides.js) draws a copy of the figure at that size with fonts and lines scaled by
`SLIDE_FONT_SCALE` and `SLIDE_LINE_SCALE` and the design's name in its title, and leaves
the figure on screen as it is. The zip of every plot of a tab (components/page/slides.py) makes
the same slides.
"""

from __future__ import annotations

from components.page import ids

IMAGE_FORMATS = ("png", "svg")
SLIDE_SIZE = (1280, 720)
"""Width and height [px] of an exported figure: 16:9, a projector's 1280x720."""
SLIDE_PNG_SCALE = 1.5
"""A PNG is drawn at 1.5 times the slide size (1920x1080 pixels), sharp on a full-HD screen."""
SLIDE_FONT_SCALE = 1.6
SLIDE_LINE_SCALE = 1.5
"""Fonts and lines of a slide, relative to the figure on screen (12 px type becomes 19 px on a
1280 px wide slide: legible from the back of a room)."""


TRACE_ONLY_ANIMATION = {"frame": {"redraw": False, "duration": 0}, "transition": {"duration": 0}}
"""How dcc.Graph applies a patch while its `animate` is on (the time tab's, time/figure_patches.py):
Plotly.animate redraws the traces only, with no transition; the patch carries the ranges,
since that path does not autorange."""


def slide_options(size: tuple[int, int] = SLIDE_SIZE) -> dict:
    """What the page's camera and the slide zip need to draw a slide (assets/slides.js)."""
    width, height = size
    if not (width > 0 and height > 0):
        raise ValueError(f"slide size must be positive, got {size!r}")
    return {
        "width": width,
        "height": height,
        "scale": SLIDE_PNG_SCALE,
        "font_scale": SLIDE_FONT_SCALE,
        "line_scale": SLIDE_LINE_SCALE,
        "request": ids.EXPORT_REQUEST,
    }


def graph_config(name: str, image_format: str = "png", size: tuple[int, int] | None = SLIDE_SIZE) -> dict:
    """Modebar export in the chosen format with a file name that says what the plot is; at
    `size` as a slide (None: Plotly's own picture at the size on screen).

    No button offers to upload the chart to a cloud service (plotly.js shows a "Share chart"
    button by default): a chart made in a company or a class stays on the user's machine.
    """
    if image_format not in IMAGE_FORMATS:
        raise ValueError(f"image format must be one of {', '.join(IMAGE_FORMATS)}, got {image_format!r}")
    options: dict = {"format": image_format, "filename": f"ride-lab_{name}"}
    if size is not None:
        options |= {"width": size[0], "height": size[1], "slide": slide_options(size)}
    return {"displaylogo": False, "showSendToCloud": False, "toImageButtonOptions": options}
