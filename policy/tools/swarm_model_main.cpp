// swarm-model: inspect and verify actor model files (docs/model-format.md), and make a
// randomly initialised one for testing the runtime before any training.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "swarm/cli/parse.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/world/config.hpp"

namespace {

void print_floats(const char* name, const std::vector<float>& v) {
  std::printf("%-15s [", name);
  for (std::size_t i = 0; i < v.size(); ++i) std::printf("%s%.6g", i ? ", " : "", v[i]);
  std::printf("]\n");
}

int info(const std::string& path, bool show_config) {
  using namespace swarm::policy;
  const std::vector<std::uint8_t> bytes = swarm::policy::read_model_file(path);
  const Actor a = decode_actor(bytes, path);  // verifies everything, or throws
  const ActorMeta& m = a.meta;
  std::printf("file            %s (%zu bytes)\n", path.c_str(), bytes.size());
  std::printf("status          valid (magic, version, checksum, dims, examples verified)\n");
  std::printf("checksum        %s (FNV-1a 64)\n", actor_checksum(bytes).c_str());
  std::printf("mission         %s\n", m.mission.c_str());
  std::printf("role            %s\n", m.role.c_str());
  std::printf("agent           %d of %d\n", m.agent_index, m.num_agents);
  std::printf("algorithm       %s\n", m.algorithm.c_str());
  std::printf("git commit      %s\n", m.git_commit.c_str());
  std::printf("observation     %d floats: %s\n", m.obs_dim, m.obs_layout.c_str());
  std::printf("action          %d floats\n", m.act_dim);
  std::printf("layers         ");
  std::size_t params = 0;
  for (const Layer& l : a.layers) {
    std::printf(" %d->%d %s", l.in_dim(), l.out_dim(), to_string(l.act));
    params += static_cast<std::size_t>(l.w.size() + l.b.size());
  }
  std::printf(" (%zu parameters)\n", params);
  std::printf("format version  %u\n", m.format_version);
  std::printf("examples        %zu verified (outputs within 1e-5)\n", m.num_examples());
  // The first example; `--config` shows every one.
  const std::size_t k_show = show_config ? m.num_examples() : 1;
  const std::size_t od = static_cast<std::size_t>(m.obs_dim), ad = static_cast<std::size_t>(m.act_dim);
  for (std::size_t k = 0; k < k_show; ++k) {
    print_floats("example input", std::vector<float>(m.example_input.begin() + k * od,
                                                     m.example_input.begin() + (k + 1) * od));
    print_floats("example output", std::vector<float>(m.example_output.begin() + k * ad,
                                                      m.example_output.begin() + (k + 1) * ad));
  }
  std::printf("train config    %zu bytes\n", m.train_config.size());
  std::printf("mission config  %zu bytes\n", m.mission_config.size());
  if (show_config) {
    std::printf("--- train config ---\n%s\n--- mission config ---\n%s\n", m.train_config.c_str(),
                m.mission_config.c_str());
  }
  return 0;
}

// `swarm-model random`: a randomly initialised actor, validated like any model file.
struct RandomArgs {
  std::string out;
  std::string hidden = "64,64";
  std::uint64_t seed = 1;
  bool shared = false;  // --mission is then a mission file
  swarm::policy::ActorMeta meta;
};

// --shared: the meta of a shared actor (issue 19) for the mission file a.meta.mission, which
// must observe locally: trained, as it were, at its N, with its text as mission_config.
void shared_meta(RandomArgs& a) {
  namespace sw = swarm::world;
  const std::string file = a.meta.mission;
  const sw::MissionFile mission = sw::load_mission_file(file);
  const sw::MissionParams& p = mission.params;
  if (p.mission != sw::Mission::kNavigate || p.group_size != 0 ||
      p.observation.kind != sw::ObservationKind::kLocal) {
    throw swarm::policy::ModelError(file + ": observation " + sw::to_string(p.observation) +
                                    ": a shared actor flies navigate without groups on a local observation "
                                    "(observation: {kind: local, ...})");
  }
  a.meta.mission = "navigate";
  a.meta.role = swarm::policy::kSharedRole;
  a.meta.agent_index = 0;
  a.meta.num_agents = p.num_uavs;
  a.meta.obs_dim = sw::obs_dim(p, 0);
  a.meta.obs_layout = sw::obs_layout(p, 0);
  a.meta.mission_config = sw::mission_yaml(p, "swarm-model random --shared --mission " + file);
}

int random_model(RandomArgs a) {
  using namespace swarm::policy;
  if (a.shared) shared_meta(a);
  a.meta.algorithm = "random";
  a.meta.git_commit = "unknown";
  std::vector<int> hidden;
  std::stringstream ss(a.hidden);
  for (std::string tok; std::getline(ss, tok, ',');) {
    char* end = nullptr;
    const long n = std::strtol(tok.c_str(), &end, 10);
    if (tok.empty() || *end != '\0' || n < 1 || n > 4096) {
      std::fprintf(stderr, "swarm-model: --hidden: '%s' is not a layer width in [1, 4096]\n", tok.c_str());
      return 2;
    }
    hidden.push_back(static_cast<int>(n));
  }
  save_actor(a.out, make_actor(a.meta, hidden, a.seed));
  std::printf("wrote %s\n", a.out.c_str());
  return 0;
}

int verify(const std::vector<std::string>& files) {
  int rc = 0;
  for (const std::string& f : files) {
    try {
      const std::vector<std::uint8_t> bytes = swarm::policy::read_model_file(f);
      swarm::policy::decode_actor(bytes, f);
      std::printf("%s: ok (checksum %s)\n", f.c_str(), swarm::policy::actor_checksum(bytes).c_str());
    } catch (const swarm::policy::ModelError& e) {
      std::printf("%s\n", e.what());
      rc = 1;
    }
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-model: print and verify actor model files (docs/model-format.md), or write a "
               "randomly initialised one for tests.\n"
               "Exit status: 0 when every file is valid, 1 when one is not, 2 on a usage error."};
  app.require_subcommand(1);

  std::string info_file;
  bool show_config = false;
  CLI::App* info_cmd = app.add_subcommand("info", "print a model's metadata and verify it");
  info_cmd->add_option("FILE", info_file, "model file (agent<i>.actor)")->required();
  info_cmd->add_flag("--config", show_config, "also print the embedded config texts and every example");

  std::vector<std::string> verify_files;
  CLI::App* verify_cmd = app.add_subcommand("verify", "verify model files; one line per file");
  verify_cmd->add_option("FILE", verify_files, "model files")->required();

  RandomArgs ra;
  CLI::App* random_cmd = app.add_subcommand("random", "write a randomly initialised actor (for tests)");
  random_cmd->add_option("--out", ra.out, "model file to write")->required();
  random_cmd->add_option("--mission", ra.meta.mission, "navigate | roundup; with --shared a mission file")
      ->required();
  random_cmd->add_flag("--shared", ra.shared,
                       "a shared actor (shared.actor) for the mission file --mission, whose "
                       "observation: is local; --role, --agent, --agents and --obs come from it");
  // Required without --shared, refused with it (random_cmd's callback).
  CLI::Option* per_uav[] = {
      random_cmd->add_option("--role", ra.meta.role, "uav | pursuer | target")
          ->check(CLI::IsMember({"uav", "pursuer", "target"})),
      random_cmd->add_option("--agent", ra.meta.agent_index, "agent index in [0, agents)")
          ->check(CLI::Range(0, 127)),
      random_cmd->add_option("--agents", ra.meta.num_agents, "agents in the mission")
          ->check(CLI::Range(1, 128)),
      random_cmd->add_option("--obs", ra.meta.obs_dim, "observation size, floats")
          ->check(CLI::Range(1, 100000))};
  random_cmd->callback([&ra, &per_uav] {
    for (CLI::Option* opt : per_uav) {
      if (ra.shared && opt->count() > 0) {
        throw CLI::ValidationError(opt->get_name(), "comes from the mission file with --shared");
      }
      if (!ra.shared && opt->count() == 0) throw CLI::RequiredError(opt->get_name());
    }
    if (!ra.shared && ra.meta.mission != "navigate" && ra.meta.mission != "roundup") {
      throw CLI::ValidationError("--mission", "'" + ra.meta.mission + "': navigate or roundup (a mission "
                                              "file needs --shared)");
    }
  });
  random_cmd->add_option("--hidden", ra.hidden, "hidden layer widths, comma-separated")
      ->capture_default_str();
  random_cmd->add_option("--seed", ra.seed, "weight seed")->capture_default_str();

  SWARM_CLI_PARSE(app, argc, argv);
  try {
    if (*info_cmd) return info(info_file, show_config);
    if (*verify_cmd) return verify(verify_files);
    if (*random_cmd) return random_model(ra);
  } catch (const swarm::policy::ModelError& e) {
    std::cerr << "swarm-model: " << e.what() << "\n";
    return 1;
  } catch (const swarm::world::ConfigError& e) {  // --shared: the mission file
    std::cerr << "swarm-model: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
