/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The contact history of pair fiber/hertz/history: one record per sticking
// spring, not per neighbor pair. Between two neighbor list builds each rank
// keeps the springs its contacts may use in a table; at a build the springs
// alive in the last force evaluation go to the owner of their home atom (the
// smaller owner ID of the two anchor segments), travel with it through
// exchanges and restart files, and are copied to its ghosts so that the rank
// computing a contact finds the spring whichever segments hold it.

#include "fix_fiber_springs.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fiber_compat.h"
#include "memory.h"
#include "min.h"
#include "update.h"

#include "fiber_gather.h"

#include <algorithm>
#include <cstring>
#include <set>
#include <tuple>

using namespace LAMMPS_NS;
using namespace FixConst;
using FiberContact::Spring;
using FiberContact::SPRING_SIZE;

/* ---------------------------------------------------------------------- */

FixFiberSprings::FixFiberSprings(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), evaluation(0), start_evaluation(0), start_step(-1)
{
  if (narg != 3) error->all(FLERR, "Illegal fix FIBER_SPRINGS command: it takes no arguments");
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange_dynamic = 1;
  maxexchange = 1;
  FixFiberSprings::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ---------------------------------------------------------------------- */

FixFiberSprings::~FixFiberSprings()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
}

/* ---------------------------------------------------------------------- */

int FixFiberSprings::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_RUN;
}

/* ---------------------------------------------------------------------- */

void FixFiberSprings::pre_exchange()
{
  store();
}

// a build between two trial evaluations takes the springs the iteration
// started with
void FixFiberSprings::min_pre_exchange()
{
  if (repeats()) rewind();
  store();
}

// between runs the springs live with the atoms (restart files, atom changes)
void FixFiberSprings::post_run()
{
  store();
}

/* ---------------------------------------------------------------------- */

bool FixFiberSprings::line_search() const
{
  return update->whichflag == 2 && update->minimize->searchflag;
}

// another evaluation of the line-search iteration under way (the setup
// evaluation of a minimization starts afresh)
bool FixFiberSprings::repeats() const
{
  return line_search() && !update->setupflag && update->ntimestep == start_step;
}

FixFiberSprings::Evaluation FixFiberSprings::begin_evaluation()
{
  Evaluation ev{repeats(), false};
  if (ev.trial) {
    rewind();
  } else {
    ev.renumbered = compact();
    if (line_search()) {
      start = table;
      start_evaluation = evaluation;
      start_step = update->ntimestep;
    } else {
      start_step = -1;
    }
  }
  evaluation++;
  return ev;
}

// Between two builds every spring that breaks and forms again is a new
// entry, and the lookups by node scan them all: once the dead entries
// outnumber the live ones (used in the last evaluation), drop them, which
// keeps the table within twice the live springs at a cost linear in them
bool FixFiberSprings::compact()
{
  const bigint live = alive();
  if (static_cast<bigint>(table.size()) < 2 * live + 64) return false;
  table.erase(std::remove_if(table.begin(), table.end(),
                             [this](const Entry &en) {
                               return state(en) != HELD;
                             }),
              table.end());
  by_node.clear();
  for (int slot = 0; slot < static_cast<int>(table.size()); slot++) index(slot);
  return true;
}

// back to the springs the iteration started with: the springs added since
// are the last ones in the table and in each node's index
void FixFiberSprings::rewind()
{
  for (size_t slot = table.size(); slot-- > start.size();) {
    const Spring &s = table[slot].spring;
    for (const tagint node : {(tagint) s.a0, (tagint) s.a1, (tagint) s.b0, (tagint) s.b1}) {
      std::vector<int> &v = by_node[node];
      if (!v.empty() && v.back() == static_cast<int>(slot)) v.pop_back();
    }
  }
  table.assign(start.begin(), start.end());
  evaluation = start_evaluation;
}

/* ----------------------------------------------------------------------
   before atoms migrate: every spring alive in the last force evaluation to
   its home atom, ghosts' to their owners; the table stays valid until the
   next build (a run with "pre no" goes on with it)
------------------------------------------------------------------------- */

