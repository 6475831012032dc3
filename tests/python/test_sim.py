"""The simulator, the planner and the explorer from Python."""

import numpy as np
import pytest

import agm
from conftest import SOURCE_DIR

SMALL_ROOM = SOURCE_DIR / "worlds" / "small_room.yaml"
TURTLEBOT3_WORLD = SOURCE_DIR / "docs" / "explore" / "turtlebot3_world.yaml"


def test_a_world_runs_the_same_twice_and_maps():
    world = agm.load_world(SMALL_ROOM)
    assert world.name and world.size[0] > 0 and world.lidar_beams > 0
    first, second = agm.Simulator(world), agm.Simulator(world)
    a = [first.next() for _ in range(20)]
    b = second.run()
    assert second.finished and first.next() is not None
    assert len(b) > 20
    for x, y in zip(a, b):
        assert x.time == y.time and x.true_pose == y.true_pose
        np.testing.assert_array_equal(x.scan.ranges, y.scan.ranges)
    g = agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05)
    for record in b:
        g.insert_scan(record.true_pose, record.scan)
    picture = g.to_numpy()
    assert (picture >= 90).sum() > 100 and (picture == 12).sum() > 1000
    # The robot's start is free once mapped.
    assert g.occupancy_at(*world.start[:2]) == agm.FREE


def walled_floor(Map):
    """The README's planning example: a free floor with a wall at x = 10 m, open above 15 m."""
    g = Map(size=(20.0, 20.0), resolution=0.05)
    xs, ys = np.meshgrid(np.arange(400), np.arange(400))
    wall = (xs >= 200) & (xs < 204) & (ys < 300)
    centres = np.column_stack([xs.ravel() * 0.05 + 0.025, ys.ravel() * 0.05 + 0.025])
    free, occupied = np.log(0.1 / 0.9), np.log(0.95 / 0.05)
    g.set(centres, np.where(wall.ravel(), occupied, free))
    return g


@pytest.mark.parametrize("Map", [agm.AdaptiveGrid9, agm.AdaptiveGrid4])
def test_plan_path_goes_round_the_wall(Map):
    g = walled_floor(Map)
    plan = g.plan_path((5.0, 5.0), (15.0, 5.0), radius=0.21)
    assert plan["ok"] and plan["status"] == "found" and plan["message"] == ""
    w = plan["waypoints"]
    np.testing.assert_allclose(w[0], [5.0, 5.0])
    np.testing.assert_allclose(w[-1], [15.0, 5.0])
    assert w[:, 1].max() >= 15.0 + 0.21 - 1e-6  # Over the wall's end, with the clearance.
    assert plan["length"] == pytest.approx(np.linalg.norm(np.diff(w, axis=0), axis=1).sum())
    # The length is at least that of going via the wall's end.
    assert plan["length"] >= np.hypot(5.0, 10.0) * 2
    # Every segment keeps clear of the wall: samples along it are free.
    for a, b in zip(w[:-1], w[1:]):
        t = np.linspace(0, 1, 200)[:, None]
        assert (g.occupancy(a + t * (b - a)) == agm.FREE).all()
    blocked = g.plan_path((10.1, 5.0), (15.0, 5.0), radius=0.21)
    assert not blocked["ok"] and blocked["status"] == "start blocked" and blocked["message"]


@pytest.mark.parametrize("Map", [agm.AdaptiveGrid9, agm.AdaptiveGrid4])
def test_plan_path_to_nearest_takes_the_goal_nearest_by_path(Map):
    g = walled_floor(Map)
    # From (5, 5) the goal over the wall at (15, 5) is nearest in a straight line (10 m), but
    # the way round the wall's end is longer than the straight 12 m to (5, 17).
    goals = [(15.0, 5.0), (5.0, 17.0), (-50.0, 0.0), (10.1, 5.0)]
    plan = g.plan_path_to_nearest((5.0, 5.0), goals, radius=0.21)
    assert plan["ok"] and plan["goal"] == 1
    np.testing.assert_allclose(plan["waypoints"][-1], [5.0, 17.0])
    each = [g.plan_path((5.0, 5.0), goal, radius=0.21) for goal in goals]
    assert [p["status"] for p in each] == ["found", "found", "outside the map", "goal blocked"]
    assert plan["length"] == pytest.approx(each[1]["length"], rel=0.03)
    assert each[0]["length"] > plan["length"]
    none = g.plan_path_to_nearest((5.0, 5.0), goals[2:], radius=0.21)
    assert not none["ok"] and none["goal"] is None and none["status"] == "goal blocked"
    with pytest.raises(ValueError, match="goals"):
        g.plan_path_to_nearest((5.0, 5.0), [(1.0, float("nan"))])
    with pytest.raises(ValueError, match="goals"):
        g.plan_path_to_nearest((5.0, 5.0), [1.0, 2.0, 3.0])


def test_plan_path_reverse_probe_closes_an_enclosed_goal():
    g = walled_floor(agm.AdaptiveGrid9)
    # A closed 1.5 m room round (3, 13): the goal inside it cannot be reached from (5, 5).
    xs, ys = np.meshgrid(np.arange(40, 80), np.arange(240, 280))
    ring = (xs < 44) | (xs >= 76) | (ys < 244) | (ys >= 276)
    g.set(np.column_stack([xs[ring] * 0.05 + 0.025, ys[ring] * 0.05 + 0.025]), np.full(ring.sum(), np.log(0.95 / 0.05)))
    full = g.plan_path((5.0, 5.0), (3.0, 13.0), radius=0.21)
    probed = g.plan_path((5.0, 5.0), (3.0, 13.0), radius=0.21, reverse_probe=1000)
    assert full["status"] == probed["status"] == "unreachable"
    assert probed["expanded"] < 500 and full["expanded"] > 10 * probed["expanded"]
    # A reachable goal: the same path, the probe's nodes on top.
    plain = g.plan_path((5.0, 5.0), (15.0, 5.0), radius=0.21)
    with_probe = g.plan_path((5.0, 5.0), (15.0, 5.0), radius=0.21, reverse_probe=1000)
    np.testing.assert_array_equal(with_probe["waypoints"], plain["waypoints"])
    assert plain["expanded"] < with_probe["expanded"] <= plain["expanded"] + 1000


