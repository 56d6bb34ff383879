#!/bin/sh
# Print fiber_lammps_version.h for the LAMMPS tree whose src/version.h is $1:
# FIBERFRIC_LAMMPS_VERSION as YYYYMMDD from its LAMMPS_VERSION "4 Feb 2025".
# Used by Install.sh (make route) and by the CMake build, so the version is
# always read from the tree itself. Exits 1 if version.h has no such line.
awk '/^#define LAMMPS_VERSION "/ {
  gsub(/"/, "")
  m = index("JanFebMarAprMayJunJulAugSepOctNovDec", $4)
  if ($3 !~ /^[0-9]+$/ || $5 !~ /^[0-9][0-9][0-9][0-9]$/ || m == 0 || (m - 1) % 3) exit
  printf "// generated from the LAMMPS tree'"'"'s version.h (%s %s %s)\n", $3, $4, $5
  printf "#define FIBERFRIC_LAMMPS_VERSION %04d%02d%02d\n", $5, (m + 2) / 3, $3
  found = 1
  exit
}
END { exit !found }' "$1"
