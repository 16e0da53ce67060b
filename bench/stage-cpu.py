#!/usr/bin/env python3
"""CPU time of each quadsplit stage, from perf samples (all threads).

  python3 bench/stage-cpu.py BINARY INPUT.poly [THREADS] [RUNS]

Runs `perf record --call-graph dwarf` on BINARY (RUNS times, default 3) and
attributes every sample (of any thread) to the stage whose function is on
its stack; worker threads are recognised by their lambdas' enclosing
functions. Prints the median CPU milliseconds per stage: with
`--report`'s wall-clock `time_s` per stage, where a stage runs on one
thread (CPU ~ wall) and where on several (CPU > wall). Needs perf and
permission to record (kernel.perf_event_paranoid <= 1 or root).
"""
import collections
import os
import re
import statistics
import subprocess
import sys
import tempfile

# (substring on the stack, stage), first match from the top of this list wins.
STAGES = [
    ("check_mesh", "check (untimed)"),
    ("quality_overview", "report quality (untimed)"),
    ("irregular_vertex_fraction", "report quality (untimed)"),
    ("write_m", "write"),
    ("write_items", "write"),
    ("write_vtu", "write"),
    ("read_poly", "read"),
    ("read_domain", "read"),
    ("poly::", "read"),
    ("to_quad_mesh", "smooth: to_quad_mesh"),
    ("float_judge", "smooth: float_judge"),
    ("with_flat_insertions", "smooth: flat_insert"),
    ("repair_bad_quads", "smooth: flat_insert"),
    ("insert_at_flat", "smooth: flat_insert"),
    ("topological_cleanup", "smooth: cleanup"),
    ("NodeRings", "smooth: rings"),
    ("boundary_fans", "smooth: optimize"),
    ("optimize_worst_quality", "smooth: optimize"),
    ("filled<", "smooth: optimize"),
    ("smoothing_sweeps", "smooth: laplace"),
    ("filled(", "smooth: laplace"),
    ("quad_qualities", "smooth: quality cache"),
    ("min_scaled_jacobian", "smooth: min SJ"),
    ("improve_quality", "smooth: other"),
    ("fill_mapped_patch", "mesh: mapped patch"),
    ("prepare_domain", "mesh: prepare"),
    ("detail::split", "mesh: split"),
    ("split_all", "mesh: split"),
    ("split_loops", "mesh: split"),
    ("run_task", "mesh: split"),
    ("mesh_scaled", "mesh/smooth: other"),
]
FREQ = 2000


def one_run(binary, poly, threads, tmp):
    data = os.path.join(tmp, "perf.data")
    subprocess.run(["perf", "record", "-q", "-F", str(FREQ), "--call-graph", "dwarf,32768", "-o", data, binary, poly,
                    "-o", os.path.join(tmp, "o.msh"), "--threads", str(threads)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out = subprocess.run(["perf", "script", "-i", data, "-F", "pid,tid,ip,sym"], capture_output=True, text=True,
                         check=True).stdout
    counts = collections.Counter()
    for block in out.split("\n\n"):
        lines = [l.strip() for l in block.strip().split("\n") if l.strip()]
        if len(lines) < 2:
            continue
        pid, tid = lines[0].split()[0].split("/")
        stack = " | ".join(lines[1:])
        stage = "other"
        for key, name in STAGES:
            if key in stack:
                stage = name
                break
        counts[(stage, "all")] += 1
        if pid == tid:
            counts[(stage, "main")] += 1
    return {k: 1000.0 * v / FREQ for k, v in counts.items()}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    binary, poly = sys.argv[1], sys.argv[2]
    threads = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    runs = int(sys.argv[4]) if len(sys.argv) > 4 else 3
    with tempfile.TemporaryDirectory() as tmp:
        results = [one_run(binary, poly, threads, tmp) for _ in range(runs)]
    def med(stage, who):
        return statistics.median(r.get((stage, who), 0.0) for r in results)

    stages = sorted({k[0] for r in results for k in r}, key=lambda k: -med(k, "all"))
    print(f"# {os.path.basename(binary)} {os.path.basename(poly)} --threads {threads}: CPU ms per stage, "
          f"all threads and the main thread alone (median of {runs} perf runs at {FREQ} Hz)")
    timed = [0.0, 0.0]
    for k in stages:
        a, m = med(k, "all"), med(k, "main")
        if k.startswith(("mesh", "smooth")):
            timed[0] += a
            timed[1] += m
        print(f"{k:28s} {a:8.1f} {m:8.1f}")
    print(f"{'mesh + smooth (timed) total':28s} {timed[0]:8.1f} {timed[1]:8.1f}")


if __name__ == "__main__":
    main()
