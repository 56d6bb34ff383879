/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Normal repulsion (Hertz or linear) between fiber segments (bonds) whose
// axes come closer than the fiber diameter. Every atom owns the segments to
// its bond partners with larger tags; the neighbor list of owners (cutoff
// D + 2 segmax) then visits every pair of segments that can touch exactly
// once. At each list build it is reduced to the segment pairs within D + skin
// (build_candidates), and force evaluations visit only those.

#include "pair_fiber_hertz.h"

#include "atom.h"
#include "atom_vec.h"
#include "bond.h"
#include "comm.h"
#include "compute_fiber_contacts.h"
#include "domain.h"
#include "error.h"
#include "fiber_compat.h"
#include "fiber_contact_laws.h"
#include "fiber_geometry.h"
#include "fiber_hessian.h"
#include "fiber_rows.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using FiberContact::Contact;
using FiberGeometry::SegmentPair;

// default segmax, relative to the longest equilibrium bond length
static constexpr double SEGMAX_MARGIN = 1.2;
// shorter segments, relative to segmax, have no reliable direction
static constexpr double SEGMIN_RELATIVE = 1.0e-9;
// the first int of the restart settings: "FF" and the layout's number, raised
// whenever the settings written change, so that read_restart stops on a file
// of another layout (layout 1, before law, had segmax's first bytes here)
// instead of reading its fields into the wrong settings
static constexpr int RESTART_LAYOUT = 0x46460002;

/* ---------------------------------------------------------------------- */

PairFiberHertz::PairFiberHertz(LAMMPS *lmp) :
    Pair(lmp), diam(nullptr), kn(nullptr), model(nullptr), segmax(0.0), segmax_user(0),
    law(FiberContact::NormalLaw::HERTZ), partner_tag(nullptr), partner(nullptr), bound(nullptr),
    nmax_partner(0), ncontact(0), nevaluation(0), contact_step(-1), record_step(-1), nrecord(0),
    records(nullptr), maxrecord(0)
{
  single_enable = 1;
  single_extra = 3;
  svector = new double[single_extra];
  restartinfo = 1;
  writedata = 1;
  // contact forces act at points between the atoms: virial tallied per contact
  no_virial_fdotr_compute = 1;
  comm_forward = 2;
  comm_reverse = 10;
  // the style sums its own ghost forces when newton is off
  comm_reverse_off = comm_reverse;
  nextra = 2;
  pvector = new double[nextra];
  pvector[0] = pvector[1] = 0.0;
}

/* ---------------------------------------------------------------------- */

PairFiberHertz::~PairFiberHertz()
{
  if (copymode) return;
  // computes are deleted after the pair style at shutdown (LAMMPS::destroy)
  if (modify) ComputeFiberContacts::records_gone(modify);
  delete[] pvector;
  delete[] svector;
  memory->sfree(partner_tag);
  memory->sfree(partner);
  memory->sfree(bound);
  memory->sfree(records);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(diam);
    memory->destroy(kn);
    memory->destroy(model);
  }
}

/* ----------------------------------------------------------------------
   the energy terms of the candidate pairs, the one loop behind the forces,
   the Hessian and single(): term(candidate, model, contact, sign,
   is_contact) for every joint saddle (sign -1) or maximum (+1) and every
   contact (+1, true), blend(model, nodes, blend) for every nearly parallel
   overlapping pair
------------------------------------------------------------------------- */

template <class Term, class Blend>
void PairFiberHertz::visit_pair(Candidate &cand, const Joints &jt, Term &&term, Blend &&blend)
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const int i = cand.i, ia = cand.ia, j = cand.j, jb = cand.jb;
  const FiberContact::Model &m = model[atom->type[i]][atom->type[j]];
  const SegmentPair c = FiberGeometry::segment_closest(x[i], x[ia], x[j], x[jb]);
  const double delta = m.diam - c.dist;
  if (delta <= 0.0) return;
  JointOverlap jo[8];
  const int njo = joint_overlaps(i, ia, j, jb, jt, c, m.diam, jo);
  for (int n = 0; n < njo; n++)
    term(cand, m,
         FiberContact::joint_contact(jo[n].joint, jo[n].q0, jo[n].q1, jo[n].c, jo[n].delta),
         jo[n].sign, false);
  if (minimum(i, ia, j, jb, jt, c))
    term(cand, m, FiberContact::segment_contact(i, ia, j, jb, c, delta), 1.0, true);
  FiberContact::Blend b;
  const int node[4] = {i, ia, j, jb};
  if (FiberContact::parallel_blend(x[i], x[ia], x[j], x[jb], m.normal, m.diam, b))
    blend(m, node, b);
}

