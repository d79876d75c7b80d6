#include <eunoe/coupling/exchange/replicated_vector.h>

#include <deal.II/base/mpi.h>

namespace eunoe::coupling
{
void ReplicatedVector::reinit(const dealii::IndexSet &owned, MPI_Comm comm)
{
  comm_ = comm;
  owned_.assign(owned.begin(), owned.end());
  const auto all = dealii::Utilities::MPI::all_gather(comm, owned_);
  counts_.clear();
  displs_.assign(1, 0);
  order_.clear();
  for (const auto &r : all)
  {
    counts_.push_back(r.size());
    displs_.push_back(displs_.back() + r.size());
    order_.insert(order_.end(), r.begin(), r.end());
  }
  displs_.pop_back();
  send_.resize(owned_.size());
  recv_.resize(order_.size());
  values_.assign(owned.size(), 0.0);
}

void ReplicatedVector::update(const dealii::TrilinosWrappers::MPI::Vector &v)
{
  for (std::size_t k = 0; k < owned_.size(); ++k)
    send_[k] = v[owned_[k]];
  MPI_Allgatherv(send_.data(), static_cast<int>(send_.size()), MPI_DOUBLE, recv_.data(),
                 counts_.data(), displs_.data(), MPI_DOUBLE, comm_);
  for (std::size_t k = 0; k < order_.size(); ++k)
    values_[order_[k]] = recv_[k];
}
} // namespace eunoe::coupling
