#include <eunoe/dem/contact/contact_force_model.h>
#include <eunoe/dem/contact/hertz_mindlin_limit_force.h>
#include <eunoe/dem/contact/hertz_mindlin_limit_overlap.h>
#include <eunoe/dem/contact/linear_spring_dashpot.h>
#include <eunoe/dem/contact/rolling_resistance.h>
#include <eunoe/dem/contact/tangential_history.h>

#include <stdexcept>

namespace eunoe::dem
{
namespace
{
template <class PPLaw, class PWLaw, class Rolling>
class ContactForceModelImpl final : public ContactForceModel
{
public:
  double add_pair_forces(ParticleStorage &p, PairList &pairs,
                         const ContactPropertyTable &table, double dt) const override
  {
    const Vec3 *__restrict x = p.x.data();
    const Vec3 *__restrict v = p.v.data();
    const Vec3 *__restrict w = p.omega.data();
    Vec3 *__restrict f = p.force.data();
    Vec3 *__restrict tq = p.torque.data();
    const double *__restrict r = p.radius.data();
    const double *__restrict m = p.mass.data();
    const std::int32_t *__restrict type = p.type.data();
    const std::uint32_t *__restrict pa = pairs.a.data();
    const std::uint32_t *__restrict pb = pairs.b.data();
    Vec3 *__restrict hist = pairs.hist.data();
    const PairProperties *props = table.data();
    const unsigned int stride = table.row_stride();
    const std::uint32_t n_owned = p.n_owned;
    const std::size_t n = pairs.size();
    double contacts = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::uint32_t i = pa[k], j = pb[k];
      const Vec3 d = {x[j].x - x[i].x, x[j].y - x[i].y, x[j].z - x[i].z};
      const double rs = r[i] + r[j];
      const double d2 = d.x * d.x + d.y * d.y + d.z * d.z;
      if (d2 >= rs * rs)
      {
        hist[k] = Vec3();
        continue;
      }
      contacts += (i < n_owned && j < n_owned) ? 1.0 : 0.5;
      const double dist = std::sqrt(d2);
      const double inv = 1.0 / dist;
      const Vec3 nrm = {d.x * inv, d.y * inv, d.z * inv}; // from i to j
      const double dn = rs - dist;
      // Relative velocity of i with respect to j at the contact point.
      const Vec3 rw = {r[i] * w[i].x + r[j] * w[j].x, r[i] * w[i].y + r[j] * w[j].y,
                       r[i] * w[i].z + r[j] * w[j].z};
      const Vec3 c = cross(rw, nrm);
      const Vec3 vr = {v[i].x - v[j].x + c.x, v[i].y - v[j].y + c.y, v[i].z - v[j].z + c.z};
      const double vn = dot(vr, nrm);
      const Vec3 vt = {vr.x - vn * nrm.x, vr.y - vn * nrm.y, vr.z - vn * nrm.z};
      advance_history(hist[k], nrm, vt, dt);
      // R* = r_i r_j / (r_i + r_j), m* = m_i m_j / (m_i + m_j), with one division.
      const double ms = m[i] + m[j];
      const double inv_both = 1.0 / (rs * ms);
      const double r_eff = r[i] * r[j] * ms * inv_both;
      const double m_eff = m[i] * m[j] * rs * inv_both;
      const PairProperties &pp = props[type[i] * stride + type[j]];
      double fn;
      Vec3 ft;
      PPLaw::compute(pp, r_eff, m_eff, dn, vn, vt, hist[k], fn, ft);
      const Vec3 F = {-fn * nrm.x + ft.x, -fn * nrm.y + ft.y, -fn * nrm.z + ft.z};
      f[i] += F;
      f[j] -= F;
      // Torques of the tangential force: r_i n x f_t on i, r_j n x f_t on j.
      const Vec3 nt = cross(nrm, ft);
      const Vec3 mr = Rolling::torque(pp, r_eff, fn, w[i], w[j], nrm, r[i], r[j]);
      tq[i].x += r[i] * nt.x + mr.x;
      tq[i].y += r[i] * nt.y + mr.y;
      tq[i].z += r[i] * nt.z + mr.z;
      tq[j].x += r[j] * nt.x - mr.x;
      tq[j].y += r[j] * nt.y - mr.y;
      tq[j].z += r[j] * nt.z - mr.z;
    }
    return contacts;
  }

