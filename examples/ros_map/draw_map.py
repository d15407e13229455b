"""Draw the example floor plan as a ROS map_server map: lab_floor.pgm + lab_floor.yaml.

A 16 x 11 m lab floor at 5 cm: a corridor 1.6 m wide along the south with two offices (doorways
0.9 and 1.0 m), a lab room with benches, a pillar and a bin, a kitchen nook with a table, and
unknown space outside the outer walls, as a map built by a robot inside looks. The route (start
zone and waypoints) is lab_floor.route.toml. Run: python examples/ros_map/draw_map.py [OUT_DIR]
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml
from PIL import Image, ImageDraw

RES_M = 0.05
W_M, H_M = 16.0, 11.0
FREE, OCCUPIED, UNKNOWN = 254, 0, 205


def px(x_m: float, y_m: float) -> tuple[int, int]:
    """Pixel (column, row) of a point: row 0 is the top (y = H_M)."""
    return round(x_m / RES_M), round((H_M - y_m) / RES_M)


def rect(d: ImageDraw.ImageDraw, x0, y0, x1, y1, value) -> None:
    (c0, r1), (c1, r0) = px(x0, y0), px(x1, y1)
    d.rectangle([c0, r0, c1 - 1, r1 - 1], fill=value)


def draw(out_dir: Path) -> tuple[Path, Path]:
    im = Image.new("L", (round(W_M / RES_M), round(H_M / RES_M)), UNKNOWN)
    d = ImageDraw.Draw(im)
    rect(d, 0.5, 0.5, 15.5, 10.5, OCCUPIED)            # the building's outer walls, 0.2 m thick
    rect(d, 0.7, 0.7, 15.3, 2.3, FREE)                 # south corridor, 1.6 m wide
    rect(d, 0.7, 2.5, 5.0, 10.3, FREE)                 # office 1
    rect(d, 5.2, 2.5, 9.0, 10.3, FREE)                 # office 2
    rect(d, 9.2, 2.5, 15.3, 10.3, FREE)                # the lab
    rect(d, 2.0, 2.3, 2.9, 2.5, FREE)                  # doorway 0.9 m into office 1
    rect(d, 7.0, 2.3, 8.0, 2.5, FREE)                  # doorway 1.0 m into office 2
    rect(d, 11.0, 2.3, 12.2, 2.5, FREE)                # doorway 1.2 m into the lab
    rect(d, 0.7, 8.5, 2.3, 9.3, OCCUPIED)              # office 1: a desk against the west wall
    rect(d, 3.6, 9.6, 4.9, 10.3, OCCUPIED)             # office 1: a cabinet in the corner
    rect(d, 6.0, 6.0, 7.6, 6.9, OCCUPIED)              # office 2: a free-standing table
    rect(d, 10.2, 6.0, 14.2, 6.8, OCCUPIED)            # the lab: a bench
    rect(d, 10.2, 8.6, 14.2, 9.4, OCCUPIED)            # the lab: a second bench
    c = px(12.5, 4.5)
    r = round(0.3 / RES_M)
    d.ellipse([c[0] - r, c[1] - r, c[0] + r, c[1] + r], fill=OCCUPIED)   # a pillar, radius 0.3 m
    c = px(14.9, 3.0)
    r = round(0.2 / RES_M)
    d.ellipse([c[0] - r, c[1] - r, c[0] + r, c[1] + r], fill=OCCUPIED)   # a bin against the wall
    out_dir.mkdir(parents=True, exist_ok=True)
    pgm = out_dir / "lab_floor.pgm"
    im.save(pgm)
    doc = {"image": pgm.name, "resolution": RES_M, "origin": [0.0, 0.0, 0.0], "negate": 0,
           "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"}
    y = out_dir / "lab_floor.yaml"
    y.write_text(yaml.safe_dump(doc, sort_keys=False))
    return y, pgm


if __name__ == "__main__":
    for p in draw(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent):
        print(p)
