#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "swarm/trainer/config.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace swarm::report {

std::string label(const std::string& variant) {
  if (variant == "maddpg") return "MADDPG";
  if (variant == "improved") return "improved (paper)";
  if (variant == "alloc") return "improved (alloc)";
  if (variant == "alloc30") return "improved (alloc, 0.3 m)";
  return variant;
}

Report::Report(Options o) : opt_(std::move(o)) {}

void Report::load() {
  // <mission>_<variant>, or <mission>_<variant>:SEEDS (comma-separated) for a variant with
  // seeds of its own (navigate6: seed 1 only).
  const std::regex re("(navigate6|navigate|roundup)_([a-z0-9]+)(:([0-9]+(,[0-9]+)*))?");
  for (auto& v : opt_.variants) {
    std::smatch m;
    if (!std::regex_match(v, m, re))
      throw std::runtime_error("--variants: '" + v + "' is not <navigate|navigate6|roundup>_<variant>[:SEEDS]");
    std::vector<int> seeds = opt_.seeds;
    if (m[4].matched) {
      seeds.clear();
      std::stringstream ss(m[4].str());
      for (std::string x; std::getline(ss, x, ',');) seeds.push_back(std::stoi(x));
      own_seeds_[m[1].str() + "_" + m[2].str()] = seeds;
    }
    const std::string mission = m[1], variant = m[2];
    v = mission + "_" + variant;
    for (int seed : seeds) {
      const fs::path dir = opt_.runs / (v + "_s" + std::to_string(seed));
      if (!fs::exists(dir / "eval.json")) {
        if (!opt_.allow_missing)
          throw std::runtime_error(dir.string() + ": missing run (no eval.json); expected by --variants and --seeds");
        missing_.push_back(dir.filename().string());
        continue;
      }
      runs_.push_back(read_run(dir, mission, variant, seed));
    }
  }
  if (runs_.empty()) throw std::runtime_error(opt_.runs.string() + ": no finished runs");
  if (!opt_.experiments.empty()) {
    std::vector<fs::path> dirs;
    for (const auto& e : fs::directory_iterator(opt_.experiments)) {
      // The 3-UAV experiments only: Fig. 11's collisions of 6 UAVs are on another scale.
      const bool six = e.path().filename().string().rfind("navigate6_", 0) == 0;
      if (fs::exists(e.path() / "eval.json") && !six) dirs.push_back(e.path());
    }
    std::sort(dirs.begin(), dirs.end());
    for (const auto& d : dirs) experiment_runs_.push_back(read_run(d, "navigate", d.filename().string(), 1));
  }
  const int ep = runs_.front().episodes();
  window_ = std::max(1, ep / 60);
}

std::vector<const Run*> Report::group(const std::string& mission, const std::string& variant) const {
  std::vector<const Run*> g;
  for (const auto& r : runs_) {
    if (r.mission == mission && r.variant == variant) g.push_back(&r);
  }
  return g;
}

bool Report::has_runs(const std::string& mission) const {
  return std::any_of(runs_.begin(), runs_.end(), [&](const Run& r) { return r.mission == mission; });
}

std::vector<std::string> Report::variants_of(const std::string& mission) const {
  std::vector<std::string> out;
  for (const auto& v : opt_.variants) {
    if (v.rfind(mission + "_", 0) == 0) out.push_back(v.substr(mission.size() + 1));
  }
  return out;
}

json Report::baseline(const std::string& mission, const std::string& policy) const {
  const fs::path p = opt_.runs / ("baseline_" + mission + "_" + policy + ".json");
  if (opt_.allow_missing && !fs::exists(p)) return json::object();  // its figures print as missing
  return read_json(p);
}

void Report::record(const std::string& name, double value, int prec) { figures_[name] = fmt(value, prec); }

std::string Report::cell(const Across& a, int prec, bool ci) const {
  if (a.n == 0) return "missing";
  if (a.n == 1) return fmt(a.mean, prec);
  return fmt(a.mean, prec) + " ± " + fmt(ci ? a.ci95 : a.sd, prec);
}

