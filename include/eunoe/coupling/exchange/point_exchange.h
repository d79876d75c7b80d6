#pragma once
// The particles' momentum exchange as point terms of the fluid's weak form
// (doc/coupling.md, "Momentum exchange"). Particle p in cell K at x_p, with the Q1 shape
// values N_i(x_p), its drag coefficient beta_p and g_p = beta_p v_p - F_p^explicit:
//   residual of velocity test function i, component a:  sum_p N_i(x_p) [beta_p u_a(x_p)
//                                                        - g_p,a] / rho_f,
//   Jacobian (i a, j a):                                 sum_p beta_p N_i N_j / rho_f.
// By the partition of unity (sum_i N_i = 1) the fluid's total exchange force equals
// sum_p [beta_p (u(x_p) - v_p) + F_p^explicit], the force the particles receive: Newton's
// third law holds exactly, not only as the mesh is refined.
//
// The DEM rank of each particle sends (cell, N_i(x_p), beta_p, g_p) to the fluid rank
// that owns the cell (one some_to_some per coupling step); the owner sums them into
// per-cell 8x8 matrices B_K = sum_p beta_p N N^T and 8x3 right sides G_K = sum_p N g_p^T,
// which every Newton assembly then applies: no per-particle work in the fluid solve.

#include <eunoe/coupling/locate/fluid_cell_table.h>

#include <deal.II/base/tensor.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mpi.h>

#include <map>
#include <vector>

namespace eunoe::coupling
{
class PointExchange
{
public:
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  void reinit(const FluidCellTable &table, double fluid_density, MPI_Comm comm);

  /// Starts a coupling step: forgets the previous particles.
  void clear();
  /// Adds one particle of this rank in table cell @p cell.
  void add(int cell, const double N[8], double beta, const dealii::Tensor<1, 3> &g);
  /// Sends the particles to their cells' owners and builds B_K, G_K. Collective.
  void communicate();

  /// The point terms of the owned cells with particles, for
  /// FluidDynamicsVANS::set_cell_point_terms: @p cells the global active cell indices;
  /// point_matrices() B_K (64 per cell) and point_forces() G_K (8 x 3 per cell,
  /// vertex-major), in the same order, valid until the next clear().
  void point_cells(std::vector<dealii::types::global_cell_index> &cells) const;
  const std::vector<double> &point_matrices() const { return B_; }
  const std::vector<double> &point_forces() const { return G_; }
  /// The point terms of each owned cell with particles as cell averages, for the fluid's
  /// strong residual (FluidDynamicsVANS::set_strong_residual_exchange): @p cells the
  /// global active cell indices, @p values per cell beta_K = sum_p beta_p / |K| and
  /// g_K = sum_p g_p / |K| (3 values). By sum_i N_i = 1, sum_ij B_K,ij = sum_p beta_p and
  /// sum_i G_K,i = sum_p g_p.
  void cell_averages(std::vector<dealii::types::global_cell_index> &cells,
                     std::vector<double> &values) const;
  /// The total exchange force on the fluid (N), sum_K sum_i (B_K u - G_K)_i, from the
  /// fluid's own (ghosted) solution on the owners. Collective.
  dealii::Tensor<1, 3> total_force_on_fluid(const VectorType &solution) const;
  /// The same force split by the fluid's constraints @p c (N): first, what its momentum
  /// rows receive, the point terms assembled through @p c as the fluid assembles them
  /// (into a vector with the locally owned @p owned dofs, hanging nodes distributed to
  /// their masters) and summed per velocity component; second, what the constrained
  /// rows take instead (a Dirichlet row: all of it; a row that @p c writes through
  /// other dofs: the difference). Their sum is total_force_on_fluid(). Collective.
  std::pair<dealii::Tensor<1, 3>, dealii::Tensor<1, 3>>
  force_through_constraints(const VectorType &solution,
                            const dealii::AffineConstraints<double> &c,
                            const dealii::IndexSet &owned) const;

private:
  /// Minus the point terms' residual into @p rhs through @p c, as the fluid assembles it.
  void assemble_rows(const VectorType &solution, const dealii::AffineConstraints<double> &c,
                     VectorType &rhs) const;
  static constexpr unsigned int record_size = 1 + 8 + 1 + 3;
  MPI_Comm comm_ = MPI_COMM_WORLD;
  unsigned int rank_ = 0;
  const FluidCellTable *table_ = nullptr;
  double inverse_density_ = 1;
  std::vector<std::vector<double>> outgoing_; ///< [destination rank] records
  // Owned cells with particles: table index, B (64), G (8 x 3, vertex-major).
  std::vector<int> cells_;
  std::vector<double> B_, G_;
  std::vector<int> slot_;                ///< [table cell] -> position in cells_, -1 none
  std::vector<unsigned char> component_; ///< [global system dof] 0..2 u, 3 p
  void accumulate(const double *record);
};
} // namespace eunoe::coupling
