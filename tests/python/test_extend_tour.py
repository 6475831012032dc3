"""tools/python/extend_tour.py on a two-room world: a tour that stays in the first room, mapped
with agm.map_world, is extended into the second, and the extended tour maps it."""

import importlib.util
import os
import subprocess
import sys

import numpy as np
import pytest

import agm
from conftest import SOURCE_DIR

pytest.importorskip("scipy")
pytest.importorskip("yaml")
Image = pytest.importorskip("PIL.Image")

TOOL = SOURCE_DIR / "tools" / "python" / "extend_tour.py"
SPEC = importlib.util.spec_from_file_location("extend_tour", TOOL)
extend_tour = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(extend_tour)

RESOLUTION = 0.05
WIDTH, HEIGHT = 160, 60  # 8 m x 3 m


def two_rooms(folder):
    """Two 4 m x 3 m rooms side by side, a 1 m door in the wall between them near its south end;
    a tour of the west room only."""
    pixels = np.full((HEIGHT, WIDTH), 254, np.uint8)
    pixels[:2, :] = pixels[-2:, :] = 0
    pixels[:, :2] = pixels[:, -2:] = 0
    pixels[:, 79:81] = 0
    pixels[HEIGHT - 2 - 20:HEIGHT - 2, 79:81] = 254  # The door: y from 0.1 to 1.1 m.
    Image.fromarray(pixels).save(folder / "rooms.pgm")
    (folder / "rooms.yaml").write_text("image: rooms.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    world = folder / "world.yaml"
    world.write_text("# Two rooms.\nname: two_rooms\nimage: rooms.yaml\nrobot:\n  start: [1.0, 2.0, 0.0]\n"
                     "trajectory:\n  waypoints:\n    - [2.0, 2.0]\n    - [1.0, 1.0]\nseed: 3\n")
    return world


def free_in_east_room(map_dir):
    picture = np.array(Image.open(map_dir / "map.png").convert("L"))
    assert picture.shape == (HEIGHT, WIDTH)
    return int(np.count_nonzero(picture[2:-2, 81:-2] > 250))


def test_the_tour_goes_on_into_the_room_its_map_missed(tmp_path):
    world = two_rooms(tmp_path)
    agm.map_world(str(world), out_dir=str(tmp_path / "tour"))
    before = free_in_east_room(tmp_path / "tour")
    out = tmp_path / "tours" / "extended.yaml"
    result = run_tool(world, tmp_path / "tour", out, "--min-gain", "1")
    assert result.returncode == 0, result.stderr
    text = out.read_text()
    assert text.startswith("# Written by tools/python/extend_tour.py (--clearance 0.3 --view 8 --min-gain 1)")
    assert 'image: "../rooms.yaml"' in text, "the image named relative to the written world's folder"
    import yaml
    extended = yaml.safe_load(text)
    waypoints = extended["trajectory"]["waypoints"]
    assert waypoints[:2] == [[2.0, 2.0], [1.0, 1.0]], "the tour as it was, first"
    added = waypoints[2:]
    assert added and max(x for x, _ in added) > 4.3, "a viewpoint in the east room"
    # Every added leg keeps the clearance: sampled every 2.5 cm against the occupied pixels.
    grid = extend_tour.Grid(str(tmp_path / "rooms.yaml"))
    for a, b in zip(waypoints[1:], added):
        assert extend_tour.segment_clear(grid, a, b, 0.3), (a, b)
    agm.map_world(str(out), out_dir=str(tmp_path / "extended"))
    assert free_in_east_room(tmp_path / "extended") > before + 0.5 * (56 * 77 - before)


def test_a_clearance_the_door_does_not_pass_leaves_nothing_to_add(tmp_path):
    world = two_rooms(tmp_path)
    agm.map_world(str(world), out_dir=str(tmp_path / "tour"))
    out = tmp_path / "narrow.yaml"
    result = run_tool(world, tmp_path / "tour", out, "--min-gain", "1", "--clearance", "0.6")
    # The last waypoint (1, 1) is 0.9 m from the walls, the door's middle 0.5 m from its posts:
    # no viewpoint 0.6 m clear in the east room is joined to it, and the west room is mapped.
    assert result.returncode != 0
    assert "nothing to add" in result.stderr, result.stderr
    assert not out.exists()


def run_tool(*args):
    # A timeout, so that a hang come back (a FIFO as the world) fails the test, not the suite.
    return subprocess.run([sys.executable, str(TOOL), *map(str, args)], capture_output=True, text=True, timeout=60)


@pytest.mark.parametrize("option, value", [("--min-gain", "0"), ("--min-gain", "nan"), ("--clearance", "-1"),
                                           ("--view", "inf")])
def test_refuses_options_out_of_range(tmp_path, option, value):
    world = two_rooms(tmp_path)
    result = run_tool(world, tmp_path / "no_tour_needed", tmp_path / "out.yaml", option, value)
    assert result.returncode != 0
    assert f"extend_tour: {option}: expected a finite number above 0" in result.stderr, result.stderr
    assert "Traceback" not in result.stderr


def test_names_the_file_and_what_was_expected_for_bad_input(tmp_path):
    world = two_rooms(tmp_path)
    missing = run_tool(world, tmp_path / "no_such_folder", tmp_path / "out.yaml")
    assert "no_such_folder: cannot read the tour's map" in missing.stderr, missing.stderr
    no_start = tmp_path / "no_start.yaml"
    no_start.write_text("name: x\nimage: rooms.yaml\nrobot: {}\ntrajectory:\n  waypoints:\n    - [1, 1]\n")
    refused = run_tool(no_start, tmp_path, tmp_path / "out.yaml")
    assert f"{no_start}: no robot.start" in refused.stderr, refused.stderr
    walled = tmp_path / "walled.yaml"
    walled.write_text(world.read_text().replace("start: [1.0, 2.0, 0.0]", "start: [4.0, 2.0, 0.0]"))
    refused = run_tool(walled, tmp_path, tmp_path / "out.yaml")
    assert "robot.start (4, 2) is not clear" in refused.stderr, refused.stderr
    for result in (missing, refused):
        assert result.returncode != 0 and "Traceback" not in result.stderr
    assert not (tmp_path / "out.yaml").exists()


def test_rewrites_waypoints_written_as_a_flow_list_or_indented_two_spaces(tmp_path):
    world = two_rooms(tmp_path)
    agm.map_world(str(world), out_dir=str(tmp_path / "tour"))
    import yaml
    for name, trajectory in (("flow", "trajectory:\n  waypoints: [[2.0, 2.0], [1.0, 1.0]]\n"),
                             ("two", "trajectory:\n  waypoints:\n  - [2.0, 2.0]\n  - [1.0, 1.0]\n")):
        variant = tmp_path / f"{name}.yaml"
        variant.write_text(world.read_text().replace("trajectory:\n  waypoints:\n    - [2.0, 2.0]\n    - [1.0, 1.0]\n",
                                                     trajectory))
        out = tmp_path / f"{name}_out.yaml"
        result = run_tool(variant, tmp_path / "tour", out, "--min-gain", "1")
        assert result.returncode == 0, result.stderr
        written = yaml.safe_load(out.read_text())
        assert written["trajectory"]["waypoints"][:2] == [[2.0, 2.0], [1.0, 1.0]]
        assert len(written["trajectory"]["waypoints"]) > 2
        assert written["seed"] == 3


def test_refuses_to_write_over_the_world_it_reads(tmp_path):
    world = two_rooms(tmp_path)
    agm.map_world(str(world), out_dir=str(tmp_path / "tour"))
    before = world.read_text()
    link = tmp_path / "link.yaml"
    link.symlink_to(world)
    for out in (world, link, tmp_path / "rooms.pgm"):
        result = run_tool(world, tmp_path / "tour", out)
        assert result.returncode != 0
        assert "is an input" in result.stderr, result.stderr
    assert world.read_text() == before


def test_refuses_special_files_as_inputs_and_outputs(tmp_path):
    # A probe of hostile files: a FIFO as the world hung the tool in open(), and a FIFO or a
    # device as the output was replaced by a regular file.
    world = two_rooms(tmp_path)
    agm.map_world(str(world), out_dir=str(tmp_path / "tour"))
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    read = run_tool(fifo, tmp_path / "tour", tmp_path / "out.yaml")
    assert read.returncode != 0 and "Traceback" not in read.stderr
    assert f"extend_tour: {fifo}: the world file is a FIFO; expected a regular file" in read.stderr, read.stderr
    written = run_tool(world, tmp_path / "tour", fifo, "--min-gain", "1")
    assert written.returncode != 0 and "Traceback" not in written.stderr
    assert f"extend_tour: {fifo}: is a FIFO; expected a regular file or a new name" in written.stderr, written.stderr
    assert fifo.is_fifo()
    assert not (tmp_path / "out.yaml").exists()
