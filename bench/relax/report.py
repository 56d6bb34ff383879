#!/usr/bin/env python3
"""Write doc/relaxation.md from bench/relax/results.tsv and threshold.tsv
(bench/relax/run.sh), friction_cycle.tsv (friction_cycle.sh) and the fast
tier's friction runs before and after the relaxation rule changed
(fast_rerun/before.tsv, runs.tsv and raise.tsv, tools/paper_study.sh's runs.tsv lines). The prose around the tables is kept in
relaxation_text.md (sections between the generated tables)."""
import csv
import os

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))


def rows(name):
    with open(os.path.join(here, name)) as f:
        return list(csv.DictReader(f, delimiter='\t'))


def methods_table(res):
    out = ['| state | gamma_S | method | stop | evaluations | time (s) | P start | P | P, 4x longer | '
           'max force / mean contact force |',
           '|---|---|---|---|---|---|---|---|---|---|']
    for r in res:
        fb = float(r['fbar'])
        ratio = float(r['fmax']) / fb if fb > 0 else float('nan')
        name = r['state'] + {'none': '', 'compress': ' compressed', 'release': ' released'}[r['step']]
        out.append('| %s | %s | %s | %s | %s | %.2f | %.4g | %.4g | %.4g | %.2g |' %
                   (name, r['gamma'], r['method'], r['stop'], r['evaluations'], float(r['cpu_s']),
                    float(r['P_start']), float(r['P']), float(r['P_ref']), ratio))
    return '\n'.join(out)


def threshold_table(thr):
    keys = ['z_all', 'z_1e-10', 'z_1e-9', 'z_1e-8', 'z_1e-7', 'z_1e-6', 'z_1e-5']
    out = ['| state | rho | P | ' + ' | '.join(k.replace('z_', 'z, fmin ').replace('fmin all', 'every overlap') for k in keys) + ' |',
           '|---' * (3 + len(keys)) + '|']
    for r in thr:
        out.append('| c%s | %s | %s | %s |' % (r['state'], r['rho'], r['P'], ' | '.join(r[k] for k in keys)))
    return '\n'.join(out)


def friction_table(fc):
    out = ['| LAMMPS | fibers | gamma_S | `-var min` | wall (s) | CPU (s) | states | unconverged | '
           'minimizations | their loop time (s) | longest (s) | load at start |',
           '|---' * 12 + '|']
    for r in fc:
        out.append('| ' + ' | '.join(r[k] for k in ('lammps', 'Nf', 'gamma', 'min', 'wall_s', 'cpu_s', 'states',
                                                     'unconverged', 'minimizations', 'loop_s', 'longest_s',
                                                     'load_start')) + ' |')
    return '\n'.join(out)


def rerun_table(before, after, label_before, label_after):
    old = {r['file']: r for r in before}
    out = ['| run | states (flagged), %s | states (flagged), %s | ' % (label_before, label_after) +
           'moduli relaxations flagged (of 54), before / now | cycle_s, before / now | moduli_s, before / now |',
           '|---' * 6 + '|']
    keys = ('states', 'unconverged', 'cycle_s', 'moduli_s')
    total = {k: [0, 0] for k in keys}
    for r in after:
        o = old[r['file']]
        out.append('| %s | %s (%s) | %s (%s) | %s / %s | %s / %s | %s / %s |' %
                   (r['file'][len('cycle.'):-len('.dat')], o['states'], o['unconverged'], r['states'],
                    r['unconverged'], o['moduli_unconverged'], r['moduli_unconverged'], o['cycle_s'],
                    r['cycle_s'], o['moduli_s'], r['moduli_s']))
        for k in keys:
            total[k][0] += int(o[k])
            total[k][1] += int(r[k])
    t = total
    out.append('| all %d | %d (%d) | %d (%d) | | %d / %d | %d / %d |' %
               (len(after), t['states'][0], t['unconverged'][0], t['states'][1], t['unconverged'][1],
                t['cycle_s'][0], t['cycle_s'][1], t['moduli_s'][0], t['moduli_s'][1]))
    return '\n'.join(out)


def side_by_side_table(runs, extra):
    """a row per run and build of side_by_side.sh's output, then the sums;
    extra: the counts shown after the Hessian products"""
    keys = ('wall_s', 'states', 'unconverged', 'iterations', 'products') + extra
    total = {b: dict.fromkeys(keys, 0.0) for b in ('before', 'after')}
    out = []
    for r in runs:
        out.append('| %s %s | %s | %s (%s) | %s |' %
                   (r['run'], r['build'], r['wall_s'], r['states'], r['unconverged'],
                    ' | '.join(r[k] for k in keys[3:])))
        for k in keys:
            total[r['build']][k] += float(r[k])
    for b in ('before', 'after'):
        t = total[b]
        out.append('| all %s | %.1f | %d (%d) | %s |' %
                   (b, t['wall_s'], t['states'], t['unconverged'],
                    ' | '.join('%d' % t[k] for k in keys[3:])))
    return '\n'.join(out)


res = rows('results.tsv')
thr = rows('threshold.tsv')
text = open(os.path.join(here, 'relaxation_text.md')).read()
text = text.replace('@LAMMPS@', res[0]['lammps'] if res else '?')
text = text.replace('@METHODS@', methods_table(res))
text = text.replace('@THRESHOLD@', threshold_table(thr))
text = text.replace('@FRICTION@', friction_table(rows('friction_cycle.tsv')))
text = text.replace('@FASTRERUN@', rerun_table(rows('fast_rerun/before.tsv'), rows('fast_rerun/runs.tsv'),
                                               'cg and fire rounds', 'fiber/newton and cg rounds'))
text = text.replace('@FASTRAISE@', rerun_table(rows('fast_rerun/runs.tsv'), rows('fast_rerun/raise.tsv'),
                                               'shift kept after a shortened step',
                                               'shift raised after a shortened step'))
raised = [r for r in rows('fast_rerun/raise.tsv') if r['file'].endswith('.truncate.dat')]
text = text.replace('@FASTSEMI@', rerun_table(raised, rows('fast_rerun/semismooth.tsv'),
                                              'sliding Jacobian kept', 'the piece the step takes'))
text = text.replace('@FASTWARM@', rerun_table(rows('fast_rerun/semismooth.tsv'),
                                              rows('fast_rerun/warmstart.tsv'),
                                              'solves again from zero', 'from the step they correct'))
text = text.replace('@WARMAB@', side_by_side_table(rows('fast_rerun/warmstart_ab.tsv'), ('solves_again',)))
text = text.replace('@STALLAB@', side_by_side_table(rows('fast_rerun/stall_ab.tsv'), ('stalled',)))
with open(os.path.join(root, 'doc', 'relaxation.md'), 'w') as f:
    f.write(text)
print('wrote doc/relaxation.md')
