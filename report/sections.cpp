// The report's comparison sections: common roundup targets, safety with and without the
// shield, the claims, the experiments, and the notes with their {{figure}} references.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "report.hpp"
#include "swarm/plot/svg.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace swarm::report {

// Roundup pursuers against the same targets: the scripted fleeing target (eval_flee.json)
// and every trained target of the grid (eval_vs_<run>.json, cross-play), 95% CI over seeds.
void Report::common_targets() {
  md_ << "## Roundup against the same targets\n\n"
      << "Captures per episode of each algorithm's pursuers against targets they did not train with: "
      << "the oracle's scripted fleeing target (`eval --target flee`) and the trained targets of every roundup "
      << "run in the grid (`eval --target-models`, cross-play; each run's figure is its mean over those targets). "
      << "The own-target column is flown without the shield, the others with it (config/missions/roundup.yaml "
         "flies with the shield, and these evaluations take the mission file's setting). "
      << "Mean ± 95% CI over the seeds.\n\n"
      << "| pursuers | captures, own target | captures, scripted flee | captures, trained targets (cross-play) | "
         "R, scripted flee |\n|---|---|---|---|---|\n";
  std::vector<std::string> targets;  // every roundup run whose target the grid plays against
  for (const auto& r : runs_) {
    if (r.mission == "roundup") targets.push_back(r.name());
  }
  for (const auto& v : variants_of("roundup")) {
    const auto g = group("roundup", v);
    std::vector<double> cross;
    bool complete = !g.empty();
    for (const Run* r : g) {
      std::vector<double> per_target;
      for (const auto& t : targets) {
        const auto it = r->evals.find("eval_vs_" + t);
        if (it == r->evals.end()) {
          complete = false;
          continue;
        }
        per_target.push_back(eval_value(it->second, "captures").value_or(NAN));
      }
      double m = 0;
      for (double x : per_target) m += x;
      if (!per_target.empty()) cross.push_back(m / per_target.size());
    }
    const Across own = across(g, "eval", "captures");
    const Across flee = across(g, "eval_flee", "captures");
    const Across cr = complete ? across_values(cross) : Across{};
    const Across Rf = across(g, "eval_flee", "R");
    record("roundup." + v + ".captures_flee", flee.n ? flee.mean : NAN, 2);
    record("roundup." + v + ".captures_flee_ci95", flee.n ? flee.ci95 : NAN, 2);
    record("roundup." + v + ".captures_cross", cr.n ? cr.mean : NAN, 2);
    record("roundup." + v + ".captures_cross_ci95", cr.n ? cr.ci95 : NAN, 2);
    md_ << "| " << label(v) << " | " << cell(own, 2, true) << " | " << cell(flee, 2, true) << " | " << cell(cr, 2, true)
        << " | " << cell(Rf, 1, true) << " |\n";
  }
  md_ << "\n";
}

