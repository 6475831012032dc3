#!/usr/bin/env python3
"""Markdown tables from an agm_bench JSON file (--benchmark_out=FILE --benchmark_out_format=json).

Every time is a ratio to the honest flat grid (textbook_grid.hpp) measured in the same run, from
CPU time. Usage:
  python3 bench/bench_table.py RESULTS.json                 # print the tables
  python3 bench/bench_table.py RESULTS.json --write DOC.md  # put them between DOC's markers
  python3 bench/bench_table.py RESULTS.json --check DOC.md  # exit 1 when DOC's block differs
The markers are <!-- bench-tables:begin --> and <!-- bench-tables:end -->.
"""
import json
import sys


def load(path):
    with open(path) as f:
        runs = json.load(f)["benchmarks"]
    by = {}
    for run in runs:
        if run.get("run_type", "iteration") != "iteration" or run.get("error_occurred"):
            continue  # An errored run (SkipWithError) has no figures: its cell reads "-".
        kind, case = run["name"].split("/", 1)
        by[(kind, case)] = run
    return by


def kb(n):
    return f"{n / 1000:.1f} kB" if n < 1e6 else f"{n / 1e6:.2f} MB"


def cases_of(by, kind):
    """The datasets (name_cell) that 'kind' ran on, in the run's order."""
    cases = []
    for k, case in by:
        if k == kind and case not in cases:
            cases.append(case)
    return cases


def insert_table(by):
    cases = cases_of(by, "insertTextbook")
    rows = ["| data, cell | textbook flat grid (CPU) | agm UniformGrid | AdaptiveGrid<9> | AdaptiveGrid<4> "
            "| flat memory (4 B a cell) | N=9 as built / compacted | flat / N=9 as built | agreement N=9, N=4 |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for case in cases:
        base = by[("insertTextbook", case)]
        t = base["cpu_time"]
        unit = base["time_unit"]

        def ratio(kind):
            run = by.get((kind, case))
            return f"{run['cpu_time'] / t:.2f}x" if run else "-"

        n9 = by.get(("insertTree9", case))
        n4 = by.get(("insertTree4", case))
        flat_bytes = base["memory_bytes"]
        mem = f"{kb(n9['memory_bytes'])} / {kb(n9['memory_compacted_bytes'])}" if n9 else "-"
        mem_ratio = f"{flat_bytes / n9['memory_bytes']:.1f}x" if n9 else "-"
        agree = f"{n9['agreement']:.4f}, {n4['agreement']:.4f}" if n9 and n4 else "-"
        rows.append(f"| {case} | {t:.1f} {unit} (1.00x) | {ratio('insertUniform')} | {ratio('insertTree9')} "
                    f"| {ratio('insertTree4')} | {kb(flat_bytes)} | {mem} | {mem_ratio} | {agree} |")
    return "\n".join(rows)


def query_table(by):
    """Queries a second on the textbook flat grid, the baseline, and every other map's time per
    query as a ratio to it (above 1 is slower)."""
    # The rows from agm's own runs, which never error: a textbook run that failed its agreement
    # check (and so is left out of 'by') reads "-" in its row instead of taking the row away.
    cases = cases_of(by, "pointUniform")
    rows = ["| data, cell | random points: flat | UniformGrid | N=9 | N=4 | scan points: flat | UniformGrid "
            "| N=9 accessor | N=4 accessor | castRay: flat | UniformGrid | N=9 | N=4 |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]

    def rate(kind, case, counter):
        run = by.get((kind, case))
        return run[counter] if run else None

    for case in cases:
        cells = [case]
        for flat, others, counter in (
                ("pointTextbook", ("pointUniform", "pointTree9", "pointTree4"), "lookups_per_s"),
                ("scanTextbook", ("scanUniform", "scanTree9Accessor", "scanTree4Accessor"), "lookups_per_s"),
                ("castTextbook", ("castUniform", "castTree9", "castTree4"), "rays_per_s")):
            f = rate(flat, case, counter)
            cells.append(f"{f / 1e6:.1f} M/s" if f else "-")
            for other in others:
                r = rate(other, case, counter)
                cells.append(f"{f / r:.2f}x time" if f and r else "-")
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows)


def file_table(by):
    """Each map's file bytes: the flat grid's raw floats and its PGM picture, the trees' lossless
    .agm and max-likelihood .agm, OctoMap's .bt where it ran; the ratio is the raw flat file's."""
    cases = cases_of(by, "insertTextbook")
    rows = ["| data, cell | flat: raw floats / PGM | N=9: lossless / max-likelihood | N=4: lossless / max-likelihood "
            "| OctoMap .bt | raw flat / N=9 lossless, ML |",
            "| --- | --- | --- | --- | --- | --- |"]
    for case in cases:
        uniform = by.get(("insertUniform", case))
        n9, n4, octo = by.get(("insertTree9", case)), by.get(("insertTree4", case)), by.get(("insertOctomap", case))

        def pair(run, a, b):
            return f"{kb(run[a])} / {kb(run[b])}" if run else "-"

        ratio = (f"{uniform['file_raw_bytes'] / n9['file_lossless_bytes']:.1f}x, "
                 f"{uniform['file_raw_bytes'] / n9['file_ml_bytes']:.0f}x" if uniform and n9 else "-")
        rows.append(f"| {case} | {pair(uniform, 'file_raw_bytes', 'file_pgm_bytes')} "
                    f"| {pair(n9, 'file_lossless_bytes', 'file_ml_bytes')} | {pair(n4, 'file_lossless_bytes', 'file_ml_bytes')} "
                    f"| {kb(octo['file_bt_bytes']) if octo else '-'} | {ratio} |")
    return "\n".join(rows)


BEGIN = "<!-- bench-tables:begin -->\n"
END = "<!-- bench-tables:end -->"


def main():
    by = load(sys.argv[1])
    tables = insert_table(by) + "\n\n" + file_table(by) + "\n\n" + query_table(by) + "\n"
    if len(sys.argv) == 2:
        print(tables, end="")
        return 0
    mode, doc = sys.argv[2], sys.argv[3]
    with open(doc) as f:
        text = f.read()
    start, end = text.find(BEGIN), text.find(END)
    if start < 0 or end < start:
        print(f"{doc}: no {BEGIN.strip()} ... {END} block", file=sys.stderr)
        return 1
    current = text[start + len(BEGIN):end]
    if mode == "--check":
        if current != tables:
            print(f"{doc}: the benchmark tables differ from {sys.argv[1]}; run "
                  f"python3 bench/bench_table.py {sys.argv[1]} --write {doc}", file=sys.stderr)
            return 1
        return 0
    with open(doc, "w") as f:
        f.write(text[:start + len(BEGIN)] + tables + text[end:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
