"""Fuzzing: a long randomised run of the controller's tick, of the sonar's processing of recordings
and of the scenario reader. Reports what ran, the invalid frames the controller saw, and the
failures: NaN or out-of-limit commands, crashes (a part's process killed by a signal) and, for the
reader, exceptions other than ScenarioError. Exit status 1 if any.

- controller: LayeredController.step in C++ (sim/fuzz/controller_fuzz.hpp) on random layouts (1..8
  sensors), grids and parameters, with hostile frames every tick: all NaN, +-inf, huge, negative,
  all zero, missing, the same frame again, stale marks, special values sprinkled into the cells
  the tick reads (or anywhere), random and non-finite inputs and odometry. --ticks in chunks of
  --chunk-ticks, each in its own process (so a crash is counted, not fatal).
- process(recording): ErtisSimulator.process on hostile recordings (NaN, inf, huge, zeros, noise;
  wrong channel counts and too few samples must raise ValueError), each energyscape then stepped
  through a controller on the simulator's grid.
- scenario reader: random TOML built from the scenario keys, and the shipped scenarios mutated
  (values replaced, keys dropped or renamed, lines cut, bytes flipped): load_scenario must load
  them or raise ScenarioError."""

from __future__ import annotations

import json
import math
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def add_arguments(p) -> None:
    p.add_argument("--ticks", type=int, default=1_000_000, help="controller ticks [1000000]")
    p.add_argument("--chunk-ticks", type=int, default=100_000, help="controller ticks per process [100000]")
    p.add_argument("--recordings", type=int, default=60, help="recordings through process() [60]")
    p.add_argument("--scenarios", type=int, default=3000, help="random and mutated scenario files [3000]")
    p.add_argument("--seed", type=int, default=1, help="first seed [1]")
    p.add_argument("--out", type=Path, default=None, help="write bench_fuzz.json here")


# --- the parts, each run in a child process ------------------------------------------------------

def _controller_part(seed: int, ticks: int) -> dict:
    from afnav._core import world

    return dict(world._fuzz_controller(seed=seed, ticks=ticks, ticks_per_config=200))


def _hostile_recording(rng, channels: int, samples: int):
    import numpy as np

    kind = rng.randrange(7)
    if kind == 0:
        return np.full((channels, samples), np.nan, np.float32), "nan"
    if kind == 1:
        return np.full((channels, samples), np.inf if rng.random() < 0.5 else -np.inf, np.float32), "inf"
    if kind == 2:
        return np.full((channels, samples), 3.4e38, np.float32), "huge"
    if kind == 3:
        return np.zeros((channels, samples), np.float32), "zeros"
    r = np.random.default_rng(rng.randrange(1 << 30))
    x = (r.standard_normal((channels, samples)) * 10 ** rng.uniform(-6, 3)).astype(np.float32)
    if kind == 5:  # sprinkles
        for _ in range(rng.randrange(1, 20)):
            x[rng.randrange(channels), rng.randrange(samples)] = rng.choice([np.nan, np.inf, -np.inf, 3.4e38, -3.4e38])
    return x, "noise" if kind != 5 else "sprinkled"


