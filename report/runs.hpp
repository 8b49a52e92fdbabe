// swarm-report's data: the training runs of scripts/reproduce.sh, their evaluations, and
// the statistics the report prints. Every figure in the report comes from these files; a
// run or an evaluation that is expected but absent is an error or printed as missing,
// never counted as 0.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarm/plot/svg.hpp"

namespace swarm::report {

// One training run <mission>_<variant>_s<seed>/: train.csv columns and every eval*.json.
struct Run {
  std::string mission, variant;
  int seed = 0;
  std::filesystem::path dir;
  std::map<std::string, std::vector<double>> cols;
  std::map<std::string, nlohmann::json> evals;  // "eval", "eval_flee", "eval_shield", ...
  int agents = 0;
  double train_seconds = -1.0;  // wall time from train.log's "done:" line; -1 = not there
  std::string name() const { return mission + "_" + variant + "_s" + std::to_string(seed); }
  int episodes() const { return static_cast<int>(cols.at("episode").size()); }
};

// Reads train.csv and every eval*.json of a run folder. Throws naming the file (and line).
Run read_run(const std::filesystem::path& dir, const std::string& mission, const std::string& variant,
             int seed);
nlohmann::json read_json(const std::filesystem::path& path);

// A per-episode training series: team_reward (navigate, summed over UAVs),
// pursuer_reward (mean over pursuers), target_reward, or a train.csv column.
std::vector<double> column(const Run& r, const std::string& name);

// Moving mean over `window` episodes, sampled every `stride` episodes; the mean over runs
// with a band from the lowest to the highest run.
plot::Series over_seeds(const std::vector<const Run*>& runs, const std::string& col,
                        const std::string& name, int window, int stride);

// An evaluation figure: a plain number or the "mean" of {mean, ci95}; nullopt if absent.
std::optional<double> eval_value(const nlohmann::json& e, const std::string& key);

// Over seeds: mean, sample sd, and the 95% CI half-width (Student t, n - 1 degrees of
// freedom). n = 0 when any run lacks the figure (printed as missing).
struct Across {
  double mean = 0.0, sd = 0.0, ci95 = 0.0;
  int n = 0;
};
Across across(const std::vector<const Run*>& runs, const std::string& eval_name, const std::string& key);
Across across_values(const std::vector<double>& xs);

// Episodes until the smoothed curve first covers 90% of its way from start to end.
double episodes_to_90(const plot::Series& s);

std::string fmt(double x, int prec = 2);

}  // namespace swarm::report
