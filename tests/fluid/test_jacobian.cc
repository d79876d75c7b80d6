// The Jacobian that VANSAssembler assembles by hand is the derivative of the residual it
// assembles (issue 10, item 10): every column of the assembled Jacobian is compared with
// the central finite difference of the assembled residual in that unknown, on small
// distorted meshes (2D Q1 and Q2, 3D Q1), for models A and B with grad-div on, BDF2 with
// d eps/dt, a non-uniform eps and a non-uniform beta (momentum exchange), an explicit
// force and the CFD-DEM cell averages of the strong residual (Input::cell_exchange). tau
// and gamma are frozen in the Jacobian (doc/fluid.md, "Non-linear solver"), so the residual
// is evaluated with tau and gamma of a fixed velocity (Input::stabilization_velocity); with
// that, the residual is a polynomial of degree 3 in the unknowns (the SUPG term tau r_m (u
// . grad w)).
//
// Finite-difference step and norm: central differences with step h = 1e-5 (the nodal
// values are O(1)) have a truncation error h^2/6 |R'''| ~ 1e-11 and a round-off error
// ~ 1e-16 |R| / h ~ 1e-11 relative to the entries, five orders below the 1e-6 asked.
// The comparison is per row (one equation at one node), relative to the largest entry of
// that row: the momentum rows (mass term alpha_0 eps ~ 1.5) and the continuity rows
// (PSPG tau-weighted Laplacian) differ in scale, and a global norm would let an error in
// the smaller rows hide. The parameters (dt = 1, nu = 0.1, h = 1/4, |u| ~ 1, beta ~ 1,
// |grad eps| ~ 1) make every term of the kernel (mass, convection, viscous, the model-A
// pressure and eps-gradient terms, drag, SUPG, PSPG, grad-div) O(0.1-1) of the row's
// largest entry, so a wrong or missing term shows at 1e-2, not 1e-6.
#include <eunoe/fluid/solver/bdf_coefficients.h>
#include <eunoe/fluid/solver/vans_assembler.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace dealii;
using eunoe::fluid::VANSAssembler;

