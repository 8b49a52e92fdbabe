#include "swarm/groundstation/outputs.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "swarm/plot/svg.hpp"
#include "swarm/world/episode.hpp"

namespace swarm::groundstation {

StepTimes step_times(const std::vector<double>& step_us) {
  StepTimes t;
  std::vector<double> v;
  for (double x : step_us) {
    if (x >= 0.0) v.push_back(x);
  }
  if (v.empty()) return t;
  std::sort(v.begin(), v.end());
  t.counted = static_cast<int>(v.size());
  t.median_us = v[v.size() / 2];
  t.p99_us = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * v.size()))];
  t.max_us = v.back();
  return t;
}

std::string operator_summary(const MissionRun& run, const RunResult& result) {
  const std::string tag = "swarm-groundstation: ";
  std::string s = tag + "mission " + std::to_string(run.mission_id()) + " (" +
                  world::to_string(run.params().mission) + ", seed " + std::to_string(run.seed()) +
                  "): ";
  if (!result.error.empty()) return s + "error: " + result.error + "\n";
  s += std::string(link::to_string(result.outcome)) + ", " + std::to_string(run.step()) + " of " +
       std::to_string(run.steps()) + " steps\n";
  s += tag + "  " + run.verdict() + "\n";
  std::string lost;
  int n_lost = 0;
  for (const UavRecord& u : run.uavs()) {
    if (u.scripted || (u.flags.alive && u.rejoins == 0)) continue;
    const std::uint32_t steps = run.lost_steps(u.flags.uav_id);
    lost += (lost.empty() ? "" : ", ") + std::string("uav ") + std::to_string(u.flags.uav_id) +
            (u.flags.alive ? " back" : " lost") + " (" + std::to_string(steps) + " steps lost)";
    n_lost += u.flags.alive ? 0 : 1;
  }
  s += tag + "  UAVs lost at the end: " + std::to_string(n_lost) + " of " +
       std::to_string(run.flown_count()) + (lost.empty() ? "" : ": " + lost) + "\n";
  if (!run.replaces().empty() || !run.refused_replaces().empty()) {
    s += tag + "  replaces: " + std::to_string(run.replaces().size()) + " done, " +
         std::to_string(run.refused_replaces().size()) + " refused";
    if (!run.refused_replaces().empty())
      s += " (last: " + run.refused_replaces().back().reason + ")";
    s += "\n";
  }
  return s;
}

std::string trajectory_csv(const MissionRun& run) {
  std::string out = world::kTrajectoryCsvHeader;
  out.reserve(out.size() + run.trajectory().size() * 120);
  for (const TrajectoryRow& r : run.trajectory()) {
    out += world::trajectory_row(0, r.step, r.uav, r.p, r.v, r.u);
  }
  return out;
}

namespace {

// Writes `text` to `path`; throws std::runtime_error naming the file it cannot write.
// Written to PATH.tmp and renamed over PATH, so a reader (a test, a script watching --out)
// sees either no file or the whole of it, never a half-written one.
void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + " over it");
  }
}

}  // namespace

void prepare_out_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("--out " + dir + ": cannot create the directory: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("--out " + dir + ": not a directory");
  const fs::path probe = fs::path(dir) / ".swarm-groundstation-write-test";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) {
    throw std::runtime_error("--out " + dir + ": cannot write in the directory: " +
                             std::strerror(errno));
  }
  const bool ok = std::fputs("probe\n", f) >= 0;
  const bool closed = std::fclose(f) == 0;
  fs::remove(probe, ec);
  if (!ok || !closed) throw std::runtime_error("--out " + dir + ": cannot write in the directory");
}

void write_trajectory_csv(const std::string& path, const MissionRun& run) {
  write_text_file(path, trajectory_csv(run));
}

std::string steps_csv(const RunResult& result) {
  std::string out = "step,start_us,publish_us,step_us,missed,polls,gs_overrun\n";
  const std::size_t n = result.start_us.size();
  out.reserve(out.size() + n * 48);
  char row[160];
  for (std::size_t k = 0; k < n; ++k) {
    const double step_us = k < result.step_us.size() ? result.step_us[k] : -1.0;
    const auto at = [k](const std::vector<double>& v) { return k < v.size() ? v[k] : 0.0; };
    char step_text[32] = "";
    if (step_us >= 0.0) std::snprintf(step_text, sizeof step_text, "%.1f", step_us);
    std::snprintf(row, sizeof row, "%zu,%.1f,%.1f,%s,%u,%.0f,%u\n", k, result.start_us[k],
                  at(result.phases.publish_us), step_text,
                  k < result.missed.size() ? result.missed[k] : 0u, at(result.phases.polls),
                  k < result.gs_overrun.size() ? unsigned{result.gs_overrun[k]} : 0u);
    out += row;
  }
  return out;
}

