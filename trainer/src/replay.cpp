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
  // Columns are drawn in order j = 0, 1, ... but each is prefetched kAhead draws early: a
  // full buffer is ~0.5 GB, so without prefetching every column is a DRAM miss.
  constexpr int kAhead = 8;
  const auto n = static_cast<std::uint64_t>(size_);
  const Eigen::Index cols = batch.cols();
  const std::size_t col_bytes = static_cast<std::size_t>(data_.rows()) * sizeof(float);
  auto prefetch = [&](std::uint64_t c) {
    const char* p = reinterpret_cast<const char*>(data_.col(static_cast<Eigen::Index>(c)).data());
    for (std::size_t off = 0; off < col_bytes; off += 64) __builtin_prefetch(p + off);
  };
  std::uint64_t ring[kAhead];
  for (Eigen::Index j = 0; j < std::min<Eigen::Index>(kAhead, cols); ++j) {
    ring[j] = rng.below(n);
    prefetch(ring[j]);
  }
  for (Eigen::Index j = 0; j < cols; ++j) {
    const std::uint64_t c = ring[j % kAhead];
    if (j + kAhead < cols) {
      ring[j % kAhead] = rng.below(n);
      prefetch(ring[j % kAhead]);
    }
    batch.col(j) = data_.col(static_cast<Eigen::Index>(c));
  }
}

void ReplayBuffer::restore(int size, int next, const float* columns) {
  if (size < 0 || size > capacity_ || next < 0 || next >= capacity_ || (size < capacity_ && next != size % capacity_)) {
    throw std::invalid_argument("ReplayBuffer: restored size or position out of range");
  }
  std::copy(columns, columns + static_cast<std::size_t>(size) * static_cast<std::size_t>(rows()), data_.data());
  size_ = size;
  next_ = next;
}

void ReplayBuffer::gather(const std::int64_t* index, int n, Eigen::MatrixXf& batch) const {
  for (int j = 0; j < n; ++j) {
    if (index[j] < 0 || index[j] >= size_) throw std::out_of_range("ReplayBuffer: index out of range");
    batch.col(j) = data_.col(index[j]);
  }
}

}  // namespace swarm::trainer
