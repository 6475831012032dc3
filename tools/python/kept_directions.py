#!/usr/bin/env python3
"""Where a matched run's tracker kept the odometry: reads the poses.csv that `agm map` or
`agm log` writes with --pose matched|graph and prints how many scans kept the prediction in
some direction (the scan constrained it less than MatchOptions::min_information: an aisle whose
ends the lidar did not see), the path driven so, the longest such stretches, and what an ideal
smoother would still get wrong along them: each stretch anchored exactly at the scans before and
after it, the odometry a random walk of SIGMA metres per square-root metre in between (a Brownian
bridge, variance SIGMA^2 s (L - s) / L at s metres into a stretch of L), as an RMS over all scans.
Standard library only.

  agm map worlds/office50.yaml --odometry paper --pose matched -o out/office50_matched
  python3 tools/python/kept_directions.py out/office50_matched/poses.csv"""

import argparse
import csv
import io
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_files import Refused, read_text  # noqa: E402

MATCH_COLUMNS = ("match_found", "match_kept_directions")


def read_rows(path):
    """The rows of a poses.csv as dicts; raises ValueError naming the file when the match columns
    are missing (a run with --pose truth or odometry has none), a value is not a finite number or
    the text is not CSV, and tool_files.Refused when the file is not a regular file of text."""
    with io.StringIO(read_text(path, "poses.csv", newline="")) as f:
        reader = csv.DictReader(f)
        try:
            missing = [c for c in ("x", "y") + MATCH_COLUMNS if c not in (reader.fieldnames or [])]
            if missing:
                raise ValueError(f"{path}: no column {', '.join(missing)}; expected the poses.csv of a run "
                                 "with --pose matched or graph")
            # Distances along the true path when the file has it (simulation), else the mapped one.
            x, y = ("true_x", "true_y") if "true_x" in reader.fieldnames else ("x", "y")
            rows = []
            for line, row in enumerate(reader, start=2):
                try:
                    row_x, row_y = float(row[x]), float(row[y])
                    if not (math.isfinite(row_x) and math.isfinite(row_y)):
                        raise ValueError
                    rows.append((row_x, row_y, row["match_found"] == "1", int(row["match_kept_directions"])))
                except (TypeError, ValueError):
                    shown = str(row) if len(str(row)) <= 200 else str(row)[:200] + "..."
                    raise ValueError(f"{path}:{line}: expected finite numbers in {x}, {y}, match_found and "
                                     f"match_kept_directions, got {shown}") from None
        except csv.Error as error:  # line_num counts the lines read whole: the bad one is the next.
            raise ValueError(f"{path}:{reader.line_num + 1}: not CSV ({error}); expected the poses.csv agm writes") from None
    return rows


def kept_stretches(rows, sigma):
    """Figures of 'rows' (x, y, found, kept) for odometry noise 'sigma' (m per sqrt(m))."""
    kept = [found and directions > 0 for _, _, found, directions in rows]
    step = [0.0] + [math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(rows, rows[1:])]
    stretches, bridge_sq = [], 0.0
    i = 0
    while i < len(rows):
        if not kept[i]:
            i += 1
            continue
        j = i
        while j < len(rows) and kept[j]:
            j += 1
        # From the last constrained scan before (i - 1) to the first after (j); a stretch that
        # ends the run is bridged to its last scan (so it is counted short).
        end = min(j, len(rows) - 1)
        arc = [0.0]
        for k in range(i, end + 1):
            arc.append(arc[-1] + step[k])
        length = arc[-1]
        if length > 0.0:
            bridge_sq += sum(sigma * sigma * s * (length - s) / length for s in arc[1:j - i + 1])
        stretches.append(length)
        i = j
    return {
        "scans": len(rows),
        "kept_scans": sum(kept),
        "not_found": sum(1 for _, _, found, _ in rows if not found),
        "path_m": sum(step),
        "kept_path_m": sum(s for s, k in zip(step, kept) if k),
        "stretches": sorted(stretches, reverse=True),
        "ideal_rms_m": math.sqrt(bridge_sq / len(rows)) if rows else 0.0,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("poses", help="poses.csv of a run with --pose matched or graph")
    parser.add_argument("--sigma", type=float, default=0.1,
                        help="odometry noise along the kept directions, m per sqrt(m) (the paper's Q: 0.1)")
    args = parser.parse_args()
    if not (args.sigma >= 0.0 and math.isfinite(args.sigma)):
        parser.error(f"--sigma: expected a number >= 0, got {args.sigma}")
    try:
        figures = kept_stretches(read_rows(args.poses), args.sigma)
    except (OSError, ValueError, Refused) as error:
        print(f"kept_directions: error: {error}", file=sys.stderr)
        return 1
    n, path = max(figures["scans"], 1), max(figures["path_m"], 1e-12)
    count = len(figures["stretches"])
    stretches = (f"in {count} stretch{'es' if count != 1 else ''} (longest "
                 + ", ".join(f"{s:.1f}" for s in figures["stretches"][:5]) + " m)") if count else "in no stretch"
    print(f"{args.poses}: {figures['scans']} scans, {figures['kept_scans']} ({figures['kept_scans'] / n:.1%}) "
          f"kept the odometry in some direction, {figures['not_found']} matched nothing")
    print(f"  path {figures['path_m']:.1f} m, {figures['kept_path_m']:.1f} m ({figures['kept_path_m'] / path:.1%}) "
          f"with a direction kept, {stretches}")
    print(f"  an ideal smoother anchored at both ends of each stretch, odometry {args.sigma:g} m/sqrt(m): "
          f"{figures['ideal_rms_m']:.4f} m RMS along the kept directions")
    return 0


if __name__ == "__main__":
    sys.exit(main())
