# Install/uninstall the FIBERFRIC package files in a LAMMPS src/ tree.
# mode = 0/1/2 for uninstall/install/update, as LAMMPS's own Install.sh files.
# Run from src/FIBERFRIC (LAMMPS's "make yes-fiberfric" / "make no-fiberfric"
# do that). Every *.cpp and *.h of this folder is handled, so new styles need
# no edit here; the plugin/ subfolder is not installed (it is for the CMake
# plugin build only).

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

# fibers need atom styles with bonds and angles (MOLECULE package)

if (test $mode = 1) then
  if (test ! -e ../atom_vec_angle.h) then
    echo "  FIBERFRIC needs the MOLECULE package (atom styles bond, angle, molecular):"
    echo "  also run 'make yes-molecule'"
  fi
fi
