/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   Shared test helpers: a LAMMPS instance driven command by command, access
   to energies, forces and positions in atom-ID order, and a builder for
   fibers (chains of atoms with fiber/stretch bonds and fiber/bend angles).
   Reused by every FIBERFRIC unit test (bond, angle, pair, fix styles).
------------------------------------------------------------------------- */

#ifndef FIBERFRIC_TEST_LAMMPS_FIXTURE_H
#define FIBERFRIC_TEST_LAMMPS_FIXTURE_H

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "exceptions.h"
#include "fiber_version.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "library.h"

#include "fmt/format.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace FiberTest {

using Vec3 = std::array<double, 3>;

/* One LAMMPS instance on a communicator, silent (no log, no screen). With
   FIBERFRIC_TEST_PLUGIN=<path of a fiberfricplugin.so> in the environment
   the instance first loads that plugin, whose styles replace the built-in
   ones: the tests then run against another build of the package (an older
   commit's, to see a new test fail there). */
class Lammps {
 public:
  LAMMPS_NS::LAMMPS *lmp;

  explicit Lammps(MPI_Comm comm = MPI_COMM_WORLD)
  {
    const char *args[] = {"fiberfric_test", "-log",    "none", "-echo",
                          "none",           "-screen", "none", "-nocite"};
    int argc = sizeof(args) / sizeof(args[0]);
    lmp = new LAMMPS_NS::LAMMPS(argc, (char **) args, comm);
    if (const char *plugin = std::getenv("FIBERFRIC_TEST_PLUGIN"))
      cmd(std::string("plugin load ") + plugin);
  }
  ~Lammps() { delete lmp; }
  Lammps(const Lammps &) = delete;
  Lammps &operator=(const Lammps &) = delete;

