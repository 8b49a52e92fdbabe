#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "swarm/trainer/shared.hpp"
#include "swarm/world/config.hpp"

namespace swarm::trainer {

int SharedConfig::total_episodes() const {
  int n = 0;
  for (const SharedStage& s : stages) n += s.episodes;
  return n;
}

bool is_staged_config(const std::string& path) {
  const YAML::Node root = world::load_yaml_file(path);
  return root.IsMap() && root["stages"];
}

SharedConfig load_shared_config(const std::string& path) {
  SharedConfig c;
  TrainConfig& t = c.train;
  t.config_path = path;
  t.config_text = world::read_config_text(path);
  const YAML::Node root = world::load_yaml_file(path);
  world::MapReader top(root, path);
  const YAML::Node stages = top.raw("stages");
  if (!stages.IsSequence() || stages.size() == 0) {
    top.fail("stages", "a list of {mission: FILE, episodes: E}, at least one");
  }
  if (stages.size() > 16) top.fail("stages", "at most 16 stages");
  world::Observation obs;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const std::string where = "stages[" + std::to_string(k) + "]";
    if (!stages[k].IsMap()) top.fail(where, "a map {mission: FILE, episodes: E}");
    world::MapReader st(stages[k], path, where);
    SharedStage s;
    std::vector<std::string> rels;
    if (st.has("mission") == st.has("missions")) st.fail("mission", "give mission: FILE or missions: [FILE, ...]");
    if (st.has("mission")) {
      rels.push_back(st.get_string("mission", ""));
    } else {
      const YAML::Node list = st.raw("missions");
      if (!list.IsSequence() || list.size() == 0 || list.size() > 8) {
        st.fail("missions", "a list of 1 to 8 mission files");
      }
      for (const YAML::Node& x : list) {
        if (!x.IsScalar()) st.fail("missions", "a list of mission file paths");
        rels.push_back(x.as<std::string>());
      }
    }
    if (!st.has("episodes")) st.fail("episodes", "missing");
    s.episodes = st.get_int("episodes", 0, 1, 100000000);
    const std::string key = st.has("missions") ? "missions" : "mission";
    st.finish();
    for (const std::string& rel : rels) {
      if (rel.empty()) st.fail(key, "missing (path of a mission file, relative to this file)");
      std::filesystem::path mp(rel);
      if (mp.is_relative()) mp = std::filesystem::path(path).parent_path() / mp;
      SharedMission sm;
      sm.path = mp.lexically_normal().string();
      if (!std::filesystem::is_regular_file(sm.path)) {
        st.fail(key, "no mission file at " + sm.path + " (the path is relative to this file)");
      }
      const world::MissionFile m = world::load_mission_file(sm.path);
      if (m.params.mission != world::Mission::kNavigate || m.kind != "navigate") {
        st.fail(key, sm.path + " is a " + m.kind + " mission; a shared actor trains on navigate missions");
      }
      if (m.params.observation.kind != world::ObservationKind::kLocal) {
        st.fail(key, sm.path + " has MPE's full observation, whose size grows with N; a shared actor "
                     "needs `observation: {kind: local, ...}` in every stage's mission");
      }
      if (k == 0 && s.mix.empty()) {
        obs = m.params.observation;
        t.mission_path = sm.path;
      } else if (m.params.observation != obs) {
        st.fail(key, sm.path + " observes " + world::to_string(m.params.observation) + ", the first mission " +
                         world::to_string(obs) + ": every stage must observe alike");
      }
      sm.text = world::read_config_text(sm.path);
      sm.params = m.params;
      s.mix.push_back(std::move(sm));
    }
    s.mission_path = s.mix[0].path;
    s.mission_text = s.mix[0].text;
    s.params = s.mix[0].params;
    c.stages.push_back(std::move(s));
  }
  world::MissionFile first = world::load_mission_file(c.stages[0].mission_path);
  t.params = first.params;
  t.mission_text = c.stages[0].mission_text;
  world::MapReader tr = top.child("train");
  c.critic_embed = tr.get_int("critic_embed", c.critic_embed, 1, 4096);
  read_train_keys(tr, t, first);
  if (t.shield.enabled) tr.fail("shield", "training with the shield is not supported for a shared actor (fly it with the shield instead)");
  tr.finish();
  top.finish();
  // The training config's reward and episode_length apply to every stage's world.
  auto apply = [&](world::MissionParams& p) {
    p.reward = t.params.reward;
    p.reward_margin = t.params.reward_margin;
    p.reward_margin_ramp = t.params.reward_margin_ramp;
    p.episode_length = t.params.episode_length;
    world::validate(p);
  };
  for (SharedStage& s : c.stages) {
    apply(s.params);
    for (SharedMission& m : s.mix) apply(m.params);
  }
  t.episodes = c.total_episodes();
  return c;
}

