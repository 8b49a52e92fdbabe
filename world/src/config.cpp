#include "swarm/world/config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "swarm/world/closest.hpp"
#include "swarm/world/file.hpp"
#include "swarm/world/limits.hpp"

namespace swarm::world {
namespace {

std::string line_of(const YAML::Mark& mark) {
  return mark.line >= 0 ? std::to_string(mark.line + 1) : "?";
}

// A value or key from the file as an error message quotes it: at most kMaxQuotedChars.
std::string quoted(const std::string& s) {
  if (s.size() <= kMaxQuotedChars) return s;
  return s.substr(0, kMaxQuotedChars) + "... (" + std::to_string(s.size()) + " bytes)";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

MapReader::MapReader(const YAML::Node& node, std::string file, std::string where)
    : node_(node), file_(std::move(file)), where_(std::move(where)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(file_ + ":" + line_of(node_.Mark()) + ": " +
                      (where_.empty() ? std::string("top level") : where_) +
                      ": expected a map of key: value");
  }
  if (!node_ || !node_.IsMap()) return;
  // yaml-cpp keeps every entry of a map but looks a key up by its first one, so a repeated
  // key would silently lose its later value: refuse it, and keys that are not plain names.
  std::vector<std::pair<std::string, int>> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string at = file_ + ":" + line_of(it->first.Mark()) + ": ";
    const std::string in = where_.empty() ? std::string("top level") : where_;
    if (!it->first.IsScalar()) {
      throw ConfigError(at + in + ": a key must be a plain name, not a list or map");
    }
    const std::string key = it->first.Scalar();
    for (const auto& [name, line] : seen) {
      if (name == key) {
        throw ConfigError(at + quoted(full_key(key)) + ": duplicate key (first on line " +
                          std::to_string(line) + "); give each key once");
      }
    }
    seen.emplace_back(key, it->first.Mark().line + 1);
  }
}

std::string MapReader::full_key(const std::string& key) const {
  return where_.empty() ? key : where_ + "." + key;
}

void MapReader::fail(const std::string& key, const std::string& what) const {
  YAML::Mark mark = node_ ? node_.Mark() : YAML::Mark::null_mark();
  if (node_ && node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (it->first.Scalar() == key) {
        mark = it->second.Mark();
        break;
      }
    }
  }
  throw ConfigError(file_ + ":" + line_of(mark) + ": " + full_key(key) + ": " + what);
}

bool MapReader::has(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return false;
  const YAML::Node& map = node_;
  const YAML::Node n = map[key];
  return n.IsDefined();
}

YAML::Node MapReader::get_node(const std::string& key) {
  read_.push_back(key);
  if (!has(key)) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& map = node_;
  const YAML::Node n = map[key];
  // `key: ~` or `key:` with nothing after it is a mistake, not a request for the default.
  if (n.IsNull()) fail(key, "has no value (null); give a value, or remove the key for the default");
  return n;
}

YAML::Node MapReader::get_section(const std::string& key) {
  read_.push_back(key);
  if (!has(key)) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& map = node_;
  return map[key];  // an empty section (null) reads as an empty map
}

double MapReader::get_double(const std::string& key, double def, double lo, double hi) {
  const YAML::Node n = get_node(key);
  if (!n) return def;
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(key, "expected a number");
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream os;
    os << "value " << quoted(n.Scalar()) << " is out of range [" << lo << ", " << hi << "]";
    fail(key, os.str());
  }
  return v;
}

