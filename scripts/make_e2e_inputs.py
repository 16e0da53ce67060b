#!/usr/bin/python3
"""Write the end-to-end test inputs tests/data/e2e/*.poly.

Each input is a fixed-boundary domain: every vertex is a boundary node and
every segment one boundary edge. Outer loops are counter-clockwise, holes
clockwise; segment markers are 1 for the outer loop, 2, 3, ... for the holes
and 10 for leaders. Every file is checked before it is written: loops simple
and apart from each other (exact rational arithmetic), total edge count even.

Usage: /usr/bin/python3 scripts/make_e2e_inputs.py [OUTPUT_DIR]
"""
import math
import os
import sys
from fractions import Fraction

LEADER_MARKER = 10


# ---- building blocks --------------------------------------------------------

def segment(a, b, pieces):
    """Points from a (included) to b (excluded) in `pieces` equal steps."""
    return [(a[0] + (b[0] - a[0]) * i / pieces, a[1] + (b[1] - a[1]) * i / pieces) for i in range(pieces)]


def polyline(corners, spacing):
    """Closed polygon through `corners`, each side split into steps of about `spacing`."""
    points = []
    for k, a in enumerate(corners):
        b = corners[(k + 1) % len(corners)]
        points += segment(a, b, max(1, round(math.dist(a, b) / spacing)))
    return points


def circle(cx, cy, r, n, phase=0.0):
    return [(cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n))
            for k in range(n)]


def graded(a, b, pieces, ratio):
    """Points from a (included) to b (excluded), each step `ratio` times the previous."""
    total = (ratio ** pieces - 1) / (ratio - 1)
    points, t = [], 0.0
    for i in range(pieces):
        points.append((a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t))
        t += ratio ** i / total
    return points


def signed_area(loop):
    return 0.5 * sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(loop, loop[1:] + loop[:1]))


def oriented(loop, ccw):
    return loop if (signed_area(loop) > 0) == ccw else loop[::-1]


# ---- the cases --------------------------------------------------------------

def square():
    return dict(description="unit square, 10 edges per side",
                loops=[polyline([(0, 0), (1, 0), (1, 1), (0, 1)], 0.1)])


def l_bracket():
    return dict(description="L-shaped bracket (2 x 2 minus a 1 x 1 corner), spacing 0.1",
                loops=[polyline([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)], 0.1)])


def rect_rect_hole():
    return dict(description="4 x 2 rectangle with a centred 1 x 1 square hole, spacing 0.1",
                loops=[polyline([(0, 0), (4, 0), (4, 2), (0, 2)], 0.1),
                       polyline([(1.5, 0.5), (2.5, 0.5), (2.5, 1.5), (1.5, 1.5)], 0.1)],
                hole_points=[(2.0, 1.0)])


def circle_eccentric_hole():
    return dict(description="unit circle (64 edges) with a radius-0.3 circular hole off centre at (0.35, 0) (20 edges)",
                loops=[circle(0, 0, 1.0, 64), circle(0.35, 0, 0.3, 20)],
                hole_points=[(0.35, 0.0)])


def square_two_holes():
    diamond = [(1.7, 1.0), (1.4, 1.3), (1.1, 1.0), (1.4, 0.7)]
    return dict(description="2 x 2 square (spacing 0.1) with a round hole (r 0.3, 20 edges) and a diamond hole (16 edges)",
                loops=[polyline([(0, 0), (2, 0), (2, 2), (0, 2)], 0.1), circle(0.6, 1.0, 0.3, 20),
                       polyline(diamond, 0.1)],
                hole_points=[(0.6, 1.0), (1.4, 1.0)])


def comb():
    # Base 11 x 3 with six teeth 1 wide and 6 tall: five slots 1 cell wide, 6 deep.
    corners = [(0, 0), (11, 0), (11, 9)]
    for slot in range(5):
        x = 10 - 2 * slot
        corners += [(x, 9), (x, 3), (x - 1, 3), (x - 1, 9)]
    corners += [(0, 9)]
    return dict(description="comb: 11 x 3 base with 6 teeth, 5 slots each 1 cell wide and 6 deep, unit spacing",
                loops=[polyline(corners, 1.0)])


def square_leader():
    leader = [(0.5, 0.1 * k) for k in range(5)]  # starts on the boundary node (0.5, 0)
    return dict(description="unit square (10 edges per side) with a leader of 4 edges from the boundary node (0.5, 0) up to (0.5, 0.4)",
                loops=[polyline([(0, 0), (1, 0), (1, 1), (0, 1)], 0.1)],
                leaders=[leader])


def graded_square():
    # Bottom and left sides grow from the corner (0, 0) with ratio 1.15; the
    # far sides are uniform at about the largest graded step.
    bottom = graded((0, 0), (1, 0), 20, 1.15)
    left = [(0.0, 1.0)] + graded((0, 0), (0, 1), 20, 1.15)[1:][::-1]  # (0, 1) down to just above (0, 0)
    return dict(description="unit square graded from the corner (0, 0): 20 edges with ratio 1.15 on the two sides there, 7 uniform on the others",
                loops=[bottom + segment((1, 0), (1, 1), 7) + segment((1, 1), (0, 1), 7) + left])


