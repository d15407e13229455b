"""The [[faults]] entries: sensor faults the closed loop injects (docs/world.md, "Sensor faults")."""

from __future__ import annotations

import math

from .. import world as _world
from .reader import _MISSING, _Reader

FAULT_KINDS = ("dead", "nan", "stale", "noise", "delay")


def _faults(rd: _Reader, data: dict, n_sensors: int | None) -> list:
    """[[faults]]: sensor (index in the layout), kind, from_s, to_s (optional), factor (noise),
    delay_ticks (delay); docs/world.md "Sensor faults"."""
    out = []
    for i, t in enumerate(rd.array(data, "faults", "faults")):
        p = f"faults[{i}]"
        if not isinstance(t, dict):
            rd.fail(p, t, "must be a table")
        rd.no_unknown(t, {"sensor", "kind", "from_s", "to_s", "factor", "delay_ticks"}, p)
        if "sensor" not in t:
            rd.fail(f"{p}.sensor", _MISSING, "missing")
        sensor = rd.integer(t, "sensor", f"{p}.sensor", minimum=0)
        if n_sensors is not None and sensor >= n_sensors:
            rd.fail(f"{p}.sensor", t["sensor"], f"must be < the number of sensors ({n_sensors})")
        kind = rd.string(t, "kind", f"{p}.kind", required=True, choices=FAULT_KINDS)
        from_s = rd.number(t, "from_s", f"{p}.from_s", 0.0, non_negative=True)
        to_s = rd.number(t, "to_s", f"{p}.to_s", math.inf)
        if not to_s > from_s:
            rd.fail(f"{p}.to_s", t["to_s"], f"must be > from_s ({from_s:g})")
        for key, only in (("factor", "noise"), ("delay_ticks", "delay")):
            if key in t and kind != only:
                rd.fail(f"{p}.{key}", t[key], f"is only for kind = {only!r}")
        if kind == "noise" and "factor" not in t:
            rd.fail(f"{p}.factor", _MISSING, "missing (kind = 'noise': the noise's factor)")
        if kind == "delay" and "delay_ticks" not in t:
            rd.fail(f"{p}.delay_ticks", _MISSING, "missing (kind = 'delay': how many ticks late)")
        factor = rd.number(t, "factor", f"{p}.factor", 1.0, non_negative=True)
        delay = rd.integer(t, "delay_ticks", f"{p}.delay_ticks", 1, minimum=1)
        if delay > _world.SensorFault.MAX_DELAY_TICKS:
            rd.fail(f"{p}.delay_ticks", delay, f"must be <= {_world.SensorFault.MAX_DELAY_TICKS}")
        for k, f in enumerate(out):
            if f.sensor == sensor and f.from_s < to_s and from_s < f.to_s:
                rd.fail(f"{p}.from_s", from_s, f"overlaps faults[{k}] of the same sensor in time")
        out.append(_world.SensorFault(sensor=sensor, kind=kind, from_s=from_s, to_s=to_s, factor=factor,
                                      delay_ticks=delay))
    return out
