#pragma once
// The fluid at a particle's centre, interpolated in its cell of the fluid mesh with the
// Q1 shape functions of the field the fluid solved for (FluidCellTable::shape): the
// velocity u, the dynamic pressure gradient grad p (Pa/m; the solver's unknown is the
// kinematic pressure p / rho_f), the vorticity curl u and the void fraction eps.

#include <eunoe/coupling/exchange/replicated_vector.h>
#include <eunoe/coupling/locate/fluid_cell_table.h>

#include <deal.II/base/tensor.h>

namespace eunoe::coupling
{
struct FluidAtParticle
{
  dealii::Tensor<1, 3> u, grad_p, vorticity;
  double eps = 1;
};

inline FluidAtParticle fluid_at_particle(const FluidCellTable &table, const int c,
                                         const double N[8],
                                         const dealii::Tensor<1, 3> dN[8],
                                         const ReplicatedVector &solution,
                                         const ReplicatedVector &eps, const double rho_f)
{
  FluidAtParticle f;
  f.eps = 0;
  dealii::Tensor<2, 3> grad_u; // grad_u[a][b] = d u_a / d x_b
  for (unsigned int v = 0; v < 8; ++v)
  {
    for (unsigned int a = 0; a < 3; ++a)
    {
      const double ua = solution[table.system_dof(c, a, v)];
      f.u[a] += N[v] * ua;
      grad_u[a] += ua * dN[v];
    }
    f.grad_p += solution[table.system_dof(c, 3, v)] * dN[v];
    f.eps += N[v] * eps[table.eps_dof(c, v)];
  }
  f.grad_p *= rho_f;
  f.vorticity[0] = grad_u[2][1] - grad_u[1][2];
  f.vorticity[1] = grad_u[0][2] - grad_u[2][0];
  f.vorticity[2] = grad_u[1][0] - grad_u[0][1];
  return f;
}
} // namespace eunoe::coupling
