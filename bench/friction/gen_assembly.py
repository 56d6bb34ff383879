#!/usr/bin/env python3
"""Dense random fiber assembly for the friction benchmark: Nf straight fibers
of N segments (length l0 each, diameter D = 1) placed and oriented at random
in a periodic cube of side S; LAMMPS data file, atom_style angle, one
molecule per fiber, image flags keep fibers whole. Standard library only.

  gen_assembly.py NF N L0 SIDE SEED OUTPUT
"""
import math
import random
import sys


def main():
    nf, n, l0, side, seed, out = (int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]),
                                  float(sys.argv[4]), int(sys.argv[5]), sys.argv[6])
    rng = random.Random(seed)
    lo = -0.5 * side
    atoms, bonds, angles = [], [], []
    for f in range(1, nf + 1):
        c = [lo + side * rng.random() for _ in range(3)]
        z = 2.0 * rng.random() - 1.0
        phi = 2.0 * math.pi * rng.random()
        s = math.sqrt(1.0 - z * z)
        e = (s * math.cos(phi), s * math.sin(phi), z)
        first = len(atoms) + 1
        for k in range(n + 1):
            u = [c[d] + (k - 0.5 * n) * l0 * e[d] for d in range(3)]
            img = [math.floor((u[d] - lo) / side) for d in range(3)]
            x = [u[d] - img[d] * side for d in range(3)]
            atoms.append((len(atoms) + 1, f, x, img))
        bonds += [(first + k, first + k + 1) for k in range(n)]
        angles += [(first + k, first + k + 1, first + k + 2) for k in range(n - 1)]
    with open(out, "w") as fp:
        fp.write("friction benchmark: %d fibers x %d segments, l0 %g, box %g, seed %d\n\n"
                 % (nf, n, l0, side, seed))
        fp.write("%d atoms\n%d bonds\n%d angles\n1 atom types\n1 bond types\n1 angle types\n\n"
                 % (len(atoms), len(bonds), len(angles)))
        for d in "xyz":
            fp.write("%.10g %.10g %slo %shi\n" % (lo, lo + side, d, d))
        fp.write("\nMasses\n\n1 1.0\n\nAtoms # angle\n\n")
        for i, m, x, img in atoms:
            fp.write("%d %d 1 %.12g %.12g %.12g %d %d %d\n" % (i, m, *x, *img))
        fp.write("\nBonds\n\n")
        for k, (a, b) in enumerate(bonds, 1):
            fp.write("%d 1 %d %d\n" % (k, a, b))
        fp.write("\nAngles\n\n")
        for k, (a, b, c) in enumerate(angles, 1):
            fp.write("%d 1 %d %d %d\n" % (k, a, b, c))


if __name__ == "__main__":
    main()
