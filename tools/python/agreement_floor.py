#!/usr/bin/env python3
"""How far a map's agreement with the truth-pose map falls for pose errors of a known size:
simulates a world's tour once, maps its scans at the true poses (the reference, as `agm map
--pose truth` does), then at the true poses moved by a constant offset, or by independent
Gaussian noise a scan, and prints each map's agreement (the share of the reference's known
cells it classifies the same, what `agm map` reports against issue 12's 99 %), and that of the
truth-pose maps of other noise draws of the world (--seed). Needs the agm Python module
(PYTHONPATH=build/src/python); standard library otherwise.

  PYTHONPATH=build/src/python python3 tools/python/agreement_floor.py worlds/small_room.yaml"""

import argparse
import math
import random
import sys

# (label, x, y metres, heading degrees): constant offsets of every pose.
OFFSETS = [("offset 5 mm in x", 0.005, 0.0, 0.0), ("offset 10 mm in x", 0.01, 0.0, 0.0),
           ("offset 7 mm in x and in y", 0.007, 0.007, 0.0), ("offset 20 mm in x", 0.02, 0.0, 0.0)]
# The most cells a world may have at the maps' 5 cm (small_room has 19,200, the warehouse 480,000):
# each map is compared cell by cell in Python, about a microsecond a cell.
MAX_CELLS = 4_000_000
# (label, sigma metres an axis, sigma degrees): independent noise a scan.
NOISE = [("noise 1 mm an axis", 0.001, 0.0), ("noise 2 mm an axis", 0.002, 0.0),
         ("noise 5 mm an axis", 0.005, 0.0), ("noise 10 mm an axis", 0.01, 0.0),
         ("noise 5 mm an axis and 0.1 deg", 0.005, 0.1)]


def agreement(reference, other, origin, size, resolution):
    """The share of 'reference''s known cells (class 1 free or 2 occupied at the centre of each
    cell of the box) where 'other' gives the same class; 1.0 when none is known. Both maps answer
    occupancy_at(x, y) -> 0 unknown, 1 free, 2 occupied."""
    columns, rows = round(size[0] / resolution), round(size[1] / resolution)
    known = same = 0
    for i in range(columns):
        for j in range(rows):
            x, y = origin[0] + (i + 0.5) * resolution, origin[1] + (j + 0.5) * resolution
            expected = reference.occupancy_at(x, y)
            if expected == 0:
                continue
            known += 1
            same += other.occupancy_at(x, y) == expected
    return same / known if known else 1.0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="agreement_floor", description=__doc__.split("\n\n")[0])
    parser.add_argument("world", help="a world file (worlds/*.yaml)")
    parser.add_argument("--seeds", type=int, nargs="*", default=[101, 202],
                        help="other noise draws whose truth-pose maps to compare (default 101 202)")
    args = parser.parse_args(argv)
    for seed in args.seeds:
        if seed < 0:
            parser.error(f"--seeds: expected seeds >= 0, got {seed}")
    import agm  # Here, so that --help works without the module.

    resolution = 0.05
    try:
        return compare(agm, args, resolution)
    except (agm.Error, OSError, ValueError) as error:
        print(f"agreement_floor: error: {error}", file=sys.stderr)
        return 1


def compare(agm, args, resolution):
    world = agm.load_world(args.world)
    cells = (world.size[0] / resolution) * (world.size[1] / resolution)
    if not cells <= MAX_CELLS:
        raise ValueError(f"{args.world}: the world is {world.size[0]:g} x {world.size[1]:g} m, {cells:.0f} cells at "
                         f"{resolution} m; expected at most {MAX_CELLS} (each map is compared cell by cell in Python)")
    records = agm.Simulator(world).run()
    no_return = world.lidar_range_max  # As `agm map`: no-returns clear free space that far.

    def mapped(move):
        grid = agm.AdaptiveGrid9(origin=world.origin, size=world.size, resolution=resolution)
        for record in records:
            grid.insert_scan(move(record.true_pose), record.scan, no_return_free_length=no_return)
        return grid

    reference = mapped(lambda pose: pose)
    print(f"{args.world}: {len(records)} scans, agreement with its truth-pose map at {resolution} m")
    for label, dx, dy, degrees in OFFSETS:
        moved = mapped(lambda p, dx=dx, dy=dy, degrees=degrees: (p[0] + dx, p[1] + dy, p[2] + math.radians(degrees)))
        print(f"  {label}: {100 * agreement(reference, moved, world.origin, world.size, resolution):.2f} %")
    for label, sigma, degrees in NOISE:
        draw = random.Random(1)
        noisy = mapped(lambda p, s=sigma, d=degrees: (p[0] + draw.gauss(0, s), p[1] + draw.gauss(0, s),
                                                      p[2] + draw.gauss(0, math.radians(d)) if d else p[2]))
        print(f"  {label}: {100 * agreement(reference, noisy, world.origin, world.size, resolution):.2f} %")
    for seed in args.seeds:
        other = agm.map_world(args.world, pose="truth", seed=seed)["maps"]["9"]
        print(f"  the truth-pose map of --seed {seed}: "
              f"{100 * agreement(reference, other, world.origin, world.size, resolution):.2f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