template <class Term, class Blend> void PairFiberHertz::visit_terms(Term &&term, Blend &&blend)
{
  for (Candidate &cand : candidates)
    visit_pair(cand, joints[&cand - candidates.data()], term, blend);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  // without newton the integrator neither clears nor sums ghost forces; the
  // owner list is newton-on, so this style sums its own
  if (!force->newton) {
    for (int i = nlocal; i < nall; i++) f[i][0] = f[i][1] = f[i][2] = 0.0;
    if (eflag_atom) memset(&eatom[nlocal], 0, sizeof(double) * (nall - nlocal));
    if (vflag_atom) memset(&vatom[nlocal][0], 0, sizeof(double) * 6 * (nall - nlocal));
  }
  if (neighbor->ago == 0) {
    check_box();
    build_partners();
    check_segment_lengths();
    build_candidates();
    candidates_built();
  }

  ncontact = 0;
  nrecord = 0;
  contact_step = update->ntimestep;
  record_step = recording() ? contact_step : -1;
  visit_terms(
      [&](Candidate &cand, const FiberContact::Model &m, const Contact &ct, double sign,
          bool contact) {
        const double fn = normal_force(ct, m, sign, eflag);
        if (!contact) return;
        ncontact++;
        double ft = 0.0;
        const int stick = tangential(cand, ct, m, fn, ft);
        if (record_step >= 0) record(ct, fn, ft, stick);
      },
      [&](const FiberContact::Model &, const int(&node)[4], const FiberContact::Blend &b) {
        blend_force(node, b, eflag);
      });
  contacts_done();
  pvector[0] = ncontact;
  // counted once when compute pair sums over the ranks
  pvector[nextra - 1] = comm->me == 0 ? static_cast<double>(++nevaluation) : 0.0;

  if (!force->newton) comm_ghost_forces();
}

/* ----------------------------------------------------------------------
   at a neighbor list build: the segment pairs that can touch before the
   next build. LAMMPS rebuilds before any atom (box changes included) has
   moved by half the skin, so no point of a segment moves further and two
   segments approach by less than the skin: pairs apart by D + skin or more
   now cannot touch until then.
------------------------------------------------------------------------- */

void PairFiberHertz::build_candidates()
{
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const double skin = neighbor->skin;

  bound_segments();
  candidates.clear();
  joints.clear();
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double *bi = bound[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      const double reach = model[itype][jtype].diam + skin;
      // most owner pairs are out of reach: one test on their bounding spheres
      const double *bj = bound[j];
      const double sr = reach + bi[3] + bj[3];
      const double dx = bi[0] - bj[0], dy = bi[1] - bj[1], dz = bi[2] - bj[2];
      if (bi[3] < 0.0 || bj[3] < 0.0 || dx * dx + dy * dy + dz * dz >= sr * sr) continue;
      for (int ki = 0; ki < 2; ki++) {
        if (partner_tag[i][ki] <= tag[i]) continue;
        const int ia = partner[i][ki];
        for (int kj = 0; kj < 2; kj++) {
          if (partner_tag[j][kj] <= tag[j]) continue;
          const int jb = partner[j][kj];
          if (!within(i, ia, j, jb, reach)) continue;
          candidates.push_back({i, ia, j, jb, -1});
          joints.emplace_back();
          joints_at(i, ia, j, jb, joints.back());
        }
      }
    }
  }
}

/* ----------------------------------------------------------------------
   segments (a0,a1) and (b0,b1) of different fibers, or of one fiber without
   a shared node, whose axes are closer than reach
------------------------------------------------------------------------- */

bool PairFiberHertz::within(int a0, int a1, int b0, int b1, double reach) const
{
  // a segment of a ghost owner without its far node is out of reach
  if (b1 < 0) return false;
  const tagint *tag = atom->tag;
  if (tag[a0] == tag[b0] || tag[a0] == tag[b1] || tag[a1] == tag[b0] || tag[a1] == tag[b1])
    return false;

  // cheap rejection first: segments within reach have midpoints closer than
  // reach + (la + lb)/2 <= reach + segmax
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  double dm2 = 0.0;
  for (int d = 0; d < 3; d++) {
    const double dm = 0.5 * (x[a0][d] + x[a1][d] - x[b0][d] - x[b1][d]);
    dm2 += dm * dm;
  }
  if (dm2 > (reach + segmax) * (reach + segmax)) return false;
  return FiberGeometry::segment_closest(x[a0], x[a1], x[b0], x[b1]).dist < reach;
}

/* ----------------------------------------------------------------------
   overlapping segments are a contact where their closest points are a local
   minimum of the distance between the two fiber polylines
------------------------------------------------------------------------- */

bool PairFiberHertz::minimum(int a0, int a1, int b0, int b1, const Joints &jt,
                             const SegmentPair &c) const
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  return polyline_minimum(jt, 0, a0, a1, c.s, x[b0], x[b1]) &&
      polyline_minimum(jt, 2, b0, b1, c.t, x[a0], x[a1]) && corner_minimum(jt, a0, a1, b0, b1, c);
}

