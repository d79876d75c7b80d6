#!/usr/bin/env python3
"""Writes tests/fluid/manufactured_flow_generated.h: the exact fields and the source terms
of the manufactured VANS flow of the fluid tests, derived symbolically with sympy from
the model equations as MODELS.md and thesis Eq. 2.26 state them, independently of the
solver's own model code (src/fluid/solver/vans_assembler.cc), so that an error in the
form the solver discretises shows in the manufactured-solution tests.

Two flows on [0, 1]^2 (u divergence-free), with f(t), g(t) any time factors:
  trigonometric (spatial convergence; functions exact_fields, source_model_a, _b):
    u   = f(t) (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y))
    p   = f(t) cos(pi x) cos(pi y)                     (kinematic pressure)
    eps = e0 + e1 g(t) sin(pi x + 0.3) cos(pi y)       (e0 = 1, e1 = 0: Navier-Stokes)
  polynomial, in the Q2 space (time convergence; the same names + _polynomial):
    u   = f(t) (2 x^2 y + x/2, -2 x y^2 - y/2),  p = f(t) (x y - 1/4),
    eps = e0 + e1 g(t) (x + y) / 2
Model equations (kinematic units, tau = nu grad u, MODELS.md "Fluid"):
    continuity: d eps/dt + div(eps u)                           = s_mass
    model A:    d(eps u)/dt + div(eps u (x) u) + eps grad p - eps div tau = s + u s_mass
    model B:    d(eps u)/dt + div(eps u (x) u) +     grad p -     div tau = s + u s_mass
The solver discretises the momentum equations in non-conservative form, eps (u_t +
(u . grad) u) = d(eps u)/dt + div(eps u (x) u) - u [d eps/dt + div(eps u)]; with the
manufactured mass source the bracket is s_mass, so the momentum source s of the solver's
equation is the conservative left-hand side minus u s_mass (the "+ u s_mass" above).

The generated functions take the values f, df/dt, g, dg/dt at the time of evaluation,
so that a test chooses the time dependence (constant, linear, nonlinear).

usage: .venv/bin/python tests/fluid/generate_manufactured_flow.py   (rewrites the header)
"""
import pathlib
import shutil
import subprocess

import sympy as sp

x, y, t = sp.symbols("x y t", real=True)
nu, e0, e1 = sp.symbols("nu e0 e1", real=True)
f = sp.Function("f")(t)
g = sp.Function("g")(t)
pi = sp.pi
X = [x, y]


def div(v):
    return sum(sp.diff(v[i], X[i]) for i in range(2))


def grad(s):
    return sp.Matrix([sp.diff(s, X[i]) for i in range(2)])


# The time factors become plain arguments.
F, dF, G, dG = sp.symbols("f df g dg", real=True)
time_values = {sp.Derivative(f, t): dF, sp.Derivative(g, t): dG}


def plain(expr):
    return sp.expand(expr.subs(time_values).subs({f: F, g: G}))


def function(name, args, outputs, doc):
    """One inline C++ function writing the expressions `outputs` into out[]."""
    exprs = [plain(e) for e in outputs]
    subexprs, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("w"))
    lines = [f"/// {doc}",
             f"inline void {name}({', '.join('const double ' + a for a in args)},",
             f"    double *out) noexcept", "{"]
    for s, e in subexprs:
        lines.append(f"  const double {s} = {sp.ccode(e)};")
    for i, e in enumerate(reduced):
        lines.append(f"  out[{i}] = {sp.ccode(e)};")
    lines.append("}")
    return "\n".join(lines)


def flow_functions(suffix, u, p, eps):
    """exact_fields<suffix>, source_model_a<suffix>, source_model_b<suffix>."""
    assert sp.simplify(div(u)) == 0
    tau = sp.Matrix(2, 2, lambda i, j: nu * sp.diff(u[i], X[j]))  # nu du_i/dx_j
    div_tau = sp.Matrix([sum(sp.diff(tau[i, j], X[j]) for j in range(2))
                         for i in range(2)])
    s_mass = sp.diff(eps, t) + div(eps * u)
    conservative = sp.Matrix([sp.diff(eps * u[i], t)
                              + sum(sp.diff(eps * u[i] * u[j], X[j]) for j in range(2))
                              for i in range(2)])
    momentum_a = conservative + eps * grad(p) - eps * div_tau - u * s_mass
    momentum_b = conservative + grad(p) - div_tau - u * s_mass
    args_exact = ["x", "y", "f", "g", "e0", "e1"]
    args_source = ["x", "y", "f", "df", "g", "dg", "e0", "e1", "nu"]
    return [
        function("exact_fields" + suffix, args_exact, [u[0], u[1], p, eps],
                 "out = (u_x, u_y, p, eps) at (x, y)."),
        function("source_model_a" + suffix, args_source,
                 [momentum_a[0], momentum_a[1], s_mass],
                 "out = (s_x, s_y, s_mass) of model A (eps grad p, eps div tau)."),
        function("source_model_b" + suffix, args_source,
                 [momentum_b[0], momentum_b[1], s_mass],
                 "out = (s_x, s_y, s_mass) of model B (grad p, div tau)."),
    ]


# The trigonometric flow (spatial convergence tests).
u = sp.Matrix([f * sp.sin(pi * x) ** 2 * sp.sin(2 * pi * y),
               -f * sp.sin(2 * pi * x) * sp.sin(pi * y) ** 2])
p = f * sp.cos(pi * x) * sp.cos(pi * y)
eps = e0 + e1 * g * sp.sin(pi * x + sp.Rational(3, 10)) * sp.cos(pi * y)
body = flow_functions("", u, p, eps)

# The polynomial flow (time convergence test): stream function x^2 y^2 + x y / 2, so
# u = (2 x^2 y + x/2, -2 x y^2 - y/2) lies in Q2 (degree <= 2 in each variable), as do
# p = x y - 1/4 and eps = e0 + e1 g (x + y) / 2: with Q2-Q2 elements on an affine mesh
# the exact solution is in the discrete space, every term of the discrete equations at
# the exact solution is integrated exactly or cancels pointwise with the source, and
# the discrete solution differs from the exact one by the time discretisation alone.
u = sp.Matrix([f * (2 * x**2 * y + x / 2), -f * (2 * x * y**2 + y / 2)])
p = f * (x * y - sp.Rational(1, 4))
eps = e0 + e1 * g * (x + y) / 2
body += flow_functions("_polynomial", u, p, eps)
header = f"""#pragma once
// GENERATED by tests/fluid/generate_manufactured_flow.py (sympy {sp.__version__}); do not
// edit. The manufactured VANS flow of the fluid tests and its source terms, derived
// symbolically from the model equations (MODELS.md, thesis Eq. 2.26), independently of the
// solver's model code. f, df, g, dg: the time factors and their time derivatives.

#include <cmath>

namespace eunoe::fluid::test::generated
{{
using std::cos;
using std::pow;
using std::sin;

{chr(10).join(b + chr(10) for b in body)}}} // namespace eunoe::fluid::test::generated
"""
header = header.replace("M_PI", "3.14159265358979323846")
out = pathlib.Path(__file__).with_name("manufactured_flow_generated.h")
out.write_text(header)
if shutil.which("clang-format"):  # the repository's .clang-format
    subprocess.run(["clang-format", "-i", str(out)], check=True)
print(f"wrote {out}")
