#include "swarm/plan/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "swarm/world/rng.hpp"

namespace swarm::plan {
namespace {

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double dist2(Vec2 a, Vec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

// Sign of the turn a -> b -> c, with a tolerance `eps` on the cross product.
int orient(Vec2 a, Vec2 b, Vec2 c, double eps) {
  const double v = cross(b - a, c - a);
  return v > eps ? 1 : v < -eps ? -1 : 0;
}

bool on_segment(Vec2 a, Vec2 b, Vec2 q) {
  return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
         q.y <= std::max(a.y, b.y);
}

// Segments ab and cd share at least one point.
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double eps) {
  const int o1 = orient(a, b, c, eps), o2 = orient(a, b, d, eps);
  const int o3 = orient(c, d, a, eps), o4 = orient(c, d, b, eps);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

double polygon_area(const std::vector<Vec2>& poly) {
  double s = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    s += cross(poly[i], poly[(i + 1) % poly.size()]);
  }
  return std::fabs(s) / 2.0;
}

std::string polygon_problem(const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return "a polygon needs at least 3 vertices, " + std::to_string(n) + " given";
  double span = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!world::finite(poly[i])) return "vertex " + std::to_string(i + 1) + " is not finite";
    span = std::max({span, std::fabs(poly[i].x), std::fabs(poly[i].y)});
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n]) {
      return "vertices " + std::to_string(i + 1) + " and " + std::to_string((i + 1) % n + 1) +
             " are the same point (" + num(poly[i].x) + ", " + num(poly[i].y) + ")";
    }
  }
  const double scale = std::max(span, 1e-9);
  // Every vertex on the line from the first to the one farthest from it.
  std::size_t far = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (dist2(poly[i], poly[0]) > dist2(poly[far], poly[0])) far = i;
  }
  const double len = std::sqrt(dist2(poly[far], poly[0]));
  double off = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    off = std::max(off, std::fabs(cross(poly[far] - poly[0], poly[i] - poly[0])) / len);
  }
  if (off <= 1e-9 * scale) return "the polygon has (almost) no area: its vertices lie on one line";
  // Edges i (v_i -> v_i+1) and j: neighbours share a vertex and must not fold back onto
  // each other; any other pair must not meet at all.
  const double eps = 1e-12 * scale * scale;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2 c = poly[j], d = poly[(j + 1) % n];
      const bool next = j == i + 1;
      const bool wraps = i == 0 && j == n - 1;
      bool bad = false;
      if (next) {
        // Shared vertex b == c: bad when the edges fold back onto each other.
        bad = orient(a, b, d, eps) == 0 && (on_segment(a, b, d) || on_segment(c, d, a));
      } else if (wraps) {
        // Shared vertex a == d: the same.
        bad = orient(a, b, c, eps) == 0 && (on_segment(a, b, c) || on_segment(c, d, b));
      } else {
        bad = segments_meet(a, b, c, d, eps);
      }
      if (bad) {
        return "the polygon intersects itself: edge " + std::to_string(i + 1) + " (vertex " +
               std::to_string(i + 1) + " to " + std::to_string((i + 1) % n + 1) + ") meets edge " +
               std::to_string(j + 1) + " (vertex " + std::to_string(j + 1) + " to " +
               std::to_string((j + 1) % n + 1) + ")";
      }
    }
  }
  if (polygon_area(poly) <= 1e-9 * scale * scale) return "the polygon has (almost) no area";
  return "";
}

bool inside(const std::vector<Vec2>& poly, Vec2 q) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) {
      in = !in;
    }
  }
  return in;
}

