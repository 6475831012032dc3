"""tools/python/agreement_floor.py: its agreement against hand-made classes, and a run on
small_room whose offsets and draws it names."""

import importlib.util
import subprocess
import sys

from conftest import SOURCE_DIR

TOOL = SOURCE_DIR / "tools" / "python" / "agreement_floor.py"
SPEC = importlib.util.spec_from_file_location("agreement_floor", TOOL)
agreement_floor = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(agreement_floor)


class Classes:
    """occupancy_at over a 2 x 2 box of 1 m cells from the origin, row by row from y = 0."""

    def __init__(self, classes):
        self.classes = classes

    def occupancy_at(self, x, y):
        return self.classes[int(y) * 2 + int(x)]


def test_agreement_is_the_share_of_the_references_known_cells_classed_the_same():
    reference = Classes([0, 1, 2, 1])  # Three known cells.
    assert agreement_floor.agreement(reference, Classes([2, 1, 1, 1]), (0, 0), (2, 2), 1.0) == 2 / 3
    assert agreement_floor.agreement(reference, reference, (0, 0), (2, 2), 1.0) == 1.0
    assert agreement_floor.agreement(Classes([0] * 4), reference, (0, 0), (2, 2), 1.0) == 1.0


def test_a_run_on_small_room_prints_each_offset_noise_and_draw():
    run = subprocess.run([sys.executable, str(TOOL), str(SOURCE_DIR / "worlds" / "small_room.yaml"), "--seeds", "101"],
                         capture_output=True, text=True, check=True)
    lines = run.stdout.splitlines()
    assert lines[0].endswith("431 scans, agreement with its truth-pose map at 0.05 m")
    labels = [label for label, *_ in agreement_floor.OFFSETS + agreement_floor.NOISE] + ["the truth-pose map of --seed 101"]
    assert [line.split(":")[0].strip() for line in lines[1:]] == labels
    shares = [float(line.split(":")[1].strip(" %")) for line in lines[1:]]
    assert all(0.0 < share < 100.0 for share in shares)  # Every pose error costs some cells.


def test_refuses_a_world_too_large_to_compare_and_negative_seeds(tmp_path):
    # 2 km square is 1.6e9 cells at 5 cm: a day of the Python comparison.
    world = tmp_path / "big.yaml"
    room = (SOURCE_DIR / "worlds" / "small_room.yaml").read_text()
    assert "size: [8, 6]" in room
    world.write_text(room.replace("size: [8, 6]", "size: [2000, 2000]"))
    run = subprocess.run([sys.executable, str(TOOL), str(world), "--seeds"], capture_output=True, text=True, timeout=120)
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert "the world is 2000 x 2000 m, 1600000000 cells at 0.05 m; expected at most 4000000" in run.stderr, run.stderr
    seeds = subprocess.run([sys.executable, str(TOOL), str(world), "--seeds", "-1"], capture_output=True, text=True)
    assert seeds.returncode == 2 and "--seeds: expected seeds >= 0, got -1" in seeds.stderr, seeds.stderr