def thin_channel():
    return dict(description="thin channel 20 x 1 (aspect 20), spacing 0.25",
                loops=[polyline([(0, 0), (20, 0), (20, 1), (0, 1)], 0.25)])


def spiky_star():
    spikes, tip = 5, math.radians(20)
    beta = math.pi / spikes
    t = math.tan(tip / 2)
    inner = t / (math.sin(beta) + t * math.cos(beta))  # valley radius giving a 20-degree tip
    corners = []
    for k in range(spikes):
        a = 2 * math.pi * k / spikes + math.pi / 2
        corners += [(math.cos(a), math.sin(a)), (inner * math.cos(a + beta), inner * math.sin(a + beta))]
    return dict(description="five-pointed star with 20-degree spikes (tip radius 1), each side 8 edges",
                loops=[[p for k, a in enumerate(corners) for p in segment(a, corners[(k + 1) % len(corners)], 8)]])


CASES = [square, l_bracket, rect_rect_hole, circle_eccentric_hole, square_two_holes, comb, square_leader,
         graded_square, thin_channel, spiky_star]


# ---- validation (exact) -----------------------------------------------------

def orient(a, b, c):
    d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (d > 0) - (d < 0)


def on_segment(p, a, b):
    return orient(a, b, p) == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and \
        min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


def intersect(a, b, c, d):
    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return on_segment(c, a, b) or on_segment(d, a, b) or on_segment(a, c, d) or on_segment(b, c, d)


def check_loops(name, loops):
    """Raise if two loop edges meet anywhere but at the node they share."""
    edges = []
    for l, loop in enumerate(loops):
        exact = [(Fraction(x), Fraction(y)) for x, y in loop]
        edges += [(l, k, len(loop), exact[k], exact[(k + 1) % len(loop)]) for k in range(len(loop))]
    for i, (l, k, n, a, b) in enumerate(edges):
        for m, j, _, c, d in edges[i + 1:]:
            if max(min(a[0], b[0]), min(c[0], d[0])) > min(max(a[0], b[0]), max(c[0], d[0])) or \
               max(min(a[1], b[1]), min(c[1], d[1])) > min(max(a[1], b[1]), max(c[1], d[1])):
                continue
            if l == m and (j == (k + 1) % n or k == (j + 1) % n):
                p, q, r = (a, b, d) if j == (k + 1) % n else (c, d, b)
                if orient(p, q, r) == 0 and (on_segment(r, p, q) or on_segment(p, q, r)):
                    raise ValueError(f"{name}: loop {l} folds back at edges {k}, {j}")
            elif intersect(a, b, c, d):
                raise ValueError(f"{name}: loop {l} edge {k} meets loop {m} edge {j}")


# ---- output -----------------------------------------------------------------

def poly_text(name, case):
    loops = [oriented(loop, ccw=(i == 0)) for i, loop in enumerate(case["loops"])]
    leaders = case.get("leaders", [])
    check_loops(name, loops)
    counts = [len(loop) for loop in loops]
    if sum(counts) % 2:
        raise ValueError(f"{name}: odd boundary edge count {sum(counts)}")
    index, vertices, segments = {}, [], []

    def vertex(p):
        if p not in index:
            index[p] = len(vertices) + 1
            vertices.append(p)
        return index[p]

    for marker, loop in enumerate(loops, start=1):
        for k, p in enumerate(loop):
            segments.append((vertex(p), vertex(loop[(k + 1) % len(loop)]), marker))
    for chain in leaders:
        for p, q in zip(chain, chain[1:]):
            segments.append((vertex(p), vertex(q), LEADER_MARKER))
    lines = [f"# case: {name}", f"# {case['description']}",
             "# generated by scripts/make_e2e_inputs.py (fixed boundary: every vertex a node, every segment one edge)",
             f"# loops (outer first): edge counts {counts}, total boundary edges {sum(counts)} (even)"]
    if leaders:
        lines.append(f"# leaders (marker {LEADER_MARKER}): edge counts {[len(c) - 1 for c in leaders]}")
    lines.append(f"{len(vertices)} 2 0 0")
    lines += [f"{i} {x!r} {y!r}" for i, (x, y) in enumerate(vertices, start=1)]
    lines.append(f"{len(segments)} 1")
    lines += [f"{i} {a} {b} {m}" for i, (a, b, m) in enumerate(segments, start=1)]
    holes = case.get("hole_points", [])
    lines.append(f"{len(holes)}")
    lines += [f"{i} {x!r} {y!r}" for i, (x, y) in enumerate(holes, start=1)]
    return "\n".join(lines) + "\n", sum(counts)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "tests", "data", "e2e")
    os.makedirs(out_dir, exist_ok=True)
    for make in CASES:
        text, edges = poly_text(make.__name__, make())
        with open(os.path.join(out_dir, make.__name__ + ".poly"), "w") as f:
            f.write(text)
        print(f"{make.__name__}.poly: {edges} boundary edges")


if __name__ == "__main__":
    main()
