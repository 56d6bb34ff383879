/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Rigid affine moves of whole fibers. The box changes with "remap x"
// (change_box, fix deform), which maps every node affinely and so strains the
// fibers; at the next setup or step this fix undoes the strain of each fiber:
// its shape is restored exactly and rotated so that its end-to-end direction
// is the affine image of the old one, about its (already affine) centre.

#include "fix_fiber_affine.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fiber_cell.h"
#include "fiber_gather.h"
#include "fix_deform.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace FC = FiberCell;

static constexpr int NSUM = 7;      // per fiber: sum of nodes (3), end-to-end (3), node count
static constexpr int NMOVE = 15;    // per fiber: target centre (3), M (9), centre (3)
static constexpr int NSNAP = 6;     // per atom: x (3), image flags (3)
// in cell fractions: far above the roundoff of a remap, far below any real strain
static constexpr double REMAP_TOL = 1.0e-10;

namespace {

// one atom of a fiber, as sent to the rank that checks the fiber
struct Node {
  tagint fiber, tag, npartner, partner[2];
};
constexpr int NODE = sizeof(Node) / sizeof(tagint);
static_assert(sizeof(Node) == NODE * sizeof(tagint), "Node must be an array of tagints");

// what is wrong with a fiber, with up to three numbers to name it
enum { CHAIN, ONE_ATOM, OUTSIDE, PARTNERS, ENDS, DISCONNECTED };
struct Fault {
  tagint code, a, b, c;
};

// the atoms of one fiber sorted by tag: its first fault, or CHAIN and its two
// ends (lower tag first)
Fault check_chain(const Node *node, int n, tagint end[2])
{
  if (n < 2) return {ONE_ATOM, n, 0, 0};
  auto find = [&](tagint tag) {
    const Node *p = std::lower_bound(node, node + n, tag, [](const Node &v, tagint t) {
      return v.tag < t;
    });
    return (p < node + n && p->tag == tag) ? p : nullptr;
  };
  int nend = 0;
  for (int k = 0; k < n; k++) {
    const Node &v = node[k];
    for (int j = 0; j < std::min(v.npartner, (tagint) 2); j++)
      if (!find(v.partner[j])) return {OUTSIDE, v.tag, v.partner[j], 0};
    if (v.npartner < 1 || v.npartner > 2) return {PARTNERS, v.tag, v.npartner, 0};
    if (v.npartner == 1 && nend++ < 2) end[nend - 1] = v.tag;
  }
  if (nend != 2) return {ENDS, nend, 0, 0};
  // a component with two ends is a path; atoms not on it are in rings
  int reached = 1;
  for (tagint prev = 0, cur = end[0]; cur != end[1] && reached <= n; reached++) {
    const Node *v = find(cur);
    const tagint next = v->partner[0] == prev ? v->partner[1] : v->partner[0];
    prev = cur;
    cur = next;
  }
  if (reached != n) return {DISCONNECTED, end[0], reached, n};
  return {CHAIN, 0, 0, 0};
}

std::string describe(const Fault &f)
{
  switch (f.code) {
    case ONE_ATOM:
      return "it has 1 atom";
    case OUTSIDE:
      return fmt::format("atom {} is bonded to atom {} of another molecule", f.a, f.b);
    case PARTNERS:
      return fmt::format("atom {} has {} bond partners", f.a, f.b);
    case ENDS:
      return fmt::format("it has {} chain ends (atoms with one bond partner)", f.a);
    default:
      return fmt::format("the chain from atom {} reaches {} of its {} atoms", f.a, f.b, f.c);
  }
}

void image_flags(imageint image, double n[3])
{
  n[0] = (double) ((image & IMGMASK) - IMGMAX);
  n[1] = (double) ((image >> IMGBITS & IMGMASK) - IMGMAX);
  n[2] = (double) ((image >> IMG2BITS) - IMGMAX);
}

// unwrapped fractional coordinates Hi (x - lo) + n
void fractional(const double Hi[3][3], const double *x, const double *lo, const double *n,
                double f[3])
{
  const double r[3] = {x[0] - lo[0], x[1] - lo[1], x[2] - lo[2]};
  FC::matvec(Hi, r, f);
  for (int d = 0; d < 3; d++) f[d] += n[d];
}

// a coordinate that kept its cartesian value, where a remap would have moved
// it (change_box remaps dimension by dimension)
bool not_remapped(const double now[3], const double unmapped[3], const double mapped[3])
{
  for (int d = 0; d < 3; d++)
    if (std::fabs(now[d] - unmapped[d]) < REMAP_TOL &&
        std::fabs(now[d] - mapped[d]) > 100.0 * REMAP_TOL)
      return true;
  return false;
}

}    // namespace

