"""What the controller knew when a run touched an agent: the robot, the agent's outline and the echo
memory's points at three ticks before and at the first contact with an agent (docs/experiment.md,
"What still fails").

    python examples/contact_diagnosis/contact_diagnosis.py --layout 3 --seed 1 --out contact.png
    python examples/contact_diagnosis/contact_diagnosis.py --layout 1 --seed 7 --out contact.png

Reruns the run (runs are bit-identical for a seed) with the memory's points recorded, up to the
first contact with an agent, and prints failures.perception()'s verdict for it.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from afnav.experiment.failures import perception, perception_sentence  # noqa: E402
from afnav.plots.trajectory import draw_map  # noqa: E402
from afnav.scenario import load_scenario, run_scenario  # noqa: E402

ROBOT_RADIUS_M = 0.2


def agent_patch(spec, x, y, heading):
    """The agent's outline at (x, y, heading): a circle or its box."""
    if spec.shape == "circle":
        return Circle((x, y), spec.radius_m, fc="tab:red", alpha=0.25, ec="tab:red", lw=1.5, zorder=5)
    u = np.array([np.cos(heading), np.sin(heading)])
    n = np.array([-u[1], u[0]])
    hl, hw = 0.5 * spec.length_m * u, 0.5 * spec.width_m * n
    c = np.array([x, y])
    return Polygon([c - hl - hw, c + hl - hw, c + hl + hw, c - hl + hw], closed=True, fc="tab:red", alpha=0.25,
                   ec="tab:red", lw=1.5, zorder=5)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--layout", default="3")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--fast", action="store_true", help="the sonar's fast path")
    p.add_argument("--before", type=float, nargs="+", default=[2.0, 1.0, 0.0], help="seconds before the contact")
    p.add_argument("--out", default="contact.png")
    a = p.parse_args()
    scenario = load_scenario("office")
    # The first contact with an agent, from a plain run; then the same run with the points kept.
    first = run_scenario(scenario, a.seed, layout=a.layout, fast=a.fast)
    hits = [c for c in first.raw["collisions"] if c["kind"] == "agent"]
    if not hits:
        raise SystemExit(f"layout {a.layout} seed {a.seed}: no contact with an agent")
    hit = hits[0]
    r = run_scenario(scenario, a.seed, layout=a.layout, fast=a.fast, record_obstacle_points=True,
                     timeout_s=hit["t_s"] + 0.2)
    s, raw = r.series(), r.raw
    t = np.asarray(s["t_s"])
    k_hit = int(np.searchsorted(t, hit["t_s"], side="right")) - 1
    i = int(hit["index"])
    spec = scenario.world_spec().agents[i]
    verdict = perception(t, raw["agent_memory_gap_m"][:, i], raw["agent_seen_gap_m"][:, i], k_hit,
                         raw["agent_memory_clearance_m"][:, i])
    print(f"layout {a.layout} seed {a.seed}: contact with {hit['what']} at {hit['t_s']:.1f} s; "
          f"{perception_sentence(verdict)}")
    fig, axes = plt.subplots(1, len(a.before), figsize=(4.2 * len(a.before), 4.9), constrained_layout=True)
    for ax, dt in zip(np.atleast_1d(axes), a.before):
        k = max(k_hit - int(round(dt / 0.1)), 0)
        # The points the guidance got at tick k + 1 are the memory after tick k's step, in the
        # robot frame of tick k.
        pts = r.obstacle_points(min(k + 1, len(t) - 1), frame="robot")
        x, y, h = s["x_m"][k], s["y_m"][k], s["heading_rad"][k]
        c, sn = np.cos(h), np.sin(h)
        world = np.column_stack([x + c * pts[:, 0] - sn * pts[:, 1], y + sn * pts[:, 0] + c * pts[:, 1]])
        draw_map(ax, scenario, agents=False, waypoints=False, start_zone=False)
        ax.add_patch(agent_patch(spec, raw["agent_x_m"][k, i], raw["agent_y_m"][k, i], raw["agent_heading_rad"][k, i]))
        ax.add_patch(Circle((x, y), ROBOT_RADIUS_M, fc="tab:blue", alpha=0.3, ec="tab:blue", lw=1.5, zorder=6))
        ax.plot([x, x + 0.3 * c], [y, y + 0.3 * sn], "-", color="tab:blue", lw=2, zorder=7)
        ax.plot(world[:, 0], world[:, 1], ".", color="k", ms=3, zorder=8, label="echo memory")
        ax.set_xlim(x - 1.3, x + 1.3)
        ax.set_ylim(y - 1.3, y + 1.3)
        ax.set_title(f"{t[k]:.1f} s ({'contact' if dt == 0 else f'{dt:.1f} s before'}), "
                     f"V {s['v_m_s'][k]:.2f} m/s, {s['layer'][k]}", fontsize=9)
    np.atleast_1d(axes)[0].legend(loc="lower left", fontsize=8)
    fig.suptitle(f"layout {a.layout}, seed {a.seed}: robot (blue), {hit['what']} (red), the memory's points\n"
                 f"{perception_sentence(verdict)}", fontsize=9)
    fig.savefig(a.out, dpi=110)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
