#pragma once
// BlockSchurPreconditioner: the preconditioner `linear solver / preconditioner = schur`
// of the coupled (u, p) Jacobian of FluidDynamicsVANS (doc/fluid.md, "Linear solver").
//
// The Jacobian is J = [A B1; B2 C]. With a time step the velocity block A is dominated by
// the mass matrix (alpha_0 eps M), so its inverse is local and ILU resolves it; what ILU
// cannot resolve along a long column is the global pressure, whose operator is the Schur
// complement S = C - B2 A^-1 B1 ~ (delta + tau) (c_p grad p, grad q), a weighted
// pressure Laplacian (delta ~ 1/alpha_0 from A^-1, tau from PSPG; c_p = eps in model A,
// 1 in model B), with p = 0 where the boundary is natural. One application is the
// block upper-triangular step with the velocity solve replaced by ILU of the whole J:
//   z_p = S~^-1 r_p        (one AMG V-cycle on the assembled S~)
//   z   = [0; z_p] + ILU(J)^-1 (r - J [0; z_p])
// so that the ILU also corrects the pressure locally. J [0; z_p] uses a copy of the
// pressure columns of J (a quarter of its entries).
//
// The structure (ILU graph, AMG aggregates, the pressure-column graph) is built once by
// initialize(); recompute() refreshes the values after a new Jacobian, the ILU
// factorisation only when asked.

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <vector>

class Epetra_CrsMatrix;
class Ifpack_Preconditioner;

namespace eunoe::fluid
{
class BlockSchurPreconditioner
{
public:
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  struct ILUData
  {
    unsigned int fill = 0;
    double absolute_tolerance = 0, relative_tolerance = 1;
  };

  BlockSchurPreconditioner();
  ~BlockSchurPreconditioner();

  /// @p system the Jacobian J; @p schur the pressure operator S~ with the rows
  /// @p pressure_owned (a subset of the system's owned dofs); @p pressure_positions the
  /// position of each of those dofs (in the order of @p pressure_owned) among the
  /// system's locally owned dofs; @p pressure_relevant the pressure dofs among the
  /// system's locally relevant ones. Both matrices must outlive this object.
  void initialize(const dealii::TrilinosWrappers::SparseMatrix &system,
                  const dealii::TrilinosWrappers::SparseMatrix &schur,
                  const dealii::IndexSet &pressure_owned,
                  const dealii::IndexSet &pressure_relevant,
                  const std::vector<unsigned int> &pressure_positions, const ILUData &ilu,
                  const dealii::TrilinosWrappers::PreconditionAMG::AdditionalData &amg);
  /// New values in both matrices, the same sparsity: the AMG of S~ and the pressure
  /// columns are refreshed, the ILU factorisation only with @p refactor_ilu (its job, the
  /// mass-dominated local part, changes little from one Jacobian to the next, and the
  /// numerical factorisation is the most expensive part of the set-up).
  void recompute(bool refactor_ilu);

  void vmult(VectorType &dst, const VectorType &src) const;

private:
  void copy_pressure_columns();

  const dealii::TrilinosWrappers::SparseMatrix *system_ = nullptr;
  std::unique_ptr<Ifpack_Preconditioner> ilu_;
  dealii::TrilinosWrappers::PreconditionAMG amg_;
  std::unique_ptr<Epetra_CrsMatrix> pressure_columns_;
  std::vector<int> pressure_column_source_; ///< J's value index of each entry
  std::vector<unsigned int> positions_;
  mutable VectorType r_p_, z_p_, z_, w_;
};
} // namespace eunoe::fluid
