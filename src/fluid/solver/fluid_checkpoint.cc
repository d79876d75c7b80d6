// Checkpoint and restart of FluidDynamicsVANS (subsection restart, Lethe names;
// doc/fluid.md, "Checkpoint and restart").
//
// With prefix = <output path><restart/filename>, a checkpoint is
//   <prefix>.fluid.checkpoint             the header (text): time, step, dt, dt_old, BDF
//                                         order, the .pvd records, and the size and FNV-1a
//                                         checksum of each file below (and of itself)
//   <prefix>.fluid.<g>.triangulation,     generation g: the p4est forest and, attached to
//     ...triangulation.info,              its cells (SolutionTransfer), u_{n+1}, u_n,
//     ...triangulation_fixed.data         u_{n-1} and the three void-fraction levels
// Writing is atomic: generation g + 1 is saved under temporary names and renamed, then the
// header is replaced by one rename (core::write_file_atomically), which is the commit; only
// then are the files of generation g removed. A crash at any point leaves one complete
// checkpoint, the old or the new. A restart checks the header's checksum and the size and
// checksum of every file before p4est reads anything, so a missing, truncated or corrupt
// checkpoint is an InputError naming the file and restart/filename, not a crash.
#include <eunoe/core/atomic_file.h>
#include <eunoe/core/file_checksum.h>
#include <eunoe/core/input_error.h>
#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/solution_transfer.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace eunoe::fluid
{
using namespace dealii;

namespace
{
using core::file_checksum;
using core::fnv1a;
using core::hex_double;
using core::hex_u64;
constexpr unsigned int checkpoint_format = 1;
const char *const checkpoint_title =
    "# eunoe-fluid checkpoint (FluidDynamicsVANS); do not edit";
// Files that parallel::distributed::Triangulation::save(name) may write.
const std::vector<std::string> mesh_suffixes = {"", ".info", "_fixed.data",
                                                "_variable.data"};

/// Flushes a file written by another library (p4est, MPI-IO) to the disk.
void sync_file(const std::string &path)
{
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0)
  {
    ::fsync(fd);
    ::close(fd);
  }
}

struct FileRecord
{
  std::string name; // base name, in the output path
  std::uint64_t size = 0, hash = 0;
};

struct CheckpointHeader
{
  unsigned int format = 0, dimension = 0, velocity_order = 0, ranks = 0;
  std::uint64_t coarse_cells = 0, active_cells = 0, dofs = 0, eps_dofs = 0;
  double coarse_fingerprint = 0;
  std::string method;
  double time = 0, dt = 0, dt_old = 0;
  unsigned int step = 0, bdf_order = 0, generation = 0;
  bool eps_external = false;
  std::string mesh; // base name of the triangulation file
  std::vector<FileRecord> files;
  std::vector<std::pair<double, std::string>> pvd;
};

std::string to_text(const CheckpointHeader &h)
{
  std::ostringstream o;
  o << checkpoint_title << '\n'
    << "format " << checkpoint_format << '\n'
    << "dimension " << h.dimension << '\n'
    << "velocity_order " << h.velocity_order << '\n'
    << "ranks " << h.ranks << '\n'
    << "coarse_cells " << h.coarse_cells << '\n'
    << "coarse_fingerprint " << hex_double(h.coarse_fingerprint) << '\n'
    << "active_cells " << h.active_cells << '\n'
    << "dofs " << h.dofs << '\n'
    << "eps_dofs " << h.eps_dofs << '\n'
    << "method " << h.method << '\n'
    << "time " << hex_double(h.time) << '\n'
    << "step " << h.step << '\n'
    << "dt " << hex_double(h.dt) << '\n'
    << "dt_old " << hex_double(h.dt_old) << '\n'
    << "bdf_order " << h.bdf_order << '\n'
    << "eps_external " << (h.eps_external ? 1 : 0) << '\n'
    << "generation " << h.generation << '\n'
    << "mesh " << h.mesh << '\n';
  for (const auto &f : h.files)
    o << "file " << f.name << ' ' << f.size << ' ' << hex_u64(f.hash) << '\n';
  for (const auto &r : h.pvd)
    o << "pvd " << hex_double(r.first) << ' ' << r.second << '\n';
  const std::string body = o.str();
  return body + "checksum " + hex_u64(fnv1a(body.data(), body.size())) + '\n';
}

/// Parses a header; returns what is wrong with it ("" when it is complete and intact).
std::string parse_header(const std::string &text, CheckpointHeader &h)
{
  const std::string title = checkpoint_title;
  if (text.size() <= title.size() && title.compare(0, text.size(), text) == 0)
    return "is truncated (" + std::to_string(text.size()) + " bytes)";
  if (text.rfind(title, 0) != 0)
    return "is not an eunoe-fluid checkpoint header";
  const std::size_t at = text.rfind("\nchecksum ");
  if (at == std::string::npos || text.back() != '\n')
    return "is truncated (it does not end with its checksum line)";
  const std::string body = text.substr(0, at + 1);
  const std::string sum = text.substr(at + 10, text.size() - at - 11);
  if (sum != hex_u64(fnv1a(body.data(), body.size())))
    return "is truncated or corrupt (its checksum does not match its content)";
  h = CheckpointHeader();
  std::istringstream in(body);
  std::string line;
  std::getline(in, line); // title
  std::set<std::string> seen;
  while (std::getline(in, line))
  {
    std::istringstream l(line);
    std::string key, value;
    l >> key >> value;
    seen.insert(key);
    const double d = std::strtod(value.c_str(), nullptr);
    const auto u = std::strtoull(value.c_str(), nullptr, 10);
    if (key == "format")
      h.format = u;
    else if (key == "dimension")
      h.dimension = u;
    else if (key == "velocity_order")
      h.velocity_order = u;
    else if (key == "ranks")
      h.ranks = u;
    else if (key == "coarse_cells")
      h.coarse_cells = u;
    else if (key == "coarse_fingerprint")
      h.coarse_fingerprint = d;
    else if (key == "active_cells")
      h.active_cells = u;
    else if (key == "dofs")
      h.dofs = u;
    else if (key == "eps_dofs")
      h.eps_dofs = u;
    else if (key == "method")
      h.method = value;
    else if (key == "time")
      h.time = d;
    else if (key == "step")
      h.step = u;
    else if (key == "dt")
      h.dt = d;
    else if (key == "dt_old")
      h.dt_old = d;
    else if (key == "bdf_order")
      h.bdf_order = u;
    else if (key == "eps_external")
      h.eps_external = u != 0;
    else if (key == "generation")
      h.generation = u;
    else if (key == "mesh")
      h.mesh = value;
    else if (key == "file")
    {
      FileRecord f;
      std::string hash;
      f.name = value;
      l >> f.size >> hash;
      f.hash = std::strtoull(hash.c_str(), nullptr, 16);
      h.files.push_back(f);
    }
    else if (key == "pvd")
    {
      std::string name;
      std::getline(l >> std::ws, name);
      h.pvd.emplace_back(d, name);
    }
    else
      return "has an unknown line '" + line + "'";
  }
  for (const char *key :
       {"format", "dimension", "velocity_order", "coarse_cells", "coarse_fingerprint",
        "active_cells", "dofs", "eps_dofs", "time", "step", "dt", "dt_old", "bdf_order",
        "eps_external", "generation", "mesh", "file"})
    if (!seen.count(key))
      return std::string("is incomplete (no '") + key + "' line)";
  if (h.format != checkpoint_format)
    return "has the unsupported format " + std::to_string(h.format) +
           " (this program reads " + std::to_string(checkpoint_format) + ")";
  return "";
}

/// A number that changes with the coarse mesh's cells and vertices (the same on all ranks:
/// p4est keeps the whole coarse mesh everywhere).
template <int dim>
double coarse_fingerprint(const Triangulation<dim> &tria)
{
  double f = 0;
  unsigned int i = 0;
  for (const auto &cell : tria.cell_iterators_on_level(0))
  {
    const Point<dim> c = cell->center();
    double s = 0;
    for (unsigned int d = 0; d < dim; ++d)
      s += (d + 1) * c[d];
    f += (++i) * s;
  }
  return f;
}

/// Throws on every rank the error that rank 0 met ("" for none).
void check_root_error(MPI_Comm comm, const std::string &error_on_root)
{
  const std::string error = Utilities::MPI::broadcast(comm, error_on_root, 0);
  if (!error.empty())
    throw std::runtime_error(error);
}
} // namespace

