#!/usr/bin/env bash
# Puts the Table 1 of one `agm map worlds/office50.yaml --compare -o OUT` run into README.md,
# between <!-- table1:begin --> and <!-- table1:end -->, and records that run's figures in
# docs/office50_summary.json, against which the readme_table1 test checks the block.
# Usage: bash scripts/readme_table1.sh [OUT] (default: out). scripts/demo.sh calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
table="$out/table1.txt"
summary="$out/summary.json"
for file in "$table" "$summary"; do
  [[ -f "$file" ]] || { echo "readme_table1.sh: no $file; run agm map worlds/office50.yaml --compare -o $out" >&2; exit 1; }
done
grep -q '"source": "worlds/office50.yaml"' "$summary" ||
  { echo "readme_table1.sh: $summary is not a run of worlds/office50.yaml" >&2; exit 1; }
grep -q '^<!-- table1:begin -->$' README.md && grep -q '^<!-- table1:end -->$' README.md ||
  { echo "readme_table1.sh: README.md lacks the table1:begin / table1:end markers" >&2; exit 1; }
awk -v table="$table" '
  /^<!-- table1:begin -->$/ {
    print; print "```"
    while ((getline line < table) > 0) print line
    print "```"; skip = 1; next
  }
  /^<!-- table1:end -->$/ { skip = 0 }
  !skip { print }' README.md > README.md.tmp
mv README.md.tmp README.md
mkdir -p docs
cp "$summary" docs/office50_summary.json
echo "README.md: Table 1 from $table; docs/office50_summary.json from $summary"