void Report::plots() {
  const fs::path fig = opt_.out / "results";
  fs::create_directories(fig);
  const int ep = runs_.front().episodes();
  const int stride = std::max(1, ep / 300);
  const int steps = steps_per_episode();
  auto curves = [&](const std::string& mission, const std::string& col, const std::string& suffix) {
    std::vector<plot::Series> ss;
    for (const auto& v : variants_of(mission)) {
      const auto g = group(mission, v);
      if (!g.empty()) ss.push_back(over_seeds(g, col, label(v) + suffix, window_, stride));
    }
    return ss;
  };
  auto line = [&](const std::string& file, const std::string& title, const std::string& y,
                  const std::vector<plot::Series>& ss) {
    plot::write_line_plot_svg((fig / file).string(), title, "episode", y, ss);
  };
  line("navigate_reward.svg", "Navigate: training reward, summed over UAVs", "reward (each variant's own scheme)",
       curves("navigate", "team_reward", ""));
  const auto nav_R = curves("navigate", "R", "");
  line("navigate_R.svg", "Navigate: literature-scale return R", "R", nav_R);
  line("roundup_pursuers.svg", "Roundup: pursuer reward (mean over pursuers)", "reward",
       curves("roundup", "pursuer_reward", ""));
  line("roundup_target.svg", "Roundup: target reward", "reward", curves("roundup", "target_reward", ""));
  std::vector<plot::Series> tvp = curves("roundup", "pursuer_reward", ": pursuers");
  for (auto& s : curves("roundup", "target_reward", ": target")) tvp.push_back(s);
  line("roundup_target_vs_pursuers.svg", "Roundup: target versus pursuers", "reward", tvp);
  for (const std::string m : {"navigate", "roundup", "navigate6"}) {
    if (m == "navigate6" && !has_runs(m)) continue;
    line("collisions_" + m + ".svg", m + ": UAV-UAV collisions per episode (training)",
         "overlapping pairs summed over the " + std::to_string(steps) + " steps", curves(m, "uav_collisions", ""));
  }
  if (has_runs("navigate6"))
    line("navigate6_R.svg", "Navigate with 6 UAVs: literature-scale return R", "R", curves("navigate6", "R", ""));
  // Fig. 11 for the experiments too (one seed each), from their committed training logs.
  std::vector<plot::Series> ex;
  for (const Run& r : experiment_runs_) ex.push_back(over_seeds({&r}, "uav_collisions", r.variant, window_, stride));
  if (!ex.empty())
    line("collisions_experiments.svg", "navigate experiments: UAV-UAV collisions per episode (training)",
         "overlapping pairs summed over the " + std::to_string(steps) + " steps", ex);
  line("roundup_captures.svg", "Roundup: captures per episode (training)", "captures",
       curves("roundup", "captures", ""));
  // "The learning efficiency is obviously improved": episodes to 90% of the R rise.
  const auto vs = variants_of("navigate");
  for (std::size_t i = 0; i < nav_R.size() && i < vs.size(); ++i) {
    record("navigate." + vs[i] + ".episodes_to_90", episodes_to_90(nav_R[i]), 0);
  }
}

// Steps per episode: from the evaluations (episode_length), or for runs evaluated before the
// JSON carried it, from the training config they were made with; all runs must agree.
int Report::steps_per_episode() const {
  int steps = 0;
  for (const auto& r : runs_) {
    const fs::path cfg = opt_.configs / (r.mission + "_" + r.variant + ".yaml");
    int s = static_cast<int>(eval_value(r.evals.at("eval"), "episode_length").value_or(0));
    if (s <= 0) s = trainer::load_train_config(cfg.string()).params.episode_length;
    if (steps != 0 && s != steps)
      throw std::runtime_error(r.name() + ": " + std::to_string(s) + " steps per episode, other runs " +
                               std::to_string(steps));
    steps = s;
  }
  return steps;
}

void Report::header() {
  md_ << "# Results\n\nGenerated by `swarm-report` from the runs of `scripts/reproduce.sh` "
      << "(training configs in `config/train/`). Do not edit by hand: rerun the script.\n\n";
  int lo = runs_.front().episodes(), hi = lo;
  for (const auto& r : runs_) lo = std::min(lo, r.episodes()), hi = std::max(hi, r.episodes());
  const json& e0 = runs_.front().evals.at("eval");
  md_ << "Each run trains for " << (lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi))
      << " episodes of " << steps_per_episode() << " steps; seeds:";
  for (std::size_t i = 0; i < opt_.seeds.size(); ++i) md_ << (i ? ", " : " ") << opt_.seeds[i];
  for (const auto& [v, seeds] : own_seeds_) {
    md_ << "; " << v << ":";
    for (std::size_t i = 0; i < seeds.size(); ++i) md_ << (i ? ", " : " ") << seeds[i];
  }
  md_ << ". Every policy is evaluated on the same " << e0.value("episodes", 0) << " episodes (seed "
      << e0.value("seed", 0) << "; deterministic actors, no noise). Tables give the mean over seeds ± the "
      << "standard deviation across seeds unless they say 95% CI (Student t over the seeds); baselines give the "
      << "mean ± 95% CI over episodes. Curves are moving means over " << window_
      << " training episodes (with exploration noise); the band spans the lowest to the highest seed.\n\n";
  double total = 0, slow = 0;
  int timed = 0;
  for (const auto& r : runs_) {
    if (r.train_seconds < 0) continue;
    total += r.train_seconds, slow = std::max(slow, r.train_seconds), ++timed;
  }
  if (timed > 0) {
    md_ << "Training took " << fmt(total / 60.0, 0) << " min of wall time over the " << timed
        << " runs that logged it (the longest " << fmt(slow / 60.0, 0) << " min; from each train.log, with other "
        << "work sharing the machine).\n\n";
  }
  if (!missing_.empty()) {
    md_ << "**Missing runs** (not trained or not finished; their figures are absent, not zero):";
    for (const auto& m : missing_) md_ << " `" << m << "`";
    md_ << ".\n\n";
  }
}

