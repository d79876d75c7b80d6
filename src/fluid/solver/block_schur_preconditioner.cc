#include <eunoe/fluid/solver/block_schur_preconditioner.h>

#include <deal.II/base/exceptions.h>

#include <Epetra_CrsGraph.h>
#include <Epetra_CrsMatrix.h>
#include <Ifpack.h>
#include <Teuchos_ParameterList.hpp>

namespace eunoe::fluid
{
using namespace dealii;

BlockSchurPreconditioner::BlockSchurPreconditioner() = default;
BlockSchurPreconditioner::~BlockSchurPreconditioner() = default;

void BlockSchurPreconditioner::initialize(
    const TrilinosWrappers::SparseMatrix &system,
    const TrilinosWrappers::SparseMatrix &schur, const IndexSet &pressure_owned,
    const IndexSet &pressure_relevant, const std::vector<unsigned int> &pressure_positions,
    const ILUData &ilu, const TrilinosWrappers::PreconditionAMG::AdditionalData &amg)
{
  system_ = &system;
  positions_ = pressure_positions;
  const Epetra_CrsMatrix &J = system.trilinos_matrix();

  // ILU of the whole Jacobian, block Jacobi across ranks (Ifpack's additive Schwarz
  // without overlap), the same factorisation as preconditioner = ilu; kept so that a new
  // Jacobian costs only the numerical factorisation.
  Ifpack factory;
  ilu_.reset(factory.Create("ILU", const_cast<Epetra_CrsMatrix *>(&J), 0));
  AssertThrow(ilu_ != nullptr, ExcMessage("Ifpack could not create an ILU"));
  Teuchos::ParameterList list;
  list.set("fact: level-of-fill", static_cast<int>(ilu.fill));
  list.set("fact: absolute threshold", ilu.absolute_tolerance);
  list.set("fact: relative threshold", ilu.relative_tolerance);
  list.set("schwarz: combine mode", "Add");
  ilu_->SetParameters(list);
  AssertThrow(ilu_->Initialize() == 0, ExcMessage("Ifpack ILU: Initialize failed"));

  amg_.initialize(schur, amg);

  // The graph of J's pressure columns, with the index of each entry in J's values.
  int *offsets = nullptr, *indices = nullptr;
  double *values = nullptr;
  AssertThrow(
      J.ExtractCrsDataPointers(offsets, indices, values) == 0,
      ExcMessage("BlockSchurPreconditioner: the Jacobian's storage is not optimised"));
  const Epetra_BlockMap &cols = J.ColMap();
  std::vector<char> is_pressure(cols.NumMyElements());
  for (int c = 0; c < cols.NumMyElements(); ++c)
    is_pressure[c] = pressure_relevant.is_element(cols.GID(c));
  const int n_rows = J.NumMyRows();
  std::vector<int> counts(n_rows, 0);
  pressure_column_source_.clear();
  for (int r = 0; r < n_rows; ++r)
    for (int k = offsets[r]; k < offsets[r + 1]; ++k)
      if (is_pressure[indices[k]])
      {
        ++counts[r];
        pressure_column_source_.push_back(k);
      }
  Epetra_CrsGraph graph(Copy, J.RowMap(), J.ColMap(), counts.data(), true);
  std::vector<int> row;
  for (int r = 0; r < n_rows; ++r)
  {
    row.clear();
    for (int k = offsets[r]; k < offsets[r + 1]; ++k)
      if (is_pressure[indices[k]])
        row.push_back(indices[k]);
    if (!row.empty())
      graph.InsertMyIndices(r, static_cast<int>(row.size()), row.data());
  }
  graph.FillComplete(J.DomainMap(), J.RangeMap());
  graph.OptimizeStorage();
  pressure_columns_ = std::make_unique<Epetra_CrsMatrix>(Copy, graph);
  // The entries keep J's (sorted) order within each row: check it once.
  int *p_offsets = nullptr, *p_indices = nullptr;
  double *p_values = nullptr;
  AssertThrow(pressure_columns_->ExtractCrsDataPointers(p_offsets, p_indices, p_values) ==
                  0,
              ExcMessage("BlockSchurPreconditioner: pressure-column storage"));
  for (std::size_t i = 0; i < pressure_column_source_.size(); ++i)
    AssertThrow(p_indices[i] == indices[pressure_column_source_[i]],
                ExcMessage("BlockSchurPreconditioner: pressure-column ordering"));

  const MPI_Comm comm = system.get_mpi_communicator();
  r_p_.reinit(pressure_owned, comm);
  z_p_.reinit(pressure_owned, comm);
  z_.reinit(system.locally_owned_range_indices(), comm);
  w_.reinit(z_);
  AssertThrow(ilu_->Compute() == 0, ExcMessage("Ifpack ILU: Compute failed"));
  copy_pressure_columns();
}

void BlockSchurPreconditioner::recompute(const bool refactor_ilu)
{
  if (refactor_ilu)
    AssertThrow(ilu_->Compute() == 0, ExcMessage("Ifpack ILU: Compute failed"));
  amg_.reinit();
  copy_pressure_columns();
}

void BlockSchurPreconditioner::copy_pressure_columns()
{
  int *offsets = nullptr, *indices = nullptr, *p_offsets = nullptr, *p_indices = nullptr;
  double *values = nullptr, *p_values = nullptr;
  system_->trilinos_matrix().ExtractCrsDataPointers(offsets, indices, values);
  pressure_columns_->ExtractCrsDataPointers(p_offsets, p_indices, p_values);
  const std::size_t n = pressure_column_source_.size();
  for (std::size_t i = 0; i < n; ++i)
    p_values[i] = values[pressure_column_source_[i]];
}

void BlockSchurPreconditioner::vmult(VectorType &dst, const VectorType &src) const
{
  // Restriction to the pressure dofs and back: plain copies of local entries.
  const double *s = src.begin();
  double *rp = r_p_.begin();
  const std::size_t n = positions_.size();
  for (std::size_t k = 0; k < n; ++k)
    rp[k] = s[positions_[k]];
  amg_.vmult(z_p_, r_p_);
  z_ = 0;
  double *z = z_.begin();
  const double *zp = z_p_.begin();
  for (std::size_t k = 0; k < n; ++k)
    z[positions_[k]] = zp[k];
  pressure_columns_->Multiply(false, z_.trilinos_vector(), w_.trilinos_vector());
  w_.sadd(-1., 1., src);
  ilu_->ApplyInverse(w_.trilinos_vector(), dst.trilinos_vector());
  dst += z_;
}
} // namespace eunoe::fluid
