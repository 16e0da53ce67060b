#!/usr/bin/python3
"""The paper's Table 1 beside quadsplit: writes docs/paper.md and docs/images/paper/*.png (`make paper`).

    /usr/bin/python3 scripts/paper-table.py [--cli build/quadsplit] [--doc docs/paper.md]
                                            [--images docs/images/paper] [--repeat 3]

The rows, the domain file meshed for each and the paper's numbers are in bench/paper/table1.json (copied
from Bastian & Li 2003, Table 1, so nothing here reads ../shared). Each domain is meshed with
`quadsplit mesh DOMAIN [--size H] -o OUT.msh --threads 1 --report R.json` (default smoothing: 10
sweeps, like the paper's ten iterations) --repeat times, keeping the fastest mesh and smooth times, and
drawn before (--smooth 0) and after smoothing with quadsplit's own PNG writer; the two pictures are
put side by side and shrunk to keep the set small. Pass --doc '' to only print the table.
"""
import argparse
import datetime
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def mesh(cli, domain, size, out, report=None, smooth=None):
    cmd = [cli, "mesh", domain, "-o", out, "--threads", "1"]
    if size is not None:
        cmd += ["--size", str(size)]
    if smooth is not None:
        cmd += ["--smooth", str(smooth)]
    if report:
        cmd += ["--report", report]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"paper-table.py: {' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
    if report:
        with open(report) as f:
            return json.load(f)
    return None


def side_by_side(before, after, path, width):
    """before | after, each scaled to `width` pixels wide, as a 64-colour PNG."""
    from PIL import Image
    a, b = Image.open(before).convert("RGB"), Image.open(after).convert("RGB")

    def shrink(im):
        h = max(1, round(im.height * width / im.width))
        return im.resize((width, h), Image.LANCZOS)

    a, b = shrink(a), shrink(b)
    gap = 12
    canvas = Image.new("RGB", (2 * width + gap, max(a.height, b.height)), "white")
    canvas.paste(a, (0, 0))
    canvas.paste(b, (width + gap, 0))
    canvas.quantize(colors=64, method=Image.MEDIANCUT).save(path, optimize=True)


def machine(cli):
    lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = re.search(r"Model name:\s*(.+)", lscpu)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    return {"cpu": model.group(1).strip() if model else "unknown CPU", "commit": commit, "load": os.getloadavg()[0],
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}