/* ----------------------------------------------------------------------
   closest points on a joint of each fiber (a corner of the four segment
   pairs around it): the distance is convex on each pair, polyline_minimum
   checked the pairs with one segment beyond a joint, so the corner is a
   local minimum if the pair of the two segments beyond both joints has its
   closest points there too. Nearly parallel fibers fall towards their
   crossing along that diagonal only.
------------------------------------------------------------------------- */

bool PairFiberHertz::corner_minimum(const Joints &jt, int a0, int a1, int b0, int b1,
                                    const SegmentPair &c) const
{
  if ((c.s > 0.0 && c.s < 1.0) || (c.t > 0.0 && c.t < 1.0)) return true;
  const int sa = (c.s == 0.0) ? 0 : 1, sb = (c.t == 0.0) ? 2 : 3;
  if (jt.state[sa] != OWN_JOINT || jt.state[sb] != OWN_JOINT) return true;
  const int ja = sa == 0 ? a0 : a1, jb = sb == 2 ? b0 : b1;
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const SegmentPair d = FiberGeometry::segment_closest(x[beyond_atom(jt, sa, ja)], x[ja],
                                                       x[beyond_atom(jt, sb, jb)], x[jb]);
  return d.s == 1.0 && d.t == 1.0;
}

/* ----------------------------------------------------------------------
   a closest point at parameter s of segment (n0,n1) to segment (q0,q1) is a
   local minimum of the polyline's distance unless it sits on a joint and the
   other segment at that joint comes closer. A joint belongs to one of its two
   segments (the one whose far node has the smaller tag), so that a contact on
   a joint is counted once. The segment's nodes are slots first, first + 1
   of jt.
------------------------------------------------------------------------- */

bool PairFiberHertz::polyline_minimum(const Joints &jt, int first, int n0, int n1, double s,
                                      const double *q0, const double *q1) const
{
  if (s > 0.0 && s < 1.0) return true;
  const int slot = first + (s == 0.0 ? 0 : 1);
  const int joint = (s == 0.0) ? n0 : n1;
  if (jt.state[slot] == FREE_END) return true;
  if (jt.state[slot] == OTHERS_JOINT) return false;
  return closest_at_joint(beyond_atom(jt, slot, joint), joint, q0, q1);
}

/* ----------------------------------------------------------------------
   the closest point of segment (arm, joint) to segment (q0,q1) is the
   joint: the one test behind the joint rule, the saddles and the maxima,
   so that they change in the same configuration
------------------------------------------------------------------------- */

bool PairFiberHertz::closest_at_joint(int arm, int joint, const double *q0, const double *q1) const
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  return FiberGeometry::segment_closest(x[arm], x[joint], q0, q1).s == 1.0;
}

/* ----------------------------------------------------------------------
   which of the joint's two partners lies beyond it, seen from far
------------------------------------------------------------------------- */

int PairFiberHertz::beyond(int joint, int far) const
{
  return (partner_tag[joint][0] == atom->tag[far]) ? 1 : 0;
}

/* ----------------------------------------------------------------------
   the topology at the four nodes of segments (a0,a1), (b0,b1), which stays
   as it is until the next neighbor list build: per node (slots a0, a1, b0,
   b1), what it is to its segment (free fiber end, a joint the segment owns
   by polyline_minimum's rule, or the other segment's joint) and the local
   index of the node beyond it on its fiber (-1 for none here)
------------------------------------------------------------------------- */

void PairFiberHertz::joints_at(int a0, int a1, int b0, int b1, Joints &jt) const
{
  const tagint *tag = atom->tag;
  const int node[4] = {a0, a1, b0, b1}, far[4] = {a1, a0, b1, b0};
  for (int k = 0; k < 4; k++) {
    const int b = beyond(node[k], far[k]);
    const tagint next = partner_tag[node[k]][b];
    jt.state[k] = (next == 0) ? FREE_END : (next > tag[far[k]]) ? OWN_JOINT : OTHERS_JOINT;
    jt.beyond[k] = partner[node[k]][b];
  }
}

/* ----------------------------------------------------------------------
   local index of the node beyond joint (slot of jt) on its fiber
------------------------------------------------------------------------- */

int PairFiberHertz::beyond_atom(const Joints &jt, int slot, int joint) const
{
  if (jt.beyond[slot] < 0)
    error->one(FLERR,
               "Pair fiber/hertz: the fiber node beyond node {} next to a contact is not a ghost "
               "atom; segments may be longer than segmax",
               atom->tag[joint]);
  return jt.beyond[slot];
}

