/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// fiber/hertz with static (Coulomb) friction: each contact holds a spring
// between anchors fixed on the two fibers, kept per contact by the internal
// fix FIBER_SPRINGS.

#include "pair_fiber_hertz_history.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fiber_compat.h"
#include "fiber_contact_laws.h"
#include "fiber_hessian.h"
#include "fiber_rows.h"
#include "fix_fiber_springs.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using FiberContact::Contact;
using FiberContact::Spring;

// one fixed ID, as pair granular has, so that read_restart finds the springs
// whatever pair styles the writing run made before
static constexpr char HISTORY_ID[] = "FIBER_SPRINGS";

// default k_t: secant normal stiffness F_n/delta of the Hertz law at 1%
// overlap, under law linear too (the friction stays the paper's)
static constexpr double KT_OVERLAP = 0.01;

/* ---------------------------------------------------------------------- */

PairFiberHertzHistory::PairFiberHertzHistory(LAMMPS *lmp) :
    PairFiberHertz(lmp), gamma(nullptr), kt_set(nullptr), kt(nullptr), truncate(0),
    springs(nullptr), placed(false), nstick(0), nbreak(0), nover(0), nbreak_total(0.0),
    espring(0.0), hold(false), keep_terms(false)
{
  delete[] pvector;
  nextra = 6;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;

  // placeholder for the history fix so that fixes keep the input's order.
  // LAMMPS before 4 Feb 2025 makes no fix before the simulation box exists
  // (pair_style before read_data): there it comes with the coefficients
  // (read_data's, pair_coeff) or at the latest with init_style
  if (domain->box_exist || FIBERFRIC_DUMMY_BEFORE_BOX) place_history();
}

/* ----------------------------------------------------------------------
   the placeholder fix, once. The springs are one fix of a fixed ID, so
   there can be one such style (the style it replaces is deleted before it
   is made); a fix of that ID that this style did not make is another's.
------------------------------------------------------------------------- */

void PairFiberHertzHistory::place_history()
{
  if (placed) return;
  if (FiberLammps::fix_by_id(modify, HISTORY_ID) ||
      FiberLammps::fix_by_id(modify, std::string(HISTORY_ID) + "_DUMMY"))
    error->all(FLERR, "Pair style fiber/hertz/history can be used only once in pair_style hybrid");
  modify->add_fix(std::string(HISTORY_ID) + "_DUMMY all DUMMY");
  placed = true;
}

/* ---------------------------------------------------------------------- */