// Every variant with the shield off (eval.json) and on (eval_shield.json, when measured).
void Report::safety_table() {
  md_ << "## Safety: each variant with and without the collision shield\n\n"
      << "Per episode, mean ± sd over seeds. Spawn overlaps are UAV pairs that start overlapping; avoidable "
      << "collisions (contacts) are collisions minus spawn overlaps (issue 10's measure). The spawn floor is the "
      << "fewest steps those pairs must still overlap whatever anyone does (`world::spawn_floor`: under roundup's "
      << "speed cap a pursuer spawned deep inside an obstacle needs several steps to get out); \"beyond floor\" "
      << "is collisions (contacts) minus it, what a controller could have avoided. Safe success: the goal met "
      << "within the mission file's success rule (`count: avoidable`: at most 0 collisions beyond the floor). "
      << "Shield rate: the share of actions the shield changed. \"missing\": the evaluation was not run or its "
      << "JSON has no such figure.\n\n"
      << "| mission | policy | shield | R | collisions | spawn overlaps | avoidable collisions | beyond floor | "
         "obstacle contacts | avoidable contacts | contacts beyond floor | captures | success | safe success | "
         "shield interventions | shield rate |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::vector<std::pair<std::string, int>> cols = {
      {"R", 1}, {"collisions", 2}, {"spawn_overlaps", 2}, {"avoidable_collisions", 2},
      {"collisions_beyond_floor", 3}, {"obstacle_contacts", 2}, {"avoidable_obstacle_contacts", 3},
      {"obstacle_contacts_beyond_floor", 3}, {"captures", 2}, {"success_rate", 2}, {"safe_success_rate", 2},
      {"shield_interventions", 2}};
  for (const std::string mission : {"navigate", "roundup", "navigate6"}) {
    for (const auto& v : variants_of(mission)) {
      const auto g = group(mission, v);
      for (const std::string ev : {"eval", "eval_shield"}) {
        const bool on = ev == "eval_shield";
        const bool any = std::any_of(g.begin(), g.end(), [&](const Run* r) { return r->evals.count(ev) > 0; });
        if (on && !any) {
          md_ << "| " << mission << " | " << label(v) << " | on | not measured | | | | | | | | | | | | |\n";
          continue;
        }
        const long have = std::count_if(g.begin(), g.end(), [&](const Run* r) { return r->evals.count(ev) > 0; });
        md_ << "| " << mission << " | " << label(v) << " | " << (on ? "on" : "off");
        if (have < static_cast<long>(g.size()))  // e.g. runs kept without actors cannot be flown again
          md_ << " (" << have << " of " << g.size() << " seeds)";
        for (const auto& [k, prec] : cols) {
          // Over the seeds that measured it (runs kept from before a figure existed lack it);
          // the cell says when that is not every seed.
          std::vector<const Run*> have_k;
          for (const Run* r : g) {
            const auto it = r->evals.find(ev);
            if (it != r->evals.end() && eval_value(it->second, k)) have_k.push_back(r);
          }
          const Across a = across(have_k, ev, k);
          record(mission + "." + v + (on ? ".shield." : ".") + k, a.n ? a.mean : NAN, prec);
          md_ << " | " << cell(a, prec);
          if (a.n > 0 && have_k.size() < g.size()) md_ << " (" << have_k.size() << " of " << g.size() << ")";
        }
        // Interventions per action flown: shielded agents x steps (3 navigate UAVs, 3 roundup
        // pursuers, 6 navigate6 UAVs).
        std::vector<const Run*> measured;
        for (const Run* r : g) if (r->evals.count(ev) > 0) measured.push_back(r);
        const Across iv = across(measured, ev, "shield_interventions");
        const Across len = across(measured, ev, "episode_length");
        const double shielded = mission == "navigate6" ? 6.0 : 3.0;
        const double per_ep = on && iv.n && len.n ? len.mean * shielded : NAN;
        record(mission + "." + v + (on ? ".shield." : ".") + "shield_rate", per_ep > 0 ? iv.mean / per_ep : NAN, 3);
        md_ << " | " << (on ? figures_[mission + "." + v + ".shield.shield_rate"] : "0") << " |\n";
      }
    }
  }
  md_ << "\n## Collisions over training (the paper's Fig. 11)\n\n"
      << "![navigate collisions](results/collisions_navigate.svg)\n\n"
      << "![roundup collisions](results/collisions_roundup.svg)\n\n";
  if (has_runs("navigate6"))
    md_ << "![navigate, 6 UAVs, collisions](results/collisions_navigate6.svg)\n\n";
  if (!experiment_runs_.empty())
    md_ << "The experiments of the table below (one seed each, from their committed training logs):\n\n"
        << "![navigate experiments collisions](results/collisions_experiments.svg)\n\n";
}

