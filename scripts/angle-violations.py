#!/usr/bin/python3
"""Per case: quads that break the 30-150 degree rule, and what sits at the worst one.

    /usr/bin/python3 scripts/angle-violations.py [--cli build/quadsplit] [--out DIR] [--cases GLOB ...]
                     [--markdown] [--json FILE] [--jobs N] [-- EXTRA CLI OPTIONS]

Meshes each .poly (default: ../shared/cases/paper/*.poly and ../shared/cases/external/*.poly) with the
CLI (defaults plus the extra options after "--") and judges the mesh as scripts/compare-gmsh-quality.py
does: a quad that touches no boundary corner sharper than 90 degrees is "bad" if one of its angles is
below 30 or above 150 degrees (equivalently: its scaled Jacobian is below 0.5); a quad at such a corner
is judged only against the corner (its angle there must be at least half the corner's share).

For the worst bad quad (smallest scaled Jacobian) it prints its four corners: "i" for an interior
node the mesher placed, "b" for a node on a loop or leader that is not an input vertex (none with .poly
input), "V<angle>/<quads>" for an input vertex with the domain's interior angle there and the number of
quads at it, and the quad's angle at that corner. It also counts the bad quads by their worst corner:
at an input vertex or not. Fast (no qmcheck, no Gmsh): a development tool, needs ../shared, numpy, meshio.
"""
import argparse
import glob
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(ROOT, "..", "shared")

_spec = importlib.util.spec_from_file_location("cgq", os.path.join(ROOT, "scripts", "compare-gmsh-quality.py"))
cgq = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(cgq)


def read_msh_quads(path):
    import meshio
    m = meshio.read(path)
    P = np.asarray(m.points[:, :2], dtype=float)
    quads = np.concatenate([c.data for c in m.cells if c.type == "quad"]).astype(np.int64)
    return P, quads