def _process_part(seed: int, n: int) -> dict:
    import numpy as np

    import afnav
    from afnav import sonar
    from afnav.scenario import _mic_csv

    rng = random.Random(seed)
    grid = afnav.PolarGrid(0.5, 2.0, 120, -math.pi / 2, math.pi / 2, 31)  # small: a call takes ms, not 0.1 s
    sim = sonar.ErtisSimulator(microphones_csv=_mic_csv(), grid=grid)
    ctrl = afnav.control.LayeredController(layout=[afnav.SensorMount(0.0, 0.0, 0.1)], grid=grid)
    lim = ctrl.params.limits
    out = {"recordings": 0, "rejected": 0, "invalid_frames": 0, "bad_commands": 0, "unexpected": 0, "first_bad": ""}
    for _ in range(n):
        channels = sim.n_mics if rng.random() < 0.85 else rng.choice([0, 1, sim.n_mics - 1, sim.n_mics + 1])
        samples = sim.recording_samples if rng.random() < 0.8 else rng.choice(
            [1, 100, len(sim.call) - 1, len(sim.call), sim.recording_samples // 2, sim.recording_samples * 2])
        rec, kind = _hostile_recording(rng, max(channels, 1), max(samples, 1))
        if channels == 0:
            rec = rec[:0]
        out["recordings"] += 1
        try:
            e = sim.process(rec)
        except ValueError:
            out["rejected"] += 1
            continue
        except Exception as x:  # noqa: BLE001 - counted
            out["unexpected"] += 1
            out["first_bad"] = out["first_bad"] or f"process({kind}, {channels}x{samples}): {type(x).__name__}: {x}"
            continue
        r = ctrl.step([e], v_in_m_s=rng.uniform(-0.5, 0.5), omega_in_rad_s=rng.uniform(-2, 2))
        out["invalid_frames"] += len(r.sensors_invalid)
        if not (math.isfinite(r.v_m_s) and math.isfinite(r.omega_rad_s) and lim.v_min_m_s <= r.v_m_s <= lim.v_max_m_s
                and abs(r.omega_rad_s) <= lim.omega_max_rad_s):
            out["bad_commands"] += 1
            out["first_bad"] = out["first_bad"] or f"{kind}: v = {r.v_m_s}, omega = {r.omega_rad_s}"
    return out


_VALUES = [0, 1, -1, 0.5, -0.5, 1e9, -1e9, 1e-300, 3, 2.2, "x", "", "4", True, False, [], {}, [0, 0], [1.0, 2.0],
           [[0, 0], [1, 0]], [[0, 0], [0, 0]], [1, 2, 3], {"a": 1}, [{"a": 1}], 400, 0.0]


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v) if not isinstance(v, float) or math.isfinite(v) else ("nan" if v != v else "inf")
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return "{" + ", ".join(f"{k} = {_toml_value(x)}" for k, x in v.items()) + "}"


def _random_value(rng):
    r = rng.random()
    if r < 0.1:
        return rng.choice([float("nan"), float("inf"), -float("inf")])
    if r < 0.5:
        import copy

        return copy.deepcopy(rng.choice(_VALUES))  # never the shared constant (mutations append to lists)
    return rng.uniform(-20, 20)


def _mutate(rng, data):
    """A copy of a scenario table with one to four random changes."""
    import copy

    from afnav import scenario as S

    d = copy.deepcopy(data)
    for _ in range(rng.randint(1, 4)):
        # a random path into the table
        node, path = d, []
        while isinstance(node, (dict, list)) and node and rng.random() < 0.8:
            key = rng.choice(list(node.keys())) if isinstance(node, dict) else rng.randrange(len(node))
            parent, node = node, node[key]
            path.append((parent, key))
        if not path:
            d[rng.choice(sorted(S._TOP_KEYS) + ["bogus"])] = _random_value(rng)
            continue
        parent, key = path[-1]
        op = rng.randrange(4)
        if op == 0 and isinstance(parent, dict):
            del parent[key]
        elif op == 1 and isinstance(parent, dict):
            parent[key + "_x"] = parent.pop(key)
        elif op == 2 and isinstance(parent, list):
            parent.append(copy.deepcopy(parent[key]) if rng.random() < 0.5 else _random_value(rng))
        else:
            parent[key] = _random_value(rng)
    return d


def _dump(data, prefix="") -> str:
    """A TOML text of a table (its tables as [sections], deeper ones and arrays of tables inline)."""
    lines, tables = [], []
    for k, v in data.items():
        if isinstance(v, dict) and v and all(isinstance(x, (dict, list, int, float, str, bool)) for x in v.values()):
            tables.append((k, v))
        else:
            lines.append(f"{json.dumps(k)} = {_toml_value(v)}")
    for k, v in tables:
        name = f"{prefix}{json.dumps(k)}"
        lines.append(f"[{name}]")
        lines += [f"{json.dumps(a)} = {_toml_value(b)}" for a, b in v.items()]
    return "\n".join(lines) + "\n"


def _scenario_part(seed: int, n: int) -> dict:
    import tomllib
    from importlib import resources

    from afnav import scenario as S

    rng = random.Random(seed)
    shipped = []
    for name in S.names():
        text = resources.files("afnav.scenarios").joinpath(f"{name}.toml").read_text()
        shipped.append((text, tomllib.loads(text)))
    out = {"scenarios": 0, "loaded": 0, "rejected": 0, "unexpected": 0, "first_bad": [], "kinds": {}}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzz.toml"
        for i in range(n):
            text, data = rng.choice(shipped)
            r = rng.random()
            if r < 0.5:
                body, kind = _dump(_mutate(rng, data)), "mutated table"
            elif r < 0.7:  # the text itself: a line cut, dropped or doubled, a byte flipped
                lines = text.splitlines()
                k = rng.randrange(len(lines))
                op = rng.randrange(4)
                if op == 0:
                    lines[k] = lines[k][: rng.randrange(len(lines[k]) + 1)]
                elif op == 1:
                    del lines[k]
                elif op == 2:
                    lines.insert(k, lines[k])
                else:
                    b = bytearray(lines[k].encode())
                    if b:
                        b[rng.randrange(len(b))] = rng.randrange(32, 127)
                    lines[k] = b.decode("latin-1")
                body, kind = "\n".join(lines) + "\n", "mutated text"
            elif r < 0.85:
                body, kind = _dump({k: _random_value(rng) if rng.random() < 0.5 else data.get(k, {})
                                    for k in rng.sample(sorted(S._TOP_KEYS), rng.randint(0, len(S._TOP_KEYS)))}), "random"
            else:
                fault = {"sensor": rng.choice([0, 1, 2, -1, 9, 0.5, "0"]),
                         "kind": rng.choice(["dead", "nan", "stale", "noise", "delay", "x", 3])}
                for key in ("from_s", "to_s", "factor", "delay_ticks"):
                    if rng.random() < 0.4:
                        fault[key] = _random_value(rng)
                d = dict(data)
                d["faults"] = [fault] * rng.randint(1, 2)
                body, kind = _dump(d), "faults"
            out["kinds"][kind] = out["kinds"].get(kind, 0) + 1
            path.write_text(body, encoding="utf-8", errors="replace")
            out["scenarios"] += 1
            try:
                sc = S.load_scenario(path)
                sc.faults()
                out["loaded"] += 1
            except S.ScenarioError:
                out["rejected"] += 1
            except Exception as x:  # noqa: BLE001 - what this part looks for
                out["unexpected"] += 1
                if len(out["first_bad"]) < 5:
                    out["first_bad"].append(f"case {i} ({kind}): {type(x).__name__}: {x}\n{body[:400]}")
    return out


def _in_child(part: str, seed: int, n: int) -> tuple[dict | None, str]:
    """Runs a part in a new Python process: (its result, '') or (None, what killed it)."""
    code = (f"import json, sys; from afnav.bench import fuzz; "
            f"print('FUZZ-RESULT ' + json.dumps(fuzz.{part}({seed}, {n})))")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    for line in p.stdout.splitlines():
        if line.startswith("FUZZ-RESULT "):
            return json.loads(line[len("FUZZ-RESULT "):]), ""
    how = f"signal {-p.returncode}" if p.returncode < 0 else f"exit status {p.returncode}"
    return None, f"{part}(seed={seed}, n={n}): {how}; stderr: {p.stderr.strip()[-800:]}"


def main(args) -> int:
    from tqdm.auto import tqdm

    t0 = time.perf_counter()
    crashes: list[str] = []
    ctrl = {"ticks": 0, "configs": 0, "configs_rejected": 0, "frames": 0, "invalid_frames": 0, "missing_frames": 0,
            "stale_sensors": 0, "blind_ticks": 0, "bad_commands": 0, "first_bad": ""}
    chunks = [min(args.chunk_ticks, args.ticks - k) for k in range(0, args.ticks, max(1, args.chunk_ticks))]
    for k, n in enumerate(tqdm(chunks, desc="controller", unit="chunk")):
        r, crash = _in_child("_controller_part", args.seed + k, n)
        if r is None:
            crashes.append(crash)
            continue
        for key in ctrl:
            ctrl[key] = ctrl[key] + r[key] if key != "first_bad" else (ctrl[key] or r[key])
    t1 = time.perf_counter()
    proc, crash = _in_child("_process_part", args.seed, args.recordings) if args.recordings else ({}, "")
    if crash:
        crashes.append(crash)
    t2 = time.perf_counter()
    scen, crash = _in_child("_scenario_part", args.seed, args.scenarios) if args.scenarios else ({}, "")
    if crash:
        crashes.append(crash)
    t3 = time.perf_counter()
    proc, scen = proc or {}, scen or {}
    report = {"controller": ctrl, "process": proc, "scenario": scen, "crashes": crashes,
              "seconds": {"controller": t1 - t0, "process": t2 - t1, "scenario": t3 - t2}}
    print(f"controller: {ctrl['ticks']} ticks, {ctrl['configs']} random controllers ({ctrl['configs_rejected']} refused "
          f"by validation), {ctrl['frames']} frames of which {ctrl['invalid_frames']} invalid, "
          f"{ctrl['missing_frames']} missing, {ctrl['stale_sensors']} stale sensor-ticks, {ctrl['blind_ticks']} blind "
          f"ticks; NaN or out-of-limit commands: {ctrl['bad_commands']} ({t1 - t0:.1f} s)")
    if ctrl["first_bad"]:
        print(f"  first: {ctrl['first_bad']}")
    if proc:
        print(f"process(recording): {proc['recordings']} recordings, {proc['rejected']} rejected (ValueError), "
              f"{proc['invalid_frames']} invalid frames for the controller; NaN or out-of-limit commands: "
              f"{proc['bad_commands']}; other exceptions: {proc['unexpected']} ({t2 - t1:.1f} s)")
        if proc["first_bad"]:
            print(f"  first: {proc['first_bad']}")
    if scen:
        print(f"scenario reader: {scen['scenarios']} files ({', '.join(f'{v} {k}' for k, v in sorted(scen['kinds'].items()))}): "
              f"{scen['loaded']} loaded, {scen['rejected']} ScenarioError, {scen['unexpected']} other exceptions "
              f"({t3 - t2:.1f} s)")
        for b in scen["first_bad"]:
            print("  " + b.replace("\n", "\n    "))
    print(f"crashes: {len(crashes)}")
    for c in crashes:
        print("  " + c)
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "bench_fuzz.json").write_text(json.dumps(report, indent=1))
    failed = (ctrl["bad_commands"] + proc.get("bad_commands", 0) + proc.get("unexpected", 0) + scen.get("unexpected", 0)
              + len(crashes))
    return 1 if failed else 0