/* ----------------------------------------------------------------------
   the critical points of the distance between the two fiber polylines,
   other than contacts (its minima), that sit on joints of the overlapping
   segments (a0,a1), (b0,b1): saddles, where a joint is a local maximum of
   the distance along its fiber and its nearest point on the other fiber a
   local minimum along that one, and maxima, where two joints face each
   other and each is a maximum along its fiber. The energy is that of the
   contacts minus the saddles plus the maxima, each of its own overlap
   (inclusion-exclusion over the overlap region): critical points appear and
   vanish in pairs of equal overlap (a contact sliding into a joint meets a
   saddle there, a saddle reaching a facing joint meets a maximum), so energy
   and force stay continuous. Each term is taken by one candidate pair: a
   saddle by the segment that owns its joint, against the segment of the
   other fiber that holds its nearest point (polyline_minimum's rule); a
   maximum by the two segments that own its joints.
------------------------------------------------------------------------- */

int PairFiberHertz::joint_overlaps(int a0, int a1, int b0, int b1, const Joints &jt,
                                   const SegmentPair &c, double d, JointOverlap out[8]) const
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const int seg[2][2] = {{a0, a1}, {b0, b1}};
  const double par[2] = {c.s, c.t};
  int n = 0;
  for (int side = 0; side < 2; side++) {
    const int q0 = seg[1 - side][0], q1 = seg[1 - side][1];
    for (int end = 0; end < 2; end++) {
      // the closest point of this segment must be away from the joint
      if (par[side] == static_cast<double>(end)) continue;
      const int joint = seg[side][end];
      if (jt.state[2 * side + end] != OWN_JOINT) continue;
      JointOverlap &jo = out[n];
      jo.c = FiberGeometry::segment_closest(x[joint], x[joint], x[q0], x[q1]);
      jo.delta = d - jo.c.dist;
      if (jo.delta <= 0.0) continue;
      // ... and so must the closest point of the segment on the joint's other side
      if (closest_at_joint(beyond_atom(jt, 2 * side + end, joint), joint, x[q0], x[q1])) continue;
      // the joint's overlap with the other fiber is taken off once: at the
      // segment of that fiber that holds the joint's nearest point
      if (!polyline_minimum(jt, 2 * (1 - side), q0, q1, jo.c.t, x[joint], x[joint])) continue;
      jo.joint = joint;
      jo.q0 = q0;
      jo.q1 = q1;
      jo.sign = -1.0;
      n++;
    }
  }
  for (int ea = 0; ea < 2; ea++) {
    const int ja = seg[0][ea], fa = seg[0][1 - ea];
    if (jt.state[ea] != OWN_JOINT) continue;
    for (int eb = 0; eb < 2; eb++) {
      const int jb = seg[1][eb], fb = seg[1][1 - eb];
      if (jt.state[2 + eb] != OWN_JOINT) continue;
      JointOverlap &jo = out[n];
      jo.c = FiberGeometry::segment_closest(x[ja], x[ja], x[jb], x[jb]);
      jo.delta = d - jo.c.dist;
      if (jo.delta <= 0.0 || !peak(beyond_atom(jt, ea, ja), ja, fa, x[jb]) ||
          !peak(beyond_atom(jt, 2 + eb, jb), jb, fb, x[ja]))
        continue;
      jo.joint = ja;
      jo.q0 = jo.q1 = jb;
      jo.sign = 1.0;
      n++;
    }
  }
  return n;
}

/* ----------------------------------------------------------------------
   the distance to point p falls away from the joint along both segments at
   it, (far, joint) and (other, joint): their closest points to p are off
   the joint
------------------------------------------------------------------------- */

bool PairFiberHertz::peak(int other, int joint, int far, const double *p) const
{
  return !closest_at_joint(far, joint, p, p) && !closest_at_joint(other, joint, p, p);
}

/* ----------------------------------------------------------------------
   sign times the normal law's force of the contact's overlap along its normal,
   shared between the nodes with the contact's weights; energy and virial
   tallied once per contact (the owner list is newton-on). Returns F_n.
------------------------------------------------------------------------- */

double PairFiberHertz::normal_force(const Contact &ct, const FiberContact::Model &m, double sign,
                                    int eflag)
{
  const double fn = m.normal.force(ct.delta);
  const double F[3] = {sign * fn * ct.c.n[0], sign * fn * ct.c.n[1], sign * fn * ct.c.n[2]};
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  for (int n = 0; n < 4; n++)
    for (int d = 0; d < 3; d++) f[ct.node[n]][d] += ct.w[n] * F[d];

  if (evflag) {
    const double sep[3] = {ct.c.dist * ct.c.n[0], ct.c.dist * ct.c.n[1], ct.c.dist * ct.c.n[2]};
    tally(ct, eflag ? sign * m.normal.energy(ct.delta, fn) : 0.0, F, sep);
  }
  return fn;
}

/* ----------------------------------------------------------------------
   the energy nearly parallel segments add to share their contact between
   the ends of their overlap (FiberContact::parallel_blend) and its force on
   their nodes; virial of the forces at the nodes, energy a quarter per node
------------------------------------------------------------------------- */