/* ---------------------------------------------------------------------- */

FixFiberAffine::FixFiberAffine(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mode(AFFINE), nmoves(0), snap(nullptr)
{
  if (!atom->molecule_flag)
    error->all(FLERR,
               "Fix fiber/affine needs molecule IDs (one per fiber): use an atom style with them");
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR,
               "Fix fiber/affine needs bonds (fibers are chains): use an atom style with them");
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "mode") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Fix fiber/affine: mode needs a value (affine or fixed)");
      mode = parse_mode(arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Fix fiber/affine: unknown keyword {} (allowed: mode)", arg[iarg]);
  }
  scalar_flag = 1;
  extscalar = 0;
  global_freq = 1;
  create_attribute = 1;

  // the cell the fibers are in now: a box change before the first run counts
  memcpy(h0, domain->h, sizeof(h0));
  memcpy(lo0, domain->boxlo, sizeof(lo0));
  FixFiberAffine::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  take_snapshot();
}

/* ---------------------------------------------------------------------- */

FixFiberAffine::~FixFiberAffine()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(snap);
}

/* ---------------------------------------------------------------------- */

int FixFiberAffine::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_INTEGRATE | END_OF_STEP | POST_RUN;
}

/* ---------------------------------------------------------------------- */

int FixFiberAffine::parse_mode(const char *word)
{
  if (strcmp(word, "affine") == 0) return AFFINE;
  if (strcmp(word, "fixed") == 0) return FIXED;
  error->all(FLERR, "Fix fiber/affine: mode {} is not affine or fixed", word);
  return AFFINE;
}

/* ----------------------------------------------------------------------
   fix_modify ID mode affine|fixed switches between protocol phases
------------------------------------------------------------------------- */

int FixFiberAffine::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "mode") != 0) return 0;
  if (narg < 2) error->all(FLERR, "Fix_modify fiber/affine: mode needs a value (affine or fixed)");
  mode = parse_mode(arg[1]);
  return 2;
}

/* ---------------------------------------------------------------------- */

void FixFiberAffine::init()
{
  check_deform();
  setup_fibers();
}

/* ----------------------------------------------------------------------
   both modes undo a mapping of the nodes with the cell: fix deform must map
   them (remap x), all of them
------------------------------------------------------------------------- */

void FixFiberAffine::check_deform()
{
  for (int m = 0; m < modify->nfix; m++) {
    auto *deform = dynamic_cast<FixDeform *>(modify->fix[m]);
    if (!deform) continue;
    if (deform->remapflag != Domain::X_REMAP)
      error->all(FLERR, "Fix fiber/affine: fix deform {} must remap x (not none or v)", deform->id);
    int outside = 0, anyoutside;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && !(atom->mask[i] & deform->groupbit)) outside = 1;
    MPI_Allreduce(&outside, &anyoutside, 1, MPI_INT, MPI_MAX, world);
    if (anyoutside)
      error->all(FLERR,
                 "Fix fiber/affine: fix deform {} remaps group {}, not all atoms of group {}",
                 deform->id, group->names[deform->igroup], group->names[igroup]);
  }
}

/* ----------------------------------------------------------------------
   the fibers: every atom of the group has a molecule ID, every molecule is
   whole in the group and one linear chain; fibers are indexed 0..nfibers-1
   in the order of their molecule IDs, whatever these are
------------------------------------------------------------------------- */

