#!/usr/bin/python3
"""Mesh a fixed-boundary .poly into quads with Gmsh (python3-gmsh, one thread) and print a JSON summary.

    /usr/bin/python3 scripts/gmsh_quad_mesh.py IN.poly --algorithm 8 [-o OUT.msh]

The boundary is kept exactly: one Gmsh line per .poly segment, each line transfinite with 2 nodes (no
node added on it), point sizes = mean length of the point's two segments, with Mesh.MeshSizeFromPoints
and Mesh.MeshSizeExtendFromBoundary, Mesh.CrossFieldClosestPoint = 0 (see below). Recombination: Mesh.RecombineAll = 1 with Blossom
(Mesh.RecombinationAlgorithm = 1). Only gmsh.model.mesh.generate(2) is timed (wall and CPU time of this
process). The summary says how many quads and triangles came out and whether any node was added on the
boundary. Used by scripts/bench-scale.py; the caller applies the timeout.
"""
import argparse
import json
import math
import resource
import sys
import time

import gmsh


def read_poly(path):
    """(points {id: (x, y)}, segments [(a, b)]) of a Triangle .poly file."""
    with open(path) as f:
        rows = [line.split("#", 1)[0].split() for line in f]
    rows = [r for r in rows if r]
    n = int(rows[0][0])
    points = {int(r[0]): (float(r[1]), float(r[2])) for r in rows[1:1 + n]}
    m = int(rows[1 + n][0])
    segments = [(int(r[1]), int(r[2])) for r in rows[2 + n:2 + n + m]]
    return points, segments


def loops_of(points, segments):
    """Closed chains of segments as lists of segment indices, outer (largest |area|) first."""
    at = {}
    for i, (a, b) in enumerate(segments):
        at.setdefault(a, []).append(i)
        at.setdefault(b, []).append(i)
    if any(len(v) != 2 for v in at.values()):
        raise SystemExit("gmsh_quad_mesh.py: every vertex must be on exactly two segments (closed loops only)")
    used, loops = set(), []
    for start in range(len(segments)):
        if start in used:
            continue
        loop, seg, node = [], start, segments[start][0]
        while seg not in used:
            used.add(seg)
            a, b = segments[seg]
            loop.append((seg, node == a))  # (segment, traversed forwards)
            node = b if node == a else a
            seg = at[node][0] if at[node][0] != seg else at[node][1]
        loops.append(loop)

    def area(loop):
        pts = [points[segments[s][0] if fwd else segments[s][1]] for s, fwd in loop]
        return abs(sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(pts, pts[1:] + pts[:1]))) / 2

    return sorted(loops, key=area, reverse=True)


def peak_memory_bytes():
    """VmHWM of this process image (ru_maxrss can include the parent's memory at fork time)."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("poly")
    ap.add_argument("--algorithm", type=int, default=8, help="Mesh.Algorithm (8 Frontal-Delaunay for quads, 6 Frontal-Delaunay)")
    ap.add_argument("-o", "--output", help="write the mesh (MSH 4.1) here; not timed")
    args = ap.parse_args()
    points, segments = read_poly(args.poly)
    loops = loops_of(points, segments)
    lengths = {}
    for a, b in segments:
        d = math.dist(points[a], points[b])
        lengths.setdefault(a, []).append(d)
        lengths.setdefault(b, []).append(d)

    gmsh.initialize(["gmsh"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.option.setNumber("Mesh.MaxNumThreads2D", 1)
    gmsh.option.setNumber("Mesh.Algorithm", args.algorithm)
    gmsh.option.setNumber("Mesh.RecombineAll", 1)
    gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 1)  # Blossom
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 1)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 1)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    # Debian's libgmsh 4.8.4 crashes in backgroundMesh::getAngle (MElementOctree::find) with Algorithm 8
    # and the default Mesh.CrossFieldClosestPoint = 1; 0 computes the cross field without that look-up.
    gmsh.option.setNumber("Mesh.CrossFieldClosestPoint", 0)
    gmsh.model.add("domain")
    geo = gmsh.model.geo
    tag = {i: geo.addPoint(x, y, 0.0, sum(lengths[i]) / len(lengths[i])) for i, (x, y) in points.items()}
    line = [geo.addLine(tag[a], tag[b]) for a, b in segments]
    curve_loops = [geo.addCurveLoop([line[s] if fwd else -line[s] for s, fwd in loop]) for loop in loops]
    geo.addPlaneSurface(curve_loops)
    geo.synchronize()
    for ln in line:
        gmsh.model.mesh.setTransfiniteCurve(ln, 2)

    wall0, cpu0 = time.perf_counter(), time.process_time()
    gmsh.model.mesh.generate(2)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0

    types, tags, _ = gmsh.model.mesh.getElements(2)
    count = {int(t): len(e) for t, e in zip(types, tags)}
    added_on_boundary = sum(len(gmsh.model.mesh.getNodes(1, ln, includeBoundary=False)[0]) for ln in line)
    corner_nodes = {int(t) for t in gmsh.model.mesh.getNodes(0)[0]}  # the .poly vertices
    uses = {}
    for t, e in zip(types, gmsh.model.mesh.getElements(2)[2]):
        k = 4 if int(t) == 3 else 3
        for i in range(0, len(e), k):
            for j in range(k):
                edge = frozenset((int(e[i + j]), int(e[i + (j + 1) % k])))
                uses[edge] = uses.get(edge, 0) + 1
    outline = [edge for edge, n in uses.items() if n == 1]
    boundary_kept = (added_on_boundary == 0 and len(corner_nodes) == len(points) and len(outline) == len(segments)
                     and all(edge <= corner_nodes for edge in outline))
    node_tags, _, _ = gmsh.model.mesh.getNodes()
    version = gmsh.option.getString("General.Version")  # the library's (gmsh.__version__ is the wrapper's)
    if args.output:
        gmsh.write(args.output)
    gmsh.finalize()
    json.dump({"generate_s": wall, "generate_cpu_s": cpu, "quads": count.get(3, 0), "triangles": count.get(2, 0),
               "nodes": len(node_tags), "boundary_nodes_added": added_on_boundary, "boundary_kept": boundary_kept,
               "boundary_edges": len(segments),
               "peak_memory_bytes": peak_memory_bytes(),
               "gmsh_version": version}, sys.stdout)
    print()


if __name__ == "__main__":
    main()
