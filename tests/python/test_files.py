"""Files: .agm and uniform-grid round trips (into tmp_path), ROS maps against the image read
with NumPy, CARMEN logs against the counts the C++ tests establish."""

import pathlib

import numpy as np
import pytest

import agm
from conftest import ring_scan, shared
from test_grid import random_map


@pytest.mark.parametrize("Map", [agm.AdaptiveGrid9, agm.AdaptiveGrid4])
def test_agm_files_round_trip(Map, tmp_path):
    g = random_map(Map)
    g.save(tmp_path / "map.agm")  # A pathlib.Path ...
    back = Map.load(str(tmp_path / "map.agm"))  # ... or a str.
    np.testing.assert_array_equal(back.to_numpy(), g.to_numpy())
    assert_same_leaves(back.leaves(), g.leaves())
    assert back.config == g.config and back.depth == g.depth
    anything = agm.load(tmp_path / "map.agm")
    assert type(anything) is Map
    assert_same_leaves(anything.leaves(), g.leaves())


def assert_same_leaves(a, b):
    # Field by field: NaN (never observed) equals NaN in assert_array_equal only for float arrays.
    assert a.dtype == b.dtype and len(a) == len(b)
    for name in a.dtype.names:
        np.testing.assert_array_equal(a[name], b[name])


def test_max_likelihood_files_keep_the_classes(tmp_path):
    g = random_map(agm.AdaptiveGrid9)
    g.save(tmp_path / "ml.agm", mode="max_likelihood")
    g.save(tmp_path / "full.agm")
    back = agm.AdaptiveGrid9.load(tmp_path / "ml.agm")
    assert (tmp_path / "ml.agm").stat().st_size < (tmp_path / "full.agm").stat().st_size
    xs, ys = np.meshgrid(np.arange(0.025, 20, 0.05), np.arange(0.025, 20, 0.05))
    points = np.column_stack([xs.ravel(), ys.ravel()])
    np.testing.assert_array_equal(back.occupancy(points), g.occupancy(points))
    with pytest.raises(ValueError, match="mode: expected 'lossless' or 'max_likelihood', got 'zip'"):
        g.save(tmp_path / "x.agm", mode="zip")


def test_uniform_grid_files_round_trip(tmp_path):
    g = random_map(agm.UniformGrid)
    g.save(tmp_path / "flat.agmu")
    back = agm.UniformGrid.load(tmp_path / "flat.agmu")
    np.testing.assert_array_equal(back.to_numpy(), g.to_numpy())


def test_loading_a_map_of_the_other_branching_names_the_file(tmp_path):
    agm.AdaptiveGrid9(size=(10.0, 10.0), resolution=0.1).save(tmp_path / "nine.agm")
    with pytest.raises(agm.Error, match="nine.agm"):
        agm.AdaptiveGrid4.load(tmp_path / "nine.agm")


