"""What an experiment runs: one RunSpec per (variant, layout, seed), and where its results go."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

TABLE1 = tuple(str(n) for n in range(1, 11))

# Variants: the paper's controller on a layout, and the two baselines of docs/experiment.md.
PAPER = "paper"                  # full layered controller, the layout as given
SINGLE_SENSOR = "single-sensor"  # the same layers with one forward sonar near the centre
GUIDANCE_ONLY = "guidance-only"  # waypoint guidance alone, no reactive layers
VARIANTS = (PAPER, SINGLE_SENSOR, GUIDANCE_ONLY)
BASELINE_LAYOUT = {SINGLE_SENSOR: "single-forward", GUIDANCE_ONLY: "none"}


@dataclass(frozen=True, order=True)
class RunSpec:
    variant: str
    layout: str
    seed: int
    fast: bool = False  # fast sonar path instead of the full chain
    floor: str = ""     # the suite's floor (its scenario's name); "" in a one-scenario experiment

    def validate(self) -> None:
        if self.variant not in VARIANTS:
            raise ValueError(f"RunSpec.variant = {self.variant!r}: must be one of {', '.join(VARIANTS)}")
        if not isinstance(self.seed, int) or self.seed < 0:
            raise ValueError(f"RunSpec.seed = {self.seed!r}: must be an integer >= 0")

    @property
    def key(self) -> str:
        floor = f"{self.floor}/" if self.floor else ""
        return f"{self.variant}/{floor}layout-{self.layout}/seed-{self.seed:04d}"

    def paths(self, out_dir: Path) -> tuple[Path, Path]:
        """(time series parquet, per-run JSON) under out_dir/runs/."""
        base = Path(out_dir) / "runs" / self.variant
        base = (base / self.floor if self.floor else base) / f"layout-{self.layout}"
        return base / f"seed-{self.seed:04d}.parquet", base / f"seed-{self.seed:04d}.json"

    def as_dict(self) -> dict:
        return asdict(self)


def make_plan(layouts=TABLE1, runs_per_layout: int = 15, first_seed: int = 1, seeds=None,
              baselines: bool = True, fast: bool = False) -> list[RunSpec]:
    """Every (layout, seed) of the paper's experiment, plus the baselines on the same seeds."""
    if seeds is None:
        if runs_per_layout < 1:
            raise ValueError(f"runs_per_layout = {runs_per_layout}: must be >= 1")
        seeds = range(first_seed, first_seed + runs_per_layout)
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("seeds: the experiment needs at least one seed")
    layouts = [str(x) for x in layouts]
    if not layouts:
        raise ValueError("layouts: the experiment needs at least one layout")
    # Seed-major order: an interrupted experiment has covered every layout (and baseline) equally.
    plan = []
    for s in seeds:
        plan += [RunSpec(PAPER, lay, s, fast) for lay in layouts]
        if baselines:
            plan += [RunSpec(v, BASELINE_LAYOUT[v], s, fast) for v in (SINGLE_SENSOR, GUIDANCE_ONLY)]
    for spec in plan:
        spec.validate()
    return plan
