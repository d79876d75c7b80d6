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

void BlockSchurPreconditioner::FilteredCopy::build(
    const Epetra_CrsMatrix &J, const std::function<bool(int, int)> &keep)
{
  int *offsets = nullptr, *indices = nullptr;
  double *values = nullptr;
  AssertThrow(
      J.ExtractCrsDataPointers(offsets, indices, values) == 0,
      ExcMessage("BlockSchurPreconditioner: the Jacobian's storage is not optimised"));
  const int n_rows = J.NumMyRows();
  std::vector<int> counts(n_rows, 0), row;
  source.clear();
  for (int r = 0; r < n_rows; ++r)
    for (int k = offsets[r]; k < offsets[r + 1]; ++k)
      if (keep(r, indices[k]))
      {
        ++counts[r];
        source.push_back(k);
      }
  Epetra_CrsGraph graph(Copy, J.RowMap(), J.ColMap(), counts.data(), true);
  for (int r = 0; r < n_rows; ++r)
  {
    row.clear();
    for (int k = offsets[r]; k < offsets[r + 1]; ++k)
      if (keep(r, indices[k]))
        row.push_back(indices[k]);
    if (!row.empty())
      graph.InsertMyIndices(r, static_cast<int>(row.size()), row.data());
  }
  graph.FillComplete(J.DomainMap(), J.RangeMap());
  graph.OptimizeStorage();
  matrix = std::make_unique<Epetra_CrsMatrix>(Copy, graph);
  // The entries keep J's (sorted) order within each row: check it once.
  int *f_offsets = nullptr, *f_indices = nullptr;
  double *f_values = nullptr;
  AssertThrow(matrix->ExtractCrsDataPointers(f_offsets, f_indices, f_values) == 0,
              ExcMessage("BlockSchurPreconditioner: filtered matrix storage"));
  for (std::size_t i = 0; i < source.size(); ++i)
    AssertThrow(f_indices[i] == indices[source[i]],
                ExcMessage("BlockSchurPreconditioner: filtered matrix ordering"));
  copy(J);
}

void BlockSchurPreconditioner::FilteredCopy::copy(const Epetra_CrsMatrix &J)
{
  int *offsets = nullptr, *indices = nullptr, *f_offsets = nullptr, *f_indices = nullptr;
  double *values = nullptr, *f_values = nullptr;
  J.ExtractCrsDataPointers(offsets, indices, values);
  matrix->ExtractCrsDataPointers(f_offsets, f_indices, f_values);
  const std::size_t n = source.size();
  for (std::size_t i = 0; i < n; ++i)
    f_values[i] = values[source[i]];
}

void BlockSchurPreconditioner::initialize(
    const TrilinosWrappers::SparseMatrix &system,
    const TrilinosWrappers::SparseMatrix &schur, const IndexSet &pressure_owned,
    const std::vector<unsigned int> &pressure_positions,
    const std::function<unsigned int(types::global_dof_index)> &component,
    const unsigned int pressure_component, const ILUData &ilu,
    const TrilinosWrappers::PreconditionAMG::AdditionalData &amg)
{
  system_ = &system;
  positions_ = pressure_positions;
  const Epetra_CrsMatrix &J = system.trilinos_matrix();

  // Components of J's rows and columns (local indices).
  const Epetra_BlockMap &rows = J.RowMap(), &cols = J.ColMap();
  std::vector<unsigned char> row_c(rows.NumMyElements()), col_c(cols.NumMyElements());
  for (int r = 0; r < rows.NumMyElements(); ++r)
    row_c[r] = component(rows.GID(r));
  for (int c = 0; c < cols.NumMyElements(); ++c)
    col_c[c] = component(cols.GID(c));
  const unsigned char P = pressure_component;
  // The matrix the ILU factorises: J without the couplings between different velocity
  // components (Newton's convection term e N_j du_a/dx_c, grad-div, SUPG cross terms),
  // which are small against the mass term alpha_0 eps M when a time step is taken; it
  // has 10 of J's 16 entries per pair of nodes, so its factorisation and solves are
  // cheaper, and GMRES on the whole J corrects what it leaves out.
  ilu_matrix_.build(J, [&](const int r, const int c)
                    { return row_c[r] == col_c[c] || row_c[r] == P || col_c[c] == P; });
  // J's pressure columns, for J [0; z_p].
  pressure_columns_.build(J, [&](int, const int c) { return col_c[c] == P; });

  // ILU, block Jacobi across ranks (Ifpack's additive Schwarz without overlap); the
  // symbolic phase is kept, so that a new Jacobian costs only the numerical one.
  Ifpack factory;
  ilu_.reset(factory.Create("ILU", ilu_matrix_.matrix.get(), 0));
  AssertThrow(ilu_ != nullptr, ExcMessage("Ifpack could not create an ILU"));
  Teuchos::ParameterList list;
  list.set("fact: level-of-fill", static_cast<int>(ilu.fill));
  list.set("fact: absolute threshold", ilu.absolute_tolerance);
  list.set("fact: relative threshold", ilu.relative_tolerance);
  list.set("schwarz: combine mode", "Add");
  ilu_->SetParameters(list);
  AssertThrow(ilu_->Initialize() == 0, ExcMessage("Ifpack ILU: Initialize failed"));
  AssertThrow(ilu_->Compute() == 0, ExcMessage("Ifpack ILU: Compute failed"));

  amg_.initialize(schur, amg);

  const MPI_Comm comm = system.get_mpi_communicator();
  r_p_.reinit(pressure_owned, comm);
  z_p_.reinit(pressure_owned, comm);
  z_.reinit(system.locally_owned_range_indices(), comm);
  w_.reinit(z_);
}

void BlockSchurPreconditioner::recompute()
{
  const Epetra_CrsMatrix &J = system_->trilinos_matrix();
  pressure_columns_.copy(J);
  ilu_matrix_.copy(J);
  AssertThrow(ilu_->Compute() == 0, ExcMessage("Ifpack ILU: Compute failed"));
  amg_.reinit();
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
  pressure_columns_.matrix->Multiply(false, z_.trilinos_vector(), w_.trilinos_vector());
  w_.sadd(-1., 1., src);
  ilu_->ApplyInverse(w_.trilinos_vector(), dst.trilinos_vector());
  dst += z_;
}
} // namespace eunoe::fluid
