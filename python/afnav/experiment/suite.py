"""The scenario suite: generated floors in two fixed, disjoint splits, every layout on each.

Floor k (k = 0, 1, ...) of a split is the generated floor of seed ``SPLIT_FIRST_SEED[split] + k``
at level ``LEVEL_CYCLE[k % 3]``: ``train`` floors come from seeds 1000-1999, ``test`` floors from
2000-2999, so the two never share a floor. Tune on ``train``; measure on ``test`` (docs/suite.md).
Scenario files (imported floor plans, hand-made floors) join a suite as the split ``added``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .plan import PAPER, TABLE1, RunSpec

SPLIT_FIRST_SEED = {"train": 1000, "test": 2000}
SPLIT_SEEDS_PER_SPLIT = 1000  # a split's floors are seeds first .. first + 999
LEVEL_CYCLE = ("easy", "medium", "hard")
DEFAULT_FLOORS = 8  # floors per split in the default suite (fits its 5 min budget, docs/suite.md)


@dataclass(frozen=True)
class Floor:
    split: str
    seed: int   # the generator's seed
    level: str  # easy, medium, hard

    path: str = ""  # a floor added as a file (split ADDED): its path

    @property
    def name(self) -> str:
        return f"{ADDED}-{Path(self.path).stem}" if self.path else f"{self.split}-{self.seed:04d}-{self.level}"


def suite_floors(splits=("train", "test"), floors_per_split: int = DEFAULT_FLOORS) -> list[Floor]:
    out = []
    for split in splits:
        if split not in SPLIT_FIRST_SEED:
            raise ValueError(f"split = {split!r}: must be one of {', '.join(SPLIT_FIRST_SEED)}")
        if not 1 <= floors_per_split <= SPLIT_SEEDS_PER_SPLIT:
            raise ValueError(f"floors = {floors_per_split!r}: must be in 1..{SPLIT_SEEDS_PER_SPLIT}")
        out += [Floor(split, SPLIT_FIRST_SEED[split] + k, LEVEL_CYCLE[k % len(LEVEL_CYCLE)])
                for k in range(floors_per_split)]
    return out


def build_floors(floors: list[Floor], out_dir: Path, overrides=()) -> dict:
    """Generate every floor, write it to out_dir/floors/<name>.toml, and load it with the
    ``--set`` overrides: floor name -> Scenario."""
    from ..floors.generate import generate, to_toml
    from ..scenario import load_scenario

    folder = Path(out_dir) / "floors"
    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for f in floors:
        path = folder / f"{f.name}.toml"
        data = generate(f.seed, f.level)
        data["name"] = f.name
        path.write_text(to_toml(data))
        out[f.name] = load_scenario(path, overrides)
    return out


ADDED = "added"  # the split of floors given as files (--add): imported maps, hand-made floors


def load_added(paths, overrides=()) -> tuple[list[Floor], dict]:
    """Scenario files added to a suite (``--add``), each checked feasible and measured: (floors of
    split ``added``, floor name -> Scenario). A file's floor is named ``added-<file stem>``."""
    from ..floors.feasibility import require_feasible
    from ..scenario import load_scenario, parse_scenario

    floors, scenarios = [], {}
    for k, path in enumerate(paths):
        sc = load_scenario(path, overrides)
        diff = require_feasible(sc).difficulty
        name = f"{ADDED}-{Path(path).stem}"
        if name in scenarios:
            raise ValueError(f"--add {path}: a floor named {name!r} is added already")
        data = dict(sc.data, name=name, floor={**sc.data.get("floor", {}), "measured": diff.as_dict()})
        floors.append(Floor(ADDED, k, diff.level, str(path)))
        scenarios[name] = parse_scenario(data, sc.source)
    return floors, scenarios


def make_suite_plan(floors: list[Floor], layouts=TABLE1, runs_per_floor: int = 1, first_seed: int = 1,
                    fast: bool = False) -> list[RunSpec]:
    """Every (floor, layout, seed), seed-major so an interrupted suite has covered every floor."""
    if runs_per_floor < 1:
        raise ValueError(f"runs = {runs_per_floor}: must be >= 1")
    layouts = [str(x) for x in layouts]
    if not layouts:
        raise ValueError("layouts: the suite needs at least one layout")
    plan = [RunSpec(PAPER, lay, s, fast, f.name) for s in range(first_seed, first_seed + runs_per_floor)
            for f in floors for lay in layouts]
    for spec in plan:
        spec.validate()
    return plan
