"""agm.map_world and agm.map_log: the library's mapping pipeline from Python, against maps built
scan by scan through the bindings, and against the files it writes."""

import json

import numpy as np
import pytest

import agm
from conftest import SHARED_DIR, SOURCE_DIR, shared

SMALL_ROOM = SOURCE_DIR / "worlds" / "small_room.yaml"
INTEL = SHARED_DIR / "datasets" / "intel_research_lab" / "intel.gfs.log"


def test_map_world_is_the_scan_by_scan_map_and_writes_the_set(tmp_path):
    result = agm.map_world(SMALL_ROOM, compare=True, out_dir=tmp_path / "out")
    assert [row["label"] for row in result["rows"]] == ["uniform grid", "adaptive N=9", "quadtree N=4"]
    assert result["chosen_row"] == 1
    assert sorted(result["written"]) == sorted(
        ["map.agm", "map.png", "map_cells.png", "side_by_side.png", "summary.json", "poses.csv", "table1.txt"])

    # The same simulation inserted scan by scan from Python, no-returns cleared to range_max.
    world = agm.load_world(SMALL_ROOM)
    records = agm.Simulator(world).run()
    assert result["scans"] == len(records)
    assert result["beams"] == sum(len(r.scan.ranges) for r in records)
    tree = agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05, robot_size=world.robot_diameter)
    for record in records:
        tree.insert_scan(record.true_pose, record.scan, no_return_free_length=world.lidar_range_max)
    tree.compact()
    built = result["maps"]["9"]
    assert built.node_count == tree.node_count
    np.testing.assert_array_equal(built.to_numpy(), tree.to_numpy())
    assert result["rows"][1]["nodes"] == built.node_count
    # The saved map is the returned one; summary.json has the run's counts.
    np.testing.assert_array_equal(agm.load(tmp_path / "out" / "map.agm").to_numpy(), built.to_numpy())
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["scans"] == result["scans"]
    assert result["maps"]["uniform"] is not None and result["maps"]["4"] is not None


def test_map_log_covers_the_poses_plus_the_margin():
    result = agm.map_log(INTEL, margin=2.0, tree="4")
    assert result["scans"] == 910
    assert result["maps"]["4"] is not None and result["maps"]["9"] is None and result["maps"]["uniform"] is None
    log = agm.read_carmen_log(INTEL)
    xs = [r.true_pose[0] for r in log["records"]]
    assert result["origin"][0] == pytest.approx(min(xs) - 2.0)
    assert result["size"][0] == pytest.approx(max(xs) - min(xs) + 4.0)
    assert result["pose_error"] is None  # A log's poses are not ground truth.


def test_graph_poses_report_their_pose_graph():
    result = agm.map_world(SMALL_ROOM, pose="graph", resolution=0.1)
    graph = result["pose_graph"]
    assert graph["keyframes"] > 10 and graph["loops"] > 0 and graph["seconds"] > 0
    matched = agm.map_world(SMALL_ROOM, pose="matched", resolution=0.1)
    assert matched["pose_graph"] is None
    assert result["pose_error"]["rms_position_m"] < matched["pose_error"]["rms_position_m"] + 0.01


def test_matched_poses_track_against_a_map_of_their_own_by_default():
    # The default tracking map is the library's (miss agm.TRACKING_MISS_PROBABILITY); None
    # matches against the map itself, which gives other poses.
    assert agm.TRACKING_MISS_PROBABILITY == 0.49
    default = agm.map_world(SMALL_ROOM, pose="matched", resolution=0.1)
    named = agm.map_world(SMALL_ROOM, pose="matched", resolution=0.1, tracking_miss=agm.TRACKING_MISS_PROBABILITY)
    itself = agm.map_world(SMALL_ROOM, pose="matched", resolution=0.1, tracking_miss=None)
    assert default["pose_error"] == named["pose_error"]
    assert default["pose_error"] != itself["pose_error"]


def test_seed_and_odometry_are_those_of_a_world_file_that_says_them(tmp_path):
    text = SMALL_ROOM.read_text()
    assert "\nseed: 42\n" in text
    copy = tmp_path / "small_room_seed_7.yaml"
    copy.write_text(text.replace("\nseed: 42\n", "\nseed: 7\n"))
    flag = agm.map_world(SMALL_ROOM, pose="odometry", resolution=0.1, odometry="paper", seed=7)
    file = agm.map_world(copy, pose="odometry", resolution=0.1, odometry="paper")
    own = agm.map_world(SMALL_ROOM, pose="odometry", resolution=0.1, odometry="paper")
    assert flag["pose_error"] == file["pose_error"]
    assert flag["pose_error"] != own["pose_error"]
    assert flag["pose_error"]["rms_position_m"] > 0.05
    exact = agm.map_world(SMALL_ROOM, pose="odometry", resolution=0.1, odometry="none", seed=7)
    assert exact["pose_error"]["rms_position_m"] == pytest.approx(0.0, abs=1e-9)
    for bad in (-1, 2**64):
        with pytest.raises(ValueError, match="seed: expected a whole number from 0 to 18446744073709551615, got "):
            agm.map_world(SMALL_ROOM, seed=bad)
    for bad in (1.5, True, "7"):
        with pytest.raises(TypeError, match="seed: expected an int or None, got "):
            agm.map_world(SMALL_ROOM, seed=bad)
    with pytest.raises(ValueError, match="odometry: expected 'paper', 'default', 'none' or None, got 'wheels'"):
        agm.map_world(SMALL_ROOM, odometry="wheels")


