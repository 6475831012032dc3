"""The maps: construction, inserts and queries, against hand-computed values, the scalar
queries, and the flat grid fed the same data (agm's tree stores the same quantised values)."""

import math

import numpy as np
import pytest

import agm
from conftest import ring_scan

# agm's quantised beam model: a hit is round(logit(0.7) * 1024) steps of 1/1024, a miss
# round(logit(0.4) * 1024); hand-computed from the formula.
HIT = round(math.log(0.7 / 0.3) * 1024) / 1024
MISS = round(math.log(0.4 / 0.6) * 1024) / 1024
MAP_TYPES = [agm.AdaptiveGrid9, agm.AdaptiveGrid4, agm.UniformGrid]


def test_smallest_use_exactly_as_the_issue_writes_it():
    g = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)          # origin=(0, 0) by default
    g.insert_scan((10.0, 10.0, 0.0), np.full(360, 4.0, np.float32), angle_min=-np.pi,
                  angle_increment=2 * np.pi / 360, range_min=0.1, range_max=8.0)
    classes = g.occupancy(np.array([[14.0, 10.0], [12.0, 10.0]]))      # one class per point
    grid = g.to_numpy()                                                # int8, -1 and 0..100
    # The wall at 4 m is hit once (p = 0.7), the cell half way was crossed (p = 0.4: observed,
    # not yet free under the free threshold 0.25).
    assert classes.dtype == np.uint8 and classes.tolist() == [agm.OCCUPIED, agm.UNKNOWN]
    assert grid.dtype == np.int8 and grid.shape == (400, 400)
    assert set(np.unique(grid).tolist()) == {-1, 40, 70}
    assert grid[200, 280] == 70 and grid[200, 240] == 40 and grid[0, 0] == -1
    np.testing.assert_allclose(g.log_odds(np.array([[14.0, 10.0], [12.0, 10.0]])), [HIT, MISS])


@pytest.mark.parametrize("Map", MAP_TYPES)
def test_values_after_repeated_scans_match_the_formula(Map):
    g = Map(size=(20.0, 20.0), resolution=0.05)
    for _ in range(3):
        g.insert_scan((10.0, 10.0, 0.0), **ring_scan())
    # Three misses in a crossed cell, three hits in the wall; each clamped to [0.1192, 0.971].
    lo = round(math.log(0.1192 / 0.8808) * 1024) / 1024
    hi = round(math.log(0.971 / 0.029) * 1024) / 1024
    expected = [min(hi, 3 * HIT), max(lo, 3 * MISS), math.nan]
    got = g.log_odds(np.array([[14.01, 10.01], [12.0, 10.0], [1.0, 1.0]]))
    np.testing.assert_allclose(got, expected)
    assert g.occupancy(np.array([[14.01, 10.01], [12.0, 10.0], [1.0, 1.0]])).tolist() == [2, 1, 0]
    p = g.probability(np.array([[12.0, 10.0], [1.0, 1.0]]))
    np.testing.assert_allclose(p, [1 / (1 + math.exp(-expected[1])), 0.5])


def test_grid_config_keywords_reach_the_map():
    g = agm.AdaptiveGrid9(size=(50.0, 50.0), robot_size=0.42, origin=(-5.0, 2.0), free_threshold=0.3)
    assert g.resolution == pytest.approx(50 / 3 ** 5)  # The paper's rule: 0.206 m, depth 5.
    assert g.depth == 5
    assert g.origin == (-5.0, 2.0) and g.size == (50.0, 50.0)
    assert g.config["free_threshold"] == 0.3
    assert agm.UniformGrid(size=(10.0, 5.0), resolution=0.1).width == 100
    assert agm.UniformGrid(size=(10.0, 5.0), resolution=0.1).height == 50


def random_map(Map, seed=7):
    """A map of a few scans with random ranges at random poses (the same for every map type)."""
    rng = np.random.default_rng(seed)
    g = Map(size=(20.0, 20.0), resolution=0.05, allow_growth=False)
    for _ in range(10):
        pose = (rng.uniform(6, 14), rng.uniform(6, 14), rng.uniform(-np.pi, np.pi))
        scan = ring_scan()
        scan["ranges"] = rng.uniform(0.5, 6.0, 360).astype(np.float32)
        g.insert_scan(pose, **scan)
    return g


