// Navigate and reconnaissance in groups (swarm/world/groups.hpp says the algorithm).
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "groups_navigate.hpp"
#include "swarm/world/limits.hpp"

namespace swarm::world {
namespace {

void require_navigate_groups(const MissionParams& p) {
  if (!navigate_groups(p)) throw std::invalid_argument("groups: the mission flies no navigate groups");
  validate(p);
}

// Partitions of the landmarks into groups of `size`: the lowest landmark not yet in a group
// opens the next one and takes size - 1 others in increasing index order.
struct Partition {
  const std::vector<double>* dist;  // landmark a, b: dist[a * n + b]
  int n, size;
  std::vector<int> cur, best;       // group of each landmark
  double best_total = std::numeric_limits<double>::infinity();

  double d(int a, int b) const { return (*dist)[static_cast<std::size_t>(a * n + b)]; }

  void open(int group, double total) {
    if (total >= best_total) return;  // every pairwise distance is >= 0
    int first = 0;
    while (first < n && cur[static_cast<std::size_t>(first)] >= 0) ++first;
    if (first == n) {
      best_total = total;
      best = cur;
      return;
    }
    cur[static_cast<std::size_t>(first)] = group;
    int members[kMaxGroupSize + 1] = {first};  // + 1: room the compiler cannot rule out
    fill(group, members, 1, first + 1, total);
    cur[static_cast<std::size_t>(first)] = -1;
  }

