#!/usr/bin/env python3
"""Extends an image world's tour so that it maps the space its map misses: reads the world file,
its map image and the picture `agm map` drew of the tour (its map.png and summary.json), and
writes a copy of the world whose tour goes on past its last waypoint to viewpoints that see
what the map does not hold, visited in the order of a short open tour by path length, on the
map image's clearance (bench/README.md, "Exploration", has what it wrote for Willow Garage).

The world must be an image world (no obstacles: besides its image; image_unknown: occupied is
honoured). The space to map is what a disc of the robot's diameter reaches from the robot's
start (at the image's pixels, as `agm explore` measures coverage). A viewpoint is a pixel, on a
grid of 8 pixels, joined to the tour's last waypoint by pixels whose centres are clear of every
occupied pixel's square by --clearance (so a path is clear to within half a pixel); what it
sees is what rays from it reach within --view metres before an occupied pixel. Viewpoints are taken greedily, the one that sees
the most of what is still unseen first, while one sees at least --min-gain square metres more.
Paths between them are the shortest on the pixels clear by --clearance (each step's length
weighted by 1 + 0.3 m / clearance, so they keep to the middle of a passage), shortened by line
of sight at the same clearance; the order is the nearest neighbour's, improved by 2-opt and
Or-opt moves on the path lengths (pure Python, for tens of viewpoints: a --min-gain that picks
hundreds takes hours, and a path search a viewpoint holds a float per pixel).

Needs NumPy, SciPy, Pillow and PyYAML (Debian: python3-numpy python3-scipy python3-pil
python3-yaml, for /usr/bin/python3). Bad input ends it with a message that names the file or
option and what was expected; it writes only the named file (through a temporary beside it),
never one of its inputs.

The written world names its image relative to where it is, and says in a comment how it was made:

  ./build/tools/agm map worlds/willow_garage.yaml -o out/willow_tour
  /usr/bin/python3 tools/python/extend_tour.py worlds/willow_garage.yaml out/willow_tour docs/explore/tours/willow_garage_99.yaml"""

import argparse
import json
import math
import os
import sys
import textwrap

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_files import Refused, check_input, check_output, read_text, write_atomically  # noqa: E402

try:
    import numpy as np
    import yaml
    from PIL import Image
    from scipy import ndimage
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra
except ImportError as missing:
    sys.exit(f"extend_tour: {missing}; expected NumPy, SciPy, Pillow and PyYAML "
             "(Debian: apt-get install python3-numpy python3-scipy python3-pil python3-yaml)")


def read_yaml(path, what):
    text = read_text(path, what)
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise Refused(f"{path}: not YAML ({str(error).splitlines()[0]}); expected the {what}")
    if not isinstance(value, dict):
        raise Refused(f"{path}: expected the {what} as a YAML mapping")
    return value


def number(value, where, minimum=None):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise Refused(f"{where}: expected a finite number, got {value!r}")
    if minimum is not None and value < minimum:
        raise Refused(f"{where}: expected at least {minimum:g}, got {value!r}")
    return float(value)


def point(value, where):
    if not isinstance(value, list) or len(value) < 2:
        raise Refused(f"{where}: expected [x, y, ...], got {value!r}")
    return number(value[0], where + "[0]"), number(value[1], where + "[1]")


class Grid:
    """The world's map image: occupied pixels, each pixel's clearance, world <-> pixel."""

    def __init__(self, image_yaml, unknown_is_occupied=False):
        meta = read_yaml(image_yaml, "map image's YAML")
        for key in ("image", "resolution", "origin"):
            if key not in meta:
                raise Refused(f"{image_yaml}: no '{key}'; expected a ROS map YAML (image, resolution, origin)")
        path = os.path.join(os.path.dirname(image_yaml), str(meta["image"]))
        check_input(path, "map image")
        try:
            pixels = np.array(Image.open(path).convert("L"), dtype=np.float64)
        except (OSError, ValueError, Image.DecompressionBombError) as error:
            raise Refused(f"{path}: cannot read the map image ({error}); expected a PGM or PNG")
        p = pixels / 255.0 if meta.get("negate", 0) else (255.0 - pixels) / 255.0
        occupied_thresh = number(meta.get("occupied_thresh", 0.65), f"{image_yaml}: occupied_thresh")
        free_thresh = number(meta.get("free_thresh", 0.196), f"{image_yaml}: free_thresh")
        self.occupied = p > occupied_thresh
        if unknown_is_occupied:  # map_server's rule: free below free_thresh, unknown in between.
            self.occupied |= p >= free_thresh
        self.resolution = number(meta["resolution"], f"{image_yaml}: resolution", minimum=1e-6)
        self.origin = point(meta["origin"], f"{image_yaml}: origin")
        self.height, self.width = self.occupied.shape
        self.files = [image_yaml, path]
        # Metres from a pixel's centre to the nearest occupied pixel's square (the image's edge
        # counts as occupied: the robot must stay inside the map).
        padded = np.pad(self.occupied, 1, constant_values=True)
        self.clearance = (ndimage.distance_transform_edt(~padded) * self.resolution - self.resolution / 2)[1:-1, 1:-1]

    def inside(self, row, col):
        return 0 <= row < self.height and 0 <= col < self.width

    def pixel(self, x, y):
        col = int(math.floor((x - self.origin[0]) / self.resolution))
        row = self.height - 1 - int(math.floor((y - self.origin[1]) / self.resolution))
        return row, col

    def point(self, row, col):
        return (self.origin[0] + (col + 0.5) * self.resolution,
                self.origin[1] + (self.height - 1 - row + 0.5) * self.resolution)

    def clear_at(self, x, y):
        row, col = self.pixel(x, y)
        return self.clearance[row, col] if self.inside(row, col) else -1.0


