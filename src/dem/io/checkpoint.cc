#include <eunoe/core/atomic_file.h>
#include <eunoe/dem/io/checkpoint.h>
#include <eunoe/dem/particles/particle_packing.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace eunoe::dem
{
namespace
{
constexpr char magic[8] = {'E', 'U', 'N', 'O', 'E', 'D', 'E', 'M'};
constexpr std::uint32_t version = 2; // 2: the coupling's per-particle columns

template <class T>
void put(std::string &s, const T &v)
{
  s.append(reinterpret_cast<const char *>(&v), sizeof(T));
}

struct Reader
{
  const std::string &s;
  std::size_t at = 0;
  const std::string &file;
  template <class T>
  T get()
  {
    if (at + sizeof(T) > s.size())
      throw std::runtime_error("checkpoint '" + file + "' is truncated");
    T v;
    std::memcpy(&v, s.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
};

/// Rank 0: the header and the gathered particles, written atomically.
void write_file(const std::string &file, const CheckpointHeader &h, std::uint64_t n_total,
                const std::vector<double> &all)
{
  std::string s(magic, 8);
  put(s, version);
  put(s, static_cast<std::uint64_t>(h.step));
  put(s, h.time);
  put(s, h.next_id);
  put(s, static_cast<std::uint64_t>(h.lost));
  put(s, static_cast<std::uint64_t>(h.inserted.size()));
  for (auto v : h.inserted)
    put(s, static_cast<std::uint64_t>(v));
  put(s, static_cast<std::uint64_t>(h.cuts.size()));
  for (auto c : h.cuts)
    put(s, c);
  put(s, static_cast<std::uint64_t>(h.output_entries.size()));
  for (const auto &[t, f] : h.output_entries)
  {
    put(s, t);
    put(s, static_cast<std::uint64_t>(f.size()));
    s += f;
  }
  put(s, static_cast<std::uint64_t>(n_total));
  put(s, static_cast<std::uint64_t>(all.size()));
  s.append(reinterpret_cast<const char *>(all.data()), all.size() * sizeof(double));
  core::write_file_atomically(file, s);
}
} // namespace

std::string checkpoint_file_name(const std::string &prefix)
{
  return prefix + ".checkpoint";
}

std::string find_misplaced_checkpoint(const std::string &prefix,
                                      const std::vector<std::string> &output_paths)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string name = checkpoint_file_name(prefix);
  for (const auto &dir : output_paths)
    if (!dir.empty() && fs::is_regular_file(dir + name, ec))
      return fs::path(dir + name).lexically_normal().string();
  if (fs::path(prefix).is_absolute())
    return "";
  std::vector<std::string> found;
  for (const auto &entry : fs::directory_iterator(".", ec))
    if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / name, ec))
      found.push_back((entry.path() / name).lexically_normal().string());
  std::sort(found.begin(), found.end()); // the same answer on every rank and machine
  return found.empty() ? "" : found.front();
}

std::string misplaced_checkpoint_advice(const std::string &prefix, const std::string &key,
                                        const std::string &misplaced)
{
  if (misplaced.empty())
    return "";
  const std::string suffix = ".checkpoint";
  const std::string at = misplaced.substr(0, misplaced.size() - suffix.size());
  return "; found '" + misplaced +
         "' instead, where eunoe-particles wrote checkpoints under its output path before "
         "2026-12-17: set '" +
         key + " = " + at + "', or move the file to '" + checkpoint_file_name(prefix) + "'";
}

void write_checkpoint(MPI_Comm comm, const std::string &file, const CheckpointHeader &h,
                      const ParticleStorage &p, const RecordTable &records)
{
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::vector<double> local;
  // Without the fluid force's parts: the format stays version 2 (today's checkpoints
  // restart), and the coupling recomputes the parts at its next step, before any output.
  for (unsigned int k = 0; k < p.n_owned; ++k)
    pack_particle(p, records, k, local, false);
  unsigned long n_local = p.n_owned, n_total = 0;
  MPI_Reduce(&n_local, &n_total, 1, MPI_UNSIGNED_LONG, MPI_SUM, 0, comm);
  int count = local.size();
  std::vector<int> counts(size), displs(size + 1, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<double> all;
  if (rank == 0)
  {
    for (int r = 0; r < size; ++r)
      displs[r + 1] = displs[r] + counts[r];
    all.resize(displs[size]);
  }
  MPI_Gatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
              MPI_DOUBLE, 0, comm);
  if (rank == 0)
    write_file(file, h, n_total, all);
  // Every rank returns once the file is there: a restart in the same program (the
  // coupling, the tests) must not look for it before rank 0 has written it.
  MPI_Barrier(comm);
}

CheckpointHeader
read_checkpoint(const std::string &file, ParticleStorage &p, RecordTable &records,
                const std::function<bool(const Vec3 &)> &keep,
                const std::function<void(const CheckpointHeader &)> &on_header)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot open the checkpoint '" + file + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  if (s.size() < 12 || std::memcmp(s.data(), magic, 8) != 0)
    throw std::runtime_error("'" + file + "' is not an Eunoe DEM checkpoint");
  Reader r{s, 8, file};
  if (r.get<std::uint32_t>() != version)
    throw std::runtime_error("'" + file + "' has an unsupported checkpoint version");
  CheckpointHeader h;
  h.step = r.get<std::uint64_t>();
  h.time = r.get<double>();
  h.next_id = r.get<std::int64_t>();
  h.lost = r.get<std::uint64_t>();
  h.inserted.resize(r.get<std::uint64_t>());
  for (auto &v : h.inserted)
    v = r.get<std::uint64_t>();
  h.cuts.resize(r.get<std::uint64_t>());
  for (auto &c : h.cuts)
    c = r.get<double>();
  h.output_entries.resize(r.get<std::uint64_t>());
  for (auto &[t, f] : h.output_entries)
  {
    t = r.get<double>();
    const auto len = r.get<std::uint64_t>();
    if (r.at + len > s.size())
      throw std::runtime_error("checkpoint '" + file + "' is truncated");
    f = s.substr(r.at, len);
    r.at += len;
  }
  const auto n_particles = r.get<std::uint64_t>();
  const auto n_doubles = r.get<std::uint64_t>();
  if (r.at + n_doubles * sizeof(double) != s.size())
    throw std::runtime_error("checkpoint '" + file + "' is truncated or corrupt");
  if (on_header)
    on_header(h);
  std::vector<double> all(n_doubles);
  std::memcpy(all.data(), s.data() + r.at, n_doubles * sizeof(double));
  std::uint64_t seen = 0;
  for (std::size_t q = 0; q < all.size(); ++seen)
  {
    const Vec3 x = {all[q + 2], all[q + 3], all[q + 4]};
    if (keep(x))
      q += unpack_particle(&all[q], p, records, false);
    else
      q += packed_fixed_size + 4 * static_cast<std::size_t>(all[q + packed_fixed_size - 1]);
  }
  if (seen != n_particles)
    throw std::runtime_error("checkpoint '" + file + "' is corrupt (particle count)");
  p.n_owned = p.size();
  return h;
}
} // namespace eunoe::dem