@pytest.mark.parametrize("Map", [agm.AdaptiveGrid9, agm.AdaptiveGrid4])
def test_trees_hold_the_flat_grids_values_on_every_cell(Map):
    tree, flat = random_map(Map), random_map(agm.UniformGrid)
    np.testing.assert_array_equal(tree.to_numpy(), flat.to_numpy())
    xs, ys = np.meshgrid(np.arange(0.025, 20, 0.05), np.arange(0.025, 20, 0.05))
    points = np.column_stack([xs.ravel(), ys.ravel()])
    np.testing.assert_array_equal(tree.log_odds(points), flat.log_odds(points))
    np.testing.assert_array_equal(tree.occupancy(points), flat.occupancy(points))
    assert (tree.occupancy(points) == agm.OCCUPIED).sum() > 300


@pytest.mark.parametrize("Map", MAP_TYPES)
def test_bulk_queries_equal_the_scalar_ones(Map):
    g = random_map(Map)
    rng = np.random.default_rng(1)
    points = rng.uniform(-1, 21, (2000, 2))
    points[:5] = [[np.nan, 1.0], [np.inf, 2.0], [1e300, 0.0], [-1e-9, 5.0], [20.0, 20.0]]
    occupancy, log_odds, probability = g.occupancy(points), g.log_odds(points), g.probability(points)
    for (x, y), o, l, p in zip(points, occupancy, log_odds, probability):
        assert o == g.occupancy_at(x, y)
        assert (math.isnan(l) and math.isnan(g.log_odds_at(x, y))) or l == g.log_odds_at(x, y)
        assert p == g.probability_at(x, y)
    assert set(occupancy.tolist()) == {0, 1, 2}


@pytest.mark.parametrize("Map", MAP_TYPES)
def test_cast_rays_equal_cast_ray_and_a_brute_force_march(Map):
    g = random_map(Map)
    rng = np.random.default_rng(3)
    origins = rng.uniform(5, 15, (300, 2))
    angles = rng.uniform(-np.pi, np.pi, 300)
    directions = np.column_stack([np.cos(angles), np.sin(angles)])
    distances, points = g.cast_rays(origins, directions, 6.0)
    hits = 0
    for o, d, dist, point in zip(origins, directions, distances, points):
        single = g.cast_ray(o, d, 6.0)
        if single is None:
            assert math.isinf(dist) and np.isnan(point).all()
        else:
            hits += 1
            assert single[0] == dist and single[1] == tuple(point)
        # March in 1/50 of a cell: the first sample in an occupied cell is at most a step past
        # where the ray enters it (a ray may also clip an occupied cell's corner between two
        # samples: then just past the entry point is occupied).
        step = 0.001
        ts = np.arange(0, 6.0, step)
        classes = g.occupancy(o + ts[:, None] * d)
        first = np.flatnonzero(classes == agm.OCCUPIED)
        if not math.isinf(dist):
            assert g.occupancy_at(*(o + (dist + 1e-9) * d)) == agm.OCCUPIED
        if first.size == 0:
            assert math.isinf(dist) or dist > 6.0 - step or g.occupancy_at(*(o + (dist + 1e-9) * d)) == agm.OCCUPIED
        else:
            assert dist <= ts[first[0]] + 1e-9
            assert dist >= ts[first[0]] - step - 1e-9 or g.occupancy_at(*(o + (dist + 1e-9) * d)) == agm.OCCUPIED
    assert hits > 100
    # One range a ray, too.
    d2, _ = g.cast_rays(origins, directions, np.full(300, 6.0))
    np.testing.assert_array_equal(d2, distances)


@pytest.mark.parametrize("Map", MAP_TYPES)
def test_leaves_tile_the_map_and_carry_the_queried_values(Map):
    g = random_map(Map)
    leaves = g.leaves()
    assert leaves.dtype.names == ("centre", "size", "value", "depth", "class")
    (x0, y0), (x1, y1) = g.bounds
    assert leaves["size"].__pow__(2).sum() == pytest.approx((x1 - x0) * (y1 - y0))
    np.testing.assert_array_equal(g.occupancy(leaves["centre"]), leaves["class"])
    np.testing.assert_array_equal(g.log_odds(leaves["centre"]), leaves["value"])
    if Map is not agm.UniformGrid:
        assert len(leaves) == g.leaf_count
        side = 3 if Map is agm.AdaptiveGrid9 else 2
        np.testing.assert_allclose(leaves["size"], g.resolution * side ** (g.depth - leaves["depth"]))
        # Painting the leaves gives to_numpy() back (-1 unknown, else round(100 p)).
        picture = np.full((400, 400), -1, np.int8)
        res = g.resolution
        for leaf in leaves:
            if np.isnan(leaf["value"]):
                continue
            cx, cy = leaf["centre"]
            half = leaf["size"] / 2
            c0, c1 = int(round((cx - half) / res)), int(round((cx + half) / res))
            r0, r1 = int(round((cy - half) / res)), int(round((cy + half) / res))
            picture[max(r0, 0):min(r1, 400), max(c0, 0):min(c1, 400)] = round(100 / (1 + math.exp(-leaf["value"])))
        np.testing.assert_array_equal(picture, g.to_numpy())
    # A box keeps the leaves that overlap it.
    some = g.leaves(box=((9.0, 9.0), (11.0, 11.0)))
    assert 0 < len(some) < len(leaves)
    half = some["size"] / 2
    assert ((some["centre"][:, 0] + half >= 9.0) & (some["centre"][:, 0] - half <= 11.0)).all()


