// SVG writers. Coordinates are formatted with two decimals of a pixel; every number is
// checked finite first, so a figure never contains "nan".
#include "swarm/plot/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace swarm::plot {
namespace {

// Colour-blind-safe palette (Okabe-Ito), cycled for agents and series.
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#CC79A7", "#E69F00",
                                    "#56B4E9", "#F0E442", "#000000"};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];
constexpr const char* kTargetColour = "#009E73";

// Trajectory canvas: the arena square, then a legend column to its right, px.
constexpr double kArenaHalf = 1.5;  // m
constexpr double kArenaPx = 600.0;
constexpr double kMargin = 40.0;
constexpr double kLegendPx = 190.0;

// Line plot canvas, px.
constexpr double kPlotW = 760.0;
constexpr double kPlotH = 460.0;
constexpr double kLeft = 80.0;
constexpr double kRight = 190.0;  // room for the legend, at least
constexpr double kLegendText = 44.0;  // legend: from the plot's edge to a name, px
// The widest a character of the 13 px sans-serif legend runs (a capital M is about 0.83 em;
// names are mostly lower case and digits, about 0.55 em): room for a name of n bytes.
constexpr double kLegendCharPx = 0.65 * 13.0;
constexpr double kTop = 50.0;
constexpr double kBottom = 60.0;

std::string num(double x) {
  if (!std::isfinite(x)) x = 0.0;  // callers filter; this only guards the text
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot create");
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

void open_svg(std::ostringstream& os, double w, double h) {
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w) << "\" height=\"" << num(h)
     << "\" viewBox=\"0 0 " << num(w) << " " << num(h)
     << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
     << "<rect x=\"0\" y=\"0\" width=\"" << num(w) << "\" height=\"" << num(h)
     << "\" fill=\"white\"/>\n";
}

void text(std::ostringstream& os, double x, double y, const std::string& s,
          const char* anchor = "start", const char* extra = "") {
  os << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" text-anchor=\"" << anchor << "\""
     << extra << ">" << escape(s) << "</text>\n";
}