void Report::claims() {
  md_ << "## Which claims hold here\n\n";
  auto verdict = [](bool ok) { return ok ? "**holds**" : "**does not hold**"; };
  auto get = [&](const std::string& k) {
    const auto it = figures_.find(k);
    return it == figures_.end() || it->second == "missing" ? NAN : std::stod(it->second);
  };
  const double cm = get("navigate.maddpg.collisions");
  for (const auto& v : variants_of("navigate")) {
    if (v == "maddpg") continue;
    const double r = get("navigate." + v + ".R"), c = get("navigate." + v + ".collisions");
    if (!std::isfinite(r) || !std::isfinite(c) || !std::isfinite(cm)) continue;
    md_ << "- Navigate, " << label(v) << " reaches R >= -125 (EPyMARL's MADDPG about -133, MAPPO about -120, "
        << "random about -230): " << verdict(r >= -125) << " (R = " << fmt(r, 1) << ").\n"
        << "- Navigate, " << label(v) << " has at most half of MADDPG's UAV-UAV collisions: " << verdict(c <= 0.5 * cm)
        << " (" << fmt(c) << " versus " << fmt(cm) << " per episode, ratio " << fmt(c / cm) << ").\n";
    record("navigate." + v + ".collision_ratio", c / cm, 2);
  }
  {  // navigate with 6 UAVs: each improved variant against MADDPG, the same episode budget
    const double rm6 = get("navigate6.maddpg.R"), cm6 = get("navigate6.maddpg.collisions");
    for (const auto& v : variants_of("navigate6")) {
      if (v == "maddpg") continue;
      const double r6 = get("navigate6." + v + ".R"), c6 = get("navigate6." + v + ".collisions");
      if (!std::isfinite(r6) || !std::isfinite(rm6) || !std::isfinite(c6) || !std::isfinite(cm6)) continue;
      md_ << "- Navigate with 6 UAVs, " << label(v) << " reaches a higher R than MADDPG: " << verdict(r6 > rm6)
          << " (" << fmt(r6, 1) << " versus " << fmt(rm6, 1) << ").\n"
          << "- Navigate with 6 UAVs, " << label(v) << " has at most half of MADDPG's UAV-UAV collisions: "
          << verdict(c6 <= 0.5 * cm6) << " (" << fmt(c6) << " versus " << fmt(cm6) << " per episode, ratio "
          << fmt(c6 / cm6) << ").\n";
      record("navigate6." + v + ".collision_ratio", c6 / cm6, 2);
    }
  }
  const double ci = get("roundup.improved.captures"), cmad = get("roundup.maddpg.captures");
  if (std::isfinite(ci) && std::isfinite(cmad)) {
    md_ << "- Roundup, improved MADDPG captures its own (co-trained) target more often than MADDPG: "
        << verdict(ci > cmad) << " (" << fmt(ci) << " versus " << fmt(cmad) << " per episode).\n";
  }
  for (const std::string t : {"flee", "cross"}) {
    const double a = get("roundup.improved.captures_" + t), b = get("roundup.maddpg.captures_" + t);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    md_ << "- Roundup, improved MADDPG captures more often against the same "
        << (t == "flee" ? "scripted fleeing target" : "trained targets (cross-play)") << ": " << verdict(a > b) << " ("
        << fmt(a) << " ± " << figures_["roundup.improved.captures_" + t + "_ci95"] << " versus " << fmt(b) << " ± "
        << figures_["roundup.maddpg.captures_" + t + "_ci95"] << ", 95% CI over seeds).\n";
  }
  const double ki = get("roundup.improved.collisions"), km = get("roundup.maddpg.collisions");
  if (std::isfinite(ki) && std::isfinite(km)) {
    md_ << "- Roundup, improved MADDPG has fewer internal (pursuer-pursuer) collisions: " << verdict(ki < km) << " ("
        << fmt(ki) << " versus " << fmt(km) << " per episode).\n";
  }
  const double ei = get("navigate.improved.episodes_to_90"), em = get("navigate.maddpg.episodes_to_90");
  if (std::isfinite(ei) && std::isfinite(em)) {
    md_ << "- \"The learning efficiency is obviously improved\" (navigate, episodes until the smoothed R covers 90% "
        << "of its rise): " << verdict(ei < em) << " (improved " << fmt(ei, 0) << ", MADDPG " << fmt(em, 0)
        << " episodes).\n";
  }
  md_ << "\nThe paper's absolute reward values (e.g. \"close to 30\" in its Fig. 5) depend on its reward constants "
         "and are not comparable with R; compare R with the literature numbers and the baselines above.\n\n";
}