int MapReader::get_int(const std::string& key, int def, int lo, int hi) {
  const YAML::Node n = get_node(key);
  if (!n) return def;
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
    fail(key, "expected an integer");
  }
  if (v < lo || v > hi) {
    fail(key, "value " + quoted(n.Scalar()) + " is out of range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

bool MapReader::get_bool(const std::string& key, bool def) {
  const YAML::Node n = get_node(key);
  if (!n) return def;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false");
  return v;
}

std::string MapReader::get_string(const std::string& key, const std::string& def) {
  const YAML::Node n = get_node(key);
  if (!n) return def;
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::string MapReader::get_choice(const std::string& key, const std::string& def,
                                  const std::vector<std::string>& allowed) {
  const std::string v = get_string(key, def);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    fail(key, "'" + quoted(v) + "' is not one of: " + join(allowed));
  }
  return v;
}

std::vector<double> MapReader::get_doubles(const std::string& key) {
  const YAML::Node n = get_node(key);
  std::vector<double> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  for (const auto& item : n) {
    double v = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
      fail(key, "expected a list of finite numbers");
    }
    out.push_back(v);
  }
  return out;
}

MapReader MapReader::child(const std::string& key) {
  return MapReader(get_section(key), file_, full_key(key));
}

YAML::Node MapReader::raw(const std::string& key) { return get_section(key); }

void MapReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) {
      // The keys read here are the ones this map may hold (for this mission).
      const std::string near = closest_name(key, read_);
      throw ConfigError(file_ + ":" + line_of(it->first.Mark()) + ": " + quoted(full_key(key)) +
                        ": unknown key" + (near.empty() ? "" : " (did you mean " + full_key(near) + "?)"));
    }
  }
}

std::string read_config_text(const std::string& path) {
  try {
    return read_file(path);
  } catch (const FileError& e) {
    throw ConfigError(e.what());
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  // Read at most one byte past the limit, so a huge file is refused without reading it all.
  std::string text(kMaxConfigFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path + ": read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigFileBytes) {
    throw ConfigError(path + ": more than 1 MiB; a config file may have at most 1 MiB (a model "
                      "file stores it whole)");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + line_of(e.mark) + ": YAML syntax error: " + e.msg);
  }
}

namespace {

void read_kind(MapReader& r, AgentKind& k) {
  k.size = r.get_double("size", k.size, 1e-6, 10.0);
  k.accel = r.get_double("accel", k.accel, 0.0, 1000.0);
  k.max_speed = r.get_double("max_speed", k.max_speed, 0.0, 1000.0);
  r.finish();
}

}  // namespace

