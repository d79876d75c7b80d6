#!/usr/bin/env python3
"""Independent check of liggghts-collisions.csv (no LIGGGHTS needed).

Integrates the head-on normal-contact ODE that LIGGGHTS 3.8's `model hertz` solves,
    m* d'' = -kn d - gn d',   kn = 4/3 Y* sqrt(R* d),   Sn = 2 Y* sqrt(R* d),
    gn = -2 sqrt(5/6) beta sqrt(Sn m*),   beta = ln e / sqrt(ln^2 e + pi^2),
(force not clipped, so it turns attractive near the end of the contact) with RK4 and a
very small step, from d = 0 at approach speed 1 m/s until d returns to 0.
Y* = Y / (2 (1 - nu^2)) for both cases (the wall has the particles' material);
particle-particle: m* = m/2, R* = R/2; particle-wall: m* = m, R* = R.
Prints e_eff, the contact duration and the maximum overlap; also the elastic Hertz
closed form t = 2.868 (m*^2 / (R* Y*^2 v))^(1/5), d_max = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5).
"""
import math

D, RHO, Y, NU, V0 = 3.09e-3, 3586.0, 1e7, 0.3, 1.0
M = RHO * math.pi / 6 * D**3
YS = Y / (2 * (1 - NU * NU))


def collide(e, ms, rs, dt=1e-9):
    lne = math.log(e)
    beta = lne / math.sqrt(lne * lne + math.pi**2)

    def acc(x, v):
        x = max(x, 0.0)
        s = math.sqrt(rs * x)
        gn = -2 * math.sqrt(5 / 6) * beta * math.sqrt(2 * YS * s * ms)
        return (-4 / 3 * YS * s * x - gn * v) / ms

    x, v, t, xmax = 0.0, V0, 0.0, 0.0
    while True:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + dt / 2 * k1v, acc(x + dt / 2 * k1x, v + dt / 2 * k1v)
        k3x, k3v = v + dt / 2 * k2v, acc(x + dt / 2 * k2x, v + dt / 2 * k2v)
        k4x, k4v = v + dt * k3v, acc(x + dt * k3x, v + dt * k3v)
        xn = x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        vn = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if xn <= 0.0 and t > 0.0:
            tc = t + dt * x / (x - xn)          # interpolate the zero crossing
            return -vn / V0, tc, xmax
        x, v, t = xn, vn, t + dt
        xmax = max(xmax, x)


for case, ms, rs in (("particle_particle", M / 2, D / 4), ("particle_wall", M, D / 2)):
    t_el = 2.868265699 * (ms**2 / (rs * YS**2 * V0)) ** 0.2
    d_el = (15 * ms * V0**2 / (16 * YS * math.sqrt(rs))) ** 0.4
    print(f"{case:18s} e=1.0 (closed form)  contact={t_el:.7e} s max_overlap={d_el:.7e} m")
    for e in (0.2, 0.5, 0.9):
        ee, tc, dm = collide(e, ms, rs)
        print(f"{case:18s} e={e:<4} e_eff={ee:.7f} contact={tc:.7e} s max_overlap={dm:.7e} m")
