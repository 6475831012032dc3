#!/usr/bin/env python3
"""Maps a CARMEN log (by default the Intel Research Lab's) with agm from Python and draws it
with matplotlib: free white, occupied black, unknown grey, the robot's path in red. Saves the
picture to --output and shows it too when there is a display (unless --no-show).

  PYTHONPATH=build/src/python /usr/bin/python3 tools/python/map_intel.py \
      ../shared/datasets/intel_research_lab/intel.gfs.log -o out/intel_python.png"""

import argparse
import math
import os
import pathlib
import sys
import time

import numpy as np

import agm

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_files import Refused, check_output, write_atomically  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", nargs="?", default=str(ROOT.parent / "shared/datasets/intel_research_lab/intel.gfs.log"))
    parser.add_argument("-o", "--output", default="out/intel_python.png", help="the picture (PNG)")
    parser.add_argument("--resolution", type=float, default=0.05, help="finest cell, metres")
    parser.add_argument("--no-show", action="store_true", help="only save the picture")
    args = parser.parse_args()
    if not (math.isfinite(args.resolution) and args.resolution >= 0.005):
        parser.error(f"--resolution: expected a finite cell of at least 0.005 m, got {args.resolution:g}")
    try:
        check_output(args.output, [args.log])
        draw(args)
    except (agm.Error, OSError, ValueError, Refused) as error:
        print(f"map_intel: error: {error}", file=sys.stderr)
        return 1
    return 0


def draw(args):
    import matplotlib
    if args.no_show or not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    log = agm.read_carmen_log(args.log)
    records = log["records"]
    poses = np.array([r.true_pose for r in records])
    # The map covers the poses and every return, with a metre to spare.
    ends = []
    for r in records:
        s = r.scan
        keep = (s.ranges >= s.range_min) & (s.ranges < s.range_max)
        bearing = r.true_pose[2] + s.angle_min + s.angle_increment * np.arange(len(s))
        ends.append(np.column_stack([r.true_pose[0] + s.ranges[keep] * np.cos(bearing[keep]),
                                     r.true_pose[1] + s.ranges[keep] * np.sin(bearing[keep])]))
    ends = np.concatenate(ends + [poses[:, :2]])
    lo, hi = np.floor(ends.min(axis=0) - 1.0), np.ceil(ends.max(axis=0) + 1.0)
    grid = agm.AdaptiveGrid9(origin=tuple(lo), size=tuple(hi - lo), resolution=args.resolution)

    start = time.process_time()
    for r in records:
        grid.insert_scan(r.true_pose, r.scan)
    seconds = time.process_time() - start
    grid.compact()
    print(f"{len(records)} scans in {seconds:.2f} s CPU: {grid.leaf_count} leaves, "
          f"{grid.memory_bytes / 1000:.1f} kB")

    picture = grid.to_numpy()  # -1 unknown, 0..100: row 0 at the minimum y.
    # The map's classes (free at p <= 0.25, occupied at p >= 0.65) white and black, unknown grey,
    # and the cells observed but undecided in between.
    shade = np.where(picture < 0, 0.75, np.where(picture <= 25, 1.0, np.where(picture >= 65, 0.0, 1.0 - picture / 100.0)))
    figure, axes = plt.subplots(figsize=(6, 6 * (hi[1] - lo[1]) / (hi[0] - lo[0])), dpi=90)
    axes.imshow(shade, cmap="gray", vmin=0.0, vmax=1.0, origin="lower", interpolation="nearest",
                extent=(lo[0], hi[0], lo[1], hi[1]))
    axes.plot(poses[:, 0], poses[:, 1], color="red", linewidth=0.6)
    axes.set_title(f"{pathlib.Path(args.log).name}: AdaptiveGrid9, {args.resolution} m, {grid.leaf_count} leaves")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    figure.tight_layout()
    write_atomically(args.output, lambda f: figure.savefig(f, format="png"), inputs=[args.log], binary=True)
    print(f"wrote {args.output}")
    if not args.no_show and os.environ.get("DISPLAY"):
        plt.show()


if __name__ == "__main__":
    sys.exit(main())