MissionParams parse_world(MapReader& w, Mission mission) {
  MissionParams p = default_params(mission);
  // Counts: swarm/world/limits.hpp (what the DDS messages carry).
  p.num_uavs = w.get_int(mission == Mission::kNavigate ? "uavs" : "pursuers", p.num_uavs, 1,
                         mission == Mission::kNavigate ? kMaxAgents : kMaxAgents - 1);
  if (mission == Mission::kNavigate) {
    p.num_landmarks = w.get_int("landmarks", p.num_uavs, 1, kMaxPlaces);
    if (p.num_landmarks > kMaxPlaces) {
      w.fail("landmarks", "defaults to uavs (" + std::to_string(p.num_uavs) +
                              "), more than " + std::to_string(kMaxPlaces) +
                              " landmarks; give landmarks in [1, " + std::to_string(kMaxPlaces) +
                              "]");
    }
    p.landmark_size = w.get_double("landmark_size", p.landmark_size, 1e-6, 10.0);
    p.landmark_spawn = w.get_double("landmark_spawn", p.landmark_spawn, 1e-6, 100.0);
    p.occupy_radius = w.get_double("occupy_radius", p.occupy_radius, 1e-6, 10.0);
    MapReader uav = w.child("uav");
    read_kind(uav, p.uav);
    // Groups (docs/world.md "Strikes and groups"): UAVs and landmarks in groups of group_size.
    p.group_size = w.get_int("group_size", p.group_size, 0, kMaxGroupSize);
    if (p.group_size > 0 && (p.num_uavs % p.group_size != 0 || p.num_landmarks != p.num_uavs)) {
      w.fail("group_size", std::to_string(p.num_uavs) + " UAVs and " + std::to_string(p.num_landmarks) +
                               " landmarks do not make groups of " + std::to_string(p.group_size) +
                               " (uavs = landmarks = group_size x groups)");
    }
    if (p.group_size > 0 && p.num_uavs > kMaxNavGroupUavs) {
      w.fail("group_size", "navigate groups fly at most " + std::to_string(kMaxNavGroupUavs) + " UAVs, not " +
                               std::to_string(p.num_uavs) + " UAVs in groups of " + std::to_string(p.group_size));
    }
  } else {
    p.num_targets = w.get_int("targets", p.num_targets, 1, kMaxAgents - p.num_uavs);
    p.num_obstacles = w.get_int("obstacles", p.num_obstacles, 0, kMaxPlaces);
    p.obstacle_size = w.get_double("obstacle_size", p.obstacle_size, 1e-6, 10.0);
    p.obstacle_spawn = w.get_double("obstacle_spawn", p.obstacle_spawn, 1e-6, 100.0);
    MapReader pursuer = w.child("pursuer");
    read_kind(pursuer, p.uav);
    MapReader target = w.child("target");
    read_kind(target, p.target);
    p.strike = w.get_bool("strike", p.strike);
    p.group_size = w.get_int("group_size", p.group_size, 0, kMaxGroupSize);
    if (p.group_size > 0 && p.num_uavs != p.group_size * p.num_targets) {
      w.fail("group_size", std::to_string(p.group_size) + " x " + std::to_string(p.num_targets) +
                               " targets is not the " + std::to_string(p.num_uavs) + " pursuers");
    }
    if (p.group_size > 0 && p.num_targets > kMaxGroupTargets) {
      w.fail("group_size", "groups fly at most " + std::to_string(kMaxGroupTargets) + " targets, not " +
                               std::to_string(p.num_targets));
    }
  }
  p.agent_spawn = w.get_double("agent_spawn", p.agent_spawn, 1e-6, 100.0);
  p.spawn_separation = w.get_double("spawn_separation", p.spawn_separation, 0.0, 100.0);
  p.dt = w.get_double("dt", p.dt, 1e-6, 1.0);
  p.damping = w.get_double("damping", p.damping, 0.0, 0.999);
  p.contact_force = w.get_double("contact_force", p.contact_force, 0.0, 1e6);
  p.contact_margin = w.get_double("contact_margin", p.contact_margin, 1e-9, 1.0);
  p.episode_length = w.get_int("episode_length", p.episode_length, 1, kMaxEpisodeLength);
  const std::uint64_t record = episode_record_bytes(p.episode_length, num_agents(p));
  if (record > kMaxEpisodeBytes) {
    w.fail("episode_length",
           std::to_string(p.episode_length) + " steps of " + std::to_string(num_agents(p)) +
               " agents need about " + std::to_string(record >> 20) +
               " MiB for the episode's record, more than the 1 GiB limit (limits.hpp); "
               "shorten the episode or fly fewer agents");
  }
  p.reward = reward_scheme_from_string(
      w.get_choice("reward", to_string(p.reward), {"standard", "paper", "alloc"}));
  p.reward_margin = w.get_double("reward_margin", p.reward_margin, 0.0, 1.0);
  p.reward_margin_ramp = w.get_bool("reward_margin_ramp", p.reward_margin_ramp);
  w.finish();
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(w.file() + ": world." + e.what());
  }
  return p;
}

Observation parse_observation(MapReader& r) {
  Observation o;
  const std::string kind = r.get_choice("kind", "full", {"full", "local"});
  if (kind == "local") {
    o.kind = ObservationKind::kLocal;
    if (!r.has("landmarks")) r.fail("landmarks", "missing: kind: local needs neighbours, landmarks and range");
    if (!r.has("range")) r.fail("range", "missing: kind: local needs neighbours, landmarks and range");
    o.neighbours = r.get_int("neighbours", 0, 0, kMaxLocalSlots);
    o.landmarks = r.get_int("landmarks", 0, 1, kMaxLocalSlots);
    o.range = r.get_double("range", 0.0, 1e-6, 1000.0);
  } else {
    for (const char* key : {"neighbours", "landmarks", "range"}) {
      if (r.has(key)) r.fail(key, "only for kind: local");
    }
  }
  r.finish();
  return o;
}

SuccessRule parse_success(MapReader& r) {
  SuccessRule s;
  s.max_collisions = r.get_int("max_collisions", s.max_collisions, 0, 1000000000);
  s.max_obstacle_contacts =
      r.get_int("max_obstacle_contacts", s.max_obstacle_contacts, 0, 1000000000);
  s.avoidable_only = r.get_choice("count", "all", {"all", "avoidable"}) == "avoidable";
  r.finish();
  return s;
}

