#!/usr/bin/python3
"""Compare quadsplit's mesh quality with Gmsh's on the same fixed boundary.

    /usr/bin/python3 scripts/compare-gmsh-quality.py [--cli build/quadsplit] [--out DIR]
                     [--cases GLOB ...] [--markdown] [--gmsh-timeout S]

For each .poly (default: ../shared/cases/paper/*.poly and ../shared/cases/external/*.poly beside the
repository), quadsplit meshes it with its defaults, and Gmsh (python3-gmsh) meshes the SAME boundary:
every input vertex a point, every segment one line with no extra nodes (transfinite, 2 nodes), mesh
size at a point = mean length of its segments, Algorithm 6 (Frontal-Delaunay) and 8 (Frontal-Delaunay
for quads), each with RecombineAll=1, RecombinationAlgorithm=1 (Blossom), SubdivisionAlgorithm=0.
A Gmsh result counts only if it is all-quad and qmcheck judges it valid (it keeps the boundary). Both
meshes are judged by the independent checker ../shared/tools/qmcheck.py; the best Gmsh result is the
valid one with the highest min scaled Jacobian.

Also counts, per mesh, angles outside [30, 150] degrees on quads that do not touch a boundary corner
sharper than 90 degrees ("bad angles"); a quad at such a corner is judged only against the corner:
its angle there may be as small as the corner's share (corner angle / quads at that node).

A developer tool (needs ../shared and python3-gmsh); not part of ctest.
"""
import argparse
import glob
import json
import math
import multiprocessing
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(ROOT, "..", "shared")
QMCHECK = os.path.join(SHARED, "tools", "qmcheck.py")


def read_poly(path):
    """Vertices (list of (x, y)), segments (list of (i, j) row indices)."""
    rows = []
    with open(path) as f:
        for raw in f:
            line = raw.split("#", 1)[0].split()
            if line:
                rows.append(line)
    it = iter(rows)
    head = next(it)
    nv = int(head[0])
    ids, pts = {}, []
    for _ in range(nv):
        r = next(it)
        ids[int(r[0])] = len(pts)
        pts.append((float(r[1]), float(r[2])))
    ns = int(next(it)[0])
    segs = []
    for _ in range(ns):
        r = next(it)
        segs.append((ids[int(r[1])], ids[int(r[2])]))
    return pts, segs


def loops_and_leaders(n, segs):
    """Closed loops (lists of vertex rows, in segment order) and open chains (as segment lists)."""
    adj = [[] for _ in range(n)]
    for k, (a, b) in enumerate(segs):
        adj[a].append(k)
        adj[b].append(k)
    alive = [True] * len(segs)
    deg = [len(a) for a in adj]
    leaders = []
    stack = [v for v in range(n) if deg[v] == 1]
    while stack:  # prune leaves: what is left are cycles
        v = stack.pop()
        for k in adj[v]:
            if alive[k]:
                alive[k] = False
                leaders.append(k)
                a, b = segs[k]
                for u in (a, b):
                    deg[u] -= 1
                    if deg[u] == 1:
                        stack.append(u)
    if any(d > 2 for d in deg):
        raise ValueError("loops share nodes or a leader joins two loops: not handled")
    loops, used = [], [False] * len(segs)
    for k0 in range(len(segs)):
        if not alive[k0] or used[k0]:
            continue
        loop, k, v = [], k0, segs[k0][0]
        while not used[k]:
            used[k] = True
            loop.append(k)
            a, b = segs[k]
            v = b if a == v else a
            k = next((m for m in adj[v] if alive[m] and not used[m]), k)
        loops.append(loop)
    return loops, leaders


def loop_polygon(pts, segs, loop):
    a0, b0 = segs[loop[0]]
    a1, b1 = segs[loop[1]] if len(loop) > 1 else (a0, b0)
    v = b0 if b0 in (a1, b1) else a0
    order = [a0 if v == b0 else b0]
    for k in loop:
        a, b = segs[k]
        w = b if a == order[-1] else a
        order.append(w)
    return order[:-1]


