#!/usr/bin/env python3
"""Extends an image world's tour so that it maps the space its map misses: reads the world file,
its map image and the picture `agm map` drew of the tour (its map.png and summary.json), and
writes a copy of the world whose tour goes on past its last waypoint to viewpoints that see
what the map does not hold, visited in the order of a short open tour by path length, on the
map image's clearance. Used for worlds/willow_garage.yaml (worlds/README.md says how).

The space to map is what a disc of the robot's diameter reaches from the robot's start (at the
image's pixels, as `agm explore` measures coverage). A viewpoint is a pixel clear of every
occupied pixel by --clearance, on a grid of 8 pixels; what it sees is what rays from it reach
within --view metres before an occupied pixel. Viewpoints are taken greedily, the one that sees
the most of what is still unseen first, while one sees at least --min-gain square metres more.
Paths between them are the shortest on the pixels clear by --clearance (each step's length
weighted by 1 + 0.3 m / clearance, so they keep to the middle of a passage), shortened by line
of sight at the same clearance; the order is the nearest neighbour's, improved by 2-opt and
Or-opt moves on the path lengths.

Needs NumPy, SciPy, Pillow and PyYAML (Debian: python3-numpy python3-scipy python3-pil
python3-yaml).

The written world names its image relative to where it is, and says in a comment how it was made:

  ./build/tools/agm map worlds/willow_garage.yaml -o out/willow_tour
  python3 tools/python/extend_tour.py worlds/willow_garage.yaml out/willow_tour docs/explore/tours/willow_garage_99.yaml"""

import argparse
import json
import math
import os
import sys
import tempfile
import textwrap

import numpy as np
import yaml
from PIL import Image
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra


class Grid:
    """The world's map image: occupied pixels, each pixel's clearance, world <-> pixel."""

    def __init__(self, image_yaml):
        with open(image_yaml) as f:
            meta = yaml.safe_load(f)
        path = os.path.join(os.path.dirname(image_yaml), meta["image"])
        pixels = np.array(Image.open(path).convert("L"), dtype=np.float64)
        p = pixels / 255.0 if meta.get("negate", 0) else (255.0 - pixels) / 255.0
        self.occupied = p > float(meta["occupied_thresh"])
        self.resolution = float(meta["resolution"])
        self.origin = (float(meta["origin"][0]), float(meta["origin"][1]))
        self.height, self.width = self.occupied.shape
        # Metres from a pixel's centre to the nearest occupied pixel's square (the image's edge
        # counts as occupied: the robot must stay inside the map).
        padded = np.pad(self.occupied, 1, constant_values=True)
        self.clearance = (ndimage.distance_transform_edt(~padded) * self.resolution - self.resolution / 2)[1:-1, 1:-1]

    def pixel(self, x, y):
        col = int(math.floor((x - self.origin[0]) / self.resolution))
        row = self.height - 1 - int(math.floor((y - self.origin[1]) / self.resolution))
        return row, col

    def point(self, row, col):
        return (self.origin[0] + (col + 0.5) * self.resolution,
                self.origin[1] + (self.height - 1 - row + 0.5) * self.resolution)

    def clear_at(self, x, y):
        row, col = self.pixel(x, y)
        inside = 0 <= row < self.height and 0 <= col < self.width
        return self.clearance[row, col] if inside else -1.0


def seen_by_tour(grid, tour_dir):
    """The pixels the tour's map calls free (map.png's white), on the image's pixels."""
    with open(os.path.join(tour_dir, "summary.json")) as f:
        summary = json.load(f)
    scale = summary["pictures"]["map_png_pixels_per_metre"]
    extent = summary["extent"]
    picture = np.array(Image.open(os.path.join(tour_dir, "map.png")).convert("L"))
    rows, cols = np.indices((grid.height, grid.width))
    x = grid.origin[0] + (cols + 0.5) * grid.resolution
    y = grid.origin[1] + (grid.height - 1 - rows + 0.5) * grid.resolution
    pc = np.floor((x - extent["origin_x"]) * scale).astype(int)
    pr = picture.shape[0] - 1 - np.floor((y - extent["origin_y"]) * scale).astype(int)
    inside = (pr >= 0) & (pr < picture.shape[0]) & (pc >= 0) & (pc < picture.shape[1])
    seen = np.zeros_like(inside)
    seen[inside] = picture[pr[inside], pc[inside]] > 250
    return seen


