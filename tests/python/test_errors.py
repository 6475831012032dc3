"""Bad arguments raise with a message naming the argument and what was expected; agm's own
errors (agm::Error) arrive as agm.Error with agm's message."""

import numpy as np
import pytest

import agm
from conftest import ring_scan


@pytest.fixture
def g():
    return agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)


@pytest.mark.parametrize("method", ["occupancy", "log_odds", "probability"])
def test_query_points_must_be_n_by_2_floats(g, method):
    query = getattr(g, method)
    with pytest.raises(ValueError, match=r"^points: expected an N x 2 float64 array, got shape \(3, 3\)$"):
        query(np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"^points: expected an N x 2 float64 array, got shape \(2,\)$"):
        query(np.zeros(2))
    with pytest.raises(TypeError, match=r"^points: expected an N x 2 float64 array, got dtype int64$"):
        query(np.zeros((3, 2), np.int64))
    with pytest.raises(TypeError, match=r"^points: expected an N x 2 float64 array, got dtype <U1$"):
        query(np.array([["a", "b"]]))
    # float32, lists, non-contiguous views and empty arrays are fine.
    assert query(np.zeros((4, 2), np.float32)).shape == (4,)
    assert query([[1.0, 2.0]]).shape == (1,)
    assert query(np.zeros((4, 4))[:, ::2]).shape == (4,)
    assert query(np.zeros((0, 2))).shape == (0,)


def test_scan_arguments(g):
    scan = ring_scan()
    with pytest.raises(ValueError, match=r"^pose: expected finite \(x, y, theta\), got \(nan, 10, 0\)$"):
        g.insert_scan((np.nan, 10.0, 0.0), **scan)
    with pytest.raises(ValueError, match=r"^pose: expected finite \(x, y, theta\), got \(1.0, 2.0\)$"):
        g.insert_scan((1.0, 2.0), **scan)
    bad = dict(scan, ranges=np.full((2, 180), 4.0, np.float32))
    with pytest.raises(ValueError, match=r"^ranges: expected a 1-D float32 array, got shape \(2, 180\)$"):
        g.insert_scan((10.0, 10.0, 0.0), **bad)
    bad = dict(scan, ranges=np.full(360, 4, np.int32))
    with pytest.raises(TypeError, match=r"^ranges: expected a 1-D float32 array \(float64 is converted\), got dtype int32$"):
        g.insert_scan((10.0, 10.0, 0.0), **bad)
    with pytest.raises(ValueError, match="^range_max: expected the no-return range in metres, got None$"):
        g.insert_scan((10.0, 10.0, 0.0), np.ones(3, np.float32), angle_increment=0.1)
    with pytest.raises(ValueError, match=r"^angle_increment: expected the bearing step in radians"):
        g.insert_scan((10.0, 10.0, 0.0), np.ones(3, np.float32), range_max=8.0)
    with pytest.raises(ValueError, match=r"^angles: expected one bearing per range \(3\), got 2$"):
        g.insert_scan((10.0, 10.0, 0.0), np.ones(3, np.float32), angles=np.zeros(2), range_max=8.0)
    # agm's own checks come through with agm's message.
    with pytest.raises(agm.Error, match="^insertScan: expected 0 <= range_min and a finite range_max > 0"):
        g.insert_scan((10.0, 10.0, 0.0), np.ones(3, np.float32), angle_increment=0.1, range_max=-1.0)
    with pytest.raises(agm.Error, match=r"^BeamModel: hit probability must be in \(0.5, 1\), got 0.3$"):
        g.insert_scan((10.0, 10.0, 0.0), **scan, hit_probability=0.3)
    with pytest.raises(ValueError, match=r"^model: expected 'beam' or 'paper', got 'sonar'$"):
        g.insert_scan((10.0, 10.0, 0.0), **scan, model="sonar")
    with pytest.raises(agm.Error, match=r"^PaperModel: epsilon must be in \(0, 0.5\), got 0.7$"):
        g.insert_scan((10.0, 10.0, 0.0), **scan, model="paper", paper_epsilon=0.7)
    with pytest.raises(ValueError, match=r"^origin: expected finite \(x, y\), got \(inf, 0\)$"):
        g.insert_point_cloud((np.inf, 0.0), np.zeros((1, 2)))


def test_config_errors_are_agms(g):
    assert issubclass(agm.Error, RuntimeError)
    with pytest.raises(agm.Error, match=r"^GridConfig.resolution: expected a positive finite cell size"):
        agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=-1.0)
    with pytest.raises(agm.Error, match=r"^GridConfig.robot_size: expected a positive robot size"):
        agm.AdaptiveGrid4(size=(20.0, 20.0))
    with pytest.raises(agm.Error, match=r"^GridConfig.size.y: expected a positive finite size in metres, got nan$"):
        agm.UniformGrid(size=(20.0, float("nan")), resolution=0.1)
    with pytest.raises(agm.Error, match=r"^OccupancyParams.clamp_max: expected a probability in \(0, 1\), got 2$"):
        agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.1, clamp_max=2.0)
    with pytest.raises(ValueError, match=r"^size: expected \(x, y\) in metres, got 20.0$"):
        agm.AdaptiveGrid9(size=20.0, resolution=0.1)
    with pytest.raises(TypeError):
        agm.AdaptiveGrid9((20.0, 20.0))  # Keywords only.


