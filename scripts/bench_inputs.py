"""Fixed-boundary input domains of the scale series (scripts/bench-scale.py).

Every vertex of a generated .poly is a boundary node and every segment one
boundary edge; outer loops are counter-clockwise, holes clockwise. The
boundary spacing h is chosen from the target quad count as sqrt(area /
target), so a uniform quad mesh of the domain has about `target` quads
(the airfoil's spacing is widened by sqrt(1.4) for its finer airfoil edges).

    square     unit square, n = round(sqrt(target)) edges per side (exactly n^2 quads when structured)
    two_holes  3 x 2 rectangle with a round hole (r 0.45 at (0.85, 1)) and an equilateral
               triangular hole (circumradius 0.5 at (2.15, 1)), uniform spacing
    airfoil    NACA 2412 (chord 1, closed trailing edge) in the box [-1, 2] x [-1, 1],
               spacing h on the box and h / 2 on the airfoil
"""
import math

SHAPES = ("square", "two_holes", "airfoil")


def _segment(a, b, pieces):
    """Points from a (included) to b (excluded) in `pieces` equal steps."""
    return [(a[0] + (b[0] - a[0]) * i / pieces, a[1] + (b[1] - a[1]) * i / pieces) for i in range(pieces)]


def _polygon(corners, pieces_per_side):
    points = []
    for k, a in enumerate(corners):
        points += _segment(a, corners[(k + 1) % len(corners)], pieces_per_side[k])
    return points


def _pieces(corners, spacing):
    return [max(1, round(math.dist(a, corners[(k + 1) % len(corners)]) / spacing)) for k, a in enumerate(corners)]


def _circle(cx, cy, r, n):
    return [(cx + r * math.cos(2 * math.pi * k / n), cy + r * math.sin(2 * math.pi * k / n)) for k in range(n)]


def _signed_area(loop):
    return 0.5 * sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(loop, loop[1:] + loop[:1]))


def _oriented(loop, ccw):
    return loop if (_signed_area(loop) > 0) == ccw else loop[::-1]


def _resample(curve, pieces):
    """`pieces` points at equal arc length along the closed polyline `curve`, starting at curve[0]."""
    closed = curve + [curve[0]]
    lengths = [math.dist(p, q) for p, q in zip(closed, closed[1:])]
    total = sum(lengths)
    out, k, walked = [], 0, 0.0
    for i in range(pieces):
        s = total * i / pieces
        while walked + lengths[k] < s:
            walked += lengths[k]
            k += 1
        t = (s - walked) / lengths[k] if lengths[k] > 0 else 0.0
        p, q = closed[k], closed[k + 1]
        out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def naca4(code="2412", samples=2000):
    """Closed outline of a NACA 4-digit airfoil (chord 1, sharp trailing edge), from the trailing edge
    over the upper surface to the leading edge and back along the lower surface."""
    m, p, t = int(code[0]) / 100, int(code[1]) / 10, int(code[2:]) / 100

    def surfaces(x):
        yt = 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x ** 2 + 0.2843 * x ** 3 - 0.1036 * x ** 4)
        if m == 0:
            yc, slope = 0.0, 0.0
        elif x < p:
            yc, slope = m / p ** 2 * (2 * p * x - x * x), 2 * m / p ** 2 * (p - x)
        else:
            yc, slope = m / (1 - p) ** 2 * (1 - 2 * p + 2 * p * x - x * x), 2 * m / (1 - p) ** 2 * (p - x)
        th = math.atan(slope)
        return (x - yt * math.sin(th), yc + yt * math.cos(th)), (x + yt * math.sin(th), yc - yt * math.cos(th)), yc

    xs = [(1 - math.cos(math.pi * i / samples)) / 2 for i in range(samples + 1)]  # 0 .. 1, dense at both ends
    upper = [surfaces(x)[0] for x in reversed(xs)]  # trailing edge -> leading edge
    lower = [surfaces(x)[1] for x in xs[1:-1]]      # leading edge -> trailing edge (both ends excluded)
    return upper + lower, surfaces(0.3)[2]


