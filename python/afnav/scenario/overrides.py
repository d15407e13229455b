"""``--set KEY.PATH=VALUE``: one scenario value changed, as a TOML value, before the table is checked."""

from __future__ import annotations

import copy
import tomllib

from .reader import ScenarioError


def parse_override(text: str) -> tuple[list[str], object]:
    """``"controller.memory.horizon_s=0"`` -> (["controller", "memory", "horizon_s"], 0): a dotted key
    path and a TOML value (a number, true/false, a quoted string, an array or an inline table)."""
    key, sep, value = str(text).partition("=")
    path = [k.strip() for k in key.split(".")]
    if not sep or not all(path):
        raise ScenarioError(f"--set {text!r}: expected KEY.PATH=VALUE, e.g. controller.memory.horizon_s=0")
    try:
        return path, tomllib.loads(f"v = {value.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        raise ScenarioError(f"--set {text!r}: the value {value.strip()!r} is not a TOML value "
                            "(quote strings: name=\"x\")") from None


def apply_overrides(data: dict, overrides, source: str = "scenario") -> dict:
    """A copy of the scenario table ``data`` with every override (``"a.b.c=value"`` strings or
    (path, value) pairs) set; missing tables are created. A key path through a non-table fails."""
    out = copy.deepcopy(data)
    for item in overrides:
        path, value = parse_override(item) if isinstance(item, str) else item
        table = out
        for i, k in enumerate(path[:-1]):
            nxt = table.setdefault(k, {})
            if not isinstance(nxt, dict):
                raise ScenarioError(f"{source}: --set {'.'.join(path)}: {'.'.join(path[:i + 1])} = {nxt!r} is not a table")
            table = nxt
        table[path[-1]] = value
    return out
