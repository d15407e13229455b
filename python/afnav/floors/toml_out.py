"""Scenario tables written as TOML (tomlkit): one line per wall, box, circle and agent, the
simple tables as TOML tables, comment lines on top. What ``afnav scenario generate`` and
``import-map`` write; ``afnav.scenario.load_scenario`` reads it back."""

from __future__ import annotations

import tomlkit

# Top-level keys in the order a reader expects them; any other table follows.
_ORDER = ("name", "description", "waypoints", "floor", "world", "agents", "start", "robot", "guidance", "run",
          "sensors", "sonar", "controller")


def _inline_rows(rows: list):
    arr = tomlkit.array()
    for row in rows:
        t = tomlkit.inline_table()
        t.update(row)
        arr.append(t)
    return arr.multiline(True)


def _table(d: dict):
    t = tomlkit.table()
    for k, v in d.items():
        t[k] = _table(v) if isinstance(v, dict) else v
    return t


def dumps(data: dict, header: list[str] = ()) -> str:
    doc = tomlkit.document()
    for line in header:
        doc.add(tomlkit.comment(line))
    for k in sorted(data, key=lambda k: (_ORDER.index(k) if k in _ORDER else len(_ORDER), k)):
        v = data[k]
        if k == "waypoints":
            doc[k] = tomlkit.array(str([[float(x) for x in p] for p in v]))
        elif k == "world":
            w = tomlkit.table()
            for key, rows in v.items():
                if rows:
                    w[key] = _inline_rows(rows)
            doc[k] = w
        elif k == "agents":
            if v:
                doc[k] = _inline_rows(v)
        elif isinstance(v, dict):
            doc[k] = _table(v)
        else:
            doc[k] = v
    return tomlkit.dumps(doc)
