"""The README's Python example runs as written, and so does the example script it shows."""

import os
import re
import subprocess
import sys

import numpy as np

from conftest import SOURCE_DIR, INTEL_LOG, shared


def test_the_readme_python_example_runs_as_written():
    readme = (SOURCE_DIR / "README.md").read_text()
    match = re.search(r"<!-- readme-python-example -->\n```python\n(.*?)```", readme, re.S)
    assert match, "README.md: no ```python block after <!-- readme-python-example -->"
    namespace = {}
    exec(compile(match.group(1), "README.md", "exec"), namespace)
    g, np_ = namespace["g"], namespace["np"]
    assert g.occupancy(np_.array([[14.0, 10.0], [12.0, 10.0]])).tolist() == [2, 0]
    assert g.to_numpy().dtype == np.int8


def test_map_intel_draws_the_log(tmp_path):
    shared("intel_research_lab/intel.gfs.log")
    output = tmp_path / "intel.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("DISPLAY", None)
    result = subprocess.run([sys.executable, str(SOURCE_DIR / "tools" / "python" / "map_intel.py"), str(INTEL_LOG),
                             "-o", str(output), "--no-show"], capture_output=True, text=True, env=env)
    assert result.returncode == 0, result.stderr
    assert "910 scans" in result.stdout
    assert output.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and output.stat().st_size > 10_000


def test_map_intel_refuses_a_folder_or_a_device_as_its_picture_and_a_cell_below_5_mm(tmp_path):
    tool = str(SOURCE_DIR / "tools" / "python" / "map_intel.py")
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("DISPLAY", None)
    for output, said in ((tmp_path, "is a folder; expected the name of a file to write"),
                         ("/dev/null", "is a character device; expected a regular file or a new name")):
        result = subprocess.run([sys.executable, tool, str(INTEL_LOG), "-o", str(output), "--no-show"],
                                capture_output=True, text=True, env=env)
        assert result.returncode == 1 and "Traceback" not in result.stderr
        assert f"map_intel: error: {output}: {said}" in result.stderr, result.stderr
    assert list(tmp_path.iterdir()) == []
    result = subprocess.run([sys.executable, tool, str(INTEL_LOG), "--resolution", "0", "--no-show"],
                            capture_output=True, text=True, env=env)
    assert result.returncode == 2 and "--resolution: expected a finite cell of at least 0.005 m, got 0" in result.stderr
