// swarm-report: turns the runs of scripts/reproduce.sh into docs/results.md and its SVG
// plots. Reads <runs>/<mission>_<variant>_s<seed>/{train.csv,eval*.json} for every
// --variants x --seeds pair, <runs>/baseline_<mission>_<policy>.json, optionally the
// experiments of scripts/experiments.sh and hand-written notes that quote figures as
// {{name}}; writes <out>/results.md and <out>/results/*.svg.
#include "swarm/cli/parse.hpp"

#include <iostream>
#include <sstream>

#include "report.hpp"

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-report: docs/results.md and plots from the runs of scripts/reproduce.sh"};
  std::string runs, out, experiments, experiment_configs, notes, scaling, configs = "config/train";
  std::string variants =
      "navigate_maddpg navigate_improved navigate_alloc navigate_alloc30 roundup_maddpg roundup_improved "
      "navigate6_maddpg:1 navigate6_improved:1 navigate6_alloc:1";
  std::string seeds = "1 2 3";
  bool allow_missing = false, trial = false;
  app.add_option("--runs", runs, "folder with <mission>_<variant>_s<seed>/ runs and baseline_*.json")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", out, "folder that receives results.md and results/")->required();
  app.add_option("--variants", variants, "expected <mission>_<variant>[:SEEDS] runs, space-separated (SEEDS: comma-separated seeds of its own)")
      ->capture_default_str();
  app.add_option("--seeds", seeds, "expected seeds, space-separated")->capture_default_str();
  app.add_option("--configs", configs, "training configs <mission>_<variant>.yaml (steps per episode of old runs)")
      ->capture_default_str();
  app.add_flag("--allow-missing", allow_missing,
               "print an expected run that is absent as missing (default: it is an error)");
  app.add_flag("--trial", trial,
               "a trial of fewer seeds or episodes (scripts/reproduce.sh): a figure the notes quote that the "
               "report lacks prints as missing, listed after the notes (default: it is an error)");
  app.add_option("--experiment-configs", experiment_configs, "folder of experiment configs (a table row each)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--experiments", experiments, "folder of their results from scripts/experiments.sh")
      ->check(CLI::ExistingDirectory);
  app.add_option("--scaling", scaling,
                 "folder of scripts/scaling.sh: the shared actor's evaluations at every N (a Scaling section)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--notes", notes, "Markdown appended to results.md; {{name}} quotes a figure of the report")
      ->check(CLI::ExistingFile);
  SWARM_CLI_PARSE(app, argc, argv);

  try {
    swarm::report::Options o;
    o.runs = runs;
    o.out = out;
    o.experiments = experiments;
    o.experiment_configs = experiment_configs;
    o.configs = configs;
    o.allow_missing = allow_missing;
    o.trial = trial;
    o.notes = notes;
    o.scaling = scaling;
    o.variants = words(variants);
    for (const auto& s : words(seeds)) {
      std::size_t used = 0;
      const int v = std::stoi(s, &used);
      if (used != s.size() || v < 0) throw std::runtime_error("--seeds: '" + s + "' is not a seed");
      o.seeds.push_back(v);
    }
    if (o.variants.empty() || o.seeds.empty()) throw std::runtime_error("--variants and --seeds must not be empty");
    swarm::report::Report report(o);
    report.load();
    report.plots();
    report.write();
    std::cout << "swarm-report: wrote " << (o.out / "results.md").string() << " and " << (o.out / "results").string()
              << "/*.svg\n";
  } catch (const std::exception& e) {
    std::cerr << "swarm-report: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
