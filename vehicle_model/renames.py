"""Old names kept working for one release, each use warning with a `DeprecationWarning`.

The library's names follow one rule (`docs/model-conventions.md`, "Names"); a name changed to
follow it stays usable as a keyword, an attribute or a key until `REMOVED_IN`, saying what
replaces it.
"""

from __future__ import annotations

import functools
import warnings
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

REMOVED_IN = "0.3.0"
"""The release that drops the old names: they still work, warning, through the next release (0.2)."""

T = TypeVar("T", bound=type)


def warn_renamed(owner: str, old: str, new: str, stacklevel: int = 3) -> None:
    """Warn that `owner.old` is now `owner.new`."""
    warnings.warn(
        f"{owner}.{old} is renamed {new}: use {owner}.{new} (the old name goes in {REMOVED_IN})",
        DeprecationWarning,
        stacklevel=stacklevel,
    )


def renamed_keywords(cls: type, keywords: dict[str, Any], stacklevel: int = 4) -> dict[str, Any]:
    """`keywords` with every old name of `cls`'s fields replaced by its new one, warning of each."""
    renames: Mapping[str, str] = getattr(cls, "_renamed", {})
    if not renames.keys() & keywords.keys():
        return keywords
    keywords = dict(keywords)
    for old, new in renames.items():
        if old in keywords:
            if new in keywords:
                raise TypeError(f"{cls.__name__}: give {new} or its old name {old}, not both")
            warn_renamed(cls.__name__, old, new, stacklevel)
            keywords[new] = keywords.pop(old)
    return keywords


def _alias(owner: str, old: str, new: str) -> property:
    def get(self: object) -> Any:
        warn_renamed(owner, old, new)
        return getattr(self, new)

    return property(get, doc=f"Deprecated name of `{new}`.")


def renamed(**old_to_new: str) -> Callable[[T], T]:
    """A class decorator: each old name of a field (or property) stays a keyword of the
    constructor and a read-only attribute, warning and giving the new one."""

    def decorate(cls: T) -> T:
        renames = {**getattr(cls, "_renamed", {}), **old_to_new}
        cls._renamed = renames  # type: ignore[attr-defined]
        init = cls.__init__

        @functools.wraps(init)
        def __init__(self: object, *args: Any, **kwargs: Any) -> None:
            init(self, *args, **renamed_keywords(cls, kwargs))

        cls.__init__ = __init__  # type: ignore[misc]
        for old, new in old_to_new.items():
            setattr(cls, old, _alias(cls.__name__, old, new))
        return cls

    return decorate


def renamed_module_attributes(module: str, old_to_new: Mapping[str, str], namespace: dict) -> Callable[[str], Any]:
    """A module's `__getattr__` that still gives each old name's new value, warning."""

    def __getattr__(name: str) -> Any:
        if name not in old_to_new:
            raise AttributeError(f"module {module!r} has no attribute {name!r}")
        warn_renamed(module, name, old_to_new[name])
        return namespace[old_to_new[name]]

    return __getattr__


class RenamedKeys:
    """A result once returned as a dict: `result["old_key"]` still reads the attribute the key
    became, warning."""

    _renamed_keys: Mapping[str, str] = {}

    def __getitem__(self, key: str) -> Any:
        owner = type(self).__name__
        if key not in self._renamed_keys:
            raise KeyError(f"{owner} has no key {key!r}: read its attributes, {', '.join(self._renamed_keys.values())}")
        new = self._renamed_keys[key]
        warnings.warn(
            f"{owner}[{key!r}] is now the attribute .{new} (the key goes in {REMOVED_IN})",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(self, new)