def clear_graph(grid, clearance):
    """The 8-connected graph of the pixels clear by 'clearance', and each pixel's node index."""
    ok = grid.clearance >= clearance
    node = -np.ones(ok.shape, np.int64)
    rows, cols = np.nonzero(ok)
    node[rows, cols] = np.arange(len(rows))
    edges_from, edges_to, weights = [], [], []
    h, w = ok.shape
    for dr, dc, length in ((0, 1, 1.0), (1, 0, 1.0), (1, 1, math.sqrt(2)), (1, -1, math.sqrt(2))):
        r0, r1, c0, c1 = max(0, -dr), h - max(0, dr), max(0, -dc), w - max(0, dc)
        a, b = node[r0:r1, c0:c1], node[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
        both = (a >= 0) & (b >= 0)
        narrow = np.minimum(grid.clearance[r0:r1, c0:c1], grid.clearance[r0 + dr:r1 + dr, c0 + dc:c1 + dc])[both]
        edges_from.append(a[both])
        edges_to.append(b[both])
        weights.append(length * grid.resolution * (1.0 + 0.3 / np.maximum(narrow, 0.05)))
    n = len(rows)
    graph = csr_matrix((np.concatenate(weights), (np.concatenate(edges_from), np.concatenate(edges_to))), shape=(n, n))
    return graph + graph.T, node, rows, cols


def segment_clear(grid, a, b, clearance):
    steps = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / (grid.resolution / 2)) + 1)
    return all(grid.clear_at(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])) >= clearance
               for t in np.linspace(0.0, 1.0, steps))


def shorten(grid, points, clearance):
    """Drops the points of a pixel path that line of sight at 'clearance' can skip."""
    kept, i = [points[0]], 0
    while i < len(points) - 1:
        j = min(len(points) - 1, i + 400)
        while j > i + 1 and not segment_clear(grid, points[i], points[j], clearance):
            j -= 1
        kept.append(points[j])
        i = j
    return kept


def visible(grid, row, col, view, unseen):
    """The unseen pixels (flat indices) that rays from (row, col) reach within 'view' metres."""
    angles = np.linspace(0.0, 2.0 * math.pi, 240, endpoint=False)
    steps = np.arange(1, int(view / (grid.resolution / 2))) * 0.5
    rr = np.round(row - np.sin(angles)[:, None] * steps[None, :]).astype(int)
    cc = np.round(col + np.cos(angles)[:, None] * steps[None, :]).astype(int)
    inside = (rr >= 0) & (rr < grid.height) & (cc >= 0) & (cc < grid.width)
    rr, cc = np.clip(rr, 0, grid.height - 1), np.clip(cc, 0, grid.width - 1)
    open_ray = np.cumsum(grid.occupied[rr, cc] | ~inside, axis=1) == 0
    rr, cc = rr[open_ray], cc[open_ray]
    hit = unseen[rr, cc]
    return np.unique(rr[hit] * grid.width + cc[hit])


def open_tour(cost):
    """An order of cost's nodes from node 0 (not returning): nearest neighbour, 2-opt, Or-opt."""
    n = len(cost)
    order, left = [0], set(range(1, n))
    while left:
        nearest = min(left, key=lambda j: cost[order[-1], j])
        order.append(nearest)
        left.remove(nearest)

    def length(o):
        return sum(cost[o[i], o[i + 1]] for i in range(len(o) - 1))

    best, improved = length(order), True
    while improved:
        improved = False
        for i in range(1, n - 1):
            for j in range(i + 1, n):
                o = order[:i] + order[i:j + 1][::-1] + order[j + 1:]
                if length(o) < best - 1e-9:
                    order, best, improved = o, length(o), True
        for i in range(1, n):
            for run in (1, 2, 3):
                if i + run > n:
                    continue
                segment, rest = order[i:i + run], order[:i] + order[i + run:]
                for at in range(len(rest)):
                    for s in (segment, segment[::-1]):
                        o = rest[:at + 1] + s + rest[at + 1:]
                        if length(o) < best - 1e-9:
                            order, best, improved = o, length(o), True
    return order