def test_frontiers_border_the_known_floor():
    g = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    xs, ys = np.meshgrid(np.arange(100, 300), np.arange(100, 300))
    g.set(np.column_stack([xs.ravel() * 0.05 + 0.025, ys.ravel() * 0.05 + 0.025]), np.full(xs.size, -2.0))
    regions = g.find_frontiers(radius=0.2, from_=(10.0, 10.0))
    assert len(regions) >= 1
    assert sum(r["length"] for r in regions) == pytest.approx(4 * 10.0, rel=0.05)
    assert all(r["has_goal"] and r["reachable"] for r in regions)
    for r in regions:
        assert g.occupancy_at(*r["goal"][:2]) == agm.FREE


def test_the_robot_explores_the_small_room():
    world = agm.load_world(SMALL_ROOM)
    g = agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05)
    result = agm.explore(world, g, max_time=300.0)
    # README: small_room is mapped in about 44 s simulated.
    assert result["finished"] and result["coverage"] > 0.95 and result["collisions"] == 0
    assert result["sim_time"] < 300.0 and result["goals"] >= 1
    assert (g.to_numpy() == 12).sum() > 1000
    trail = result["trail"]
    assert trail.shape[1] == 2 and np.allclose(trail[0], world.start[:2])
    steps = np.linalg.norm(np.diff(trail, axis=0), axis=1)
    assert (steps[:-1] >= 0.1).all() and steps.sum() <= result["path_length"] + 1e-9
    assert result["searches"] > 0 and result["expanded"] > 0
    assert result["searches_ruled_out"] == 0  # Every goal of the room is reachable.
    # The probe and the ruling out change no answer, only how many nodes the searches take.
    plain = agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05),
                        max_time=300.0, reverse_probe=0, rule_out_unreached_goals=False)
    assert plain["sim_time"] == result["sim_time"] and plain["goals"] == result["goals"]
    np.testing.assert_array_equal(plain["trail"], result["trail"])
    assert result["bare_radius_goals"] == 0  # The room has no doorway the planning margin misses.
    # Nor a goal behind one, so the retry of such goals changes nothing here.
    without = agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05),
                          max_time=300.0, retry_narrow_goals=False)
    assert without["sim_time"] == result["sim_time"] and without["goals"] == result["goals"]
    # TurtleBot3's world has a border whose unknown cells no disc of the robot fits, so the
    # rule that passes such borders over changes the run there (40.1 s with it, 33.6 s
    # without: the rule is a heuristic; in the small room it no longer changes the run).
    tb3 = agm.load_world(TURTLEBOT3_WORLD)
    kept = agm.explore(tb3, agm.AdaptiveGrid9(origin=tb3.origin, size=tb3.size, resolution=0.05), max_time=300.0)
    roomless = agm.explore(tb3, agm.AdaptiveGrid9(origin=tb3.origin, size=tb3.size, resolution=0.05),
                           max_time=300.0, remnant_without_room=False)
    assert kept["finished"] and roomless["finished"] and roomless["sim_time"] != kept["sim_time"]
    # The corner cut reaches the follower: stopping on every corner takes longer here.
    stopping = agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05),
                           max_time=300.0, corner_cut=0.0)
    assert stopping["finished"] and stopping["sim_time"] > result["sim_time"]
    with pytest.raises(ValueError, match="lookahead"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05), lookahead=-0.1)
    with pytest.raises(ValueError, match=r"turn_in_place: expected an angle in \(0, pi\] radians, got 0"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05), turn_in_place=0.0)
    with pytest.raises(ValueError, match=r"speed_gain: expected a gain in \(0, 10000\] 1/s, got -1"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05), speed_gain=-1.0)
    with pytest.raises(ValueError, match=r"turn_gain: expected a gain in \(0, 10000\] 1/s, got 0"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05), turn_gain=0.0)
    with pytest.raises(ValueError, match=r"corner_cut: expected a distance in \[0, 1\] m, got 2"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05), corner_cut=2.0)
    with pytest.raises(ValueError, match=r"remnant_unknown_area: expected a finite number >= 0, got -1"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05),
                    remnant_unknown_area=-1.0)
    with pytest.raises(ValueError, match=r"remnant_reach: expected at most 10 m, got 20"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05), remnant_reach=20.0)
    with pytest.raises(ValueError, match=r"narrow_goal_unknown_area: expected a finite number >= 0, got -1"):
        agm.explore(world, agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05),
                    narrow_goal_unknown_area=-1.0)


def test_a_world_without_a_tour_is_explored_and_not_mapped(tmp_path):
    room = SMALL_ROOM.read_text()
    no_tour = tmp_path / "no_tour.yaml"
    no_tour.write_text(room[:room.index("trajectory:")])
    with pytest.raises(agm.Error, match=r"no_tour.yaml: the world has no trajectory.*agm.explore in Python"):
        agm.map_world(no_tour)
    world = agm.load_world(no_tour)
    g = agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=0.05)
    result = agm.explore(world, g, max_time=300.0)
    assert result["finished"] and result["coverage"] >= 0.99 and result["collisions"] == 0