template <int dim>
void FluidDynamicsVANS<dim>::write_checkpoint()
{
  AssertThrow(timer_, ExcMessage("write_checkpoint() needs setup() first"));
  TimerOutput::Scope scope(*timer_, "checkpoint");
  // A run restarted from this checkpoint starts without a Jacobian or a preconditioner;
  // this run drops both too, so that its next solve builds them as the restarted run
  // does and the restart continues it to round-off (a Jacobian kept by the inexact
  // Newton, or a preconditioner kept from an older Jacobian or recomputed on the
  // symbolic data of one, would give other GMRES iterates within the tolerances).
  matrix_valid_ = false;
  schur_preconditioner_.reset();
  preconditioner_.reset();
  const auto &sc = prm_.simulation_control;
  const bool root = Utilities::MPI::this_mpi_process(comm_) == 0;
  const std::string prefix = sc.output_path + prm_.restart.filename;
  const std::string header_file = prefix + ".fluid.checkpoint";
  const std::string tmp = prefix + ".fluid.tmp.triangulation";
  std::string error;
  if (root)
  {
    try
    {
      const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
      if (!dir.empty())
        core::create_directories(dir.string());
      // Left over from an interrupted write: never part of a committed checkpoint.
      for (const auto &s : mesh_suffixes)
        std::filesystem::remove(tmp + s);
      // A checkpoint already there (an earlier run): continue its generations, so that
      // its files are replaced, not overwritten before the commit.
      if (checkpoint_generation_ == 0)
      {
        std::ifstream in(header_file, std::ios::binary);
        CheckpointHeader old;
        if (in &&
            parse_header(std::string(std::istreambuf_iterator<char>(in), {}), old).empty())
        {
          checkpoint_generation_ = old.generation;
          checkpoint_files_.clear();
          for (const auto &f : old.files)
            checkpoint_files_.push_back(f.name);
        }
      }
    }
    catch (const std::exception &e)
    {
      error = "cannot write the checkpoint '" + header_file + "': " + e.what();
    }
  }
  check_root_error(comm_, error);

  {
    // The order of the two transfers is the order in which load_checkpoint_state() reads.
    parallel::distributed::SolutionTransfer<dim, VectorType> solution_transfer(
        dof_handler_);
    parallel::distributed::SolutionTransfer<dim, VectorType> eps_transfer(eps_dof_);
    solution_transfer.prepare_for_serialization(std::vector<const VectorType *>{
        &present_solution_, &old_solutions_[0], &old_solutions_[1]});
    eps_transfer.prepare_for_serialization(
        std::vector<const VectorType *>{&eps_[0], &eps_[1], &eps_[2]});
    triangulation_.save(tmp);
  }
  MPI_Barrier(comm_);

  if (root)
  {
    try
    {
      CheckpointHeader h;
      h.dimension = dim;
      h.velocity_order = prm_.fem.velocity_order;
      h.ranks = Utilities::MPI::n_mpi_processes(comm_);
      h.coarse_cells = triangulation_.n_global_coarse_cells();
      h.coarse_fingerprint = coarse_fingerprint(triangulation_);
      h.active_cells = triangulation_.n_global_active_cells();
      h.dofs = dof_handler_.n_dofs();
      h.eps_dofs = eps_dof_.n_dofs();
      h.method = sc.method;
      h.time = time_;
      h.step = step_;
      h.dt = dt_;
      h.dt_old = dt_old_;
      h.bdf_order = bdf_order_;
      h.eps_external = eps_external_;
      h.generation = checkpoint_generation_ + 1;
      h.mesh = prm_.restart.filename + ".fluid." + std::to_string(h.generation) +
               ".triangulation";
      h.mesh = std::filesystem::path(h.mesh).filename().string();
      h.pvd = pvd_records_;
      const std::string dir = std::filesystem::path(header_file).parent_path().string();
      const std::string at = dir.empty() ? std::string() : dir + "/";
      for (const auto &s : mesh_suffixes)
      {
        if (!std::filesystem::exists(tmp + s))
          continue;
        sync_file(tmp + s);
        std::filesystem::rename(tmp + s, at + h.mesh + s);
        FileRecord f;
        f.name = h.mesh + s;
        if (!file_checksum(at + f.name, f.size, f.hash))
          throw std::runtime_error("cannot read back '" + at + f.name + "'");
        h.files.push_back(f);
      }
      core::write_file_atomically(header_file, to_text(h)); // the commit
      for (const auto &old : checkpoint_files_)
      {
        bool kept = false;
        for (const auto &f : h.files)
          kept = kept || f.name == old;
        if (!kept)
          std::filesystem::remove(at + old);
      }
      checkpoint_files_.clear();
      for (const auto &f : h.files)
        checkpoint_files_.push_back(f.name);
      checkpoint_generation_ = h.generation;
    }
    catch (const std::exception &e)
    {
      error = "cannot write the checkpoint '" + header_file + "': " + e.what();
    }
  }
  check_root_error(comm_, error);
}