def ms(seconds):
    return f"{1000 * seconds:.1f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "quadsplit"))
    ap.add_argument("--table", default=os.path.join(ROOT, "bench", "paper", "table1.json"))
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "paper.md"))
    ap.add_argument("--images", default=os.path.join(ROOT, "docs", "images", "paper"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--width", type=int, default=280, help="pixels per picture (before and after side by side)")
    args = ap.parse_args()
    command = "/usr/bin/python3 scripts/paper-table.py " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    with open(args.table) as f:
        table = json.load(f)
    tmp = tempfile.mkdtemp(prefix="paper-table-")
    rows = []
    for row in table["rows"]:
        domain = os.path.join(ROOT, row["domain"])
        size = row.get("size")
        slug = re.sub(r"[^a-z0-9]+", "_", row["shape"].lower()).strip("_")
        out, report = os.path.join(tmp, slug + ".msh"), os.path.join(tmp, slug + ".json")
        runs = [mesh(args.cli, domain, size, out, report) for _ in range(max(1, args.repeat))]
        before = mesh(args.cli, domain, size, out, report, smooth=0)
        r = runs[0]
        t_mesh = min(x["time_s"]["mesh"] for x in runs)
        t_smooth = min(x["time_s"]["smooth"] for x in runs)
        picture = None
        if args.doc:
            os.makedirs(args.images, exist_ok=True)
            b_png, a_png = os.path.join(tmp, slug + ".before.png"), os.path.join(tmp, slug + ".after.png")
            mesh(args.cli, domain, size, b_png, smooth=0)
            mesh(args.cli, domain, size, a_png)
            picture = os.path.join(args.images, slug + ".png")
            side_by_side(b_png, a_png, picture, args.width)
        q, p = r["quality"], row["paper"]
        rows.append(dict(row=row, slug=slug, quads=r["quads"], nodes=r["nodes"], mesh_s=t_mesh, smooth_s=t_smooth,
                         q=q, q_before=before["quality"], picture=picture))
        print(f"{row['shape']:24s} paper {p['elements']:5d} el {p['nodes']:5d} nodes {p['mesh_s']:7.2f} s + "
              f"{p['smooth_s']:8.2f} s | quadsplit {r['quads']:5d} quads {r['nodes']:5d} nodes {ms(t_mesh):>7s} ms + "
              f"{ms(t_smooth):>6s} ms, min SJ {q['min_scaled_jacobian']:.3f} (before smoothing "
              f"{before['quality']['min_scaled_jacobian']:.3f}), mean SJ {q['mean_scaled_jacobian']:.3f}, "
              f"45-135: {100 * q['fraction_angles_45_135']:.1f} %, irregular {100 * q['irregular_vertex_fraction']:.1f} %",
              flush=True)
    if args.doc:
        write_doc(args.doc, rows, table, machine(args.cli), command, args)
        print(f"wrote {args.doc} and {len(rows)} pictures in {args.images}")
    return 0


def write_doc(path, rows, table, info, command, args):
    L = ["# The paper's Table 1, reproduced", "",
         "Generated by `scripts/paper-table.py` (`make paper`); do not edit by hand, re-run instead:", "",
         f"    {command}", "",
         f"Source of the paper's numbers: {table['source']} They are stored in `bench/paper/table1.json`.", "",
         "Each row meshes the repository's version of the paper's domain (the file in the *domain* column, "
         "with `--size` where given, chosen once so the element count comes near the paper's; the paper's exact "
         "boundary node positions are not published) with "
         "`quadsplit mesh DOMAIN [--size H] -o OUT.msh --threads 1 --report R.json`: default options, i.e. "
         "10 Laplacian sweeps like the paper's ten smoothing iterations, followed by quadsplit's guarded quality "
         "optimisation, which the smoothing time includes. Times are the report's `time_s.mesh` and "
         f"`time_s.smooth`, the fastest of {args.repeat} runs, on one thread of {info['cpu']} "
         f"(quadsplit commit {info['commit']}, {info['date']}, load average {info['load']:.1f} on 2 cores: "
         "other jobs were running, so the times are upper bounds).", "",
         "| shape | paper elements | paper nodes | paper mesh s | paper smooth s | domain | elements | nodes | mesh ms | smooth ms | (paper mesh + smooth) / ours | min SJ before smoothing | min SJ | mean SJ | quads with all angles in 45–135 | irregular interior vertices |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        p, q = r["row"]["paper"], r["q"]
        dom = f"`{r['row']['domain']}`" + (f" `--size {r['row']['size']}`" if r["row"].get("size") is not None else "")
        ours = r["mesh_s"] + r["smooth_s"]
        ratio = (p["mesh_s"] + p["smooth_s"]) / ours if ours > 0 else float("inf")
        fig = r["row"].get("figure", "-")
        shape = r["row"]["shape"] + (f" ({fig})" if fig != "-" else "")
        L.append(f"| {shape} | {p['elements']} | {p['nodes']} | {p['mesh_s']:.2f} | {p['smooth_s']:.2f} | {dom} | "
                 f"{r['quads']} | {r['nodes']} | {ms(r['mesh_s'])} | {ms(r['smooth_s'])} | {ratio:,.0f} | "
                 f"{r['q_before']['min_scaled_jacobian']:.3f} | {q['min_scaled_jacobian']:.3f} | "
                 f"{q['mean_scaled_jacobian']:.3f} | {100 * q['fraction_angles_45_135']:.1f} % | "
                 f"{100 * q['irregular_vertex_fraction']:.1f} % |")
    notes = [f"- {r['row']['shape']}: {r['row']['note']}." for r in rows if r["row"].get("note")]
    L += ["", "SJ is the scaled Jacobian of a quad (the minimum over its corners of cross(e1, e2) / (|e1| |e2|)); "
          "*irregular* is the share of interior nodes whose valence is not 4. The paper reports no quality numbers, "
          "only pictures. Figure numbers are the paper's. The paper smooths with ten iterations of successive "
          "over-relaxation; quadsplit's *smooth* time is 10 Laplacian sweeps plus its quality optimisation.", ""]
    if notes:
        L += ["Element counts that could not be matched:", ""] + notes + [""]
    L += ["## About the hardware difference", "",
          "The paper's times were measured on a Pentium II at 450 MHz (1998/99); ours on one core of a shared "
          f"{info['cpu']} virtual machine. A modern server core runs single-threaded integer and floating-point "
          "code very roughly 20–50 times faster than a Pentium II 450 (higher clock, several instructions per "
          "cycle, far larger caches); this factor is an estimate, not a measurement made here. So roughly "
          "that much of the *(paper mesh + smooth) / ours* column is the hardware; what is left over, and "
          "especially the way the paper's times grow with the element count (smoothing 1333 s for 8079 "
          "elements, 14 times its meshing time, against linear-time sweeps here), is the algorithm and its "
          "implementation. The element counts are close to, but not the same as, the paper's, and the "
          "domains are our reconstructions from the paper's figures, so compare orders of magnitude, not digits.", "",
          "## Pictures", "",
          "Each picture shows the mesh before smoothing (`--smooth 0`, left) and after (default options, right), "
          "coloured by scaled Jacobian, drawn by quadsplit's PNG writer and shrunk.", ""]
    for r in rows:
        if r["picture"]:
            rel = os.path.relpath(r["picture"], os.path.dirname(os.path.abspath(path)))
            L += [f"### {r['row']['shape']} ({r['quads']} quads)", "", f"![{r['row']['shape']}: before and after smoothing]({rel})", ""]
    with open(path, "w") as f:
        f.write("\n".join(L))


if __name__ == "__main__":
    sys.exit(main())
