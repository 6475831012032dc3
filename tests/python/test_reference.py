"""The module against the C++ API on the same input: agm_py_reference (reference.cpp) maps,
queries and plans through C++ only, and the Python results must be the same bit for bit."""

import numpy as np
import pytest

import agm
from conftest import log_extent, shared, SOURCE_DIR

SCANS = 300  # Of the Intel log's 910: enough to map most of the building.


@pytest.fixture(scope="module")
def intel_extent(intel_log):
    return log_extent(intel_log)


@pytest.mark.parametrize("tree", ["9", "4", "uniform"])
def test_the_intel_log_maps_to_the_same_file(tree, intel_log, intel_extent, reference, tmp_path):
    (ox, oy), (a, b) = intel_extent
    cpp_file, py_file = tmp_path / "cpp.agm", tmp_path / "py.agm"
    reference("map-log", intel_log["path"], SCANS, tree, ox, oy, a, b, 0.05, cpp_file)
    Map = {"9": agm.AdaptiveGrid9, "4": agm.AdaptiveGrid4, "uniform": agm.UniformGrid}[tree]
    g = Map(origin=(ox, oy), size=(a, b), resolution=0.05)
    for record in intel_log["records"][:SCANS]:
        scan = record.scan
        g.insert_scan(record.true_pose, scan.ranges, angle_min=scan.angle_min,
                      angle_increment=scan.angle_increment, range_min=scan.range_min,
                      range_max=scan.range_max)
    g.save(py_file)
    assert py_file.read_bytes() == cpp_file.read_bytes()
    # And the map read back from the C++ file answers as the Python one.
    cpp = Map.load(cpp_file)
    np.testing.assert_array_equal(cpp.to_numpy(), g.to_numpy())
    assert (g.to_numpy() >= 0).mean() > 0.2


def test_the_paper_model_maps_to_the_same_file(intel_log, intel_extent, reference, tmp_path):
    (ox, oy), (a, b) = intel_extent
    cpp_file, py_file = tmp_path / "cpp.agm", tmp_path / "py.agm"
    reference("map-log", intel_log["path"], 60, "9", ox, oy, a, b, 0.05, cpp_file, "paper")
    g = agm.AdaptiveGrid9(origin=(ox, oy), size=(a, b), resolution=0.05)
    for record in intel_log["records"][:60]:
        g.insert_scan(record.true_pose, record.scan, model="paper")
    g.save(py_file)
    assert py_file.read_bytes() == cpp_file.read_bytes()
    beam = agm.AdaptiveGrid9(origin=(ox, oy), size=(a, b), resolution=0.05)
    for record in intel_log["records"][:60]:
        beam.insert_scan(record.true_pose, record.scan)
    assert (beam.to_numpy() != g.to_numpy()).any()  # The model made a difference.


@pytest.fixture(scope="module")
def intel_map(intel_log, intel_extent, reference, tmp_path_factory):
    (ox, oy), (a, b) = intel_extent
    path = tmp_path_factory.mktemp("intel") / "intel.agm"
    reference("map-log", intel_log["path"], SCANS, "9", ox, oy, a, b, 0.05, path)
    return path, agm.load(path)


def test_queries_equal_the_cpp_queries(intel_map, intel_extent, reference, tmp_path):
    path, g = intel_map
    (ox, oy), (a, b) = intel_extent
    rng = np.random.default_rng(11)
    points = np.column_stack([rng.uniform(ox - 1, ox + a + 1, 5000), rng.uniform(oy - 1, oy + b + 1, 5000)])
    points_file = tmp_path / "points.txt"
    np.savetxt(points_file, points, fmt="%.17g")
    rows = [line.split() for line in reference("query", path, points_file).splitlines()]
    classes = np.array([int(r[0]) for r in rows], np.uint8)
    log_odds = np.array([float(r[1]) for r in rows])
    np.testing.assert_array_equal(g.occupancy(points), classes)
    np.testing.assert_array_equal(g.log_odds(points), log_odds)
    assert set(classes.tolist()) == {0, 1, 2}


def test_cast_rays_equal_the_cpp_cast_ray(intel_map, intel_log, reference, tmp_path):
    path, g = intel_map
    origins = np.array([r.true_pose[:2] for r in intel_log["records"][:SCANS:3]])
    angles = np.linspace(0, 40 * np.pi, len(origins))
    directions = np.column_stack([np.cos(angles), np.sin(angles)])
    rays_file = tmp_path / "rays.txt"
    np.savetxt(rays_file, np.column_stack([origins, directions, np.full(len(origins), 10.0)]), fmt="%.17g")
    rows = reference("cast", path, rays_file).splitlines()
    distances, points = g.cast_rays(origins, directions, 10.0)
    hits = 0
    for row, d, p in zip(rows, distances, points):
        if row == "none":
            assert np.isinf(d) and np.isnan(p).all()
        else:
            hits += 1
            expected = [float(v) for v in row.split()]
            assert [d, p[0], p[1]] == expected
    assert hits > len(rows) // 2


def test_plan_path_equals_the_cpp_plan(intel_map, intel_log, reference):
    path, g = intel_map
    start = intel_log["records"][0].true_pose[:2]
    goal = intel_log["records"][SCANS // 2].true_pose[:2]
    lines = reference("plan", path, *start, *goal, 0.2).splitlines()
    plan = g.plan_path(start, goal, radius=0.2)
    assert plan["ok"] and plan["status"] == lines[0] == "found"
    assert plan["length"] == float(lines[1]) and plan["expanded"] == int(lines[2])
    expected = np.array([[float(v) for v in line.split()] for line in lines[3:]]).reshape(-1, 2)
    np.testing.assert_array_equal(plan["waypoints"], expected)


def test_a_simulated_world_maps_as_in_cpp(reference, tmp_path):
    world_file = SOURCE_DIR / "worlds" / "small_room.yaml"
    cpp_file, py_file = tmp_path / "cpp.agm", tmp_path / "py.agm"
    reference("map-world", world_file, 50, 0.05, cpp_file)
    world = agm.load_world(world_file)
    g = agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05)
    simulator = agm.Simulator(world)
    for _ in range(50):
        record = simulator.next()
        g.insert_scan(record.true_pose, record.scan)
    g.save(py_file)
    assert py_file.read_bytes() == cpp_file.read_bytes()