def inside(p, poly):
    x, y = p
    c = False
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i], poly[i - 1]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


def gmsh_mesh(args):
    """Mesh the fixed boundary with one Gmsh algorithm; returns (msh path or None, note)."""
    poly, algo, out = args
    import gmsh
    pts, segs = read_poly(poly)
    loops, leaders = loops_and_leaders(len(pts), segs)
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.model.add("case")
        size = [0.0] * len(pts)
        cnt = [0] * len(pts)
        for a, b in segs:
            l = math.dist(pts[a], pts[b])
            for v in (a, b):
                size[v] += l
                cnt[v] += 1
        ptag = [gmsh.model.geo.addPoint(x, y, 0, size[i] / max(cnt[i], 1)) for i, (x, y) in enumerate(pts)]
        ltag = [gmsh.model.geo.addLine(ptag[a], ptag[b]) for a, b in segs]
        polys, ctags = [], []
        for loop in loops:
            order = loop_polygon(pts, segs, loop)
            polys.append([pts[v] for v in order])
            signed = []
            for i, v in enumerate(order):
                w = order[(i + 1) % len(order)]
                k = next(k for k in loop if set(segs[k]) == {v, w})
                signed.append(ltag[k] if segs[k] == (v, w) else -ltag[k])
            ctags.append(gmsh.model.geo.addCurveLoop(signed))
        depth = [sum(inside(polys[i][0], polys[j]) for j in range(len(loops)) if j != i) for i in range(len(loops))]
        surfaces = []
        for i in range(len(loops)):
            if depth[i] % 2:
                continue
            holes = [j for j in range(len(loops)) if depth[j] == depth[i] + 1 and inside(polys[j][0], polys[i])]
            surfaces.append(gmsh.model.geo.addPlaneSurface([ctags[i]] + [ctags[j] for j in holes]))
        gmsh.model.geo.synchronize()
        for t in ltag:
            gmsh.model.mesh.setTransfiniteCurve(t, 2)
        if leaders:
            for s in surfaces:  # a leader lies in one surface; embedding in the wrong one fails: try each
                try:
                    gmsh.model.mesh.embed(1, [ltag[k] for k in leaders], 2, s)
                    break
                except Exception:
                    pass
        gmsh.option.setNumber("Mesh.Algorithm", algo)
        gmsh.option.setNumber("Mesh.RecombineAll", 1)
        gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 1)
        gmsh.option.setNumber("Mesh.SubdivisionAlgorithm", 0)
        gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 1)
        gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 1)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
        gmsh.model.mesh.generate(2)
        types, _, _ = gmsh.model.mesh.getElements(2)
        if list(types) != [3]:
            return None, "not all-quad (element types %s)" % list(types)
        gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
        gmsh.write(out)
        return out, ""
    except Exception as e:  # noqa: BLE001 - any Gmsh failure is "no result"
        return None, "gmsh failed: %s" % str(e).splitlines()[0][:80]
    finally:
        gmsh.finalize()


def gmsh_worker(args, q):
    q.put(gmsh_mesh(args))


def gmsh_with_timeout(args, timeout):
    q = multiprocessing.Queue()
    p = multiprocessing.Process(target=gmsh_worker, args=(args, q))
    p.start()
    p.join(timeout)
    if p.is_alive():
        p.kill()
        p.join()
        return None, "timed out after %g s" % timeout
    return q.get() if not q.empty() else (None, "gmsh crashed")


def qmcheck(msh, poly, ccw):
    js = msh + ".qm.json"
    cmd = ["/usr/bin/python3", QMCHECK, msh, "--poly", poly, "--quiet", "--json", js]
    if ccw:
        cmd.append("--require-ccw")
    r = subprocess.run(cmd, capture_output=True, timeout=900)
    if r.returncode not in (0, 1) or not os.path.exists(js):
        return None
    res = json.load(open(js))
    res["valid"] = r.returncode == 0
    return res


