// The mission file's `reconnaissance:` section: the shipped file, the footprint from
// altitude and field of view, and bad input refused naming the file, the key and the line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "swarm/plan/recon_config.hpp"

namespace sp = swarm::plan;
namespace sw = swarm::world;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "swarm_recon_" + std::to_string(::getpid()) +
                           "_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// The error of loading `section` (the lines under `reconnaissance:`) ("" when it loads).
std::string error_of(const std::string& name, const std::string& section,
                     const std::string& world = "") {
  const std::string path = write_temp(name, "mission: reconnaissance\nreconnaissance:\n" + section +
                                                (world.empty() ? "" : "world:\n" + world));
  std::string e;
  try {
    sp::recon_of(sw::load_mission_file(path));
  } catch (const sw::ConfigError& x) {
    e = x.what();
  }
  std::remove(path.c_str());
  return e;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const std::string kArea = "  area: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\n";

}  // namespace

TEST(recon_config, shipped_mission_reads_and_plans) {
  const sw::MissionFile f =
      sw::load_mission_file(std::string(SWARM_SOURCE_DIR) + "/config/missions/reconnaissance.yaml");
  EXPECT_EQ(f.kind, "reconnaissance");
  EXPECT_EQ(f.params.mission, sw::Mission::kNavigate);
  const auto spec = sp::recon_of(f);
  ASSERT_TRUE(spec.has_value());
  EXPECT_EQ(spec->area.size(), 4u);
  EXPECT_DOUBLE_EQ(spec->radius, 0.6);
  EXPECT_DOUBLE_EQ(spec->options.min_separation, 0.45);
  const sp::Plan p = sp::plan_for(*spec, f.params.num_uavs);
  EXPECT_EQ(p.points.size(), 3u);
  EXPECT_GT(p.planned_fraction, 0.75);
  // A navigate file has no reconnaissance.
  EXPECT_FALSE(sp::recon_of(sw::load_mission_file(std::string(SWARM_SOURCE_DIR) +
                                                  "/config/missions/navigate.yaml"))
                   .has_value());
}

TEST(recon_config, footprint_from_altitude_and_field_of_view) {
  const std::string path = write_temp(
      "fov", "mission: reconnaissance\nreconnaissance:\n" + kArea +
                 "  footprint: {altitude: 1.0, fov: 90}\n");
  const auto spec = sp::recon_of(sw::load_mission_file(path));
  std::remove(path.c_str());
  ASSERT_TRUE(spec.has_value());
  EXPECT_NEAR(spec->radius, 1.0, 1e-12);  // tan 45 degrees
  EXPECT_DOUBLE_EQ(spec->altitude, 1.0);
}

TEST(recon_config, bad_polygons_are_errors_naming_file_key_and_line) {
  const std::string bow =
      error_of("bow", "  area: [[0, 0], [1, 1], [1, 0], [0, 1]]\n  footprint: {radius: 0.5}\n");
  EXPECT_TRUE(contains(bow, "bow.yaml:3: reconnaissance.area: the polygon intersects itself")) << bow;
  const std::string line =
      error_of("line", "  area: [[0, 0], [0.5, 0], [1, 0]]\n  footprint: {radius: 0.5}\n");
  EXPECT_TRUE(contains(line, "reconnaissance.area: the polygon has (almost) no area")) << line;
  const std::string two = error_of("two", "  area: [[0, 0], [1, 0]]\n  footprint: {radius: 0.5}\n");
  EXPECT_TRUE(contains(two, "reconnaissance.area: a polygon needs at least 3 vertices")) << two;
  const std::string pair = error_of("pair", "  area: [[0, 0], [1], [0, 1]]\n  footprint: {radius: 0.5}\n");
  EXPECT_TRUE(contains(pair, "reconnaissance.area: vertex 2 is not a pair")) << pair;
  const std::string out = error_of("out", "  area: [[0, 0], [2, 0], [0, 1]]\n  footprint: {radius: 0.5}\n");
  EXPECT_TRUE(contains(out, "reconnaissance.area: vertex 2 (2, 0) is outside [-1, 1]^2")) << out;
  const std::string none = error_of("none", "  footprint: {radius: 0.5}\n");
  EXPECT_TRUE(contains(none, "reconnaissance.area: missing")) << none;
}

TEST(recon_config, bad_footprints_are_errors_naming_the_key) {
  const std::string zero = error_of("zero", kArea + "  footprint: {radius: 0}\n");
  EXPECT_TRUE(contains(zero, "zero.yaml:4: reconnaissance.footprint.radius: must be > 0")) << zero;
  const std::string neg = error_of("neg", kArea + "  footprint: {radius: -0.3}\n");
  EXPECT_TRUE(contains(neg, "reconnaissance.footprint.radius: must be > 0")) << neg;
  const std::string nan = error_of("nan", kArea + "  footprint: {radius: .nan}\n");
  EXPECT_TRUE(contains(nan, "nan.yaml:4: reconnaissance.footprint.radius:")) << nan;
  const std::string both = error_of("both", kArea + "  footprint: {radius: 1, altitude: 2, fov: 60}\n");
  EXPECT_TRUE(contains(both, "reconnaissance.footprint.radius: give either radius or altitude"))
      << both;
  const std::string half = error_of("half", kArea + "  footprint: {altitude: 2}\n");
  EXPECT_TRUE(contains(half, "reconnaissance.footprint: give {radius: M} or both")) << half;
  const std::string fov = error_of("fov", kArea + "  footprint: {altitude: 2, fov: 180}\n");
  EXPECT_TRUE(contains(fov, "reconnaissance.footprint.fov: must be > 0 and at most 179")) << fov;
  const std::string missing = error_of("missing", kArea);
  EXPECT_TRUE(contains(missing, "reconnaissance.footprint: missing")) << missing;
  const std::string unknown = error_of("unknown", kArea + "  footprint: {radius: 1, radios: 2}\n");
  EXPECT_TRUE(contains(unknown, "reconnaissance.footprint.radios: unknown key")) << unknown;
}

TEST(recon_config, the_section_belongs_to_its_mission) {
  const std::string path =
      write_temp("nav", "mission: navigate\nreconnaissance:\n" + kArea + "  footprint: {radius: 1}\n");
  std::string e;
  try {
    sw::load_mission_file(path);
  } catch (const sw::ConfigError& x) {
    e = x.what();
  }
  std::remove(path.c_str());
  EXPECT_TRUE(contains(e, "reconnaissance: only for mission: reconnaissance")) << e;
  const std::string p2 = write_temp("bare", "mission: reconnaissance\n");
  e.clear();
  try {
    sw::load_mission_file(p2);
  } catch (const sw::ConfigError& x) {
    e = x.what();
  }
  std::remove(p2.c_str());
  EXPECT_TRUE(contains(e, "reconnaissance: missing")) << e;
  const std::string lm = error_of("lm", kArea + "  footprint: {radius: 1}\n", "  uavs: 3\n  landmarks: 4\n");
  EXPECT_TRUE(contains(lm, "world.landmarks: 4 landmarks for 3 UAVs")) << lm;
}