def test_match_scan_equals_the_cpp_match(intel_map, intel_log, reference):
    path, g = intel_map
    index, offset = 100, (0.12, -0.08, 0.03)
    cpp = [float(v) for v in reference("match", path, intel_log["path"], index, *offset).split()]
    record = intel_log["records"][index]
    guess = tuple(p + d for p, d in zip(record.true_pose, offset))
    match = g.match_scan(record.scan, guess)
    assert list(match["pose"]) + [float(match["found"]), match["score"]] == cpp
    # The scan was mapped at its true pose: the match finds it back.
    assert match["found"] and np.hypot(match["pose"][0] - record.true_pose[0],
                                       match["pose"][1] - record.true_pose[1]) < 0.05
    assert abs(match["pose"][2] - record.true_pose[2]) < 0.01


def test_pose_tracker_tracks_as_in_cpp(intel_log, intel_extent, reference):
    # Mapping with the tracker from the log's odometry poses, each scan inserted at its tracked
    # pose: the same poses as the C++ tracker's, bit for bit.
    (ox, oy), (a, b) = intel_extent
    cpp = np.array([[float(v) for v in line.split()]
                    for line in reference("track", intel_log["path"], 60, ox, oy, a, b, 0.05).splitlines()])
    g = agm.AdaptiveGrid9(origin=(ox, oy), size=(a, b), resolution=0.05)
    tracker = agm.PoseTracker()
    poses = []
    for record in intel_log["records"][:60]:
        pose = tracker.track(g, record.scan, record.odometry_pose)
        g.insert_scan(pose, record.scan)
        poses.append(pose)
    np.testing.assert_array_equal(np.array(poses), cpp)
    assert tracker.scans == 60 and tracker.matched >= 50 and tracker.last_match["found"]


def test_pose_tracker_map_update_rule(intel_log, intel_extent):
    # Without a rule every scan is due; with one too large to reach only the first is, and the
    # rest are matched against that one scan's map; a negative threshold is refused by name.
    (ox, oy), (a, b) = intel_extent
    due = {}
    for name, rule in (("every", None), ("first", (1e6, 1e6))):
        g = agm.AdaptiveGrid9(origin=(ox, oy), size=(a, b), resolution=0.05)
        tracker = agm.PoseTracker(map_update=rule)
        due[name] = []
        for record in intel_log["records"][:20]:
            pose = tracker.track(g, record.scan, record.odometry_pose)
            due[name].append(tracker.map_update_due)
            if tracker.map_update_due:
                g.insert_scan(pose, record.scan)
    assert due["every"] == [True] * 20
    assert due["first"] == [True] + [False] * 19
    with pytest.raises(ValueError, match="map_update"):
        agm.PoseTracker(map_update=(-0.1, 5.0))
    # A share of new space, the thresholds out of reach: against the map of one scan (many of
    # its walls' cells one hit, or hit and passed: classed unknown) the second scan has more
    # than 1 % of its points in unknown cells, not all of them; without the share (dropped on
    # the way) it would not be taken.
    g = agm.AdaptiveGrid9(origin=(ox, oy), size=(a, b), resolution=0.05)
    first, second = intel_log["records"][0], intel_log["records"][1]
    taken = {}
    for share in (0.01, 1.0):
        g.clear()
        tracker = agm.PoseTracker(map_update=(1e6, 1e6, share))
        g.insert_scan(tracker.track(g, first.scan, first.odometry_pose), first.scan)
        tracker.track(g, second.scan, second.odometry_pose)
        taken[share] = tracker.map_update_due
    assert taken == {0.01: True, 1.0: False}
    with pytest.raises(ValueError, match="share at most 1"):
        agm.PoseTracker(map_update=(0.4, 15.0, 1.5))


def test_map_world_refuses_a_bad_tracking_option_by_name():
    # Checked before the world is read, so the path need not exist.
    with pytest.raises(ValueError, match="map_update: expected"):
        agm.map_world("no_such_world.yaml", pose="matched", map_update=(0.4,))
    with pytest.raises(ValueError, match=r"match_prior: expected \(per m\^2, per rad\^2\), both >= 0"):
        agm.map_world("no_such_world.yaml", pose="matched", match_prior=(-1.0, 2.0))
    with pytest.raises(ValueError, match=r"tracking_miss: expected a miss probability in \(0, 0.5\) or None, got 0.5"):
        agm.map_log("no_such_log.clf", pose="matched", tracking_miss=0.5)
    with pytest.raises(ValueError, match="score: expected 'evidence' or 'probability', got 'p'"):
        agm.PoseTracker(score="p")
    with pytest.raises(ValueError, match="min_information: expected a number >= 0, got -1"):
        agm.PoseTracker(min_information=-1.0)
    with pytest.raises(ValueError, match="steady_margin: expected a finite score margin >= 0, got -0.1"):
        agm.PoseTracker(steady_margin=-0.1)
    with pytest.raises(ValueError, match="steady_margin: expected a finite score margin >= 0, got nan"):
        agm.PoseTracker(steady_margin=float("nan"))
    assert agm.STEADY_PREDICTION_MARGIN == 0.1