// ----------------------------------------------------------------------------------------

SharedLearner::SharedLearner(const TrainConfig& config, int obs_dim, int embed, std::uint64_t seed)
    : config_(config), d_(obs_dim), e_(embed), centralised_(trainer::centralised(config.algorithm)) {
  const int a = world::kActDim;
  if (!centralised_) e_ = 0;
  world::Rng init(seed);
  actor_ = Mlp(d_, config.actor_hidden, a, Activation::kTanh);
  actor_.init(init);
  if (centralised_) {
    embed_ = Mlp(d_ + a, {}, e_, Activation::kRelu);
    embed_.init(init);
  }
  head_ = Mlp(d_ + a + e_, config.critic_hidden, 1, Activation::kLinear);
  head_.init(init);
  actor_target_ = actor_.params();
  embed_target_ = embed_.params();
  head_target_ = head_.params();
  actor_grad_ = Vector::Zero(actor_.num_params());
  embed_grad_ = Vector::Zero(embed_.params().size());
  head_grad_ = Vector::Zero(head_.num_params());
  actor_opt_ = Adam(actor_.num_params(), config.lr_actor);
  embed_opt_ = Adam(embed_.params().size(), config.lr_critic);
  head_opt_ = Adam(head_.num_params(), config.lr_critic);
  rng_.reseed(seed * 1000003ULL + 17ULL);
}

void SharedLearner::set_agents(int n) {
  if (n < 1) throw std::invalid_argument("SharedLearner: at least one agent");
  n_ = n;
  bt_ = (config_.batch_size + n - 1) / n;
  cols_ = bt_ * n;
  const int a = world::kActDim;
  batch_.resize(batch_rows(), bt_);
  x_.resize(d_, cols_);
  xn_.resize(d_, cols_);
  r_.resize(1, cols_);
  q_in_.resize(d_ + a + e_, cols_);
  tq_in_.resize(d_ + a + e_, cols_);
  qa_in_.resize(d_ + a + e_, cols_);
  y_.resize(1, cols_);
  dq_.resize(1, cols_);
  dq_actor_ = Matrix::Constant(1, cols_, -1.0f / static_cast<float>(cols_));
  dpool_.resize(std::max(e_, 1), cols_);
  dphi_.resize(std::max(e_, 1), cols_);
  scratch_.resize(std::max(e_, 1), cols_);
  da_.resize(a, cols_);
  dz_.resize(a, cols_);
  pool_sum_.resize(std::max(e_, 1));
  actor_w_.resize(actor_, cols_);
  tactor_w_.resize(actor_, cols_);
  if (centralised_) {
    embed_w_.resize(embed_, cols_);
    tembed_w_.resize(embed_, cols_);
  }
  head_w_.resize(head_, cols_);
  thead_w_.resize(head_, cols_);
  act_w_.resize(actor_, n);
}

void SharedLearner::act(const float* obs, float* u) {
  const Eigen::Map<const Matrix> x(obs, d_, n_);
  forward(actor_, act_w_, x);
  Eigen::Map<Matrix>(u, world::kActDim, n_) = act_w_.out();
}

// Columns c = t N + i: agent i of joint transition t.
void SharedLearner::fill(const Matrix& batch) {
  const int a = world::kActDim;
  for (int t = 0; t < bt_; ++t) {
    const float* col = batch.col(t).data();
    x_.middleCols(t * n_, n_) = Eigen::Map<const Matrix>(col, d_, n_);
    q_in_.block(d_, t * n_, a, n_) = Eigen::Map<const Matrix>(col + n_ * d_, a, n_);
    r_.middleCols(t * n_, n_) = Eigen::Map<const Matrix>(col + n_ * (d_ + a), 1, n_);
    xn_.middleCols(t * n_, n_) = Eigen::Map<const Matrix>(col + n_ * (d_ + a + 1), d_, n_);
  }
  q_in_.topRows(d_) = x_;
  tq_in_.topRows(d_) = xn_;
}

