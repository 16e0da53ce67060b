#!/usr/bin/python3
"""Second-opinion robustness probe: domains built here (not by the stress
generator of tests/stress), meshed by the CLI and judged by the independent
checker ../shared/tools/qmcheck.py.

    scripts/adversarial-probe.py [--cli build/quadsplit] [--out DIR] [--only NAME ...]

Each domain is written as a Triangle .poly file to DIR/cases, meshed with
`CLI CASE -o DIR/NAME.msh --threads 1` under a 300 s timeout and judged with
`qmcheck.py --require-ccw`. A domain that is invalid by construction (an odd
boundary edge count, touching segments) must be refused with exit 2 and a
message; every other one must give exit 0 and a PASS.

Offset domains (coordinates near 10^6) are judged on their raw coordinates,
as a user's checker will judge them: qmcheck's shoelace areas in float64 round
the products x*y ~ 10^12 to 1.2e-4, so valid quads of area ~1e-4 can come out
non-positive; the mesher's float-judge stage (src/check/float_judge.*) nudges
free nodes until they do not, where the free nodes allow. A second line gives
the verdict on a copy of mesh and domain shifted back by the offset (exact in
binary floating point): the mesh's validity without the checker's rounding.

A developer tool, not part of ctest: ../shared is not in users' clones.
"""
import argparse
import math
import os
import random
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
QMCHECK = os.path.join(ROOT, "..", "shared", "tools", "qmcheck.py")


# ---------------------------------------------------------------- shapes
def ccw(loop):
    area = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(loop, loop[1:] + loop[:1]))
    return loop if area > 0 else loop[::-1]


def cw(loop):
    return ccw(loop)[::-1]


def circle(cx, cy, r, n):
    return [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n)) for i in range(n)]


def rect(x0, y0, x1, y1, nx=1, ny=1):
    loop = [(x0 + (x1 - x0) * i / nx, y0) for i in range(nx)]
    loop += [(x1, y0 + (y1 - y0) * i / ny) for i in range(ny)]
    loop += [(x1 - (x1 - x0) * i / nx, y1) for i in range(nx)]
    loop += [(x0, y1 - (y1 - y0) * i / ny) for i in range(ny)]
    return loop


def comb(teeth, width, depth):
    """Unit square with `teeth` notches `width` wide cut `depth` deep from the top."""
    loop = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]
    for i in reversed(range(teeth)):
        x = (i + 0.5) / teeth
        loop += [(x + width / 2, 1.0), (x + width / 2, 1.0 - depth), (x - width / 2, 1.0 - depth), (x - width / 2, 1.0)]
    return loop + [(0.0, 1.0)]


def koch(level):
    pts = [(0.0, 0.0), (0.5, math.sqrt(3) / 2), (1.0, 0.0)]
    for _ in range(level):
        nxt = []
        for a, b in zip(pts, pts[1:] + pts[:1]):
            dx, dy = (b[0] - a[0]) / 3, (b[1] - a[1]) / 3
            p1, p2 = (a[0] + dx, a[1] + dy), (a[0] + 2 * dx, a[1] + 2 * dy)
            turn = math.atan2(dy, dx) + math.pi / 3
            tip = (p1[0] + math.hypot(dx, dy) * math.cos(turn), p1[1] + math.hypot(dx, dy) * math.sin(turn))
            nxt += [a, p1, tip, p2]
        pts = nxt
    return ccw(pts)


def star(points, r_in, r_out):
    return [((r_out if i % 2 == 0 else r_in) * math.cos(math.pi * i / points),
             (r_out if i % 2 == 0 else r_in) * math.sin(math.pi * i / points)) for i in range(2 * points)]


def hole_grid(n, gap, sides=8):
    loops, holes = [rect(0, 0, 1, 1, 8 * n, 8 * n)], []
    h = 1.0 / n
    for i in range(n):
        for j in range(n):
            c = ((i + 0.5) * h, (j + 0.5) * h)
            loops.append(cw(circle(c[0], c[1], h / 2 - gap, sides)))
            holes.append(c)
    return loops, holes


def spiral(turns, width, steps):
    inner, outer = [], []
    for i in range(steps + 1):
        t = turns * 2 * math.pi * i / steps
        r = 1 + 0.1 * t
        inner.append((r * math.cos(t), r * math.sin(t)))
        outer.append(((r + width) * math.cos(t), (r + width) * math.sin(t)))
    return ccw(outer + inner[::-1])


def random_star(n, noise, seed):
    rng = random.Random(seed)
    radii = [1 + noise * rng.random() for _ in range(n)]
    return [(r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n)) for i, r in enumerate(radii)]


