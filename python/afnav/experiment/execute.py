"""Run an experiment's plan: locally on worker processes or on a Dask cluster; resumable.

Every run writes its time series (parquet) and then its JSON record, atomically; a run whose JSON
exists is not run again. Workers are processes (the C++ loop holds the GIL-free core busy), so the
default uses every core.
"""

from __future__ import annotations

import json
import os
import tempfile
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from tqdm.auto import tqdm

from ..export.run_dir import agent_columns
from .failures import contact_details, deadlock_details, missed_leg
from .metrics import DeadlockRule, run_metrics
from .plan import GUIDANCE_ONLY, RunSpec


def _atomic_write(path: Path, write) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def scenario_of(spec: RunSpec, scenario):
    """The scenario ``spec`` runs: ``scenario`` itself, or for a suite's spec (``spec.floor``) its
    floor's entry of the mapping floor name -> scenario."""
    if not spec.floor:
        return scenario
    if not isinstance(scenario, dict) or spec.floor not in scenario:
        raise ValueError(f"{spec.key}: floor {spec.floor!r} is not among the suite's floors")
    return scenario[spec.floor]


def contacts_by_kind(collisions: list) -> dict:
    """Contacts with walls (and furniture, free walls: every static segment), round objects
    (pillars, bins) and agents."""
    kinds = [e.get("kind", "?") for e in collisions]
    return {"contacts_wall": kinds.count("wall"), "contacts_round": kinds.count("circle"),
            "contacts_agent": kinds.count("agent")}


def simulate(spec: RunSpec, scenario):
    """One closed-loop run of ``scenario`` (or, for a suite's spec, of its floor's entry) for
    ``spec``: returns (series dict, summary dict, agents dict of AGENT_SERIES as (ticks, agents)
    arrays)."""
    from ..scenario import run_scenario

    scenario = scenario_of(spec, scenario)
    result = run_scenario(scenario, seed=spec.seed, layout=None if spec.variant == GUIDANCE_ONLY else spec.layout,
                          fast=spec.fast, reactive=spec.variant != GUIDANCE_ONLY)
    return result.series(), result.summary(), result.agent_series()


def run_one(spec: RunSpec, scenario, out_dir: str, rule: DeadlockRule = DeadlockRule()) -> dict:
    """Run ``spec`` unless its record exists in out_dir; return its record."""
    series_path, record_path = spec.paths(Path(out_dir))
    if record_path.exists():
        return json.loads(record_path.read_text())
    series, summary, agents = simulate(spec, scenario)
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.table({**series, **agent_columns(agents)})
    _atomic_write(series_path, lambda p: pq.write_table(table, p))
    reached_t_s = [w["t_s"] for w in summary["reached_waypoints"]]
    metrics = run_metrics(series, reached_t_s, summary["waypoints_total"], len(summary["collisions"]),
                          summary["outcome"], rule)
    record = {"spec": spec.as_dict(), "key": spec.key, **metrics, **contacts_by_kind(summary["collisions"]),
              "collision_events": summary["collisions"],
              "reached_waypoints": summary["reached_waypoints"], "series": str(series_path.relative_to(out_dir)),
              "contact_details": contact_details(series, agents, summary["collisions"]),
              "deadlock_details": deadlock_details(series, agents, metrics["deadlock_episodes"]),
              "missed_leg": missed_leg(series, reached_t_s)}
    _atomic_write(record_path, lambda p: Path(p).write_text(json.dumps(record, indent=1)))
    return record


def pending(plan: list[RunSpec], out_dir: Path) -> list[RunSpec]:
    return [s for s in plan if not s.paths(out_dir)[1].exists()]


def run_plan(plan: list[RunSpec], scenario, out_dir: Path, workers: int | None = None, scheduler: str | None = None,
             progress: bool = True, rule: DeadlockRule = DeadlockRule()) -> list[dict]:
    """Run every spec of ``plan`` not yet in out_dir, then return all records in plan order.

    ``scheduler``: a Dask scheduler address ("tcp://host:8786"); runs go to that cluster instead of
    local processes. ``workers``: local processes (default: every core)."""
    out_dir = Path(out_dir)
    todo = pending(plan, out_dir)
    bar = tqdm(total=len(plan), initial=len(plan) - len(todo), desc="runs", unit="run", disable=not progress)
    errors: list[tuple[RunSpec, BaseException]] = []
    if todo and scheduler:
        from dask.distributed import Client, as_completed as dask_completed

        with Client(scheduler) as client:
            futures = {client.submit(run_one, s, scenario, str(out_dir), rule, pure=False): s for s in todo}
            for fut in dask_completed(futures):
                try:
                    fut.result()
                except Exception as e:  # noqa: BLE001 - reported below, never lost
                    errors.append((futures[fut], e))
                bar.update()
    elif todo:
        n = workers or os.cpu_count() or 1
        if n == 1:
            for s in todo:
                try:
                    run_one(s, scenario, str(out_dir), rule)
                except Exception as e:  # noqa: BLE001
                    errors.append((s, e))
                bar.update()
        else:
            with ProcessPoolExecutor(max_workers=n) as pool:
                futures = {pool.submit(run_one, s, scenario, str(out_dir), rule): s for s in todo}
                for fut in as_completed(futures):
                    try:
                        fut.result()
                    except Exception as e:  # noqa: BLE001
                        errors.append((futures[fut], e))
                    bar.update()
    bar.close()
    if errors:
        lines = "\n".join(f"  {s.key}: {type(e).__name__}: {e}" for s, e in errors)
        raise RuntimeError(f"{len(errors)} of {len(todo)} runs failed (their results are not written):\n{lines}")
    return [json.loads(s.paths(out_dir)[1].read_text()) for s in plan]
