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

}  // namespace swarm::shield
