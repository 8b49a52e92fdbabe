// swarm-report's output: results.md and its plots. Every figure printed is recorded under
// a name (e.g. navigate.alloc.collisions, baseline.navigate.oracle.R), so the hand-written
// notes can quote figures as {{name}} instead of typing them.
#pragma once

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runs.hpp"

namespace swarm::report {

struct Options {
  std::filesystem::path runs, out, experiments, experiment_configs, notes, scaling;
  std::filesystem::path configs = "config/train";  // <mission>_<variant>.yaml of each run
  std::vector<std::string> variants;  // <mission>_<variant>[:SEEDS], e.g. navigate_alloc, navigate6_improved:1
  std::vector<int> seeds;
  bool allow_missing = false;  // print a missing run as missing instead of failing
  // A trial of scripts/reproduce.sh (fewer seeds or episodes): a figure the notes quote that
  // the report lacks prints as missing instead of failing. The full report stays strict.
  bool trial = false;
};

class Report {
 public:
  explicit Report(Options o);
  // Reads every expected run; throws naming the first missing one unless allow_missing.
  void load();
  void plots();
  void write();  // results.md

 private:
  std::vector<const Run*> group(const std::string& mission, const std::string& variant) const;
  std::vector<std::string> variants_of(const std::string& mission) const;
  bool has_runs(const std::string& mission) const;  // any run of it was read
  nlohmann::json baseline(const std::string& mission, const std::string& policy) const;
  int steps_per_episode() const;
  void header();
  void mission_table(const std::string& mission);
  void common_targets();
  void safety_table();
  void claims();
  void experiments();
  void scaling();
  void notes();
  void record(const std::string& name, double value, int prec);
  std::string cell(const Across& a, int prec, bool ci = false) const;

  Options opt_;
  std::vector<Run> runs_;
  std::vector<std::string> missing_;
  std::map<std::string, std::string> figures_;  // name -> formatted figure
  std::map<std::string, std::vector<int>> own_seeds_;  // variants with seeds of their own
  std::vector<Run> experiment_runs_;  // the experiments that have results (Fig. 11)
  std::ostringstream md_;
  int window_ = 1;
};

std::string label(const std::string& variant);

}  // namespace swarm::report
