#!/usr/bin/python3
"""Writes the seed corpus of the fuzz target (Testing/Fuzz/corpus/) in the byte format that
FuzzCase.h documents: a few meshes of each shape, valid and broken, and a spread of options.
Usage: /usr/bin/python3 Testing/Fuzz/make_corpus.py [OUTPUT_DIR]"""
import os
import sys

# flags
SIMPLIFY, FLIPS, FINAL, ABSOLUTE, DROP, RAW, TWICE, ABORT = 1, 2, 4, 8, 16, 32, 64, 128
ALL = SIMPLIFY | FLIPS | FINAL

# shape ids (decodeShape)
TETRA, OCTA, SHELL, CUBE, ICOSA, GRID, UVSPHERE, TORUS, MOEBIUS, CYLINDER, FAN, KLEIN, TRIANGLE, FOLD = range(14)


def theta(deg):
    return round(deg * 240 / 60)


def delta(rel):
    # 10^(-9 + 10 b / 239)
    import math
    return max(0, min(239, round((math.log10(rel) + 9) * 239 / 10)))


class Raw(int):
    """A byte value given as it is (the special values of theta and delta)."""


# caps byte: low nibble vertex cap code, high nibble operation cap code (0: the core's defaults)
MODEST_CAPS = 10 | (12 << 4)  # 29 vertices more than the input, 968 operations


def header(flags=ALL, th=30, de=0.01, guard=10, caps=MODEST_CAPS, depth=24, abort_after=0):
    return [flags, th if isinstance(th, Raw) else theta(th),
            de if isinstance(de, Raw) else delta(de),
            round(guard * 255 / 60), caps, (depth + 5) % 50, abort_after]


def shape(sid, a=0, b=0, scale=0, offset=0, mutations=()):
    out = [sid, a, b, scale, offset]
    for m in mutations:
        out += list(m)
    return out