def test_bad_files_name_the_file(tmp_path):
    missing = tmp_path / "missing.agm"
    with pytest.raises(agm.Error, match=f"map file '{missing}' does not exist"):
        agm.load(missing)
    g = random_map(agm.AdaptiveGrid9)
    g.save(tmp_path / "whole.agm")
    data = (tmp_path / "whole.agm").read_bytes()
    (tmp_path / "cut.agm").write_bytes(data[: len(data) // 2])
    with pytest.raises(agm.Error, match=r"cut\.agm: truncated"):
        agm.load(tmp_path / "cut.agm")
    flipped = bytearray(data)
    flipped[len(data) // 2] ^= 0x10
    (tmp_path / "flipped.agm").write_bytes(bytes(flipped))
    with pytest.raises(agm.Error, match=r"flipped\.agm: corrupted: CRC-32 mismatch"):
        agm.load(tmp_path / "flipped.agm")
    # Saving into a folder that cannot be made names the file too.
    (tmp_path / "plain").write_text("a file, not a folder")
    with pytest.raises(agm.Error, match="plain"):
        g.save(tmp_path / "plain" / "map.agm")


def read_pgm(path):
    """A binary PGM (P5, 8-bit) as a NumPy array, row 0 the top of the picture."""
    data = pathlib.Path(path).read_bytes()
    fields, i = [], 2
    while len(fields) < 3:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            i = data.index(b"\n", i) + 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(int(data[i:j]))
        i = j
    width, height, maxval = fields
    assert data[:2] == b"P5" and maxval <= 255
    return np.frombuffer(data[i + 1:i + 1 + width * height], np.uint8).reshape(height, width), maxval


def test_a_ros_map_reads_as_the_image_says(tmp_path):
    yaml = shared("turtlebot3_world/map.yaml")
    image, maxval = read_pgm(yaml.parent / "map.pgm")
    p = (maxval - image.astype(float)) / maxval  # map_server's trinary rule (negate 0).
    expected = np.where(p > 0.65, 97, np.where(p < 0.196, 12, -1))[::-1]  # Row 0 at the bottom.
    for branching, Map in [(9, agm.AdaptiveGrid9), (4, agm.AdaptiveGrid4)]:
        g = agm.read_ros_map(yaml, branching=branching)
        assert type(g) is Map
        assert g.origin == (-10.0, -10.0) and g.resolution == 0.05
        np.testing.assert_array_equal(g.to_numpy(), expected)
    # Written out and read back, the picture is the same.
    (tmp_path / "out").mkdir()
    g.write_ros_map(tmp_path / "out" / "again")
    again = agm.read_ros_map(tmp_path / "out" / "again.yaml")
    np.testing.assert_array_equal(again.to_numpy(), expected)
    with pytest.raises(ValueError, match="branching: expected 9 or 4, got 16"):
        agm.read_ros_map(yaml, branching=16)


def test_the_intel_log_reads_as_the_cpp_tests_say(intel_log):
    # tests/io/test_carmen_log.cpp: 910 FLASER lines, 14,541 ODOM, 910 NEFF; 180 beams from
    # -90 degrees in 1 degree steps; the 81.83 m ceiling; 4,172 no-return readings; times.
    assert intel_log["lines"]["flaser"] == 910 and intel_log["lines"]["odom"] == 14541
    assert intel_log["lines"]["neff"] == 910
    records = intel_log["records"]
    assert len(records) == 910
    scan = records[0].scan
    assert len(scan) == 180 and scan.angle_min == -np.pi / 2
    assert scan.angle_increment == pytest.approx(np.pi / 180, abs=1e-15)
    assert intel_log["range_max"] == pytest.approx(81.83, abs=1e-4)
    assert intel_log["no_return_readings"] == 4172
    assert intel_log["first_time"] == pytest.approx(32.9068, abs=1e-6)
    assert intel_log["last_time"] == pytest.approx(2683.77, abs=1e-2)
    assert sum(int((r.scan.ranges >= r.scan.range_max).sum()) for r in records) == 4172
    assert intel_log["warnings"] == []


@pytest.fixture(scope="module")
def bad_cases():
    folder = pathlib.Path(__file__).resolve().parents[1] / "data" / "bad"
    cases = []
    for line in (folder / "cases.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        reader, name, message = line.split(None, 2)
        cases.append((reader, name, message))
    return folder, cases


def test_every_bad_input_raises_agms_exact_message(bad_cases, monkeypatch):
    # tests/data/bad/cases.txt: the message each broken file must give, opened by its bare name.
    folder, cases = bad_cases
    monkeypatch.chdir(folder)
    readers = {"agm": agm.load, "world": agm.load_world, "carmen": agm.read_carmen_log,
               "rosmap": agm.read_ros_map}
    assert len(cases) > 100 and {reader for reader, _, _ in cases} == set(readers)
    for reader, name, message in cases:
        with pytest.raises(agm.Error) as error:
            readers[reader](name)
        assert str(error.value) == message, name


def read_png_size(path):
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


@pytest.mark.parametrize("Map", [agm.AdaptiveGrid9, agm.AdaptiveGrid4, agm.UniformGrid])
def test_render_writes_the_clis_picture(Map, tmp_path):
    g = random_map(Map)
    g.render(tmp_path / "map.png")
    assert read_png_size(tmp_path / "map.png") == (400, 400)  # A pixel a cell over 20 m x 20 m.
    # Free white, occupied black, unknown grey 205, north up: the classes of to_numpy().
    from PIL import Image
    pixels = np.asarray(Image.open(tmp_path / "map.png").convert("L"))[::-1]
    xs, ys = np.meshgrid(np.arange(0.025, 20, 0.05), np.arange(0.025, 20, 0.05))
    classes = g.occupancy(np.column_stack([xs.ravel(), ys.ravel()])).reshape(400, 400)
    np.testing.assert_array_equal(pixels, np.choose(classes, [205, 255, 0]))
    g.render(tmp_path / "cells.png", cells=True, pixels_per_metre=40.0, box=((5.0, 5.0), (15.0, 10.0)))
    assert read_png_size(tmp_path / "cells.png") == (400, 200)
    with pytest.raises(agm.Error, match="pixels_per_metre"):
        g.render(tmp_path / "bad.png", pixels_per_metre=-1.0)
