// Coverage planning for reconnaissance (issue 11, part 1; docs/missions.md): N points in a
// polygon whose circular detection footprints cover as much of it as possible, and the
// fraction of the polygon a set of footprints covers, estimated on a grid of samples.
// Pure functions and plain data; the seed is passed in. No DDS.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/world/vec2.hpp"

namespace swarm::plan {

using world::Vec2;

// Why `poly` is not a usable area ("" when it is): fewer than 3 vertices, a non-finite
// coordinate, two equal consecutive vertices, (almost) zero area, or two edges that cross
// or touch (other than neighbours at their shared vertex). Vertices in order, either sense;
// the last joins the first (do not repeat the first).
std::string polygon_problem(const std::vector<Vec2>& poly);
// Unsigned area, m^2 (shoelace).
double polygon_area(const std::vector<Vec2>& poly);
// Whether q is inside (even-odd rule; a point on an edge may count either way).
bool inside(const std::vector<Vec2>& poly, Vec2 q);

// The polygon as samples: the centres of a cells x cells grid over its bounding box that
// lie inside it, each standing for an equal share of the area.
class AreaGrid {
 public:
  // Throws std::invalid_argument when polygon_problem() finds one or cells < 2.
  AreaGrid(const std::vector<Vec2>& poly, int cells);
  const std::vector<Vec2>& samples() const { return samples_; }
  const std::vector<Vec2>& polygon() const { return poly_; }
  // Fraction of the samples within `radius` (m) of at least one of points[0..n-1] whose
  // `use` entry is non-zero (every point when use is null). Never allocates.
  double covered(const Vec2* points, int n, double radius,
                 const unsigned char* use = nullptr) const;
  // The sample nearest to q (for snapping a point into the polygon).
  Vec2 nearest_sample(Vec2 q) const;

 private:
  std::vector<Vec2> poly_;
  std::vector<Vec2> samples_;
};

struct PlanOptions {
  int grid = 60;             // cells per side of the planning grid
  int eval_grid = 200;       // cells per side of the grid planned_fraction is estimated on
  int lloyd_iterations = 100;
  int search_iterations = 400;  // rounds of the local search on the covered fraction
  std::uint64_t seed = 1;    // k-means++ initialisation
  int restarts = 8;          // starts from k-means++ draws; the plan covering most wins
  double min_separation = 0.0;  // m between any two points (UAVs must not collide there)
  // Positions the points keep min_separation from (e.g. lost UAVs parked in the area).
  std::vector<Vec2> avoid;
};

struct Plan {
  std::vector<Vec2> points;      // m, inside the polygon
  double planned_fraction = 0.0; // of the polygon covered by the points' footprints (eval grid)
  double lloyd_fraction = 0.0;   // the first start's points after Lloyd alone (eval grid)
  int lloyd_iterations = 0;      // of that relaxation: until the points stopped (or the limit)
  bool separated = true;  // every pair, and every point and avoid position, min_separation apart
};

// N points covering `poly` with footprints of `radius` m: the best of `restarts` starts,
// each drawn by k-means++ on the planning grid's samples (one RNG seeded with `seed`).
// The first start is relaxed by Lloyd's algorithm to a centroidal Voronoi tessellation of
// the samples; the others keep their k-means++ points (Lloyd takes most starts to about
// the same CVT, and other local optima matter when positions must be avoided). Then, in
// each start, a point too close to another or to an `avoid` position moves to the nearest
// sample that is not, and a pattern search moves one point at a time to raise the covered
// fraction on the planning grid (never lowering it), keeping every point inside and the
// separations. A plan that keeps the separations wins over one that does not, then the one
// covering most (the first on a tie). Deterministic: the same inputs give the same plan.
// Throws std::invalid_argument for a bad polygon, n < 1, or a radius that is not > 0.
Plan plan_coverage(const std::vector<Vec2>& poly, int n, double radius, const PlanOptions& o);

}  // namespace swarm::plan