def test_query_and_box_errors(g):
    with pytest.raises(ValueError, match=r"^directions: expected one per origin \(2 x 2\), got shape \(3, 2\)$"):
        g.cast_rays(np.zeros((2, 2)), np.ones((3, 2)), 5.0)
    with pytest.raises(ValueError, match=r"^max_range: expected finite ranges >= 0 in metres, got nan$"):
        g.cast_rays(np.zeros((2, 2)), np.ones((2, 2)), float("nan"))
    with pytest.raises(ValueError, match=r"^max_range: expected a number or 2 numbers"):
        g.cast_rays(np.zeros((2, 2)), np.ones((2, 2)), [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"^box: expected \(\(xmin, ymin\), \(xmax, ymax\)\)"):
        g.to_numpy(box=((5.0, 5.0), (1.0, 9.0)))
    with pytest.raises(ValueError, match=r"more than the 268435456 cells to_numpy\(\) draws$"):
        g.to_numpy(box=((0.0, 0.0), (1e4, 1e4)))
    with pytest.raises(ValueError, match=r"^values: expected 1 log-odds"):
        g.set(np.zeros((1, 2)), np.zeros(2))


def test_files_and_worlds_name_the_file(tmp_path):
    with pytest.raises(agm.Error, match="nope.log"):
        agm.read_carmen_log(tmp_path / "nope.log")
    (tmp_path / "w.yaml").write_text("name: x\nmap: {origin: [0, 0], size: [-1, 5]}\n")
    with pytest.raises(agm.Error, match=r"w\.yaml"):
        agm.load_world(tmp_path / "w.yaml")
    with pytest.raises(ValueError, match="^time: expected 'logger' or 'ipc', got 'wall'$"):
        agm.read_carmen_log(tmp_path / "nope.log", time="wall")


def test_match_options_and_scans_are_checked_before_matching(g):
    # A probe of hostile arguments: angular_window=1e6 or linear_window=300 took 3.5 GB and
    # more, and per-beam angles shorter than the ranges crashed the matcher.
    g.insert_scan((10.0, 10.0, 0.0), **ring_scan())
    scan = agm.LaserScan(np.full(360, 4.0, np.float32), angle_min=-np.pi, angle_increment=2 * np.pi / 360,
                         range_max=8.0)
    assert g.match_scan(scan, (10.0, 10.0, 0.0))["found"]
    with pytest.raises(ValueError, match=r"^linear_window: expected a finite number >= 0, got nan$"):
        g.match_scan(scan, (10.0, 10.0, 0.0), linear_window=float("nan"))
    with pytest.raises(ValueError, match=r"^angular_window: expected 0 to pi radians, got 1e\+06$"):
        g.match_scan(scan, (10.0, 10.0, 0.0), angular_window=1e6)
    with pytest.raises(ValueError, match=r"^rotation_penalty: expected a finite number >= 0, got -1$"):
        agm.PoseTracker(rotation_penalty=-1.0)
    with pytest.raises(agm.Error, match=r"^matchPoints: MatchOptions::linear_window: expected at most 2048 cells"):
        g.match_scan(scan, (10.0, 10.0, 0.0), linear_window=300.0)
    scan.angles = np.zeros(3)  # Not one a range.
    with pytest.raises(agm.Error, match=r"^scanPoints: the scan has 360 ranges but 3 angles$"):
        g.match_scan(scan, (10.0, 10.0, 0.0))
    with pytest.raises(agm.Error, match=r"^scanPoints: the scan has 360 ranges but 3 angles$"):
        agm.PoseTracker().track(g, scan, (10.0, 10.0, 0.0))


def test_paths_rays_and_cells_are_checked(g, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    # A bytes path names the file it spells (it had been written as "b'map.agm'").
    g.save(b"map.agm")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["map.agm"]
    assert agm.load(b"map.agm").leaf_count == g.leaf_count
    with pytest.raises(ValueError, match=r"^path: expected no NUL character"):
        g.save("nul\0.agm")
    with pytest.raises(agm.Error, match=r"^the output path is empty; expected a file name$"):
        g.save("")
    # A ROS map's base must end in a name (it had written the hidden '.pgm' and '.yaml').
    (tmp_path / "dir").mkdir()
    for base in ("", "dir/"):
        with pytest.raises(agm.Error, match=r"expected a base path that ends in a name"):
            g.write_ros_map(base)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["dir", "map.agm"]
    # cast_ray's max_range as cast_rays's (an infinite range had answered None, hit or not).
    for bad in (float("inf"), float("nan"), -1.0):
        with pytest.raises(ValueError, match=r"^max_range: expected finite ranges >= 0 in metres"):
            g.cast_ray((10.0, 10.0), (1.0, 0.0), bad)
    # set() checks every row before it writes one; a tree grows to hold a point outside it.
    before = g.log_odds(np.array([[10.0, 10.0], [11.0, 11.0]]))
    with pytest.raises(ValueError, match=r"^points: row 1, \(1e\+06, 0\), is not a point the map holds or can grow to .*; nothing was set$"):
        g.set(np.array([[10.0, 10.0], [1e6, 0.0]]), np.array([3.0, 3.0]))
    np.testing.assert_array_equal(g.log_odds(np.array([[10.0, 10.0], [11.0, 11.0]])), before)
    g.set(np.array([[50.0, 50.0]]), np.array([1.0]))
    assert g.log_odds(np.array([[50.0, 50.0]]))[0] == 1.0
    flat = agm.UniformGrid(size=(20.0, 20.0), resolution=0.05)
    with pytest.raises(ValueError, match=r"^points: row 0, \(50, 50\), is not a point the map holds"):
        flat.set(np.array([[50.0, 50.0]]), np.array([1.0]))
    # A box of 2^34 x 2^30 cells (whose count wrapped to 0 in 64 bits) is refused by size.
    with pytest.raises(ValueError, match=r"cells to_numpy\(\) draws$"):
        g.to_numpy(box=((0.0, 0.0), (2.0**34 * 0.05, 2.0**30 * 0.05)))
