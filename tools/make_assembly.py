#!/usr/bin/env python3
"""Write a LAMMPS data file (atom_style angle) of straight fibers placed and
oriented at random in a periodic cube: the paper's initial state.

Each fiber is a chain of N segments of length l0 = (aspect - 1) D / N, one
molecule ID per fiber, with bonds and angles; image flags keep fibers whole.
Uses only the Python standard library.

  make_assembly.py --fibers 250 --segments 4 --aspect 20 --box-factor 1.6 \
                   --seed 1 -o data.fibers
"""
import argparse
import math
import random


def write_topology(out, bonds, angles):
    """Bonds and (if any) Angles sections of a data file, one type each"""
    out.write("\nBonds\n\n")
    for n, (i, j) in enumerate(bonds, 1):
        out.write("%d 1 %d %d\n" % (n, i, j))
    if angles:
        out.write("\nAngles\n\n")
        for n, (i, j, k) in enumerate(angles, 1):
            out.write("%d 1 %d %d %d\n" % (n, i, j, k))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fibers", type=int, default=250, help="number of fibers Nf")
    ap.add_argument("--segments", type=int, default=4, help="segments per fiber N")
    ap.add_argument("--aspect", type=float, default=20.0, help="(L+D)/D")
    ap.add_argument("--diameter", type=float, default=1.0, help="fiber diameter D")
    ap.add_argument("--box-factor", type=float, default=1.6,
                    help="cube side in units of the fiber's full length L+D")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("-o", "--output", default="data.fibers")
    a = ap.parse_args()
    if a.fibers < 1 or a.segments < 1 or a.aspect <= 1.0 or a.diameter <= 0.0:
        ap.error("need fibers >= 1, segments >= 1, aspect > 1, diameter > 0")

    rng = random.Random(a.seed)
    D, N = a.diameter, a.segments
    L = (a.aspect - 1.0) * D
    l0 = L / N
    side = a.box_factor * (L + D)
    if side <= 2.4 * l0:
        ap.error("box side %g must exceed 2.4 l0 = %g (pair fiber/hertz segmax)" % (side, 2.4 * l0))
    lo = -0.5 * side

    atoms, bonds, angles = [], [], []
    for f in range(1, a.fibers + 1):
        c = [lo + side * rng.random() for _ in range(3)]
        # isotropic direction
        z = 2.0 * rng.random() - 1.0
        phi = 2.0 * math.pi * rng.random()
        s = math.sqrt(1.0 - z * z)
        e = (s * math.cos(phi), s * math.sin(phi), z)
        first = len(atoms) + 1
        for k in range(N + 1):
            u = [c[d] + (k - 0.5 * N) * l0 * e[d] for d in range(3)]
            img = [math.floor((u[d] - lo) / side) for d in range(3)]
            x = [u[d] - img[d] * side for d in range(3)]
            atoms.append((len(atoms) + 1, f, x, img))
        for k in range(N):
            bonds.append((first + k, first + k + 1))
        for k in range(N - 1):
            angles.append((first + k, first + k + 1, first + k + 2))

    with open(a.output, "w") as out:
        out.write("FIBERFRIC assembly: %d fibers, N = %d, (L+D)/D = %g, D = %g, l0 = %.12g, "
                  "seed %d\n\n" % (a.fibers, N, a.aspect, D, l0, a.seed))
        out.write("%d atoms\n%d bonds\n%d angles\n1 atom types\n1 bond types\n"
                  "%s angle types\n\n" % (len(atoms), len(bonds), len(angles),
                                          1 if angles else 0))
        for d in "xyz":
            out.write("%.12g %.12g %slo %shi\n" % (lo, lo + side, d, d))
        out.write("0 0 0 xy xz yz\n\nMasses\n\n1 1.0\n\nAtoms # angle\n\n")
        for i, m, x, img in atoms:
            out.write("%d %d 1 %.12g %.12g %.12g %d %d %d\n" % (i, m, x[0], x[1], x[2], *img))
        write_topology(out, bonds, angles)


if __name__ == "__main__":
    main()
