#!/usr/bin/python3
"""Writes the seed corpus of the fuzz targets into fuzz/corpus/<target>/.

fuzz_poly_reader: the small .poly files of examples/ and tests/data/;
fuzz_json_reader: the small .json examples and test inputs;
fuzz_mesh:        byte encodings (see fuzz_mesh.cpp) of a few valid domains.
Run it again after changing the encoding; the files are small and committed.
"""
import glob
import os
import shutil
import struct

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "fuzz", "corpus")


def copy_small(pattern, target, limit=6000):
    os.makedirs(os.path.join(OUT, target), exist_ok=True)
    for path in sorted(glob.glob(os.path.join(ROOT, pattern))):
        if os.path.getsize(path) <= limit:
            shutil.copy(path, os.path.join(OUT, target, os.path.basename(path)))


def sb(v):
    return struct.pack("b", v)


def encode(loops, leaders=(), scale=0, sweeps=3, holes=None):
    flags = (len(loops) - 1) | (len(leaders) << 2) | (32 if holes else 0)
    out = bytes([flags, scale + 128, sweeps])
    for loop in loops:
        out += bytes([len(loop)]) + b"".join(sb(x) + sb(y) for x, y in loop)
    for leader in leaders:
        out += bytes([len(leader)]) + b"".join(sb(x) + sb(y) for x, y in leader)
    for p in holes or []:
        out += sb(p[0]) + sb(p[1])
    return out


def ring(x0, y0, x1, y1, n):
    """Rectangle with n edges per side, counter-clockwise."""
    pts = []
    for i in range(n):
        pts.append((x0 + (x1 - x0) * i // n, y0))
    for i in range(n):
        pts.append((x1, y0 + (y1 - y0) * i // n))
    for i in range(n):
        pts.append((x1 - (x1 - x0) * i // n, y1))
    for i in range(n):
        pts.append((x0, y1 - (y1 - y0) * i // n))
    return pts


def main():
    copy_small("examples/*.poly", "fuzz_poly_reader")
    copy_small("tests/data/e2e/*.poly", "fuzz_poly_reader")
    copy_small("tests/data/poly/*.poly", "fuzz_poly_reader")
    copy_small("examples/*.json", "fuzz_json_reader")
    copy_small("tests/data/json/*.json", "fuzz_json_reader")
    seeds = {
        "square": encode([ring(0, 0, 8, 8, 2)]),
        "square_hole": encode([ring(-40, -40, 40, 40, 3), list(reversed(ring(-10, -10, 10, 10, 1)))]),
        "square_hole_point": encode([ring(-40, -40, 40, 40, 2), ring(-10, -10, 10, 10, 2)], holes=[(0, 0)]),
        "l_shape": encode([[(0, 0), (20, 0), (40, 0), (40, 20), (20, 20), (20, 40), (0, 40), (0, 20)]]),
        "leader": encode([ring(0, 0, 40, 40, 2)], leaders=[[(0, 0), (20, 20)]]),
        "spike": encode([[(0, 0), (100, 1), (0, 2), (-10, 2), (-10, 1), (-10, 0)]]),
        "tiny": encode([ring(0, 0, 4, 4, 1)], scale=-100),
        "huge": encode([ring(0, 0, 4, 4, 1)], scale=100),
        "hexagon": encode([[(10, 0), (5, 9), (-5, 9), (-10, 0), (-5, -9), (5, -9)]]),
    }
    os.makedirs(os.path.join(OUT, "fuzz_mesh"), exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(OUT, "fuzz_mesh", name + ".bin"), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
