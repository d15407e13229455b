"""The paper's experiment: every sensor layout, many seeded runs, metrics, tables and figures."""

from .execute import run_one, run_plan
from .metrics import DeadlockRule, run_metrics
from .plan import RunSpec, make_plan

__all__ = ["DeadlockRule", "RunSpec", "make_plan", "run_metrics", "run_one", "run_plan"]
