// swarm-report: turns the runs of scripts/reproduce.sh into docs/results.md and its SVG
// plots. Reads <runs>/<mission>_<algorithm>_s<seed>/{train.csv,eval.json} and
// <runs>/baseline_<mission>_<policy>.json; writes <out>/results.md and <out>/results/.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "swarm/plot/svg.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One training run: its per-episode columns by name.
struct Run {
  std::string mission, algorithm;
  int seed = 0;
  std::map<std::string, std::vector<double>> cols;
  json eval;
  int agents = 0;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

Run read_run(const fs::path& dir, const std::smatch& m) {
  Run r;
  r.mission = m[1];
  r.algorithm = m[2];
  r.seed = std::stoi(m[3]);
  std::ifstream in(dir / "train.csv");
  if (!in) throw std::runtime_error((dir / "train.csv").string() + ": cannot open");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  for (const auto& h : header) {
    if (h.rfind("reward_", 0) == 0) ++r.agents;
  }
  const std::string csv = (dir / "train.csv").string();
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto cells = split(rows[k]);
    const std::string where = csv + ":" + std::to_string(k + 2);
    if (cells.size() != header.size()) {
      // Only the last row can be cut short (a run stopped mid-write); anything else is damage.
      if (k + 1 == rows.size()) break;
      throw std::runtime_error(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    }
    for (std::size_t i = 0; i < header.size(); ++i) {
      try {
        r.cols[header[i]].push_back(std::stod(cells[i]));
      } catch (const std::exception&) {
        throw std::runtime_error(where + ": " + header[i] + ": not a number: '" + cells[i] + "'");
      }
    }
  }
  std::ifstream ev(dir / "eval.json");
  if (!ev) throw std::runtime_error((dir / "eval.json").string() + ": cannot open");
  r.eval = json::parse(ev);
  return r;
}

// Per-episode derived series of a run.
std::vector<double> column(const Run& r, const std::string& name) {
  const auto n = r.cols.at("episode").size();
  std::vector<double> out(n, 0.0);
  auto add = [&](const std::string& c, double w) {
    const auto& v = r.cols.at(c);
    for (std::size_t i = 0; i < n; ++i) out[i] += w * v[i];
  };
  if (name == "team_reward") {  // navigate: summed over UAVs
    for (int i = 0; i < r.agents; ++i) add("reward_" + std::to_string(i), 1.0);
  } else if (name == "pursuer_reward") {  // roundup: mean over pursuers (all but the last)
    for (int i = 0; i + 1 < r.agents; ++i) add("reward_" + std::to_string(i), 1.0 / (r.agents - 1));
  } else if (name == "target_reward") {
    add("reward_" + std::to_string(r.agents - 1), 1.0);
  } else {
    add(name, 1.0);
  }
  return out;
}

// Moving average over `window` episodes, sampled every `stride` episodes.
std::vector<double> smooth(const std::vector<double>& v, int window, int stride,
                           std::vector<double>* xs) {
  std::vector<double> out;
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (i >= static_cast<std::size_t>(window)) sum -= v[i - window];
    const std::size_t n = std::min<std::size_t>(i + 1, window);
    if ((i + 1) % stride == 0) {
      out.push_back(sum / n);
      if (xs) xs->push_back(static_cast<double>(i + 1));
    }
  }
  return out;
}

// Mean over seeds with a band from the lowest to the highest seed.
swarm::plot::Series over_seeds(const std::vector<const Run*>& runs, const std::string& col,
                               const std::string& name, int window, int stride) {
  swarm::plot::Series s;
  s.name = name;
  std::vector<std::vector<double>> curves;
  for (const Run* r : runs) {
    std::vector<double> xs;
    curves.push_back(smooth(column(*r, col), window, stride, &xs));
    if (xs.size() > s.x.size()) s.x = xs;
  }
  std::size_t len = s.x.size();
  for (const auto& c : curves) len = std::min(len, c.size());
  s.x.resize(len);
  for (std::size_t i = 0; i < len; ++i) {
    double sum = 0, lo = INFINITY, hi = -INFINITY;
    for (const auto& c : curves) {
      sum += c[i];
      lo = std::min(lo, c[i]);
      hi = std::max(hi, c[i]);
    }
    s.mean.push_back(sum / curves.size());
    if (curves.size() > 1) {
      s.lo.push_back(lo);
      s.hi.push_back(hi);
    }
  }
  return s;
}

