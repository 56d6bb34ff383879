#!/usr/bin/env python3
"""bench/newton: one results.tsv row from an in.scale log (--row LOG FIBERS
RANKS RSS_KB LOAD), or RESULTS.md from results.tsv (--md TSV)."""
import csv
import re
import sys


def timing(text, name):
    """summed over the log's minimizations: the avg column of a timing row"""
    return sum(float(m) for m in re.findall(r'^%s\s*\|\s*\S+\s*\|\s*(\S+)' % name, text, re.M))


def row(log, fibers, ranks, rss_kb, load):
    t = open(log).read()
    t = t[t.index('change_box      all x scale'):]    # the timed relaxation
    its = sum(int(a) for a, b in re.findall(r'Iterations, force evaluations = (\d+) (\d+)', t))
    evals = sum(int(b) for a, b in re.findall(r'Iterations, force evaluations = (\d+) (\d+)', t))
    products = sum(int(p) for p in re.findall(r'fiber/newton: (\d+) Hessian products', t))
    loop = sum(float(x) for x in re.findall(r'^Loop time of (\S+)', t, re.M))
    force = timing(t, 'Pair') + timing(t, 'Bond') + timing(t, 'Comm')
    neigh = timing(t, 'Neigh')
    m = re.search(r'^RELAXED atoms (\d+) P (\S+) z \S+ ratio (\S+)', t, re.M)
    # a force evaluation: Pair + Bond + Comm of the run over its evaluations
    equivalents = loop / (force / evals)
    print('\t'.join([fibers, m.group(1), ranks, str(its), str(products), str(evals), '%.3f' % loop,
                     '%.3f' % force, '%.3f' % neigh, '%.0f' % equivalents, m.group(3), m.group(2),
                     '%.0f' % (int(rss_kb) / 1024.0), load]))


def md(tsv):
    rows = list(csv.DictReader(open(tsv), delimiter='\t'))
    print('# bench/newton/run.sh: min_style fiber/newton against system size\n')
    print('One 3% compression step of the jammed 250-fiber state c35 of bench/relax (P ~ 100), '
          'replicated, relaxed to fmax <= 1e-6 <F_n> (tools/relax.lmp\'s criterion). '
          '"Force-evaluation equivalents": the relaxation\'s wall time over one force '
          'evaluation (Pair + Bond + Comm of the same run over its evaluations). '
          'Memory: the largest resident set of a rank (GNU time), the whole LAMMPS process.\n')
    print('| fibers | atoms | ranks | Newton iterations | Hessian products | force evaluations | '
          'wall (s) | of it force (s) | neighbor (s) | force-evaluation equivalents | '
          'fmax/<F_n> | P | memory (MB) | load at start |')
    print('|---' * 14 + '|')
    for r in rows:
        print('| ' + ' | '.join(r[k] for k in ('fibers', 'atoms', 'ranks', 'iterations', 'products',
                                               'evaluations', 'loop_s', 'force_s', 'neigh_s',
                                               'equivalents', 'ratio', 'P', 'max_rss_MB',
                                               'load_start')) + ' |')


if __name__ == '__main__':
    if sys.argv[1] == '--row':
        row(*sys.argv[2:7])
    else:
        md(sys.argv[2])