def domains():
    """(name, loops, hole points, offset, valid) for every probe domain."""
    rng = random.Random(7)
    collinear = [(i / 500, 1e-12 * rng.uniform(-1, 1)) for i in range(1, 499)]
    yield "comb_200_notches_1e-4", [comb(200, 1e-4, 0.8)], [], (0, 0), True
    yield "comb_50_offset_1e6", [comb(50, 1e-3, 0.5)], [], (1e6, -2e6), True
    yield "koch_level4", [koch(4)], [], (0, 0), True
    yield "koch_level5_scaled_1e-8", [[(x * 1e-8, y * 1e-8) for x, y in koch(5)]], [], (0, 0), True
    yield "koch_level4_offset_1e6", [koch(4)], [], (1e6, 1e6), True
    yield "star_12_spikes", [star(12, 0.3, 1.0)], [], (0, 0), True
    yield "spike_1_degree", [[(0, 0), (1, 0), (1, 0.5 - 0.0087), (2, 0.5), (1, 0.5 + 0.0087), (1, 1), (0.5, 1), (0, 1)]], [], (0, 0), True
    loops, holes = hole_grid(20, 1e-6)
    yield "holes_400_gap_1e-6", loops, holes, (0, 0), True
    loops, holes = hole_grid(32, 1e-3)
    yield "holes_1024_gap_1e-3", loops, holes, (0, 0), True
    yield "random_star_3000", [random_star(3000, 0.3, 5)], [], (0, 0), True
    yield "near_collinear_1e-12", [[(0, 0)] + collinear + [(1, 0), (1, 1), (0, 1)]], [], (0, 0), True
    yield "edge_ratio_1e4", [[(i * 1e-4, 0) for i in range(100)] + [(1, 0), (1, 1), (0.5, 1), (0, 1)]], [], (0, 0), True
    yield "hole_near_side_1e-5", [rect(0, 0, 1, 1, 10, 10), cw(rect(0.23, 1e-5, 0.77, 0.5, 7, 5))], [(0.5, 0.25)], (0, 0), True
    yield "circles_gap_1e-6", [rect(-2, -2, 2, 2, 16, 16), cw(circle(-0.5 - 5e-7, 0, 0.5, 48)), cw(circle(0.5 + 5e-7, 0, 0.5, 40))], [(-0.5, 0), (0.5, 0)], (0, 0), True
    yield "spiral_channel", [spiral(3, 0.02, 600)], [], (0, 0), True
    yield "channel_aspect_1e4", [rect(0, 0, 1, 1e-4, 1000, 1)], [], (0, 0), True
    yield "thin_v_notch", [[(0, 0), (1, 0), (1, 1), (0.501, 1), (0.5, 0.5), (0.5, 1), (0.25, 1), (0, 1)]], [], (0, 0), True
    # Session 7: families whose raw float64 judgement hits qmcheck's tolerances.
    g = 1e-9
    yield "holes_gap_1e-9_aligned", [rect(0, 0, 1, 1, 8, 8), cw(rect(0.2, 0.3, 0.5 - g / 2, 0.7, 3, 4)),
                                     cw(rect(0.5 + g / 2, 0.3, 0.8, 0.7, 3, 4))], [(0.3, 0.5), (0.7, 0.5)], (0, 0), True
    yield "holes_gap_1e-9_staggered", [rect(0, 0, 1, 1, 8, 8), cw(rect(0.2, 0.3, 0.5 - g / 2, 0.7, 3, 4)),
                                       cw(rect(0.5 + g / 2, 0.35, 0.8, 0.75, 3, 4))], [(0.3, 0.5), (0.7, 0.5)], (0, 0), True
    yield "circles_gap_1e-9", [rect(-2, -2, 2, 2, 16, 16), cw(circle(-0.5 - 2e-9, 0, 0.5, 48)),
                               cw(circle(0.5 + 2e-9, 0, 0.5, 40))], [(-0.5, 0), (0.5, 0)], (0, 0), True
    yield "coastline_3000_offset_1e6", [random_star(3000, 0.05, 11)], [], (1e6, 1e6), True
    yield "coastline_1000_offset_1e6", [random_star(1000, 0.2, 12)], [], (-1e6, 2e6), True
    w = 1e-6
    yield "slit_1e-6_offset_1e6", [[(0, 0), (1, 0), (1, 1), (0.5 + w / 2, 1), (0.5 + w / 2, 0.3), (0.5 - w / 2, 0.3),
                                    (0.5 - w / 2, 1), (0, 1)]], [], (1e6, 1e6), True
    yield "channel_1e-4_offset_1e6", [rect(0, 0, 1, 1e-4, 1000, 1)], [], (1e6, -1e6), True
    yield "koch_level4_scale_1e8_offset", [[(x * 1e8, y * 1e8) for x, y in koch(4)]], [], (1e6, 1e6), True
    yield "comb_30_scale_1e8_offset_1e14", [[(x * 1e8, y * 1e8) for x, y in comb(30, 4e-3, 0.5)]], [], (1e14, 1e14), True
    yield "invalid_odd_edges", [[(0, 0), (1, 0), (1, 1), (0.5, 1.2), (0, 1)]], [], (0, 0), False
    yield "invalid_touching", [[(0, 0), (1, 0), (1, 1), (0.5, 1), (0.5, 0.5), (0.501, 1), (0, 1), (0, 0.5)]], [], (0, 0), False


