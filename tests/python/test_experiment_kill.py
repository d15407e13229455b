"""An experiment killed with SIGKILL in the middle (the whole process group, workers included) and
started again writes a runs.csv byte for byte equal to an uninterrupted one."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ARGS = ["experiment", "paper", "--scenario", "straight_corridor", "--layouts", "1,4", "--runs", "4", "--fast",
        "--no-baselines", "--no-figures", "--workers", "2", "--set", "run.timeout_s=20"]
N_RUNS = 8


def _command(out: Path) -> list:
    return [sys.executable, "-m", "afnav", *ARGS, "--out", str(out)]


def _records(out: Path) -> list:
    return sorted((out / "runs").glob("paper/layout-*/seed-*.json"))


@pytest.mark.slow
def test_killed_and_restarted_experiment_writes_the_same_runs_csv(tmp_path):
    env = dict(os.environ)
    whole, killed = tmp_path / "whole", tmp_path / "killed"
    subprocess.run(_command(whole), env=env, check=True, capture_output=True, timeout=600)
    assert len(_records(whole)) == N_RUNS

    proc = subprocess.Popen(_command(killed), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while not _records(killed) and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.01)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the main process and its workers, mid-run
        proc.wait(timeout=60)
    done = len(_records(killed))
    assert 1 <= done < N_RUNS, f"the kill came at {done} of {N_RUNS} runs: not in the middle"
    assert not (killed / "runs.csv").exists()
    time.sleep(0.5)  # orphans of the process group are gone (SIGKILL cannot be caught)

    subprocess.run(_command(killed), env=env, check=True, capture_output=True, timeout=600)
    assert len(_records(killed)) == N_RUNS
    assert (killed / "runs.csv").read_bytes() == (whole / "runs.csv").read_bytes()
    for a, b in zip(_records(whole), _records(killed)):
        assert a.name == b.name and a.read_text().replace(str(whole), "") == b.read_text().replace(str(killed), "")
