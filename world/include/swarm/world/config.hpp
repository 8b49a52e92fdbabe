// YAML configuration: one reader that every program uses, so that unknown keys and
// out-of-range values are errors naming the file, the key and the line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "swarm/world/world.hpp"

namespace swarm::world {

// Message form: "FILE:LINE: KEY: what is wrong".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads one YAML map. Every getter records its key; finish() rejects the keys nobody read.
// The constructor refuses a key given twice and a key that is not a plain name; a getter
// refuses a null value (`key: ~`); messages quote at most 64 characters of a value.
class MapReader {
 public:
  // `where` is the dotted path of this map inside the file ("" for the top level).
  MapReader(const YAML::Node& node, std::string file, std::string where = "");

  // True when the key is present (even with a null value, which every getter refuses).
  bool has(const std::string& key) const;
  double get_double(const std::string& key, double def, double lo, double hi);
  int get_int(const std::string& key, int def, int lo, int hi);
  bool get_bool(const std::string& key, bool def);
  std::string get_string(const std::string& key, const std::string& def);
  // One of `allowed`; the error lists them.
  std::string get_choice(const std::string& key, const std::string& def,
                         const std::vector<std::string>& allowed);
  std::vector<double> get_doubles(const std::string& key);
  // A child map (empty reader when absent or null); the key counts as read.
  MapReader child(const std::string& key);
  // The raw node (undefined when absent, null when empty); the key counts as read.
  YAML::Node raw(const std::string& key);
  // Throws ConfigError for the first key that no getter asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  std::string full_key(const std::string& key) const;
  YAML::Node get_node(const std::string& key);     // refuses a null value
  YAML::Node get_section(const std::string& key);  // a null value is an empty section

  YAML::Node node_;
  std::string file_;
  std::string where_;
  std::vector<std::string> read_;
};

// A config file's text (world::read_file); throws ConfigError naming the file when it
// cannot be read.
std::string read_config_text(const std::string& path);
// Loads a YAML file; a syntax error becomes a ConfigError with file and line, and a file of
// more than kMaxConfigFileBytes (1 MiB) is refused.
YAML::Node load_yaml_file(const std::string& path);

// The `world:` section of a mission file (defaults from default_params(mission)).
MissionParams parse_world(MapReader& world, Mission mission);

// The `success:` section: when a flown mission counts as succeeded. The goal (navigate:
// every landmark occupied at the last step; roundup: a capture) must be met AND the
// collisions stay within these limits, counted over the whole episode.
// `count: avoidable` applies the limits to the collisions beyond the spawn floor
// (world::spawn_floor: the steps that pairs overlapping at reset must still overlap,
// whatever anyone does); `count: all` (the default) to every collision.
// The top-level `observation:` section (world::Observation): `kind: full` (the default) or
// `kind: local` with `neighbours`, `landmarks` and `range`.
Observation parse_observation(MapReader& observation);

struct SuccessRule {
  int max_collisions = 0;         // UAV-UAV overlapping pairs summed over steps
  int max_obstacle_contacts = 0;  // roundup: (pursuer, obstacle) overlapping pairs, summed
  bool avoidable_only = false;    // count: avoidable
};
SuccessRule parse_success(MapReader& success);

// A mission file: top-level `mission` (navigate|roundup|reconnaissance), `world` (the
// physics and counts), `success` (the rule above), `shield` (read by
// swarm::shield::parse_params) and `run` (read by the program that runs the mission, e.g.
// the ground station). `mission: reconnaissance` flies navigate physics (params.mission is
// kNavigate) to points planned from its `reconnaissance:` section (swarm::plan::recon_of).
struct MissionFile {
  std::string path;
  std::string kind;  // the `mission:` value as given
  MissionParams params;
  YAML::Node reconnaissance;  // null unless kind is reconnaissance
  SuccessRule success;
  YAML::Node shield;  // null when absent
  YAML::Node run;     // null when absent
};
MissionFile load_mission_file(const std::string& path);
// The same from a parsed document (e.g. the mission_config text stored in a model file);
// `what` names it in error messages.
MissionFile parse_mission(const YAML::Node& root, const std::string& what);

// A mission file's text for `p`: `mission:` and a `world:` map with every key, numbers with
// 17 significant digits, so that parse_world reads back exactly `p`. `comment` (one line or
// several) goes first, each line after "# ". The trainer stores it in model files: the
// world a model was trained in, its config's overrides applied.
std::string mission_yaml(const MissionParams& p, const std::string& comment);

}  // namespace swarm::world
