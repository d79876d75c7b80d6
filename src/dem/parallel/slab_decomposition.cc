#include <eunoe/dem/parallel/slab_decomposition.h>
#include <eunoe/dem/particles/particle_packing.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eunoe::dem
{
SlabDecomposition::SlabDecomposition(MPI_Comm c, unsigned int axis, double lo, double hi,
                                     double min_thickness)
    : comm(c), ax(axis), min_thick(min_thickness)
{
  int s, r;
  MPI_Comm_size(comm, &s);
  MPI_Comm_rank(comm, &r);
  size = s;
  me = r;
  cut.resize(size + 1);
  for (unsigned int k = 0; k <= size; ++k)
    cut[k] = lo + (hi - lo) * k / size;
  cut[0] = -1e300;
  cut[size] = 1e300;
}

unsigned int SlabDecomposition::owner(const Vec3 &x) const
{
  if (size == 1)
    return 0;
  const double c = x[ax];
  // cut[0] = -inf, cut[size] = +inf: upper_bound over the inner cuts.
  const auto it = std::upper_bound(cut.begin() + 1, cut.end() - 1, c);
  return static_cast<unsigned int>(it - (cut.begin() + 1));
}

double SlabDecomposition::imbalance(unsigned int n_owned) const
{
  if (size == 1)
    return 0;
  unsigned long local = n_owned, mx = 0, sum = 0;
  MPI_Allreduce(&local, &mx, 1, MPI_UNSIGNED_LONG, MPI_MAX, comm);
  MPI_Allreduce(&local, &sum, 1, MPI_UNSIGNED_LONG, MPI_SUM, comm);
  if (sum == 0)
    return 0;
  return static_cast<double>(mx) * size / sum - 1.0;
}

void SlabDecomposition::rebalance(const ParticleStorage &p,
                                  const std::vector<double> *weight)
{
  if (size == 1)
    return;
  double lo = 1e300, hi = -1e300;
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    lo = std::min(lo, p.x[k][ax]);
    hi = std::max(hi, p.x[k][ax]);
  }
  MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, comm);
  if (!(hi > lo))
    return;
  const unsigned int nb = 4096;
  std::vector<double> hist(nb, 0.0);
  const double w = (hi - lo) / nb;
  for (unsigned int k = 0; k < p.n_owned; ++k)
    hist[std::min<unsigned int>(nb - 1,
                                static_cast<unsigned int>((p.x[k][ax] - lo) / w))] +=
        weight ? (*weight)[k] : 1.0;
  MPI_Allreduce(MPI_IN_PLACE, hist.data(), nb, MPI_DOUBLE, MPI_SUM, comm);
  double total = 0;
  for (auto h : hist)
    total += h;
  std::vector<double> c(size + 1);
  c[0] = -1e300;
  c[size] = 1e300;
  double acc = 0;
  unsigned int b = 0;
  for (unsigned int r = 1; r < size; ++r)
  {
    const double target = total * r / size;
    while (b < nb && acc + hist[b] < target)
      acc += hist[b++];
    c[r] = lo + w * (b + (b < nb && hist[b] > 0 ? (target - acc) / hist[b] : 0.0));
  }
  // Keep every inner slab at least min_thick thick (ghosts from neighbours only).
  for (unsigned int r = 2; r < size; ++r)
    c[r] = std::max(c[r], c[r - 1] + min_thick);
  cut = c;
}

namespace
{
std::vector<double> exchange_buffers(MPI_Comm comm,
                                     const std::vector<std::vector<double>> &out)
{
  const int size = out.size();
  std::vector<int> sc(size), rc(size), sd(size + 1, 0), rd(size + 1, 0);
  for (int r = 0; r < size; ++r)
    sc[r] = out[r].size();
  MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, comm);
  std::vector<double> sbuf;
  for (int r = 0; r < size; ++r)
  {
    sd[r + 1] = sd[r] + sc[r];
    rd[r + 1] = rd[r] + rc[r];
    sbuf.insert(sbuf.end(), out[r].begin(), out[r].end());
  }
  std::vector<double> rbuf(rd[size]);
  MPI_Alltoallv(sbuf.data(), sc.data(), sd.data(), MPI_DOUBLE, rbuf.data(), rc.data(),
                rd.data(), MPI_DOUBLE, comm);
  return rbuf;
}
} // namespace

void SlabDecomposition::migrate(ParticleStorage &p, RecordTable &records)
{
  p.truncate_to_owned();
  if (size == 1)
    return;
  std::vector<std::vector<double>> out(size);
  std::vector<unsigned int> keep;
  keep.reserve(p.n_owned);
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    const unsigned int o = owner(p.x[k]);
    if (o == me)
      keep.push_back(k);
    else
      pack_particle(p, records, k, out[o], p.with_fluid_force_parts);
  }
  const std::vector<double> in = exchange_buffers(comm, out);
  p.permute(keep);
  RecordTable rt = records.select(keep);
  p.n_owned = keep.size();
  for (std::size_t q = 0; q < in.size();)
    q += unpack_particle(&in[q], p, rt, p.with_fluid_force_parts);
  p.n_owned = p.size();
  records = std::move(rt);
}

