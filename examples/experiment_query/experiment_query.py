"""Query a whole experiment's per-tick series with SQL (DuckDB), without loading it into Python.

    python examples/experiment_query/experiment_query.py out/paper

Every run of `afnav experiment` keeps its series as runs/<variant>/layout-<L>/seed-<S>.parquet
(one row per 0.1 s tick) and the experiment its per-run table as runs.parquet. DuckDB reads all
the series files as one table (the variant, layout and seed come from each file's name) and joins
the per-run table; this prints, per variant and layout: runs, ticks, the share of ticks each layer
acted, how far the layers moved the guidance's turn rate on average, and the closest clearance.
"""

import argparse
import sys
from pathlib import Path

import duckdb

QUERY = """
WITH ticks AS (
    SELECT regexp_extract(filename, 'runs/([^/]+)/layout-([^/]+)/seed-([0-9]+)', 1) AS variant,
           regexp_extract(filename, 'runs/([^/]+)/layout-([^/]+)/seed-([0-9]+)', 2) AS layout,
           regexp_extract(filename, 'runs/([^/]+)/layout-([^/]+)/seed-([0-9]+)', 3)::INT AS seed,
           layer, omega_cmd_rad_s, omega_in_rad_s, clearance_m
    FROM read_parquet($series, filename = true)
),
per_layout AS (
    SELECT variant, layout, count(DISTINCT seed) AS runs, count(*) AS ticks,
           avg((layer = 'CA')::INT) AS share_CA, avg((layer = 'OA')::INT) AS share_OA,
           avg((layer = 'RCF')::INT) AS share_RCF, avg((layer LIKE 'AFF%')::INT) AS share_AFF,
           avg(abs(omega_cmd_rad_s - omega_in_rad_s)) AS mean_turn_change_rad_s,
           min(clearance_m) AS min_clearance_m
    FROM ticks GROUP BY variant, layout
),
outcomes AS (
    SELECT variant, CAST(layout AS VARCHAR) AS layout, sum((outcome = 'reached')::INT) AS runs_reached
    FROM read_parquet($runs) GROUP BY ALL
)
SELECT p.*, o.runs_reached
FROM per_layout p JOIN outcomes o USING (variant, layout)
ORDER BY variant, length(layout), layout
"""


def query(experiment_dir: Path):
    """The per-(variant, layout) rows: (column names, rows)."""
    d = Path(experiment_dir)
    series = sorted(d.glob("runs/*/*/*.parquet"))
    if not series or not (d / "runs.parquet").is_file():
        raise SystemExit(f"{d}: no runs/*/*/*.parquet or runs.parquet (is it an `afnav experiment` folder?)")
    rel = duckdb.sql(QUERY, params={"series": [str(p) for p in series], "runs": str(d / "runs.parquet")})
    return rel.columns, rel.fetchall()


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("experiment_dir", type=Path)
    args = p.parse_args(argv)
    cols, rows = query(args.experiment_dir)
    print(" | ".join(cols))
    for r in rows:
        print(" | ".join(f"{v:.3f}" if isinstance(v, float) else str(v) for v in r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