void write_steps_csv(const std::string& path, const RunResult& result) {
  write_text_file(path, steps_csv(result));
}

namespace {

nlohmann::json points_json(const std::vector<world::Vec2>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const world::Vec2& q : v) a.push_back({q.x, q.y});
  return a;
}

// Reconnaissance: the fractions at the top level (as issue 11 names them), the rest in
// "reconnaissance". The course has one entry per step 0..steps flown (null: not flown).
void add_recon(nlohmann::json& j, const ReconTracker& t) {
  using nlohmann::json;
  j["mission"] = "reconnaissance";
  j["planned_fraction"] = t.planned_fraction();
  j["covered_fraction"] = t.covered_fraction();
  json course = json::array();
  for (double c : t.course()) course.push_back(std::isfinite(c) ? json(c) : json(nullptr));
  j["covered_fraction_course"] = course;
  json plans = json::array();
  for (const ReconTracker::PlanRecord& p : t.plans()) {
    plans.push_back({{"step", p.step}, {"revision", p.revision}, {"uavs", p.uavs},
                     {"points", points_json(p.points)}, {"places", points_json(p.places)},
                     {"planned_fraction", p.planned_fraction}});
  }
  j["reconnaissance"] = {{"area", points_json(t.spec().area)},
                         {"footprint_radius", t.spec().radius},
                         {"goal_share", kReconGoalShare},
                         {"lloyd_fraction", t.first_plan().lloyd_fraction},
                         {"plans", plans}};
}

}  // namespace