AreaGrid::AreaGrid(const std::vector<Vec2>& poly, int cells) : poly_(poly) {
  const std::string why = polygon_problem(poly);
  if (!why.empty()) throw std::invalid_argument(why);
  if (cells < 2) throw std::invalid_argument("a grid needs at least 2 cells per side");
  Vec2 lo = poly[0], hi = poly[0];
  for (const Vec2& v : poly) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  const double wx = (hi.x - lo.x) / cells, wy = (hi.y - lo.y) / cells;
  samples_.reserve(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
  for (int iy = 0; iy < cells; ++iy) {
    for (int ix = 0; ix < cells; ++ix) {
      const Vec2 q{lo.x + (ix + 0.5) * wx, lo.y + (iy + 0.5) * wy};
      if (inside(poly_, q)) samples_.push_back(q);
    }
  }
  // A sliver thinner than a cell can fall between the centres.
  if (samples_.empty()) {
    throw std::invalid_argument("the polygon is too thin for a grid of " + std::to_string(cells) +
                                " cells per side (no cell centre inside it)");
  }
}

double AreaGrid::covered(const Vec2* points, int n, double radius, const unsigned char* use) const {
  const double r2 = radius * radius;
  std::size_t hit = 0;
  for (const Vec2& s : samples_) {
    for (int k = 0; k < n; ++k) {
      if ((use == nullptr || use[k] != 0) && dist2(points[k], s) <= r2) {
        ++hit;
        break;
      }
    }
  }
  return static_cast<double>(hit) / static_cast<double>(samples_.size());
}

Vec2 AreaGrid::nearest_sample(Vec2 q) const {
  Vec2 best = samples_.front();
  double bd = dist2(best, q);
  for (const Vec2& s : samples_) {
    const double d = dist2(s, q);
    if (d < bd) {
      bd = d;
      best = s;
    }
  }
  return best;
}

namespace {

// k-means++ (Arthur and Vassilvitskii 2007): the first centre uniform, each next one drawn
// with probability proportional to the squared distance to the nearest centre so far.
std::vector<Vec2> kmeanspp(const std::vector<Vec2>& s, int n, world::Rng& rng) {
  std::vector<Vec2> c;
  c.push_back(s[rng.below(s.size())]);
  std::vector<double> d(s.size(), std::numeric_limits<double>::infinity());
  while (static_cast<int>(c.size()) < n) {
    double total = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      d[i] = std::min(d[i], dist2(s[i], c.back()));
      total += d[i];
    }
    if (total <= 0.0) {  // fewer distinct samples than points: repeat one
      c.push_back(s[rng.below(s.size())]);
      continue;
    }
    double pick = rng.uniform() * total;
    std::size_t i = 0;
    for (; i + 1 < s.size(); ++i) {
      pick -= d[i];
      if (pick < 0.0) break;
    }
    c.push_back(s[i]);
  }
  return c;
}

// Lloyd's relaxation on the samples: each point moves to the centroid of the samples
// nearest to it, until no point moves more than `tol` m. Returns the iterations run.
int lloyd(const AreaGrid& g, std::vector<Vec2>& c, int max_iter, double tol) {
  const std::vector<Vec2>& s = g.samples();
  std::vector<Vec2> sum(c.size());
  std::vector<int> cnt(c.size());
  int it = 0;
  while (it < max_iter) {
    ++it;
    std::fill(sum.begin(), sum.end(), Vec2{});
    std::fill(cnt.begin(), cnt.end(), 0);
    for (const Vec2& q : s) {
      std::size_t best = 0;
      double bd = dist2(q, c[0]);
      for (std::size_t k = 1; k < c.size(); ++k) {
        const double d = dist2(q, c[k]);
        if (d < bd) {
          bd = d;
          best = k;
        }
      }
      sum[best] += q;
      ++cnt[best];
    }
    double moved = 0.0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (cnt[k] == 0) continue;
      Vec2 m = sum[k] * (1.0 / cnt[k]);
      // The centroid of a non-convex cell can fall outside the polygon.
      if (!inside(g.polygon(), m)) m = g.nearest_sample(m);
      moved = std::max(moved, std::sqrt(dist2(m, c[k])));
      c[k] = m;
    }
    if (moved <= tol) break;
  }
  return it;
}

// Whether every pair of points, and every point and every `avoid` position, is at least
// `sep` apart.
bool separated(const std::vector<Vec2>& c, const std::vector<Vec2>& avoid, double sep) {
  const double s2 = sep * sep;
  for (std::size_t a = 0; a < c.size(); ++a) {
    for (std::size_t b = a + 1; b < c.size(); ++b) {
      if (dist2(c[a], c[b]) < s2) return false;
    }
    for (const Vec2& o : avoid) {
      if (dist2(c[a], o) < s2) return false;
    }
  }
  return true;
}

// Point k closer than `sep` to another point or an `avoid` position moves to the nearest
// sample that is not (in index order, so the result is deterministic); stays when no
// sample is.
void repair(const AreaGrid& g, std::vector<Vec2>& c, const std::vector<Vec2>& avoid, double sep) {
  const double s2 = sep * sep;
  auto clear = [&](std::size_t k, Vec2 q) {
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (j != k && dist2(q, c[j]) < s2) return false;
    }
    for (const Vec2& o : avoid) {
      if (dist2(q, o) < s2) return false;
    }
    return true;
  };
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (clear(k, c[k])) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& q : g.samples()) {
      const double d = dist2(q, c[k]);
      if (d < best && clear(k, q)) {
        best = d;
        c[k] = q;
      }
    }
  }
}

