#!/usr/bin/env bash
# Heussinger's count (issue 25, item 6): frictionless spherocylinders jam at
# z_c = 8 + 2 f_0, f_0 the fraction of rods with a contact at both ends.
# For each saved state (restart.<seed>.<k> of in.cycle -var save 1): the
# force-bearing contacts (F_n > FTOL, compute fiber/contacts), and per fiber
# whether one of them lies at each of its ends: on an end segment, within
# one diameter D of the end node along the axis (s l0 < D from the fiber's
# first node, (1 - s) l0 < D from its last). Fibers are the molecules of
# the state, their nodes in atom-ID order (make_assembly.py).
#   bench/jamming/end_contacts.sh OUT STATE...
# Environment: FTOL [1e-8, in.cycle's], LMP [build/lmp].
# Output: OUT/end_contacts.tsv: state rho P z f_0 (both ends) f_1 (one end
# only) f_none, 8 + 2 f_0.
set -eu
repo=$(cd "$(dirname "$0")/../.." && pwd)
. "$repo/tools/common.sh"
[ $# -ge 2 ] || die "usage: bench/jamming/end_contacts.sh OUT STATE..."
out=$1; shift
FTOL=${FTOL:-1e-8}
LMP=${LMP:-$FIBERFRIC_BUILD_DIR/lmp}
mkdir -p "$out"
tsv=$out/end_contacts.tsv
printf "# state rho P z f_0 f_1 f_none z_c (force-bearing contacts: F_n > %s; at an end: within D of the end node; z_c = 8 + 2 f_0)\n# columns: state rho P z f_0 f_1 f_none z_c\n" "$FTOL" > "$tsv"
for state in "$@"; do
  st=$(basename "$state"); k=${st##*.}
  case "$k" in *[!0-9]* | "") die "$state: not a restart.<seed>.<k> of in.cycle -var save 1" ;; esac
  cat > "$out/in.$st" <<LMPIN
read_restart $(cd "$(dirname "$state")" && pwd)/$st
include \${potentials}/paper_reduced.fiberfric
neighbor 1.0 bin
compute st all fiber/stats \${fiber_D} fmin $FTOL
compute c all fiber/contacts
compute pv all pressure NULL virial
thermo_style custom step c_st[1] c_st[4] c_pv
run 0 post no
print "STATE rho \$(c_st[1]) z \$(c_st[4]) P \$(c_pv/v_fiber_Punit) D \${fiber_D} l0 \${fiber_l0}"
dump d all local 1 $out/contacts.$st c_c[1] c_c[2] c_c[3] c_c[4] c_c[5] c_c[6] c_c[8]
write_dump all custom $out/atoms.$st id mol
run 0 post no
LMPIN
  "$LMP" -in "$out/in.$st" -nocite -screen none -log "$out/log.$st" -var potentials "$repo/potentials" \
    > /dev/null || die "lmp failed on $state: $out/log.$st"
  /usr/bin/python3 - "$out" "$st" "$k" "$FTOL" >> "$tsv" <<'PY'
import sys
out, st, k, ftol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
info = dict()
for line in open("%s/log.%s" % (out, st)):
    if line.startswith("STATE "):
        t = line.split()
        info = dict(zip(t[1::2], map(float, t[2::2])))
D, l0 = info["D"], info["l0"]
# the atoms of each fiber, in ID order: its first and last node
mol = {}
lines = open("%s/atoms.%s" % (out, st)).read().split("ITEM: ATOMS")[1].split("\n")[1:]
for line in lines:
    if line.strip():
        i, m = map(int, line.split()[:2])
        mol.setdefault(m, []).append(i)
first = {min(a): m for m, a in mol.items()}
last = {max(a): m for m, a in mol.items()}
ends = {m: [False, False] for m in mol}
text = open("%s/contacts.%s" % (out, st)).read().split("ITEM: ENTRIES")[1:]
rows = [r.split() for r in text[-1].split("\n")[1:] if r.strip()]
for r in rows:
    i1, i2, j1, j2 = map(int, r[:4])
    s, t, fn = float(r[4]), float(r[5]), float(r[6])
    if fn <= ftol:
        continue
    for a, b, u in ((i1, i2, s), (j1, j2, t)):
        if a in first and u * l0 < D:
            ends[first[a]][0] = True
        if b in last and (1.0 - u) * l0 < D:
            ends[last[b]][1] = True
n = len(ends)
both = sum(1 for e in ends.values() if e[0] and e[1]) / n
one = sum(1 for e in ends.values() if e[0] != e[1]) / n
print(k, "%.6g" % info["rho"], "%.6g" % info["P"], "%.4g" % info["z"], "%.4f" % both, "%.4f" % one,
      "%.4f" % (1 - both - one), "%.4f" % (8 + 2 * both))
PY
  tail -n 1 "$tsv"
done