@pytest.mark.parametrize("Map", MAP_TYPES)
def test_to_numpy_over_a_box_is_that_part_of_the_whole(Map):
    g = random_map(Map)
    whole = g.to_numpy()
    part = g.to_numpy(box=((5.0, 6.0), (12.0, 9.5)))
    np.testing.assert_array_equal(part, whole[120:190, 100:240])
    # Outside the map is unknown.
    outside = g.to_numpy(box=((-1.0, -1.0), (0.5, 0.5)))
    assert outside.shape == (30, 30)
    assert (outside[:20, :] == -1).all()
    np.testing.assert_array_equal(outside[20:, 20:], whole[:10, :10])


@pytest.mark.parametrize("Map", MAP_TYPES)
def test_point_clouds_and_rays(Map):
    cloud = Map(size=(20.0, 20.0), resolution=0.05)
    stats = cloud.insert_point_cloud((10.0, 10.0), np.array([[14.0, 10.0], [10.0, 13.0], [np.nan, 1.0]]))
    assert stats.beams == 3 and stats.beams_used == 2 and stats.skipped_invalid == 1
    np.testing.assert_allclose(cloud.log_odds(np.array([[14.01, 10.01], [10.01, 13.01], [12.0, 10.01]])),
                               [HIT, HIT, MISS])
    ray = Map(size=(20.0, 20.0), resolution=0.05)
    ray.insert_ray((10.0, 10.0), (14.0, 10.0), hit=False)
    assert ray.occupancy_at(14.01, 10.01) == agm.UNKNOWN
    assert ray.log_odds_at(12.0, 10.01) == pytest.approx(MISS)


def test_a_laser_scan_object_and_its_fields():
    scan = agm.LaserScan(np.full(360, 4.0, np.float32), angle_min=-np.pi, angle_increment=2 * np.pi / 360,
                         range_min=0.1, range_max=8.0)
    a, b = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05), agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    a.insert_scan((10.0, 10.0, 0.3), scan)
    b.insert_scan((10.0, 10.0, 0.3), **ring_scan())
    np.testing.assert_array_equal(a.to_numpy(), b.to_numpy())
    assert len(scan) == 360 and scan.ranges.dtype == np.float32
    # float64 ranges are converted, per-beam angles are used when given.
    c = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    c.insert_scan((10.0, 10.0, 0.3), np.full(360, 4.0), angles=(-np.pi + 2 * np.pi / 360 * np.arange(360)),
                  range_min=0.1, range_max=8.0)
    np.testing.assert_array_equal(c.to_numpy(), a.to_numpy())
    # A mounting pose shifts the sensor.
    d = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    d.insert_scan((9.0, 10.0, 0.0), **ring_scan(), mounting=(1.0, 0.0, 0.0))
    e = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    e.insert_scan((10.0, 10.0, 0.0), **ring_scan())
    np.testing.assert_array_equal(d.to_numpy(), e.to_numpy())


def test_no_return_readings_and_stats():
    g = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    ranges = np.array([4.0, 8.0, np.inf, np.nan, 0.05, -1.0], np.float32)
    stats = g.insert_scan((10.0, 10.0, 0.0), ranges, angle_min=0.0, angle_increment=0.5, range_min=0.1,
                          range_max=8.0)
    assert (stats.beams, stats.beams_used, stats.skipped_no_return, stats.skipped_invalid,
            stats.skipped_below_min) == (6, 1, 2, 2, 1)
    cleared = g.insert_scan((10.0, 10.0, 0.0), ranges, angle_min=0.0, angle_increment=0.5, range_min=0.1,
                            range_max=8.0, no_return_free_length=3.0)
    assert cleared.no_return_cleared == 2 and cleared.beams_used == 3