void PairFiberHertz::blend_force(const int (&node)[4], const FiberContact::Blend &b, int eflag)
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  for (int n = 0; n < 4; n++)
    for (int d = 0; d < 3; d++) f[node[n]][d] -= b.grad[3 * n + d];
  if (!evflag) return;
  double v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int n = 1; n < 4 && vflag_either; n++) {
    const double *g = &b.grad[3 * n];
    const double r[3] = {x[node[n]][0] - x[node[0]][0], x[node[n]][1] - x[node[0]][1],
                         x[node[n]][2] - x[node[0]][2]};
    v[0] -= r[0] * g[0];
    v[1] -= r[1] * g[1];
    v[2] -= r[2] * g[2];
    v[3] -= r[0] * g[1];
    v[4] -= r[0] * g[2];
    v[5] -= r[1] * g[2];
  }
  const double energy = eflag ? b.energy : 0.0;
  if (eflag_global) eng_vdwl += energy;
  if (vflag_global)
    for (int d = 0; d < 6; d++) virial[d] += v[d];
  if (eflag_atom)
    for (int n = 0; n < 4; n++) eatom[node[n]] += 0.25 * energy;
  if (vflag_atom)
    for (int n = 0; n < 4; n++)
      for (int d = 0; d < 6; d++) vatom[node[n]][d] += 0.25 * v[d];
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::record(const Contact &ct, double fn, double ft, int stick)
{
  if (nrecord == maxrecord) {
    maxrecord += 1024;
    records = (double(*)[C_NVALUES]) memory->srealloc(
        records, sizeof(double[C_NVALUES]) * maxrecord, "pair:records");
  }
  const tagint *tag = atom->tag;
  double *r = records[nrecord++];
  r[C_ID0] = tag[ct.node[0]];
  r[C_ID1] = tag[ct.node[1]];
  r[C_ID2] = tag[ct.node[2]];
  r[C_ID3] = tag[ct.node[3]];
  r[C_S] = ct.c.s;
  r[C_T] = ct.c.t;
  r[C_OVERLAP] = ct.delta;
  r[C_FN] = fn;
  r[C_FT] = ft;
  r[C_STICK] = stick;
}

/* ----------------------------------------------------------------------
   energy and virial of force +F at the first segment's point and -F at
   the second's, sep apart, shared between the nodes with the weights ct.w
------------------------------------------------------------------------- */

void PairFiberHertz::tally(const Contact &ct, double energy, const double F[3], const double sep[3])
{
  double v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (vflag_either) {
    v[0] = sep[0] * F[0];
    v[1] = sep[1] * F[1];
    v[2] = sep[2] * F[2];
    v[3] = sep[0] * F[1];
    v[4] = sep[0] * F[2];
    v[5] = sep[1] * F[2];
  }
  if (eflag_global) eng_vdwl += energy;
  if (vflag_global)
    for (int d = 0; d < 6; d++) virial[d] += v[d];
  // per-atom shares: half to each segment, split by the barycentric weights
  if (eflag_atom)
    for (int n = 0; n < 4; n++) eatom[ct.node[n]] += 0.5 * std::fabs(ct.w[n]) * energy;
  if (vflag_atom)
    for (int n = 0; n < 4; n++)
      for (int d = 0; d < 6; d++) vatom[ct.node[n]][d] += 0.5 * std::fabs(ct.w[n]) * v[d];
}

/* ----------------------------------------------------------------------
   per atom, a sphere (centre, radius) holding the segments it owns: the
   segment itself for one, the ball about the atom for two; radius -1 for
   none (or none with both nodes here)
------------------------------------------------------------------------- */

void PairFiberHertz::bound_segments()
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const tagint *tag = atom->tag;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) {
    double *b = bound[i];
    int nown = 0, last = -1;
    double r = -1.0;
    for (int k = 0; k < 2; k++) {
      const int p = partner[i][k];
      if (partner_tag[i][k] <= tag[i] || p < 0) continue;
      const double d[3] = {x[p][0] - x[i][0], x[p][1] - x[i][1], x[p][2] - x[i][2]};
      r = std::fmax(r, std::sqrt(FiberGeometry::dot(d, d)));
      nown++;
      last = p;
    }
    if (nown == 1) {
      for (int d = 0; d < 3; d++) b[d] = 0.5 * (x[i][d] + x[last][d]);
      b[3] = 0.5 * r;
    } else {
      for (int d = 0; d < 3; d++) b[d] = x[i][d];
      b[3] = r;
    }
  }
}

/* ----------------------------------------------------------------------
   bond partners of every owned and ghost atom, from the 1-2 special list;
   ghosts get their partners' tags by forward communication
------------------------------------------------------------------------- */

