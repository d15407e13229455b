"""ROS map_server maps: a generated floor rasterised to PGM + YAML at 5 cm and imported again has
its walls where the floor's free space ends (Hausdorff distance against exact geometry), the
imported floor runs, the shipped example map imports, and broken maps get errors naming the file
and the field."""

import dataclasses
import math
import os
from pathlib import Path

import numpy as np
import pytest
import shapely
import yaml
from PIL import Image
from shapely.geometry import LineString, MultiLineString, Point

from afnav.cli import main
from afnav.floors import rosmap
from afnav.floors.generate import generate
from afnav.floors.geometry import box_polygon
from afnav.floors.import_map import import_map
from afnav.floors.rosmap import MapError, OccupancyMap, read_map, write_map
from afnav.scenario import ScenarioError, load_scenario, parse_scenario, run_scenario

CELL_M = 0.05
EXAMPLE = Path(os.environ.get("AFNAV_SOURCE_DIR", Path(__file__).parents[2])) / "examples" / "ros_map"


def _free_boundary(data: dict):
    """The exact boundary of a generated floor's free space: the rooms and corridors its walls
    enclose (the largest face of the walls' polygonisation) less its furniture and round objects."""
    walls = [LineString([w["a"], w["b"]]) for w in data["world"]["walls"]]
    inside = max(shapely.polygonize(walls).geoms, key=lambda f: f.area)
    solids = [box_polygon(b["center"], b["length_m"], b["width_m"], math.radians(b["heading_deg"]))
              for b in data["world"]["boxes"]]
    solids += [box_polygon(np.add(t["a"], t["b"]) / 2, math.dist(t["a"], t["b"]), t["thickness_m"],
                           math.atan2(t["b"][1] - t["a"][1], t["b"][0] - t["a"][0])) for t in data["world"]["thick_walls"]]
    solids += [Point(c["center"]).buffer(c["radius_m"], quad_segs=64) for c in data["world"]["circles"]]
    return inside.difference(shapely.union_all(solids)).boundary


@pytest.fixture(scope="module")
def floor():
    """A generated floor without the pieces that stand against a wall: a map cannot show the back
    of a desk 3 cm from the wall, so those would be hidden surfaces, not import errors."""
    data = generate(4, "hard")
    walls = shapely.union_all([LineString([w["a"], w["b"]]) for w in data["world"]["walls"]])
    away = lambda g: g.distance(walls) > 0.1  # noqa: E731
    w = data["world"]
    w["boxes"] = [b for b in w["boxes"] if away(box_polygon(b["center"], b["length_m"], b["width_m"],
                                                            math.radians(b["heading_deg"])))]
    w["circles"] = [c for c in w["circles"] if away(Point(c["center"]).buffer(c["radius_m"]))]
    assert w["boxes"] and w["circles"] and w["thick_walls"]  # furniture, a round object and a free wall remain
    return data


@pytest.mark.parametrize("tolerance_m", [0.0005, 0.025])
def test_round_trip_puts_the_walls_where_the_free_space_ends(tmp_path, floor, tolerance_m):
    yaml_path, pgm = write_map(rosmap.from_scenario(parse_scenario(floor, "floor"), CELL_M), tmp_path / "m.yaml")
    assert pgm.exists() and yaml.safe_load(yaml_path.read_text())["resolution"] == CELL_M
    imported = import_map(yaml_path, start=floor["start"], waypoints=floor["waypoints"], tolerance_m=tolerance_m)
    got = MultiLineString([[w["a"], w["b"]] for w in imported["world"]["walls"]])
    truth = _free_boundary(floor)
    # Every wall is traced along cell edges next to the surface's cell: within one cell of it
    # along a wall, the cell's diagonal at a corner, plus the simplification's tolerance.
    bound = math.sqrt(2) * CELL_M + tolerance_m + 1e-9
    assert shapely.hausdorff_distance(truth, got, densify=0.02) <= bound
    pts = shapely.get_coordinates(shapely.segmentize(got, 0.02))
    off = shapely.distance(truth, shapely.points(pts))
    # A surface lies anywhere in its cell, so a wall is 0 to 1 cell off it: half a cell in the median.
    assert np.median(off) <= 0.6 * CELL_M + tolerance_m


def test_the_imported_floor_runs(tmp_path, floor):
    yaml_path, _ = write_map(rosmap.from_scenario(parse_scenario(floor, "floor"), CELL_M), tmp_path / "m.yaml")
    (tmp_path / "m.route.toml").write_text(f"waypoints = {floor['waypoints']}\n[start]\n"
                                           f"x_m = {floor['start']['x_m']}\ny_m = {floor['start']['y_m']}\n")
    out = tmp_path / "floor.toml"
    assert main(["scenario", "import-map", str(yaml_path), "--out", str(out)]) == 0
    # The robot starts by a wall here and CA holds it turning for about 20 s; 30 s sees it leave.
    r = run_scenario(load_scenario(out), seed=2, layout="1", fast=True, timeout_s=30.0)
    assert r.t_s[-1] == pytest.approx(29.9) and np.hypot(r.x_m[-1] - r.x_m[0], r.y_m[-1] - r.y_m[0]) > 0.5


