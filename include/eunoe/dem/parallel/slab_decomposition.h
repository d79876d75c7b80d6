#pragma once
// MPI decomposition of the DEM: rank r owns the particles whose coordinate along the
// decomposition axis lies in [cut[r], cut[r+1]). The cuts follow the particles (load
// balancing by particle count), not the fluid mesh partition; see doc/ARCHITECTURE.md for
// why and for the exchange the coupling does instead. Particles within the contact reach
// of a cut are copied to the neighbouring rank as ghosts; a slab is never thinner than
// that reach, so ghosts only come from the two neighbours.

#include <eunoe/dem/contact/contact_lists.h>

#include <mpi.h>

#include <vector>

namespace eunoe::dem
{
class SlabDecomposition
{
public:
  SlabDecomposition() = default;
  /// @p lo, @p hi: extent of the domain along @p axis; @p min_thickness: the ghost reach.
  SlabDecomposition(MPI_Comm comm, unsigned int axis, double lo, double hi,
                    double min_thickness);

  unsigned int n_ranks() const { return size; }
  unsigned int rank() const { return me; }
  unsigned int axis() const { return ax; }
  unsigned int owner(const Vec3 &x) const;
  const std::vector<double> &cuts() const { return cut; }
  void set_cuts(const std::vector<double> &c) { cut = c; }

  /// max over ranks of owned particles / mean - 1.
  double imbalance(unsigned int n_owned) const;
  /// Moves the cuts so that every rank owns about the same number of particles.
  /// With @p weight (one per owned particle), the cuts split the summed weight instead
  /// of the count.
  void rebalance(const ParticleStorage &p, const std::vector<double> *weight = nullptr);

  /// Sends every owned particle (with its contact records) that is no longer in this
  /// rank's slab to its owner, and receives the ones that are. Drops ghosts.
  void migrate(ParticleStorage &p, RecordTable &records);
  /// Appends to @p p, after the owned particles, copies of the neighbours' particles
  /// within @p reach of this slab; remembers what to send for update_ghosts().
  void build_ghosts(ParticleStorage &p, double reach);
  /// Refreshes the ghosts' positions and (angular) velocities from their owners.
  void update_ghosts(ParticleStorage &p);

private:
  MPI_Comm comm = MPI_COMM_SELF;
  unsigned int size = 1, me = 0, ax = 0;
  double min_thick = 0;
  std::vector<double> cut;
  // update_ghosts: owned indices sent to the lower / upper neighbour, and the number of
  // ghosts received from each.
  std::vector<std::uint32_t> send_lo, send_hi;
  unsigned int recv_lo = 0, recv_hi = 0;
  std::vector<double> buf_send_lo, buf_send_hi, buf_recv_lo, buf_recv_hi;
};
} // namespace eunoe::dem