// Ticks at 1, 2 or 5 times a power of ten, about `target` of them over [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target) {
  const double span = hi - lo;
  const double raw = span / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) {
    ticks.push_back(std::fabs(t) < 1e-12 * span ? 0.0 : t);
  }
  return ticks;
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::string trajectory_svg(const world::MissionParams& params,
                           const std::vector<world::Vec2>& fixed,
                           const std::vector<std::vector<world::Vec2>>& paths,
                           const std::vector<world::Role>& roles, const std::string& title,
                           const std::vector<Mark>& marks, const Coverage* coverage) {
  // The arena: 1.5 times the spawn square's half-width, at least 1.5 m (MPE's 1 m square);
  // a larger world (navigate30.yaml, navigate100.yaml) is drawn whole at a smaller scale.
  const double spawn = std::max({1.0, params.agent_spawn,
                                 params.mission == world::Mission::kNavigate ? params.landmark_spawn
                                                                             : params.obstacle_spawn});
  const double half = kArenaHalf * spawn;
  const double scale = kArenaPx / (2.0 * half);  // px per m
  const double top = title.empty() ? kMargin : kMargin + 10.0;
  auto px = [&](world::Vec2 p) { return kMargin + (p.x + half) * scale; };
  auto py = [&](world::Vec2 p) { return top + (half - p.y) * scale; };  // y up
  auto colour = [&](std::size_t i) {
    const world::Role r = i < roles.size() ? roles[i] : world::Role::kUav;
    return r == world::Role::kTarget ? kTargetColour : kPalette[i % kPaletteSize];
  };
  const bool navigate = params.mission == world::Mission::kNavigate;

  std::ostringstream os;
  open_svg(os, 2 * kMargin + kArenaPx + kLegendPx, top + kArenaPx + kMargin);
  if (!title.empty()) text(os, kMargin + kArenaPx / 2, 28, title, "middle", " font-size=\"16\"");
  // Arena frame, a grid (0.5 m for MPE's square, coarser for a larger one), and the spawn
  // square dashed.
  os << "<rect x=\"" << num(kMargin) << "\" y=\"" << num(top) << "\" width=\"" << num(kArenaPx)
     << "\" height=\"" << num(kArenaPx) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const double grid = 0.5 * std::ceil(spawn);
  const double grid_end = grid * std::floor(spawn / grid + 1e-9);
  for (double g = -grid_end; g <= grid_end + 1e-9; g += grid) {
    const double gx = px({g, 0}), gy = py({0, g});
    os << "<line x1=\"" << num(gx) << "\" y1=\"" << num(top) << "\" x2=\"" << num(gx) << "\" y2=\""
       << num(top + kArenaPx) << "\" stroke=\"#eee\"/>\n";
    os << "<line x1=\"" << num(kMargin) << "\" y1=\"" << num(gy) << "\" x2=\""
       << num(kMargin + kArenaPx) << "\" y2=\"" << num(gy) << "\" stroke=\"#eee\"/>\n";
    text(os, gx, top + kArenaPx + 16, tick_label(g), "middle", " font-size=\"11\"");
    text(os, kMargin - 6, gy + 4, tick_label(g), "end", " font-size=\"11\"");
  }
  os << "<rect x=\"" << num(px({-spawn, spawn})) << "\" y=\"" << num(py({-spawn, spawn})) << "\" width=\""
     << num(2 * spawn * scale) << "\" height=\"" << num(2 * spawn * scale)
     << "\" fill=\"none\" stroke=\"#bbb\" stroke-dasharray=\"4 4\"/>\n";

  if (coverage != nullptr) {
    bool ok = !coverage->area.empty();
    for (const world::Vec2& v : coverage->area) ok = ok && world::finite(v);
    if (ok) {
      os << "<polygon points=\"";
      for (std::size_t k = 0; k < coverage->area.size(); ++k) {
        os << (k ? " " : "") << num(px(coverage->area[k])) << "," << num(py(coverage->area[k]));
      }
      os << "\" fill=\"#009E73\" fill-opacity=\"0.08\" stroke=\"#009E73\" stroke-width=\"2\"/>\n";
    }
    const double r = std::isfinite(coverage->radius) ? coverage->radius * scale : 0.0;
    for (const world::Vec2& q : coverage->planned) {
      if (!world::finite(q)) continue;
      os << "<circle cx=\"" << num(px(q)) << "\" cy=\"" << num(py(q)) << "\" r=\"" << num(r)
         << "\" fill=\"none\" stroke=\"#009E73\" stroke-dasharray=\"6 4\"/>\n";
    }
    for (std::size_t i = 0; i < coverage->footprints.size(); ++i) {
      const world::Vec2 q = coverage->footprints[i];
      if (!world::finite(q)) continue;
      os << "<circle cx=\"" << num(px(q)) << "\" cy=\"" << num(py(q)) << "\" r=\"" << num(r)
         << "\" fill=\"" << colour(i) << "\" fill-opacity=\"0.12\" stroke=\"" << colour(i)
         << "\"/>\n";
    }
  }

  for (const world::Vec2& f : fixed) {
    if (!world::finite(f)) continue;
    if (navigate) {
      os << "<circle cx=\"" << num(px(f)) << "\" cy=\"" << num(py(f)) << "\" r=\""
         << num(params.occupy_radius * scale)
         << "\" fill=\"none\" stroke=\"#333\" stroke-dasharray=\"3 3\"/>\n";
      os << "<circle cx=\"" << num(px(f)) << "\" cy=\"" << num(py(f)) << "\" r=\""
         << num(std::max(params.landmark_size * scale, 3.0)) << "\" fill=\"#333\"/>\n";
    } else {
      os << "<circle cx=\"" << num(px(f)) << "\" cy=\"" << num(py(f)) << "\" r=\""
         << num(params.obstacle_size * scale) << "\" fill=\"#999\" fill-opacity=\"0.6\""
         << " stroke=\"#555\"/>\n";
    }
  }

  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::vector<world::Vec2> pts;
    for (const world::Vec2& q : paths[i]) {
      if (world::finite(q)) pts.push_back(q);
    }
    const char* c = colour(i);
    os << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"2\" points=\"";
    for (std::size_t k = 0; k < pts.size(); ++k) {
      os << (k ? " " : "") << num(px(pts[k])) << "," << num(py(pts[k]));
    }
    os << "\"/>\n";
    if (pts.empty()) continue;
    const double size =
        world::kind_of(params,
                       static_cast<int>(i) < world::num_agents(params) ? static_cast<int>(i) : 0)
            .size;
    os << "<circle cx=\"" << num(px(pts.front())) << "\" cy=\"" << num(py(pts.front()))
       << "\" r=\"5\" fill=\"white\" stroke=\"" << c << "\" stroke-width=\"2\"/>\n";
    os << "<circle cx=\"" << num(px(pts.back())) << "\" cy=\"" << num(py(pts.back())) << "\" r=\""
       << num(size * scale) << "\" fill=\"" << c << "\" fill-opacity=\"0.35\""
       << " stroke=\"" << c << "\"/>\n";
  }

  bool kinds[3] = {false, false, false};
  auto draw_mark = [&os](Mark::Kind kind, double x, double y) {
    switch (kind) {
      case Mark::kCapture:
        os << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y)
           << "\" r=\"9\" fill=\"none\" stroke=\"#C00\" stroke-width=\"2\"/>\n";
        break;
      case Mark::kAbort:
        os << "<path d=\"M" << num(x - 7) << "," << num(y - 7) << "L" << num(x + 7) << ","
           << num(y + 7) << "M" << num(x - 7) << "," << num(y + 7) << "L" << num(x + 7) << ","
           << num(y - 7) << "\" stroke=\"#C00\" stroke-width=\"3\"/>\n";
        break;
      case Mark::kPlace:
        os << "<path d=\"M" << num(x) << "," << num(y - 8) << "L" << num(x + 8) << "," << num(y)
           << "L" << num(x) << "," << num(y + 8) << "L" << num(x - 8) << "," << num(y)
           << "Z\" fill=\"none\" stroke=\"#7B3294\" stroke-width=\"2\"/>\n";
        break;
    }
  };
  for (const Mark& m : marks) {
    if (!world::finite(m.at)) continue;
    kinds[m.kind] = true;
    draw_mark(m.kind, px(m.at), py(m.at));
    if (!m.label.empty()) text(os, px(m.at) + 10, py(m.at) - 8, m.label, "start", " font-size=\"11\"");
  }

  // Legend.
  double lx = 2 * kMargin + kArenaPx - 10;
  double ly = top + 10;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const world::Role r = i < roles.size() ? roles[i] : world::Role::kUav;
    os << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 24)
       << "\" y2=\"" << num(ly) << "\" stroke=\"" << colour(i) << "\" stroke-width=\"3\"/>\n";
    text(os, lx + 30, ly + 4, "agent " + std::to_string(i) + " (" + world::to_string(r) + ")");
    ly += 20;
  }
  ly += 6;
  // A legend row: a circle of radius `r` px with the attributes `style`, then its label.
  auto legend_circle = [&](const char* r, const char* style, const std::string& label) {
    os << "<circle cx=\"" << num(lx + 12) << "\" cy=\"" << num(ly) << "\" r=\"" << r << "\" "
       << style << "/>\n";
    text(os, lx + 30, ly + 4, label);
    ly += 20;
  };
  legend_circle("5", "fill=\"white\" stroke=\"#444\" stroke-width=\"2\"", "start");
  legend_circle("6", "fill=\"#444\" fill-opacity=\"0.35\" stroke=\"#444\"", "end (true size)");
  if (navigate) {
    legend_circle("3", "fill=\"#333\"", "landmark");
  } else {
    legend_circle("7", "fill=\"#999\" fill-opacity=\"0.6\" stroke=\"#555\"", "obstacle");
  }
  const char* mark_names[3] = {"capture", "operator abort", "replaced place"};
  for (int k = 0; k < 3; ++k) {
    if (!kinds[k]) continue;
    draw_mark(static_cast<Mark::Kind>(k), lx + 12, ly);
    text(os, lx + 30, ly + 4, mark_names[k]);
    ly += 20;
  }
  if (coverage != nullptr) {
    os << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly - 6) << "\" width=\"24\" height=\"12\""
       << " fill=\"#009E73\" fill-opacity=\"0.08\" stroke=\"#009E73\" stroke-width=\"2\"/>\n";
    text(os, lx + 30, ly + 4, "area");
    ly += 20;
    legend_circle("7", "fill=\"#444\" fill-opacity=\"0.12\" stroke=\"#444\"",
                  "footprint at the end");
    legend_circle("7", "fill=\"none\" stroke=\"#009E73\" stroke-dasharray=\"3 2\"",
                  "planned footprint");
    if (!coverage->note.empty()) {
      text(os, lx, ly + 4, coverage->note, "start", " font-size=\"11\"");
      ly += 20;
    }
  }
  text(os, lx, ly + 4, "grid 0.5 m; dashed: spawn", "start", " font-size=\"11\"");
  os << "</svg>\n";
  return os.str();
}