def test_a_corrected_log_with_simulated_odometry_is_scored_as_agm_log_does():
    log = shared("intel_research_lab/intel.gfs.log")
    exact = agm.map_log(log, resolution=0.2, pose="odometry", odometry="none")
    assert exact["pose_error"]["rms_position_m"] == pytest.approx(0.0, abs=1e-6)
    a = agm.map_log(log, resolution=0.2, pose="odometry", odometry="paper", odometry_seed=3)
    b = agm.map_log(log, resolution=0.2, pose="odometry", odometry="paper", odometry_seed=4)
    assert a["pose_error"]["rms_position_m"] > 0.3
    assert a["pose_error"] != b["pose_error"]
    with pytest.raises(ValueError, match="odometry: expected 'paper', 'default', 'none' or None, got 'wheels'"):
        agm.map_log(log, odometry="wheels")


def test_bad_options_and_files_raise():
    with pytest.raises(ValueError, match="tree: expected '9', '4' or 'uniform', got '7'"):
        agm.map_world(SMALL_ROOM, tree="7")
    with pytest.raises(ValueError, match="pose: expected"):
        agm.map_world(SMALL_ROOM, pose="gps")
    with pytest.raises(agm.Error, match="does not exist"):
        agm.map_world(SOURCE_DIR / "worlds" / "no_such_world.yaml")
    # The library's floor on a cell, as agm map's --resolution has it (0.1 mm held gigabytes).
    with pytest.raises(agm.Error, match=r"^MapRequest::resolution: expected a cell size of at least 0.005 m, got 1e-04$"):
        agm.map_world(SMALL_ROOM, resolution=1e-4)


def test_point_voxel_cap_reaches_the_tracker():
    # 0 is the default (every return in a voxel's mean), and a cap no voxel reaches is the same;
    # a cap that some reach fixes the means the refinement fits to, which moves the later poses
    # (small_room's own draw: 0.0053 m uncapped, 0.0046 m with 30). The semantics are tested in
    # C++ (PointMap.AVoxelsMeanIsFixedAtItsCapWhileItsSidesKeepCounting).
    def error(**cap):
        return agm.map_world(SMALL_ROOM, pose="matched", odometry="paper", **cap)["pose_error"]
    default = error()
    assert error(point_voxel_cap=0) == default
    assert error(point_voxel_cap=10**9) == default
    assert error(point_voxel_cap=30) != default
    # A map update rule's share of new space reaches the tracker too; (0.4, 15, 0.01) is the
    # default, and None (every scan) is not.
    assert error(map_update=(0.4, 15.0, 0.01)) != error(map_update=(0.4, 15.0))
    assert error(map_update=(0.4, 15.0, 0.01)) == default
    assert error(map_update=None) != default
    with pytest.raises(TypeError):
        agm.map_world(SMALL_ROOM, pose="matched", point_voxel_cap=-1)
    # The window's widening after kept stretches (MatchOptions::kept_window_growth): small_room
    # keeps no direction for long enough to change (README.md), and a bad value is refused.
    assert error(window_growth=0.0) == default
    with pytest.raises(ValueError, match="window_growth: expected a number >= 0"):
        agm.map_world(SMALL_ROOM, pose="matched", window_growth=-1.0)
    with pytest.raises(ValueError, match="window_growth: expected a number >= 0"):
        agm.PoseTracker(window_growth=float("inf"))

    # The same through PoseTracker, on the tour's first 60 scans.
    world = agm.load_world(SMALL_ROOM)
    records = agm.Simulator(world).run()[:60]
    def poses(**cap):
        grid = agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05)
        tracker = agm.PoseTracker(**cap)
        out = []
        for record in records:
            out.append(tracker.track(grid, record.scan, record.odometry_pose))
            grid.insert_scan(out[-1], record.scan, miss_probability=agm.TRACKING_MISS_PROBABILITY)
        return out
    uncapped = poses()
    assert poses(point_voxel_cap=10**9) == uncapped
    assert poses(point_voxel_cap=1) != uncapped


def test_point_refine_is_the_trackers_refinement_on_points():
    # The CLI's figures for small_room with the paper's Q (README.md, Positioning): 0.0053 m with
    # the refinement, 0.0193 m with --point-refine off.
    # The runs are chaotic (a rounding moves every later pose), so the bounds are loose.
    on = agm.map_world(SMALL_ROOM, pose="matched", odometry="paper")["pose_error"]
    off = agm.map_world(SMALL_ROOM, pose="matched", odometry="paper", point_refine=False)["pose_error"]
    assert on["rms_position_m"] < 0.015
    assert on["rms_position_m"] < 0.8 * off["rms_position_m"]
    assert on["rms_heading_deg"] < 0.6 * off["rms_heading_deg"]

    # The tracker without it: its pose is the grid match's, scan after scan.
    world = agm.load_world(SMALL_ROOM)
    records = agm.Simulator(world).run()[:40]
    grids = {flag: agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05) for flag in (True, False)}
    differs = 0
    for flag, grid in grids.items():
        tracker = agm.PoseTracker(point_refine=flag)
        for record in records:
            pose = tracker.track(grid, record.scan, record.odometry_pose)
            grid.insert_scan(pose, record.scan, miss_probability=agm.TRACKING_MISS_PROBABILITY)
            if not flag:
                assert pose == tracker.last_match["pose"]
            elif tracker.last_match["found"] and pose != tracker.last_match["pose"]:
                differs += 1
    assert differs > 20
