"""The video of a run (``afnav run ... --video``): the map with the robot, its sensors' fields of
view, the agents and the trail coloured by the acting layer, and beside it every sonar's energyscape
(theta across, range up) of the same tick. MP4 (H.264) through the ffmpeg that imageio-ffmpeg ships,
or GIF through Pillow when the path ends in .gif."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.patches import Circle, Polygon, Wedge  # noqa: E402

from . import trajectory  # noqa: E402
from ._draw import sensor_colour  # noqa: E402


def _agent_patch(a, x, y, h):
    if a.shape == "circle":
        return Circle((x, y), a.radius_m, fc="tab:purple", ec="k", alpha=0.8, zorder=7)
    u, n = np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])
    c = np.array([x, y])
    hl, hw = 0.5 * a.length_m * u, 0.5 * a.width_m * n
    return Polygon([c - hl - hw, c + hl - hw, c + hl + hw, c - hl + hw], fc="tab:purple", ec="k", alpha=0.8, zorder=7)


def write_video(scenario, result, path: Path, fps: int = 10, dpi: int = 90, extent_m=None) -> Path:
    """Write ``result`` (a RunResult with recorded frames, or none: map only) as a video: MP4 (H.264,
    yuv420p) unless ``path`` ends in .gif (animated GIF). ``extent_m``: (x_min, x_max, y_min, y_max)
    of the map panel (default: the walls' extent)."""
    path = Path(path)
    s = result.series()
    frames = np.asarray(result.raw["frames"])
    ticks = np.asarray(result.raw["frame_ticks"])
    if len(ticks) == 0:
        ticks = np.arange(0, len(s["t_s"]), 5)
    n_sensors = frames.shape[1] if frames.ndim == 4 and len(frames) else 0
    spec = scenario.world_spec()
    agents = spec.agents
    mounts = [scenario.sensors()[0].__class__(*m) for m in result.sensors] if result.sensors else []
    walls = spec.walls_m
    span_x = np.ptp(walls[:, [0, 2]]) if len(walls) else 10.0
    span_y = np.ptp(walls[:, [1, 3]]) if len(walls) else 10.0
    map_w = 7.0
    map_h = max(2.5, min(7.0, map_w * span_y / max(span_x, 1e-6)))
    cols = max(n_sensors, 1)
    fig = plt.figure(figsize=(map_w + 2.6 * min(cols, 3), max(map_h, 3.2 * math.ceil(n_sensors / 3) if n_sensors else map_h)))
    gs = fig.add_gridspec(max(1, math.ceil(n_sensors / 3)), 1 + min(cols, 3), width_ratios=[map_w] + [2.6] * min(cols, 3))
    ax = fig.add_subplot(gs[:, 0])
    trajectory.draw_map(ax, scenario)
    if extent_m is not None:
        ax.set_xlim(extent_m[0], extent_m[1])
        ax.set_ylim(extent_m[2], extent_m[3])
    elif len(walls):
        ax.set_xlim(walls[:, [0, 2]].min() - 0.5, walls[:, [0, 2]].max() + 0.5)
        ax.set_ylim(walls[:, [1, 3]].min() - 0.5, walls[:, [1, 3]].max() + 0.5)
    # No legend over the map (it hid the start): the title names the acting layer every frame.
    img_axes, images = [], []
    vmax = float(np.percentile(frames, 99.9)) if n_sensors else 1.0
    vmax = vmax if vmax > 0 else 1.0
    for j in range(n_sensors):
        a = fig.add_subplot(gs[j // 3, 1 + j % 3])
        im = a.imshow(frames[0, j], origin="lower", aspect="auto", cmap="magma", vmin=0.0, vmax=vmax,
                      extent=(-90, 90, 0.5, 5.0))
        a.set_title(f"sonar {j + 1}", color=sensor_colour(j), fontsize=9)
        a.set_xlabel("theta [deg] (+ left)", fontsize=8)
        a.set_ylabel("r [m]", fontsize=8)
        a.tick_params(labelsize=7)
        a.invert_xaxis()  # left of the sensor on the left of the picture
        img_axes.append(a)
        images.append(im)
    dynamic = []
    title = ax.set_title("", fontsize=9)

    def draw(fi):
        for artist in dynamic:
            artist.remove()
        dynamic.clear()
        k = int(ticks[fi])
        x, y, h = s["x_m"][k], s["y_m"][k], s["heading_rad"][k]
        lo = 0
        trail = trajectory.LineCollection(
            np.stack([np.column_stack([s["x_m"][lo:k], s["y_m"][lo:k]]),
                      np.column_stack([s["x_m"][lo + 1:k + 1], s["y_m"][lo + 1:k + 1]])], axis=1),
            colors=[trajectory.LAYER_COLOURS.get(l, "m") for l in s["layer"][lo:k]], linewidths=2.0, zorder=6)
        dynamic.append(ax.add_collection(trail))
        dynamic.append(ax.add_patch(Circle((x, y), 0.2, fc="white", ec="k", lw=1.2, zorder=8)))
        dynamic.append(ax.arrow(x, y, 0.3 * math.cos(h), 0.3 * math.sin(h), width=0.03, color="k", zorder=9))
        for j, m in enumerate(mounts):
            px, py = m.position_m
            sx = x + px * math.cos(h) - py * math.sin(h)
            sy = y + px * math.sin(h) + py * math.cos(h)
            d = math.degrees(h + m.delta_rad)
            dynamic.append(ax.add_patch(Wedge((sx, sy), 1.0, d - 90, d + 90, fc=sensor_colour(j), alpha=0.15,
                                              ec=sensor_colour(j), zorder=5)))
        for i, a in enumerate(agents):
            ap = _agent_patch(a, s_agents[0][k, i], s_agents[1][k, i], s_agents[2][k, i])
            dynamic.append(ax.add_patch(ap))
        for e in result.collisions:
            if e["t_s"] <= s["t_s"][k]:
                dynamic.extend(ax.plot(e["x_m"], e["y_m"], "x", color="tab:red", ms=10, mew=2.5, zorder=10))
        title.set_text(f"t = {s['t_s'][k]:5.1f} s   layer: {s['layer'][k]}   V = {s['v_cmd_m_s'][k]:+.2f} m/s   "
                       f"omega = {s['omega_cmd_rad_s'][k]:+.2f} rad/s   clearance {s['clearance_m'][k]:.2f} m")
        if n_sensors:
            for j, im in enumerate(images):
                im.set_data(frames[fi, j])
        return dynamic

    s_agents = (np.asarray(result.raw["agent_x_m"]), np.asarray(result.raw["agent_y_m"]),
                np.asarray(result.raw["agent_heading_rad"]))
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    anim = FuncAnimation(fig, draw, frames=len(ticks), blit=False)
    if path.suffix.lower() == ".gif":
        anim.save(path, writer=PillowWriter(fps=fps), dpi=dpi)
    else:
        _write_mp4(anim, path, fps, dpi)
    plt.close(fig)
    return path


def _write_mp4(anim, path: Path, fps: int, dpi: int) -> None:
    """matplotlib's ffmpeg writer, pointed at the ffmpeg binary that imageio-ffmpeg ships (no system
    ffmpeg needed): H.264 in yuv420p, which every player shows; matplotlib rounds the picture to
    even width and height, which yuv420p needs."""
    import imageio_ffmpeg
    from matplotlib.animation import FFMpegWriter

    with matplotlib.rc_context({"animation.ffmpeg_path": imageio_ffmpeg.get_ffmpeg_exe()}):
        anim.save(path, writer=FFMpegWriter(fps=fps, codec="h264", bitrate=-1,
                                            extra_args=["-pix_fmt", "yuv420p", "-crf", "28"]), dpi=dpi)