def write_poly(path, loops, holes, offset):
    pts, segs = [], []
    for loop in loops:
        base = len(pts)
        pts += [(x + offset[0], y + offset[1]) for x, y in loop]
        segs += [(base + i, base + (i + 1) % len(loop)) for i in range(len(loop))]
    with open(path, "w") as f:
        f.write(f"{len(pts)} 2 0 0\n")
        f.writelines(f"{i + 1} {x!r} {y!r}\n" for i, (x, y) in enumerate(pts))
        f.write(f"{len(segs)} 0\n")
        f.writelines(f"{i + 1} {a + 1} {b + 1}\n" for i, (a, b) in enumerate(segs))
        f.write(f"{len(holes)}\n")
        f.writelines(f"{i + 1} {x + offset[0]!r} {y + offset[1]!r}\n" for i, (x, y) in enumerate(holes))


def shifted_copy(msh, poly, loops, holes, offset):
    """Mesh and domain moved back by `offset` (exact), for the checker."""
    import meshio
    m = meshio.read(msh)
    m.points[:, 0] -= offset[0]
    m.points[:, 1] -= offset[1]
    out_msh = msh[:-4] + ".shifted.vtu"
    meshio.write(out_msh, meshio.Mesh(m.points, [c for c in m.cells if c.type == "quad"]))
    out_poly = poly[:-5] + ".shifted.poly"
    # The domain as written (x + offset, rounded), shifted back exactly like the mesh.
    raw = [[(x + offset[0] - offset[0], y + offset[1] - offset[1]) for x, y in loop] for loop in loops]
    write_poly(out_poly, raw, holes, (0.0, 0.0))
    return out_msh, out_poly


def judge(msh, poly):
    """(passed, summary line and failures) of qmcheck on mesh and domain as they are."""
    check = subprocess.run([sys.executable, QMCHECK, msh, "--poly", poly, "--require-ccw"], capture_output=True,
                           text=True)
    lines = check.stdout.strip().splitlines() or ["(no output)"]
    return check.returncode == 0, lines[0] + "".join(f"\n{'':28s} {m.strip()}" for m in lines[1:] if "FAIL:" in m)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "quadsplit"))
    ap.add_argument("--out", default="/tmp/quadsplit-probe")
    ap.add_argument("--only", nargs="*", default=None)
    args = ap.parse_args()
    if not os.path.exists(QMCHECK):
        print(f"no {QMCHECK}: nothing to judge with")
        return 0
    os.makedirs(os.path.join(args.out, "cases"), exist_ok=True)
    failures = 0
    for name, loops, holes, offset, valid in domains():
        if args.only and name not in args.only:
            continue
        poly = os.path.join(args.out, "cases", name + ".poly")
        msh = os.path.join(args.out, name + ".msh")
        write_poly(poly, loops, holes, offset)
        if os.path.exists(msh):
            os.remove(msh)
        try:
            run = subprocess.run([args.cli, poly, "-o", msh, "--threads", "1"], capture_output=True, text=True,
                                 timeout=300)
            rc, said = run.returncode, (run.stderr.strip() or run.stdout.strip()).splitlines()[-1:]
        except subprocess.TimeoutExpired:
            rc, said = "timeout", []
        if not valid:
            ok = rc == 2 and not os.path.exists(msh)
            verdict = "refused" if ok else f"NOT REFUSED (exit {rc})"
        elif rc != 0:
            ok, verdict = False, f"FAILED (exit {rc}) {' '.join(said)}"
        else:
            ok, verdict = judge(msh, poly)
            if offset != (0, 0):
                shifted_ok, shifted = judge(*shifted_copy(msh, poly, loops, holes, offset))
                verdict += f"\n{'  (shifted back)':28s} {shifted}"
        failures += not ok
        print(f"{name:28s} {verdict}", flush=True)
    print(f"{failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
