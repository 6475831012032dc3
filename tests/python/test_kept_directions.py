"""tools/python/kept_directions.py: the stretches where the tracker kept the odometry, against a
hand-made poses.csv, and against a matched run's own file."""

import importlib.util
import os
import subprocess
import sys

import pytest

import agm
from conftest import SOURCE_DIR

TOOL = SOURCE_DIR / "tools" / "python" / "kept_directions.py"
SPEC = importlib.util.spec_from_file_location("kept_directions", TOOL)
kept_directions = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(kept_directions)

HEADER = "index,time,x,y,theta,match_found,match_score,match_information,match_kept_directions\n"


def write_line(path, kept_rows, rows=21, step=0.1):
    """A straight run of 'rows' scans 'step' metres apart; the first matched nothing, the rows in
    'kept_rows' kept one direction."""
    lines = [HEADER]
    for i in range(rows):
        found = 0 if i == 0 else 1
        kept = 3 if i == 0 else (1 if i in kept_rows else 0)
        lines.append(f"{i},{i / 10},{i * step},0,0,{found},0.5,0.01,{kept}\n")
    path.write_text("".join(lines))


def test_a_stretch_is_a_brownian_bridge_between_the_scans_around_it(tmp_path):
    poses = tmp_path / "poses.csv"
    write_line(poses, kept_rows={5, 6, 7, 8, 9})
    figures = kept_directions.kept_stretches(kept_directions.read_rows(poses), sigma=0.1)
    assert figures["scans"] == 21
    assert figures["kept_scans"] == 5
    assert figures["not_found"] == 1
    assert figures["path_m"] == pytest.approx(2.0)
    assert figures["kept_path_m"] == pytest.approx(0.5)
    # Rows 4 and 10 anchor it: L = 0.6 m, the kept rows at s = 0.1 ... 0.5 m, so the sum of
    # s (L - s) / L is (0.05 + 0.08 + 0.09 + 0.08 + 0.05) / 0.6 = 0.35 / 0.6, times 0.1^2, over
    # 21 scans: 1/3600, an RMS of 1/60 m.
    assert figures["stretches"] == [pytest.approx(0.6)]
    assert figures["ideal_rms_m"] == pytest.approx(1.0 / 60.0)
    # Twice the noise, twice the error; two stretches of the same shape, sqrt(2) times.
    assert kept_directions.kept_stretches(kept_directions.read_rows(poses), sigma=0.2)["ideal_rms_m"] == \
        pytest.approx(2.0 / 60.0)
    write_line(poses, kept_rows={5, 6, 7, 8, 9, 13, 14, 15, 16, 17})
    assert kept_directions.kept_stretches(kept_directions.read_rows(poses), sigma=0.1)["ideal_rms_m"] == \
        pytest.approx(2 ** 0.5 / 60.0)


def test_a_matched_run_and_files_without_the_columns(tmp_path):
    out = tmp_path / "matched"
    agm.map_world(SOURCE_DIR / "worlds" / "small_room.yaml", pose="matched", odometry="paper", out_dir=out)
    run = subprocess.run([sys.executable, str(TOOL), str(out / "poses.csv")], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    rows = (out / "poses.csv").read_text().splitlines()[1:]
    kept = sum(1 for r in rows if r.split(",")[-4] == "1" and int(r.split(",")[-1]) > 0)
    assert f"{len(rows)} scans, {kept} (" in run.stdout
    assert "1 matched nothing" in run.stdout
    truth = tmp_path / "truth"
    agm.map_world(SOURCE_DIR / "worlds" / "small_room.yaml", out_dir=truth)
    bad = subprocess.run([sys.executable, str(TOOL), str(truth / "poses.csv")], capture_output=True, text=True)
    assert bad.returncode == 1
    assert bad.stderr == (f"kept_directions: error: {truth / 'poses.csv'}: no column match_found, "
                          "match_kept_directions; expected the poses.csv of a run with --pose matched or graph\n")


def test_refuses_special_files_and_values_that_are_not_finite_numbers(tmp_path):
    # A FIFO hung the tool and /dev/zero filled its memory; a NaN coordinate was printed as a
    # path of inf m.
    fifo = tmp_path / "fifo.csv"
    os.mkfifo(fifo)
    for path, said in ((fifo, "the poses.csv is a FIFO"), ("/dev/zero", "the poses.csv is a character device")):
        run = subprocess.run([sys.executable, str(TOOL), str(path)], capture_output=True, text=True, timeout=60)
        assert run.returncode == 1 and "Traceback" not in run.stderr
        assert f"kept_directions: error: {path}: {said}; expected a regular file" in run.stderr, run.stderr
    poses = tmp_path / "poses.csv"
    poses.write_text(HEADER + "0,0,0,0,0,1,0.5,0.01,0\n1,0.1,nan,0,0,1,0.5,0.01,0\n")
    with pytest.raises(ValueError, match=r"poses\.csv:3: expected finite numbers in x, y"):
        kept_directions.read_rows(poses)
    poses.write_bytes(HEADER.encode() + b"0,0,\xff,0,0,1,0.5,0.01,0\n")
    with pytest.raises(kept_directions.Refused, match=r"poses\.csv: the poses\.csv is not UTF-8 text"):
        kept_directions.read_rows(poses)
    poses.write_text(HEADER + "0,0," + "1" * 200_000 + ",0,0,1,0.5,0.01,0\n")
    with pytest.raises(ValueError, match=r"poses\.csv:2: not CSV"):
        kept_directions.read_rows(poses)
