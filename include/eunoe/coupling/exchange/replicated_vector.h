#pragma once
// A distributed vector copied in full to every rank (an all-gather of the owned
// values), indexed by global dof. The coupling evaluates the fluid at each rank's
// particles from it: the thesis's column has ~5 10^4 unknowns, a few hundred kB per
// coupling step. The layout (which rank owns which indices) is recorded once; an
// update allocates nothing.

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mpi.h>

#include <vector>

namespace eunoe::coupling
{
class ReplicatedVector
{
public:
  /// Records the layout of vectors with the locally owned @p owned. Collective.
  void reinit(const dealii::IndexSet &owned, MPI_Comm comm);
  /// Copies @p v (owned or ghosted, with the recorded layout) to every rank. Collective.
  void update(const dealii::TrilinosWrappers::MPI::Vector &v);
  double operator[](dealii::types::global_dof_index i) const { return values_[i]; }
  const std::vector<double> &values() const { return values_; }

private:
  MPI_Comm comm_ = MPI_COMM_WORLD;
  std::vector<dealii::types::global_dof_index> owned_; ///< this rank's indices
  std::vector<dealii::types::global_dof_index> order_; ///< all ranks' indices, rank order
  std::vector<int> counts_, displs_;
  std::vector<double> send_, recv_, values_;
};
} // namespace eunoe::coupling
