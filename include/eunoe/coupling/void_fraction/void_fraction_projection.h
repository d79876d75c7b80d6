#pragma once
// The void fraction of the particles on the fluid's Q1 void-fraction space (thesis
// 2.2.4.2, Eq. 6.40; MODELS.md "Void fraction"):
//   PCM:  eps_K = 1 - (sum of V_p with centre in K) / |K|,
//   then the smoothed L2 projection, natural boundaries,
//         (phi_i, phi_j) eps_j + L^2 (grad phi_i, grad phi_j) eps_j = (phi_i, eps_K).
// Summing the equations over i (sum_i phi_i = 1, grad 1 = 0) gives int eps_h = int
// eps_PCM: the projection keeps the solid volume to the solver's tolerance. The matrix is
// assembled and its AMG built once (the mesh does not move); a step is one right-hand
// side from the per-cell solid volumes and a warm-started CG.

#include <eunoe/coupling/locate/fluid_cell_table.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mpi.h>

#include <vector>

namespace eunoe::coupling
{
class VoidFractionProjection
{
public:
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  /// @p smoothing_factor is L^2 (m^2). Collective.
  void setup(const dealii::DoFHandler<3> &eps_dof, const FluidCellTable &table,
             double smoothing_factor, MPI_Comm comm);

  /// eps (owned, on eps_dof) from @p solid_volume[c], the particles' volume in each cell
  /// c of the table (the same on every rank). Returns the CG iterations. Collective.
  unsigned int project(const std::vector<double> &solid_volume, VectorType &eps);

  /// int (1 - eps_h) dx of an owned or ghosted vector on eps_dof (m^3). Collective.
  double solid_volume(const VectorType &eps) const;
  /// sum over cells of (1 - eps_K) |K| of the last PCM field (m^3), as the cells' own
  /// volumes give it.
  double pcm_solid_volume() const { return pcm_solid_; }
  /// The PCM value of table cell @p c at the last project() (1 in empty cells).
  double pcm(int c) const { return pcm_[c]; }
  /// Relative tolerance of the CG solve.
  static constexpr double tolerance = 1e-12;

private:
  MPI_Comm comm_ = MPI_COMM_WORLD;
  const FluidCellTable *table_ = nullptr;
  dealii::IndexSet owned_, relevant_;
  dealii::AffineConstraints<double> constraints_;
  dealii::TrilinosWrappers::SparseMatrix matrix_;
  dealii::TrilinosWrappers::PreconditionAMG amg_;
  VectorType rhs_, lumped_mass_;
  std::vector<int> cell_index_;                       ///< [owned cell] global active index
  std::vector<double> weights_;                       ///< [owned cell][8] int_K phi_i
  std::vector<dealii::types::global_dof_index> dofs_; ///< [owned cell][8]
  std::vector<double> pcm_;
  double pcm_solid_ = 0;
};
} // namespace eunoe::coupling