def angle_check(msh, poly):
    """Bad angles (outside [30, 150]) away from sharp corners, and the worst sharp-corner shortfall."""
    import meshio
    import numpy as np
    m = meshio.read(msh)
    P = m.points[:, :2]
    quads = np.concatenate([c.data for c in m.cells if c.type == "quad"])
    pts, segs = read_poly(poly)
    # Interior angle of the domain at each input vertex of degree 2 (the loop's turn).
    corner = {}
    nbr = {}
    for a, b in segs:
        nbr.setdefault(a, []).append(b)
        nbr.setdefault(b, []).append(a)
    key = {(round(x, 12), round(y, 12)): i for i, (x, y) in enumerate(pts)}
    node_of = {}
    for i, p in enumerate(P):
        k = key.get((round(p[0], 12), round(p[1], 12)))
        if k is not None:
            node_of[i] = k
    area = np.cross(P[quads[:, 1]] - P[quads[:, 0]], P[quads[:, 2]] - P[quads[:, 0]])
    if np.sum(area) < 0:
        quads = quads[:, ::-1]
    # angle of each quad corner
    ang = np.zeros(quads.shape)
    for k in range(4):
        a, b, c = P[quads[:, (k + 3) % 4]], P[quads[:, k]], P[quads[:, (k + 1) % 4]]
        u, v = c - b, a - b
        ang[:, k] = np.degrees(np.arctan2(np.cross(u, v), np.einsum("ij,ij->i", u, v))) % 360
    # domain angle at a mesh node on an input vertex = sum of its quad angles there
    node_sum, node_cnt = {}, {}
    for qi in range(len(quads)):
        for k in range(4):
            v = int(quads[qi, k])
            if v in node_of and len(nbr.get(node_of[v], [])) == 2:
                node_sum[v] = node_sum.get(v, 0.0) + ang[qi, k]
                node_cnt[v] = node_cnt.get(v, 0) + 1
    sharp = {v for v, s in node_sum.items() if s < 90.0}
    bad = 0
    shortfall = 0
    for qi in range(len(quads)):
        at_sharp = [k for k in range(4) if int(quads[qi, k]) in sharp]
        if not at_sharp:
            bad += int(np.any(ang[qi] < 30.0) or np.any(ang[qi] > 150.0))
        else:
            for k in at_sharp:
                v = int(quads[qi, k])
                share = node_sum[v] / node_cnt[v]
                if ang[qi, k] < 0.5 * share:
                    shortfall += 1
    return bad, shortfall, len(sharp)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "quadsplit"))
    ap.add_argument("--out", default=None, help="keep meshes here (default: a temporary folder)")
    ap.add_argument("--cases", nargs="*", default=None)
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    ap.add_argument("--gmsh-timeout", type=float, default=120.0)
    ap.add_argument("--max-segments", type=int, default=6000, help="skip larger cases (Gmsh is slow)")
    ap.add_argument("--json", default=None, help="write all figures to this file")
    ap.add_argument("--reuse", action="store_true", help="reuse Gmsh meshes already judged in --out")
    a = ap.parse_args()
    cases = a.cases or sorted(glob.glob(os.path.join(SHARED, "cases", "paper", "*.poly"))) + sorted(
        glob.glob(os.path.join(SHARED, "cases", "external", "*.poly")))
    out = a.out or tempfile.mkdtemp(prefix="qs-gmsh-")
    os.makedirs(out, exist_ok=True)
    rows = []
    if a.markdown:
        print("| case | quads | min SJ | irregular | bad angles | best Gmsh | Gmsh quads | Gmsh min SJ | Gmsh irregular "
              "| Gmsh bad angles | SJ >= | irregular <= |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    else:
        print("%-32s %7s %6s %6s %4s | %-5s %7s %6s %6s %4s | %s" % ("case", "quads", "SJmin", "irr%", "bad", "gmsh",
                                                                     "quads", "SJmin", "irr%", "bad", "verdict"))
    for poly in cases:
        name = os.path.basename(os.path.dirname(poly)) + "/" + os.path.basename(poly)[:-5]
        stem = os.path.join(out, name.replace("/", "_"))
        nseg = len(read_poly(poly)[1])
        row = {"case": name, "segments": nseg}
        r = subprocess.run([a.cli, "mesh", poly, "-o", stem + ".qs.msh", "--report", stem + ".qs.json"],
                           capture_output=True, text=True, timeout=600)
        ours = qmcheck(stem + ".qs.msh", poly, True) if r.returncode == 0 else None
        if ours:
            row["ours"] = {"quads": ours["n_quads"], "min_sj": ours["sj_min"], "irregular": ours["irregular_fraction"],
                           "valid": ours["valid"], "bad_angles": angle_check(stem + ".qs.msh", poly)}
        best = None
        if nseg <= a.max_segments:
            for algo in (6, 8):
                target = "%s.gmsh%d.msh" % (stem, algo)
                if a.reuse and os.path.exists(target + ".qm.json"):  # Gmsh's result from an earlier run
                    msh, note = target, ""
                    res = json.load(open(target + ".qm.json"))
                    res["valid"] = not res["failures"]
                else:
                    msh, note = gmsh_with_timeout((poly, algo, target), a.gmsh_timeout)
                    res = qmcheck(msh, poly, False) if msh else None
                g = {"algo": algo, "note": note}
                if res:
                    g.update({"quads": res["n_quads"], "min_sj": res["sj_min"],
                              "irregular": res["irregular_fraction"], "valid": res["valid"]})
                    if res["valid"]:
                        g["bad_angles"] = angle_check(msh, poly)
                row.setdefault("gmsh", []).append(g)
                if res and res["valid"] and (best is None or g["min_sj"] > best["min_sj"]):
                    best = g
        row["best_gmsh"] = best
        rows.append(row)
        o = row.get("ours")
        fmt = lambda v, p="%.3f": "-" if v is None else p % v
        sj_ok = irr_ok = None
        if o and best:
            sj_ok = o["min_sj"] >= best["min_sj"] - 1e-9
            irr_ok = o["irregular"] <= best["irregular"] + 1e-9
        elif o and o["valid"]:
            sj_ok = irr_ok = True  # no valid Gmsh mesh to beat
        row["sj_ok"], row["irr_ok"] = sj_ok, irr_ok
        ob = o["bad_angles"][0] if o else None
        gb = best["bad_angles"][0] if best else None
        gname = ("alg %d" % best["algo"]) if best else ("none" if nseg <= a.max_segments else "skipped")
        yn = lambda v: "-" if v is None else ("yes" if v else "**no**")
        if a.markdown:
            print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, fmt(o and o["quads"], "%d"), fmt(o and o["min_sj"]), fmt(o and 100 * o["irregular"], "%.1f %%"),
                fmt(ob, "%d"), gname, fmt(best and best["quads"], "%d"), fmt(best and best["min_sj"]),
                fmt(best and 100 * best["irregular"], "%.1f %%"), fmt(gb, "%d"), yn(sj_ok), yn(irr_ok)))
        else:
            print("%-32s %7s %6s %6s %4s | %-5s %7s %6s %6s %4s | SJ %s irr %s" % (
                name, fmt(o and o["quads"], "%d"), fmt(o and o["min_sj"]), fmt(o and 100 * o["irregular"], "%.1f"),
                fmt(ob, "%d"), gname, fmt(best and best["quads"], "%d"), fmt(best and best["min_sj"]),
                fmt(best and 100 * best["irregular"], "%.1f"), fmt(gb, "%d"), yn(sj_ok), yn(irr_ok)), flush=True)
    both = sum(1 for r in rows if r["sj_ok"] and r["irr_ok"])
    print("\n%d of %d cases: min SJ >= best valid Gmsh and irregular share <= its" % (both, len(rows)))
    if a.json:
        json.dump(rows, open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