void FixFiberAffine::setup_fibers()
{
  const int nlocal = atom->nlocal;
  const tagint *molecule = atom->molecule;
  const int *mask = atom->mask;

  int nomol = 0, anynomol;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && molecule[i] <= 0) nomol = 1;
  MPI_Allreduce(&nomol, &anynomol, 1, MPI_INT, MPI_MAX, world);
  if (anynomol)
    error->all(FLERR, "Fix fiber/affine: group {} has atoms without a molecule ID (fiber)",
               group->names[igroup]);

  gather_fibers();
  tagint split = MAXTAGINT, anysplit;
  for (int i = 0; i < nlocal; i++)
    if (!(mask[i] & groupbit) && fiber_index.count(molecule[i])) split = MIN(split, molecule[i]);
  MPI_Allreduce(&split, &anysplit, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (anysplit != MAXTAGINT)
    error->all(FLERR, "Fix fiber/affine: fiber (molecule) {} is only partly in group {}", anysplit,
               group->names[igroup]);

  check_chains();
  const size_t nfibers = fiber_mol.size();
  sums.assign(NSUM * nfibers, 0.0);
  sums_all.assign(NSUM * nfibers, 0.0);
  moves.assign(NMOVE * nfibers, 0.0);
}

/* ----------------------------------------------------------------------
   the molecule IDs of the group on all ranks, sorted and unique
------------------------------------------------------------------------- */

void FixFiberAffine::gather_fibers()
{
  std::vector<tagint> mine;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine.push_back(atom->molecule[i]);
  std::sort(mine.begin(), mine.end());
  mine.erase(std::unique(mine.begin(), mine.end()), mine.end());

  fiber_mol = FiberMPI::gather(mine, MPI_LMP_TAGINT, world);
  std::sort(fiber_mol.begin(), fiber_mol.end());
  fiber_mol.erase(std::unique(fiber_mol.begin(), fiber_mol.end()), fiber_mol.end());
  fiber_index.clear();
  for (size_t f = 0; f < fiber_mol.size(); f++) fiber_index[fiber_mol[f]] = (int) f;
}

/* ----------------------------------------------------------------------
   every fiber is one linear chain: each atom sends its bond partners (1-2
   neighbors) to the rank of its fiber (index modulo nprocs), which walks the
   chain; the chain ends found there go to all ranks
------------------------------------------------------------------------- */

void FixFiberAffine::check_chains()
{
  const int nprocs = comm->nprocs, nfibers = (int) fiber_mol.size();
  std::vector<Node> out;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int np = atom->nspecial[i][0];
    Node v = {fiber_index.at(atom->molecule[i]), atom->tag[i], np, {0, 0}};
    for (int j = 0; j < std::min(np, 2); j++) v.partner[j] = atom->special[i][j];
    out.push_back(v);
  }
  std::sort(out.begin(), out.end(), [&](const Node &a, const Node &b) {
    return a.fiber % nprocs < b.fiber % nprocs;
  });
  std::vector<int> scount(nprocs, 0), sdispl(nprocs), rcount(nprocs), rdispl(nprocs);
  for (const auto &v : out) scount[v.fiber % nprocs] += NODE;
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, world);
  int stotal = 0, rtotal = 0;
  for (int p = 0; p < nprocs; p++) {
    sdispl[p] = stotal;
    rdispl[p] = rtotal;
    stotal += scount[p];
    rtotal += rcount[p];
  }
  std::vector<Node> in(rtotal / NODE);
  MPI_Alltoallv(out.data(), scount.data(), sdispl.data(), MPI_LMP_TAGINT, in.data(), rcount.data(),
                rdispl.data(), MPI_LMP_TAGINT, world);
  std::sort(in.begin(), in.end(), [](const Node &a, const Node &b) {
    return a.fiber < b.fiber || (a.fiber == b.fiber && a.tag < b.tag);
  });

  // the lowest faulty fiber and its fault, named on all ranks
  ends.assign(2 * nfibers, 0);
  int bad = nfibers, firstbad;
  Fault fault = {CHAIN, 0, 0, 0};
  for (size_t k = 0; k < in.size();) {
    size_t stop = k + 1;
    while (stop < in.size() && in[stop].fiber == in[k].fiber) stop++;
    const Fault f = check_chain(&in[k], (int) (stop - k), &ends[2 * in[k].fiber]);
    if (f.code != CHAIN && in[k].fiber < bad) {
      bad = (int) in[k].fiber;
      fault = f;
    }
    k = stop;
  }
  MPI_Allreduce(&bad, &firstbad, 1, MPI_INT, MPI_MIN, world);
  if (firstbad < nfibers) {
    MPI_Bcast(&fault, 4, MPI_LMP_TAGINT, firstbad % nprocs, world);
    error->all(FLERR, "Fix fiber/affine: molecule {} is not one linear chain: {}",
               fiber_mol[firstbad], describe(fault));
  }
  MPI_Allreduce(MPI_IN_PLACE, ends.data(), 2 * nfibers, MPI_LMP_TAGINT, MPI_MAX, world);
}

