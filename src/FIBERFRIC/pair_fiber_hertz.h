/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(fiber/hertz,PairFiberHertz);
// clang-format on
#else

#ifndef LMP_PAIR_FIBER_HERTZ_H
#define LMP_PAIR_FIBER_HERTZ_H

#include "fiber_geometry.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairFiberHertz : public Pair {
 public:
  PairFiberHertz(class LAMMPS *);
  ~PairFiberHertz() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 protected:
  double **diam, **kn;    // per type pair: fiber diameter D, Hertz stiffness k_n
  double segmax;          // longest segment the cutoffs allow for
  int segmax_user;        // 1 if segmax was set in pair_style
  double cut_global;      // largest D, for the cutoff

  // chain topology per owned and ghost atom: tags and local indices (closest
  // image) of the up to two bond partners; 0 / -1 where there is none
  tagint (*partner_tag)[2];
  int (*partner)[2];
  int nmax_partner;

  int ncontact;    // contacts found in the last force evaluation (this rank)

  void allocate();
  void build_partners();
  void check_segment_lengths();
  bool contact(int, int, int, int, int, int, FiberGeometry::SegmentPair &, double &) const;
  bool polyline_minimum(int, int, double, const double *, const double *) const;
  void apply_contact(int, int, int, int, const FiberGeometry::SegmentPair &, double, double, int);
  void comm_ghost_forces();
};

}    // namespace LAMMPS_NS

#endif
#endif
