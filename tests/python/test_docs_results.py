"""Every measurement record in docs/results/ is a rectangular CSV naming the commit it was measured
at and, where it holds a measured value, the command that reproduces it."""

import csv
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[2] / "docs"
# runs.csv: an experiment's own output (its overrides and sonar mode are in the summary.json beside it).
RECORDS = sorted(p for p in (DOCS / "results").rglob("*.csv") if p.name != "runs.csv")


@pytest.mark.parametrize("path", RECORDS, ids=[str(p.relative_to(DOCS)) for p in RECORDS])
def test_a_record_is_a_table_with_its_commit_and_command(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    assert body, f"{path.name}: no rows"
    bad = [i + 2 for i, r in enumerate(body) if len(r) != len(header)]
    assert not bad, f"{path.name}: lines {bad} have not the header's {len(header)} fields (a comma unquoted?)"
    assert "commit" in header, f"{path.name}: no commit column"
    assert all(r[header.index("commit")] for r in body), f"{path.name}: a row without its commit"
    if "value" in header or any(h.endswith("x_real_time") for h in header):
        assert "command" in header, f"{path.name}: measured values without the command"

