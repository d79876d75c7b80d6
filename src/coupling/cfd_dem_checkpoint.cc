// The coupled checkpoint: fluid and particles as one generation (subsection restart,
// Lethe's keys; doc/coupling.md, "Checkpoint and restart").
//
// With P = <output path><restart/filename>, generation g is
//   P.cfd-dem.<g>.fluid.checkpoint (+ its mesh files)   FluidDynamicsVANS::write_checkpoint
//   P.cfd-dem.<g>.checkpoint                            DEMSolver::checkpoint
// and it is committed by one atomic rename of the coupled header P.cfd-dem.checkpoint
// (core::write_file_atomically), which names g and records the size and FNV-1a checksum
// of the two part files (the fluid's header in turn checks its mesh files). Only after
// the commit are the files of other generations removed. A crash between the two part
// writes, or before the header's rename, leaves the previous header naming the previous
// generation, whose files are untouched: the last checkpoint stays whole and usable.
#include <eunoe/core/atomic_file.h>
#include <eunoe/core/file_checksum.h>
#include <eunoe/core/input_error.h>
#include <eunoe/coupling/cfd_dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace eunoe::coupling
{
namespace
{
const char *const title = "# eunoe-fluid-particles checkpoint (CFDDEMSolver); do not edit";
constexpr unsigned int format = 1;

struct PartRecord
{
  std::string name; // base name, in the directory of the header
  std::uint64_t size = 0, hash = 0;
};

struct CoupledHeader
{
  unsigned int generation = 0, ranks = 0, step = 0;
  double time = 0;
  PartRecord fluid, dem;
};

std::string header_file(const std::string &output_path, const std::string &filename)
{
  return output_path + filename + ".cfd-dem.checkpoint";
}

std::string part_name(const std::string &filename, const unsigned int g)
{
  return filename + ".cfd-dem." + std::to_string(g);
}

std::string to_text(const CoupledHeader &h)
{
  std::ostringstream o;
  o << title << '\n'
    << "format " << format << '\n'
    << "generation " << h.generation << '\n'
    << "ranks " << h.ranks << '\n'
    << "step " << h.step << '\n'
    << "time " << core::hex_double(h.time) << '\n';
  for (const auto *r : {&h.fluid, &h.dem})
    o << (r == &h.fluid ? "fluid " : "dem ") << r->name << ' ' << r->size << ' '
      << core::hex_u64(r->hash) << '\n';
  const std::string body = o.str();
  return body + "checksum " + core::hex_u64(core::fnv1a(body.data(), body.size())) + '\n';
}

/// What is wrong with @p text as a coupled header ("" when complete and intact).
std::string parse(const std::string &text, CoupledHeader &h)
{
  if (text.rfind(title, 0) != 0)
    return text.size() < std::string(title).size()
               ? "is truncated (" + std::to_string(text.size()) + " bytes)"
               : "is not an eunoe-fluid-particles "
                 "checkpoint header";
  const std::size_t at = text.rfind("\nchecksum ");
  if (at == std::string::npos || text.back() != '\n')
    return "is truncated (it does not end with its checksum line)";
  const std::string body = text.substr(0, at + 1);
  if (text.substr(at + 10, text.size() - at - 11) !=
      core::hex_u64(core::fnv1a(body.data(), body.size())))
    return "is truncated or corrupt (its checksum does not match its content)";
  std::istringstream in(body);
  std::string line;
  std::getline(in, line);
  unsigned int seen = 0, fmt = 0;
  while (std::getline(in, line))
  {
    std::istringstream l(line);
    std::string key, value;
    l >> key >> value;
    if (key == "format")
      fmt = std::strtoul(value.c_str(), nullptr, 10), seen |= 1;
    else if (key == "generation")
      h.generation = std::strtoul(value.c_str(), nullptr, 10), seen |= 2;
    else if (key == "ranks")
      h.ranks = std::strtoul(value.c_str(), nullptr, 10);
    else if (key == "step")
      h.step = std::strtoul(value.c_str(), nullptr, 10);
    else if (key == "time")
      h.time = std::strtod(value.c_str(), nullptr), seen |= 4;
    else if (key == "fluid" || key == "dem")
    {
      PartRecord &r = key == "fluid" ? h.fluid : h.dem;
      std::string hash;
      r.name = value;
      l >> r.size >> hash;
      r.hash = std::strtoull(hash.c_str(), nullptr, 16);
      seen |= key == "fluid" ? 8 : 16;
    }
    else
      return "has an unknown line '" + line + "'";
  }
  if (seen != 31)
    return "is incomplete (format, generation, time, fluid and dem lines are needed)";
  if (fmt != format)
    return "has the unsupported format " + std::to_string(fmt);
  return "";
}

/// Reads and parses the header at @p path; "" or what is wrong with it.
std::string read_header(const std::string &path, CoupledHeader &h)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "does not exist";
  return parse(std::string(std::istreambuf_iterator<char>(in), {}), h);
}

PartRecord record(const std::string &dir, const std::string &name)
{
  PartRecord r;
  r.name = name;
  if (!core::file_checksum(dir + name, r.size, r.hash))
    throw std::runtime_error("cannot read back '" + dir + name + "'");
  return r;
}

/// Throws on every rank the error that rank 0 found ("" = none).
void check_root_error(MPI_Comm comm, const std::string &error_on_root)
{
  const std::string error = dealii::Utilities::MPI::broadcast(comm, error_on_root, 0);
  if (!error.empty())
    throw std::runtime_error(error);
}
} // namespace

