// The shared replay buffer: a preallocated ring of joint transitions. One column per
// transition: [obs of every agent (O); actions (2N); rewards (N); next obs (O)], so a
// sampled minibatch is one matrix whose row blocks feed the actors and critics.
#pragma once

#include <Eigen/Core>

#include <cstdint>

#include "swarm/world/rng.hpp"

namespace swarm::trainer {

class ReplayBuffer {
 public:
  // obs_total = sum of the agents' observation sizes; act_dim per agent.
  ReplayBuffer(int capacity, int num_agents, int obs_total, int act_dim);

  // obs, next_obs: obs_total floats; act: num_agents*act_dim; rew: num_agents.
  void add(const float* obs, const float* act, const float* rew, const float* next_obs);
  // Fills `batch` (rows() x batch.cols()) with uniformly drawn transitions (with replacement).
  void sample(world::Rng& rng, Eigen::MatrixXf& batch) const;
  // Copies the given transitions (for tests and reproducible batches).
  void gather(const std::int64_t* index, int n, Eigen::MatrixXf& batch) const;

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int rows() const { return static_cast<int>(data_.rows()); }
  // Row offsets of the blocks inside a column.
  int obs_row() const { return 0; }
  int act_row() const { return obs_total_; }
  int rew_row() const { return obs_total_ + num_agents_ * act_dim_; }
  int next_obs_row() const { return rew_row() + num_agents_; }
  // The stored columns and ring position, for checkpoints: restore() refuses a buffer of
  // another shape.
  int next() const { return next_; }
  const Eigen::MatrixXf& data() const { return data_; }
  void restore(int size, int next, const float* columns);  // size columns of rows() floats

 private:
  Eigen::MatrixXf data_;  // rows() x capacity, filled lazily (pages touched as written)
  int capacity_, num_agents_, obs_total_, act_dim_;
  int size_ = 0;
  int next_ = 0;  // column written by the next add()
};

}  // namespace swarm::trainer
