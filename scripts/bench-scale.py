#!/usr/bin/python3
"""Scale series: quadsplit from 10^3 to 10^6 quads (10^7 with --with-1e7) against Debian's Gmsh.

    /usr/bin/python3 scripts/bench-scale.py [--cli build/quadsplit] [--no-gmsh] [--with-1e7]
                                            [--doc docs/benchmarks.md] [--plot docs/images/benchmarks.png]

For each shape (square, two_holes, airfoil; see scripts/bench_inputs.py) and size it writes a
fixed-boundary .poly into --work, runs

    quadsplit mesh IN.poly -o OUT.msh --format msh41b --threads 1 --report R.json

--repeat times (the fastest run by time_s mesh + smooth is kept), once more with
--threads 2 (output compared byte for byte with the 1-thread one), and Gmsh (scripts/gmsh_quad_mesh.py,
one thread) on the same .poly for sizes up to --gmsh-max, each Gmsh run killed after --gmsh-timeout
seconds (larger sizes of that shape are then skipped). It prints the tables, and with --doc / --plot
rewrites docs/benchmarks.md and its PNG (pass --doc '' --plot '' to write neither).
Exit status 1 if a quadsplit run failed or returned far from the intended number of quads.
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import resource
import shlex
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_inputs  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GMSH_ALGORITHM = {"square": 8, "two_holes": 6, "airfoil": 8}
ALGORITHM_NAME = {8: "Frontal-Delaunay for quads (8)", 6: "Frontal-Delaunay (6)"}


def run_timed(cmd, timeout=None):
    """(returncode or None on timeout, stdout, stderr, wall s, user+sys CPU s) of `cmd`; on timeout the whole
    process group is killed. CPU time is the change of this process's RUSAGE_CHILDREN (children run one at a
    time)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return None, "", "timeout", time.perf_counter() - start, None
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.returncode, out, err, wall, cpu


def run_quadsplit(cli, poly, out, report, threads, timeout=None):
    rc, _, err, wall, cpu = run_timed([cli, "mesh", poly, "-o", out, "--format", "msh41b", "--threads",
                                       str(threads), "--report", report], timeout)
    if rc is None:
        return {"error": f"no result within {timeout:.0f} s"}
    if rc != 0:
        return {"error": f"exit {rc}: {err.strip()}"}
    with open(report) as f:
        r = json.load(f)
    t = r["time_s"]
    return {"quads": r["quads"], "nodes": r["nodes"], "boundary_edges": r["boundary_edges"], "time_s": t,
            "mesh_smooth_s": t["mesh"] + t["smooth"], "wall_s": wall, "cpu_s": cpu,
            "peak_memory_bytes": r["peak_memory_bytes"],
            "min_sj": r["quality"]["min_scaled_jacobian"], "mean_sj": r["quality"]["mean_scaled_jacobian"]}


def run_gmsh(poly, algorithm, timeout):
    rc, out, err, wall, cpu = run_timed(
        ["/usr/bin/python3", os.path.join(ROOT, "scripts", "gmsh_quad_mesh.py"), poly, "--algorithm", str(algorithm)],
        timeout)
    if rc is None:
        return {"timeout": timeout}
    if rc != 0:
        return {"error": f"exit {rc}" + (" (crashed)" if rc < 0 or rc > 128 else "") + f": {err.strip()[-200:]}"}
    g = json.loads(out.strip().splitlines()[-1])
    g.update({"process_wall_s": wall, "process_cpu_s": cpu})
    return g


def slope(points):
    """Log-log slope between the first and the last (quads, seconds) point."""
    (q0, t0), (q1, t1) = points[0], points[-1]
    if q1 <= q0 or t0 <= 0 or t1 <= 0:
        return None
    return math.log(t1 / t0) / math.log(q1 / q0)