def judge(msh, poly):
    P, quads = read_msh_quads(msh)
    pts, segs = cgq.read_poly(poly)
    deg = {}
    for a, b in segs:
        deg[a] = deg.get(a, 0) + 1
        deg[b] = deg.get(b, 0) + 1
    key = {(round(x, 12), round(y, 12)): i for i, (x, y) in enumerate(pts)}
    vertex = np.full(len(P), -1, dtype=np.int64)
    for i, p in enumerate(P):
        vertex[i] = key.get((round(p[0], 12), round(p[1], 12)), -1)
    area = np.cross(P[quads[:, 1]] - P[quads[:, 0]], P[quads[:, 2]] - P[quads[:, 0]])
    if np.sum(area) < 0:
        quads = quads[:, ::-1]
    ang = np.zeros(quads.shape)
    for k in range(4):
        a, b, c = P[quads[:, (k + 3) % 4]], P[quads[:, k]], P[quads[:, (k + 1) % 4]]
        u, v = c - b, a - b
        ang[:, k] = np.degrees(np.arctan2(np.cross(u, v), np.einsum("ij,ij->i", u, v))) % 360
    sj = np.min(np.sin(np.radians(ang)), axis=1)
    node_sum = np.zeros(len(P))
    node_cnt = np.zeros(len(P), dtype=np.int64)
    np.add.at(node_sum, quads.ravel(), ang.ravel())
    np.add.at(node_cnt, quads.ravel(), 1)
    on_loop = np.array([vertex[i] >= 0 and deg.get(int(vertex[i]), 0) == 2 for i in range(len(P))])
    # Boundary nodes of the mesh: ends of edges used by one quad only.
    edges = np.sort(np.stack([quads, np.roll(quads, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
    uniq, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = np.zeros(len(P), dtype=bool)
    boundary[uniq[counts == 1].ravel()] = True
    sharp = on_loop & (node_sum < 90.0) & boundary
    at_sharp = sharp[quads]
    plain = ~np.any(at_sharp, axis=1)
    bad_mask = plain & (np.any(ang < 30.0, axis=1) | np.any(ang > 150.0, axis=1))
    shortfall = 0
    for qi in np.nonzero(~plain)[0]:
        for k in range(4):
            v = quads[qi, k]
            if sharp[v] and ang[qi, k] < 0.5 * node_sum[v] / node_cnt[v]:
                shortfall += 1
    # Where each bad quad's worst corner is.
    dev = np.maximum(30.0 - ang, ang - 150.0)
    worst_k = np.argmax(dev, axis=1)
    worst_node = quads[np.arange(len(quads)), worst_k]
    bad = np.nonzero(bad_mask)[0]
    at_vertex = int(np.sum(boundary[worst_node[bad]]))
    res = {"quads": int(len(quads)), "min_sj": float(sj.min()), "bad": int(len(bad)), "bad_worst_at_boundary": at_vertex,
           "sharp_corners": int(sharp.sum()), "sharp_shortfall": shortfall}
    # Interior irregular share (as qmcheck: interior nodes with a quad count other than 4).
    interior = (~boundary) & (node_cnt > 0)
    res["irregular"] = float(np.sum(interior & (node_cnt != 4)) / max(1, np.sum(interior)))
    if len(bad):
        qi = bad[np.argmin(sj[bad])]
        desc = []
        for k in range(4):
            v = quads[qi, k]
            if boundary[v]:
                tag = "V%.0f/%d" % (node_sum[v], node_cnt[v]) if vertex[v] >= 0 else "b%.0f/%d" % (node_sum[v], node_cnt[v])
            else:
                tag = "i%d" % node_cnt[v]
            desc.append("%s:%.0f" % (tag, ang[qi, k]))
        res["worst"] = {"sj": float(sj[qi]), "corners": desc,
                        "at": [float(P[quads[qi, 0], 0]), float(P[quads[qi, 0], 1])]}
    return res


def run_case(args):
    cli, poly, out, extra = args
    name = os.path.basename(os.path.dirname(poly)) + "/" + os.path.basename(poly)[:-5]
    stem = os.path.join(out, name.replace("/", "_"))
    r = subprocess.run([cli, "mesh", poly, "-o", stem + ".msh", "--report", stem + ".json"] + extra,
                       capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        return name, {"error": (r.stderr or "").strip()[:120]}
    res = judge(stem + ".msh", poly)
    rep = json.load(open(stem + ".json"))
    res["stages"] = [(s["name"], s["moves"], s["min_scaled_jacobian_before"], s["min_scaled_jacobian_after"])
                     for s in rep.get("stages", [])]
    return name, res


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "quadsplit"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--cases", nargs="*", default=None)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--json", default=None)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--skip-large", type=int, default=0, help="skip .poly files with more segments than this (0: none)")
    a = ap.parse_args(argv)
    cases = a.cases or sorted(glob.glob(os.path.join(SHARED, "cases", "paper", "*.poly"))) + sorted(
        glob.glob(os.path.join(SHARED, "cases", "external", "*.poly")))
    if a.skip_large:
        cases = [c for c in cases if len(cgq.read_poly(c)[1]) <= a.skip_large]
    out = a.out or tempfile.mkdtemp(prefix="qs-angles-")
    os.makedirs(out, exist_ok=True)
    with ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(run_case, [(a.cli, c, out, extra) for c in cases]))
    if a.markdown:
        print("| case | quads | min SJ | irregular | bad quads | worst at boundary | worst quad (SJ: corners) |")
        print("|---|---|---|---|---|---|---|")
    total = 0
    for name, r in results:
        if "error" in r:
            print("%-32s ERROR %s" % (name, r["error"]))
            continue
        total += r["bad"]
        w = r.get("worst")
        wd = "%.3f: %s" % (w["sj"], " ".join(w["corners"])) if w else "-"
        if a.markdown:
            print("| %s | %d | %.3f | %.1f %% | %d | %d | %s |" % (name, r["quads"], r["min_sj"], 100 * r["irregular"], r["bad"],
                                                                r["bad_worst_at_boundary"], wd))
        else:
            print("%-32s %7d SJ %.3f irr %5.1f%% bad %5d (at bnd %5d)  worst %s" % (
                name, r["quads"], r["min_sj"], 100 * r["irregular"], r["bad"], r["bad_worst_at_boundary"], wd), flush=True)
    print("\ntotal bad quads: %d over %d cases" % (total, len(results)))
    if a.json:
        json.dump(dict(results), open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
