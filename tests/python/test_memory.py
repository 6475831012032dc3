"""No growth of the process's memory over many inserts, queries and maps (RSS, /proc/self/statm)."""

import gc

import numpy as np

import agm
from conftest import ring_scan, rss_bytes


def test_inserts_and_queries_do_not_grow_the_process():
    g = agm.AdaptiveGrid9(size=(20.0, 20.0), resolution=0.05)
    rng = np.random.default_rng(2)
    points = rng.uniform(0, 20, (100_000, 2))
    origins = rng.uniform(8, 12, (1000, 2))
    directions = rng.normal(size=(1000, 2))

    def work(rounds):
        for i in range(rounds):
            scan = ring_scan()
            scan["ranges"] = rng.uniform(1.0, 6.0, 360).astype(np.float32)
            g.insert_scan((10.0 + rng.uniform(-1, 1), 10.0 + rng.uniform(-1, 1), rng.uniform(-3, 3)), **scan)
            g.insert_point_cloud((10.0, 10.0), points[:100] * 0.2 + 8.0)
            g.occupancy(points)
            g.log_odds(points)
            g.probability(points)
            g.cast_rays(origins, directions, 5.0)
            if i % 20 == 0:
                g.to_numpy()
                g.leaves()
            try:
                g.occupancy(np.zeros((3, 3)))
            except ValueError:
                pass

    work(100)  # The map reaches its size; allocators reach their working set.
    gc.collect()
    before = rss_bytes()
    work(200)
    gc.collect()
    grown = rss_bytes() - before
    # 200 rounds allocate about 1 GB of results in total; leaking one 100,000-point result
    # a round would show as 20 MB or more.
    assert grown < 8 * 1024 * 1024, f"RSS grew by {grown / 1e6:.1f} MB"


def test_making_and_dropping_maps_does_not_grow_the_process(tmp_path):
    def cycle(n):
        for _ in range(n):
            g = agm.AdaptiveGrid4(size=(20.0, 20.0), resolution=0.05)
            g.insert_scan((10.0, 10.0, 0.0), **ring_scan())
            g.save(tmp_path / "m.agm")
            agm.load(tmp_path / "m.agm").to_numpy()
            del g

    cycle(50)
    gc.collect()
    before = rss_bytes()
    cycle(500)
    gc.collect()
    grown = rss_bytes() - before
    assert grown < 8 * 1024 * 1024, f"RSS grew by {grown / 1e6:.1f} MB"
