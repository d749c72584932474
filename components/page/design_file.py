"""The design file a user downloads and loads again, as pure functions of plain data: its one
writer (`design_file_text`) and its one reader (`read_upload`, from the upload's data URL).

The file is the design (`design.design_from_dict` checks it whole) and, optionally, the time
tab's settings in its `time_response` section. A file whose design reads but whose time
settings do not still loads the design, and says why its settings were left out.
"""

from __future__ import annotations

import base64
import binascii
import json
from dataclasses import dataclass

from components.page.design import Design, DesignFormatError, design_from_json, design_to_json
from components.time.settings import SettingError, TimeSettings

TIME_SECTION = "time_response"


@dataclass(frozen=True)
class DesignFile:
    """What a design file holds."""

    design: Design
    time: TimeSettings | None = None
    """The time tab's settings, or None for a file without them (or with settings that do not read)."""
    time_problem: str | None = None
    """Why the file's time settings were left out, in the user's terms, or None."""


def design_file_text(design: Design, time: TimeSettings | None = None) -> str:
    """The file's text: the design, and the time tab's settings when given."""
    if time is None:
        return design_to_json(design)
    return json.dumps({**design.to_dict(), TIME_SECTION: time.to_dict()}, indent=2)


def read_upload(contents: str) -> DesignFile:
    """The design file of an upload's data URL ("data:...;base64,..."); `DesignFormatError`
    names what is wrong with a file that holds no design."""
    _header, _, encoded = contents.partition(",")
    try:
        text = base64.b64decode(encoded, validate=True)
    except (ValueError, binascii.Error) as error:
        raise DesignFormatError(f"not a file this page wrote ({error})") from None
    design = design_from_json(text)  # checks the size, the JSON and the design whole
    section = json.loads(text).get(TIME_SECTION)
    if section is None:
        return DesignFile(design)
    try:
        return DesignFile(design, TimeSettings.from_dict(section))
    except (SettingError, TypeError) as error:
        return DesignFile(design, time_problem=f"its time-response settings were not applied: {error}")