def seen_by_tour(grid, tour_dir):
    """The pixels the tour's map calls free (map.png's white), on the image's pixels."""
    summary_path, picture_path = os.path.join(tour_dir, "summary.json"), os.path.join(tour_dir, "map.png")
    try:
        check_input(picture_path, "tour's map picture")
        summary = json.loads(read_text(summary_path, "tour's summary"))
        scale = number(summary["pictures"]["map_png_pixels_per_metre"], f"{summary_path}: pictures.map_png_pixels_per_metre", 1e-6)
        extent = {k: number(summary["extent"][k], f"{summary_path}: extent.{k}") for k in ("origin_x", "origin_y")}
        picture = np.array(Image.open(picture_path).convert("L"))
    except (OSError, ValueError, Refused, Image.DecompressionBombError) as error:
        raise Refused(f"{tour_dir}: cannot read the tour's map ({error}); expected the folder `agm map WORLD -o DIR` wrote")
    except (KeyError, TypeError) as error:
        raise Refused(f"{summary_path}: no {error}; expected the summary.json `agm map` writes")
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


def coordinate(value):
    """A waypoint's coordinate as the world files write them: two decimals when that is exact."""
    return f"{value:.2f}" if float(f"{value:.2f}") == value else repr(value)


def write_world(world_path, out_path, image, waypoints, note):
    """The world file with its trajectory's waypoints replaced (a block list under the
    'waypoints:' key, in place of the key's list whatever its layout), its image named relative
    to out_path's folder and 'note' as a comment first; every other line as it was. The file is
    read back before it replaces out_path."""
    lines = read_text(world_path, "world file").split("\n")
    image_path = os.path.relpath(os.path.join(os.path.dirname(world_path), image),
                                 os.path.dirname(os.path.abspath(out_path)))
    out = [f"# {line}".rstrip() for line in note]
    i, replaced = 0, False
    while i < len(lines):
        line = lines[i]
        stripped = line.lstrip()
        indent = len(line) - len(stripped)
        if line.startswith("image:"):
            out.append(f"image: {json.dumps(image_path)}")
        elif stripped.startswith("waypoints:") and not replaced:
            out.append(" " * indent + "waypoints:")
            out.extend(" " * (indent + 2) + f"- [{coordinate(x)}, {coordinate(y)}]" for x, y in waypoints)
            replaced = True
            # The old list: on the key's line (flow style), or the lines after it that are blank,
            # indented deeper, or list items at the key's own indent.
            flow = stripped[len("waypoints:"):].strip()
            i += 1
            while not flow and i < len(lines):
                item = lines[i].lstrip()
                depth = len(lines[i]) - len(item)
                if item and depth < indent or depth == indent and not item.startswith("- "):
                    break
                i += 1
            continue
        else:
            out.append(line)
        i += 1
    text = "\n".join(out)
    written = yaml.safe_load(text)
    got = written.get("trajectory", {}).get("waypoints") if isinstance(written, dict) else None
    if got != [[float(coordinate(x)), float(coordinate(y))] for x, y in waypoints]:
        raise Refused(f"{world_path}: could not rewrite its trajectory's waypoints; expected them under a "
                      "'waypoints:' key of 'trajectory:', one list item a line or a flow list on the key's line")
    write_atomically(out_path, lambda f: f.write(text), inputs=[world_path])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("world", help="the world file (an image world with a trajectory)")
    parser.add_argument("tour_map", help="the folder `agm map WORLD -o DIR` wrote (map.png, summary.json)")
    parser.add_argument("out", help="the world file to write")
    parser.add_argument("--clearance", type=float, default=0.3, help="metres from any occupied pixel (0.3)")
    parser.add_argument("--view", type=float, default=8.0, help="what a viewpoint sees, metres (8: the lidar's range)")
    parser.add_argument("--min-gain", type=float, default=12.0, help="square metres a viewpoint must add, > 0 (12)")
    args = parser.parse_args()
    try:
        extend(args)
    except Refused as refused:
        sys.exit(f"extend_tour: {refused}")