void FixFiberSprings::store()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) home[i].clear();
  for (const Entry &en : table) {
    if (state(en) != HELD) continue;
    const int i = atom->map(en.spring.a0);
    if (i < 0)
      error->one(FLERR, "Fix FIBER_SPRINGS: home atom {} of a spring is not on this rank",
                 (tagint) en.spring.a0);
    if (std::find(home[i].begin(), home[i].end(), en.spring) == home[i].end())
      home[i].push_back(en.spring);
  }
  FiberLammps::reverse_comm_variable(comm, this);

  size_t most = 0;
  for (int i = 0; i < nlocal; i++) most = std::max(most, home[i].size());
  maxexchange = std::max(maxexchange, 1 + SPRING_SIZE * static_cast<int>(most));
}

/* ----------------------------------------------------------------------
   after a neighbor list build: the springs of owned atoms and copies of
   the ghosts' (one image each), all usable in the coming evaluation
------------------------------------------------------------------------- */

void FixFiberSprings::load()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  int most = 0;
  for (int i = 0; i < nlocal; i++) most = std::max(most, static_cast<int>(home[i].size()));
  int mostall;
  MPI_Allreduce(&most, &mostall, 1, MPI_INT, MPI_MAX, world);
  // one spring per atom and round: LAMMPS's buffers grow to the width of a
  // forward_comm_array, so the width stays one record whatever the counts.
  // On one rank ghosts are periodic images of owned atoms: no copies needed.
  for (int i = nlocal; i < nall; i++) home[i].clear();
  constexpr int WIDTH = 1 + SPRING_SIZE;
  const int rounds = comm->nprocs > 1 ? mostall : 0;
  std::vector<double> flat(rounds ? static_cast<size_t>(nall) * WIDTH : 0);
  std::vector<double *> rows(rounds ? nall : 0);
  for (int i = 0; i < static_cast<int>(rows.size()); i++)
    rows[i] = &flat[static_cast<size_t>(i) * WIDTH];
  for (int round = 0; round < rounds; round++) {
    std::fill(flat.begin(), flat.end(), 0.0);
    for (int i = 0; i < nlocal; i++)
      if (round < static_cast<int>(home[i].size())) {
        rows[i][0] = 1.0;
        memcpy(&rows[i][1], &home[i][round], sizeof(Spring));
      }
    comm->forward_comm_array(WIDTH, rows.data());
    for (int i = nlocal; i < nall; i++)
      if (rows[i][0] == 1.0) {
        Spring sp;
        memcpy(&sp, &rows[i][1], sizeof(Spring));
        home[i].push_back(sp);
      }
  }

  // the table in the order the pair style's loop asks for the springs, so
  // that it streams through it: the loop visits owner atoms by local index,
  // and a spring is asked for by the owner of one of its holder segments.
  // Key: the smaller owned one (nall for none); a counting sort keeps the
  // home order within a key.
  const tagint *tag = atom->tag;
  const auto owned = [&](tagint t) {
    const int m = atom->map(t);
    return (m >= 0 && m < nlocal) ? m : nall;
  };
  std::vector<int> first(nall + 2, 0);
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 1) {
      for (int k = 0; k <= nall; k++) first[k + 1] += first[k];
      table.resize(first[nall + 1]);
    }
    for (int i = 0; i < nall; i++) {
      if (home[i].empty() || (i >= nlocal && atom->map(tag[i]) != i)) continue;
      for (const Spring &s : home[i]) {
        const int key = std::min(owned(s.h0), owned(s.h2));
        if (pass == 0)
          first[key + 1]++;
        else
          table[first[key]++] = {s, evaluation - 1};
      }
    }
  }
  by_node.clear();
  for (int slot = 0; slot < static_cast<int>(table.size()); slot++) index(slot);
  // the loaded springs are those the iteration started with
  if (start_step == update->ntimestep) start = table;
}

/* ---------------------------------------------------------------------- */

void FixFiberSprings::index(int slot)
{
  const Spring &s = table[slot].spring;
  for (const tagint node : {(tagint) s.a0, (tagint) s.a1, (tagint) s.b0, (tagint) s.b1})
    by_node[node].push_back(slot);
}

/* ----------------------------------------------------------------------
   the spring in state which that the contact of segments seg held: the
   hint first, then the springs anchored on the contact's first segment
------------------------------------------------------------------------- */

