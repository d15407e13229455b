"""Run an experiment: the paper's (one scenario) or the scenario suite (generated floors).

paper: every Table I layout, 15 seeded runs each, plus baselines, on one scenario (the office).
Writes to --out: runs/<variant>/layout-N/seed-XXXX.{parquet,json} (every run's time series and
record), runs.csv (per-run table), per_layout.md, summary.json, and figures (heat map of all
trajectories, one trajectory figure per layout, a comparison of the layouts' metrics).

suite: the generated floors of the train and/or test split (docs/suite.md), every layout, --runs
seeds per floor (1 by default). Writes floors/<floor>.toml, runs/paper/<floor>/layout-N/...,
runs.csv, per_floor.md, per_layout.md, failures.md, summary.json (totals, per split, per level)
and figures (a sheet of floor thumbnails per split with the failures marked, metrics by level).

Both are resumable (runs already in --out are not run again) and run on every core by default,
or on a Dask cluster."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path


def add_arguments(p) -> None:
    p.add_argument("name", nargs="?", default="paper", choices=["paper", "suite"], help="which experiment [paper]")
    p.add_argument("--out", required=True, type=Path, help="output folder (resumable)")
    p.add_argument("--scenario", default="office", help="paper: scenario name or TOML path [office]")
    p.add_argument("--split", default="all", choices=["train", "test", "all", "added"],
                   help="suite: which generated floors [all: train and test]")
    p.add_argument("--floors", type=int, default=None, help="suite: floors per split [8]")
    p.add_argument("--add", action="append", default=[], metavar="FILE.toml",
                   help="suite: a scenario file (an imported map, a hand-made floor) to run as split 'added'; "
                        "repeatable; with --split added, only these")
    p.add_argument("--layouts", default="1,2,3,4,5,6,7,8,9,10", help="comma-separated layout names [Table I]")
    p.add_argument("--runs", type=int, default=None, help="runs per layout (paper) [15] or per floor and layout (suite) [1]")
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


def _run(plan, scenario, args, t0) -> tuple[list, list, float, int]:
    """Run the plan (or, with --report-only, report what of it is in --out): (the plan reported,
    records, wall clock since t0 [s], runs this invocation ran)."""
    from ..experiment import run_plan
    from ..experiment.execute import pending

    if args.report_only:
        done = [s for s in plan if s.paths(args.out)[1].exists()]
        if not done:
            raise ValueError(f"--report-only: no run of the plan is in {args.out}")
        print(f"reporting {len(done)} of the plan's {len(plan)} runs found in {args.out}")
        plan = done
    n_pending = len(pending(plan, args.out))
    records = run_plan(plan, scenario, args.out, workers=args.workers, scheduler=args.scheduler)
    return plan, records, time.perf_counter() - t0, n_pending


def suite_main(args) -> int:
    from ..experiment.report import bar_verdict
    from ..experiment.suite import ADDED, DEFAULT_FLOORS, build_floors, load_added, make_suite_plan, suite_floors
    from ..experiment.suite_figures import write_suite_figures
    from ..experiment.suite_report import summarise_suite, write_suite_tables

    if args.seeds or args.first_seed != 1 or args.scenario != "office" or args.no_baselines:
        raise ValueError("experiment suite: --scenario, --seeds, --first-seed and --no-baselines are for "
                         "experiment paper (the suite's runs use seeds 1..--runs on every floor, no baselines)")
    t0 = time.perf_counter()
    if args.split == "added" and not args.add:
        raise ValueError("experiment suite: --split added needs --add FILE.toml")
    splits = {"all": ("train", "test"), "added": ()}.get(args.split, (args.split,))
    floors = suite_floors(splits, args.floors or DEFAULT_FLOORS) if splits else []
    args.out.mkdir(parents=True, exist_ok=True)
    scenarios = build_floors(floors, args.out, args.overrides)
    added, added_scenarios = load_added(args.add, args.overrides)
    floors, scenarios = floors + added, {**scenarios, **added_scenarios}
    splits = tuple(splits) + ((ADDED,) if added else ())
    plan = make_suite_plan(floors, [s.strip() for s in args.layouts.split(",") if s.strip()], args.runs or 1,
                           fast=args.fast)
    plan, records, wall_s, n_run = _run(plan, scenarios, args, t0)
    info = {f.name: {"split": f.split, "level": f.level, "seed": f.seed,
                     "measured": scenarios[f.name].data["floor"]["measured"]} for f in floors}
    meta = {"experiment": "suite", "splits": list(splits), "floors": info, "overrides": list(args.overrides),
            "sonar": "fast path" if args.fast else "full chain", "wall_clock_s_this_invocation": wall_s,
            "runs_in_plan": len(plan), **_last_running_invocation(args.out / "summary.json", n_run, wall_s)}
    summary = summarise_suite(records, info, meta)
    written = write_suite_tables(records, info, summary, args.out)
    if not args.no_figures:
        written += write_suite_figures(records, scenarios, info, summary, args.out)
    for split, s in summary["splits"].items():
        print(f"{split}: {s['failing_runs']} of {s['runs']} runs fail; {s['runs_with_collision']} with a contact "
              f"(walls {s['contacts_wall']}, round objects {s['contacts_round']}, agents {s['contacts_agent']}), "
              f"{s['deadlocks']} deadlocks, {s['timeouts']} timeouts, waypoints reached "
              f"{s['waypoints_reached_fraction']:.0%}")
    print("\n".join(bar_verdict(summary, str(args.out / "failures.md"))))
    print(f"{len(plan)} runs in the plan; this invocation took {time.perf_counter() - t0:.1f} s; wrote {len(written)} "
          f"files to {args.out}")
    return 0


def main(args) -> int:
    if args.name == "suite":
        return suite_main(args)
    from ..experiment import make_plan
    from ..experiment.figures import write_figures
    from ..experiment.report import bar_verdict, summarise, write_tables
    from ..scenario import load_scenario

    if args.split != "all" or args.floors is not None or args.add:
        raise ValueError("experiment paper: --split, --floors and --add are for experiment suite")
    seeds = [int(s) for s in args.seeds.split(",")] if args.seeds else None
    plan = make_plan(layouts=[s.strip() for s in args.layouts.split(",") if s.strip()], runs_per_layout=args.runs or 15,
                     first_seed=args.first_seed, seeds=seeds, baselines=not args.no_baselines, fast=args.fast)
    scenario = load_scenario(args.scenario, args.overrides)
    args.out.mkdir(parents=True, exist_ok=True)
    plan, records, wall_s, n_pending = _run(plan, scenario, args, time.perf_counter())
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