def write_world(world_path, out_path, image, waypoints, note):
    """The world file with its trajectory's waypoints replaced, its image named relative to
    out_path's folder and 'note' as a comment first (every other line as it was)."""
    with open(world_path) as f:
        lines = f.read().split("\n")
    image_path = os.path.relpath(os.path.join(os.path.dirname(world_path), image),
                                 os.path.dirname(os.path.abspath(out_path)))
    out, in_waypoints = [f"# {line}".rstrip() for line in note], False
    for line in lines:
        if line.startswith("image:"):
            out.append(f"image: {image_path}")
            continue
        if line.strip() == "waypoints:":
            out.append(line)
            out.extend(f"    - [{x:.2f}, {y:.2f}]" for x, y in waypoints)
            in_waypoints = True
            continue
        if in_waypoints and line.startswith("    - ["):
            continue
        in_waypoints = False
        out.append(line)
    folder = os.path.dirname(os.path.abspath(out_path))
    os.makedirs(folder, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=".extend_tour.", dir=folder)
    try:
        with os.fdopen(handle, "w") as f:
            f.write("\n".join(out))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, out_path)
    except BaseException:
        os.unlink(temporary)
        raise


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("world", help="the world file (an image world with a trajectory)")
    parser.add_argument("tour_map", help="the folder `agm map WORLD -o DIR` wrote (map.png, summary.json)")
    parser.add_argument("out", help="the world file to write")
    parser.add_argument("--clearance", type=float, default=0.3, help="metres from any occupied pixel (0.3)")
    parser.add_argument("--view", type=float, default=8.0, help="what a viewpoint sees, metres (8: the lidar's range)")
    parser.add_argument("--min-gain", type=float, default=12.0, help="square metres a viewpoint must add (12)")
    args = parser.parse_args()
    with open(args.world) as f:
        world = yaml.safe_load(f)
    if "image" not in world or "trajectory" not in world:
        sys.exit(f"{args.world}: expected an image world with a trajectory")
    grid = Grid(os.path.join(os.path.dirname(args.world), world["image"]))
    start = tuple(world["robot"]["start"][:2])
    radius = float(world["robot"].get("diameter", 0.42)) / 2.0
    waypoints = [tuple(map(float, p)) for p in world["trajectory"]["waypoints"]]
    if os.path.abspath(args.out) == os.path.abspath(args.world):
        sys.exit(f"{args.out}: is the world read; expected another file")

    labels, _ = ndimage.label(grid.clearance >= radius, structure=np.ones((3, 3)))
    reachable = labels == labels[grid.pixel(*start)]
    unseen = reachable & ~seen_by_tour(grid, args.tour_map)
    print(f"reachable {reachable.sum()} pixels, the tour's map misses {unseen.sum()} "
          f"({100.0 * unseen.sum() / reachable.sum():.2f} %)")

    graph, node, node_rows, node_cols = clear_graph(grid, args.clearance)
    candidates = np.argwhere(reachable & (grid.clearance >= args.clearance))
    candidates = candidates[(candidates[:, 0] % 8 == 0) & (candidates[:, 1] % 8 == 0)]
    sees = [visible(grid, r, c, args.view, unseen) for r, c in candidates]
    covered = np.zeros(grid.height * grid.width, bool)
    views = []
    min_pixels = args.min_gain / grid.resolution ** 2
    while True:
        gains = [np.count_nonzero(~covered[s]) for s in sees]
        best = int(np.argmax(gains))
        if gains[best] < min_pixels:
            break
        covered[sees[best]] = True
        views.append(tuple(candidates[best]))
    print(f"{len(views)} viewpoints see {100.0 * covered.sum() / max(1, unseen.sum()):.1f} % of what it misses")

    end_row, end_col = grid.pixel(*waypoints[-1])
    nodes = [node[end_row, end_col]] + [node[r, c] for r, c in views]
    if min(nodes) < 0:
        sys.exit(f"{args.world}: the tour's last waypoint is not clear by {args.clearance} m")
    if not views:
        sys.exit(f"{args.tour_map}: no viewpoint sees {args.min_gain:g} m^2 the tour's map missed; nothing to add")
    from_end = dijkstra(graph, indices=nodes[0])
    reached = [v for v, n in zip(views, nodes[1:]) if np.isfinite(from_end[n])]
    for r, c in views:
        if (r, c) not in reached:
            print(f"no path clear by {args.clearance:g} m from the last waypoint to the viewpoint at "
                  f"({grid.point(r, c)[0]:.2f}, {grid.point(r, c)[1]:.2f}); left out", file=sys.stderr)
    if not reached:
        sys.exit(f"{args.world}: no path clear by {args.clearance:g} m leads from the last waypoint to any viewpoint")
    nodes = [nodes[0]] + [node[r, c] for r, c in reached]
    distance, previous = dijkstra(graph, indices=nodes, return_predecessors=True)
    order = open_tour(distance[:, nodes])
    extension = []
    for a, b in zip(order, order[1:]):
        path = [nodes[b]]
        while path[-1] != nodes[a]:
            path.append(previous[a, path[-1]])
        points = [grid.point(node_rows[q], node_cols[q]) for q in reversed(path)]
        extension += shorten(grid, points, args.clearance)[1:]
    extended = waypoints + [(round(x, 2), round(y, 2)) for x, y in extension]
    note = textwrap.wrap(f"Written by tools/python/extend_tour.py (--clearance {args.clearance:g} --view {args.view:g} "
                         f"--min-gain {args.min_gain:g}) from {args.world} and the map of its tour: that tour's "
                         f"{len(waypoints)} waypoints, then {len(views)} viewpoints that see what its map missed. "
                         "The world file as it was follows.", 95) + [""]
    write_world(args.world, args.out, world["image"], extended, note)
    metres = sum(math.dist(extended[i], extended[i + 1]) for i in range(len(extended) - 1))
    print(f"wrote {args.out}: {len(extended)} waypoints ({len(extension)} added), "
          f"{metres:.1f} m from the first")


if __name__ == "__main__":
    main()
