#pragma once
// The contact force model of a run: particle-particle law x particle-wall law x rolling
// resistance, chosen once by name (LIGGGHTS's style: one law per class, no per-pair
// dispatch). The solver makes two virtual calls per time step; inside, the loops over
// the contact lists are templates on the laws.

#include <eunoe/dem/contact/contact_lists.h>
#include <eunoe/dem/contact/contact_properties.h>
#include <eunoe/dem/walls/wall_set.h>

#include <memory>
#include <string>

namespace eunoe::dem
{
class ContactForceModel
{
public:
  virtual ~ContactForceModel() = default;
  /// Adds the forces and torques of every pair in contact to both particles of the pair;
  /// advances (or clears) each pair's tangential history. Returns the contacts counted
  /// (pairs with a ghost count as half).
  virtual double add_pair_forces(ParticleStorage &p, PairList &pairs,
                                 const ContactPropertyTable &table, double dt) const = 0;
  /// Same for particle-wall contacts. Returns the number of wall contacts. When
  /// @p wall_force is not null, the contact force each wall exerts on the particles is
  /// added to wall_force[w] (one entry per wall of @p walls; the coupling's support
  /// budget): one add per contact, no call or allocation.
  virtual unsigned long add_wall_forces(ParticleStorage &p, WallContactList &contacts,
                                        const WallSet &walls,
                                        const ContactPropertyTable &table, double dt,
                                        Vec3 *wall_force = nullptr) const = 0;
  virtual std::string description() const = 0;
};

/// @p pp: hertz_mindlin_limit_overlap | hertz_mindlin_limit_force | linear;
/// @p pw: nonlinear | linear; @p rolling: constant | viscous | none.
std::unique_ptr<ContactForceModel> create_contact_force_model(const std::string &pp,
                                                              const std::string &pw,
                                                              const std::string &rolling);
} // namespace eunoe::dem