  void cmd(const std::string &line) { lmp->input->one(line); }
  void cmds(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) cmd(l);
  }

  /* Runs the command and returns the LAMMPS error message it raised, or
     "no error" if it raised none. */
  std::string error_of(const std::string &line)
  {
    try {
      cmd(line);
    } catch (LAMMPS_NS::LAMMPSException &e) {
      return e.what();
    }
    return "no error";
  }

  int natoms() const { return (int) lmp->atom->natoms; }

  /* per-atom vector property ("x", "f", ...), 3 per atom, in atom-ID order,
     identical on all ranks */
  std::vector<double> gather3(const char *name)
  {
    std::vector<double> v(3 * natoms());
    lammps_gather_atoms(lmp, (char *) name, 1, 3, v.data());
    return v;
  }
  void scatter_x(std::vector<double> x) { lammps_scatter_atoms(lmp, (char *) "x", 1, 3, x.data()); }

  /* thermo keyword of the last run (thermo_style must contain it) */
  double thermo(const char *keyword) { return lammps_get_thermo(lmp, keyword); }

  /* global scalar / vector element of a compute evaluated in the last run
     (list it in thermo_style so that it is evaluated on that step) */
  double compute_scalar(const char *id)
  {
    auto *v = (double *) lammps_extract_compute(lmp, id, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
    return v ? *v : NAN;
  }
  double compute_vector(const char *id, int i)
  {
    auto *v = (double *) lammps_extract_compute(lmp, id, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
    return v ? v[i] : NAN;
  }

  /* re-evaluates energies, forces and virial at the current positions */
  void run0() { cmd("run 0 post no"); }
  double energy()
  {
    run0();
    return thermo("pe");
  }
};

/* "compute ID all reduce MODE VALUES" over local values (compute bond/local,
   angle/local): LAMMPS needs "inputs local" for them since 21 Nov 2023 and
   knows no such keyword before */
inline std::string reduce_local(const std::string &id, const std::string &mode,
                                const std::string &values)
{
  return "compute " + id + " all reduce " + mode + " " + values +
      (FIBERFRIC_LAMMPS_VERSION >= 20231121 ? " inputs local" : "");
}

/* Simulation box for fibers: atom_style angle, lj units, one bond and one
   angle type, no pair style. periodicity e.g. "p p p" or "f f f". */
inline void fiber_box(Lammps &L, const Vec3 &lo, const Vec3 &hi, const std::string &periodicity,
                      const std::string &atom_style = "angle")
{
  L.cmds({"units lj", "atom_style " + atom_style, "atom_modify map array",
          "boundary " + periodicity, "comm_modify cutoff 4.0",
          fmt::format("region box block {} {} {} {} {} {}", lo[0], hi[0], lo[1], hi[1], lo[2],
                      hi[2])});
  if (atom_style == "atomic")
    L.cmd("create_box 1 box");
  else
    L.cmd("create_box 1 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
          "extra/angle/per/atom 3 extra/special/per/atom 6");
  L.cmds({"mass 1 1.0", "neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes",
          "thermo_style custom step pe ebond eangle press", "thermo_modify norm no"});
}

inline void fiber_styles(Lammps &L, double ks, double l0, double kb)
{
  L.cmds({"bond_style fiber/stretch", fmt::format("bond_coeff 1 {:.17g} {:.17g}", ks, l0),
          "angle_style fiber/bend", fmt::format("angle_coeff 1 {:.17g}", kb),
          "special_bonds lj/coul 0.0 1.0 1.0"});
}

/* Adds one fiber: atoms at the nodes (inside the box), bonds between
   consecutive nodes, angles at inner nodes; ring = also bond last to first
   (closes the chain across a periodic box). Returns the first atom ID. */
inline int add_fiber(Lammps &L, const std::vector<Vec3> &nodes, int mol, bool ring = false)
{
  const int first = L.natoms() + 1;
  const int n = (int) nodes.size();
  for (const auto &p : nodes)
    L.cmd(fmt::format("create_atoms 1 single {:.17g} {:.17g} {:.17g} units box remap yes", p[0],
                      p[1], p[2]));
  L.cmd(fmt::format("set atom {}*{} mol {}", first, first + n - 1, mol));
  auto id = [&](int k) {
    return first + ((k % n) + n) % n;
  };
  std::vector<std::string> lines;
  const int nb = ring ? n : n - 1;
  for (int k = 0; k < nb; k++)
    lines.push_back(fmt::format("create_bonds single/bond 1 {} {}", id(k), id(k + 1)));
  const int k0 = ring ? 0 : 1, k1 = ring ? n : n - 1;
  for (int k = k0; k < k1; k++)
    lines.push_back(
        fmt::format("create_bonds single/angle 1 {} {} {}", id(k - 1), id(k), id(k + 1)));
  // build the special (1-2, 1-3) lists only once, with the fiber's last topology command
  for (size_t k = 0; k < lines.size(); k++)
    L.cmd(lines[k] + (k + 1 < lines.size() ? " special no" : " special yes"));
  return first;
}

/* A random fiber: nodes from a random walk with segment lengths l0*(1 +- dl)
   and bend angles drawn uniformly in [0, thetamax]. */
inline std::vector<Vec3> random_fiber(std::mt19937 &rng, const Vec3 &start, int nseg, double l0,
                                      double dl, double thetamax)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto unit = [&]() {
    Vec3 v;
    double r;
    do {
      for (auto &c : v) c = 2.0 * u(rng) - 1.0;
      r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    } while (r > 1.0 || r < 0.1);
    for (auto &c : v) c /= r;
    return v;
  };
  std::vector<Vec3> p{start};
  Vec3 t = unit();
  for (int k = 0; k < nseg; k++) {
    if (k > 0) {
      // rotate t by a random angle in [0, thetamax] about a random normal
      Vec3 w = unit();
      const double wt = w[0] * t[0] + w[1] * t[1] + w[2] * t[2];
      Vec3 nrm;
      for (int d = 0; d < 3; d++) nrm[d] = w[d] - wt * t[d];
      const double rn = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      const double th = thetamax * u(rng);
      for (int d = 0; d < 3; d++) t[d] = std::cos(th) * t[d] + std::sin(th) * nrm[d] / rn;
    }
    const double len = l0 * (1.0 + dl * (2.0 * u(rng) - 1.0));
    Vec3 q;
    for (int d = 0; d < 3; d++) q[d] = p.back()[d] + len * t[d];
    p.push_back(q);
  }
  return p;
}

/* a fresh temporary directory (created by rank 0 of comm, name shared) */
inline std::string temp_dir(MPI_Comm comm = MPI_COMM_WORLD)
{
  char buf[256] = "/tmp/fiberfric_test_XXXXXX";
  int me;
  MPI_Comm_rank(comm, &me);
  if (me == 0 && !mkdtemp(buf)) buf[0] = '\0';
  MPI_Bcast(buf, sizeof(buf), MPI_CHAR, 0, comm);
  return buf;
}

inline void remove_dir(const std::string &dir, MPI_Comm comm = MPI_COMM_WORLD)
{
  int me;
  MPI_Comm_rank(comm, &me);
  MPI_Barrier(comm);
  if (me == 0 && dir.rfind("/tmp/fiberfric_test_", 0) == 0) {
    const std::string c = "rm -rf '" + dir + "'";
    if (std::system(c.c_str()) != 0) std::perror("rm");
  }
}

/* largest distance between the positions in a and b (x y z per atom),
   minimum image in L's box */
inline double max_image_diff(Lammps &L, const std::vector<double> &a, const std::vector<double> &b)
{
  double m = 0.0;
  for (size_t i = 0; i + 2 < a.size(); i += 3) {
    double d[3] = {a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]};
    L.lmp->domain->minimum_image(d[0], d[1], d[2]);
    m = std::max(m, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  }
  return m;
}

inline double max_abs_diff(const std::vector<double> &a, const std::vector<double> &b)
{
  double m = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); i++) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

}    // namespace FiberTest

#endif