def domain(shape, target):
    """dict(loops=[outer, holes...], hole_points=[...], description=...) for about `target` quads."""
    if shape == "square":
        n = max(2, round(math.sqrt(target)))
        return dict(loops=[_polygon([(0, 0), (1, 0), (1, 1), (0, 1)], [n] * 4)], hole_points=[],
                    description=f"unit square, {n} edges per side")
    if shape == "two_holes":
        area = 6 - math.pi * 0.45 ** 2 - 3 * math.sqrt(3) / 4 * 0.5 ** 2
        h = math.sqrt(area / target)
        box = [(0, 0), (3, 0), (3, 2), (0, 2)]
        pieces = _pieces(box, h)
        circle = _circle(0.85, 1.0, 0.45, max(6, round(2 * math.pi * 0.45 / h)))
        tri = [(2.15 + 0.5 * math.cos(math.pi / 2 + 2 * math.pi * k / 3), 1.0 + 0.5 * math.sin(math.pi / 2 + 2 * math.pi * k / 3))
               for k in range(3)]
        tri_loop = _polygon(tri, _pieces(tri, h))
        if (sum(pieces) + len(circle) + len(tri_loop)) % 2:
            pieces[0] += 1
        return dict(loops=[_polygon(box, pieces), _oriented(circle, False), _oriented(tri_loop, False)],
                    hole_points=[(0.85, 1.0), (2.15, 1.0)],
                    description="3 x 2 rectangle with a round hole (r 0.45) and a triangular hole (circumradius 0.5), "
                                f"uniform spacing {h:.3g}")
    if shape == "airfoil":
        outline, camber_03 = naca4("2412")
        area = 6 - 0.0822  # box minus the airfoil (NACA xx12: about 0.0822 of the chord squared)
        h = math.sqrt(1.4 * area / target)  # the finer airfoil adds about 40 % to area / h^2
        box = [(-1, -1), (2, -1), (2, 1), (-1, 1)]
        pieces = _pieces(box, h)
        perimeter = sum(math.dist(p, q) for p, q in zip(outline, outline[1:] + outline[:1]))
        foil = _resample(outline, max(8, round(perimeter / (h / 2))))
        if (sum(pieces) + len(foil)) % 2:
            pieces[0] += 1
        return dict(loops=[_polygon(box, pieces), _oriented(foil, False)], hole_points=[(0.3, camber_03)],
                    description=f"NACA 2412 (chord 1) in the box [-1, 2] x [-1, 1], spacing {h:.3g} on the box, "
                                f"{h / 2:.3g} on the airfoil")
    raise ValueError(f"unknown shape {shape!r}; expected one of {SHAPES}")


def write_poly(path, d, title):
    loops = d["loops"]
    n = sum(len(loop) for loop in loops)
    lines = [f"# {title}", f"# {d['description']}",
             "# generated by scripts/bench_inputs.py (fixed boundary: every vertex a node, every segment one edge)",
             f"# loops (outer first): edge counts {[len(loop) for loop in loops]}, total boundary edges {n}",
             f"{n} 2 0 1"]
    segments, index = [], 1
    for marker, loop in enumerate(loops, start=1):
        first = index
        for k, (x, y) in enumerate(loop):
            lines.append(f"{index} {x!r} {y!r} {marker}")
            segments.append((index, first + (k + 1) % len(loop), marker))
            index += 1
    lines.append(f"{len(segments)} 1")
    lines += [f"{i} {a} {b} {m}" for i, (a, b, m) in enumerate(segments, start=1)]
    lines.append(str(len(d["hole_points"])))
    lines += [f"{i} {x!r} {y!r}" for i, (x, y) in enumerate(d["hole_points"], start=1)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return n