namespace
{
using VectorType = TrilinosWrappers::MPI::Vector;

/// A constant momentum and mass source (it does not enter the Jacobian; it is there so
/// that the residual is the one the solver assembles).
template <int dim>
class ConstantSource : public Function<dim>
{
public:
  ConstantSource() : Function<dim>(dim + 1) {}
  double value(const Point<dim> &, const unsigned int c) const override
  {
    return 0.3 + 0.1 * c;
  }
};

void fill_random(VectorType &v, std::mt19937 &rng, const double lo, const double hi)
{
  std::uniform_real_distribution<double> d(lo, hi);
  for (const auto i : v.locally_owned_elements())
    v[i] = d(rng);
  v.compress(VectorOperation::insert);
}

template <int dim>
bool check(const unsigned int degree, const unsigned int refinement, const bool model_a)
{
  const MPI_Comm comm = MPI_COMM_SELF;
  Triangulation<dim> tria;
  GridGenerator::hyper_cube(tria, 0., 1.);
  tria.refine_global(refinement);
  GridTools::distort_random(0.2, tria, false, 17);
  MappingQ<dim> mapping(1);
  FESystem<dim> fe(FE_Q<dim>(degree), dim + 1);
  FE_Q<dim> eps_fe(degree);
  FESystem<dim> force_fe(FE_Q<dim>(degree), dim);
  DoFHandler<dim> dof(tria), eps_dof(tria), force_dof(tria);
  dof.distribute_dofs(fe);
  eps_dof.distribute_dofs(eps_fe);
  force_dof.distribute_dofs(force_fe);
  const IndexSet all = complete_index_set(dof.n_dofs());
  const IndexSet eps_all = complete_index_set(eps_dof.n_dofs());
  const IndexSet force_all = complete_index_set(force_dof.n_dofs());

  AffineConstraints<double> constraints; // none: every cell takes the direct CSR path
  constraints.close();
  DynamicSparsityPattern dsp(dof.n_dofs());
  DoFTools::make_sparsity_pattern(dof, dsp, constraints, false);
  TrilinosWrappers::SparseMatrix matrix;
  matrix.reinit(all, all, dsp, comm);

  std::mt19937 rng(4242 + 10 * degree + dim + (model_a ? 1 : 0));
  VectorType x(all, comm), x1(all, comm), x2(all, comm), xs(all, comm);
  fill_random(x, rng, -1., 1.);
  fill_random(x1, rng, -1., 1.);
  fill_random(x2, rng, -1., 1.);
  fill_random(xs, rng, -1., 1.);
  std::array<VectorType, 3> eps;
  for (auto &e : eps)
  {
    e.reinit(eps_all, comm);
    fill_random(e, rng, 0.4, 0.95);
  }
  VectorType beta(eps_all, comm), force(force_all, comm);
  fill_random(beta, rng, 0.5, 1.5);
  fill_random(force, rng, -1., 1.);
  VectorType rhs(all, comm);

  VANSAssembler<dim> assembler;
  assembler.reinit(mapping, dof, eps_dof, force_dof, constraints, x, eps[0], force, rhs,
                   matrix);
  const ConstantSource<dim> source;
  typename VANSAssembler<dim>::Input in;
  VectorType probe(all, comm);
  in.solution = &probe;
  in.old = {{&x1, &x2}};
  in.eps = {{&eps[0], &eps[1], &eps[2]}};
  in.beta = &beta;
  in.force = &force;
  in.source = &source;
  in.stabilization_velocity = &xs;
  // The coupling's cell averages in the strong residual: beta_K ~ 1, g_K ~ 1 per cell.
  std::vector<double> cell_exchange(tria.n_active_cells() * (dim + 1));
  {
    std::uniform_real_distribution<double> d(-1., 1.);
    for (unsigned int k = 0; k < cell_exchange.size(); ++k)
      cell_exchange[k] = k % (dim + 1) == 0 ? 1. + 0.5 * d(rng) : d(rng);
  }
  in.cell_exchange = cell_exchange.data();
  in.bdf_order = 2;
  const double dt = 1.0, dt_old = 0.8;
  in.alpha = eunoe::fluid::bdf_coefficients(2, dt, dt_old);
  in.inverse_dt = 1. / dt;
  in.nu = 0.1;
  in.inverse_density = 1.0;
  in.model_a = model_a;
  in.grad_div = true;
  in.eps_time_derivative = true;

  probe = x;
  matrix = 0;
  rhs = 0;
  assembler.assemble(in, rhs, &matrix, nullptr, nullptr);
  matrix.compress(VectorOperation::add);

  const unsigned int nd = dof.n_dofs();
  FullMatrix<double> J(nd, nd), fd(nd, nd);
  for (unsigned int i = 0; i < nd; ++i)
    for (auto it = matrix.begin(i); it != matrix.end(i); ++it)
      J(i, it->column()) = it->value();
  const double h = 1e-5;
  VectorType rp(all, comm), rm(all, comm);
  for (unsigned int j = 0; j < nd; ++j)
  {
    probe = x;
    probe[j] += h;
    rp = 0;
    assembler.assemble(in, rp, nullptr, nullptr, nullptr);
    probe[j] = x[j] - h;
    rm = 0;
    assembler.assemble(in, rm, nullptr, nullptr, nullptr);
    // The assembler adds minus the residual.
    for (unsigned int i = 0; i < nd; ++i)
      fd(i, j) = -(rp[i] - rm[i]) / (2 * h);
  }
  double worst = 0, frobenius_diff = 0, frobenius = 0;
  unsigned int worst_row = 0;
  for (unsigned int i = 0; i < nd; ++i)
  {
    double row_max = 0, diff = 0;
    for (unsigned int j = 0; j < nd; ++j)
    {
      row_max = std::max(row_max, std::abs(J(i, j)));
      diff = std::max(diff, std::abs(J(i, j) - fd(i, j)));
      frobenius_diff += (J(i, j) - fd(i, j)) * (J(i, j) - fd(i, j));
      frobenius += J(i, j) * J(i, j);
    }
    const double rel = diff / std::max(row_max, 1e-300);
    if (rel > worst)
    {
      worst = rel;
      worst_row = i;
    }
  }
  const bool ok = worst <= 1e-6;
  std::cout << dim << "D Q" << degree << ", " << (model_a ? "model A" : "model B") << ", "
            << tria.n_active_cells() << " cells, " << nd
            << " unknowns: max over rows of max|J - J_fd| / max|J| = " << worst << " (row "
            << worst_row
            << "), Frobenius |J - J_fd| / |J| = " << std::sqrt(frobenius_diff / frobenius)
            << " (need <= 1e-6): " << (ok ? "PASS" : "FAIL") << std::endl;
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = true;
  for (const bool model_a : {true, false})
  {
    ok = check<2>(1, 2, model_a) && ok;
    ok = check<2>(2, 2, model_a) && ok;
    ok = check<3>(1, 1, model_a) && ok;
  }
  std::cout << (ok ? "all cases PASS" : "some case FAILED") << std::endl;
  return ok ? 0 : 1;
}
