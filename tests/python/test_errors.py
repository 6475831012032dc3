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
