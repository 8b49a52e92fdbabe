#include "swarm/groundstation/run_config.hpp"

#include "swarm/world/limits.hpp"

namespace swarm::groundstation {

const char* to_string(Mode m) { return m == Mode::kLockstep ? "lockstep" : "realtime"; }

RunConfig parse_run(const YAML::Node& run, const std::string& file, int agents) {
  RunConfig c;
  if (!run || run.IsNull()) return c;
  world::MapReader r(run, file, "run");
  // Seeds up to 2^31: the seed rule (world::episode_seed) puts it in the high 32 bits.
  c.seed = static_cast<std::uint64_t>(r.get_int("seed", 1, 0, 2147483647));
  c.mode = r.get_choice("mode", "lockstep", {"lockstep", "realtime"}) == "lockstep"
               ? Mode::kLockstep
               : Mode::kRealtime;
  c.rate_hz = r.get_double("rate_hz", c.rate_hz, 0.1, 10000.0);
  c.ready_timeout = r.get_double("ready_timeout", c.ready_timeout, 0.1, 3600.0);
  c.action_timeout = r.get_double("action_timeout", c.action_timeout, 0.001, 600.0);
  c.steps = r.get_int("steps", 0, 0, world::kMaxEpisodeLength);
  if (agents > 0 && world::episode_record_bytes(c.steps, agents) > world::kMaxEpisodeBytes) {
    r.fail("steps", std::to_string(c.steps) + " steps of " + std::to_string(agents) +
                        " agents need about " +
                        std::to_string(world::episode_record_bytes(c.steps, agents) >> 20) +
                        " MiB for the mission's record, more than the 1 GiB limit (limits.hpp)");
  }
  if (r.has("models")) {
    const YAML::Node models = r.raw("models");
    if (!models.IsSequence()) r.fail("models", "expected a list of file names");
    for (const YAML::Node& m : models) c.models.push_back(m.as<std::string>());
  }
  if (r.has("model_checksums")) {
    const YAML::Node sums = r.raw("model_checksums");
    if (!sums.IsSequence()) r.fail("model_checksums", "expected a list of checksums, one per UAV");
    for (const YAML::Node& m : sums) {
      const std::string s = m.IsScalar() ? m.Scalar() : "?";
      const bool hex = (s.empty() || s.size() == 16) &&
                       s.find_first_not_of("0123456789abcdef") == std::string::npos;
      if (!hex) {
        throw world::ConfigError(file + ":" + std::to_string(m.Mark().line + 1) +
                                 ": run.model_checksums: '" + s +
                                 "' is not 16 lower-case hex digits (or \"\" for any model)");
      }
      c.model_checksums.push_back(s);
    }
    if (agents > 0 && static_cast<int>(c.model_checksums.size()) > agents) {
      r.fail("model_checksums", std::to_string(c.model_checksums.size()) + " checksums for " +
                                    std::to_string(agents) + " UAVs");
    }
  }
  r.finish();
  return c;
}

}  // namespace swarm::groundstation