def test_the_example_map_imports_and_is_feasible(tmp_path):
    out = tmp_path / "lab.toml"
    assert main(["scenario", "import-map", str(EXAMPLE / "lab_floor.yaml"), "--out", str(out)]) == 0
    sc = load_scenario(out)
    assert len(sc.waypoints_m) == 6 and sc.data["floor"]["measured"]["narrowest_passage_m"] == pytest.approx(0.9, abs=0.1)
    # The drawing script makes the same image as the shipped one.
    from importlib import util

    spec = util.spec_from_file_location("draw_map", EXAMPLE / "draw_map.py")
    mod = util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    _, pgm = mod.draw(tmp_path / "drawn")
    assert np.array_equal(np.asarray(Image.open(pgm)), np.asarray(Image.open(EXAMPLE / "lab_floor.pgm")))


def _map(tmp_path, pix, **fields):
    Image.fromarray(np.asarray(pix, np.uint8)).save(tmp_path / "m.pgm")
    doc = {"image": "m.pgm", "resolution": 0.05, "origin": [0.0, 0.0, 0.0], "negate": 0, "occupied_thresh": 0.65,
           "free_thresh": 0.196, **fields}
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(doc))
    return tmp_path / "m.yaml"


def test_broken_maps_are_refused_naming_the_file_and_field(tmp_path):
    room = np.full((40, 40), 254)
    room[[0, -1], :] = room[:, [0, -1]] = 0
    with pytest.raises(MapError, match=r"m.yaml: resolution = 0: must be > 0"):
        read_map(_map(tmp_path, room, resolution=0))
    with pytest.raises(MapError, match=r"m.yaml: resolution = -0.05: must be > 0"):
        read_map(_map(tmp_path, room, resolution=-0.05))
    with pytest.raises(MapError, match=r"m.yaml: image = 'gone.pgm': no such file"):
        read_map(_map(tmp_path, room, image="gone.pgm"))
    with pytest.raises(MapError, match=r"m.yaml: image = 'm.pgm': the map is empty"):
        read_map(_map(tmp_path, np.full((40, 40), 254)))
    with pytest.raises(MapError, match=r"m.yaml: image = 'm.pgm': the map has no free cell"):
        read_map(_map(tmp_path, np.zeros((40, 40))))
    with pytest.raises(MapError, match=r"m.yaml: origin = \[0.0, 0.0\]: must be \[x, y, yaw\]"):
        read_map(_map(tmp_path, room, origin=[0.0, 0.0]))
    with pytest.raises(MapError, match=r"nope.yaml: no such map file"):
        read_map(tmp_path / "nope.yaml")
    # Without a start zone or waypoints the import says which is missing.
    with pytest.raises(ScenarioError, match="no start zone"):
        import_map(_map(tmp_path, room))
    with pytest.raises(ScenarioError, match=r"m.yaml: waypoints\[0\] = \[5.0, 5.0\]: outside the map"):
        import_map(_map(tmp_path, room), start={"x_m": [0.8, 1.0], "y_m": [0.8, 1.0]}, waypoints=[[5.0, 5.0]])


def test_pixels_read_as_map_server_defines_them(tmp_path):
    pix = np.full((10, 20), 205)  # unknown
    pix[2:8, 2:18] = 254          # free
    pix[0, :] = 0                 # occupied top row
    m = read_map(_map(tmp_path, pix, origin=[1.0, 2.0, 0.0]))
    assert m.occupied[0].all() and not m.occupied[1:].any()
    assert m.free.sum() == 6 * 16 and not (m.free & m.occupied).any()
    # Pixel (row 9, column 0) is the lower-left one: its centre is half a cell from the origin.
    np.testing.assert_allclose(m.cell_to_world([9], [0]), [[1.025, 2.025]])
    np.testing.assert_allclose(m.cell_to_world([0], [19]), [[1.0 + 19.5 * 0.05, 2.0 + 9.5 * 0.05]])
    neg = read_map(_map(tmp_path, 255 - pix, negate=1))
    assert np.array_equal(neg.occupied, m.occupied) and np.array_equal(neg.free, m.free)
    turned = dataclasses.replace(m, origin=(0.0, 0.0, math.pi / 2))
    np.testing.assert_allclose(turned.cell_to_world([9], [0]), [[-0.025, 0.025]], atol=1e-12)
    assert isinstance(m, OccupancyMap)