// One row per experiment config (<configs>/<name>.yaml), with its result folder
// <experiments>/<name>/{config.yaml,eval.json,train.log} when it has been run; the change
// is the config's first comment line.
void Report::experiments() {
  if (opt_.experiment_configs.empty()) return;
  std::vector<fs::path> configs;
  for (const auto& e : fs::directory_iterator(opt_.experiment_configs)) {
    if (e.path().extension() == ".yaml") configs.push_back(e.path());
  }
  std::sort(configs.begin(), configs.end());
  auto baseline6 = [&](const std::string& policy) {
    const auto it = figures_.find("baseline.navigate6." + policy + ".R");
    return it == figures_.end() ? std::string("missing") : it->second;
  };
  md_ << "## What we tried for the navigate targets\n\n"
      << "Each row is one config of `config/train/experiments/`, run by `scripts/experiments.sh NAME` (seed 1, "
      << "evaluated on the same episodes as the tables above); the results are in `docs/results/experiments/NAME/`.\n\n"
      << "R and collisions with the shield on are flown with the config's committed mission file (its `shield:` "
         "section); navigate6 rows are 6-UAV missions (their R is on another scale: random "
      << baseline6("random") << ", the oracle " << baseline6("oracle") << ").\n\n"
      << "| experiment | what it changes (the config's first line) | episodes | R | collisions / episode | "
         "success rate | R, shield on | avoidable collisions, shield on |\n|---|---|---|---|---|---|---|---|\n";
  const std::regex done("done: ([0-9]+) episodes");
  for (const auto& c : configs) {
    const std::string name = c.stem().string();
    std::ifstream cfg(c);
    std::string first;
    std::getline(cfg, first);
    first = std::regex_replace(first, std::regex("^#\\s*(Experiment[^:]*:\\s*)?"), "");
    const fs::path d = opt_.experiments / name;
    if (opt_.experiments.empty() || !fs::exists(d / "eval.json")) {
      for (const std::string k : {"R", "collisions", "success_rate"}) record("experiments." + name + "." + k, NAN, 1);
      md_ << "| " << name << " | " << first << " | not run | | | | | |\n";
      continue;
    }
    const json e = read_json(d / "eval.json");
    std::string episodes = "missing";
    {
      std::ifstream log(d / "train.log");
      std::stringstream ss;
      ss << log.rdbuf();
      const std::string text = ss.str();
      std::smatch m;
      if (std::regex_search(text, m, done)) {
        episodes = m[1];
      } else {  // stopped before the end: the last progress line says how far it got
        static const std::regex progress("episode ([0-9]+)/([0-9]+)");
        for (auto it = std::sregex_iterator(text.begin(), text.end(), progress); it != std::sregex_iterator(); ++it)
          episodes = "stopped after about " + (*it)[1].str() + " of " + (*it)[2].str();
      }
    }
    for (const std::string k : {"R", "collisions", "success_rate"})
      record("experiments." + name + "." + k, eval_value(e, k).value_or(NAN), k == "R" ? 1 : 2);
    std::string shielded = " - | - |";
    if (fs::exists(d / "eval_shield.json")) {
      const json es = read_json(d / "eval_shield.json");
      record("experiments." + name + ".shield_R", eval_value(es, "R").value_or(NAN), 1);
      record("experiments." + name + ".shield_avoidable", eval_value(es, "avoidable_collisions").value_or(NAN), 3);
      shielded = " " + figures_["experiments." + name + ".shield_R"] + " | " +
                 figures_["experiments." + name + ".shield_avoidable"] + " |";
    }
    md_ << "| " << name << " | " << first << " | " << episodes << " | " << figures_["experiments." + name + ".R"]
        << " | " << figures_["experiments." + name + ".collisions"] << " | "
        << figures_["experiments." + name + ".success_rate"] << " |" << shielded << "\n";
  }
  md_ << "\n";
}