  unsigned long add_wall_forces(ParticleStorage &p, WallContactList &contacts,
                                const WallSet &walls, const ContactPropertyTable &table,
                                double dt, Vec3 *wall_force) const override
  {
    const WallGeometry *geom = walls.geometry().data();
    unsigned long count = 0;
    const Vec3 zero;
    for (std::size_t k = 0; k < contacts.size(); ++k)
    {
      const std::uint32_t i = contacts.particle[k];
      const WallGeometry &g = geom[contacts.wall[k]];
      Vec3 nrm; // from the particle towards the wall
      double dn;
      const double ri = p.radius[i];
      if (g.kind == WallGeometry::mesh_cylinder)
      {
        const Vec3 d = p.x[i] - g.point;
        const double a = dot(d, g.normal);
        const Vec3 rho = d - a * g.normal;
        const double rl = norm(rho);
        dn = ri - (g.radius - rl);
        nrm = rl > 0 ? (1.0 / rl) * rho : Vec3();
      }
      else if (g.kind == WallGeometry::mesh_plane)
      {
        dn = ri + dot(p.x[i] - g.point, g.normal);
        nrm = g.normal;
      }
      else
      {
        const double s = dot(p.x[i] - g.point, g.normal);
        dn = ri - std::abs(s);
        nrm = s > 0 ? -g.normal : g.normal;
      }
      if (dn <= 0 || !g.active)
      {
        contacts.hist[k] = Vec3();
        continue;
      }
      ++count;
      const Vec3 vr = p.v[i] + cross(ri * p.omega[i], nrm);
      const double vn = dot(vr, nrm);
      const Vec3 vt = vr - vn * nrm;
      advance_history(contacts.hist[k], nrm, vt, dt);
      const PairProperties &pp = table.wall(p.type[i]);
      double fn;
      Vec3 ft;
      PWLaw::compute(pp, ri, p.mass[i], dn, vn, vt, contacts.hist[k], fn, ft);
      const Vec3 F = (-fn) * nrm + ft;
      p.force[i] += F;
      if (wall_force)
        wall_force[contacts.wall[k]] += F;
      p.torque[i] +=
          ri * cross(nrm, ft) + Rolling::torque(pp, ri, fn, p.omega[i], zero, nrm, ri, 0.0);
    }
    return count;
  }

  std::string description() const override
  {
    return std::string("particle-particle ") + PPLaw::name + ", particle-wall " +
           (std::string(PWLaw::name) == "linear" ? "linear" : "nonlinear (Hertz-Mindlin)") +
           ", rolling resistance " + Rolling::name;
  }
};

template <class PP, class PW>
std::unique_ptr<ContactForceModel> with_rolling(const std::string &rolling)
{
  if (rolling == "constant")
    return std::make_unique<ContactForceModelImpl<PP, PW, ConstantRollingResistance>>();
  if (rolling == "viscous")
    return std::make_unique<ContactForceModelImpl<PP, PW, ViscousRollingResistance>>();
  if (rolling == "none")
    return std::make_unique<ContactForceModelImpl<PP, PW, NoRollingResistance>>();
  throw std::invalid_argument("unknown rolling resistance method '" + rolling + "'");
}

template <class PP>
std::unique_ptr<ContactForceModel> with_wall(const std::string &pw,
                                             const std::string &rolling)
{
  if (pw == "nonlinear")
    return with_rolling<PP, HertzMindlinLimitOverlap>(rolling);
  if (pw == "linear")
    return with_rolling<PP, LinearSpringDashpot>(rolling);
  throw std::invalid_argument("unknown particle wall contact force method '" + pw + "'");
}
} // namespace

std::unique_ptr<ContactForceModel> create_contact_force_model(const std::string &pp,
                                                              const std::string &pw,
                                                              const std::string &rolling)
{
  if (pp == "hertz_mindlin_limit_overlap")
    return with_wall<HertzMindlinLimitOverlap>(pw, rolling);
  if (pp == "hertz_mindlin_limit_force")
    return with_wall<HertzMindlinLimitForce>(pw, rolling);
  if (pp == "linear")
    return with_wall<LinearSpringDashpot>(pw, rolling);
  throw std::invalid_argument("unknown particle particle contact force method '" + pp +
                              "'");
}
} // namespace eunoe::dem