PairFiberHertzHistory::~PairFiberHertzHistory()
{
  if (copymode) return;
  if (placed) modify->delete_fix(springs ? HISTORY_ID : std::string(HISTORY_ID) + "_DUMMY");
  if (allocated) {
    memory->destroy(gamma);
    memory->destroy(kt_set);
    memory->destroy(kt);
  }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::compute(int eflag, int vflag)
{
  if (springs) {
    const FixFiberSprings::Evaluation ev = springs->begin_evaluation();
    // a line search's trial evaluation replaces the one before it, and so
    // do its breaks
    if (ev.trial) nbreak_total -= nbreak;
    if (ev.renumbered)
      for (Candidate &cand : candidates) cand.spring = -1;
  }
  nstick = nbreak = nover = 0;
  espring = 0.0;
  spring_terms.clear();
  PairFiberHertz::compute(eflag, vflag);
  nbreak_total += nbreak;
  pvector[1] = nstick;
  pvector[2] = nbreak;
  pvector[3] = nbreak_total;
  pvector[4] = espring;
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::candidates_built()
{
  if (springs) springs->load();
}

/* ----------------------------------------------------------------------
   the spring of a contact: the one this pair of segments held in the last
   force evaluation. A contact without one waits for the end of the
   evaluation (contacts_done), when the springs let go of on every rank
   are known.
------------------------------------------------------------------------- */

int PairFiberHertzHistory::tangential(Candidate &cand, const Contact &ct,
                                      const FiberContact::Model &m, double fn, double &ftmag)
{
  ftmag = 0.0;
  if (!springs || !m.frictional()) return 0;
  const tagint *tag = atom->tag;
  const tagint seg[4] = {tag[ct.node[0]], tag[ct.node[1]], tag[ct.node[2]], tag[ct.node[3]]};
  int orient = 0;
  const int slot = springs->find(seg, cand.spring, orient);
  if (slot < 0) {
    pending.push_back(
        {ct, fn, &m, static_cast<int>(&cand - candidates.data()), record_step >= 0 ? nrecord : -1});
    return 0;
  }
  return pull(cand, slot, orient, ct, m, fn, ftmag);
}

/* ----------------------------------------------------------------------
   spring slot (orientation orient) pulled by the separation of its anchors,
   material points of the two fibers, across contact ct; it holds (returns 1,
   its force applied, and it is cand's spring) until Coulomb breaks it, or
   slides to the bound as a new spring (slip truncate)
------------------------------------------------------------------------- */

int PairFiberHertzHistory::pull(Candidate &cand, int slot, int orient, const Contact &ct,
                                const FiberContact::Model &m, double fn, double &ftmag)
{
  Spring s = orient > 0 ? springs->spring(slot) : springs->spring(slot).swapped();
  int node[4];
  double sep[3];
  if (!anchors_at(s, ct, node, sep))
    error->one(FLERR,
               "Pair fiber/hertz/history: an anchor node of the spring at atoms {} {} is not a "
               "ghost atom; segments may be longer than segmax",
               (tagint) s.a0, (tagint) s.b0);
  const tagint *tag = atom->tag;
  double ft[3];
  cand.spring = slot;
  bool slid = false;
  // a truncated spring is never held: its slide is continuous in the
  // positions, and its Jacobian (the consistent tangent) is known
  if (hold && !m.spring.truncate) {
    if (!m.spring.within(m.spring.held(sep, ct.c.n, ft), fn)) nover++;
  } else if (!m.spring.force(sep, ct.c.n, fn, ft)) {
    springs->release(slot);
    nbreak++;
    if (!m.spring.truncate) return 0;
    const FiberLammps::Rows x = FiberLammps::rows(atom->x);
    double u[3], v[3], ds, dt;
    for (int d = 0; d < 3; d++) {
      u[d] = x[ct.node[1]][d] - x[ct.node[0]][d];
      v[d] = x[ct.node[3]][d] - x[ct.node[2]][d];
    }
    m.spring.slide(sep, ct.c.n, fn, u, v, ds, dt);
    const tagint seg[4] = {tag[ct.node[0]], tag[ct.node[1]], tag[ct.node[2]], tag[ct.node[3]]};
    s = {seg[0], seg[1], seg[2], seg[3], ct.c.s + ds, ct.c.t + dt, seg[0], seg[1], seg[2], seg[3]};
    cand.spring = springs->add(s);
    anchors_at(s, ct, node, sep);
    m.spring.held(sep, ct.c.n, ft);
    slid = true;
  }
  s.h0 = tag[ct.node[0]];
  s.h1 = tag[ct.node[1]];
  s.h2 = tag[ct.node[2]];
  s.h3 = tag[ct.node[3]];
  springs->hold(cand.spring, s);

  const Contact anchors = FiberContact::segment_contact(node[0], node[1], node[2], node[3],
                                                        {s.s0, s.t0, 0.0, {}}, ct.delta);
  const FiberLammps::Rows f = FiberLammps::rows(atom->f);
  for (int n = 0; n < 4; n++)
    for (int d = 0; d < 3; d++) f[anchors.node[n]][d] += anchors.w[n] * ft[d];
  keep_term(node, s.s0, s.t0, ct, m, fn, slid);
  nstick++;
  espring += m.spring.energy(ft);
  ftmag = sqrt(FiberGeometry::dot(ft, ft));
  if (evflag) tally(anchors, 0.0, ft, sep);
  return 1;
}

/* ----------------------------------------------------------------------
   the Jacobian term of a spring anchored at s0 of (node[0],node[1]) and t0
   of (node[2],node[3]) across contact ct, kept for add_hessian while
   fiber/newton runs; slid: it slid to the bound in this evaluation
------------------------------------------------------------------------- */

void PairFiberHertzHistory::keep_term(const int node[4], double s0, double t0, const Contact &ct,
                                      const FiberContact::Model &m, double fn, bool slid)
{
  if (!keep_terms) return;
  SpringTerm t{{node[0], node[1], node[2], node[3], ct.node[0], ct.node[1], ct.node[2], ct.node[3]},
               s0,
               t0,
               m.spring.kt,
               ct.c,
               false,
               false,
               m.spring.gamma,
               fn,
               -m.normal.stiffness(ct.delta),
               slid,
               slid};
  FiberHessian::free_parameters(ct, t.free_s, t.free_t);
  spring_terms.push_back(t);
}

/* ----------------------------------------------------------------------
   the spring that holds contact ct now (single()): its elastic force, which
   the last evaluation left within the Coulomb bound
------------------------------------------------------------------------- */

int PairFiberHertzHistory::spring_now(const Contact &ct, const FiberContact::Model &m,
                                      double &ftmag, double &energy)
{
  ftmag = 0.0;
  if (!springs || !m.frictional()) return 0;
  const tagint *tag = atom->tag;
  const tagint seg[4] = {tag[ct.node[0]], tag[ct.node[1]], tag[ct.node[2]], tag[ct.node[3]]};
  int orient = 0;
  const int slot = springs->holding(seg, orient);
  if (slot < 0) return 0;
  int node[4];
  double sep[3], ft[3];
  if (!anchors_at(orient > 0 ? springs->spring(slot) : springs->spring(slot).swapped(), ct, node,
                  sep))
    return 0;
  m.spring.held(sep, ct.c.n, ft);
  energy += m.spring.energy(ft);
  ftmag = sqrt(FiberGeometry::dot(ft, ft));
  return 1;
}

/* ----------------------------------------------------------------------
   after the loop over candidates: the contacts that did not find the spring
   they held (new contacts, and contacts that slid across a joint onto other
   segments) and the springs whose last holder is no contact any more meet,
   over all ranks. Each such spring goes to the contact it belongs to
   (Spring::holds) with the smallest tangential anchor separation; the
   same rule on every rank, so the result does not depend on which rank
   computes which contact. The others make new springs at their contact
   points; springs no contact takes are gone (separation).
------------------------------------------------------------------------- */

void PairFiberHertzHistory::contacts_done()
{
  if (!springs) return;
  const std::vector<Spring> released = springs->released([this](const Spring &s) {
    return holder_touches(s);
  });
  const std::vector<Spring> &let_go = springs->let_go(released, !pending.empty());

  // this rank's claims, for the let-go springs that belong to a waiting
  // contact and whose anchors are here
  const tagint *tag = atom->tag;
  std::vector<FixFiberSprings::Claim> claims;
  std::vector<int> near;
  for (size_t p = 0; p < pending.size() && !let_go.empty(); p++) {
    const Contact &ct = pending[p].contact;
    const tagint seg[4] = {tag[ct.node[0]], tag[ct.node[1]], tag[ct.node[2]], tag[ct.node[3]]};
    springs->near_let_go(seg, near);
    for (const int r : near) {
      const int orient = let_go[r].holds(seg[0], seg[1], seg[2], seg[3]);
      if (!orient) continue;
      const double sep = separation(orient > 0 ? let_go[r] : let_go[r].swapped(), ct);
      if (sep >= 0.0)
        claims.push_back(
            {sep, r, {seg[0], seg[1], seg[2], seg[3]}, comm->me, static_cast<std::int64_t>(p)});
    }
  }
  const std::vector<int> given = let_go.empty()
      ? std::vector<int>(pending.size(), -1)
      : springs->match(claims, static_cast<int>(pending.size()));

  for (size_t p = 0; p < pending.size(); p++) {
    const Pending &pc = pending[p];
    const Contact &ct = pc.contact;
    const tagint seg[4] = {tag[ct.node[0]], tag[ct.node[1]], tag[ct.node[2]], tag[ct.node[3]]};
    Candidate &cand = candidates[pc.candidate];
    double ft = 0.0;
    int stick = 1;
    if (given[p] >= 0) {
      const int slot = springs->adopt(given[p]);
      stick = pull(cand, slot, springs->spring(slot).holds(seg[0], seg[1], seg[2], seg[3]), ct,
                   *pc.model, pc.fn, ft);
    } else {
      // new spring at the contact points: no tangential force yet
      cand.spring = springs->add(
          {seg[0], seg[1], seg[2], seg[3], ct.c.s, ct.c.t, seg[0], seg[1], seg[2], seg[3]});
      // it pulls from the next evaluation on, which the step solved from
      // this one's Hessian already reaches
      keep_term(ct.node, ct.c.s, ct.c.t, ct, *pc.model, pc.fn, false);
      nstick++;
    }
    if (pc.record >= 0) {
      records[pc.record][C_FT] = ft;
      records[pc.record][C_STICK] = stick;
    }
  }
  pending.clear();
}

/* ----------------------------------------------------------------------
   tangential separation of the anchors of spring s (oriented as contact ct)
   across ct; -1 if an anchor node is not on this rank
------------------------------------------------------------------------- */

double PairFiberHertzHistory::separation(const Spring &s, const Contact &ct) const
{
  int node[4];
  double sep[3];
  if (!anchors_at(s, ct, node, sep)) return -1.0;
  const double sn = FiberGeometry::dot(sep, ct.c.n);
  double t2 = 0.0;
  for (int d = 0; d < 3; d++) t2 += (sep[d] - sn * ct.c.n[d]) * (sep[d] - sn * ct.c.n[d]);
  return sqrt(t2);
}

/* ----------------------------------------------------------------------
   the segment pair that held spring s is still a contact: overlapping, at
   a local minimum of the polylines' distance. A rank without the nodes
   that decide it (the pair at the edge of its ghosts) answers true: it
   computes no contact there and leaves the spring to the rank that does.
------------------------------------------------------------------------- */

bool PairFiberHertzHistory::holder_touches(const Spring &s) const
{
  const int h0 = atom->map(s.h0);
  if (h0 < 0) return true;
  const int h1 = domain->closest_image(h0, atom->map(s.h1));
  const int h2 = domain->closest_image(h0, atom->map(s.h2));
  if (h1 < 0 || h2 < 0) return true;
  const int h3 = domain->closest_image(h2, atom->map(s.h3));
  if (h3 < 0) return true;
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const FiberGeometry::SegmentPair c = FiberGeometry::segment_closest(x[h0], x[h1], x[h2], x[h3]);
  if (c.dist >= model[atom->type[h0]][atom->type[h2]].diam) return false;
  if (!next_known(h0, h1, c.s) || !next_known(h2, h3, c.t)) return true;
  Joints jt;
  joints_at(h0, h1, h2, h3, jt);
  return minimum(h0, h1, h2, h3, jt, c);
}

/* ----------------------------------------------------------------------
   the node beyond the joint that a closest point at parameter s of segment
   (n0,n1) sits on is here (or there is none): the joint rule can be applied
------------------------------------------------------------------------- */

bool PairFiberHertzHistory::next_known(int n0, int n1, double s) const
{
  if (s > 0.0 && s < 1.0) return true;
  const int joint = (s == 0.0) ? n0 : n1, far = (s == 0.0) ? n1 : n0;
  const int k = beyond(joint, far);
  return partner_tag[joint][k] == 0 || partner[joint][k] >= 0;
}

/* ----------------------------------------------------------------------
   local index of anchor node t of a spring at the contact segment (n0,n1):
   one of its nodes or a bond partner of one; -1 if not here
------------------------------------------------------------------------- */

int PairFiberHertzHistory::anchor_node(tagint t, int n0, int n1) const
{
  const tagint *tag = atom->tag;
  if (t == tag[n0]) return n0;
  if (t == tag[n1]) return n1;
  for (const int n : {n0, n1})
    for (int k = 0; k < 2; k++)
      if (partner_tag[n][k] == t) return partner[n][k];
  return -1;
}

/* ----------------------------------------------------------------------
   local indices of the anchor segments' nodes of spring s (oriented as
   contact ct) and the separation of its anchors; false if a node is not here
------------------------------------------------------------------------- */

bool PairFiberHertzHistory::anchors_at(const Spring &s, const Contact &ct, int node[4],
                                       double sep[3]) const
{
  node[0] = anchor_node(s.a0, ct.node[0], ct.node[1]);
  node[1] = anchor_node(s.a1, ct.node[0], ct.node[1]);
  node[2] = anchor_node(s.b0, ct.node[2], ct.node[3]);
  node[3] = anchor_node(s.b1, ct.node[2], ct.node[3]);
  if (node[0] < 0 || node[1] < 0 || node[2] < 0 || node[3] < 0) return false;
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const double *a0 = x[node[0]], *a1 = x[node[1]], *b0 = x[node[2]], *b1 = x[node[3]];
  for (int d = 0; d < 3; d++)
    sep[d] = (a0[d] + s.s0 * (a1[d] - a0[d])) - (b0[d] + s.t0 * (b1[d] - b0[d]));
  return true;
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::allocate()
{
  PairFiberHertz::allocate();
  const int n = atom->ntypes;
  memory->create(gamma, n + 1, n + 1, "pair:gamma");
  memory->create(kt_set, n + 1, n + 1, "pair:kt_set");
  memory->create(kt, n + 1, n + 1, "pair:kt");
}

/* ----------------------------------------------------------------------
   pair_style fiber/hertz/history [segmax L] [law hertz|linear] [slip remove|truncate]
------------------------------------------------------------------------- */

void PairFiberHertzHistory::settings(int narg, char **arg)
{
  truncate = 0;
  std::vector<char *> base;    // fiber/hertz's own keywords
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg)
      error->all(FLERR, "Pair style fiber/hertz/history: keyword {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "slip") == 0) {
      if (strcmp(arg[iarg + 1], "remove") == 0)
        truncate = 0;
      else if (strcmp(arg[iarg + 1], "truncate") == 0)
        truncate = 1;
      else
        error->all(FLERR,
                   "Pair style fiber/hertz/history: slip {} unknown (allowed: remove, truncate)",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "segmax") == 0 || strcmp(arg[iarg], "law") == 0) {
      base.push_back(arg[iarg]);
      base.push_back(arg[iarg + 1]);
    } else
      error->all(FLERR,
                 "Pair style fiber/hertz/history: unknown keyword {} (allowed: law, segmax, "
                 "slip)",
                 arg[iarg]);
  }
  PairFiberHertz::settings(static_cast<int>(base.size()), base.data());
}

/* ----------------------------------------------------------------------
   pair_coeff I J D k_n gamma_S [k_t]
------------------------------------------------------------------------- */

void PairFiberHertzHistory::coeff(int narg, char **arg)
{
  if (narg != 5 && narg != 6)
    error->all(FLERR,
               "Pair fiber/hertz/history coefficients need 5 or 6 arguments "
               "(I J D k_n gamma_S [k_t]), got {}",
               narg);
  const double gamma_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double kt_one = narg == 6 ? utils::numeric(FLERR, arg[5], false, lmp) : 0.0;
  if (gamma_one < 0.0)
    error->all(FLERR, "Pair fiber/hertz/history: gamma_S = {} must be >= 0", gamma_one);
  if (narg == 6 && kt_one <= 0.0)
    error->all(FLERR, "Pair fiber/hertz/history: k_t = {} must be > 0", kt_one);
  place_history();    // the box exists now

  PairFiberHertz::coeff(4, arg);
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      gamma[i][j] = gamma_one;
      kt_set[i][j] = kt_one;
    }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::init_style()
{
  if (!force->newton_pair)
    error->all(FLERR,
               "Pair style fiber/hertz/history needs newton_pair on (newton off is supported by "
               "fiber/hertz)");
  PairFiberHertz::init_style();
  place_history();

  // the history fix replaces the placeholder on the first init with friction:
  // a frictionless scene keeps and communicates none
  const std::string id = HISTORY_ID;
  bool frictional = false;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && gamma[i][j] > 0.0) frictional = true;
  if (!springs && frictional) modify->replace_fix(id + "_DUMMY", id + " all FIBER_SPRINGS", 1);
  if (springs || frictional) {
    springs = dynamic_cast<FixFiberSprings *>(FiberLammps::fix_by_id(modify, id));
    if (!springs) error->all(FLERR, "Pair fiber/hertz/history: could not find fix {}", id);
  }

  // cg and sd evaluate trial positions from the springs of the accepted
  // ones (FixFiberSprings::begin_evaluation); hftn's last evaluation of an
  // iteration may be a rejected trial, whose springs would be kept
  if (frictional && update->whichflag == 2 && comm->me == 0 &&
      strcmp(update->minimize_style, "hftn") == 0)
    error->warning(FLERR,
                   "Pair fiber/hertz/history: min_style hftn may keep the friction springs of a "
                   "rejected trial position; use min_style cg, sd, fire or quickmin");
}

