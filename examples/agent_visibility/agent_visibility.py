"""How visible the office's agents are to one eRTIS: the peak of the full-chain energyscape of the
AGV (a 0.8 x 0.5 m box, reflectivity 1) seen at the middle of its long side from 0.4-1.4 m, along
lines at 90 (head-on), 60, 45 and 30 deg to the face, and of a person (a 0.25 m cylinder, reflectivity 0.6) at the same
gaps. Compare with the controller's thresholds (T_OA = 0.05, T_CA = 0.1, python/afnav/presets/
controller.toml). The sonar is blind within 0.5 m of range.

    python examples/agent_visibility/agent_visibility.py
"""

import numpy as np

from afnav.sonar import ErtisSimulator, Scene

LENGTH_M, WIDTH_M = 0.8, 0.5


def box_scene() -> Scene:
    c = np.array([[-LENGTH_M / 2, -WIDTH_M / 2], [LENGTH_M / 2, -WIDTH_M / 2], [LENGTH_M / 2, WIDTH_M / 2],
                  [-LENGTH_M / 2, WIDTH_M / 2]])
    return Scene(segments_m=np.array([[*c[k], *c[(k + 1) % 4]] for k in range(4)]))


def main() -> None:
    sim = ErtisSimulator()
    box = box_scene()
    person = Scene(circles_m=np.array([[0.0, 0.0, 0.25]]), circle_reflectivity=np.array([0.6]))
    angles_deg = (90, 60, 45, 30)
    print("range [m] | AGV side, " + " / ".join(f"{a} deg" for a in angles_deg) + " | person")
    for gap_m in (0.4, 0.7, 1.0, 1.4):
        peaks = []
        for a in angles_deg:
            phi = np.radians(a)  # the sensor at gap_m from the middle of the top face, looking at it
            px, py = gap_m * np.cos(phi), WIDTH_M / 2 + gap_m * np.sin(phi)
            pose = (px, py, np.arctan2(WIDTH_M / 2 - py, -px))
            peaks.append(sim.energyscape(scene=box, sensor_pose=pose, mode="full", noise_seed=1).max())
        p = sim.energyscape(scene=person, sensor_pose=(0.0, 0.25 + gap_m, -np.pi / 2), mode="full", noise_seed=1).max()
        print(f"{gap_m:.1f}       | " + " / ".join(f"{v:.3f}" for v in peaks) + f" | {p:.3f}")


if __name__ == "__main__":
    main()
