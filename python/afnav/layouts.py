"""Sensor layouts: the paper's Table I and others, shipped as TOML presets."""

from __future__ import annotations

import math
import tomllib
from importlib import resources
from pathlib import Path

from ._core import SensorMount

_PRESET = "layouts.toml"


def _read_presets() -> dict:
    with resources.files("afnav.presets").joinpath(_PRESET).open("rb") as fh:
        return tomllib.load(fh)["layouts"]


def names() -> list[str]:
    """Names of the shipped layouts ("1".."10" are the paper's Table I)."""
    return list(_read_presets())


def mounts_from_table(sensors: list, where: str) -> list[SensorMount]:
    """SensorMounts from a list of {alpha_deg, beta_deg, l_m} tables; errors name ``where``."""
    if not isinstance(sensors, list) or not sensors:
        raise ValueError(f"{where}: a layout needs at least one sensor, got {sensors!r}")
    mounts = []
    for i, s in enumerate(sensors):
        key = f"{where}[{i}]"
        if not isinstance(s, dict):
            raise ValueError(f"{key}: expected a table with alpha_deg, beta_deg, l_m, got {s!r}")
        unknown = set(s) - {"alpha_deg", "beta_deg", "l_m"}
        if unknown:
            raise ValueError(f"{key}: unknown keys {sorted(unknown)} (expected alpha_deg, beta_deg, l_m)")
        values = {}
        for k in ("alpha_deg", "beta_deg", "l_m"):
            if k not in s:
                raise ValueError(f"{key}.{k}: missing")
            v = s[k]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"{key}.{k} = {v!r}: must be a finite number")
            values[k] = float(v)
        try:
            mounts.append(SensorMount(alpha=math.radians(values["alpha_deg"]), beta=math.radians(values["beta_deg"]),
                                      l=values["l_m"]))
        except ValueError as e:
            raise ValueError(f"{key}: {e}") from None
    return mounts


def load(name: str | int, path: str | Path | None = None) -> list[SensorMount]:
    """The layout ``name`` ("1".."10", "single-forward", ...) as a list of SensorMounts, from the
    shipped presets or from the TOML file ``path`` (same format: [layouts.NAME] sensors = [...])."""
    name = str(name)
    if path is None:
        table, source = _read_presets(), f"afnav/presets/{_PRESET}"
    else:
        with open(path, "rb") as fh:
            table, source = tomllib.load(fh).get("layouts", {}), str(path)
    if name not in table:
        raise ValueError(f"{source}: no layout named {name!r}; known: {', '.join(table)}")
    return mounts_from_table(table[name].get("sensors"), f"{source}: layouts.{name}.sensors")


def table1() -> dict[str, list[SensorMount]]:
    """All ten layouts of the paper's Table I, by name "1".."10"."""
    return {str(n): load(str(n)) for n in range(1, 11)}