def extend(args):
    for name, value, low in (("--clearance", args.clearance, 0.0), ("--view", args.view, 0.0), ("--min-gain", args.min_gain, 0.0)):
        if not (math.isfinite(value) and value > low):
            raise Refused(f"{name}: expected a finite number above {low:g}, got {value:g}")
    world = read_yaml(args.world, "world file")
    if "image" not in world or not isinstance(world.get("trajectory"), dict) or not world["trajectory"].get("waypoints"):
        raise Refused(f"{args.world}: expected an image world (image:) with a trajectory's waypoints")
    if world.get("obstacles"):
        raise Refused(f"{args.world}: has obstacles besides its image, which this tool does not read; "
                      "expected an image world")
    robot = world.get("robot")
    if not isinstance(robot, dict) or "start" not in robot:
        raise Refused(f"{args.world}: no robot.start; expected the robot's start [x, y, heading]")
    start = point(robot["start"], f"{args.world}: robot.start")
    radius = number(robot.get("diameter", 0.42), f"{args.world}: robot.diameter", 1e-6) / 2.0
    if not isinstance(world["trajectory"]["waypoints"], list):
        raise Refused(f"{args.world}: trajectory.waypoints: expected a list of [x, y]")
    waypoints = [point(p, f"{args.world}: trajectory.waypoints[{i}]") for i, p in enumerate(world["trajectory"]["waypoints"])]
    grid = Grid(os.path.join(os.path.dirname(args.world), str(world["image"])),
                unknown_is_occupied=world.get("image_unknown") == "occupied")
    inputs = [args.world, *grid.files, os.path.join(args.tour_map, "map.png"), os.path.join(args.tour_map, "summary.json")]
    check_output(args.out, inputs)

    start_pixel = grid.pixel(*start)
    if not grid.inside(*start_pixel) or grid.clearance[start_pixel] < radius:
        raise Refused(f"{args.world}: robot.start ({start[0]:g}, {start[1]:g}) is not clear for the robot's "
                      f"{radius:g} m radius on the map image")
    labels, _ = ndimage.label(grid.clearance >= radius, structure=np.ones((3, 3)))
    reachable = labels == labels[start_pixel]
    unseen = reachable & ~seen_by_tour(grid, args.tour_map)
    print(f"reachable {reachable.sum()} pixels, the tour's map misses {unseen.sum()} "
          f"({100.0 * unseen.sum() / reachable.sum():.2f} %)")

    # Viewpoints: pixels joined to the tour's last waypoint by pixels clear by --clearance.
    end_pixel = grid.pixel(*waypoints[-1])
    if not grid.inside(*end_pixel) or grid.clearance[end_pixel] < args.clearance:
        raise Refused(f"{args.world}: the tour's last waypoint ({waypoints[-1][0]:g}, {waypoints[-1][1]:g}) is not "
                      f"{args.clearance:g} m clear of the map's occupied pixels; expected --clearance at most "
                      f"{max(0.0, grid.clearance[end_pixel]) if grid.inside(*end_pixel) else 0.0:.2f}")
    clear_labels, _ = ndimage.label(grid.clearance >= args.clearance, structure=np.ones((3, 3)))
    joined = clear_labels == clear_labels[end_pixel]
    graph, node, node_rows, node_cols = clear_graph(grid, args.clearance)
    candidates = np.argwhere(joined)
    candidates = candidates[(candidates[:, 0] % 8 == 0) & (candidates[:, 1] % 8 == 0)]
    sees = [visible(grid, r, c, args.view, unseen) for r, c in candidates]
    covered = np.zeros(grid.height * grid.width, bool)
    views = []
    min_pixels = args.min_gain / grid.resolution ** 2
    while len(sees):
        gains = [np.count_nonzero(~covered[s]) for s in sees]
        best = int(np.argmax(gains))
        if gains[best] < min_pixels:
            break
        covered[sees[best]] = True
        views.append(tuple(candidates[best]))
    print(f"{len(views)} viewpoints see {100.0 * covered.sum() / max(1, unseen.sum()):.1f} % of what it misses")
    if not views:
        raise Refused(f"{args.tour_map}: no viewpoint {args.clearance:g} m clear and joined to the last waypoint sees "
                      f"{args.min_gain:g} m^2 the tour's map missed; nothing to add")

    nodes = [node[end_pixel]] + [node[r, c] for r, c in views]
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
                         "The world file as it was, whose own comment is about those first waypoints, follows.", 95) + [""]
    write_world(args.world, args.out, str(world["image"]), extended, note)
    metres = sum(math.dist(extended[i], extended[i + 1]) for i in range(len(extended) - 1))
    print(f"wrote {args.out}: {len(extended)} waypoints ({len(extension)} added), "
          f"{metres:.1f} m from the first")


if __name__ == "__main__":
    main()
