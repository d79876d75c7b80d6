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
//   z   = [0; z_p] + ILU(J~)^-1 (r - J [0; z_p])
// so that the ILU also corrects the pressure locally. J~ is J without the couplings of
// different velocity components (small against the mass term); J [0; z_p] uses a copy of
// the pressure columns of J (a quarter of its entries).
//
// The structure (ILU graph, AMG aggregates, the pressure-column graph) is built once by
// initialize(); recompute() refreshes the values after a new Jacobian (the ILU's numerical
// factorisation, the AMG on the old aggregates, the copied entries).

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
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
  /// system's locally owned dofs. Both matrices must outlive this object.
  /// @p component gives the component (0..dim) of a locally relevant dof of the system,
  /// @p pressure_component is dim.
  void
  initialize(const dealii::TrilinosWrappers::SparseMatrix &system,
             const dealii::TrilinosWrappers::SparseMatrix &schur,
             const dealii::IndexSet &pressure_owned,
             const std::vector<unsigned int> &pressure_positions,
             const std::function<unsigned int(dealii::types::global_dof_index)> &component,
             unsigned int pressure_component, const ILUData &ilu,
             const dealii::TrilinosWrappers::PreconditionAMG::AdditionalData &amg);
  /// New values in both matrices, the same sparsity.
  void recompute();

  void vmult(VectorType &dst, const VectorType &src) const;

private:
  /// A matrix holding some of J's entries (same rows and column map), with the index in
  /// J's value array of each of its entries, so that new values are one gather.
  struct FilteredCopy
  {
    std::unique_ptr<Epetra_CrsMatrix> matrix;
    std::vector<int> source;
    /// keep(local row, local column) says which entries to hold.
    void build(const Epetra_CrsMatrix &J, const std::function<bool(int, int)> &keep);
    void copy(const Epetra_CrsMatrix &J);
  };

  const dealii::TrilinosWrappers::SparseMatrix *system_ = nullptr;
  FilteredCopy ilu_matrix_, pressure_columns_;
  std::unique_ptr<Ifpack_Preconditioner> ilu_;
  dealii::TrilinosWrappers::PreconditionAMG amg_;
  std::vector<unsigned int> positions_;
  mutable VectorType r_p_, z_p_, z_, w_;
};
} // namespace eunoe::fluid
