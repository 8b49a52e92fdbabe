// Groups of pursuers for several targets (swarm/world/groups.hpp says the algorithm).
#include "swarm/world/groups.hpp"
#include "groups_navigate.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "swarm/world/limits.hpp"

namespace swarm::world {
namespace {

void require_groups(const MissionParams& p) {
  if (p.mission != Mission::kRoundup || p.group_size <= 0) {
    throw std::invalid_argument("groups: the mission flies no roundup groups (roundup with group_size > 0)");
  }
  validate(p);
}

struct Search {
  const std::vector<double>* dist;  // pursuer i, target j: dist[i * k + j]
  int n, k, size;
  std::vector<int> cap, cur, best;
  double best_total = std::numeric_limits<double>::infinity();

  // Pursuer i chooses a target; `total` is the sum of pursuers 0..i-1, in index order.
  void go(int i, double total) {
    if (total >= best_total) return;  // distances are >= 0: no completion can be shorter
    if (i == n) {
      best_total = total;
      best = cur;
      return;
    }
    for (int j = 0; j < k; ++j) {
      if (cap[j] == 0) continue;
      --cap[j];
      cur[i] = j;
      go(i + 1, total + (*dist)[static_cast<std::size_t>(i * k + j)]);
      ++cap[j];
    }
  }
};

}  // namespace

Groups groups_from_map(const MissionParams& p, const std::vector<int>& target_index_of_pursuer) {
  require_groups(p);
  const int n = p.num_uavs;
  const int k = p.num_targets;
  if (static_cast<int>(target_index_of_pursuer.size()) != n) {
    throw std::invalid_argument("groups: " + std::to_string(target_index_of_pursuer.size()) + " pursuers mapped, the mission has " +
                                std::to_string(n));
  }
  Groups g;
  g.size = p.group_size;
  g.group_of.assign(static_cast<std::size_t>(n), -1);
  g.slot_of.assign(static_cast<std::size_t>(n), -1);
  g.target_of.resize(static_cast<std::size_t>(k));
  g.members.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> filled(static_cast<std::size_t>(k), 0);
  for (int i = 0; i < n; ++i) {
    const int j = target_index_of_pursuer[static_cast<std::size_t>(i)];
    if (j < 0 || j >= k) throw std::invalid_argument("groups: pursuer " + std::to_string(i) + " has no target");
    if (filled[static_cast<std::size_t>(j)] == g.size) {
      throw std::invalid_argument("groups: target " + std::to_string(j) + " has more than " +
                                  std::to_string(g.size) + " pursuers");
    }
    g.group_of[static_cast<std::size_t>(i)] = j;
    g.slot_of[static_cast<std::size_t>(i)] = filled[static_cast<std::size_t>(j)];
    g.members[static_cast<std::size_t>(j * g.size + filled[static_cast<std::size_t>(j)]++)] = i;
  }
  for (int j = 0; j < k; ++j) g.target_of[static_cast<std::size_t>(j)] = p.num_uavs + j;
  return g;
}

Groups assign_groups(const MissionParams& p, const State& s) {
  if (navigate_groups(p)) return assign_navigate_groups(p, s);
  require_groups(p);
  const int n = p.num_uavs;
  const int k = p.num_targets;
  std::vector<double> dist(static_cast<std::size_t>(n * k));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < k; ++j) dist[static_cast<std::size_t>(i * k + j)] = norm(s.p[i] - s.p[n + j]);
  }
  Search search{&dist, n, k, p.group_size, std::vector<int>(static_cast<std::size_t>(k), p.group_size),
                std::vector<int>(static_cast<std::size_t>(n), -1), {}};
  search.go(0, 0.0);
  return groups_from_map(p, search.best);
}

bool reassign_struck(const MissionParams& p, const State& s, Groups& g) {
  if (g.size <= 0 || !p.strike) return false;
  bool changed = false;
  const int groups = static_cast<int>(g.target_of.size());
  for (int grp = 0; grp < groups; ++grp) {
    if (!struck(p, s, g.target_of[static_cast<std::size_t>(grp)])) continue;
    int best = -1;
    double best_total = std::numeric_limits<double>::infinity();
    for (int t = p.num_uavs; t < num_agents(p); ++t) {
      if (struck(p, s, t)) continue;
      double total = 0.0;
      for (int m = 0; m < g.size; ++m) {
        total += norm(s.p[g.members[static_cast<std::size_t>(grp * g.size + m)]] - s.p[t]);
      }
      if (total < best_total) best_total = total, best = t;
    }
    if (best >= 0) {
      g.target_of[static_cast<std::size_t>(grp)] = best;
      changed = true;
    }
  }
  if (changed) ++g.revision;
  return changed;
}

int group_chasing(const Groups& g, int target) {
  for (std::size_t grp = 0; grp < g.target_of.size(); ++grp) {
    if (g.target_of[grp] == target) return static_cast<int>(grp);
  }
  return -1;
}

MissionParams group_params(const MissionParams& p) {
  MissionParams q = p;
  q.num_uavs = p.group_size;
  if (p.mission == Mission::kNavigate) {
    q.num_landmarks = p.group_size;
    q.group_size = 0;
    return q;
  }
  q.num_targets = 1;
  q.strike = false;
  q.group_size = 0;
  return q;
}

int group_obs_dim(const MissionParams& p, int agent) {
  const MissionParams q = group_params(p);
  if (p.mission == Mission::kNavigate) return obs_dim(q, 0);
  return obs_dim(q, agent < p.num_uavs ? 0 : q.num_uavs);
}

namespace {

// The group's world view: its members in slot order, then `target`.
void observe_in_group(const MissionParams& p, const Groups& g, int grp, int target, int slot,
                      const AgentsView& view, float* out) {
  Vec2 lp[kMaxGroupSize + 1];
  Vec2 lv[kMaxGroupSize + 1];
  for (int m = 0; m < g.size; ++m) {
    const int a = g.members[static_cast<std::size_t>(grp * g.size + m)];
    lp[m] = view.p[a];
    lv[m] = view.v[a];
  }
  lp[g.size] = view.p[target];
  lv[g.size] = view.v[target];
  observe(group_params(p), slot, AgentsView{lp, lv, view.fixed}, out);
}

}  // namespace

void observe_group(const MissionParams& p, const Groups& g, int agent, const AgentsView& view, float* out) {
  if (p.mission == Mission::kNavigate) {
    observe_navigate_group(p, g, agent, view, out);
    return;
  }
  const int grp = g.group_of[static_cast<std::size_t>(agent)];
  observe_in_group(p, g, grp, g.target_of[static_cast<std::size_t>(grp)], g.slot_of[static_cast<std::size_t>(agent)],
                   view, out);
}

void observe_target_group(const MissionParams& p, const Groups& g, int target, const AgentsView& view,
                          float* out) {
  const int grp = group_chasing(g, target);
  observe_in_group(p, g, grp < 0 ? 0 : grp, target, g.size, view, out);
}

}  // namespace swarm::world