template <int dim>
void FluidDynamicsVANS<dim>::read_checkpoint_header()
{
  const std::string header_file =
      prm_.simulation_control.output_path + prm_.restart.filename + ".fluid.checkpoint";
  const std::string key = "restart/filename";
  const std::string allowed =
      "the prefix, in the output path, of a complete eunoe-fluid checkpoint (written with "
      "restart/checkpoint = true)";
  std::string error, text;
  if (Utilities::MPI::this_mpi_process(comm_) == 0)
  {
    std::ifstream in(header_file, std::ios::binary);
    CheckpointHeader h;
    if (!in)
      error = "no checkpoint '" + header_file + "' to restart from";
    else
    {
      text.assign(std::istreambuf_iterator<char>(in), {});
      const std::string problem = parse_header(text, h);
      if (!problem.empty())
        error = "the checkpoint '" + header_file + "' " + problem;
    }
    const std::string dir = std::filesystem::path(header_file).parent_path().string();
    const std::string at = dir.empty() ? std::string() : dir + "/";
    if (error.empty())
      for (const auto &f : h.files)
      {
        std::uint64_t size = 0, hash = 0;
        const std::string path = at + f.name;
        const std::string of = " (a file of the checkpoint '" + header_file + "')";
        if (!file_checksum(path, size, hash))
          error = "the file '" + path + "' is missing or unreadable" + of;
        else if (size != f.size)
          error = "the file '" + path + "' is " +
                  (size < f.size ? "truncated" : "of the wrong size") + " (" +
                  std::to_string(size) + " bytes, written with " + std::to_string(f.size) +
                  ")" + of;
        else if (hash != f.hash)
          error = "the file '" + path + "' is corrupt (its checksum does not match)" + of;
        if (!error.empty())
          break;
      }
  }
  error = Utilities::MPI::broadcast(comm_, error, 0);
  if (!error.empty())
    core::throw_input_error(prm_.file, key, error, allowed);
  text = Utilities::MPI::broadcast(comm_, text, 0);
  CheckpointHeader h;
  parse_header(text, h);
  if (h.dimension != dim)
    core::throw_input_error(prm_.file, "dimension",
                            "the checkpoint '" + header_file + "' is of a " +
                                std::to_string(h.dimension) + "D case",
                            std::to_string(h.dimension));
  if (h.velocity_order != prm_.fem.velocity_order)
    core::throw_input_error(prm_.file, "FEM/velocity order",
                            "the checkpoint '" + header_file + "' was written with order " +
                                std::to_string(h.velocity_order),
                            std::to_string(h.velocity_order));
  checkpoint_header_ = text;
  // The refined mesh is the checkpoint's: load() starts from the coarse mesh.
  prm_.mesh.initial_refinement = 0;
}

