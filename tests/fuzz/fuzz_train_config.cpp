// Fuzz target: the training config reader (swarm::trainer::load_train_config). The input
// is the config's text; if it holds a line "#MISSION", what follows that line is the
// mission file (written beside it as m.yaml), else m.yaml is a small valid mission. The
// corpus's configs say `mission: m.yaml`. The only accepted failure is ConfigError.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "swarm/trainer/config.hpp"

namespace {
constexpr char kDefaultMission[] = "mission: navigate\nworld:\n  uavs: 3\n";
constexpr char kSplit[] = "\n#MISSION\n";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t split = text.find(kSplit);
  std::string config = text;
  std::string mission = kDefaultMission;
  if (split != std::string::npos) {
    config = text.substr(0, split + 1);
    mission = text.substr(split + sizeof kSplit - 1);
  }
  swarm::fuzz::write_temp("m.yaml", mission.data(), mission.size());
  const std::string path = swarm::fuzz::write_temp("train.yaml", config.data(), config.size());
  try {
    const swarm::trainer::TrainConfig c = swarm::trainer::load_train_config(path);
    swarm::world::validate(c.params);
  } catch (const swarm::world::ConfigError&) {
  } catch (const std::exception& e) {
    swarm::fuzz::unexpected("train_config", e.what());
  }
  return 0;
}