  void fill(int group, int* members, int have, int from, double total) {
    if (total >= best_total) return;
    if (have == size) {
      open(group + 1, total);
      return;
    }
    for (int l = from; l < n; ++l) {
      if (cur[static_cast<std::size_t>(l)] >= 0) continue;
      double add = 0.0;
      for (int m = 0; m < have; ++m) add += d(members[m], l);
      cur[static_cast<std::size_t>(l)] = group;
      members[have] = l;
      fill(group, members, have + 1, l + 1, total + add);
      cur[static_cast<std::size_t>(l)] = -1;
    }
  }
};

}  // namespace

int num_groups(const MissionParams& p) { return p.group_size > 0 ? p.num_uavs / p.group_size : 0; }

std::vector<int> match_landmarks(const MissionParams& p, const State& s) {
  require_navigate_groups(p);
  const int n = p.num_uavs;
  // f[mask]: the least total distance of UAVs popcount(mask) .. n-1 to the landmarks not in
  // mask (mask: the landmarks UAVs 0 .. popcount(mask)-1 took); choice[mask] its first landmark.
  const std::size_t sets = std::size_t{1} << n;
  std::vector<double> f(sets, 0.0);
  std::vector<int> choice(sets, -1);
  for (std::size_t mask = sets - 1; mask-- > 0;) {
    const int i = __builtin_popcountll(static_cast<unsigned long long>(mask));
    double best = std::numeric_limits<double>::infinity();
    for (int l = 0; l < n; ++l) {
      if ((mask >> l) & 1U) continue;
      const double total = norm(s.p[static_cast<std::size_t>(i)] - s.fixed[static_cast<std::size_t>(l)]) +
                           f[mask | (std::size_t{1} << l)];
      if (total < best) best = total, choice[mask] = l;
    }
    f[mask] = best;
  }
  std::vector<int> landmark_of(static_cast<std::size_t>(n));
  std::size_t mask = 0;
  for (int i = 0; i < n; ++i) {
    landmark_of[static_cast<std::size_t>(i)] = choice[mask];
    mask |= std::size_t{1} << choice[mask];
  }
  return landmark_of;
}

Groups navigate_groups_from_map(const MissionParams& p, const std::vector<int>& group_of,
                                const std::vector<int>& landmark_of) {
  require_navigate_groups(p);
  const int n = p.num_uavs;
  const int k = num_groups(p);
  if (static_cast<int>(group_of.size()) != n || static_cast<int>(landmark_of.size()) != n) {
    throw std::invalid_argument("groups: " + std::to_string(group_of.size()) + " UAVs grouped and " +
                                std::to_string(landmark_of.size()) + " matched, the mission has " + std::to_string(n));
  }
  Groups g;
  g.size = p.group_size;
  g.group_of = group_of;
  g.landmark_of = landmark_of;
  g.slot_of.assign(static_cast<std::size_t>(n), -1);
  g.members.assign(static_cast<std::size_t>(n), -1);
  g.landmarks.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> filled(static_cast<std::size_t>(k), 0);
  std::vector<char> matched(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const int grp = group_of[static_cast<std::size_t>(i)];
    const int l = landmark_of[static_cast<std::size_t>(i)];
    if (grp < 0 || grp >= k) throw std::invalid_argument("groups: uav " + std::to_string(i) + " has no group");
    if (l < 0 || l >= n) throw std::invalid_argument("groups: uav " + std::to_string(i) + " has no landmark");
    if (matched[static_cast<std::size_t>(l)]) {
      throw std::invalid_argument("groups: landmark " + std::to_string(l) + " is matched to two UAVs");
    }
    matched[static_cast<std::size_t>(l)] = 1;
    int& have = filled[static_cast<std::size_t>(grp)];
    if (have == g.size) {
      throw std::invalid_argument("groups: group " + std::to_string(grp) + " has more than " + std::to_string(g.size) +
                                  " UAVs");
    }
    g.slot_of[static_cast<std::size_t>(i)] = have;
    g.members[static_cast<std::size_t>(grp * g.size + have)] = i;
    g.landmarks[static_cast<std::size_t>(grp * g.size + have)] = l;
    ++have;
  }
  for (int grp = 0; grp < k; ++grp) {
    const auto first = g.landmarks.begin() + grp * g.size;
    std::sort(first, first + g.size);
  }
  return g;
}

Groups assign_navigate_groups(const MissionParams& p, const State& s) {
  const std::vector<int> landmark_of = match_landmarks(p, s);  // checks p
  const int n = p.num_uavs;
  std::vector<double> dist(static_cast<std::size_t>(n * n));
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      dist[static_cast<std::size_t>(a * n + b)] = norm(s.fixed[static_cast<std::size_t>(a)] - s.fixed[static_cast<std::size_t>(b)]);
    }
  }
  Partition part{&dist, n, p.group_size, std::vector<int>(static_cast<std::size_t>(n), -1), {}};
  part.open(0, 0.0);
  std::vector<int> group_of(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    group_of[static_cast<std::size_t>(i)] = part.best[static_cast<std::size_t>(landmark_of[static_cast<std::size_t>(i)])];
  }
  return navigate_groups_from_map(p, group_of, landmark_of);
}

bool relandmark_groups(const MissionParams& p, const State& s, Groups& g) {
  if (!navigate_groups(p) || g.size != p.group_size) return false;
  const std::vector<int> landmark_of = match_landmarks(p, s);
  if (landmark_of == g.landmark_of) return false;
  const int revision = g.revision;
  g = navigate_groups_from_map(p, g.group_of, landmark_of);
  g.revision = revision + 1;
  return true;
}

void observe_navigate_group(const MissionParams& p, const Groups& g, int agent, const AgentsView& view,
                            float* out) {
  const int grp = g.group_of[static_cast<std::size_t>(agent)];
  Vec2 lp[kMaxGroupSize];
  Vec2 lv[kMaxGroupSize];
  Vec2 lf[kMaxGroupSize];
  for (int m = 0; m < g.size; ++m) {
    const std::size_t at = static_cast<std::size_t>(grp * g.size + m);
    lp[m] = view.p[g.members[at]];
    lv[m] = view.v[g.members[at]];
    lf[m] = view.fixed[g.landmarks[at]];
  }
  observe(group_params(p), g.slot_of[static_cast<std::size_t>(agent)], AgentsView{lp, lv, lf}, out);
}

}  // namespace swarm::world