template <int dim>
void FluidDynamicsVANS<dim>::load_checkpoint_mesh()
{
  const auto &sc = prm_.simulation_control;
  const std::string header_file =
      sc.output_path + prm_.restart.filename + ".fluid.checkpoint";
  CheckpointHeader h;
  parse_header(checkpoint_header_, h);
  const double f = coarse_fingerprint(triangulation_);
  if (triangulation_.n_global_coarse_cells() != h.coarse_cells ||
      std::abs(f - h.coarse_fingerprint) > 1e-10 * std::abs(h.coarse_fingerprint))
    core::throw_input_error(
        prm_.file, "mesh",
        "the checkpoint '" + header_file + "' was written on another coarse mesh (" +
            std::to_string(h.coarse_cells) + " coarse cells; this file's mesh has " +
            std::to_string(triangulation_.n_global_coarse_cells()) + ")",
        "the mesh of the run that wrote the checkpoint");
  const std::string dir = std::filesystem::path(header_file).parent_path().string();
  const std::string mesh = (dir.empty() ? std::string() : dir + "/") + h.mesh;
  try
  {
    triangulation_.load(mesh);
  }
  catch (const ExceptionBase &e)
  {
    std::ostringstream os;
    e.print_info(os);
    core::throw_input_error(prm_.file, "restart/filename",
                            "cannot read the checkpoint mesh '" + mesh + "': " + os.str());
  }
  if (triangulation_.n_global_active_cells() != h.active_cells)
    core::throw_input_error(prm_.file, "restart/filename",
                            "the checkpoint mesh '" + mesh + "' has " +
                                std::to_string(triangulation_.n_global_active_cells()) +
                                " cells, its header says " +
                                std::to_string(h.active_cells));
}