/* ---------------------------------------------------------------------- */

double PairFiberHertzHistory::init_one(int i, int j)
{
  const double cut = PairFiberHertz::init_one(i, j);
  if (setflag[i][j] == 0) {
    gamma[i][j] = sqrt(gamma[i][i] * gamma[j][j]);
    kt_set[i][j] = sqrt(kt_set[i][i] * kt_set[j][j]);
  }
  kt[i][j] = kt_set[i][j] > 0.0 ? kt_set[i][j] : kn[i][j] * sqrt(KT_OVERLAP * diam[i][j]);
  gamma[j][i] = gamma[i][j];
  kt_set[j][i] = kt_set[i][j];
  kt[j][i] = kt[i][j];
  model[i][j].spring = model[j][i].spring = {kt[i][j], gamma[i][j], truncate == 1};
  return cut;
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::write_restart(FILE *fp)
{
  PairFiberHertz::write_restart(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j]) {
        fwrite(&gamma[i][j], sizeof(double), 1, fp);
        fwrite(&kt_set[i][j], sizeof(double), 1, fp);
      }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::read_restart(FILE *fp)
{
  PairFiberHertz::read_restart(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j]) {
        if (comm->me == 0) {
          utils::sfread(FLERR, &gamma[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &kt_set[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&gamma[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&kt_set[i][j], 1, MPI_DOUBLE, 0, world);
      }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::write_restart_settings(FILE *fp)
{
  PairFiberHertz::write_restart_settings(fp);
  fwrite(&truncate, sizeof(int), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::read_restart_settings(FILE *fp)
{
  PairFiberHertz::read_restart_settings(fp);
  if (comm->me == 0) utils::sfread(FLERR, &truncate, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&truncate, 1, MPI_INT, 0, world);
}

/* ----------------------------------------------------------------------
   per type pair also "gamma" (gamma_S) and "kt" (in use)
------------------------------------------------------------------------- */

void *PairFiberHertzHistory::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "gamma") == 0) return (void *) gamma;
  if (strcmp(str, "kt") == 0) return (void *) kt;
  return PairFiberHertz::extract(str, dim);
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    fprintf(fp, "%d %.15g %.15g %.15g", i, diam[i][i], kn[i][i], gamma[i][i]);
    if (kt_set[i][i] > 0.0) fprintf(fp, " %.15g", kt_set[i][i]);
    fprintf(fp, "\n");
  }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::write_data_all(FILE *fp)
{
  // k_t as pair_coeff takes it: only where it was given
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fprintf(fp, "%d %d %.15g %.15g %.15g", i, j, diam[i][j], kn[i][j], gamma[i][j]);
      if (kt_set[i][j] > 0.0) fprintf(fp, " %.15g", kt_set[i][j]);
      fprintf(fp, "\n");
    }
}

/* ---------------------------------------------------------------------- */

void PairFiberHertzHistory::hold_springs(bool hold_, bool keep)
{
  hold = hold_;
  keep_terms = keep;
}

/* ----------------------------------------------------------------------
   the Hessian of the normal terms and the Jacobian of the springs of the
   last evaluation (kept: hold_springs), which is not symmetric
------------------------------------------------------------------------- */

void PairFiberHertzHistory::add_hessian(FiberHessianSink &sink)
{
  if (springs && !keep_terms)
    error->all(FLERR, "Pair fiber/hertz/history: the Hessian of the springs needs hold_springs");
  PairFiberHertz::add_hessian(sink);
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  for (const SpringTerm &t : spring_terms) {
    double J[24][24];
    const FiberHessian::Slide slide{t.gamma, t.fn, t.dfn_dd};
    FiberHessian::spring_jacobian(x[t.node[0]], x[t.node[1]], x[t.node[2]], x[t.node[3]], t.s0,
                                  t.t0, x[t.node[4]], x[t.node[5]], x[t.node[6]], x[t.node[7]], t.c,
                                  t.free_s, t.free_t, t.kt, J, t.slides ? &slide : nullptr);
    // the system's Hessian is minus the force's Jacobian
    for (auto &row : J)
      for (double &h : row) h = -h;
    sink.add(t.node, J);
    sink.symmetric = false;
  }
}

/* ----------------------------------------------------------------------
   the piece of each spring at the Coulomb bound along the step (by atom
   ID, 3 per ID: every rank has all of it): sliding where the step loads
   it past the bound, sticking where it unloads it; returns the springs
   of this rank whose piece changed
------------------------------------------------------------------------- */

int PairFiberHertzHistory::choose_slides(const std::vector<double> &step)
{
  const FiberLammps::Rows x = FiberLammps::rows(atom->x);
  const tagint *tag = atom->tag;
  int changed = 0;
  for (SpringTerm &t : spring_terms) {
    if (!t.at_bound) continue;
    double du[24];
    for (int k = 0; k < 8; k++)
      for (int d = 0; d < 3; d++) du[3 * k + d] = step[3 * (tag[t.node[k]] - 1) + d];
    const FiberHessian::Slide slide{t.gamma, t.fn, t.dfn_dd};
    const bool loads = FiberHessian::spring_loads(
        x[t.node[0]], x[t.node[1]], x[t.node[2]], x[t.node[3]], t.s0, t.t0, x[t.node[4]],
        x[t.node[5]], x[t.node[6]], x[t.node[7]], t.c, t.free_s, t.free_t, t.kt, slide, du);
    if (loads == t.slides) continue;
    t.slides = loads;
    changed++;
  }
  return changed;
}