void write_summary_json(const std::string& path, const MissionRun& run, const RunConfig& config,
                        const RunResult& result, const ReconTracker* recon) {
  using nlohmann::json;
  const world::EpisodeMetrics& m = run.metrics();
  json j;
  j["mission"] = world::to_string(run.params().mission);
  if (recon != nullptr) add_recon(j, *recon);
  j["mode"] = to_string(config.mode);
  if (config.mode == Mode::kRealtime) j["rate_hz"] = config.rate_hz;
  j["seed"] = run.seed();
  j["mission_id"] = run.mission_id();
  j["steps"] = run.step();
  j["step_limit"] = run.steps();
  j["success"] = result.outcome == link::Outcome::kSucceeded && result.error.empty();
  // Why: the goal alone is not success when UAVs collided (mission file `success:`).
  // An aborted mission's goal is not judged (verdict "aborted at step N").
  j["goal_met"] = run.aborted_at() < 0 && run.goal_met();
  j["verdict"] = run.verdict();
  j["collisions"] = m.collisions;
  j["obstacle_contacts"] = m.obstacle_contacts;
  j["success_rule"] = {{"max_collisions", run.success_rule().max_collisions},
                       {"max_obstacle_contacts", run.success_rule().max_obstacle_contacts},
                       {"count", run.success_rule().avoidable_only ? "avoidable" : "all"}};
  // The pairs overlapping at reset and the overlap steps no controller can avoid
  // (world::spawn_floor); `count: avoidable` applies the limits to the rest.
  j["spawn_overlaps"] = run.spawn_floor().uav_pairs;
  j["spawn_floor_steps"] = run.spawn_floor().uav_steps;
  j["avoidable_collisions"] = world::counted_collisions(m, run.spawn_floor(), world::SuccessRule{0, 0, true});
  if (run.params().mission == world::Mission::kRoundup) {
    j["spawn_obstacle_overlaps"] = run.spawn_floor().obstacle_pairs;
    j["spawn_obstacle_floor_steps"] = run.spawn_floor().obstacle_steps;
    j["avoidable_obstacle_contacts"] =
        world::counted_obstacle_contacts(m, run.spawn_floor(), world::SuccessRule{0, 0, true});
  }
  j["shield"] = {{"enabled", run.shield_params().enabled},
                 {"margin", run.shield_params().margin},
                 {"horizon", run.shield_params().horizon},
                 {"contacts", run.shield_params().contacts},
                 {"crowd", run.shield_params().crowd}};
  j["shield_interventions"] = run.total_shield_interventions();
  if (!result.error.empty()) {
    // Nothing was flown: no metrics, which would read as a flown mission's zeros.
    j["outcome"] = "error";
    j["error"] = result.error;
  } else {
    j["outcome"] = link::to_string(result.outcome);
    // The eval metrics of this one episode, named as in `swarm-trainer eval --json`; only
    // those of the mission kind.
    json metrics = {{"R", m.R},
                    {"D_per_step", m.d_per_step()},
                    {"collisions", m.collisions},
                    {"returns", m.returns}};
    if (run.params().mission == world::Mission::kNavigate) {
      metrics["landmarks_occupied"] = m.landmarks_occupied;
    } else {
      metrics["obstacle_contacts"] = m.obstacle_contacts;
      metrics["captures"] = m.captures;
      metrics["first_capture_step"] = m.first_capture_step;
      metrics["capture_steps"] = run.capture_steps();
    }
    j["metrics"] = metrics;
  }
  j["aborted_at_step"] = run.aborted_at();
  json replaces = json::array();
  for (const ReplaceRecord& r : run.replaces()) {
    json places = json::array();
    for (const world::Vec2& q : r.places) places.push_back({q.x, q.y});
    replaces.push_back({{"step", r.step}, {"revision", r.revision}, {"places", places}});
  }
  j["replaces"] = replaces;
  json refused_replaces = json::array();
  for (const RefusedReplaceRecord& r : run.refused_replaces()) {
    refused_replaces.push_back({{"step", r.step}, {"reason", r.reason}});
  }
  j["refused_replaces"] = refused_replaces;
  if (run.params().mission == world::Mission::kRoundup) {
    // Several targets (docs/world.md "Strikes and groups"), named as in eval --json.
    j["targets_struck"] = m.targets_struck;
    j["all_struck"] = world::all_struck(run.params(), m);
    j["last_strike_step"] = m.last_strike_step;
    j["targets"] = run.scripted_targets() ? "flee" : "own";
    json groups = json::array();
    const world::Groups& g = run.groups();
    for (std::size_t grp = 0; grp < g.target_of.size(); ++grp) {
      json members = json::array();
      for (int k = 0; k < g.size; ++k) members.push_back(g.members[grp * static_cast<std::size_t>(g.size) + k]);
      groups.push_back({{"pursuers", members}, {"target", g.target_of[grp]}});
    }
    j["groups"] = groups;
    json reassigned = json::array();
    for (const ReassignRecord& r : run.reassignments()) {
      reassigned.push_back({{"step", r.step}, {"revision", r.revision}, {"target_of_group", r.target_of}});
    }
    j["reassignments"] = reassigned;
  }
  if (world::navigate_groups(run.params())) {
    // Navigate in groups (world/groups.hpp): each group's UAVs (slot order) and its landmarks
    // (indices into the landmarks flown last), as at the end of the mission.
    json groups = json::array();
    const world::Groups& g = run.groups();
    for (int grp = 0; grp < world::num_groups(run.params()); ++grp) {
      json members = json::array(), landmarks = json::array();
      for (int k = 0; k < g.size; ++k) {
        members.push_back(g.members[static_cast<std::size_t>(grp * g.size + k)]);
        landmarks.push_back(g.landmarks[static_cast<std::size_t>(grp * g.size + k)]);
      }
      groups.push_back({{"uavs", members}, {"landmarks", landmarks}});
    }
    j["groups"] = groups;
  }
  j["missed_deadlines"] = run.total_missed();
  j["gs_overruns"] = result.gs_overruns;  // the ground station's own, apart from the UAVs'
  j["rejected_unknown"] = run.rejected_unknown();
  // Who may say what (docs/security.md): samples refused because another writer is bound to
  // their uav_id, per source, and operator commands refused (wrong mission id).
  json sources = json::array();
  for (const SenderBook::Source& src : result.foreign_sources) {
    sources.push_back({{"participant", src.participant.participant_hex()}, {"uav", src.uav},
                       {"statuses", src.statuses}, {"actions", src.actions}});
  }
  j["refused_foreign"] = {{"statuses", result.foreign_statuses},
                          {"actions", result.foreign_actions},
                          {"sources", sources}};
  j["refused_commands"] = result.refused_commands;
  // Two live participants claiming one UAV while flying (sender_book.hpp): it stayed with
  // the one heard first.
  json conflicts = json::array();
  for (const Conflict& c : result.conflicts) {
    conflicts.push_back({{"uav", c.uav}, {"bound", c.bound.participant_hex()},
                         {"claimant", c.claimant.participant_hex()}});
  }
  j["conflicts"] = conflicts;
  const StepTimes t = step_times(result.step_us);
  j["step_time_us"] = {{"median", t.median_us}, {"p99", t.p99_us}, {"max", t.max_us},
                       {"steps", t.counted}};
  json uavs = json::array();
  for (const UavRecord& u : run.uavs()) {
    json x;
    x["uav_id"] = u.flags.uav_id;
    x["role"] = world::to_string(u.role);
    x["alive"] = u.flags.alive;
    x["lost_at_step"] = u.lost_at_step;
    x["failsafe_steps"] = u.flags.failsafe_steps;
    x["missed_deadlines"] = u.flags.missed_deadlines;
    x["rejected_actions"] = u.flags.rejected_actions;
    // A lost UAV's last report (often "active") is not its state.
    x["state"] = u.scripted ? "scripted" : !u.flags.alive ? "lost" : u.seen ? link::to_string(u.last_status.state) : "never seen";
    x["model_checksum"] = u.last_status.model_checksum;
    x["onboard_failsafe_count"] = u.last_status.failsafe_count;
    x["shield_interventions"] = u.shield_interventions;  // from the actions' flags
    x["onboard_shield_interventions"] = u.last_status.shield_interventions;  // last status
    x["inference_us"] = u.last_status.inference_us;
    if (!u.last_status.detail.empty()) x["detail"] = u.last_status.detail;
    // Restarts (docs/runtime.md): rejoins, steps missed while lost, return -> flying again.
    x["rejoins"] = u.rejoins;
    x["rejoined_at_step"] = u.rejoined_at_step;
    x["lost_steps"] = run.lost_steps(u.flags.uav_id);  // with a loss that lasts to the end
    x["back_flying_s"] = u.back_flying_s;
    if (!u.report.empty()) x["report"] = u.report;
    uavs.push_back(x);
  }
  j["uavs"] = uavs;
  write_text_file(path, j.dump(2) + "\n");
}