// Pattern search on the number of samples covered: every round, each point in turn tries
// the 8 compass moves of length h and takes the best one that covers more samples; h
// halves after a round without a move. Moves stay inside and keep the separation from
// the other points and the `avoid` positions (or do not shrink a distance already below it).
void local_search(const AreaGrid& g, std::vector<Vec2>& c, const std::vector<Vec2>& avoid,
                  double radius, double sep, int rounds) {
  const std::vector<Vec2>& s = g.samples();
  const double r2 = radius * radius;
  std::vector<int> count(s.size(), 0);  // points covering each sample
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (const Vec2& p : c) count[i] += dist2(p, s[i]) <= r2 ? 1 : 0;
  }
  const double cell = std::sqrt(polygon_area(g.polygon()) / static_cast<double>(s.size()));
  double h = radius / 2.0;
  const double diag = std::sqrt(0.5);
  const Vec2 dirs[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                        {diag, diag}, {diag, -diag}, {-diag, diag}, {-diag, -diag}};
  for (int round = 0; round < rounds && h >= cell / 8.0; ++round) {
    bool moved = false;
    for (std::size_t k = 0; k < c.size(); ++k) {
      int loss = 0;  // samples only point k covers
      for (std::size_t i = 0; i < s.size(); ++i) {
        loss += count[i] == 1 && dist2(c[k], s[i]) <= r2 ? 1 : 0;
      }
      int best_gain = 0;
      Vec2 best = c[k];
      for (const Vec2& dir : dirs) {
        const Vec2 q = c[k] + dir * h;
        if (!inside(g.polygon(), q)) continue;
        bool ok = true;
        for (std::size_t j = 0; j < c.size() && ok; ++j) {
          if (j == k) continue;
          const double now = dist2(c[k], c[j]), then = dist2(q, c[j]);
          ok = then >= sep * sep || then >= now;
        }
        for (std::size_t j = 0; j < avoid.size() && ok; ++j) {
          const double now = dist2(c[k], avoid[j]), then = dist2(q, avoid[j]);
          ok = then >= sep * sep || then >= now;
        }
        if (!ok) continue;
        int covered = 0;  // samples q covers that no other point does
        for (std::size_t i = 0; i < s.size(); ++i) {
          if (dist2(q, s[i]) > r2) continue;
          const int others = count[i] - (dist2(c[k], s[i]) <= r2 ? 1 : 0);
          covered += others == 0 ? 1 : 0;
        }
        if (covered - loss > best_gain) {
          best_gain = covered - loss;
          best = q;
        }
      }
      if (best_gain > 0) {
        for (std::size_t i = 0; i < s.size(); ++i) {
          count[i] += (dist2(best, s[i]) <= r2 ? 1 : 0) - (dist2(c[k], s[i]) <= r2 ? 1 : 0);
        }
        c[k] = best;
        moved = true;
      }
    }
    if (!moved) h /= 2.0;
  }
}

}  // namespace

Plan plan_coverage(const std::vector<Vec2>& poly, int n, double radius, const PlanOptions& o) {
  if (n < 1) throw std::invalid_argument("plan_coverage: at least 1 point, " + std::to_string(n) + " asked");
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("plan_coverage: the footprint radius must be a finite number > 0 m");
  }
  const AreaGrid grid(poly, o.grid);
  const AreaGrid fine(poly, o.eval_grid);
  const double cell = std::sqrt(polygon_area(poly) / static_cast<double>(grid.samples().size()));
  // One RNG stream for every start: the same options give the same starts.
  world::Rng rng(o.seed);
  Plan best;
  double best_score = -1.0;
  double lloyd_fraction = 0.0;  // the first start's CVT alone, for comparison
  int lloyd_iterations = 0;
  for (int start = 0; start < std::max(1, o.restarts); ++start) {
    Plan plan;
    plan.points = kmeanspp(grid.samples(), n, rng);
    // Lloyd's relaxation converges to about the same CVT from most starts; the later
    // starts search from the k-means++ points themselves, for other local optima (when
    // positions to avoid make the CVT a poor start).
    if (start == 0) {
      lloyd_iterations = lloyd(grid, plan.points, o.lloyd_iterations, 1e-6 * cell);
      lloyd_fraction = fine.covered(plan.points.data(), n, radius);
    }
    repair(grid, plan.points, o.avoid, o.min_separation);
    local_search(grid, plan.points, o.avoid, radius, o.min_separation, o.search_iterations);
    plan.separated = separated(plan.points, o.avoid, o.min_separation);
    // A plan that keeps the separations beats any that does not; then the planning grid's
    // covered fraction decides (the first start wins a tie).
    const double score = grid.covered(plan.points.data(), n, radius) + (plan.separated ? 2.0 : 0.0);
    if (score > best_score) {
      best_score = score;
      best = plan;
    }
  }
  best.planned_fraction = fine.covered(best.points.data(), n, radius);
  best.lloyd_fraction = lloyd_fraction;
  best.lloyd_iterations = lloyd_iterations;
  return best;
}

}  // namespace swarm::plan
