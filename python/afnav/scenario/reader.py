"""Reading a scenario table's values: every error names the file, the key path and the value."""

from __future__ import annotations

import math
from typing import Any


class ScenarioError(ValueError):
    """A malformed scenario: the message names the file, the key path and the bad value."""


# --- reading values ----------------------------------------------------------------------------------------------

class _Reader:
    def __init__(self, source: str):
        self.source = source

    def fail(self, path: str, value: Any, what: str):
        shown = f" = {value!r}" if value is not _MISSING else ""
        raise ScenarioError(f"{self.source}: {path}{shown}: {what}")

    def table(self, parent: dict, key: str, path: str, required: bool = False) -> dict:
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return {}
        if not isinstance(v, dict):
            self.fail(path, v, "must be a table")
        return v

    def array(self, parent: dict, key: str, path: str, required: bool = False) -> list:
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return []
        if not isinstance(v, list):
            self.fail(path, v, "must be an array")
        return v

    def number(self, parent: dict, key: str, path: str, default: Any = None, *,
               required: bool = False, positive: bool = False, non_negative: bool = False) -> float | None:
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return default
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.fail(path, v, "must be a finite number")
        if positive and not v > 0:
            self.fail(path, v, "must be > 0")
        if non_negative and not v >= 0:
            self.fail(path, v, "must be >= 0")
        return float(v)

    def integer(self, parent: dict, key: str, path: str, default=None, minimum: int | None = None):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            return default
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(path, v, "must be an integer")
        if minimum is not None and v < minimum:
            self.fail(path, v, f"must be >= {minimum}")
        return v

    def boolean(self, parent: dict, key: str, path: str, default=None):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            return default
        if not isinstance(v, bool):
            self.fail(path, v, "must be true or false")
        return v

    def string(self, parent: dict, key: str, path: str, default=None, choices=None, required=False):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return default
        if not isinstance(v, str):
            self.fail(path, v, "must be a string")
        if choices is not None and v not in choices:
            self.fail(path, v, f"must be one of {', '.join(map(repr, choices))}")
        return v

    def point(self, parent: dict, key: str, path: str, required: bool = True):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return None
        if (not isinstance(v, list) or len(v) != 2
                or any(isinstance(c, bool) or not isinstance(c, (int, float)) or not math.isfinite(c) for c in v)):
            self.fail(path, v, "must be a point [x_m, y_m] of two finite numbers")
        return (float(v[0]), float(v[1]))

    def points(self, parent: dict, key: str, path: str, minimum: int = 1) -> list:
        arr = self.array(parent, key, path, required=True)
        if len(arr) < minimum:
            self.fail(path, arr, f"needs at least {minimum} points")
        return [self.point({"p": p}, "p", f"{path}[{i}]") for i, p in enumerate(arr)]

    def range_pair(self, parent: dict, key: str, path: str):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            self.fail(path, _MISSING, "missing")
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            v = [v, v]
        if (not isinstance(v, list) or len(v) != 2
                or any(isinstance(c, bool) or not isinstance(c, (int, float)) or not math.isfinite(c) for c in v)):
            self.fail(path, v, "must be a number or a range [min, max] of two finite numbers")
        if v[1] < v[0]:
            self.fail(path, v, "must have min <= max")
        return (float(v[0]), float(v[1]))

    def no_unknown(self, table: dict, known: set, path: str):
        for k in table:
            if k not in known:
                self.fail(f"{path}.{k}" if path else k, table[k], f"unknown key (expected one of {', '.join(sorted(known))})")


class _Missing:
    def __repr__(self):
        return "<missing>"


_MISSING = _Missing()