void PairFiberHertz::build_partners()
{
  if (atom->nmax > nmax_partner) {
    nmax_partner = atom->nmax;
    partner_tag = (tagint(*)[2]) memory->srealloc(partner_tag, sizeof(tagint[2]) * nmax_partner,
                                                  "pair:partner_tag");
    partner = (int(*)[2]) memory->srealloc(partner, sizeof(int[2]) * nmax_partner, "pair:partner");
    bound = (double(*)[4]) memory->srealloc(bound, sizeof(double[4]) * nmax_partner, "pair:bound");
  }

  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  int **nspecial = atom->nspecial;
  tagint **special = atom->special;
  int flag = 0;
  for (int i = 0; i < nlocal; i++) {
    const int n12 = nspecial[i][0];
    if (n12 > 2) flag = 1;
    partner_tag[i][0] = n12 > 0 ? special[i][0] : 0;
    partner_tag[i][1] = n12 > 1 ? special[i][1] : 0;
  }
  int flagall;
  MPI_Allreduce(&flag, &flagall, 1, MPI_INT, MPI_MAX, world);
  if (flagall)
    error->all(FLERR,
               "Pair fiber/hertz: an atom has more than 2 bond partners; fibers must be "
               "linear chains of bonds");

  FiberLammps::forward_comm(comm, this);

  // every node a contact needs is within the neighbor cutoff D + 2 segmax
  // (+ skin) of an owned atom, so the default ghost cutoff holds them; a
  // ghost whose bond partner is beyond it (only a far image is found) gets -1
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const double lmax2 = segmax * segmax;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 2; k++) {
      int j = partner_tag[i][k] ? domain->closest_image(i, atom->map(partner_tag[i][k])) : -1;
      if (j >= 0 && i >= nlocal) {
        const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        if (FiberGeometry::dot(d, d) > lmax2) j = -1;
      }
      partner[i][k] = j;
    }
}

/* ----------------------------------------------------------------------
   periodic images of one segment must be told apart by closest image
------------------------------------------------------------------------- */

void PairFiberHertz::check_box()
{
  for (int d = 0; d < 3; d++)
    if (domain->periodicity[d] && 2.0 * segmax >= domain->prd[d])
      error->all(FLERR,
                 "Pair style fiber/hertz: box length {:.6g} in dimension {} must exceed twice "
                 "segmax {:.6g}",
                 domain->prd[d], d, segmax);
}

/* ----------------------------------------------------------------------
   the cutoffs assume no segment is longer than segmax; the joint rule needs
   every segment to have a direction (no two consecutive nodes at one place)
------------------------------------------------------------------------- */

void PairFiberHertz::check_segment_lengths()
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const tagint *tag = atom->tag;
  // squared lengths: the largest, and minus the smallest (one MPI_MAX)
  double ext[2] = {0.0, -HUGE_VAL};
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 2; k++) {
      if (partner_tag[i][k] <= tag[i]) continue;
      const int j = partner[i][k];
      const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double l2 = FiberGeometry::dot(d, d);
      ext[0] = std::fmax(ext[0], l2);
      ext[1] = std::fmax(ext[1], -l2);
    }
  double extall[2];
  MPI_Allreduce(ext, extall, 2, MPI_DOUBLE, MPI_MAX, world);
  const double lmax = std::sqrt(extall[0]), lmin = std::sqrt(std::fmax(-extall[1], 0.0));
  if (lmax > segmax)
    error->all(FLERR,
               "Pair fiber/hertz: a segment of length {:.6g} is longer than segmax {:.6g}; "
               "set a larger segmax in pair_style",
               lmax, segmax);
  if (lmin <= SEGMIN_RELATIVE * segmax)
    error->all(FLERR,
               "Pair fiber/hertz: a segment of length {:.6g} is shorter than {:.3g} segmax "
               "(two consecutive nodes of a fiber at one place); zero-length segments are "
               "not supported",
               lmin, SEGMIN_RELATIVE);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::comm_ghost_forces()
{
  FiberLammps::reverse_comm(comm, this);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(diam, n + 1, n + 1, "pair:diam");
  memory->create(kn, n + 1, n + 1, "pair:kn");
  memory->create(model, n + 1, n + 1, "pair:model");
}

/* ----------------------------------------------------------------------
   pair_style fiber/hertz [segmax L] [law hertz|linear]
------------------------------------------------------------------------- */