void Report::mission_table(const std::string& mission) {
  const bool nav = mission.rfind("navigate", 0) == 0;
  if (variants_of(mission).empty()) return;
  md_ << "## "
      << (mission == "navigate6" ? "Navigate with 6 UAVs (config/missions/navigate6.yaml: 6 UAVs, 6 landmarks)"
          : nav              ? "Navigate (cooperative navigation)"
                             : "Roundup (round-up confrontation), target trained alongside")
      << "\n\n| policy | R | UAV-UAV collisions / episode | "
      << (nav ? "landmarks occupied (last step) | success rate |\n|---|---|---|---|---|\n"
              : "captures / episode | first capture step | obstacle contacts / episode |\n|---|---|---|---|---|---|\n");
  const auto keys = nav ? std::vector<std::string>{"collisions", "landmarks_occupied", "success_rate"}
                        : std::vector<std::string>{"collisions", "captures", "first_capture_step", "obstacle_contacts"};
  for (const auto& v : variants_of(mission)) {
    const auto g = group(mission, v);
    const Across R = across(g, "eval", "R");
    record(mission + "." + v + ".R", R.n ? R.mean : NAN, 1);
    md_ << "| " << label(v) << " ("
        << (g.empty() ? std::string("no run") : std::to_string(g.size()) + (g.size() == 1 ? " seed" : " seeds")) << ") | "
        << cell(R, 1);
    for (const auto& k : keys) {
      const Across a = across(g, "eval", k);
      record(mission + "." + v + "." + k, a.n ? a.mean : NAN, 2);
      md_ << " | " << cell(a, 2);
    }
    md_ << " |\n";
    for (const Run* r : g) {
      for (const std::string k : {"R", "collisions"})
        record(mission + "." + v + ".s" + std::to_string(r->seed) + "." + k, eval_value(r->evals.at("eval"), k).value_or(NAN),
               k == "R" ? 1 : 2);
    }
  }
  for (const std::string policy : {"random", "noop", "oracle"}) {
    const json b = baseline(mission, policy);
    const std::string name = "baseline." + mission + "." + policy;
    const double R = eval_value(b, "R").value_or(NAN);
    record(name + ".R", R, 1);
    md_ << "| " << policy << " | " << fmt(R, 1) << " ± " << fmt(b.contains("R") ? b.at("R").value("ci95", NAN) : NAN, 1);
    for (const auto& k : keys) {
      record(name + "." + k, eval_value(b, k).value_or(NAN), 2);
      md_ << " | " << fmt(eval_value(b, k).value_or(NAN));
    }
    md_ << " |\n";
  }
  md_ << "\nPer seed (R; collisions):";
  for (const auto& v : variants_of(mission)) {
    for (const Run* r : group(mission, v)) {
      md_ << " " << v << " s" << r->seed << ": " << fmt(eval_value(r->evals.at("eval"), "R").value_or(NAN), 1) << "; "
          << fmt(eval_value(r->evals.at("eval"), "collisions").value_or(NAN)) << ";";
    }
  }
  md_ << "\n\n";
  if (mission == "navigate6") {
    md_ << "![literature-scale return, 6 UAVs](results/navigate6_R.svg)\n\n";
  } else if (nav) {
    md_ << "![training reward](results/navigate_reward.svg)\n\n![literature-scale return](results/navigate_R.svg)\n\n";
  } else {
    md_ << "![pursuers](results/roundup_pursuers.svg)\n\n![target](results/roundup_target.svg)\n\n"
        << "![target vs pursuers](results/roundup_target_vs_pursuers.svg)\n\n![captures](results/roundup_captures.svg)\n\n";
  }
}

}  // namespace swarm::report
