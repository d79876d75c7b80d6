#pragma once
// DEM checkpoints (subsection restart; read by the coupling through 'read dem' /
// 'dem file name'). Rank 0 gathers every particle with its contact history and writes
// one binary file atomically (core::write_file_atomically): a crash while writing leaves
// the previous checkpoint usable. A checkpoint is written right after a neighbour-list
// rebuild, so that the restarted run, which begins with a rebuild, continues bit for bit
// as the uninterrupted one.

#include <eunoe/dem/contact/contact_lists.h>

#include <mpi.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace eunoe::dem
{
struct CheckpointHeader
{
  unsigned long step = 0;
  double time = 0;
  std::int64_t next_id = 0;
  std::vector<unsigned long> inserted; ///< per particle type
  std::vector<double> cuts;            ///< the slab cuts when written
  unsigned long lost = 0;              ///< particles removed so far
  std::vector<std::pair<double, std::string>> output_entries; ///< the .pvd so far
};

/// The checkpoint file of a prefix: <prefix>.checkpoint. The prefix (restart/filename;
/// in a coupled run, void fraction/dem file name) is taken relative to the folder the
/// program runs in, not under the output path, as Lethe's DEM writes and its CFD-DEM
/// reads it: the thesis's B.1 (output path ./output_dem/) and B.2 (./output/), run in
/// one folder, meet at ./dem.checkpoint (doc/dem.md, "Checkpoints").
std::string checkpoint_file_name(const std::string &prefix);

/// A checkpoint of @p prefix in the old layout, when there is none at
/// checkpoint_file_name(prefix): eunoe-particles wrote <output path><prefix>.checkpoint
/// until 2026-12-17. Looks under each of @p output_paths, then in the folders directly
/// inside the working folder (B.1's ./output_dem/); returns the first found, or "".
std::string find_misplaced_checkpoint(const std::string &prefix,
                                      const std::vector<std::string> &output_paths);

/// The advice for a missing checkpoint of @p prefix found at @p misplaced instead: what
/// to set in @p key (or where to move the file). Empty when @p misplaced is empty.
std::string misplaced_checkpoint_advice(const std::string &prefix, const std::string &key,
                                        const std::string &misplaced);

void write_checkpoint(MPI_Comm comm, const std::string &file,
                      const CheckpointHeader &header, const ParticleStorage &p,
                      const RecordTable &records);

/// Reads @p file; appends to @p p (and @p records) the particles for which @p keep(x)
/// is true. @p on_header, if given, sees the header before any particle is kept (the
/// solver takes the saved slab cuts from it). Throws std::runtime_error naming the file
/// if it is missing or corrupt.
CheckpointHeader
read_checkpoint(const std::string &file, ParticleStorage &p, RecordTable &records,
                const std::function<bool(const Vec3 &)> &keep,
                const std::function<void(const CheckpointHeader &)> &on_header = {});
} // namespace eunoe::dem