void PairFiberHertz::settings(int narg, char **arg)
{
  segmax_user = 0;
  law = FiberContact::NormalLaw::HERTZ;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "segmax") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Pair style fiber/hertz: segmax needs a value");
      segmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (segmax <= 0.0)
        error->all(FLERR, "Pair style fiber/hertz: segmax = {} must be > 0", segmax);
      segmax_user = 1;
      iarg += 2;
    } else if (strcmp(arg[iarg], "law") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Pair style fiber/hertz: law needs a value");
      if (strcmp(arg[iarg + 1], "hertz") == 0)
        law = FiberContact::NormalLaw::HERTZ;
      else if (strcmp(arg[iarg + 1], "linear") == 0)
        law = FiberContact::NormalLaw::LINEAR;
      else
        error->all(FLERR, "Pair style fiber/hertz: law {} unknown (allowed: hertz, linear)",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Pair style fiber/hertz: unknown keyword {} (allowed: law, segmax)",
                 arg[iarg]);
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J D k_n
------------------------------------------------------------------------- */

void PairFiberHertz::coeff(int narg, char **arg)
{
  if (narg != 4)
    error->all(FLERR, "Pair fiber/hertz coefficients need 4 arguments (I J D k_n), got {}", narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double d_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double kn_one = utils::numeric(FLERR, arg[3], false, lmp);
  if (d_one <= 0.0) error->all(FLERR, "Pair fiber/hertz: diameter D = {} must be > 0", d_one);
  if (kn_one <= 0.0) error->all(FLERR, "Pair fiber/hertz: k_n = {} must be > 0", kn_one);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      diam[i][j] = d_one;
      kn[i][j] = kn_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Pair fiber/hertz: no type pair in {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::init_style()
{
  if (atom->molecular != Atom::MOLECULAR || !atom->avec->bonds_allow)
    error->all(FLERR, "Pair style fiber/hertz needs an atom style with bonds (fiber segments)");
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Pair style fiber/hertz needs an atom map");
  if (force->special_lj[1] != 1.0 || force->special_lj[2] != 1.0 || force->special_lj[3] != 1.0)
    error->all(FLERR,
               "Pair style fiber/hertz needs special_bonds lj 1 1 1: segments of one fiber "
               "touch through pairs of its own atoms");
  if (!force->bond) error->all(FLERR, "Pair style fiber/hertz needs a bond style");

  if (!segmax_user) {
    double lmax = 0.0;
    for (int t = 1; t <= atom->nbondtypes; t++)
      lmax = std::fmax(lmax, force->bond->equilibrium_distance(t));
    segmax = SEGMAX_MARGIN * lmax;
  }

  check_box();

  FiberLammps::request_newton_list(neighbor, this, instance_me);
}

/* ---------------------------------------------------------------------- */

double PairFiberHertz::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    diam[i][j] = mix_distance(diam[i][i], diam[j][j]);
    kn[i][j] = sqrt(kn[i][i] * kn[j][j]);
  }
  diam[j][i] = diam[i][j];
  kn[j][i] = kn[i][j];
  // frictionless until a style with friction sets the spring
  const FiberContact::NormalLaw normal = {kn[i][j],
                                          static_cast<FiberContact::NormalLaw::Kind>(law)};
  model[i][j] = model[j][i] = {diam[i][j], normal, {0.0, 0.0}};
  return diam[i][j] + 2.0 * segmax;
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&diam[i][j], sizeof(double), 1, fp);
        fwrite(&kn[i][j], sizeof(double), 1, fp);
      }
    }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) {
          utils::sfread(FLERR, &diam[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &kn[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&diam[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&kn[i][j], 1, MPI_DOUBLE, 0, world);
      }
    }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::write_restart_settings(FILE *fp)
{
  fwrite(&RESTART_LAYOUT, sizeof(int), 1, fp);
  fwrite(&segmax, sizeof(double), 1, fp);
  fwrite(&segmax_user, sizeof(int), 1, fp);
  fwrite(&mix_flag, sizeof(int), 1, fp);
  fwrite(&law, sizeof(int), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::read_restart_settings(FILE *fp)
{
  int layout = 0;
  if (comm->me == 0) utils::sfread(FLERR, &layout, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&layout, 1, MPI_INT, 0, world);
  if (layout != RESTART_LAYOUT)
    error->all(FLERR,
               "Pair style {}: restart file of another FIBERFRIC layout (tag {:#x}, this "
               "version reads {:#x}); write it again with this version or start from a data file",
               force->pair_style, static_cast<unsigned>(layout),
               static_cast<unsigned>(RESTART_LAYOUT));
  if (comm->me == 0) {
    utils::sfread(FLERR, &segmax, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &segmax_user, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &mix_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &law, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&segmax, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&segmax_user, 1, MPI_INT, 0, world);
  MPI_Bcast(&mix_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&law, 1, MPI_INT, 0, world);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) fprintf(fp, "%d %.15g %.15g\n", i, diam[i][i], kn[i][i]);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fprintf(fp, "%d %d %.15g %.15g\n", i, j, diam[i][j], kn[i][j]);
}

/* ----------------------------------------------------------------------
   the contacts between the segments owned by atoms i and j, as the last
   force evaluation left them: their energy (normal terms, parallel blend and,
   with friction, the springs); svector: the sum of their F_n, of their
   |F_t| and the number that stick. fforce is 0: contact forces act at the
   closest points of the segments, not along the line between i and j.
------------------------------------------------------------------------- */

double PairFiberHertz::single(int i, int j, int /*itype*/, int /*jtype*/, double /*rsq*/,
                              double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  fforce = 0.0;
  for (int n = 0; n < single_extra; n++) svector[n] = 0.0;
  const tagint *tag = atom->tag;
  double energy = 0.0;
  for (int ki = 0; ki < 2; ki++) {
    if (partner_tag[i][ki] <= tag[i]) continue;
    for (int kj = 0; kj < 2; kj++) {
      if (partner_tag[j][kj] <= tag[j]) continue;
      Candidate cand{i, partner[i][ki], j, partner[j][kj], -1};
      Joints jt;
      joints_at(cand.i, cand.ia, cand.j, cand.jb, jt);
      visit_pair(
          cand, jt,
          [&](Candidate &, const FiberContact::Model &m, const Contact &ct, double sign,
              bool contact) {
            const double fn = m.normal.force(ct.delta);
            energy += sign * m.normal.energy(ct.delta, fn);
            if (!contact) return;
            double ft = 0.0;
            svector[0] += fn;
            svector[2] += spring_now(ct, m, ft, energy);
            svector[1] += ft;
          },
          [&](const FiberContact::Model &, const int(&)[4], const FiberContact::Blend &b) {
            energy += b.energy;
          });
    }
  }
  return energy;
}

/* ----------------------------------------------------------------------
   per type pair: "d" (D) and "kn"; the package's computes use the typed
   accessors of the header instead
------------------------------------------------------------------------- */

void *PairFiberHertz::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "d") == 0) return (void *) diam;
  if (strcmp(str, "kn") == 0) return (void *) kn;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

PairFiberHertz *PairFiberHertz::defined(LAMMPS *lmp, const char *who, int need)
{
  auto *pair = dynamic_cast<PairFiberHertz *>(lmp->force->pair_match("^fiber/hertz", 0));
  if (!pair || need == ANY_STEP) return pair;
  const bigint step = need == RECORDS ? pair->record_step : pair->contact_step;
  if (step != lmp->update->ntimestep)
    lmp->error->all(FLERR,
                    "{}: pair style {} has no contacts of step {} (it or the compute is new since "
                    "the last run); do a run 0 first",
                    who, lmp->force->pair_style, lmp->update->ntimestep);
  return pair;
}

/* ---------------------------------------------------------------------- */

int PairFiberHertz::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                      int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = ubuf(partner_tag[list[k]][0]).d;
    buf[m++] = ubuf(partner_tag[list[k]][1]).d;
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    partner_tag[i][0] = (tagint) ubuf(buf[m++]).i;
    partner_tag[i][1] = (tagint) ubuf(buf[m++]).i;
  }
}