// out(:, tN + i) = mean over j != i of phi(:, tN + j); zeros for a single agent.
void SharedLearner::pool(const Matrix& phi, Eigen::Ref<Matrix> out) {
  if (n_ == 1) {
    out.setZero();
    return;
  }
  const float inv = 1.0f / static_cast<float>(n_ - 1);
  for (int t = 0; t < bt_; ++t) {
    pool_sum_.noalias() = phi.middleCols(t * n_, n_).rowwise().sum();
    for (int i = 0; i < n_; ++i) {
      const int c = t * n_ + i;
      out.col(c) = (pool_sum_ - phi.col(c)) * inv;
    }
  }
}

// The transpose of pool(): dphi_j = sum over i != j of dpool_i / (N - 1).
void SharedLearner::pool_grad(const Matrix& dpool, Matrix& dphi) {
  if (n_ == 1) {
    dphi.setZero();
    return;
  }
  const float inv = 1.0f / static_cast<float>(n_ - 1);
  for (int t = 0; t < bt_; ++t) {
    pool_sum_.noalias() = dpool.middleCols(t * n_, n_).rowwise().sum();
    for (int i = 0; i < n_; ++i) {
      const int c = t * n_ + i;
      dphi.col(c) = (pool_sum_ - dpool.col(c)) * inv;
    }
  }
}

// y = r + gamma Q'(o', mu'(o'), pool(phi'(o', mu'(o')))); leaves q - y in dq_.
double SharedLearner::critic_forward(const Matrix& batch) {
  const int a = world::kActDim;
  fill(batch);
  forward(actor_, actor_target_, tactor_w_, xn_);
  tq_in_.middleRows(d_, a) = tactor_w_.out();
  if (centralised_) {
    forward(embed_, embed_target_, tembed_w_, tq_in_.topRows(d_ + a));
    pool(tembed_w_.out(), tq_in_.bottomRows(e_));
  }
  forward(head_, head_target_, thead_w_, tq_in_);
  // Episodes end by truncation only, so the target always bootstraps (as openai/maddpg).
  y_ = r_ + static_cast<float>(config_.gamma) * thead_w_.out();
  if (centralised_) {
    forward(embed_, embed_w_, q_in_.topRows(d_ + a));
    pool(embed_w_.out(), q_in_.bottomRows(e_));
  }
  forward(head_, head_w_, q_in_);
  dq_ = head_w_.out() - y_;
  return static_cast<double>(dq_.squaredNorm()) / static_cast<double>(cols_);
}

double SharedLearner::critic_loss(const Matrix& batch) { return critic_forward(batch); }

double SharedLearner::critic_step(const Matrix& batch) {
  const int a = world::kActDim;
  const double loss = critic_forward(batch);
  dq_ *= 2.0f / static_cast<float>(cols_);
  head_grad_.setZero();
  if (centralised_) {
    backward_pre(head_, head_.params(), head_w_, q_in_, dq_, &head_grad_, &dpool_, d_ + a, e_);
    pool_grad(dpool_, dphi_);
    embed_grad_.setZero();
    backward(embed_, embed_.params(), embed_w_, q_in_.topRows(d_ + a), dphi_, scratch_, &embed_grad_, nullptr);
    clip_by_global_norm(embed_grad_, config_.grad_clip);
    embed_opt_.step(embed_.params(), embed_grad_);
  } else {
    backward_pre(head_, head_.params(), head_w_, q_in_, dq_, &head_grad_, nullptr);
  }
  clip_by_global_norm(head_grad_, config_.grad_clip);
  head_opt_.step(head_.params(), head_grad_);
  return loss;
}

