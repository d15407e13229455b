"""Reproduce the paper's experiment: every Table I layout, 15 seeded runs each, plus baselines.

Writes to --out: runs/<variant>/layout-N/seed-XXXX.{parquet,json} (every run's time series and
record), runs.csv (per-run table), per_layout.md, summary.json, and figures (heat map of all
trajectories, one trajectory figure per layout, a comparison of the layouts' metrics). Resumable:
runs already in --out are not run again. Runs on every core by default, or on a Dask cluster."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path


def add_arguments(p) -> None:
    p.add_argument("name", nargs="?", default="paper", choices=["paper"], help="which experiment [paper]")
    p.add_argument("--out", required=True, type=Path, help="output folder (resumable)")
    p.add_argument("--scenario", default="office", help="scenario name or TOML path [office]")
    p.add_argument("--layouts", default="1,2,3,4,5,6,7,8,9,10", help="comma-separated layout names [Table I]")
    p.add_argument("--runs", type=int, default=15, help="runs per layout [15]")
    p.add_argument("--first-seed", type=int, default=1, help="seed of the first run; run k uses first-seed + k [1]")
    p.add_argument("--seeds", default=None, help="explicit comma-separated seeds (overrides --runs/--first-seed)")
    p.add_argument("--fast", action="store_true", help="fast sonar path instead of the full chain")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="change one scenario value (TOML), e.g. --set controller.memory.horizon_s=0; repeatable")
    p.add_argument("--no-baselines", action="store_true", help="skip the single-sensor and guidance-only baselines")
    p.add_argument("--workers", type=int, default=None, help=f"local worker processes [all cores: {os.cpu_count()}]")
    p.add_argument("--scheduler", default=None, help="Dask scheduler address (tcp://host:port): run there instead")
    p.add_argument("--no-figures", action="store_true", help="write tables only")
    p.add_argument("--report-only", action="store_true",
                   help="run nothing: report the runs of the plan already in --out (e.g. of an interrupted experiment)")


def _last_running_invocation(summary_path, n_run: int, wall_s: float) -> dict:
    """The wall clock of the last invocation that ran runs, and how many it ran: this one's when it
    ran any, else carried over from the summary already in --out (a report-only invocation, or one
    that found every run done, keeps the timing of the one that ran them)."""
    if n_run == 0 and summary_path.exists():
        old = json.loads(summary_path.read_text())
        if "wall_clock_s_last_running_invocation" in old:
            return {k: old[k] for k in ("wall_clock_s_last_running_invocation", "runs_run_by_it")}
    return {"wall_clock_s_last_running_invocation": wall_s, "runs_run_by_it": n_run}


def main(args) -> int:
    from ..experiment import make_plan, run_plan
    from ..experiment.execute import pending
    from ..experiment.figures import write_figures
    from ..experiment.report import bar_verdict, summarise, write_tables
    from ..scenario import load_scenario

    seeds = [int(s) for s in args.seeds.split(",")] if args.seeds else None
    plan = make_plan(layouts=[s.strip() for s in args.layouts.split(",") if s.strip()], runs_per_layout=args.runs,
                     first_seed=args.first_seed, seeds=seeds, baselines=not args.no_baselines, fast=args.fast)
    scenario = load_scenario(args.scenario, args.overrides)
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    if args.report_only:
        done = [s for s in plan if s.paths(args.out)[1].exists()]
        if not done:
            raise ValueError(f"--report-only: no run of the plan is in {args.out}")
        print(f"reporting {len(done)} of the plan's {len(plan)} runs found in {args.out}")
        plan = done
    n_pending = len(pending(plan, args.out))
    records = run_plan(plan, scenario, args.out, workers=args.workers, scheduler=args.scheduler)
    wall_s = time.perf_counter() - t0
    meta = {"scenario": str(args.scenario), "overrides": list(args.overrides), "sonar": "fast path" if args.fast else "full chain",
            "wall_clock_s_this_invocation": wall_s, "runs_in_plan": len(plan),
            **_last_running_invocation(args.out / "summary.json", n_pending, wall_s)}
    summary = summarise(records, meta)
    written = write_tables(records, summary, args.out)
    if not args.no_figures:
        written += write_figures(records, scenario, args.out, sonar=meta["sonar"])
    print(json.dumps({k: summary[k] for k in ("runs", "runs_with_collision", "collisions", "deadlocks", "timeouts",
                                               "waypoints_reached_fraction", "min_clearance_m")}, indent=1))
    print("\n".join(bar_verdict(summary, str(args.out / "failures.md"))))
    print(f"{len(plan)} runs in the plan; this invocation took {wall_s:.1f} s; wrote {len(written)} files to {args.out}")
    return 0
