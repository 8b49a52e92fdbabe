// Fuzz target: the mission YAML reader (swarm::world::load_mission_file). The input is the
// file's text. The only accepted failure is ConfigError (which names file, key and line).
#include <cstdint>

#include "fuzz_support.hpp"
#include "swarm/world/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      swarm::fuzz::write_temp("mission.yaml", reinterpret_cast<const char*>(data), size);
  try {
    const swarm::world::MissionFile m = swarm::world::load_mission_file(path);
    swarm::world::validate(m.params);  // what the reader returns is a valid world
  } catch (const swarm::world::ConfigError&) {
  } catch (const std::exception& e) {
    swarm::fuzz::unexpected("mission", e.what());
  }
  return 0;
}