MissionFile load_mission_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root || root.IsNull()) throw ConfigError(path + ": the file is empty");
  return parse_mission(root, path);
}

MissionFile parse_mission(const YAML::Node& root, const std::string& path) {
  MapReader top(root, path);
  if (!top.has("mission")) top.fail("mission", "missing (navigate, roundup or reconnaissance)");
  MissionFile out;
  out.kind = top.get_choice("mission", "navigate", {"navigate", "roundup", "reconnaissance"});
  const bool recon = out.kind == "reconnaissance";
  const Mission mission = recon ? Mission::kNavigate : mission_from_string(out.kind);
  if (recon && !top.has("reconnaissance")) {
    top.fail("reconnaissance", "missing: mission: reconnaissance needs its area and footprint");
  }
  if (!recon && top.has("reconnaissance")) {
    top.fail("reconnaissance", "only for mission: reconnaissance");
  }
  if (recon) out.reconnaissance = top.raw("reconnaissance");
  MapReader world = top.child("world");
  out.path = path;
  out.params = parse_world(world, mission);
  if (top.has("observation")) {
    MapReader obs = top.child("observation");
    out.params.observation = parse_observation(obs);
    try {
      validate(out.params);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(path + ": " + e.what());
    }
  }
  MapReader success = top.child("success");
  out.success = parse_success(success);
  out.shield = top.raw("shield");
  out.run = top.raw("run");
  top.finish();
  return out;
}

namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string kind_yaml(const AgentKind& k) {
  return "{size: " + num(k.size) + ", accel: " + num(k.accel) +
         ", max_speed: " + num(k.max_speed) + "}";
}

}  // namespace

std::string mission_yaml(const MissionParams& p, const std::string& comment) {
  std::ostringstream os;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) os << "# " << line << "\n";
  const bool nav = p.mission == Mission::kNavigate;
  os << "mission: " << to_string(p.mission) << "\nworld:\n";
  if (nav) {
    os << "  uavs: " << p.num_uavs << "\n  landmarks: " << p.num_landmarks
       << "\n  landmark_size: " << num(p.landmark_size)
       << "\n  landmark_spawn: " << num(p.landmark_spawn)
       << "\n  occupy_radius: " << num(p.occupy_radius) << "\n  uav: " << kind_yaml(p.uav)
       << "\n";
    if (p.group_size > 0) os << "  group_size: " << p.group_size << "\n";  // absent without groups
  } else {
    os << "  pursuers: " << p.num_uavs << "\n  targets: " << p.num_targets
       << "\n  obstacles: " << p.num_obstacles << "\n  obstacle_size: " << num(p.obstacle_size)
       << "\n  obstacle_spawn: " << num(p.obstacle_spawn)
       << "\n  pursuer: " << kind_yaml(p.uav) << "\n  target: " << kind_yaml(p.target) << "\n";
    // Absent in older model files, and in every world without strikes or groups.
    if (p.strike) os << "  strike: true\n";
    if (p.group_size > 0) os << "  group_size: " << p.group_size << "\n";
  }
  os << "  agent_spawn: " << num(p.agent_spawn) << "\n";
  if (p.spawn_separation > 0) os << "  spawn_separation: " << num(p.spawn_separation) << "\n";  // MPE: absent
  os << "  dt: " << num(p.dt)
     << "\n  damping: " << num(p.damping) << "\n  contact_force: " << num(p.contact_force)
     << "\n  contact_margin: " << num(p.contact_margin)
     << "\n  episode_length: " << p.episode_length << "\n  reward: " << to_string(p.reward)
     << "\n  reward_margin: " << num(p.reward_margin) << "\n";
  if (p.reward_margin_ramp) os << "  reward_margin_ramp: true\n";  // absent in older model files
  if (p.observation.kind == ObservationKind::kLocal) {  // absent for MPE's full observation
    os << "observation: {kind: local, neighbours: " << p.observation.neighbours
       << ", landmarks: " << p.observation.landmarks << ", range: " << num(p.observation.range) << "}\n";
  }
  return os.str();
}

}  // namespace swarm::world