@pytest.mark.parametrize("Map", [agm.AdaptiveGrid9, agm.AdaptiveGrid4])
def test_set_then_compact(Map):
    g = Map(size=(20.0, 20.0), resolution=0.05)
    xs, ys = np.meshgrid(np.arange(0.025, 20, 0.05), np.arange(0.025, 20, 0.05))
    points = np.column_stack([xs.ravel(), ys.ravel()])
    g.set(points, np.full(len(points), -2.0))
    g.compact()
    # Far fewer leaves than the 160,000 cells: the free floor merged (the leaves left line the
    # map's edge, which does not fall on the root's coarse squares).
    assert g.leaf_count < 160_000 / 40
    assert (g.occupancy(points) == agm.FREE).all()
    g.set(np.array([[3.0, 3.0]]), np.array([np.nan]))
    assert g.occupancy_at(3.0, 3.0) == agm.UNKNOWN
    g.clear()
    assert (g.to_numpy() == -1).all()


def test_threads_share_a_map_while_the_gil_is_released():
    import threading
    g = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    rng = np.random.default_rng(5)
    points = rng.uniform(0, 20, (200_000, 2))
    errors = []

    def query():
        try:
            for _ in range(20):
                classes = g.occupancy(points)
                assert classes.shape == (200_000,) and classes.max() <= 2
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=query) for _ in range(2)]
    for t in threads:
        t.start()
    poses = [(10.0 + 0.01 * i, 10.0, 0.01 * i) for i in range(100)]
    for pose in poses:
        g.insert_scan(pose, **ring_scan())
    for t in threads:
        t.join()
    assert not errors
    # The queries beside the inserts changed nothing: the same scans alone give the same map.
    alone = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    for pose in poses:
        alone.insert_scan(pose, **ring_scan())
    np.testing.assert_array_equal(g.to_numpy(), alone.to_numpy())
    assert (g.to_numpy() == 97).sum() > 100


def test_bulk_queries_and_inserts_let_other_threads_run():
    # While one thread is in a long call, the main thread spins and stamps the time. With the
    # GIL held for the call, the main thread would stop for all of it but one switch interval
    # (5 ms): one gap as long as the call. Released, the stamps cover the call (a loaded
    # machine may still pause the main thread now and then, hence the margin).
    import threading
    import time
    g = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    g.insert_scan((10.0, 10.0, 0.0), **ring_scan())
    points = np.random.default_rng(9).uniform(0, 20, (4_000_000, 2))
    for call in (lambda: g.occupancy(points), lambda: g.insert_point_cloud((10.0, 10.0), points[:400_000] * 0.3 + 7.0)):
        span = []

        def work():
            start = time.perf_counter()
            call()
            span.extend([start, time.perf_counter()])

        thread = threading.Thread(target=work)
        stamps = []
        thread.start()
        while thread.is_alive():
            stamps.append(time.perf_counter())
        thread.join()
        start, end = span
        inside = [start] + [t for t in stamps if start < t < end] + [end]
        longest_gap = max(b - a for a, b in zip(inside[:-1], inside[1:]))
        assert end - start > 0.05 and longest_gap < 0.8 * (end - start), (end - start, longest_gap)


def test_a_call_waiting_for_a_busy_map_lets_other_threads_run():
    # One thread inserts a long point cloud (the map's lock held, the GIL released); a second
    # calls a scalar query on the same map, which must wait for the lock: it waits without the
    # GIL, so the main thread keeps running all along.
    import threading
    import time
    g = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    cloud = np.random.default_rng(4).uniform(7, 13, (600_000, 2))
    span, answers = [], []

    def insert():
        start = time.perf_counter()
        g.insert_point_cloud((10.0, 10.0), cloud)
        span.extend([start, time.perf_counter()])

    def query():
        time.sleep(0.01)
        answers.append(g.occupancy_at(10.0, 10.0))

    threads = [threading.Thread(target=insert), threading.Thread(target=query)]
    stamps = []
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        stamps.append(time.perf_counter())
    for t in threads:
        t.join()
    start, end = span
    inside = [start] + [t for t in stamps if start < t < end] + [end]
    longest_gap = max(b - a for a, b in zip(inside[:-1], inside[1:]))
    assert end - start > 0.05 and longest_gap < 0.8 * (end - start), (end - start, longest_gap)
    assert len(answers) == 1


@pytest.mark.parametrize("Map", MAP_TYPES)
def test_values_saturate_at_8191_steps_in_every_map(Map):
    # A cell holds +-8191 steps of 1/1024 log-odds (the 9-ary tree's finest cells are 14 bits);
    # every map type saturates there, so they hold the same values.
    g = Map(size=(3.0, 3.0), resolution=0.1)
    points = np.array([[0.55, 0.55], [1.05, 0.55], [1.55, 0.55], [2.05, 0.55]])
    g.set(points, np.array([100.0, -100.0, 8191 / 1024, -3.0]))
    assert g.log_odds(points).tolist() == [8191 / 1024, -8191 / 1024, 8191 / 1024, -3.0]
