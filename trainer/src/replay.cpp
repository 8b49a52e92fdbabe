#include "swarm/trainer/replay.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::trainer {

ReplayBuffer::ReplayBuffer(int capacity, int num_agents, int obs_total, int act_dim)
    : capacity_(capacity), num_agents_(num_agents), obs_total_(obs_total), act_dim_(act_dim) {
  if (capacity <= 0) throw std::invalid_argument("ReplayBuffer: capacity must be > 0");
  data_.resize(2 * obs_total + num_agents * (act_dim + 1), capacity);
}

void ReplayBuffer::add(const float* obs, const float* act, const float* rew, const float* next_obs) {
  float* col = data_.col(next_).data();
  col = std::copy(obs, obs + obs_total_, col);
  col = std::copy(act, act + num_agents_ * act_dim_, col);
  col = std::copy(rew, rew + num_agents_, col);
  std::copy(next_obs, next_obs + obs_total_, col);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

void ReplayBuffer::sample(world::Rng& rng, Eigen::MatrixXf& batch) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer: sample from an empty buffer");
  for (Eigen::Index j = 0; j < batch.cols(); ++j)
    batch.col(j) = data_.col(static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(size_))));
}

void ReplayBuffer::gather(const std::int64_t* index, int n, Eigen::MatrixXf& batch) const {
  for (int j = 0; j < n; ++j) {
    if (index[j] < 0 || index[j] >= size_) throw std::out_of_range("ReplayBuffer: index out of range");
    batch.col(j) = data_.col(index[j]);
  }
}

}  // namespace swarm::trainer
