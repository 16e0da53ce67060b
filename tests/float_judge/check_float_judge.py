#!/usr/bin/python3
"""Checks of the float judge (src/check/float_judge.*) against numpy.

    check_float_judge.py values FLOAT_JUDGE_VALUES   # replica == numpy, bit for bit
    check_float_judge.py mesh QUADSPLIT_CLI           # offset-1e6 domains: raw output passes numpy's tests

`values`: float_judge_values prints random quads (offsets 0 .. 1e8, sizes
1e-6 .. 1e3, some folded or degenerate) with the replica's area and corner
scaled Jacobians; they must equal, bit for bit, what the expressions of a
numpy checker (qmcheck.py) give for the same quads as one (n, 4, 2) array.

`mesh`: domains at coordinates near 10^6 whose small quads a raw float64
shoelace cannot resolve are meshed by the CLI; the .msh (ASCII) read by
meshio must hold the binary .msh's coordinates exactly, every quad must have
a positive numpy area and positive numpy scaled Jacobians on the raw
coordinates, the report must show the float-judge stage moved nodes (else
the domain does not test the repair), and --threads 1 and 2 must give
byte-identical files.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np


def numpy_quad_values(P):
    """qmcheck's expressions on an (n, 4, 2) array: area (n,), corner SJ (n, 4)."""
    e1 = np.roll(P, -1, axis=1) - P
    e2 = np.roll(P, 1, axis=1) - P
    cr = e1[..., 0] * e2[..., 1] - e1[..., 1] * e2[..., 0]
    l1 = np.hypot(e1[..., 0], e1[..., 1])
    l2 = np.hypot(e2[..., 0], e2[..., 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        sj_c = cr / (l1 * l2)
    sj_c = np.where(np.isfinite(sj_c), sj_c, -1.0)
    qa = 0.5 * np.sum(P[:, :, 0] * np.roll(P[:, :, 1], -1, axis=1)
                      - np.roll(P[:, :, 0], -1, axis=1) * P[:, :, 1], axis=1)
    return qa, sj_c


def check_values(exe):
    out = subprocess.run([exe, "200000", "12345"], capture_output=True, text=True, check=True).stdout
    rows = [line.split() for line in out.splitlines()]
    vals = np.array([[float.fromhex(v) for v in r[:13]] for r in rows])
    ok_cpp = np.array([int(r[13]) for r in rows], bool)
    P = vals[:, :8].reshape(-1, 4, 2)
    qa, sj = numpy_quad_values(P)
    bad_area = np.count_nonzero(qa.view(np.int64) != vals[:, 8].view(np.int64))
    bad_sj = np.count_nonzero(sj.view(np.int64) != vals[:, 9:13].view(np.int64))
    ok_np = (qa > 0) & (sj.min(axis=1) > 0)
    bad_ok = np.count_nonzero(ok_np != ok_cpp)
    nonpos = np.count_nonzero(qa <= 0)
    print(f"{len(rows)} quads: {bad_area} area, {bad_sj} corner-SJ and {bad_ok} verdict mismatches; "
          f"{nonpos} quads with numpy area <= 0, {np.count_nonzero(~ok_np)} failing")
    # The sample must contain failing and passing quads, or it proves nothing.
    if nonpos == 0 or np.count_nonzero(ok_np) == 0:
        print("FAIL: the sample does not exercise both verdicts")
        return 1
    return 0 if bad_area == 0 and bad_sj == 0 and bad_ok == 0 else 1


def comb(teeth, width, depth):
    loop = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]
    for i in reversed(range(teeth)):
        x = (i + 0.5) / teeth
        loop += [(x + width / 2, 1.0), (x + width / 2, 1.0 - depth), (x - width / 2, 1.0 - depth), (x - width / 2, 1.0)]
    return loop + [(0.0, 1.0)]


def write_poly(path, loop, offset):
    with open(path, "w") as f:
        f.write(f"{len(loop)} 2 0 0\n")
        for i, (x, y) in enumerate(loop):
            f.write(f"{i + 1} {x + offset[0]!r} {y + offset[1]!r}\n")
        f.write(f"{len(loop)} 0\n")
        for i in range(len(loop)):
            f.write(f"{i + 1} {i + 1} {(i + 1) % len(loop) + 1}\n")
        f.write("0\n")


def check_mesh(cli):
    import meshio
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, loop, offset in [("comb_30_offset_1e6", comb(30, 6e-3, 0.5), (1e6, 1e6)),
                                   ("comb_20_offset_2e6", comb(20, 8e-3, 0.3), (1e6, -2e6))]:
            poly = os.path.join(tmp, name + ".poly")
            write_poly(poly, loop, offset)
            msh, msh_b, msh_2, rep = (os.path.join(tmp, name + s) for s in (".msh", ".b.msh", ".t2.msh", ".json"))
            subprocess.run([cli, poly, "-o", msh, "--threads", "1", "--report", rep], check=True, capture_output=True)
            subprocess.run([cli, poly, "-o", msh_b, "--format", "msh41b", "--threads", "1"], check=True,
                           capture_output=True)
            subprocess.run([cli, poly, "-o", msh_2, "--threads", "2"], check=True, capture_output=True)
            m, mb = meshio.read(msh), meshio.read(msh_b)
            pts = np.asarray(m.points, float)[:, :2]
            exact = np.array_equal(pts.view(np.int64), np.asarray(mb.points, float)[:, :2].view(np.int64))
            quads = np.concatenate([c.data for c in m.cells if c.type == "quad"])
            qa, sj = numpy_quad_values(pts[quads])
            stages = json.load(open(rep))["stages"]
            judge = [s for s in stages if s["name"] == "float-judge"]
            moves = judge[0]["moves"] if judge else -1
            same = open(msh, "rb").read() == open(msh_2, "rb").read()
            print(f"{name}: {len(quads)} quads, numpy area <= 0: {np.count_nonzero(qa <= 0)}, "
                  f"corner SJ <= 0: {np.count_nonzero(sj.min(axis=1) <= 0)}, float-judge moves {moves}, "
                  f"ASCII coordinates exact: {exact}, threads 1 == 2: {same}")
            ok = exact and same and moves > 0 and np.all(qa > 0) and np.all(sj > 0)
            failures += not ok
    return 1 if failures else 0


def main():
    mode, exe = sys.argv[1], sys.argv[2]
    return check_values(exe) if mode == "values" else check_mesh(exe)


if __name__ == "__main__":
    sys.exit(main())
