#include <eunoe/coupling/exchange/point_exchange.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <algorithm>

namespace eunoe::coupling
{
using namespace dealii;

void PointExchange::reinit(const FluidCellTable &table, const double rho_f, MPI_Comm comm)
{
  table_ = &table;
  comm_ = comm;
  rank_ = Utilities::MPI::this_mpi_process(comm);
  inverse_density_ = 1.0 / rho_f;
  outgoing_.assign(Utilities::MPI::n_mpi_processes(comm), {});
  slot_.assign(table.n_cells(), -1);
  types::global_dof_index n_dofs = 0;
  for (unsigned int c = 0; c < table.n_cells(); ++c)
    for (unsigned int i = 0; i < 32; ++i)
      n_dofs = std::max(n_dofs, table.system_dof(c, i / 8, i % 8) + 1);
  component_.assign(n_dofs, 3);
  for (unsigned int c = 0; c < table.n_cells(); ++c)
    for (unsigned int i = 0; i < 32; ++i)
      component_[table.system_dof(c, i / 8, i % 8)] = i / 8;
  clear();
}

void PointExchange::clear()
{
  for (auto &buffer : outgoing_)
    buffer.clear();
  for (const int c : cells_)
    slot_[c] = -1;
  cells_.clear();
  B_.clear();
  G_.clear();
}

void PointExchange::add(const int cell, const double N[8], const double beta,
                        const Tensor<1, 3> &g)
{
  auto &b = outgoing_[table_->owner(cell)];
  b.push_back(cell);
  b.insert(b.end(), N, N + 8);
  b.push_back(beta);
  for (unsigned int d = 0; d < 3; ++d)
    b.push_back(g[d]);
}

void PointExchange::accumulate(const double *r)
{
  const int c = static_cast<int>(r[0]);
  if (slot_[c] < 0)
  {
    slot_[c] = cells_.size();
    cells_.push_back(c);
    B_.resize(B_.size() + 64, 0.0);
    G_.resize(G_.size() + 24, 0.0);
  }
  double *B = &B_[64 * slot_[c]], *G = &G_[24 * slot_[c]];
  const double *N = r + 1, beta = r[9], *g = r + 10;
  for (unsigned int i = 0; i < 8; ++i)
  {
    const double bN = beta * N[i];
    for (unsigned int j = 0; j < 8; ++j)
      B[8 * i + j] += bN * N[j];
    for (unsigned int d = 0; d < 3; ++d)
      G[3 * i + d] += N[i] * g[d];
  }
}

void PointExchange::communicate()
{
  // Particles whose cell this rank owns need no message.
  std::map<unsigned int, std::vector<double>> send;
  for (unsigned int r = 0; r < outgoing_.size(); ++r)
  {
    auto &buffer = outgoing_[r];
    if (r == rank_)
    {
      for (std::size_t q = 0; q < buffer.size(); q += record_size)
        accumulate(&buffer[q]);
    }
    else if (!buffer.empty())
      send[r].swap(buffer);
  }
  const auto received = Utilities::MPI::some_to_some(comm_, send);
  for (const auto &[r, buffer] : received)
    for (std::size_t q = 0; q < buffer.size(); q += record_size)
      accumulate(&buffer[q]);
  for (auto &[r, buffer] : send) // keep the capacity for the next step
    outgoing_[r].swap(buffer);
}

void PointExchange::assemble_rows(const VectorType &solution,
                                  const AffineConstraints<double> &cn,
                                  VectorType &rhs) const
{
  // The fluid's path for the point terms' residual (VANSAssembler::add_point_terms, then
  // the cell's scatter through the constraints), kept here for the budget's check.
  std::vector<types::global_dof_index> dofs(32);
  Vector<double> R(32);
  for (std::size_t k = 0; k < cells_.size(); ++k)
  {
    const int c = cells_[k];
    const double *B = &B_[64 * k], *G = &G_[24 * k];
    for (unsigned int d = 0; d < 4; ++d)
      for (unsigned int v = 0; v < 8; ++v)
        dofs[8 * d + v] = table_->system_dof(c, d, v);
    R = 0;
    for (unsigned int d = 0; d < 3; ++d)
      for (unsigned int i = 0; i < 8; ++i)
      {
        double Bu = 0;
        for (unsigned int j = 0; j < 8; ++j)
          Bu += B[8 * i + j] * solution[dofs[8 * d + j]];
        R(8 * d + i) = -(Bu - G[3 * i + d]) * inverse_density_;
      }
    cn.distribute_local_to_global(R, dofs, rhs);
  }
}

void PointExchange::point_cells(std::vector<types::global_cell_index> &cells) const
{
  cells.assign(cells_.begin(), cells_.end());
}

void PointExchange::cell_averages(std::vector<types::global_cell_index> &cells,
                                  std::vector<double> &values) const
{
  cells.resize(cells_.size());
  values.assign(4 * cells_.size(), 0.0);
  for (std::size_t k = 0; k < cells_.size(); ++k)
  {
    const int c = cells_[k];
    const double *B = &B_[64 * k], *G = &G_[24 * k];
    const double inverse_volume = 1.0 / table_->volume(c);
    double *v = &values[4 * k];
    for (unsigned int i = 0; i < 64; ++i)
      v[0] += B[i];
    for (unsigned int i = 0; i < 8; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        v[1 + d] += G[3 * i + d];
    for (unsigned int d = 0; d < 4; ++d)
      v[d] *= inverse_volume;
    cells[k] = static_cast<types::global_cell_index>(c);
  }
}

Tensor<1, 3> PointExchange::total_force_on_fluid(const VectorType &solution) const
{
  Tensor<1, 3> f;
  for (std::size_t k = 0; k < cells_.size(); ++k)
  {
    const int c = cells_[k];
    const double *B = &B_[64 * k], *G = &G_[24 * k];
    for (unsigned int d = 0; d < 3; ++d)
      for (unsigned int i = 0; i < 8; ++i)
      {
        double Bu = 0;
        for (unsigned int j = 0; j < 8; ++j)
          Bu += B[8 * i + j] * solution[table_->system_dof(c, d, j)];
        f[d] += Bu - G[3 * i + d];
      }
  }
  for (unsigned int d = 0; d < 3; ++d)
    f[d] = Utilities::MPI::sum(f[d], comm_);
  return f;
}

std::pair<Tensor<1, 3>, Tensor<1, 3>>
PointExchange::force_through_constraints(const VectorType &solution,
                                         const AffineConstraints<double> &cn,
                                         const IndexSet &owned) const
{
  // Received: the fluid's own path, deal.II's distribute_local_to_global into rows.
  VectorType rows(owned, comm_);
  assemble_rows(solution, cn, rows);
  rows.compress(VectorOperation::add);
  Tensor<1, 3> received, constrained;
  for (const auto i : owned)
    if (component_[i] < 3)
      received[component_[i]] -= rows[i] / inverse_density_;
  // Constrained: each row value (B u - G)_i the constraints move or drop.
  for (std::size_t k = 0; k < cells_.size(); ++k)
  {
    const int c = cells_[k];
    const double *B = &B_[64 * k], *G = &G_[24 * k];
    for (unsigned int d = 0; d < 3; ++d)
      for (unsigned int i = 0; i < 8; ++i)
      {
        const auto dof = table_->system_dof(c, d, i);
        if (!cn.is_constrained(dof))
          continue;
        double Bu = 0;
        for (unsigned int j = 0; j < 8; ++j)
          Bu += B[8 * i + j] * solution[table_->system_dof(c, d, j)];
        const double value = Bu - G[3 * i + d];
        constrained[d] += value;
        if (const auto *entries = cn.get_constraint_entries(dof))
          for (const auto &[master, weight] : *entries)
            if (component_[master] < 3)
              constrained[component_[master]] -= weight * value;
      }
  }
  for (unsigned int d = 0; d < 3; ++d)
  {
    received[d] = Utilities::MPI::sum(received[d], comm_);
    constrained[d] = Utilities::MPI::sum(constrained[d], comm_);
  }
  return {received, constrained};
}
} // namespace eunoe::coupling