int FixFiberSprings::search(const tagint seg[4], int hint, State which, int &orient) const
{
  if (in_state(hint, which) &&
      (orient = table[hint].spring.held_by(seg[0], seg[1], seg[2], seg[3])))
    return hint;
  for (const tagint node : {seg[0], seg[1]}) {
    const auto it = by_node.find(node);
    if (it == by_node.end()) continue;
    for (const int slot : it->second)
      if (in_state(slot, which) &&
          (orient = table[slot].spring.held_by(seg[0], seg[1], seg[2], seg[3])))
        return slot;
  }
  orient = 0;
  return -1;
}

// kept in its home orientation (a0 < b0): the anchors tell which s is
void FixFiberSprings::hold(int slot, const Spring &s)
{
  table[slot].spring = s.a0 == table[slot].spring.a0 ? s : s.swapped();
  table[slot].used = evaluation;
}

void FixFiberSprings::release(int slot)
{
  table[slot].used = -1;
}

// its home is the smaller owner
int FixFiberSprings::add(const Spring &s)
{
  table.push_back({s.a0 < s.b0 ? s : s.swapped(), evaluation});
  const int slot = static_cast<int>(table.size()) - 1;
  index(slot);
  return slot;
}

/* ---------------------------------------------------------------------- */

std::vector<Spring> FixFiberSprings::held() const
{
  std::vector<Spring> out;
  for (const Entry &en : table)
    if (state(en) == HELD) out.push_back(en.spring);
  return out;
}

bigint FixFiberSprings::alive() const
{
  return std::count_if(table.begin(), table.end(), [this](const Entry &en) {
    return state(en) == HELD;
  });
}

