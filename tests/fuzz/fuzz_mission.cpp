// Fuzz target: the mission YAML reader (swarm::world::load_mission_file) and, for
// `mission: reconnaissance`, the reader of its `reconnaissance:` section
// (swarm::plan::recon_of; parsing only, no planning); a world in groups is assigned its groups
// on a reset state (swarm/world/groups.hpp). The input is the file's text. The
// only accepted failure is ConfigError (which names file, key and line).
#include <cmath>
#include <cstdint>

#include "fuzz_support.hpp"
#include "swarm/plan/recon_config.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/groups.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      swarm::fuzz::write_temp("mission.yaml", reinterpret_cast<const char*>(data), size);
  try {
    const swarm::world::MissionFile m = swarm::world::load_mission_file(path);
    swarm::world::validate(m.params);  // what the reader returns is a valid world
    if (m.params.group_size > 0) {
      // Accepted groups can be assigned (roundup or navigate; world/groups.hpp): no throw.
      swarm::world::Rng rng(1);
      (void)swarm::world::assign_groups(m.params, swarm::world::reset(m.params, rng));
    }
    if (const auto spec = swarm::plan::recon_of(m)) {
      // What the section reader returns is a plannable area and footprint.
      if (spec->area.size() < 3 || !swarm::plan::polygon_problem(spec->area).empty()) {
        swarm::fuzz::unexpected("mission", "reconnaissance: accepted a bad polygon");
      }
      if (!(spec->radius > 0.0) || !std::isfinite(spec->radius)) {
        swarm::fuzz::unexpected("mission", "reconnaissance: accepted a footprint radius <= 0");
      }
    }
  } catch (const swarm::world::ConfigError&) {
  } catch (const std::exception& e) {
    swarm::fuzz::unexpected("mission", e.what());
  }
  return 0;
}