/* ---------------------------------------------------------------------- */

void FixFiberAffine::setup_pre_exchange()
{
  check_remap();
  check_box();
}

void FixFiberAffine::pre_exchange()
{
  check_box();
}

void FixFiberAffine::min_pre_exchange()
{
  check_box();
}

void FixFiberAffine::post_integrate()
{
  check_box();
}

// fix deform changes the box in its end_of_step: corrected here in the same
// step if this fix comes after it, else at the next post_integrate
void FixFiberAffine::end_of_step()
{
  check_box();
}

/* ----------------------------------------------------------------------
   end of a run: the box change of its last step is undone now, not at the
   next setup, so that what comes after the run (write_restart, write_data)
   sees unstrained fibers; a minimization leaves the atoms as the minimizer
   left them. Either way the snapshot for check_remap() is taken.
------------------------------------------------------------------------- */

void FixFiberAffine::post_run()
{
  if (update->whichflag == 1) check_box();
  take_snapshot();
}

/* ----------------------------------------------------------------------
   the atoms and the cell now, for check_remap() at the next setup
------------------------------------------------------------------------- */

void FixFiberAffine::take_snapshot()
{
  for (int i = 0; i < atom->nlocal; i++) {
    memcpy(snap[i], atom->x[i], 3 * sizeof(double));
    image_flags(atom->image[i], &snap[i][3]);
  }
  memcpy(hsnap, domain->h, sizeof(hsnap));
  memcpy(losnap, domain->boxlo, sizeof(losnap));
}

/* ----------------------------------------------------------------------
   error if the cell changed since the snapshot but atoms of the group were
   not mapped with it (change_box without remap, or a remap of another
   group): mapped atoms keep their fractional position, the others their
   cartesian one. Both are compared in unwrapped fractional coordinates of
   the current cell (change_box wraps atoms into the new cell, and triclinic
   cells through fractional coordinates, even without remap); atoms that a
   remap leaves in place tell nothing.
------------------------------------------------------------------------- */

void FixFiberAffine::check_remap()
{
  if (memcmp(hsnap, domain->h, sizeof(hsnap)) == 0 &&
      memcmp(losnap, domain->boxlo, sizeof(losnap)) == 0)
    return;
  double H[3][3], Hi[3][3], Hs[3][3], Hsi[3][3];
  FC::cell_matrix(domain->h, H);
  FC::cell_inverse(H, Hi);
  FC::cell_matrix(hsnap, Hs);
  FC::cell_inverse(Hs, Hsi);

  bigint kept = 0, allkept;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double n[3], now[3], unmapped[3], mapped[3];
    image_flags(atom->image[i], n);
    fractional(Hi, atom->x[i], domain->boxlo, n, now);
    fractional(Hi, snap[i], domain->boxlo, &snap[i][3], unmapped);
    fractional(Hsi, snap[i], losnap, &snap[i][3], mapped);
    if (not_remapped(now, unmapped, mapped)) kept++;
  }
  MPI_Allreduce(&kept, &allkept, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (allkept)
    error->all(FLERR,
               "Fix fiber/affine: the cell changed without remap of {} atoms of group {}: change "
               "it with remap of this group (change_box ... remap), or define the fix after it",
               allkept, group->names[igroup]);
}

/* ----------------------------------------------------------------------
   move the fibers if the cell changed since the last call
------------------------------------------------------------------------- */

void FixFiberAffine::check_box()
{
  if (memcmp(h0, domain->h, sizeof(h0)) == 0 && memcmp(lo0, domain->boxlo, sizeof(lo0)) == 0)
    return;
  move_fibers();
  memcpy(h0, domain->h, sizeof(h0));
  memcpy(lo0, domain->boxlo, sizeof(lo0));
}

/* ----------------------------------------------------------------------
   The nodes were mapped with the cell, u' = lo' + A (u - lo). Per fiber, from
   the mapped centre c' and end-to-end vector e': old shape u - c = A^-1
   (u' - c'); new nodes c' + R A^-1 (u' - c') with R turning A^-1 e' into e'
   (mode affine), or c + A^-1 (u' - c') with c the old centre (mode fixed).
------------------------------------------------------------------------- */

