#include <cstdio>
#include <stdexcept>

#include "swarm/shield/shield.hpp"

namespace swarm::shield {

Params parse_params(const YAML::Node& node, const std::string& file) {
  Params p;
  if (!node || node.IsNull()) return p;
  world::MapReader r(node, file, "shield");
  p.enabled = r.get_bool("enabled", p.enabled);
  p.margin = r.get_double("margin", p.margin, 0.0, 10.0);
  p.horizon = r.get_int("horizon", p.horizon, 1, kMaxHorizon);
  p.contacts = r.get_bool("contacts", p.contacts);
  p.crowd = r.get_bool("crowd", p.crowd);
  r.finish();
  validate(p);
  return p;
}

std::string describe(const Params& shield, const world::SuccessRule& success) {
  char text[256];
  if (shield.enabled) {
    std::snprintf(text, sizeof text,
                  "shield on (margin %g m, horizon %d steps, contacts %s, crowd %s)", shield.margin,
                  shield.horizon, shield.contacts ? "on" : "off", shield.crowd ? "on" : "off");
  } else {
    std::snprintf(text, sizeof text, "shield off");
  }
  std::string s = text;
  std::snprintf(text, sizeof text,
                "; success: the goal with at most %d %scollisions, %d obstacle contacts",
                success.max_collisions, success.avoidable_only ? "avoidable " : "",
                success.max_obstacle_contacts);
  return s + text;
}

}  // namespace swarm::shield