// each spring once (equal anchors), sorted by its anchors
void FixFiberSprings::unique(std::vector<Spring> &v)
{
  const auto key = [](const Spring &x) {
    return std::tie(x.a0, x.a1, x.b0, x.b1, x.s0, x.t0);
  };
  std::sort(v.begin(), v.end(), [&](const Spring &x, const Spring &y) {
    return key(x) < key(y);
  });
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/* ----------------------------------------------------------------------
   the springs released on all ranks meet the contacts that found none:
   gathered only when both exist somewhere, indexed by their anchor nodes
   (a spring that belongs to a contact has one on the contact's segments)
------------------------------------------------------------------------- */

const std::vector<Spring> &FixFiberSprings::let_go(const std::vector<Spring> &released,
                                                   bool waiting)
{
  int local[2] = {waiting ? 1 : 0, released.empty() ? 0 : 1}, global[2];
  MPI_Allreduce(local, global, 2, MPI_INT, MPI_MAX, world);
  gone.clear();
  gone_by_node.clear();
  if (!global[0] || !global[1]) return gone;
  std::vector<double> send(released.size() * SPRING_SIZE);
  if (!released.empty()) memcpy(send.data(), released.data(), send.size() * sizeof(double));
  const std::vector<double> recv = FiberMPI::gather(send, MPI_DOUBLE, world);
  gone.resize(recv.size() / SPRING_SIZE);
  if (!gone.empty()) memcpy(gone.data(), recv.data(), recv.size() * sizeof(double));
  unique(gone);
  for (size_t r = 0; r < gone.size(); r++)
    for (const tagint n : {gone[r].a0, gone[r].a1, gone[r].b0, gone[r].b1})
      gone_by_node.emplace(n, static_cast<int>(r));
  return gone;
}

void FixFiberSprings::near_let_go(const tagint seg[4], std::vector<int> &near) const
{
  near.clear();
  for (int n = 0; n < 4; n++) {
    const auto range = gone_by_node.equal_range(seg[n]);
    for (auto it = range.first; it != range.second; ++it) near.push_back(it->second);
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
}

// the claims of all ranks, best first; each spring to its first claim,
// each contact served once
std::vector<int> FixFiberSprings::match(const std::vector<Claim> &mine, int nwaiting) const
{
  constexpr int CLAIM_SIZE = sizeof(Claim) / sizeof(double);
  std::vector<double> send(mine.size() * CLAIM_SIZE);
  if (!mine.empty()) memcpy(send.data(), mine.data(), send.size() * sizeof(double));
  const std::vector<double> recv = FiberMPI::gather(send, MPI_DOUBLE, world);
  std::vector<Claim> all(recv.size() / CLAIM_SIZE);
  if (!all.empty()) memcpy(all.data(), recv.data(), recv.size() * sizeof(double));
  const auto key = [](const Claim &claim) {
    return std::tie(claim.separation, claim.spring, claim.seg[0], claim.seg[1], claim.seg[2],
                    claim.seg[3]);
  };
  std::stable_sort(all.begin(), all.end(), [&](const Claim &x, const Claim &y) {
    return key(x) < key(y);
  });
  std::vector<int> given(nwaiting, -1);
  std::vector<char> taken(gone.size(), 0);
  std::set<std::pair<std::int64_t, std::int64_t>> served;    // (rank, contact)
  for (const Claim &claim : all) {
    if (taken[claim.spring] || !served.insert({claim.rank, claim.contact}).second) continue;
    taken[claim.spring] = 1;
    if (claim.rank == comm->me) given[claim.contact] = static_cast<int>(claim.spring);
  }
  return given;
}

/* ---------------------------------------------------------------------- */

int FixFiberSprings::pack(const std::vector<Spring> &list, double *buf) const
{
  buf[0] = static_cast<double>(list.size());
  if (!list.empty()) memcpy(&buf[1], list.data(), list.size() * sizeof(Spring));
  return 1 + SPRING_SIZE * static_cast<int>(list.size());
}

// merge: add the springs not in the list yet (copies from several ranks)
int FixFiberSprings::unpack(const double *buf, std::vector<Spring> &list, bool merge) const
{
  const int n = static_cast<int>(buf[0]);
  if (!merge) list.clear();
  for (int k = 0; k < n; k++) {
    Spring s;
    memcpy(&s, &buf[1 + SPRING_SIZE * k], sizeof(Spring));
    if (!merge || std::find(list.begin(), list.end(), s) == list.end()) list.push_back(s);
  }
  return 1 + SPRING_SIZE * n;
}

/* ---------------------------------------------------------------------- */

void FixFiberSprings::grow_arrays(int nmax)
{
  home.resize(nmax);
}

void FixFiberSprings::copy_arrays(int i, int j, int /*delflag*/)
{
  home[j] = home[i];
}

void FixFiberSprings::set_arrays(int i)
{
  home[i].clear();
}

/* ---------------------------------------------------------------------- */

int FixFiberSprings::pack_exchange(int i, double *buf)
{
  return pack(home[i], buf);
}

int FixFiberSprings::unpack_exchange(int nlocal, double *buf)
{
  const int m = unpack(buf, home[nlocal], false);
  maxexchange = std::max(maxexchange, m);
  return m;
}

/* ----------------------------------------------------------------------
   restart: the first value is the number of values of this fix
------------------------------------------------------------------------- */

int FixFiberSprings::pack_restart(int i, double *buf)
{
  const int m = pack(home[i], &buf[1]);
  buf[0] = 1 + m;
  return 1 + m;
}

void FixFiberSprings::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  maxexchange = std::max(maxexchange, unpack(&extra[nlocal][m + 1], home[nlocal], false));
}

int FixFiberSprings::size_restart(int nlocal)
{
  return 2 + SPRING_SIZE * static_cast<int>(home[nlocal].size());
}

int FixFiberSprings::maxsize_restart()
{
  int most = 0;
  for (int i = 0; i < atom->nlocal; i++) most = std::max(most, size_restart(i));
  int mostall;
  MPI_Allreduce(&most, &mostall, 1, MPI_INT, MPI_MAX, world);
  return mostall;
}

/* ----------------------------------------------------------------------
   ghosts' springs to their owners, as many as each ghost holds
------------------------------------------------------------------------- */

int FixFiberSprings::pack_reverse_comm_size(int n, int first)
{
  int m = 0;
  for (int i = first; i < first + n; i++) m += 1 + SPRING_SIZE * static_cast<int>(home[i].size());
  return m;
}

int FixFiberSprings::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    m += pack(home[i], &buf[m]);
    home[i].clear();
  }
  return m;
}

void FixFiberSprings::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) m += unpack(&buf[m], home[list[k]], true);
}

/* ---------------------------------------------------------------------- */

double FixFiberSprings::memory_usage()
{
  double bytes = (double) (table.capacity() + start.capacity()) * sizeof(Entry);
  bytes += (double) home.capacity() * sizeof(std::vector<Spring>);
  for (const auto &list : home) bytes += (double) list.capacity() * sizeof(Spring);
  bytes += (double) by_node.size() * (sizeof(tagint) + sizeof(std::vector<int>) + 4 * sizeof(int));
  return bytes;
}