void CFDDEMSolver::read_coupled_checkpoint()
{
  // Checked before the fluid or the DEM reads anything: a missing, truncated or corrupt
  // coupled checkpoint (header or either part) is an input error, and nothing is written.
  const auto &r = fluid_prm.restart;
  const std::string path =
      header_file(fluid_prm.simulation_control.output_path, r.filename);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const std::string at = dir.empty() ? std::string() : dir + "/";
  std::string error;
  CoupledHeader h;
  if (rank == 0)
  {
    error = read_header(path, h);
    if (!error.empty())
      error = "the coupled checkpoint '" + path + "' " + error;
    for (const PartRecord *part : {&h.fluid, &h.dem})
    {
      PartRecord now;
      if (!error.empty())
        break;
      if (!core::file_checksum(at + part->name, now.size, now.hash))
        error = "the part '" + at + part->name + "' of the coupled checkpoint '" + path +
                "' is missing";
      else if (now.size != part->size || now.hash != part->hash)
        error = "the part '" + at + part->name + "' of the coupled checkpoint '" + path +
                "' is truncated or corrupt (" + std::to_string(now.size) + " bytes, " +
                std::to_string(part->size) + " recorded, or another checksum)";
    }
  }
  error = dealii::Utilities::MPI::broadcast(comm, error, 0);
  if (!error.empty())
    core::throw_input_error(file, "restart/filename", error,
                            "the prefix, in the output path, of a complete "
                            "eunoe-fluid-particles checkpoint (written with restart/"
                            "checkpoint = true)");
  h.generation = dealii::Utilities::MPI::broadcast(comm, h.generation, 0);
  generation = h.generation;
  // The fluid and the DEM restart from the parts of generation g (they check their own
  // content: mesh, dimension, FE degree, particles).
  const std::string part = part_name(r.filename, generation);
  fluid_prm.restart.filename = part;
  dem_prm.restart.restart = true;
  // The DEM's prefix is not taken under an output path (dem/io/checkpoint.h): its part
  // of the coupled checkpoint is named with the fluid's output path in front.
  dem_prm.restart.filename = fluid_prm.simulation_control.output_path + part;
}

void CFDDEMSolver::write_checkpoint()
{
  const std::string &output_path = fluid_prm.simulation_control.output_path;
  const std::string path = header_file(output_path, checkpoint_filename);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const std::string at = dir.empty() ? std::string() : dir + "/";
  // A coupled checkpoint already there (an earlier run, or the one restarted from):
  // continue its generations, so that its files are never overwritten before the commit.
  if (generation == 0 && rank == 0)
  {
    CoupledHeader old;
    if (read_header(path, old).empty())
      generation = old.generation;
  }
  const unsigned int g = dealii::Utilities::MPI::broadcast(comm, generation, 0) + 1;
  const std::string part = part_name(checkpoint_filename, g);
  fluid->set_checkpoint_filename(part);
  fluid->write_checkpoint();
  dem::DEMParameters p = dem->parameters();
  p.restart.filename = output_path + part; // in the output path, beside the fluid's part
  dem->set_parameters(p);
  dem->checkpoint();
  std::string error;
  if (rank == 0)
  {
    try
    {
      CoupledHeader h;
      h.generation = g;
      h.ranks = n_ranks;
      h.step = fluid->step_number();
      h.time = time();
      const std::string base = std::filesystem::path(part).filename().string();
      h.fluid = record(at, base + ".fluid.checkpoint");
      h.dem = record(at, base + ".checkpoint");
      core::write_file_atomically(path, to_text(h)); // the commit
      // Then the files of every other generation (the previous one, and those of an
      // interrupted write) go.
      const std::string stem =
          std::filesystem::path(checkpoint_filename).filename().string() + ".cfd-dem.";
      for (const auto &e : std::filesystem::directory_iterator(dir.empty() ? "." : dir))
      {
        const std::string name = e.path().filename().string();
        if (name.rfind(stem, 0) != 0)
          continue;
        const std::string rest = name.substr(stem.size());
        const std::size_t dot = rest.find('.');
        if (dot == 0 || dot == std::string::npos ||
            rest.find_first_not_of("0123456789") != dot)
          continue;
        if (std::strtoul(rest.c_str(), nullptr, 10) != g)
          std::filesystem::remove(e.path());
      }
    }
    catch (const std::exception &e)
    {
      error = "cannot write the coupled checkpoint '" + path + "': " + e.what();
    }
  }
  check_root_error(comm, error);
  generation = g;
}
} // namespace eunoe::coupling
