// SVG figures: well-formed enough for a browser (one root, balanced tags, one polyline per
// path or series), and no "nan" however bad the input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "swarm/plot/svg.hpp"

namespace swarm::plot {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

void expect_well_formed(const std::string& svg) {
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<svg"), 1);
  EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));
  EXPECT_EQ(count(svg, "<"), count(svg, ">"));
  EXPECT_EQ(count(svg, "nan"), 0);
  EXPECT_EQ(count(svg, "inf"), 0);
  // Every element is closed: self-closing or with its end tag.
  EXPECT_EQ(count(svg, "<"), 2 * count(svg, "</") + count(svg, "/>"));
}

std::vector<std::vector<world::Vec2>> spiral_paths(int n, int steps) {
  std::vector<std::vector<world::Vec2>> paths(n);
  for (int i = 0; i < n; ++i) {
    for (int t = 0; t < steps; ++t) {
      const double a = 0.3 * t + i;
      paths[i].push_back({0.05 * t * std::cos(a), 0.05 * t * std::sin(a)});
    }
  }
  return paths;
}

TEST(Plot, NavigateTrajectory) {
  const world::MissionParams p = world::default_params(world::Mission::kNavigate);
  auto paths = spiral_paths(3, 26);
  paths[1][5].x = std::numeric_limits<double>::quiet_NaN();  // skipped, not drawn
  const std::string svg = trajectory_svg(p, {{0.1, 0.2}, {-0.5, 0.5}, {0.9, -0.9}}, paths,
                                         {world::Role::kUav, world::Role::kUav, world::Role::kUav},
                                         "navigate <seed 1> & co");
  expect_well_formed(svg);
  EXPECT_EQ(count(svg, "<polyline"), 3);
  EXPECT_NE(svg.find("&lt;seed 1&gt; &amp; co"), std::string::npos);
  EXPECT_NE(svg.find("landmark"), std::string::npos);
  // The NaN point is dropped: path 1 has 25 points.
  const std::size_t second = svg.find("<polyline", svg.find("<polyline") + 1);
  const std::string pts = svg.substr(second, svg.find("/>", second) - second);
  EXPECT_EQ(count(pts, ","), 25);
}

TEST(Plot, RoundupTrajectoryToFile) {
  const world::MissionParams p = world::default_params(world::Mission::kRoundup);
  const std::string path =
      (std::filesystem::temp_directory_path() / "swarm_plot_roundup.svg").string();
  write_trajectory_svg(
      path, p, {{0.3, 0.3}, {-0.4, 0.1}}, spiral_paths(4, 26),
      {world::Role::kPursuer, world::Role::kPursuer, world::Role::kPursuer, world::Role::kTarget});
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  expect_well_formed(svg);
  EXPECT_EQ(count(svg, "<polyline"), 4);
  EXPECT_NE(svg.find("obstacle"), std::string::npos);
  EXPECT_NE(svg.find("#009E73"), std::string::npos);  // the target's colour
  // Obstacles at true size: 0.2 m at 200 px/m.
  EXPECT_NE(svg.find("r=\"40.00\""), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Plot, LinePlotWithBands) {
  Series a{"maddpg", {}, {}, {}, {}};
  Series b{"improved", {}, {}, {}, {}};
  for (int k = 0; k < 50; ++k) {
    a.x.push_back(k * 1000);
    a.mean.push_back(-200 + k);
    a.lo.push_back(-210 + k);
    a.hi.push_back(-190 + k);
  }
  b.x = a.x;
  b.mean = a.mean;
  b.mean[10] = std::numeric_limits<double>::infinity();
  const std::string svg = line_plot_svg("reward", "episode", "R", {a, b});
  expect_well_formed(svg);
  EXPECT_EQ(count(svg, "<polyline"), 2);
  EXPECT_EQ(count(svg, "<polygon"), 1);              // only a has a band
  EXPECT_NE(svg.find(">-200<"), std::string::npos);  // a 1-2-5 tick label
  EXPECT_NE(svg.find("improved"), std::string::npos);
}

// The number in the first attr="..." at or after `from`, -1 when there is none.
double attr_after(const std::string& svg, std::size_t from, const std::string& attr) {
  const std::size_t at = svg.find(attr + "=\"", from);
  return at == std::string::npos ? -1.0 : std::stod(svg.substr(at + attr.size() + 2));
}

// A long legend name fits the canvas: train.svg's "R (mean of 300 episodes)" was cut at
// the right edge. Its text starts at x and runs at most 0.6 em (13 px) per character.
TEST(Plot, LinePlotLegendNamesFit) {
  const std::vector<std::string> names = {"R (mean of 300 episodes)", "a", std::string(70, 'w')};
  for (const std::string& name : names) {
    Series a{name, {0, 1, 2}, {1, 2, 3}, {}, {}};
    const std::string svg = line_plot_svg("training reward, navigate improved maddpg", "episode", "R", {a});
    expect_well_formed(svg);
    const double width = attr_after(svg, 0, "width");
    const std::size_t legend = svg.rfind("<text");
    ASSERT_NE(legend, std::string::npos);
    EXPECT_NE(svg.find(">" + name + "<", legend), std::string::npos);
    const double x = attr_after(svg, legend, "x");
    EXPECT_LE(x + 0.6 * 13.0 * static_cast<double>(name.size()), width) << name;
    EXPECT_GE(width, 760.0) << name;  // the plot area keeps its size
  }
}

TEST(Plot, LinePlotDegenerateInput) {
  expect_well_formed(line_plot_svg("empty", "x", "y", {}));
  expect_well_formed(line_plot_svg("flat", "x", "y", {Series{"c", {1, 1}, {3, 3}, {}, {}}}));
  Series bad{"bad", {1, 2}, {1}, {}, {}};
  EXPECT_THROW(line_plot_svg("t", "x", "y", {bad}), std::invalid_argument);
  EXPECT_THROW(write_line_plot_svg("/nonexistent/dir/x.svg", "t", "x", "y", {}),
               std::runtime_error);
}

}  // namespace
}  // namespace swarm::plot