void SlabDecomposition::build_ghosts(ParticleStorage &p, double reach)
{
  p.truncate_to_owned();
  send_lo.clear();
  send_hi.clear();
  recv_lo = recv_hi = 0;
  if (size == 1)
    return;
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    const double c = p.x[k][ax];
    if (me > 0 && c < cut[me] + reach)
      send_lo.push_back(k);
    if (me + 1 < size && c >= cut[me + 1] - reach)
      send_hi.push_back(k);
  }
  // Static data of the ghosts: id, type, radius, mass (x, v, omega follow in update).
  auto fill = [&](const std::vector<std::uint32_t> &idx, std::vector<double> &b)
  {
    b.clear();
    for (const auto k : idx)
    {
      b.push_back(static_cast<double>(p.id[k]));
      b.push_back(p.type[k]);
      b.push_back(p.radius[k]);
      b.push_back(p.mass[k]);
    }
  };
  fill(send_lo, buf_send_lo);
  fill(send_hi, buf_send_hi);
  unsigned int n_lo = send_lo.size(), n_hi = send_hi.size();
  MPI_Request req[4];
  int nreq = 0;
  const int lo = me > 0 ? static_cast<int>(me) - 1 : MPI_PROC_NULL;
  const int hi = me + 1 < size ? static_cast<int>(me) + 1 : MPI_PROC_NULL;
  MPI_Sendrecv(&n_lo, 1, MPI_UNSIGNED, lo, 11, &recv_hi, 1, MPI_UNSIGNED, hi, 11, comm,
               MPI_STATUS_IGNORE);
  MPI_Sendrecv(&n_hi, 1, MPI_UNSIGNED, hi, 12, &recv_lo, 1, MPI_UNSIGNED, lo, 12, comm,
               MPI_STATUS_IGNORE);
  if (lo == MPI_PROC_NULL)
    recv_lo = 0;
  if (hi == MPI_PROC_NULL)
    recv_hi = 0;
  buf_recv_lo.resize(4 * recv_lo);
  buf_recv_hi.resize(4 * recv_hi);
  MPI_Irecv(buf_recv_lo.data(), 4 * recv_lo, MPI_DOUBLE, lo, 13, comm, &req[nreq++]);
  MPI_Irecv(buf_recv_hi.data(), 4 * recv_hi, MPI_DOUBLE, hi, 14, comm, &req[nreq++]);
  MPI_Isend(buf_send_lo.data(), 4 * n_lo, MPI_DOUBLE, lo, 14, comm, &req[nreq++]);
  MPI_Isend(buf_send_hi.data(), 4 * n_hi, MPI_DOUBLE, hi, 13, comm, &req[nreq++]);
  MPI_Waitall(nreq, req, MPI_STATUSES_IGNORE);
  const std::size_t n0 = p.n_owned;
  p.resize(n0 + recv_lo + recv_hi);
  auto unpack = [&](const std::vector<double> &b, unsigned int count, std::size_t at)
  {
    for (unsigned int g = 0; g < count; ++g)
    {
      const std::size_t k = at + g;
      p.id[k] = static_cast<std::int64_t>(b[4 * g]);
      p.type[k] = static_cast<std::int32_t>(b[4 * g + 1]);
      p.radius[k] = b[4 * g + 2];
      p.mass[k] = b[4 * g + 3];
      p.inv_mass[k] = 1.0 / p.mass[k];
      p.inv_inertia[k] = 1.0 / (0.4 * p.mass[k] * p.radius[k] * p.radius[k]);
    }
  };
  unpack(buf_recv_lo, recv_lo, n0);
  unpack(buf_recv_hi, recv_hi, n0 + recv_lo);
  update_ghosts(p);
}

void SlabDecomposition::update_ghosts(ParticleStorage &p)
{
  if (size == 1)
    return;
  auto fill = [&](const std::vector<std::uint32_t> &idx, std::vector<double> &b)
  {
    b.resize(9 * idx.size());
    double *q = b.data();
    for (const auto k : idx)
    {
      *q++ = p.x[k].x, *q++ = p.x[k].y, *q++ = p.x[k].z;
      *q++ = p.v[k].x, *q++ = p.v[k].y, *q++ = p.v[k].z;
      *q++ = p.omega[k].x, *q++ = p.omega[k].y, *q++ = p.omega[k].z;
    }
  };
  fill(send_lo, buf_send_lo);
  fill(send_hi, buf_send_hi);
  buf_recv_lo.resize(9 * recv_lo);
  buf_recv_hi.resize(9 * recv_hi);
  const int lo = me > 0 ? static_cast<int>(me) - 1 : MPI_PROC_NULL;
  const int hi = me + 1 < size ? static_cast<int>(me) + 1 : MPI_PROC_NULL;
  MPI_Request req[4];
  MPI_Irecv(buf_recv_lo.data(), 9 * recv_lo, MPI_DOUBLE, lo, 21, comm, &req[0]);
  MPI_Irecv(buf_recv_hi.data(), 9 * recv_hi, MPI_DOUBLE, hi, 22, comm, &req[1]);
  MPI_Isend(buf_send_lo.data(), buf_send_lo.size(), MPI_DOUBLE, lo, 22, comm, &req[2]);
  MPI_Isend(buf_send_hi.data(), buf_send_hi.size(), MPI_DOUBLE, hi, 21, comm, &req[3]);
  MPI_Waitall(4, req, MPI_STATUSES_IGNORE);
  auto unpack = [&](const std::vector<double> &b, unsigned int count, std::size_t at)
  {
    const double *q = b.data();
    for (unsigned int g = 0; g < count; ++g, q += 9)
    {
      const std::size_t k = at + g;
      p.x[k] = {q[0], q[1], q[2]};
      p.v[k] = {q[3], q[4], q[5]};
      p.omega[k] = {q[6], q[7], q[8]};
    }
  };
  unpack(buf_recv_lo, recv_lo, p.n_owned);
  unpack(buf_recv_hi, recv_hi, p.n_owned + recv_lo);
}
} // namespace eunoe::dem