// -mean Q(o_i, mu(o_i), pool of the others' stored actions) + reg: the others' actions stay
// as stored in the buffer (MADDPG's rule).
double SharedLearner::actor_step(const Matrix& batch) {
  const int a = world::kActDim;
  fill(batch);
  forward(actor_, actor_w_, x_);
  if (centralised_) {
    forward(embed_, embed_w_, q_in_.topRows(d_ + a));
    pool(embed_w_.out(), q_in_.bottomRows(e_));
  }
  qa_in_ = q_in_;
  qa_in_.middleRows(d_, a) = actor_w_.out();
  forward(head_, head_w_, qa_in_);
  const float b = static_cast<float>(cols_);
  const Matrix& z = actor_w_.z_out;
  const double loss = -static_cast<double>(head_w_.out().mean()) +
                      config_.actor_reg * static_cast<double>(z.squaredNorm()) / (b * a);
  backward_pre(head_, head_.params(), head_w_, qa_in_, dq_actor_, nullptr, &da_, d_, a);
  const Matrix& u = actor_w_.out();
  dz_ = da_.array() * (1.0f - u.array().square()) + static_cast<float>(2.0 * config_.actor_reg / (b * a)) * z.array();
  actor_grad_.setZero();
  backward_pre(actor_, actor_.params(), actor_w_, x_, dz_, &actor_grad_, nullptr);
  clip_by_global_norm(actor_grad_, config_.grad_clip);
  actor_opt_.step(actor_.params(), actor_grad_);
  return loss;
}

void SharedLearner::update(const ReplayBuffer& buffer) {
  for (int k = 0; k < config_.updates_per_round; ++k) {
    buffer.sample(rng_, batch_);
    critic_step(batch_);
    actor_step(batch_);
  }
  polyak_update(actor_target_, actor_.params(), config_.tau);
  polyak_update(embed_target_, embed_.params(), config_.tau);
  polyak_update(head_target_, head_.params(), config_.tau);
}

// ----------------------------------------------------------------------------------------
// State bytes: little-endian as the machine writes them (a checkpoint is read back by the
// same build on the same machine kind).

namespace {

template <typename T>
void put(std::vector<std::uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}
void put_vec(std::vector<std::uint8_t>& out, const Vector& v) {
  put<std::int64_t>(out, v.size());
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
  out.insert(out.end(), p, p + v.size() * static_cast<Eigen::Index>(sizeof(float)));
}
template <typename T>
T get(const std::vector<std::uint8_t>& in, std::size_t& pos) {
  if (pos + sizeof(T) > in.size()) throw std::runtime_error("truncated learner state");
  T v;
  std::memcpy(&v, in.data() + pos, sizeof(T));
  pos += sizeof(T);
  return v;
}
void get_vec(const std::vector<std::uint8_t>& in, std::size_t& pos, Vector& v) {
  const auto n = get<std::int64_t>(in, pos);
  if (n != v.size()) throw std::runtime_error("learner state: a network of another size");
  const std::size_t bytes = static_cast<std::size_t>(n) * sizeof(float);
  if (pos + bytes > in.size()) throw std::runtime_error("truncated learner state");
  std::memcpy(v.data(), in.data() + pos, bytes);
  pos += bytes;
}
void put_adam(std::vector<std::uint8_t>& out, const Adam& a) {
  const Adam::Snapshot s = a.snapshot();
  put_vec(out, s.m);
  put_vec(out, s.v);
  put(out, s.pow1);
  put(out, s.pow2);
  put(out, s.t);
}
void get_adam(const std::vector<std::uint8_t>& in, std::size_t& pos, Adam& a) {
  Adam::Snapshot s = a.snapshot();
  get_vec(in, pos, s.m);
  get_vec(in, pos, s.v);
  s.pow1 = get<double>(in, pos);
  s.pow2 = get<double>(in, pos);
  s.t = get<int>(in, pos);
  a.restore(s);
}

}  // namespace

void SharedLearner::write_state(std::vector<std::uint8_t>& out) const {
  for (const Vector* v : {&actor_.params(), &actor_target_, &embed_.params(), &embed_target_, &head_.params(),
                          &head_target_}) {
    put_vec(out, *v);
  }
  put_adam(out, actor_opt_);
  put_adam(out, embed_opt_);
  put_adam(out, head_opt_);
  put(out, rng_.snapshot());
}

void SharedLearner::read_state(const std::vector<std::uint8_t>& in, std::size_t& pos) {
  for (Vector* v : {&actor_.params(), &actor_target_, &embed_.params(), &embed_target_, &head_.params(),
                    &head_target_}) {
    get_vec(in, pos, *v);
  }
  get_adam(in, pos, actor_opt_);
  get_adam(in, pos, embed_opt_);
  get_adam(in, pos, head_opt_);
  rng_.restore(get<world::Rng::Snapshot>(in, pos));
}

}  // namespace swarm::trainer
