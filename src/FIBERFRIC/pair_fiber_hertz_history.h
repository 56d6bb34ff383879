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

#include "pair_fiber_hertz.h"

#include <vector>

namespace LAMMPS_NS {

class PairFiberHertzHistory : public PairFiberHertz {
 public:
  PairFiberHertzHistory(class LAMMPS *);
  ~PairFiberHertzHistory() override;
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
  void *extract(const char *, int &) override;
  void add_hessian(FiberHessianSink &) override;
  int choose_slides(const std::vector<double> &) override;
  bool has_springs() const override { return springs != nullptr; }
  bool holds_springs() const override { return springs != nullptr && !truncate; }
  void hold_springs(bool, bool) override;
  int slips() const override { return hold ? nover : nbreak; }
  int sticking() const override { return nstick; }

 protected:
  double **gamma;                    // static friction coefficient gamma_S
  double **kt_set;                   // tangential stiffness as given; 0 = default from k_n
  double **kt;                       // tangential stiffness in use
  int truncate;                      // slip: 0 remove (the paper), 1 truncate (Cundall-Strack)
  class FixFiberSprings *springs;    // the contact history; none without friction
  bool placed;                       // this style made the placeholder fix (place_history)
  void place_history();

  int nstick, nbreak;     // this force evaluation, this rank
  int nover;              // held springs past the Coulomb bound, the same
  double nbreak_total;    // since the pair style was defined
  double espring;         // energy stored in the springs

  // the springs of the last evaluation as their Jacobian takes them:
  // anchor nodes (a0, a1, b0, b1) and contact nodes (p0, p1, q0, q1);
  // with gamma_S, F_n and dF_n/dd (FiberHessian::Slide); one that slid
  // (slip truncate) sits at the bound, and the step decides whether it
  // takes the sliding Jacobian (choose_slides)
  struct SpringTerm {
    int node[8];
    double s0, t0, kt;
    FiberGeometry::SegmentPair c;
    bool free_s, free_t;
    double gamma, fn, dfn_dd;
    bool at_bound, slides;
  };
  bool hold, keep_terms;    // hold_springs
  std::vector<SpringTerm> spring_terms;

  void allocate() override;
  void candidates_built() override;
  int tangential(Candidate &, const FiberContact::Contact &, const FiberContact::Model &, double,
                 double &) override;
  void contacts_done() override;
  int pull(Candidate &, int, int, const FiberContact::Contact &, const FiberContact::Model &,
           double, double &);
  int spring_now(const FiberContact::Contact &, const FiberContact::Model &, double &,
                 double &) override;
  void keep_term(const int[4], double, double, const FiberContact::Contact &,
                 const FiberContact::Model &, double, bool);
  double separation(const FiberContact::Spring &, const FiberContact::Contact &) const;

  // a contact that found no spring on this rank during the loop: its
  // candidate, the record kept for compute fiber/contacts (-1 for none)
  struct Pending {
    FiberContact::Contact contact;
    double fn;
    const FiberContact::Model *model;
    int candidate, record;
  };
  std::vector<Pending> pending;
  int anchor_node(tagint, int, int) const;
  bool anchors_at(const FiberContact::Spring &, const FiberContact::Contact &, int[4],
                  double[3]) const;
  bool holder_touches(const FiberContact::Spring &) const;
  bool next_known(int, int, double) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