double eval_mean(const json& e, const std::string& key) {
  if (!e.contains(key)) return NAN;
  const json& v = e.at(key);
  if (v.is_number()) return v.get<double>();
  if (v.is_object() && v.contains("mean")) return v.at("mean").get<double>();
  return NAN;
}

std::string fmt(double x, int prec = 2) {
  if (!std::isfinite(x)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

// Mean over seeds and the sample sd across seeds of an eval figure.
std::pair<double, double> across(const std::vector<const Run*>& runs, const std::string& key) {
  std::vector<double> xs;
  for (const Run* r : runs) xs.push_back(eval_mean(r->eval, key));
  double m = 0;
  for (double x : xs) m += x;
  m /= xs.size();
  double v = 0;
  for (double x : xs) v += (x - m) * (x - m);
  return {m, xs.size() > 1 ? std::sqrt(v / (xs.size() - 1)) : 0.0};
}

// Episodes until the smoothed curve first covers 90% of its way from start to end.
double episodes_to_90(const swarm::plot::Series& s) {
  if (s.mean.size() < 2) return NAN;
  const double a = s.mean.front(), b = s.mean.back();
  for (std::size_t i = 0; i < s.mean.size(); ++i) {
    if ((b - a) * (s.mean[i] - (a + 0.9 * (b - a))) >= 0) return s.x[i];
  }
  return NAN;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-report: docs/results.md and plots from the runs of scripts/reproduce.sh"};
  std::string runs_dir, out_dir;
  int episodes = 0;
  std::string notes;
  app.add_option("--runs", runs_dir, "folder with <mission>_<algorithm>_s<seed>/ runs")->required();
  app.add_option("--out", out_dir, "folder that receives results.md and results/")->required();
  app.add_option("--episodes", episodes, "training episodes per run (for the text)");
  app.add_option("--notes", notes, "hand-written Markdown appended to results.md")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  try {
    std::vector<Run> runs;
    const std::regex name_re("(navigate|roundup)_([a-z]+)_s([0-9]+)");
    std::vector<fs::path> dirs;
    for (const auto& entry : fs::directory_iterator(runs_dir)) dirs.push_back(entry.path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& d : dirs) {
      const std::string name = d.filename().string();
      std::smatch m;
      if (fs::is_directory(d) && std::regex_match(name, m, name_re) && fs::exists(d / "eval.json")) {
        runs.push_back(read_run(d, m));
      }
    }
    if (runs.empty()) throw std::runtime_error(runs_dir + ": no finished runs");
    auto group = [&](const std::string& mission, const std::string& algo) {
      std::vector<const Run*> g;
      for (const auto& r : runs) {
        if (r.mission == mission && r.algorithm == algo) g.push_back(&r);
      }
      return g;
    };
    auto baseline = [&](const std::string& mission, const std::string& policy) {
      std::ifstream in(fs::path(runs_dir) / ("baseline_" + mission + "_" + policy + ".json"));
      return in ? json::parse(in) : json();
    };

    const fs::path out(out_dir);
    const fs::path fig = out / "results";
    fs::create_directories(fig);
    const int ep = static_cast<int>(runs.front().cols.at("episode").size());
    const int window = std::max(1, ep / 60);
    const int stride = std::max(1, ep / 300);
    const std::vector<std::string> algos = {"maddpg", "improved"};
    // Short names: the legend of a plot has room for about 18 characters.
    const std::map<std::string, std::string> label = {{"maddpg", "MADDPG"},
                                                      {"improved", "improved"}};
    auto curves = [&](const std::string& mission, const std::string& col, const std::string& suffix) {
      std::vector<swarm::plot::Series> ss;
      for (const auto& a : algos) {
        auto g = group(mission, a);
        if (!g.empty()) ss.push_back(over_seeds(g, col, label.at(a) + suffix, window, stride));
      }
      return ss;
    };
    const std::string xl = "episode";
    const std::string sm;  // the smoothing is said in results.md, titles stay short
    swarm::plot::write_line_plot_svg((fig / "navigate_reward.svg").string(),
                                     "Navigate: training reward, summed over UAVs" + sm,
                                     xl, "reward (each algorithm's own scheme)",
                                     curves("navigate", "team_reward", ""));
    const auto nav_R = curves("navigate", "R", "");
    swarm::plot::write_line_plot_svg((fig / "navigate_R.svg").string(),
                                     "Navigate: literature-scale return R" + sm, xl, "R",
                                     nav_R);
    swarm::plot::write_line_plot_svg((fig / "roundup_pursuers.svg").string(),
                                     "Roundup: pursuer reward (mean over pursuers)" + sm,
                                     xl, "reward", curves("roundup", "pursuer_reward", ""));
    swarm::plot::write_line_plot_svg((fig / "roundup_target.svg").string(),
                                     "Roundup: target reward" + sm, xl, "reward",
                                     curves("roundup", "target_reward", ""));
    {
      std::vector<swarm::plot::Series> ss = curves("roundup", "pursuer_reward", ": pursuers");
      for (auto& s : curves("roundup", "target_reward", ": target")) ss.push_back(s);
      swarm::plot::write_line_plot_svg((fig / "roundup_target_vs_pursuers.svg").string(),
                                       "Roundup: target versus pursuers" + sm, xl, "reward", ss);
    }
    for (const std::string m : {"navigate", "roundup"}) {
      swarm::plot::write_line_plot_svg((fig / ("collisions_" + m + ".svg")).string(),
                                       m + ": UAV-UAV collisions per episode (training)", xl,
                                       "overlapping pairs summed over 25 steps",
                                       curves(m, "uav_collisions", ""));
    }
    swarm::plot::write_line_plot_svg((fig / "roundup_captures.svg").string(),
                                     "Roundup: captures per episode (training)" + sm, xl,
                                     "captures", curves("roundup", "captures", ""));

    std::ostringstream md;
    md << "# Results\n\nGenerated by `swarm-report` from the runs of `scripts/reproduce.sh` "
       << "(training configs in `config/train/`). Do not edit by hand: rerun the script.\n\n";
    md << "Each run trains for " << (episodes ? episodes : ep) << " episodes of 25 steps; seeds: ";
    {
      std::vector<int> seeds;
      for (const auto& r : runs) seeds.push_back(r.seed);
      std::sort(seeds.begin(), seeds.end());
      seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
      for (std::size_t i = 0; i < seeds.size(); ++i) md << (i ? ", " : "") << seeds[i];
    }
    const int eval_eps = runs.front().eval.value("episodes", 0);
    md << ". Every policy is evaluated on the same " << eval_eps
       << " episodes (deterministic actors, no noise). Tables give the mean over seeds "
          "± the standard deviation across seeds; baselines give the mean ± 95% CI over episodes. "
          "Curves are moving means over " << window << " training episodes (with exploration noise); "
          "the band spans the lowest to the highest seed.\n\n";

    std::map<std::string, std::map<std::string, std::pair<double, double>>> fig_of;
    for (const std::string mission : {"navigate", "roundup"}) {
      md << "## " << (mission == "navigate" ? "Navigate (cooperative navigation)" : "Roundup (round-up confrontation)")
         << "\n\n";
      const bool nav = mission == "navigate";
      md << "| policy | R | UAV-UAV collisions / episode | "
         << (nav ? "landmarks occupied (last step) | success rate |"
                 : "captures / episode | first capture step | obstacle contacts / episode |")
         << "\n|---|---|---|---|---|" << (nav ? "" : "---|") << "\n";
      auto row_keys = nav ? std::vector<std::string>{"collisions", "landmarks_occupied", "success_rate"}
                          : std::vector<std::string>{"collisions", "captures", "first_capture_step", "obstacle_contacts"};
      for (const auto& a : algos) {
        const auto g = group(mission, a);
        if (g.empty()) continue;
        const auto R = across(g, "R");
        fig_of[mission][a + ".R"] = R;
        md << "| " << (a == "improved" ? "improved MADDPG" : "MADDPG") << " (" << g.size() << (g.size() == 1 ? " seed) | " : " seeds) | ") << fmt(R.first, 1) << " ± "
           << fmt(R.second, 1);
        for (const auto& k : row_keys) {
          const auto v = across(g, k);
          fig_of[mission][a + "." + k] = v;
          md << " | " << fmt(v.first) << " ± " << fmt(v.second);
        }
        md << " |\n";
      }
      for (const std::string policy : {"random", "noop", "oracle"}) {
        const json b = baseline(mission, policy);
        if (b.is_null()) continue;
        md << "| " << policy << " | " << fmt(eval_mean(b, "R"), 1) << " ± "
           << fmt(b.at("R").value("ci95", NAN), 1);
        for (const auto& k : row_keys) md << " | " << fmt(eval_mean(b, k));
        md << " |\n";
        fig_of[mission][policy + ".R"] = {eval_mean(b, "R"), 0};
      }
      md << "\nPer seed (R; collisions):";
      for (const auto& a : algos) {
        for (const Run* r : group(mission, a)) {
          md << " " << a << " s" << r->seed << ": " << fmt(eval_mean(r->eval, "R"), 1) << "; "
             << fmt(eval_mean(r->eval, "collisions"));
        }
      }
      md << ".\n\n";
      if (nav) {
        md << "![training reward](results/navigate_reward.svg)\n\n"
           << "![literature-scale return](results/navigate_R.svg)\n\n";
      } else {
        md << "![pursuers](results/roundup_pursuers.svg)\n\n![target](results/roundup_target.svg)\n\n"
           << "![target vs pursuers](results/roundup_target_vs_pursuers.svg)\n\n"
           << "![captures](results/roundup_captures.svg)\n\n";
      }
    }
    md << "## Collisions (the paper's Fig. 11)\n\n![navigate collisions](results/collisions_navigate.svg)\n\n"
       << "![roundup collisions](results/collisions_roundup.svg)\n\n";

    // The paper's claims and the issue's targets, checked against the figures above.
    md << "## Which claims hold here\n\n";
    auto verdict = [](bool ok) { return ok ? "**holds**" : "**does not hold**"; };
    auto have = [&](const std::string& m, const std::string& k) { return fig_of[m].count(k) > 0; };
    if (have("navigate", "improved.R")) {
      const double r = fig_of["navigate"]["improved.R"].first;
      md << "- Navigate, improved MADDPG reaches R >= -125 (EPyMARL's MADDPG about -133, MAPPO "
            "about -120, random about -230): " << verdict(r >= -125) << " (R = " << fmt(r, 1) << ").\n";
    }
    if (have("navigate", "improved.collisions") && have("navigate", "maddpg.collisions")) {
      const double ci = fig_of["navigate"]["improved.collisions"].first;
      const double cm = fig_of["navigate"]["maddpg.collisions"].first;
      md << "- Navigate, improved MADDPG has at most half of MADDPG's UAV-UAV collisions: "
         << verdict(ci <= 0.5 * cm) << " (" << fmt(ci) << " versus " << fmt(cm) << " per episode).\n";
    }
    if (have("roundup", "improved.captures") && have("roundup", "maddpg.captures")) {
      const double ci = fig_of["roundup"]["improved.captures"].first;
      const double cm = fig_of["roundup"]["maddpg.captures"].first;
      md << "- Roundup, improved MADDPG captures more often than MADDPG: " << verdict(ci > cm) << " ("
         << fmt(ci) << " versus " << fmt(cm) << " captures per episode).\n";
      const double ki = fig_of["roundup"]["improved.collisions"].first;
      const double km = fig_of["roundup"]["maddpg.collisions"].first;
      md << "- Roundup, improved MADDPG has fewer internal (pursuer-pursuer) collisions: "
         << verdict(ki < km) << " (" << fmt(ki) << " versus " << fmt(km) << " per episode).\n";
    }
    if (nav_R.size() == 2) {
      const double em = episodes_to_90(nav_R[0]), ei = episodes_to_90(nav_R[1]);
      md << "- \"The learning efficiency is obviously improved\" (navigate, episodes until the "
            "smoothed R covers 90% of its rise): " << verdict(ei < em) << " (improved " << fmt(ei, 0)
         << ", MADDPG " << fmt(em, 0) << " episodes).\n";
    }
    md << "\nThe paper's absolute reward values (e.g. \"close to 30\" in its Fig. 5) depend on its "
          "reward constants and are not comparable with R; compare R with the literature numbers "
          "and the baselines above.\n";

    if (!notes.empty()) {
      std::ifstream in(notes);
      md << "\n" << in.rdbuf();
    }
    const fs::path md_path = out / "results.md";
    std::ofstream(md_path) << md.str();
    std::cout << "wrote " << md_path.string() << " and " << fig.string() << "/*.svg\n";
  } catch (const std::exception& e) {
    std::cerr << "swarm-report: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
