#!/usr/bin/env python3
"""Times the agm Python module beside the same work in a C++ loop, in one run, in CPU time
(time.process_time for Python; the C++ loops, agm._bench_*, time themselves with the process
CPU clock), and prints the ratios against the issue's targets:

  - bulk queries: occupancy(points) for a million points reaches at least half the C++ rate
    (the C++ side: map.occupancy(point) over the same points in a loop);
  - inserting the Intel log from Python takes at most 1.2x the C++ time (the C++ side: one
    ScanInserter over the same records at their true poses).

  PYTHONPATH=build/src/python /usr/bin/python3 bench/python_bench.py [--repeats N] [--log LOG]

Each figure is the fastest of --repeats runs (default 5)."""

import argparse
import pathlib
import time

import numpy as np

import agm

ROOT = pathlib.Path(__file__).resolve().parents[1]


def log_extent(records, margin=1.0):
    xs, ys = [], []
    for r in records:
        x, y, theta = r.true_pose
        s = r.scan
        ranges = s.ranges
        keep = (ranges < s.range_max) & (ranges >= s.range_min)
        bearings = theta + s.angle_min + s.angle_increment * np.arange(len(ranges))
        xs += [x + ranges[keep] * np.cos(bearings[keep]), [x]]
        ys += [y + ranges[keep] * np.sin(bearings[keep]), [y]]
    xs, ys = np.concatenate(xs), np.concatenate(ys)
    origin = (float(np.floor(xs.min() - margin)), float(np.floor(ys.min() - margin)))
    return origin, (float(np.ceil(xs.max() + margin) - origin[0]), float(np.ceil(ys.max() + margin) - origin[1]))


def cpu(function):
    start = time.process_time()
    function()
    return time.process_time() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--log", default=str(ROOT.parent / "shared/datasets/intel_research_lab/intel.gfs.log"))
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--resolution", type=float, default=0.05)
    args = parser.parse_args()

    log = agm.read_carmen_log(args.log)
    records = log["records"]
    origin, size = log_extent(records)
    arrays = [(r.true_pose, r.scan.ranges, r.scan.angle_min, r.scan.angle_increment, r.scan.range_min,
               r.scan.range_max) for r in records]
    print(f"{args.log}: {len(records)} scans; maps of {size[0]:g} x {size[1]:g} m at {args.resolution} m; "
          f"fastest of {args.repeats} runs, CPU time")

    def fresh(Map):
        return Map(origin=origin, size=size, resolution=args.resolution)

    results = []
    for Map in (agm.AdaptiveGrid9, agm.AdaptiveGrid4, agm.UniformGrid):
        # Inserting: the C++ loop; Python passing each record's LaserScan; Python passing
        # NumPy ranges and the LaserScan fields as keywords.
        cpp_insert = min(agm._bench_insert_log(fresh(Map), records) for _ in range(args.repeats))

        def insert_scans(g):
            for r in records:
                g.insert_scan(r.true_pose, r.scan)

        def insert_arrays(g):
            for pose, ranges, amin, ainc, rmin, rmax in arrays:
                g.insert_scan(pose, ranges, angle_min=amin, angle_increment=ainc, range_min=rmin, range_max=rmax)

        py_scans = min(cpu(lambda: insert_scans(g)) for g in (fresh(Map) for _ in range(args.repeats)))
        py_arrays = min(cpu(lambda: insert_arrays(g)) for g in (fresh(Map) for _ in range(args.repeats)))

        # Querying: a million points spread over the map, on the whole log's map.
        g = fresh(Map)
        insert_scans(g)
        rng = np.random.default_rng(1)
        points = np.column_stack([rng.uniform(origin[0], origin[0] + size[0], args.points),
                                  rng.uniform(origin[1], origin[1] + size[1], args.points)])
        cpp_query = min(agm._bench_occupancy(g, points)[0] for _ in range(args.repeats))
        py_query = min(cpu(lambda: g.occupancy(points)) for _ in range(args.repeats))
        py_log_odds = min(cpu(lambda: g.log_odds(points)) for _ in range(args.repeats))
        assert int((g.occupancy(points) == agm.OCCUPIED).sum()) == agm._bench_occupancy(g, points)[1]
        results.append((Map.__name__, cpp_insert, py_scans, py_arrays, cpp_query, py_query, py_log_odds))

    print()
    print("| map | insert: C++ | Python, LaserScan | ratio | Python, NumPy ranges | ratio | "
          "occupancy: C++ | Python | Python rate / C++ rate | log_odds: Python |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, ci, ps, pa, cq, pq, pl in results:
        n = args.points / 1e6
        print(f"| {name} | {ci * 1e3:.1f} ms | {ps * 1e3:.1f} ms | {ps / ci:.2f}x | {pa * 1e3:.1f} ms | "
              f"{pa / ci:.2f}x | {n / cq:.1f} M/s | {n / pq:.1f} M/s | {cq / pq:.2f} | {n / pl:.1f} M/s |")
    print()
    worst_insert = max(max(ps, pa) / ci for _, ci, ps, pa, *_ in results)
    worst_query = min(cq / pq for *_, cq, pq, _ in results)
    print(f"target: Python inserts at most 1.2x the C++ time: worst {worst_insert:.2f}x "
          f"({'met' if worst_insert <= 1.2 else 'NOT met'})")
    print(f"target: Python bulk queries at least half the C++ rate: worst {worst_query:.2f} "
          f"({'met' if worst_query >= 0.5 else 'NOT met'})")


if __name__ == "__main__":
    main()
