# Shared settings for the FIBERFRIC tools/ scripts; source it, do not run it.
#   FIBERFRIC_REPO       the repository root (found from this file)
#   FIBERFRIC_LAMMPS     LAMMPS release to build against: 2025 (default, 4 Feb
#                        2025, Debian 13) or 2021 (29 Sep 2021, Debian 12)
#   FIBERFRIC_BUILD_DIR  the CMake build folder (default <repo>/build for 2025,
#                        <repo>/build-2021 for 2021)
#   FIBERFRIC_JOBS       parallel build jobs (default: all cores)
FIBERFRIC_REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
FIBERFRIC_LAMMPS=${FIBERFRIC_LAMMPS:-2025}
case $FIBERFRIC_LAMMPS in
  2025) FIBERFRIC_BUILD_DIR=${FIBERFRIC_BUILD_DIR:-$FIBERFRIC_REPO/build} ;;
  2021) FIBERFRIC_BUILD_DIR=${FIBERFRIC_BUILD_DIR:-$FIBERFRIC_REPO/build-2021} ;;
  *) echo "[fiberfric] ERROR: FIBERFRIC_LAMMPS=$FIBERFRIC_LAMMPS (allowed: 2025, 2021)" >&2; exit 2 ;;
esac
export FIBERFRIC_LAMMPS
FIBERFRIC_JOBS=${FIBERFRIC_JOBS:-$(nproc 2>/dev/null || getconf _NPROCESSORS_ONLN 2>/dev/null || echo 2)}

say() { echo "[fiberfric] $*" >&2; }
die() { echo "[fiberfric] ERROR: $*" >&2; exit 1; }

# Open MPI refuses to start as root unless told; CI containers run as root.
# Allow more ranks than cores (the MPI tests use 2 ranks on any machine).
fiberfric_mpi_env() {
  if [ "$(id -u)" -eq 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  fi
  export OMPI_MCA_rmaps_base_oversubscribe=${OMPI_MCA_rmaps_base_oversubscribe:-1}
}

# Copy lmp (or $LMP) and liblammps into DIR/bin under the build lock and put
# it first on LD_LIBRARY_PATH: long benchmark runs then neither hold the lock
# nor see a library that a concurrent build is relinking.
fiberfric_private_lmp() {
  local lmp=${LMP:-$FIBERFRIC_BUILD_DIR/lmp}
  mkdir -p "$1/bin"
  # the library beside the binary: LMP may be another release's build; each
  # is copied beside and renamed over, as a run of another study in the same
  # folder may be using the old one (cp would rewrite its pages in place)
  local f
  for f in "$lmp" "$(dirname "$lmp")/liblammps.so.0"; do
    flock "${FIBERFRIC_BUILD_LOCK:-/tmp/fiberfric-build.lock}" \
      sh -c 'cp "$1" "$2.new.$$" && mv -f "$2.new.$$" "$2"' - "$f" "$1/bin/$(basename "$f")" || return 1
  done
  export LD_LIBRARY_PATH="$1/bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
}

# The material set's Hertz stiffness k_n (potentials/paper_reduced.fiberfric),
# as lmp binary $1 reads it
fiberfric_material_kn() {
  printf 'include %s/potentials/paper_reduced.fiberfric\nprint "KN0 ${fiber_kn}"\n' "$FIBERFRIC_REPO" |
    "$1" -log none | awk '/^KN0/ {print $2}'
}

# Side of the starting cube (units of L+D) for $1 fibers at the paper's
# initial volume fraction 0.118: its 250 fibers in a cube of side 1.6 (L+D)
fiberfric_paper_box() {
  awk -v n="$1" 'BEGIN{printf "%.6f", 1.6*(n/250)^(1/3)}'
}

# The LAMMPS release of an lmp binary as YYYYMMDD, from the banner of "lmp -h":
# its date goes through the build's parser of version.h, as a version.h line
fiberfric_lmp_version() {
  "$1" -h 2>/dev/null |
    sed -n 's/.*Simulator - \([0-9]* [A-Z][a-z][a-z] [0-9]\{4\}\).*/#define LAMMPS_VERSION "\1"/p' | head -n 1 |
    sh "$FIBERFRIC_REPO/src/FIBERFRIC/fiber_lammps_version.sh" - | sed -n 's/^#define FIBERFRIC_LAMMPS_VERSION //p'
}

# The number of the column named $2 in the '# columns:' line of the data file
# $1 (cycle.dat, moduli.dat, doc/data's files); fails naming the file if it
# has no such line or no such column: columns are never taken by position
fiber_col() {
  awk -v f="$1" -v name="$2" '/^# columns:/ {found = 1; for (i = 3; i <= NF; i++) if ($i == name) n = i - 2; exit}
    END {if (!found) {print f ": no \"# columns:\" line" > "/dev/stderr"; exit 2}
         if (!n) {print f ": no column " name > "/dev/stderr"; exit 2}
         print n}' "$1"
}

# awk on the data file $1 with the numbers of its columns $2 ("NAME ...") as
# the awk variables c_NAME; awk's options and program follow, e.g.
#   fiber_awk cycle.dat "P converged" -v p=1 '!/^#/ && $c_converged == 0 && $c_P > p'
fiber_awk() {
  local file=$1 name n args=()
  for name in $2; do
    n=$(fiber_col "$file" "$name") || return 2
    args+=(-v "c_$name=$n")
  done
  shift 2
  awk "${args[@]}" "$@" "$file"
}

# The values of keys of in.moduli's result line in moduli.dat $1
# ("# B b G g rho r z z P p states n unconverged u [B_linear ...]"), in the
# order asked, "nan" for a key the line lacks, e.g.
#   fiber_moduli moduli.dat B G B_linear
fiber_moduli() {
  local file=$1; shift
  awk -v keys="$*" '/^# B / {n = split(keys, k, " "); for (i = 1; i <= n; i++) v[k[i]] = "nan"
      for (i = 2; i < NF; i++) if ($i in v) v[$i] = $(i + 1)
      for (i = 1; i <= n; i++) printf "%s%s", v[k[i]], (i < n ? " " : "\n")}' "$file"
}

# Print a python3 that can import numpy and matplotlib (the analysis scripts
# need both). Tries $FIBERFRIC_PYTHON, then every python3 on PATH, then
# Debian's /usr/bin/python3 (python3-numpy, python3-matplotlib).
fiberfric_find_python() {
  local cand seen=" "
  local IFS_old=$IFS
  local cands="${FIBERFRIC_PYTHON:-}"
  IFS=:
  for d in $PATH; do cands="$cands $d/python3"; done
  IFS=$IFS_old
  cands="$cands /usr/bin/python3 /usr/local/bin/python3"
  for cand in $cands; do
    [ -x "$cand" ] || continue
    case "$seen" in *" $cand "*) continue ;; esac
    seen="$seen$cand "
    if MPLBACKEND=Agg "$cand" -c 'import numpy, matplotlib' >/dev/null 2>&1; then
      echo "$cand"
      return 0
    fi
  done
  echo "[fiberfric] ERROR: no python3 that can import numpy and matplotlib;" \
       "install Debian's python3-numpy python3-matplotlib (tools/install-deps.sh)" \
       "or set FIBERFRIC_PYTHON" >&2
  return 1
}
