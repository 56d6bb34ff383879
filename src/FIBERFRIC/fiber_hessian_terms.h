/* -*- c++ -*- ----------------------------------------------------------
   FIBERFRIC package for LAMMPS: frictional semiflexible fibers.
   This software is distributed under the GNU General Public License.

   The coupling between the styles whose energy has a Hessian (fiber/stretch,
   fiber/bend, fiber/hertz) and the solvers that use it (min_style
   fiber/newton): a style adds the dense blocks of its terms (fiber_hessian.h)
   over local atoms, and the sink keeps them as 3x3 blocks between atom IDs,
   so that ghost images add into their atom's rows.
------------------------------------------------------------------------- */

#ifndef LMP_FIBER_HESSIAN_TERMS_H
#define LMP_FIBER_HESSIAN_TERMS_H

#include "lmptype.h"

#include <array>
#include <vector>

namespace LAMMPS_NS {

class FiberHessianSink {
 public:
  static constexpr int BLOCK = 11;    // tag of the row atom, of the column atom, 9 entries

  using Strain = std::array<double, 9>;    // A, row-major: a strain moves x by A x

  explicit FiberHessianSink(const tagint *tag_) : tag(tag_) {}

  // also the response to affine strains of every coordinate and the cell
  // (x -> x + e A x, ghosts as the images they are in each term): per
  // strain the energy's second derivative along it, the sum over terms of
  // u.H u with u = A x, and per atom ID the mixed derivative H u (minus
  // the change of the atom's force); natoms atom IDs 1 .. natoms
  void strains(double **x_, const std::vector<Strain> &A, bigint natoms)
  {
    x = x_;
    strain = A;
    affine.assign(A.size(), 0.0);
    mixed.assign(A.size(), std::vector<double>(3 * natoms, 0.0));
  }

  // the N x N blocks of H (row-major over (node, x y z)) of a term on local
  // atoms node[0 .. N-1]; all-zero blocks are left out
  template <int N> void add(const int (&node)[N], const double (&H)[3 * N][3 * N])
  {
    for (int k = 0; k < N; k++)
      for (int l = 0; l < N; l++) {
        bool any = false;
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++) any = any || H[3 * k + i][3 * l + j] != 0.0;
        if (!any) continue;
        blocks.push_back((double) tag[node[k]]);
        blocks.push_back((double) tag[node[l]]);
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++) blocks.push_back(H[3 * k + i][3 * l + j]);
      }
    for (size_t s = 0; s < strain.size(); s++) respond(node, H, strain[s], affine[s], mixed[s]);
  }

  std::vector<double> blocks;                // BLOCK doubles per block, duplicates to be summed
  bool symmetric = true;                     // false once a term is not (a held spring)
  std::vector<double> affine;                // per strain: sum of u.H u
  std::vector<std::vector<double>> mixed;    // per strain: H u by atom ID (3 per ID)

 private:
  const tagint *tag;
  double **x = nullptr;
  std::vector<Strain> strain;

  template <int N>
  void respond(const int (&node)[N], const double (&H)[3 * N][3 * N], const Strain &A, double &uHu,
               std::vector<double> &Hu_all)
  {
    double u[3 * N];
    for (int k = 0; k < N; k++)
      for (int i = 0; i < 3; i++)
        u[3 * k + i] =
            A[3 * i] * x[node[k]][0] + A[3 * i + 1] * x[node[k]][1] + A[3 * i + 2] * x[node[k]][2];
    for (int r = 0; r < 3 * N; r++) {
      double Hu = 0.0;
      for (int c = 0; c < 3 * N; c++) Hu += H[r][c] * u[c];
      uHu += u[r] * Hu;
      Hu_all[3 * (tag[node[r / 3]] - 1) + r % 3] += Hu;
    }
  }
};

// a style whose energy has a Hessian
class FiberHessianTerms {
 public:
  // the force styles of lmp, each with its Hessian, for the command who
  // (errors name it: a style without one, dihedral, improper or kspace
  // styles, atom IDs other than 1 to N)
  static std::vector<FiberHessianTerms *> of(class LAMMPS *lmp, const char *who);

  // add this rank's terms (each term of the system on one rank) at the
  // configuration of the last force evaluation
  virtual void add_hessian(FiberHessianSink &) = 0;

  // Static friction as a return mapping: within a solve the springs are
  // held (no break at the Coulomb bound: the force is smooth and has a
  // Jacobian), between solves they slip. keep: each evaluation keeps what
  // add_hessian needs of its springs.
  virtual bool has_springs() const { return false; }
  // whether a solve holds them (slip truncate slides them in every
  // evaluation instead)
  virtual bool holds_springs() const { return has_springs(); }
  virtual void hold_springs(bool /*hold*/, bool /*keep*/) {}
  // springs at the Coulomb bound (slip truncate) whose Jacobian the step
  // (by atom ID, 3 per ID) gives another piece, on this rank: sliding
  // where it loads them, sticking where it unloads them
  virtual int choose_slides(const std::vector<double> & /*step*/) { return 0; }
  // springs of the last force evaluation that slip, on this rank: broken,
  // or past the Coulomb bound while held
  virtual int slips() const { return 0; }

 protected:
  // styles are deleted as styles, never through this interface
  ~FiberHessianTerms() = default;
};

}    // namespace LAMMPS_NS

#endif