void write_trajectory_svg(const std::string& path, const world::MissionParams& params,
                          const std::vector<world::Vec2>& fixed,
                          const std::vector<std::vector<world::Vec2>>& paths,
                          const std::vector<world::Role>& roles, const std::string& title,
                          const std::vector<Mark>& marks, const Coverage* coverage) {
  write_file(path, trajectory_svg(params, fixed, paths, roles, title, marks, coverage));
}

std::string line_plot_svg(const std::string& title, const std::string& xlabel,
                          const std::string& ylabel, const std::vector<Series>& series) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : series) {
    const std::size_t n = s.x.size();
    if (s.mean.size() != n || (!s.lo.empty() && s.lo.size() != n) ||
        (!s.hi.empty() && s.hi.size() != n) || s.lo.empty() != s.hi.empty()) {
      throw std::invalid_argument("line_plot_svg: series '" + s.name +
                                  "' has vectors of different lengths");
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(s.x[k])) continue;
      for (const std::vector<double>* v : {&s.mean, &s.lo, &s.hi}) {
        if (v->empty() || !std::isfinite((*v)[k])) continue;
        x0 = std::min(x0, s.x[k]);
        x1 = std::max(x1, s.x[k]);
        y0 = std::min(y0, (*v)[k]);
        y1 = std::max(y1, (*v)[k]);
      }
    }
  }
  if (!(x0 <= x1)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // nothing finite to draw
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  // The legend column grows with the longest name; the plot keeps its size, so the canvas
  // grows instead of a long name ("R (mean of 300 episodes)") running off its edge.
  double right = kRight;
  for (const Series& s : series) {
    right = std::max(right, kLegendText + kLegendCharPx * static_cast<double>(s.name.size()) + 10.0);
  }
  const double w = kPlotW - kLeft - kRight;
  const double h = kPlotH - kTop - kBottom;
  const double canvas_w = kLeft + w + right;
  auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * w; };
  auto py = [&](double y) { return kTop + (y1 - y) / (y1 - y0) * h; };

  std::ostringstream os;
  open_svg(os, canvas_w, kPlotH);
  text(os, kLeft + w / 2, 28, title, "middle", " font-size=\"16\"");
  for (double t : nice_ticks(x0, x1, 6)) {
    os << "<line x1=\"" << num(px(t)) << "\" y1=\"" << num(kTop) << "\" x2=\"" << num(px(t))
       << "\" y2=\"" << num(kTop + h) << "\" stroke=\"#eee\"/>\n";
    text(os, px(t), kTop + h + 18, tick_label(t), "middle", " font-size=\"11\"");
  }
  for (double t : nice_ticks(y0, y1, 6)) {
    os << "<line x1=\"" << num(kLeft) << "\" y1=\"" << num(py(t)) << "\" x2=\"" << num(kLeft + w)
       << "\" y2=\"" << num(py(t)) << "\" stroke=\"#eee\"/>\n";
    text(os, kLeft - 6, py(t) + 4, tick_label(t), "end", " font-size=\"11\"");
  }
  os << "<rect x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\"" << num(w)
     << "\" height=\"" << num(h) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  text(os, kLeft + w / 2, kPlotH - 18, xlabel, "middle");
  const std::string rot = " transform=\"rotate(-90 18 " + num(kTop + h / 2) + ")\"";
  text(os, 18, kTop + h / 2, ylabel, "middle", rot.c_str());

  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const char* c = kPalette[i % kPaletteSize];
    if (!s.lo.empty()) {
      std::vector<std::size_t> ok;
      for (std::size_t k = 0; k < s.x.size(); ++k) {
        if (std::isfinite(s.x[k]) && std::isfinite(s.lo[k]) && std::isfinite(s.hi[k])) {
          ok.push_back(k);
        }
      }
      if (!ok.empty()) {
        os << "<polygon fill=\"" << c << "\" fill-opacity=\"0.2\" stroke=\"none\" points=\"";
        for (std::size_t k : ok) os << num(px(s.x[k])) << "," << num(py(s.hi[k])) << " ";
        for (auto it = ok.rbegin(); it != ok.rend(); ++it) {
          os << num(px(s.x[*it])) << "," << num(py(s.lo[*it])) << (it + 1 == ok.rend() ? "" : " ");
        }
        os << "\"/>\n";
      }
    }
    os << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"2\" points=\"";
    bool first = true;
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.mean[k])) continue;
      os << (first ? "" : " ") << num(px(s.x[k])) << "," << num(py(s.mean[k]));
      first = false;
    }
    os << "\"/>\n";
    const double ly = kTop + 10 + 20.0 * static_cast<double>(i);
    const double lx = kLeft + w + 14;
    os << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 24)
       << "\" y2=\"" << num(ly) << "\" stroke=\"" << c << "\" stroke-width=\"3\"/>\n";
    text(os, lx + kLegendText - 14, ly + 4, s.name);
  }
  os << "</svg>\n";
  return os.str();
}

void write_line_plot_svg(const std::string& path, const std::string& title,
                         const std::string& xlabel, const std::string& ylabel,
                         const std::vector<Series>& series) {
  write_file(path, line_plot_svg(title, xlabel, ylabel, series));
}

}  // namespace swarm::plot
