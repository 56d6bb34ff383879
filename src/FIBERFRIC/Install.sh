# Install/uninstall the FIBERFRIC package files in a LAMMPS src/ tree.
# mode = 0/1/2 for uninstall/install/update, as LAMMPS's own Install.sh files.
# Run from src/FIBERFRIC (LAMMPS's "make yes-fiberfric" / "make no-fiberfric"
# do that). Every *.cpp and *.h of this folder is handled, so new styles need
# no edit here; the plugin/ subfolder is not installed (it is for the CMake
# plugin build only). fiber_lammps_version.h is generated in src/ from the
# tree's version.h (fiber_lammps_version.sh).

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

# arg1 = file, arg2 = file it depends on

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    if (test -z "$2" || test -e ../$2) then
      cp $1 ..
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e ../$2) then
      rm -f ../$1
    fi
  fi
}

# all package files, none with a dependency on another package's file

for file in *.cpp *.h; do
  test -f ${file} && action $file
done

# the LAMMPS release of this tree as a number for fiber_version.h (no
# LAMMPS release defines one), rewritten only when it changes

if (test $mode = 0) then
  rm -f ../fiber_lammps_version.h
else
  if (! sh fiber_lammps_version.sh ../version.h > fiber_lammps_version.h.tmp) then
    echo "  FIBERFRIC: cannot read the LAMMPS version from src/version.h"
    rm -f fiber_lammps_version.h.tmp
    exit 1
  fi
  if (! cmp -s fiber_lammps_version.h.tmp ../fiber_lammps_version.h) then
    mv fiber_lammps_version.h.tmp ../fiber_lammps_version.h
  else
    rm -f fiber_lammps_version.h.tmp
  fi
fi

# min_style fiber/newton needs the Eigen headers (Debian's libeigen3-dev)

if (test -e ../Makefile.package) then
  sed -i -e 's| -I/usr/include/eigen3||' ../Makefile.package
  if (test $mode = 1 || test $mode = 2) then
    sed -i -e 's|^PKG_INC =[ \t]*|& -I/usr/include/eigen3|' ../Makefile.package
  fi
fi

# fibers need atom styles with bonds and angles (MOLECULE package)

if (test $mode = 1) then
  if (test ! -e ../atom_vec_angle.h) then
    echo "  FIBERFRIC needs the MOLECULE package (atom styles bond, angle, molecular):"
    echo "  also run 'make yes-molecule'"
  fi
fi