/* ---------------------------------------------------------------------- */

int PairFiberHertz::pack_reverse_comm(int n, int first, double *buf)
{
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int d = 0; d < 3; d++) buf[m++] = f[i][d];
    if (eflag_atom) buf[m++] = eatom[i];
    if (vflag_atom)
      for (int d = 0; d < 6; d++) buf[m++] = vatom[i][d];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairFiberHertz::unpack_reverse_comm(int n, int *list, double *buf)
{
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    for (int d = 0; d < 3; d++) f[i][d] += buf[m++];
    if (eflag_atom) eatom[i] += buf[m++];
    if (vflag_atom)
      for (int d = 0; d < 6; d++) vatom[i][d] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double PairFiberHertz::memory_usage()
{
  return Pair::memory_usage() +
      (double) nmax_partner * (sizeof(tagint[2]) + sizeof(int[2]) + sizeof(double[4])) +
      (double) candidates.capacity() * sizeof(Candidate) +
      (double) joints.capacity() * sizeof(Joints);
}

/* ----------------------------------------------------------------------
   the Hessian of the normal terms at the configuration of the last force
   evaluation: each term's closest points move with its nodes, a point on a
   segment end (joint, fiber end) stays there
------------------------------------------------------------------------- */

void PairFiberHertz::add_hessian(FiberHessianSink &sink)
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  visit_terms(
      [&](Candidate &, const FiberContact::Model &m, const Contact &ct, double sign, bool) {
        bool free_s, free_t;
        FiberHessian::free_parameters(ct, free_s, free_t);
        double H[12][12];
        FiberHessian::normal_term(x[ct.node[0]], x[ct.node[1]], x[ct.node[2]], x[ct.node[3]], ct.c,
                                  free_s, free_t, m.normal, m.diam, sign, H);
        sink.add(ct.node, H);
      },
      [&](const FiberContact::Model &m, const int(&node)[4], const FiberContact::Blend &b) {
        double H[12][12];
        FiberHessian::parallel_blend(x[node[0]], x[node[1]], x[node[2]], x[node[3]], m.normal,
                                     m.diam, b, H);
        sink.add(node, H);
      });
}