// The notes: Markdown whose figures are {{name}} references to the figures above.
// The shared actor at every N (scripts/scaling.sh; issue 19): N<n>_<policy>.json for the
// shared actor with and without the shield, the per-N actors where trained, the oracle,
// no-op and random, all on the same held-out episodes; gain = (R - R_noop) / (R_oracle - R_noop).
void Report::scaling() {
  if (opt_.scaling.empty()) return;
  const fs::path dir = opt_.scaling;
  auto load = [&](const std::string& name) -> std::optional<json> {
    const fs::path p = dir / (name + ".json");
    if (!fs::exists(p)) return std::nullopt;
    return read_json(p);
  };
  const int ns[] = {3, 6, 12, 30, 100};
  md_ << "## Scaling: one shared actor for any swarm size\n\n"
      << "One actor flies every UAV on the local observation (its 5 nearest UAVs and 6 nearest landmarks within 3 m), "
         "trained over the curriculum of `config/train/navigate_shared.yaml`; N = 100 is evaluation only. Every policy "
         "of a row group flies the same held-out episodes (seed 100000). Gain = (R - R_noop) / (R_oracle - R_noop); "
         "occupied: landmarks occupied at the last step / N; collisions: avoidable UAV-UAV collisions (beyond the "
         "spawn floor) per UAV per episode. Per-N actors: the MPE-observation actors of models/navigate and "
         "models/navigate6 on the same worlds. Made by `scripts/scaling.sh`.\n\n"
      << "| N | policy | R | gain | occupied / N | collisions / UAV | shield interventions / UAV |\n"
         "|---|---|---|---|---|---|---|\n";
  std::vector<plot::Series> curves;
  plot::Series gain_off{"shared actor, shield off", {}, {}, {}, {}}, gain_on{"shared actor, shield on", {}, {}, {}, {}};
  for (int n : ns) {
    const std::string tag = "N" + std::to_string(n);
    const auto oracle = load(tag + "_oracle"), noop = load(tag + "_noop");
    if (!oracle || !noop) continue;
    const double r_or = eval_value(*oracle, "R").value_or(NAN), r_no = eval_value(*noop, "R").value_or(NAN);
    const std::pair<const char*, const char*> rows[] = {{"shared", "shared actor"}, {"shared_shield", "shared actor + shield"},
                                                        {"per_n", "per-N actors"}, {"per_n_shield", "per-N actors + shield"},
                                                        {"oracle", "oracle"}, {"noop", "no-op"}, {"random", "random"}};
    for (const auto& [key, name] : rows) {
      const auto e = load(tag + "_" + key);
      if (!e) continue;
      const double R = eval_value(*e, "R").value_or(NAN);
      const double gain = (R - r_no) / (r_or - r_no);
      const double occ = eval_value(*e, "landmarks_occupied").value_or(NAN) / n;
      const double coll = eval_value(*e, "collisions_beyond_floor").value_or(NAN) / n;
      const double shield = eval_value(*e, "shield_interventions").value_or(NAN) / n;
      const std::string base = "scaling." + tag + "." + key;
      record(base + ".R", R, 1);
      record(base + ".gain", gain, 3);
      record(base + ".occupied", occ, 3);
      record(base + ".collisions", coll, 4);
      md_ << "| " << n << " | " << name << " | " << figures_[base + ".R"] << " | " << figures_[base + ".gain"] << " | "
          << figures_[base + ".occupied"] << " | " << figures_[base + ".collisions"] << " | ";
      record(base + ".shield", shield, 3);
      md_ << figures_[base + ".shield"] << " |\n";
      if (std::string(key) == "shared") gain_off.x.push_back(n), gain_off.mean.push_back(gain);
      if (std::string(key) == "shared_shield") gain_on.x.push_back(n), gain_on.mean.push_back(gain);
    }
  }
  for (plot::Series* s : {&gain_off, &gain_on}) {
    s->lo = s->mean;
    s->hi = s->mean;
  }
  // Training time, from the run's log (the trainer's last line).
  std::ifstream log(dir / "train" / "train.log");
  std::string line, done;
  while (std::getline(log, line)) {
    if (line.rfind("done:", 0) == 0) done = line;
  }
  if (!done.empty()) md_ << "\nTraining (`train/train.log`): " << done.substr(6) << "\n";
  // Which stage's actor ships (scripts/scaling.sh's choice on validation episodes).
  std::ifstream val(dir / "train" / "validation.txt");
  std::string chosen;
  while (std::getline(val, line)) {
    if (line.rfind("chosen ", 0) == 0) chosen = line.substr(7);
  }
  if (!chosen.empty()) {
    md_ << "\nThe shipped actor (`models/navigate_shared/shared.actor`) is the run's " << chosen
        << "/shared.actor, the stage end with the highest mean gain on validation episodes (seed 200000, "
           "`train/validation.txt`), not the last stage's.\n";
  }
  if (!gain_off.x.empty()) {
    plot::write_line_plot_svg((opt_.out / "results" / "scaling_gain.svg").string(),
                              "shared actor: gain over no-op towards the oracle", "UAVs (N)", "gain", {gain_off, gain_on});
    md_ << "\n![gain against N](results/scaling_gain.svg)\n";
  }
  md_ << "\n";
}

