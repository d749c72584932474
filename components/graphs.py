"""How every graph of the page is configured: its modebar, and the image its camera exports.

One function for every `dcc.Graph` (full car, quarter car, road view), so that a rule set
here holds for all of them, and so that the export-format switch (components/exports.py)
knows what it changes.
"""

from __future__ import annotations

IMAGE_FORMATS = ("png", "svg")
BODE_IMAGE_SIZE = (1200, 520)
"""Width and height [px] of an exported Bode figure; other graphs export at their size on screen."""


def graph_config(name: str, image_format: str = "png", size: tuple[int, int] | None = BODE_IMAGE_SIZE) -> dict:
    """Modebar export in the chosen format with a file name that says what the plot is.

    No button offers to upload the chart to a cloud service (plotly.js shows a "Share chart"
    button by default): a chart made in a company or a class stays on the user's machine.
    """
    if image_format not in IMAGE_FORMATS:
        raise ValueError(f"image format must be one of {', '.join(IMAGE_FORMATS)}, got {image_format!r}")
    options: dict = {"format": image_format, "filename": f"ride-lab_{name}"}
    if size is not None:
        options |= {"width": size[0], "height": size[1]}
    return {"displaylogo": False, "showSendToCloud": False, "toImageButtonOptions": options}