SEEDS = {
    # valid closed and open surfaces
    "tetrahedron": header() + shape(TETRA),
    "octahedron_theta40": header(th=40) + shape(OCTA),
    "thin_shell": header(de=0.002) + shape(SHELL, a=2),
    "cube_alternate": header() + shape(CUBE, a=1),
    "icosahedron_jittered": header(th=35) + shape(ICOSA, mutations=[(1, 1, 7)]),
    "grid_bumped": header(de=0.005) + shape(GRID, a=4 + 5 * 3, b=4 + 5 * 2),
    "uvsphere_needles": header(th=35, de=0.02) + shape(UVSPHERE, a=4, b=3),
    "torus": header() + shape(TORUS, a=3, b=2),
    "torus_self_crossing": header() + shape(TORUS, a=3 + 4 * 7, b=2),
    "moebius": header() + shape(MOEBIUS, a=9),
    "cylinder": header(de=0.003) + shape(CYLINDER, a=5, b=2 + 3 * 5),
    "double_cone": header() + shape(FAN, a=9, b=1 + 2 * 5),
    "klein_bottle": header(de=0.02) + shape(KLEIN, a=3, b=3),
    "pillow": header() + shape(TRIANGLE, a=40, b=101),
    "folded_pair": header(th=45) + shape(FOLD, a=200),
    # phases and options
    "no_simplification": header(flags=FLIPS | FINAL) + shape(UVSPHERE, a=2, b=2),
    "no_flips_no_final": header(flags=SIMPLIFY) + shape(CYLINDER, a=3, b=1),
    "absolute_delta": header(flags=ALL | ABSOLUTE, de=0.05) + shape(ICOSA),
    "huge_delta": header(de=Raw(239)) + shape(GRID, a=3, b=3),
    "tiny_delta": header(de=Raw(0)) + shape(ICOSA, mutations=[(0, 3, 2, 200, 60, 90)]),
    "caps_tight": header(caps=2 | (2 << 4)) + shape(UVSPHERE, a=4, b=3),
    "default_caps": header(caps=0) + shape(UVSPHERE, a=4, b=3),
    "depth_zero": header(depth=0) + shape(TORUS, a=1, b=1),
    "abort_early": header(flags=ALL | ABORT, abort_after=3) + shape(UVSPHERE, a=3, b=2),
    # byte 6 / 32 - 4 is the power of two of the second run
    "deterministic_twice": header(flags=ALL | TWICE, abort_after=4 * 32) + shape(TORUS, a=2, b=1),
    "scaled_twice_up": header(flags=ALL | TWICE, abort_after=7 * 32) + shape(UVSPHERE, a=4, b=3),
    "scaled_twice_down": header(flags=ALL | TWICE, abort_after=0) + shape(CYLINDER, a=5, b=2 + 3 * 5),
    "theta_60_refused": header(th=Raw(241)) + shape(OCTA),
    "theta_nan_refused": header(th=Raw(248)) + shape(OCTA),
    "delta_zero_refused": header(de=Raw(240)) + shape(OCTA),
    "theta_zero": header(th=0) + shape(UVSPHERE, a=1, b=1),
    # coordinates
    "duplicate_and_collinear_points": header() + shape(GRID, a=3, b=3, mutations=[(2, 5, 6), (4, 9, 8, 10, 160)]),
    "near_duplicates": header() + shape(ICOSA, mutations=[(3, 1, 2, 5, 130, 120, 140)]),
    "lattice_snapped": header() + shape(UVSPHERE, a=4, b=3, mutations=[(13, 2)]),
    "flattened_cube": header() + shape(CUBE, mutations=[(14, 2, 17)]),
    "huge_coordinates": header() + shape(TORUS, a=1, b=1, scale=240),  # 2^146
    "tiny_coordinates": header(th=35) + shape(ICOSA, scale=234, mutations=[(1, 1, 7)]),  # 2^-150
    "too_large_refused": header() + shape(TORUS, a=1, b=1, scale=248),  # 2^170
    "too_small_refused": header() + shape(ICOSA, scale=225),  # 2^-177
    "far_too_small_refused": header() + shape(OCTA, scale=253),  # 2^-600: the diagonal underflows
    "far_from_origin": header() + shape(CYLINDER, a=2, b=1, offset=192 + 30),
    "nan_coordinate": header() + shape(OCTA, mutations=[(5, 2, 0, 0)]),
    "inf_coordinate": header() + shape(CUBE, mutations=[(5, 3, 1, 1)]),
    "unreferenced_nan_point": header() + shape(TETRA, mutations=[(6, 1, 2, 3), (5, 4, 0, 0)]),
    # broken connectivity
    "non_manifold_edge": header() + shape(CUBE, mutations=[(7, 0, 1, 6)]),
    "non_manifold_vertex": header() + shape(FAN, a=3, b=0, mutations=[(6, 200, 200, 200), (7, 1, 5, 6), (7, 1, 6, 7)]),
    "out_of_range_index": header() + shape(OCTA, mutations=[(7, 0, 1, 251)]),
    "negative_index": header() + shape(OCTA, mutations=[(7, 0, 250, 2)]),
    "repeated_vertex_face": header() + shape(ICOSA, mutations=[(11, 3, 0)]),
    "repeated_vertex_face_dropped": header(flags=ALL | DROP) + shape(ICOSA, mutations=[(11, 3, 0)]),
    "duplicate_face": header() + shape(TETRA, mutations=[(8, 1, 0)]),
    "flipped_faces": header() + shape(ICOSA, mutations=[(9, 2), (9, 7), (9, 11)]),
    "hole": header() + shape(OCTA, mutations=[(10, 3)]),
    "rewired_corner": header() + shape(GRID, a=2, b=2, mutations=[(12, 4, 1, 0)]),
    "relabelled": header() + shape(TORUS, mutations=[(15, 1, 7)]),
    # raw soups on a lattice
    "raw_two_triangles": header(flags=ALL | RAW) + [4, 128, 128, 128, 136, 128, 128, 128, 136, 128, 136, 136, 130,
                                                     2, 0, 1, 2, 1, 3, 2],
    "raw_tangle": header(flags=ALL | RAW) + [6] + [(37 * i * i + 11 * i) % 256 for i in range(18)] +
                  [8] + [(5 * i + 3) % 6 for i in range(24)],
    "raw_empty": header(flags=ALL | RAW) + [0, 0],
}


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
    os.makedirs(out, exist_ok=True)
    for name, data in sorted(SEEDS.items()):
        assert all(0 <= b <= 255 for b in data), name
        with open(os.path.join(out, name), "wb") as f:
            f.write(bytes(data))
    print(f"{len(SEEDS)} seeds in {out}")


if __name__ == "__main__":
    main()