void Report::notes() {
  if (opt_.notes.empty()) return;
  std::ifstream in(opt_.notes);
  if (!in) throw std::runtime_error(opt_.notes.string() + ": cannot open");
  const std::regex ref("\\{\\{([A-Za-z0-9_.]+)\\}\\}");
  std::string line;
  int n = 0;
  std::vector<std::string> absent;  // trial only: "file:line: {{name}}" of each figure it lacks
  while (std::getline(in, line)) {
    ++n;
    std::string out;
    auto it = std::sregex_iterator(line.begin(), line.end(), ref);
    std::size_t last = 0;
    for (; it != std::sregex_iterator(); ++it) {
      const auto f = figures_.find((*it)[1]);
      std::string figure;
      if (f != figures_.end()) {
        figure = f->second;
      } else if (opt_.trial) {
        // A trial (fewer seeds or episodes) lacks figures the full grid has: say so in place.
        figure = "missing";
        absent.push_back(opt_.notes.string() + ":" + std::to_string(n) + ": {{" + (*it)[1].str() + "}}");
      } else {
        throw std::runtime_error(opt_.notes.string() + ":" + std::to_string(n) + ": unknown figure {{" +
                                 (*it)[1].str() + "}}");
      }
      out += line.substr(last, it->position() - last) + figure;
      last = it->position() + it->length();
    }
    md_ << out << line.substr(last) << "\n";
  }
  if (absent.empty()) return;
  md_ << "\n*A trial: " << absent.size() << " figures the notes quote are not in this report and print as "
      << "missing:*\n\n";
  for (const auto& a : absent) md_ << "- `" << a << "`\n";
  std::cerr << "swarm-report: trial: " << absent.size() << " figures the notes quote are missing (first: "
            << absent.front() << "); listed in results.md\n";
}

void Report::write() {
  header();
  mission_table("navigate");
  mission_table("roundup");
  mission_table("navigate6");
  common_targets();
  safety_table();
  claims();
  experiments();
  scaling();
  notes();
  md_ << "\n## Figures the notes may quote\n\n<details><summary>" << figures_.size()
      << " names</summary>\n\n";
  for (const auto& [k, v] : figures_) md_ << "`" << k << "` = " << v << "  \n";
  md_ << "\n</details>\n";
  const fs::path path = opt_.out / "results.md";
  std::ofstream out(path);
  if (!(out << md_.str())) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace swarm::report
