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

#include "fiber_contact_laws.h"
#include "fiber_geometry.h"
#include "fiber_hessian_terms.h"
#include "pair.h"

#include <set>
#include <vector>

namespace LAMMPS_NS {

class PairFiberHertz : public Pair, public FiberHessianTerms {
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
  void *extract(const char *, int &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void add_hessian(FiberHessianSink &) override;

 protected:
  double **diam, **kn;            // per type pair: fiber diameter D, normal stiffness k_n
  FiberContact::Model **model;    // per type pair: the contact model (init_one)
  double segmax;                  // longest segment the cutoffs allow for
  int segmax_user;                // 1 if segmax was set in pair_style
  int law;                        // normal law of every type pair: FiberContact::NormalLaw::Kind

  // chain topology per owned and ghost atom: tags and local indices (closest
  // image) of the up to two bond partners; 0 / -1 where there is none
  tagint (*partner_tag)[2];
  int (*partner)[2];
  double (*bound)[4];    // sphere holding an atom's owned segments
  int nmax_partner;

  int ncontact;          // contacts found in the last force evaluation (this rank)
  bigint nevaluation;    // force evaluations since the style was defined

  virtual void allocate();
  void build_partners();
  void bound_segments();
  void check_box();
  void check_segment_lengths();
  bool within(int, int, int, int, double) const;

  // segment pairs that can touch before the next neighbor list build: the
  // owner atoms' local indices, their segments' far nodes and the spring
  // the pair's contact used last (friction; -1 for none)
  struct Candidate {
    int i, ia, j, jb, spring;
  };
  std::vector<Candidate> candidates;
  // per candidate, the topology at its nodes a0, a1, b0, b1 (joints_at),
  // read only for the pairs that overlap
  enum : unsigned char { FREE_END, OWN_JOINT, OTHERS_JOINT };
  struct Joints {
    int beyond[4];
    unsigned char state[4];
  };
  std::vector<Joints> joints;
  void build_candidates();
  template <class Term, class Blend>
  void visit_pair(Candidate &, const Joints &, Term &&, Blend &&);
  template <class Term, class Blend> void visit_terms(Term &&, Blend &&);
  virtual void candidates_built() {}
  virtual void contacts_done() {}
  void joints_at(int, int, int, int, Joints &) const;
  bool minimum(int, int, int, int, const Joints &, const FiberGeometry::SegmentPair &) const;
  bool polyline_minimum(const Joints &, int, int, int, double, const double *,
                        const double *) const;
  bool corner_minimum(const Joints &, int, int, int, int, const FiberGeometry::SegmentPair &) const;
  int beyond(int, int) const;
  int beyond_atom(const Joints &, int, int) const;
  // a saddle (sign -1) or maximum (sign +1) of the distance between two
  // fibers at a joint: the node, the other segment (q0 = q1: a facing
  // joint), their closest points (s = 0 on the joint) and the overlap
  struct JointOverlap {
    int joint, q0, q1;
    FiberGeometry::SegmentPair c;
    double delta, sign;
  };
  int joint_overlaps(int, int, int, int, const Joints &, const FiberGeometry::SegmentPair &, double,
                     JointOverlap[8]) const;
  bool peak(int, int, int, const double *) const;
  bool closest_at_joint(int, int, const double *, const double *) const;
  double normal_force(const FiberContact::Contact &, const FiberContact::Model &, double, int);
  void tally(const FiberContact::Contact &, double, const double[3], const double[3]);
  void blend_force(const int (&)[4], const FiberContact::Blend &, int);

  // tangential force of the contact of a candidate pair (friction styles),
  // its magnitude in ft; returns 1 if a spring holds
  virtual int tangential(Candidate &, const FiberContact::Contact &, const FiberContact::Model &,
                         double, double &ft)
  {
    ft = 0.0;
    return 0;
  }
  // the same for single(): the spring holding contact ct after the last force
  // evaluation, its force's magnitude in ft and its energy added to energy;
  // returns 1 if there is one
  virtual int spring_now(const FiberContact::Contact &, const FiberContact::Model &, double &ft,
                         double &)
  {
    ft = 0.0;
    return 0;
  }

 public:
  // columns of the per-contact records for compute fiber/contacts (extract)
  enum { C_ID0, C_ID1, C_ID2, C_ID3, C_S, C_T, C_OVERLAP, C_FN, C_FT, C_STICK, C_NVALUES };

  // the fiber pair style defined now, nullptr if there is none. Computes
  // look it up at every use (the pair style may have been replaced since
  // their init()); one that reads its contacts of this timestep (need =
  // CONTACTS, or RECORDS for the records too) gets an error naming it (who)
  // if the pair style has none of this timestep
  enum { ANY_STEP, CONTACTS, RECORDS };
  static PairFiberHertz *defined(class LAMMPS *, const char *who, int need);

  // the records are kept while some compute asks for them (from its init()
  // until it is deleted), as GRANULAR's fixes hold their pair's model
  void request_records(const class Compute *who) { record_requests.insert(who); }
  void release_records(const class Compute *who) { record_requests.erase(who); }
  bool recording() const { return !record_requests.empty(); }
  // this rank's contacts of the last force evaluation, their records, and
  // the sticking springs among them (friction styles)
  int contacts() const { return ncontact; }
  int nrecords() const { return nrecord; }
  const double (*contact_records() const)[C_NVALUES] { return records; }
  virtual int sticking() const { return 0; }

 protected:
  std::set<const class Compute *> record_requests;
  bigint contact_step;    // timestep of the last force evaluation, -1 before any
  bigint record_step;     // the same if it kept records, else -1
  int nrecord;
  double (*records)[C_NVALUES];
  int maxrecord;
  void record(const FiberContact::Contact &, double, double, int);
  void comm_ghost_forces();
};

}    // namespace LAMMPS_NS

#endif
#endif
