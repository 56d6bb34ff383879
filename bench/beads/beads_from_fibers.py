#!/usr/bin/env python3
"""Convert a FIBERFRIC data file (tools/make_assembly.py, atom_style angle)
into bead chains: spheres of diameter D every s along each fiber's polyline
(atom_style hybrid sphere bond, or hybrid sphere angle with angles: id type x
y z diameter density mol), bonded consecutively; with a 5th argument
"angles", also one angle per inner bead (for a bending stiffness).
usage: beads_from_fibers.py in.data s D out.data [angles]"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from make_assembly import write_topology  # noqa: E402

src, s, D, out = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
with_angles = len(sys.argv) > 5 and sys.argv[5] == "angles"
lines = open(src).read().split("\n")
box = {}
for l in lines:
    w = l.split()
    if len(w) == 4 and w[2] in ("xlo", "ylo", "zlo"):
        box[w[2][0]] = (float(w[0]), float(w[1]))
i = lines.index("Atoms # angle")
fibers = {}
for l in lines[i + 2:]:
    w = l.split()
    if not w:
        break
    aid, mol = int(w[0]), int(w[1])
    x = [float(w[3 + d]) for d in range(3)]
    img = [int(w[6 + d]) for d in range(3)]
    L = [box[c][1] - box[c][0] for c in "xyz"]
    u = [x[d] + img[d] * L[d] for d in range(3)]
    fibers.setdefault(mol, []).append((aid, u))
atoms, bonds, angles = [], [], []
lo = [box[c][0] for c in "xyz"]
L = [box[c][1] - box[c][0] for c in "xyz"]
for mol in sorted(fibers):
    nodes = [u for _, u in sorted(fibers[mol])]
    length = sum(math.dist(a, b) for a, b in zip(nodes, nodes[1:]))
    nb = int(round(length / s)) + 1
    first = len(atoms) + 1
    for k in range(nb):
        t = k * length / (nb - 1)
        # point at arc length t
        acc = 0.0
        for a, b in zip(nodes, nodes[1:]):
            seg = math.dist(a, b)
            if t <= acc + seg + 1e-12:
                f = (t - acc) / seg
                p = [a[d] + f * (b[d] - a[d]) for d in range(3)]
                break
            acc += seg
        img = [math.floor((p[d] - lo[d]) / L[d]) for d in range(3)]
        x = [p[d] - img[d] * L[d] for d in range(3)]
        atoms.append((len(atoms) + 1, mol, x, img))
    for k in range(nb - 1):
        bonds.append((first + k, first + k + 1))
    for k in range(nb - 2):
        angles.append((first + k, first + k + 1, first + k + 2))
if not with_angles:
    angles = []
with open(out, "w") as o:
    o.write("bead chains from %s, spacing %g, D %g\n\n%d atoms\n%d bonds\n1 atom types\n"
            "1 bond types\n" % (src, s, D, len(atoms), len(bonds)))
    if angles:
        o.write("%d angles\n1 angle types\n" % len(angles))
    o.write("\n")
    for d, c in enumerate("xyz"):
        o.write("%.12g %.12g %slo %shi\n" % (box[c][0], box[c][1], c, c))
    o.write("\nAtoms # hybrid\n\n")
    for aid, mol, x, img in atoms:
        o.write("%d 1 %.12g %.12g %.12g %g 1.0 %d %d %d %d\n" % (aid, *x, D, mol, *img))
    write_topology(o, bonds, angles)
