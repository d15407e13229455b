"""Compare experiments of a sweep: the failing runs of each `afnav experiment` folder by kind.

    afnav plot sweep out/paper out/blind25 out/blind25-16 --out figures/

Each folder's summary.json gives its runs, runs with a collision, deadlocks, timeouts and failing
runs; folders of the same scenario, scenario changes (`--set ...`) and sonar mode are one bar group,
their counts added (e.g. seeds 1-15 and 16-30). Writes sweep.png and sweep.md (the same numbers) to --out.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

KINDS = (("runs_with_collision", "runs with a collision", "tab:red"), ("deadlocks", "deadlocks", "tab:orange"),
         ("timeouts", "timeouts", "tab:purple"), ("failing", "failing runs", "0.3"))


def add_arguments(p) -> None:
    p.add_argument("dirs", nargs="+", type=Path, help="experiment folders (each with summary.json)")
    p.add_argument("--out", required=True, type=Path, help="output folder")
    p.add_argument("--title", default=None, help="figure title [the scenario's name]")


def _label(summary: dict, with_scenario: bool) -> str:
    changes = summary.get("overrides") or []
    head = [summary.get("scenario", "?")] if with_scenario else []
    return "\n".join(head + (changes if changes else ["defaults"])) + f"\n({summary.get('sonar', '?')})"


def _tick_label(label: str, width: int = 26) -> str:
    """The label for the axis: each line longer than ``width`` broken after a dot of its key
    (``controller.memory.`` / ``ghost_margin=2``), so that neighbouring labels do not overlap."""
    out = []
    for line in label.split("\n"):
        key, eq, value = line.partition("=")  # only the key's dots: a value may hold one (0.02)
        parts = key.split(".")
        cur = parts[0]
        for part in parts[1:]:
            if len(cur) + 1 + len(part) + len(eq + value) > width:
                out.append(cur + ".")
                cur = part
            else:
                cur = cur + "." + part
        out.append(cur + eq + value)
    return "\n".join(out)


def read_groups(dirs) -> list[dict]:
    """One group per distinct (scenario, scenario changes, sonar mode), in the order first seen: its
    label (naming the scenario when the folders have more than one), folders and the summed counts
    of the paper variant's runs (baselines left out)."""
    summaries = []
    for d in dirs:
        path = Path(d) / "summary.json"
        if not path.is_file():
            raise FileNotFoundError(f"{d}: no summary.json (not an `afnav experiment` folder, or not reported yet)")
        s = json.loads(path.read_text())
        missing = [k for k in ("runs", "runs_with_collision", "deadlocks", "timeouts", "failing_runs") if k not in s]
        if missing:
            raise ValueError(f"{path}: missing {', '.join(missing)}")
        summaries.append((d, s))
    several = len({s.get("scenario", "?") for _, s in summaries}) > 1
    groups: dict[str, dict] = {}
    for d, s in summaries:
        key = _label(s, True)
        g = groups.setdefault(key, {"label": _label(s, several), "dirs": [], "scenario": s.get("scenario", "?"),
                                    "runs": 0, "runs_with_collision": 0, "deadlocks": 0, "timeouts": 0,
                                    "failing": 0})
        g["dirs"].append(str(d))
        for k in ("runs", "runs_with_collision", "deadlocks", "timeouts"):
            g[k] += int(s[k])
        g["failing"] += sum(1 for r in s["failing_runs"] if r["key"].startswith("paper/"))
    return list(groups.values())


def markdown(groups: list[dict]) -> str:
    rows = ["| changes (sonar) | runs | " + " | ".join(name for _, name, _ in KINDS) + " | folders |",
            "|---|---|" + "---|" * len(KINDS) + "---|"]
    for g in groups:
        rows.append(f"| {g['label'].replace(chr(10), ' ')} | {g['runs']} | "
                    + " | ".join(str(g[k]) for k, _, _ in KINDS) + f" | {', '.join(g['dirs'])} |")
    return "\n".join(rows) + "\n"


def main(args) -> int:
    groups = read_groups(args.dirs)
    args.out.mkdir(parents=True, exist_ok=True)
    n = len(groups)
    fig, ax = plt.subplots(figsize=(max(6.0, 2.4 * n + 1.5), 4.8), constrained_layout=True)
    width = 0.8 / len(KINDS)
    x = np.arange(n)
    # Shares of each group's runs (groups may have different numbers of runs), counts written on top.
    share = {k: [100.0 * g[k] / max(1, g["runs"]) for g in groups] for k, _, _ in KINDS}
    top = max(1.0, max(max(v) for v in share.values()))
    for j, (key, name, colour) in enumerate(KINDS):
        bars = ax.bar(x + (j - (len(KINDS) - 1) / 2) * width, share[key], width, label=name, color=colour)
        for b, v, g in zip(bars, share[key], groups):
            ax.text(b.get_x() + b.get_width() / 2, v + 0.01 * top, str(g[key]), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x, [f"{_tick_label(g['label'])}\n{g['runs']} runs" for g in groups], fontsize=8)
    ax.set_ylabel("share of the runs [%] (counts on the bars)")
    ax.set_ylim(0, top * 1.15)
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(axis="y", alpha=0.3)
    ax.set_title(args.title or f"{groups[0]['scenario']}: failing runs by kind", fontsize=10)
    fig.savefig(args.out / "sweep.png", dpi=110)
    plt.close(fig)
    (args.out / "sweep.md").write_text(markdown(groups))
    print(markdown(groups), end="")
    print("wrote", args.out / "sweep.png")
    return 0