void write_trajectory_svg(const std::string& path, const MissionRun& run,
                          const ReconTracker* recon) {
  const int n = run.num_agents();
  std::vector<std::vector<world::Vec2>> paths(n);
  for (const TrajectoryRow& r : run.trajectory()) paths[r.uav].push_back(r.p);
  std::vector<world::Role> roles;
  for (const UavRecord& u : run.uavs()) roles.push_back(u.role);
  std::string title = std::string(world::to_string(run.params().mission)) + ", seed " +
                      std::to_string(run.seed()) + ", " + std::to_string(run.step()) +
                      " steps over DDS";
  if (run.aborted_at() >= 0) title += ", aborted at step " + std::to_string(run.aborted_at());
  // Events: captures at the targets' positions, the abort at each UAV's last position, and
  // the places of every replace (with the step it took effect).
  std::vector<plot::Mark> marks;
  const std::vector<TrajectoryRow>& rows = run.trajectory();
  auto at = [&](int step, int uav) {
    const std::size_t k = static_cast<std::size_t>(step) * n + uav;
    return k < rows.size() ? rows[k].p : world::Vec2{};
  };
  for (int step : run.capture_steps()) {
    for (int i = 0; i < n; ++i) {
      if (run.uavs()[i].role == world::Role::kTarget) {
        marks.push_back({plot::Mark::kCapture, at(step, i), "capture @" + std::to_string(step)});
      }
    }
  }
  if (run.aborted_at() >= 0) {
    for (int i = 0; i < n; ++i) {
      marks.push_back({plot::Mark::kAbort, at(run.aborted_at(), i),
                       i == 0 ? "abort @" + std::to_string(run.aborted_at()) : ""});
    }
  }
  for (const ReplaceRecord& r : run.replaces()) {
    for (std::size_t k = 0; k < r.places.size(); ++k) {
      marks.push_back({plot::Mark::kPlace, r.places[k],
                       k == 0 ? "rev " + std::to_string(r.revision) + " @" + std::to_string(r.step)
                              : ""});
    }
  }
  plot::Coverage coverage;
  if (recon != nullptr) {
    title = "reconnaissance" + title.substr(title.find(','));
    coverage.area = recon->spec().area;
    coverage.radius = recon->spec().radius;
    coverage.planned = recon->plans().back().points;
    for (int i = 0; i < n; ++i) {
      const bool lost = i < run.params().num_uavs && !run.alive(i);
      coverage.footprints.push_back(lost ? world::Vec2{NAN, NAN} : run.state().p[i]);
    }
    char note[96];
    std::snprintf(note, sizeof note, "planned %.3f, covered %.3f", recon->planned_fraction(),
                  recon->covered_fraction());
    coverage.note = note;
  }
  plot::write_trajectory_svg(path, run.params(), run.initial_fixed(), paths, roles, title, marks,
                             recon != nullptr ? &coverage : nullptr);
}

}  // namespace swarm::groundstation