def machine(cli):
    def cmd(args):
        try:
            return subprocess.run(args, capture_output=True, text=True, timeout=30).stdout
        except OSError:
            return ""
    lscpu = cmd(["lscpu"])
    model = re.search(r"Model name:\s*(.+)", lscpu)
    cpus = re.search(r"^CPU\(s\):\s*(\d+)", lscpu, re.M)
    mem = re.search(r"MemTotal:\s*(\d+) kB", open("/proc/meminfo").read())
    os_name = re.search(r'PRETTY_NAME="([^"]+)"', open("/etc/os-release").read()) if os.path.exists("/etc/os-release") else None
    compiler = ""
    cache = os.path.join(os.path.dirname(os.path.abspath(cli)), "CMakeCache.txt")
    if os.path.exists(cache):
        m = re.search(r"CMAKE_CXX_COMPILER:[A-Z]+=(.+)", open(cache).read())
        if m:
            compiler = cmd([m.group(1).strip(), "--version"]).splitlines()[0:1]
            compiler = compiler[0] if compiler else ""
    commit = cmd(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"]).strip()
    dirty = cmd(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"]).strip()
    return {"cpu": model.group(1).strip() if model else platform.processor(),
            "cpus": int(cpus.group(1)) if cpus else os.cpu_count(),
            "memory_gib": int(mem.group(1)) / 2 ** 20 if mem else None,
            "os": os_name.group(1) if os_name else platform.platform(), "kernel": platform.release(),
            "compiler": compiler, "commit": commit + (" (with uncommitted changes)" if dirty else ""),
            "load_average": os.getloadavg(),
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}


def fmt(x, digits=3):
    if x is None:
        return "–"
    if x >= 100:
        return f"{x:.0f}"
    if x >= 10:
        return f"{x:.1f}"
    return f"{x:.{digits}f}"


def sci(target):
    e = round(math.log10(target))
    return f"1e{e}" if abs(target - 10 ** e) < 1e-6 * target else f"{target:g}"


def quadsplit_table(results, shape):
    rows = ["| target | quads | read s | mesh s | smooth s | write s | mesh+smooth s | CLI wall s | CLI CPU s | peak MB | bytes/quad | 2 threads mesh+smooth s | speed-up | same bytes |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        if r["shape"] != shape:
            continue
        q = r["quadsplit"]
        if "error" in q:
            rows.append(f"| {sci(r['target'])} | failed: {q['error']} |" + " |" * 12)
            continue
        t = q["time_s"]
        q2 = r.get("quadsplit_2threads") or {}
        two = q2.get("mesh_smooth_s")
        speed = q["mesh_smooth_s"] / two if two else None
        same = "–" if not q2 else ("yes" if r.get("identical") else "NO")
        mem = q["peak_memory_bytes"]
        rows.append(f"| {sci(r['target'])} | {q['quads']} | {fmt(t['read'])} | {fmt(t['mesh'])} | {fmt(t['smooth'])} | "
                    f"{fmt(t['write'])} | {fmt(q['mesh_smooth_s'])} | {fmt(q['wall_s'])} | {fmt(q['cpu_s'])} | "
                    f"{mem / 1e6:.1f} | {mem / q['quads']:.0f} | {fmt(two)} | {fmt(speed, 2)} | {same} |")
    return rows


def gmsh_table(results, shape):
    rows = ["| target | Gmsh quads | triangles left | boundary kept | Gmsh generate s (wall / CPU) | Gmsh peak MB | quadsplit mesh+smooth s | quadsplit CLI CPU s | ratio wall (generate / mesh+smooth) | ratio CPU (generate / whole CLI) |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        if r["shape"] != shape or "gmsh" not in r:
            continue
        g, q = r["gmsh"], r["quadsplit"]
        if "timeout" in g:
            bound = f"> {g['timeout'] / q['mesh_smooth_s']:.0f}" if q.get("mesh_smooth_s") else "–"
            rows.append(f"| {sci(r['target'])} | did not finish in {g['timeout']:.0f} s | | | > {g['timeout']:.0f} | | "
                        f"{fmt(q.get('mesh_smooth_s'))} | {fmt(q.get('cpu_s'))} | {bound} | |")
            continue
        if "error" in g or "error" in q:
            rows.append(f"| {sci(r['target'])} | failed: {g.get('error') or 'quadsplit failed'} |" + " |" * 8)
            continue
        rw = g["generate_s"] / q["mesh_smooth_s"] if q.get("mesh_smooth_s") else None
        rc = g["generate_cpu_s"] / q["cpu_s"] if q.get("cpu_s") else None
        rows.append(f"| {sci(r['target'])} | {g['quads']} | {g['triangles']} | {'yes' if g['boundary_kept'] else 'NO'} | "
                    f"{fmt(g['generate_s'])} / {fmt(g['generate_cpu_s'])} | {g['peak_memory_bytes'] / 1e6:.0f} | "
                    f"{fmt(q['mesh_smooth_s'])} | {fmt(q['cpu_s'])} | {fmt(rw, 1)} | {fmt(rc, 1)} |")
    return rows


def exponents(results, shape, lo=1e4, hi=1e6):
    pts = [(r["quadsplit"]["quads"], r["quadsplit"]["mesh_smooth_s"], r["quadsplit"]["cpu_s"]) for r in results
           if r["shape"] == shape and lo <= r["target"] <= hi and "error" not in r["quadsplit"]]
    if len(pts) < 2 or pts[0][0] == pts[-1][0]:
        return None, None
    return slope([(q, t) for q, t, _ in pts]), slope([(q, c) for q, _, c in pts])


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(9.5, 3.8))
    colors = {"square": "tab:blue", "two_holes": "tab:orange", "airfoil": "tab:green"}
    for shape in bench_inputs.SHAPES:
        ok = [r for r in results if r["shape"] == shape and "error" not in r["quadsplit"]]
        if not ok:
            continue
        c = colors[shape]
        ax.loglog([r["quadsplit"]["quads"] for r in ok], [r["quadsplit"]["mesh_smooth_s"] for r in ok], "o-", color=c,
                  label=f"quadsplit {shape}")
        g = [r for r in ok if "gmsh" in r and "generate_s" in r["gmsh"]]
        if g:
            ax.loglog([r["gmsh"]["quads"] + r["gmsh"]["triangles"] for r in g], [r["gmsh"]["generate_s"] for r in g],
                      "s--", color=c, mfc="none", label=f"Gmsh {shape}")
        bx.loglog([r["quadsplit"]["quads"] for r in ok], [r["quadsplit"]["peak_memory_bytes"] for r in ok], "o-",
                  color=c, label=shape)
    qs = [r["quadsplit"]["quads"] for r in results if "error" not in r["quadsplit"]]
    if qs:
        x0, x1 = min(qs), max(qs)
        ts = [r["quadsplit"]["mesh_smooth_s"] for r in results if "error" not in r["quadsplit"]]
        y0 = min(ts) * 0.5
        ax.loglog([x0, x1], [y0, y0 * x1 / x0], ":", color="grey", label="slope 1 (linear)")
        bx.loglog([x0, x1], [300 * x0, 300 * x1], ":", color="grey", label="300 bytes per quad")
    ax.set_xlabel("elements")
    ax.set_ylabel("seconds (wall, 1 thread)")
    ax.set_title("quadsplit mesh + smooth vs Gmsh generate(2)", fontsize=10)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7)
    bx.set_xlabel("quads")
    bx.set_ylabel("peak memory (bytes)")
    bx.set_title("quadsplit CLI peak memory (whole process)", fontsize=10)
    bx.grid(True, alpha=0.3)
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=80)


def find(results, shape, target):
    for r in results:
        if r["shape"] == shape and r["target"] == target and "error" not in r["quadsplit"]:
            return r
    return None


def targets(results):
    """Rows (target, measured, met) for the issue's targets that this run measured."""
    rows = []
    sq6 = find(results, "square", 1e6)
    if sq6:
        q = sq6["quadsplit"]
        rows.append(("10^6 quads on the square: mesh + smooth <= 1.0 s (1 thread)",
                     f"{q['mesh_smooth_s']:.2f} s wall", q["mesh_smooth_s"] <= 1.0))
        rows.append(("10^6 quads on the square: whole CLI with file output <= 2 s",
                     f"{q['wall_s']:.2f} s wall, {q['cpu_s']:.2f} s CPU", q["wall_s"] <= 2.0))
    for shape in ("square", "two_holes"):
        ew, ec = exponents(results, shape)
        if ew is not None:
            rows.append((f"growth exponent 10^4 -> 10^6 on {shape} <= 1.15", f"{ew:.2f} wall, {ec:.2f} CPU", ew <= 1.15))
    for shape in ("square", "two_holes"):
        r = find(results, shape, 1e4)
        if r and "gmsh" in r and "generate_s" in r["gmsh"]:
            rw = r["gmsh"]["generate_s"] / r["quadsplit"]["mesh_smooth_s"]
            rc = r["gmsh"]["generate_cpu_s"] / r["quadsplit"]["cpu_s"] if r["quadsplit"]["cpu_s"] else float("inf")
            rows.append((f">= 20x faster than Gmsh on the 10^4 {shape}", f"{rw:.1f}x wall, {rc:.1f}x CPU (whole CLI)",
                         min(rw, rc) >= 20))
    r = find(results, "square", 1e6)
    if r and r.get("quadsplit_2threads") and "error" not in r["quadsplit_2threads"]:
        sp = r["quadsplit"]["mesh_smooth_s"] / r["quadsplit_2threads"]["mesh_smooth_s"]
        rows.append(("2 threads >= 1.7x faster than 1 on the 10^6 square, byte-identical output",
                     f"{sp:.2f}x, {'identical' if r.get('identical') else 'DIFFERENT'}", sp >= 1.7 and r.get("identical")))
    big = [r for r in results if r["target"] >= 1e6 and "error" not in r["quadsplit"]]
    if big:
        worst = max(r["quadsplit"]["peak_memory_bytes"] / r["quadsplit"]["quads"] for r in big)
        rows.append(("peak memory <= 300 bytes per quad (10^6 and larger, whole process)", f"at most {worst:.0f} B/quad",
                     worst <= 300))
    return rows


# Hand-written sections of the page (measured by other tools) that a rewrite keeps.
KEPT_SECTIONS = (
    "## Parallel smoothing",
    "## Quality stages: cheaper trials, incremental clean-up passes, more parallel parts (session 5)",
    "## Mapped patches",
    "## Two threads (session 6)",
    "## Session 7 (branch perf7)",
    "## Session 7b (branch perf7b)",
    "## Session 7, after all merges (main 186c0fe)",
    "## Session 8, after all merges (perf8m, perf8s)",
)


def kept_sections(path):
    try:
        with open(path) as f:
            old = f.read().split("\n")
    except OSError:
        return []
    out, keep = [], False
    for line in old:
        if line.startswith("## "):
            keep = line.strip() in KEPT_SECTIONS
        if keep:
            out.append(line)
    return out + ([""] if out and out[-1] != "" else [])


def write_doc(path, results, info, args, command, png):
    lines = ["# Benchmarks: scale series and Gmsh comparison", "",
             "Generated by `scripts/bench-scale.py` (`make bench-scale`); do not edit by hand, re-run instead:", "",
             f"    {command}", "",
             "## Machine", "",
             f"- CPU: {info['cpu']}, {info['cpus']} logical CPUs; memory {info['memory_gib']:.1f} GiB",
             f"- OS: {info['os']} (kernel {info['kernel']}); compiler: {info['compiler']} (Release build)",
             f"- Gmsh: {info.get('gmsh_version', 'not run')} (Debian's libgmsh via python3-gmsh)",
             f"- quadsplit commit: {info['commit']}; run at {info['date']}",
             f"- load average when the run started: {' / '.join(f'{x:.1f}' for x in info['load_average'])} "
             "(1 / 5 / 15 min). The machine is shared with other jobs, so wall times are noisy; the CPU-time "
             "columns are the steadier measure.", "",
             "## The issue's targets, as measured in this run", "",
             "| target | measured | met |", "|---|---|---|"] + \
            [f"| {t} | {m} | {'yes' if ok else '**no**'} |" for t, m, ok in targets(results)] + \
            ["", "Wall times on this shared machine are inflated by other jobs (see the load average); the CPU "
             "times show what the code itself costs.", "",
             "## What is measured", "",
             "Inputs are written by `scripts/bench_inputs.py` (fixed boundary: every .poly vertex is a mesh node, every "
             "segment one boundary edge), with the boundary spacing chosen for about 10^3 ... 10^6 quads:", ""]
    for shape in bench_inputs.SHAPES:
        lines.append(f"- `{shape}`: {bench_inputs.domain(shape, 1e4)['description'].split(', spacing')[0].split(', uniform')[0].split(', 100 edges')[0]}")
    lines += ["",
              "quadsplit: `quadsplit mesh IN.poly -o OUT.msh --format msh41b --threads 1 --report R.json`, "
              f"the fastest of {args.repeat} runs (by mesh + smooth). Stage times are the report's "
              "`time_s` (wall clock inside the process); *CLI wall* is the whole process including start-up; "
              "*CLI CPU* is its user + system time (getrusage of the child); *peak MB* is the report's `peak_memory_bytes` "
              "(the VmHWM peak resident set of the whole process after writing, so it includes the input, the mesh, the "
              "writer and the program itself). *2 threads* is one run with `--threads 2`; *same bytes* says whether "
              "its .msh is byte-identical to the 1-thread one.", "",
              "Gmsh: `scripts/gmsh_quad_mesh.py` (Python API, `General.NumThreads = 1`, `Mesh.MaxNumThreads2D = 1`) on "
              "the same .poly: one Gmsh line per segment, each transfinite with 2 nodes so no boundary node is added, "
              "point sizes from the adjacent segment lengths, `Mesh.MeshSizeFromPoints = 1`, "
              "`Mesh.MeshSizeExtendFromBoundary = 1`, `Mesh.RecombineAll = 1` with Blossom "
              "(`Mesh.RecombinationAlgorithm = 1`); `Mesh.Algorithm = 8` (Frontal-Delaunay for quads) for the square "
              "and the airfoil, `6` (Frontal-Delaunay) for the two-hole domain. Debian's Gmsh 4.8.4 crashes "
              "(segmentation fault in `backgroundMesh::getAngle`) with Algorithm 8 unless "
              "`Mesh.CrossFieldClosestPoint = 0`, so that is set. Only `gmsh.model.mesh.generate(2)` is timed "
              f"(wall and CPU of the Gmsh process); runs are killed after {args.gmsh_timeout:.0f} s and Gmsh is not "
              f"run above {sci(args.gmsh_max)} quads. *Boundary kept* checks that no node was added on any line and "
              "that the mesh's outline is exactly the input segments; *triangles left* counts what Blossom did "
              "not recombine (0 means all-quad).", "",
              "The ratios compare Gmsh's `generate(2)` with quadsplit's mesh + smooth (wall), and Gmsh's "
              "`generate(2)` CPU time with the CPU time of the *whole* quadsplit process (reading, meshing, "
              "smoothing, quality summary, writing), which is the harder comparison for quadsplit.", ""]
    for shape in bench_inputs.SHAPES:
        if not any(r["shape"] == shape for r in results):
            continue
        lines += [f"## {shape}", ""] + quadsplit_table(results, shape) + [""]
        ew, ec = exponents(results, shape)
        if ew is not None:
            lines += [f"Growth exponent (log-log slope of mesh + smooth time from ~1e4 to ~1e6 quads): "
                      f"**{ew:.2f}** (wall), {ec:.2f} (CLI CPU time). A value below 1 means the fixed costs of the "
                      "10^4 run (start-up, boundary set-up) still show.", ""]
        g = gmsh_table(results, shape)
        if len(g) > 2:
            lines += [f"Gmsh, Mesh.Algorithm {ALGORITHM_NAME[GMSH_ALGORITHM[shape]]} + Blossom, same boundary:", ""] + g + [""]
            done = [(r["gmsh"]["quads"] + r["gmsh"]["triangles"], r["gmsh"]["generate_cpu_s"]) for r in results
                    if r["shape"] == shape and r["target"] >= 1e4 and "generate_s" in r.get("gmsh", {})]
            if len(done) >= 2:
                lines += [f"Gmsh's growth exponent over the sizes it finished from ~1e4 (CPU time): {slope(done):.2f}.", ""]
    if png:
        lines += ["## Plot", "", f"![scale series]({os.path.relpath(png, os.path.dirname(path))})", "",
                  "Left: seconds against elements, log-log (Gmsh: quads + leftover triangles). Right: peak memory of "
                  "the whole quadsplit process (about 8 MB of it is the program itself) against the 300 bytes per "
                  "quad target.", ""]
    lines += kept_sections(path)
    lines += ["## Google Benchmark", "",
              "`make bench` first runs `build/bench/quadsplit_bench` (Google Benchmark, per-stage micro-benchmarks; "
              "its output is printed, not recorded here), then this scale series (`make bench-scale`). "
              "`make bench-scale BENCH_SCALE_FLAGS=--with-1e7` adds 10^7 quads, `--no-gmsh` skips Gmsh; "
              "`--from-results build/bench-scale/results.json` rewrites this page and the plot without measuring.", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "quadsplit"))
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "bench-scale"))
    ap.add_argument("--sizes", default="1e3,1e4,1e5,1e6", help="target quad counts, comma separated")
    ap.add_argument("--with-1e7", action="store_true", help="also 1e7 quads (several GB of memory)")
    ap.add_argument("--shapes", default=",".join(bench_inputs.SHAPES))
    ap.add_argument("--repeat", type=int, default=3, help="quadsplit runs per size (1-thread), the fastest kept")
    ap.add_argument("--no-threads2", action="store_true", help="skip the --threads 2 run")
    ap.add_argument("--no-gmsh", action="store_true")
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds before a quadsplit run is killed")
    ap.add_argument("--gmsh-timeout", type=float, default=120.0)
    ap.add_argument("--gmsh-max", type=float, default=1e5, help="largest target size Gmsh is run on")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "benchmarks.md"))
    ap.add_argument("--plot", default=os.path.join(ROOT, "docs", "images", "benchmarks.png"))
    ap.add_argument("--from-results", metavar="RESULTS.json",
                    help="measure nothing: rewrite --doc / --plot from an earlier run's WORK/results.json")
    args = ap.parse_args()
    command = "/usr/bin/python3 scripts/bench-scale.py " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    if args.from_results:
        with open(args.from_results) as f:
            saved = json.load(f)
        for key, value in saved.get("settings", {}).items():
            setattr(args, key, value)
        return render(args, saved["results"], saved["machine"], saved.get("command", command))
    sizes = [float(s) for s in args.sizes.split(",")] + ([1e7] if args.with_1e7 else [])
    shapes = args.shapes.split(",")
    os.makedirs(args.work, exist_ok=True)
    info = machine(args.cli)
    print(f"# {info['cpu']} ({info['cpus']} CPUs), {info['os']}, load {info['load_average'][0]:.1f}, {info['date']}",
          flush=True)
    results, failed = [], False
    for shape in shapes:
        gmsh_stopped = False
        for target in sizes:
            name = f"{shape}_{sci(target)}"
            poly = os.path.join(args.work, name + ".poly")
            edges = bench_inputs.write_poly(poly, bench_inputs.domain(shape, target), name)
            out1, out2 = os.path.join(args.work, name + ".t1.msh"), os.path.join(args.work, name + ".t2.msh")
            report = os.path.join(args.work, name + ".report.json")
            runs = [run_quadsplit(args.cli, poly, out1, report, 1, args.timeout) for _ in range(max(1, args.repeat))]
            good = [r for r in runs if "error" not in r]
            q = min(good, key=lambda r: r["mesh_smooth_s"]) if good else runs[0]
            r = {"shape": shape, "target": target, "boundary_edges": edges, "quadsplit": q}
            if "error" in q or not 0.5 * target <= q["quads"] <= 2 * target:
                failed = True
            if good and not args.no_threads2:
                r["quadsplit_2threads"] = run_quadsplit(args.cli, poly, out2, report, 2, args.timeout)
                with open(out1, "rb") as a, open(out2, "rb") as b:
                    r["identical"] = a.read() == b.read()
            for f in (out1, out2):
                if os.path.exists(f):
                    os.remove(f)
            line = (f"{name:16s} {edges:6d} boundary edges  quadsplit: " +
                    (q["error"] if "error" in q else
                     f"{q['quads']:8d} quads  mesh {q['time_s']['mesh']:.3f} s  smooth {q['time_s']['smooth']:.3f} s  "
                     f"read {q['time_s']['read']:.3f} s  write {q['time_s']['write']:.3f} s  wall {q['wall_s']:.3f} s  "
                     f"CPU {q['cpu_s']:.3f} s  peak {q['peak_memory_bytes'] / 1e6:.1f} MB "
                     f"({q['peak_memory_bytes'] / q['quads']:.0f} B/quad)"))
            if "quadsplit_2threads" in r and "error" not in r["quadsplit_2threads"]:
                line += f"  2 threads {r['quadsplit_2threads']['mesh_smooth_s']:.3f} s" \
                        f" ({'identical' if r['identical'] else 'DIFFERENT output'})"
            print(line, flush=True)
            if not args.no_gmsh and not gmsh_stopped and target <= args.gmsh_max:
                g = run_gmsh(poly, GMSH_ALGORITHM[shape], args.gmsh_timeout)
                r["gmsh"] = g
                if "timeout" in g:
                    gmsh_stopped = True
                    print(f"{'':16s} Gmsh: no result within {args.gmsh_timeout:.0f} s (larger sizes skipped)", flush=True)
                elif "error" in g:
                    print(f"{'':16s} Gmsh: {g['error']}", flush=True)
                else:
                    info["gmsh_version"] = g["gmsh_version"]
                    ratio = g["generate_s"] / q["mesh_smooth_s"] if "error" not in q else float("nan")
                    print(f"{'':16s} Gmsh (alg {GMSH_ALGORITHM[shape]}): {g['quads']} quads, {g['triangles']} triangles, "
                          f"boundary {'kept' if g['boundary_kept'] else 'CHANGED'}, generate {g['generate_s']:.3f} s "
                          f"(CPU {g['generate_cpu_s']:.3f} s), peak {g['peak_memory_bytes'] / 1e6:.0f} MB; "
                          f"Gmsh / quadsplit = {ratio:.1f}x", flush=True)
            results.append(r)
        ew, ec = exponents(results, shape)
        if ew is not None:
            print(f"{shape}: growth exponent 1e4 -> 1e6 (mesh + smooth): {ew:.2f} wall, {ec:.2f} CPU", flush=True)
    with open(os.path.join(args.work, "results.json"), "w") as f:
        settings = {"repeat": args.repeat, "gmsh_timeout": args.gmsh_timeout, "gmsh_max": args.gmsh_max}
        json.dump({"machine": info, "command": command, "settings": settings, "results": results}, f, indent=1)
    render(args, results, info, command)
    return 1 if failed else 0


def render(args, results, info, command):
    if args.plot:
        os.makedirs(os.path.dirname(os.path.abspath(args.plot)), exist_ok=True)
        plot(results, args.plot)
        print(f"wrote {args.plot}")
    if args.doc:
        write_doc(args.doc, results, info, args, command, args.plot)
        print(f"wrote {args.doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
