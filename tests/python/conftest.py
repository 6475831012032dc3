"""Shared fixtures of the agm Python tests.

The module comes from PYTHONPATH (the build tree's src/python when ctest runs these), the
datasets from AGM_SHARED_DIR (as the C++ tests find them: ../shared beside the repository) and
the C++ reference program from AGM_PY_REFERENCE (tests/python/reference.cpp)."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import agm

SOURCE_DIR = pathlib.Path(os.environ.get("AGM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED_DIR = pathlib.Path(os.environ.get("AGM_SHARED_DIR", SOURCE_DIR.parent / "shared"))
INTEL_LOG = SHARED_DIR / "datasets" / "intel_research_lab" / "intel.gfs.log"


def shared(relative):
    """A file of the shared datasets; the test is skipped when the datasets are not there."""
    path = SHARED_DIR / "datasets" / relative
    if not path.exists():
        pytest.skip(f"{path} is missing (AGM_SHARED_DIR={SHARED_DIR})")
    return path


@pytest.fixture(scope="session")
def reference():
    """Runs the C++ reference program with the given arguments and returns its stdout."""
    program = os.environ.get("AGM_PY_REFERENCE")
    if not program:
        pytest.skip("AGM_PY_REFERENCE is not set (run these tests through ctest)")

    def run(*args):
        result = subprocess.run([program, *map(str, args)], capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
        return result.stdout

    return run


@pytest.fixture(scope="session")
def intel_log():
    return agm.read_carmen_log(shared("intel_research_lab/intel.gfs.log"))


def ring_scan(beams=360, reading=4.0):
    """A scan of 'beams' beams all round, every one seeing something at 'reading' metres."""
    return dict(ranges=np.full(beams, reading, np.float32), angle_min=-np.pi,
                angle_increment=2 * np.pi / beams, range_min=0.1, range_max=8.0)


def log_extent(log, margin=1.0):
    """The box of a log's poses and returns, as the benchmarks map a log: (origin, size)."""
    xs, ys = [], []
    for record in log["records"]:
        x, y, theta = record.true_pose
        scan = record.scan
        ranges = scan.ranges
        keep = (ranges < scan.range_max) & (ranges >= scan.range_min)
        bearings = theta + scan.angle_min + scan.angle_increment * np.arange(len(ranges))
        xs.append(x + ranges[keep] * np.cos(bearings[keep]))
        ys.append(y + ranges[keep] * np.sin(bearings[keep]))
        xs.append(np.array([x]))
        ys.append(np.array([y]))
    xs, ys = np.concatenate(xs), np.concatenate(ys)
    origin = (float(np.floor(xs.min() - margin)), float(np.floor(ys.min() - margin)))
    size = (float(np.ceil(xs.max() + margin) - origin[0]), float(np.ceil(ys.max() + margin) - origin[1]))
    return origin, size


def rss_bytes():
    """The process's resident set size, from /proc/self/statm."""
    with open("/proc/self/statm") as f:
        resident_pages = int(f.read().split()[1])
    return resident_pages * os.sysconf("SC_PAGE_SIZE")
