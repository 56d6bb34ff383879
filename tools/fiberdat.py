"""Read the '#'-commented data files of FIBERFRIC by the names of their columns:
cycle.dat (examples/cycle/in.cycle), moduli.dat (examples/moduli/in.moduli) and
doc/data's moduli and strain files. Each names its columns in one header line,

  # columns: cycle phase rho z P ...

and a reader asks for the columns it uses by name. A file without that line,
or without a column asked for, stops the reader with a message naming the
file: columns are never taken by position.
"""
import sys
from collections import namedtuple

COLUMNS = "# columns:"

Dat = namedtuple("Dat", "path header names rows")


def fail(path, what):
    sys.exit("%s: %s" % (path, what))


def read(path):
    """the header lines, the column names and the rows (lists of floats) of a data file"""
    header, rows = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                header.append(line.rstrip("\n"))
            elif line.strip():
                rows.append([float(v) for v in line.split()])
    names = [h[len(COLUMNS):].split() for h in header if h.startswith(COLUMNS)]
    if not names:
        fail(path, "no '%s' line naming the columns" % COLUMNS)
    bad = [i + 1 for i, r in enumerate(rows) if len(r) != len(names[0])]
    if bad:
        fail(path, "data line %d has not the %d columns of its '%s' line" % (bad[0], len(names[0]), COLUMNS))
    return Dat(path, header, names[0], rows)


def column(dat, name):
    """the index of column name in dat"""
    if name not in dat.names:
        fail(dat.path, "no column '%s' (its columns: %s)" % (name, " ".join(dat.names)))
    return dat.names.index(name)


def settings(dat, key):
    """the key-value pairs, as strings, of the header line '# key value key value ...' ({} without one)"""
    for h in dat.header:
        t = h[1:].split()
        if t and t[0] == key:
            return dict(zip(t[0::2], t[1::2]))
    return {}


def select(dat, names):
    """the rows of dat as lists of its columns names"""
    idx = [column(dat, n) for n in names]
    return [[r[i] for i in idx] for r in dat.rows]


def table(dat, names):
    """the columns names of dat as a numpy structured array, one record per row"""
    import numpy as np  # here: compare_cycle.py reads without numpy
    return np.array([tuple(r) for r in select(dat, names)], dtype=[(n, float) for n in names])
