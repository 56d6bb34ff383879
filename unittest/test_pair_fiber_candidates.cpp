/* ----------------------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The candidate segment pairs of pair fiber/hertz(/history), chosen at each
   neighbor list build (axes closer than D + skin), miss no contact until
   the next build. Every atom of the reference assemblies (periodic and
   tilted cells, unittest/reference) is moved smoothly by up to 0.49 of the
   skin, each in its own direction, so contacts form, slide and break. With
   neigh_modify check yes this motion triggers no rebuild; the forces of
   every step must equal those of a run that rebuilds at every step (and of
   one that rebuilds every 7 steps unchecked). Run serially and on 2, 3 and 4
   MPI ranks.
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "fix_external.h"
#include "modify.h"
#include "neighbor.h"

using namespace FiberTest;

namespace {

constexpr double SKIN = 0.8;
constexpr int NSTEP = 40;

// the total force on every atom (by ID) at every step of a run
struct Trace {
  LAMMPS_NS::LAMMPS *lmp;
  int natoms;
  std::vector<std::vector<double>> f;
};

void record(void *ptr, LAMMPS_NS::bigint, int nlocal, LAMMPS_NS::tagint *id, double **,
            double **fext)
{
  auto *t = (Trace *) ptr;
  double **f = t->lmp->atom->f;
  std::vector<double> step(3 * t->natoms, 0.0);
  for (int i = 0; i < nlocal; i++) {
    for (int d = 0; d < 3; d++) step[3 * (id[i] - 1) + d] = f[i][d];
    fext[i][0] = fext[i][1] = fext[i][2] = 0.0;
  }
  t->f.push_back(step);
}

struct Motion {
  std::vector<std::vector<double>> f;    // per step, summed over ranks
  long nbuild;                           // neighbor list builds during the run
  double ncontact_first, ncontact_last;
};

Motion moved(const std::string &scene, const std::string &pair_style, const std::string &coeff,
             const std::string &neigh)
{
  Lammps L;
  L.cmds({"units lj", "atom_style angle", "atom_modify map array",
          std::string("read_data ") + FIBERFRIC_TEST_REFERENCE + "/" + scene +
              ".data extra/special/per/atom 6",
          "bond_style zero", "bond_coeff 1 1.0", "angle_style zero", "angle_coeff 1",
          "special_bonds lj 1 1 1", "pair_style " + pair_style, "pair_coeff 1 1 " + coeff,
          fmt::format("neighbor {} bin", SKIN), "neigh_modify " + neigh, "comm_modify cutoff 4.0",
          "compute p all pair " + pair_style.substr(0, pair_style.find(' ')),
          "thermo_style custom step pe c_p[1]", "thermo 1", "timestep 1.0",
          // displacement of each atom after step s: 0.49 skin s/NSTEP in a
          // direction of its own (components below 1/sqrt(3) of the length)
          fmt::format("variable amp equal {}*step/{}", 0.49 * SKIN / std::sqrt(3.0), NSTEP),
          "variable dx atom v_amp*sin(1.7*id)", "variable dy atom v_amp*cos(2.3*id)",
          "variable dz atom v_amp*sin(0.9*id+1)",
          "fix move all move variable v_dx v_dy v_dz NULL NULL NULL",
          "fix ext all external pf/callback 1 1"});
  Trace t{L.lmp, L.natoms(), {}};
  lammps_set_fix_external_callback(L.lmp, (char *) "ext", &record, &t);
  L.cmd("run 0 post no");
  Motion r;
  r.ncontact_first = L.compute_vector("p", 0);
  t.f.clear();
  L.cmd(fmt::format("run {} post no", NSTEP));
  r.nbuild = L.lmp->neighbor->ncalls;
  r.ncontact_last = L.compute_vector("p", 0);
  for (auto &step : t.f) {
    std::vector<double> all(step.size());
    MPI_Allreduce(step.data(), all.data(), (int) step.size(), MPI_DOUBLE, MPI_SUM, L.lmp->world);
    r.f.push_back(all);
  }
  return r;
}

}    // namespace

// segmax 2: the motion stretches segments (length 1.1 at most) by up to 0.78.
// Forces per step equal to 1e-10 of the largest force: the runs differ only
// in the order of the sums (neighbor lists built at other times); a missed
// or spurious contact changes a force by about k_n delta^3/2, far above.
// With friction, the springs whose contacts slide onto segment pairs that
// another rank computes between two builds must be handed on as serially.
TEST(PairFiberCandidates, NoContactMissedBetweenRebuilds)
{
  const std::vector<std::array<std::string, 2>> styles = {
      {"fiber/hertz segmax 2.0", "0.6 100.0"},
      {"fiber/hertz/history segmax 2.0", "0.6 100.0 0.0"},
      {"fiber/hertz/history segmax 2.0", "0.6 100.0 0.5"}};
  for (const std::string scene : {"bent", "tilted"})
    for (const auto &st : styles) {
      const std::string what = scene + " " + st[0] + " " + st[1];
      const Motion kept = moved(scene, st[0], st[1], "every 1 delay 0 check yes");
      const Motion every = moved(scene, st[0], st[1], "every 1 delay 0 check no");
      const Motion seventh = moved(scene, st[0], st[1], "every 7 delay 0 check no");
      EXPECT_EQ(kept.nbuild, 0) << what << ": the motion must stay within half the skin";
      EXPECT_GE(every.nbuild, NSTEP) << what;
      ASSERT_EQ(kept.f.size(), (size_t) NSTEP + 1) << what;    // setup and every step
      ASSERT_EQ(every.f.size(), kept.f.size()) << what;
      ASSERT_EQ(seventh.f.size(), kept.f.size()) << what;
      double fscale = 0.0, worst = 0.0;
      for (const auto &step : every.f)
        for (double v : step) fscale = std::max(fscale, std::fabs(v));
      for (size_t s = 0; s < kept.f.size(); s++) {
        worst = std::max(worst, max_abs_diff(kept.f[s], every.f[s]));
        worst = std::max(worst, max_abs_diff(seventh.f[s], every.f[s]));
      }
      EXPECT_LE(worst, 1e-10 * fscale) << what;
      // not vacuous: the contact network changed during the motion
      EXPECT_NE(kept.ncontact_first, kept.ncontact_last) << what;
      EXPECT_EQ(kept.ncontact_last, every.ncontact_last) << what;
      int me;
      MPI_Comm_rank(MPI_COMM_WORLD, &me);
      if (me == 0)
        std::printf("[ candidates ] %s: contacts %g -> %g, builds %ld / %ld / %ld, max |df| / "
                    "max |f| = %.3g\n",
                    what.c_str(), kept.ncontact_first, kept.ncontact_last, kept.nbuild,
                    seventh.nbuild, every.nbuild, worst / fscale);
    }
}
