"""The figure of a replayed recording (``afnav replay``): where the robot went (its odometry,
coloured by the layer that acted) with every echo above T_OA placed in the odometry frame (the
sonar's own map of the place), what the controller made of the input over time, and the
energyscape (dB) of the frame at which collision or obstacle avoidance first acted (else the first
frame another layer than the input acted, else the strongest frame), its echoes above T_OA marked."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import trajectory  # noqa: E402


def echo_map(series: dict, frames, mounts: list, max_points: int = 60_000):
    """Every recorded cell above the echo threshold, placed in the odometry frame with its tick's
    pose and its sensor's mount: (x_m, y_m) arrays (evenly thinned to at most max_points)."""
    xs, ys = [], []
    for f, k in enumerate(frames.ticks):
        x, y, h = series["x_m"][k], series["y_m"][k], series["heading_rad"][k]
        for j, (alpha, beta, l_m) in enumerate(mounts):
            ri, ai = np.nonzero(frames.images[f, j] > frames.echo_threshold)
            r, th = frames.ranges_m[ri], frames.azimuths_rad[ai]
            sx, sy, sh = x + l_m * math.cos(h + alpha), y + l_m * math.sin(h + alpha), h + alpha + beta
            xs.append(sx + r * np.cos(sh + th))
            ys.append(sy + r * np.sin(sh + th))
    ex, ey = (np.concatenate(xs), np.concatenate(ys)) if xs else (np.zeros(0), np.zeros(0))
    step = max(1, len(ex) // max_points)
    return ex[::step], ey[::step]


def figure(series: dict, frames, mounts: list, path: Path, title: str) -> Path:
    path = Path(path)
    fig = plt.figure(figsize=(13, 5.2))
    gs = fig.add_gridspec(2, 3, width_ratios=[1.1, 1.3, 1.0], height_ratios=[1, 1])
    ax = fig.add_subplot(gs[:, 0])
    x, y, layer = series["x_m"], series["y_m"], np.asarray(series["layer"]).astype(str)
    if frames is not None and len(frames.ticks):
        ex, ey = echo_map(series, frames, mounts)
        ax.scatter(ex, ey, s=1.5, color="0.45", alpha=0.35, lw=0, label="echoes > T_OA", zorder=2)
    if np.ptp(x) + np.ptp(y) > 1e-6:
        trajectory.draw_path(ax, x, y, layer)
        ax.plot(x[0], y[0], "o", color="k", ms=6, zorder=9)
        ax.annotate("start", (x[0], y[0]), textcoords="offset points", xytext=(6, 6), fontsize=8)
        h = series["heading_rad"][-1]
        a = 0.08 * max(np.ptp(x), np.ptp(y), 0.3)
        ax.arrow(x[-1], y[-1], a * math.cos(h), a * math.sin(h), width=0.15 * a, color="k", zorder=9)
        ax.set_aspect("equal", adjustable="datalim")
        ax.margins(0.15)
    else:
        ax.text(0.5, 0.5, "no odometry: the robot's pose is unknown", ha="center", va="center",
                transform=ax.transAxes, fontsize=9)
    trajectory.layer_legend(ax, sorted(set(layer)))
    ax.set_xlabel("x [m] (odometry, first frame at 0)")
    ax.set_ylabel("y [m]")
    ax.set_title("odometry, by acting layer", fontsize=10)

    t = series["t_s"]
    av = fig.add_subplot(gs[0, 1])
    av.plot(t, series["v_in_m_s"], color="0.55", lw=1.5, label="input")
    av.plot(t, series["v_cmd_m_s"], color="tab:blue", lw=1.5, label="controller")
    av.set_ylabel("V [m/s]")
    top = max(float(np.max(series["v_in_m_s"])), float(np.max(series["v_cmd_m_s"])), 0.05)
    av.set_ylim(min(0.0, float(np.min(series["v_cmd_m_s"]))) - 0.02, 1.15 * top)
    av.legend(fontsize=8, loc="upper right")
    av.set_title("what the controller made of the input", fontsize=10)
    aw = fig.add_subplot(gs[1, 1], sharex=av)
    aw.plot(t, series["omega_in_rad_s"], color="0.55", lw=1.5)
    aw.plot(t, series["omega_cmd_rad_s"], color="tab:blue", lw=1.5)
    aw.set_ylabel("omega [rad/s] (+ left)")
    aw.set_xlabel("t [s]")
    starts = np.concatenate([[0], np.nonzero(layer[1:] != layer[:-1])[0] + 1])  # runs of one acting layer
    ends = np.append(starts[1:], len(t) - 1)
    for a in (av, aw):  # the acting layer as a colour band under the curves, one span per run
        lo, hi = a.get_ylim()
        for k0, k1 in zip(starts, ends):
            a.axvspan(t[k0], t[k1], ymin=0, ymax=0.06, color=trajectory.LAYER_COLOURS.get(layer[k0], "m"), lw=0)
        a.set_ylim(lo, hi)

    ae = fig.add_subplot(gs[:, 2])
    if frames is not None and len(frames.ticks):
        at = layer[frames.ticks]
        took_over = np.nonzero(np.isin(at, ("CA", "OA")))[0]
        if not len(took_over):
            took_over = np.nonzero(at != "input")[0]
        f = int(took_over[0]) if len(took_over) else int(np.argmax(frames.images.max(axis=(1, 2, 3))))
        j = int(np.argmax(frames.images[f].max(axis=(1, 2))))
        img = frames.images[f, j]
        db = 20 * np.log10(np.maximum(img, 1e-6))
        az_deg = np.degrees(frames.azimuths_rad)
        im = ae.imshow(db, origin="lower", aspect="auto", cmap="magma", vmin=float(np.median(db)), vmax=float(db.max()),
                       extent=(az_deg[0], az_deg[-1], frames.ranges_m[0], frames.ranges_m[-1]))
        fig.colorbar(im, ax=ae, fraction=0.05, pad=0.02, label="dB (amplitude 1 = 0 dB)")
        ri, ai = np.nonzero(img > frames.echo_threshold)
        ae.plot(az_deg[ai], frames.ranges_m[ri], ".", color="cyan", ms=1.5, alpha=0.6,
                label=f"echo > T_OA = {frames.echo_threshold:g}")
        ae.invert_xaxis()  # the sensor's left on the left
        ae.set_xlabel("theta [deg] (+ left)")
        ae.set_ylabel("r [m]")
        k = int(frames.ticks[f])
        why = f"{layer[k]} takes over" if len(took_over) else "strongest frame"
        ae.set_title(f"sonar_{j}, t = {t[k]:.2f} s: {why}", fontsize=10)
        ae.legend(fontsize=8, loc="upper right")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