void FixFiberAffine::move_fibers()
{
  double Ai[3][3];
  FC::inverse_cell_strain(h0, domain->h, Ai);

  double **x = atom->x;
  const imageint *image = atom->image;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  atom_fiber.resize(nlocal);
  std::fill(sums.begin(), sums.end(), 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const auto fiber = fiber_index.find(atom->molecule[i]);
    if (fiber == fiber_index.end())
      error->one(FLERR, "Fix fiber/affine: atom {} of molecule {} was added to group {} in the run",
                 tag[i], atom->molecule[i], group->names[igroup]);
    const int f = atom_fiber[i] = fiber->second;
    double u[3];
    domain->unmap(x[i], image[i], u);
    double *s = &sums[NSUM * f];
    for (int d = 0; d < 3; d++) s[d] += u[d];
    if (tag[i] == ends[2 * f + 1])
      for (int d = 0; d < 3; d++) s[3 + d] += u[d];
    else if (tag[i] == ends[2 * f])
      for (int d = 0; d < 3; d++) s[3 + d] -= u[d];
    s[6] += 1.0;
  }
  MPI_Allreduce(sums.data(), sums_all.data(), (int) sums.size(), MPI_DOUBLE, MPI_SUM, world);

  // per fiber, once: target centre t and linear part M of u -> t + M (u - c')
  for (size_t f = 0; f < fiber_mol.size(); f++) {
    const double *s = &sums_all[NSUM * f];
    const double c[3] = {s[0] / s[6], s[1] / s[6], s[2] / s[6]};
    double *t = &moves[NMOVE * f];
    double(*M)[3] = (double(*)[3]) & t[3];
    if (mode == AFFINE) {
      double eold[3], R[3][3];
      FC::matvec(Ai, &s[3], eold);
      FC::rotation_between(eold, &s[3], R);
      FC::matmul(R, Ai, M);
      for (int d = 0; d < 3; d++) t[d] = c[d];
    } else {
      memcpy(M, Ai, sizeof(Ai));
      const double rel[3] = {c[0] - domain->boxlo[0], c[1] - domain->boxlo[1],
                             c[2] - domain->boxlo[2]};
      FC::matvec(Ai, rel, t);
      for (int d = 0; d < 3; d++) t[d] += lo0[d];
    }
    // the centre itself, for the nodes' offsets below
    for (int d = 0; d < 3; d++) t[12 + d] = c[d];
  }

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *t = &moves[NMOVE * atom_fiber[i]];
    const double(*M)[3] = (const double(*)[3]) & t[3];
    double u[3], r[3], rn[3];
    domain->unmap(x[i], image[i], u);
    for (int d = 0; d < 3; d++) r[d] = u[d] - t[12 + d];
    FC::matvec(M, r, rn);
    // same image flags, new unwrapped position t + M r
    for (int d = 0; d < 3; d++) x[i][d] += t[d] + rn[d] - u[d];
  }
  nmoves++;
}

/* ---------------------------------------------------------------------- */

double FixFiberAffine::compute_scalar()
{
  return nmoves;
}

/* ----------------------------------------------------------------------
   per-atom snapshot (check_remap): moves with its atom; a new atom has none
------------------------------------------------------------------------- */

void FixFiberAffine::grow_arrays(int nmax)
{
  memory->grow(snap, nmax, NSNAP, "fiber/affine:snap");
}

void FixFiberAffine::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(snap[j], snap[i], NSNAP * sizeof(double));
}

void FixFiberAffine::set_arrays(int i)
{
  for (int k = 0; k < NSNAP; k++) snap[i][k] = NAN;
}

int FixFiberAffine::pack_exchange(int i, double *buf)
{
  memcpy(buf, snap[i], NSNAP * sizeof(double));
  return NSNAP;
}

int FixFiberAffine::unpack_exchange(int nlocal, double *buf)
{
  memcpy(snap[nlocal], buf, NSNAP * sizeof(double));
  return NSNAP;
}

/* ---------------------------------------------------------------------- */

double FixFiberAffine::memory_usage()
{
  const double nfibers = (double) fiber_mol.size();
  return nfibers *
      (3 * sizeof(tagint) + sizeof(int) + 2 * sizeof(void *) +
       (2 * NSUM + NMOVE) * sizeof(double)) +
      (double) atom->nmax * (NSNAP * sizeof(double) + sizeof(int));
}
