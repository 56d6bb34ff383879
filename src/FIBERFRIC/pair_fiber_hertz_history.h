/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(fiber/hertz/history,PairFiberHertzHistory);
// clang-format on
#else

#ifndef LMP_PAIR_FIBER_HERTZ_HISTORY_H
#define LMP_PAIR_FIBER_HERTZ_HISTORY_H

#include "fiber_version.h"
#include "pair_fiber_hertz.h"

namespace LAMMPS_NS {

class PairFiberHertzHistory : public PairFiberHertz {
 public:
  PairFiberHertzHistory(class LAMMPS *);
  ~PairFiberHertzHistory() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void *extract(const char *, int &) override;
#if FIBERFRIC_TYPED_HISTORY_TRANSFER
  void transfer_history(double *, double *, int, int) override;
#else
  void transfer_history(double *, double *) override;
#endif

 protected:
  double **mu;        // static friction coefficient gamma_S
  double **kt_set;    // tangential stiffness as given; 0 = default from k_n
  double **kt;        // tangential stiffness in use
  class Fix *fix_dummy;

  int nstick, nbreak;     // this force evaluation, this rank
  double nbreak_total;    // since the pair style was defined
  double espring;         // energy stored in the springs

  void allocate() override;
  int tangential(FiberContact::Spring &, const FiberContact::Contact &, const FiberContact::Model &,
                 double, double &) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