template <int dim>
void FluidDynamicsVANS<dim>::load_checkpoint_state()
{
  const auto &sc = prm_.simulation_control;
  const std::string header_file =
      sc.output_path + prm_.restart.filename + ".fluid.checkpoint";
  CheckpointHeader h;
  parse_header(checkpoint_header_, h);
  AssertThrow(dof_handler_.n_dofs() == h.dofs && eps_dof_.n_dofs() == h.eps_dofs,
              ExcMessage("the checkpoint '" + header_file + "' has " +
                         std::to_string(h.dofs) + " + " + std::to_string(h.eps_dofs) +
                         " dofs, the restarted case " +
                         std::to_string(dof_handler_.n_dofs()) + " + " +
                         std::to_string(eps_dof_.n_dofs())));
  {
    parallel::distributed::SolutionTransfer<dim, VectorType> solution_transfer(
        dof_handler_);
    parallel::distributed::SolutionTransfer<dim, VectorType> eps_transfer(eps_dof_);
    std::vector<VectorType> u(3, VectorType(owned_, comm_));
    std::vector<VectorType> e(3, VectorType(eps_owned_, comm_));
    std::vector<VectorType *> up = {&u[0], &u[1], &u[2]}, ep = {&e[0], &e[1], &e[2]};
    solution_transfer.deserialize(up);
    eps_transfer.deserialize(ep);
    present_solution_ = u[0];
    old_solutions_[0] = u[1];
    old_solutions_[1] = u[2];
    for (unsigned int i = 0; i < 3; ++i)
      eps_[i] = e[i];
  }
  time_ = h.time;
  step_ = h.step;
  dt_ = h.dt;
  dt_old_ = h.dt_old;
  bdf_order_ = h.bdf_order;
  eps_external_ = h.eps_external;
  eps_pending_ = false;
  pvd_records_ = h.pvd;
  checkpoint_generation_ = h.generation;
  checkpoint_files_.clear();
  for (const auto &f : h.files)
    checkpoint_files_.push_back(f.name);
  restarted_ = true;

  // The output written after the checkpoint by the interrupted run is dropped: the .pvd
  // is rewritten from the saved records and the axial pressure table cut at the
  // checkpoint's time, so that the restarted run appends to them as if uninterrupted.
  std::string error;
  if (Utilities::MPI::this_mpi_process(comm_) == 0)
  {
    try
    {
      const std::string pvd = sc.output_path + sc.output_name + ".pvd";
      if (!pvd_records_.empty() && std::filesystem::exists(pvd))
      {
        std::ostringstream os;
        DataOutBase::write_pvd_record(os, pvd_records_);
        core::write_file_atomically(pvd, os.str());
      }
      const std::string table = sc.output_path + sc.output_name + "_axial_pressure.dat";
      std::ifstream in(table);
      if (prm_.output.axial_pressure && in)
      {
        std::string kept, line;
        while (std::getline(in, line))
          if (line.empty() || line[0] == '#' ||
              std::strtod(line.c_str(), nullptr) <= time_ + 0.5 * dt_)
            kept += line + '\n';
        in.close();
        core::write_file_atomically(table, kept);
      }
    }
    catch (const std::exception &e)
    {
      error = std::string("restart: cannot rewrite the output: ") + e.what();
    }
  }
  check_root_error(comm_, error);
  pcout_ << "eunoe-fluid: restarted from '" << header_file << "' at t = " << time_
         << " (step " << step_ << ")" << std::endl;
}

// The members of this file only (the class is instantiated in fluid_dynamics_vans.cc).
#define EUNOE_FLUID_CHECKPOINT_INSTANTIATE(dim)                                            \
  template void FluidDynamicsVANS<dim>::write_checkpoint();                                \
  template void FluidDynamicsVANS<dim>::read_checkpoint_header();                          \
  template void FluidDynamicsVANS<dim>::load_checkpoint_mesh();                            \
  template void FluidDynamicsVANS<dim>::load_checkpoint_state();
EUNOE_FLUID_CHECKPOINT_INSTANTIATE(2)
EUNOE_FLUID_CHECKPOINT_INSTANTIATE(3)
#undef EUNOE_FLUID_CHECKPOINT_INSTANTIATE
} // namespace eunoe::fluid
