#!/usr/bin/env bash
# The README's first command: installs what is missing, builds the agm mapper, and maps the
# default world (worlds/office50.yaml, the paper's 50 m x 50 m office) with the uniform grid
# and both trees side by side, printing the paper's Table 1 beside ours.
# Outputs: out/map.agm, out/map.png, out/map_cells.png, out/side_by_side.png, out/summary.json,
# out/table1.txt. For the default world and folder it then writes that Table 1 into README.md
# and its figures into docs/office50_summary.json (scripts/readme_table1.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
agm_install_deps

build="${AGM_BUILD_DIR:-build}"
world="${1:-worlds/office50.yaml}"
out="${2:-out}"

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "${AGM_JOBS:-2}" --target agm_cli
"$build/tools/agm" map "$world" --compare -o "$out"
"$build/tools/agm" render "$out/map.agm" --cells --scale 20 -o "$out/map_cells_20px.png"
if [[ "$world" == "worlds/office50.yaml" ]]; then bash scripts/readme_table1.sh "$out"; fi
echo "Pictures and figures are in $out/ (map.png, map_cells.png, map_cells_20px.png, side_by_side.png, summary.json, table1.txt)."
