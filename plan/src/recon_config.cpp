#include "swarm/plan/recon_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace swarm::plan {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::vector<Vec2> read_area(world::MapReader& r) {
  if (!r.has("area")) r.fail("area", "missing: give the polygon as [[x, y], ...] in m");
  const YAML::Node n = r.raw("area");
  if (!n.IsSequence()) r.fail("area", "expected a list of [x, y] vertices, m");
  std::vector<Vec2> poly;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node v = n[i];
    double x = 0.0, y = 0.0;
    if (!v.IsSequence() || v.size() != 2 || !v[0].IsScalar() || !v[1].IsScalar() ||
        !YAML::convert<double>::decode(v[0], x) || !YAML::convert<double>::decode(v[1], y)) {
      r.fail("area", "vertex " + std::to_string(i + 1) + " is not a pair [x, y] of numbers");
    }
    poly.push_back({x, y});
  }
  if (poly.size() > 1000) r.fail("area", "more than 1000 vertices");
  const std::string why = polygon_problem(poly);
  if (!why.empty()) r.fail("area", why);
  return poly;
}

// A length that must be a finite number > 0 (m), with a message that says so.
double positive(world::MapReader& r, const std::string& key, double hi) {
  const double v = r.get_double(key, 0.0, -1e300, 1e300);
  if (!(v > 0.0) || v > hi) r.fail(key, "must be > 0 and at most " + num(hi) + ", got " + num(v));
  return v;
}

}  // namespace

ReconSpec parse_recon(world::MapReader& r, const world::MissionParams& p) {
  ReconSpec spec;
  spec.area = read_area(r);
  const double a = p.landmark_spawn;
  for (std::size_t i = 0; i < spec.area.size(); ++i) {
    const Vec2 v = spec.area[i];
    if (std::fabs(v.x) > a || std::fabs(v.y) > a) {
      r.fail("area", "vertex " + std::to_string(i + 1) + " (" + num(v.x) + ", " + num(v.y) +
                         ") is outside [-" + num(a) + ", " + num(a) +
                         "]^2 m, where the navigate actors were trained to find landmarks "
                         "(world.landmark_spawn)");
    }
  }
  if (!r.has("footprint")) {
    r.fail("footprint", "missing: give {radius: M} or {altitude: M, fov: DEG}");
  }
  world::MapReader f = r.child("footprint");
  if (f.has("radius")) {
    if (f.has("altitude") || f.has("fov")) {
      f.fail("radius", "give either radius or altitude and fov, not both");
    }
    spec.radius = positive(f, "radius", 100.0);
  } else {
    if (!f.has("altitude") || !f.has("fov")) {
      r.fail("footprint", "give {radius: M} or both altitude (m) and fov (degrees)");
    }
    spec.altitude = positive(f, "altitude", 1000.0);
    spec.fov_deg = positive(f, "fov", 179.0);
    spec.radius = spec.altitude * std::tan(spec.fov_deg * kPi / 360.0);
  }
  f.finish();
  PlanOptions& o = spec.options;
  o.grid = r.get_int("grid", o.grid, 4, 400);
  o.eval_grid = r.get_int("eval_grid", o.eval_grid, 10, 2000);
  o.lloyd_iterations = r.get_int("lloyd_iterations", o.lloyd_iterations, 0, 100000);
  o.search_iterations = r.get_int("search_iterations", o.search_iterations, 0, 100000);
  o.seed = static_cast<std::uint64_t>(r.get_int("seed", 1, 0, 2147483647));
  o.restarts = r.get_int("restarts", o.restarts, 1, 1000);
  o.min_separation = r.get_double("separation", 2.0 * p.uav.size + 0.1, 0.0, 100.0);
  r.finish();
  if (p.num_landmarks != p.num_uavs) {
    throw world::ConfigError(r.file() + ": world.landmarks: " + std::to_string(p.num_landmarks) +
                             " landmarks for " + std::to_string(p.num_uavs) +
                             " UAVs; reconnaissance plans one point per UAV (leave landmarks out)");
  }
  return spec;
}

std::optional<ReconSpec> recon_of(const world::MissionFile& f) {
  if (f.kind != "reconnaissance") return std::nullopt;
  world::MapReader r(f.reconnaissance, f.path, "reconnaissance");
  return parse_recon(r, f.params);
}

Plan plan_for(const ReconSpec& spec, int n, const std::vector<Vec2>& avoid) {
  PlanOptions o = spec.options;
  o.avoid = avoid;
  return plan_coverage(spec.area, n, spec.radius, o);
}

std::vector<Vec2> replan_places(const std::vector<Vec2>& points, const std::vector<Vec2>& parked) {
  std::vector<Vec2> places = points;
  for (const Vec2& q : parked) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < points.size(); ++k) {
      if (std::hypot(points[k].x - q.x, points[k].y - q.y) <
          std::hypot(points[best].x - q.x, points[best].y - q.y)) {
        best = k;
      }
    }
    places.push_back(points[best]);
  }
  return places;
}

}  // namespace swarm::plan
