// swarm-model: inspect and verify actor model files (docs/model-format.md), and make a
// randomly initialised one for testing the runtime before any training.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"

namespace {

constexpr const char* kUsage = R"(usage:
  swarm-model info FILE [--config]   print a model's metadata and verify it
                                     (--config also prints the embedded config texts
                                     and every example)
  swarm-model verify FILE...         verify model files; prints one line per file
  swarm-model random --out FILE --mission navigate|roundup --role uav|pursuer|target
                     --agent I --agents N --obs D [--hidden 64,64] [--seed S]
                                     write a randomly initialised actor (for tests)
  swarm-model --help

Exit status: 0 when every file is valid, 1 when one is not, 2 on a usage error.
)";

int usage_error(const std::string& msg) {
  std::cerr << "swarm-model: " << msg << "\n\n" << kUsage;
  return 2;
}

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

int random_model(int argc, char** argv) {
  using namespace swarm::policy;
  ActorMeta meta;
  std::string out;
  std::string hidden_text = "64,64";
  std::uint64_t seed = 1;
  meta.algorithm = "random";
  meta.git_commit = "unknown";
  for (int i = 2; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) return usage_error("missing value for " + key);
    const std::string val = argv[++i];
    if (key == "--out")
      out = val;
    else if (key == "--mission")
      meta.mission = val;
    else if (key == "--role")
      meta.role = val;
    else if (key == "--agent")
      meta.agent_index = std::atoi(val.c_str());
    else if (key == "--agents")
      meta.num_agents = std::atoi(val.c_str());
    else if (key == "--obs")
      meta.obs_dim = std::atoi(val.c_str());
    else if (key == "--hidden")
      hidden_text = val;
    else if (key == "--seed")
      seed = std::strtoull(val.c_str(), nullptr, 10);
    else
      return usage_error("unknown option " + key);
  }
  if (out.empty()) return usage_error("random needs --out FILE");
  std::vector<int> hidden;
  std::stringstream ss(hidden_text);
  for (std::string tok; std::getline(ss, tok, ',');) hidden.push_back(std::atoi(tok.c_str()));
  save_actor(out, make_actor(meta, hidden, seed));
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("missing command");
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::cout << kUsage;
    return 0;
  }
  try {
    if (cmd == "info") {
      std::string path;
      bool show_config = false;
      for (int i = 2; i < argc; ++i) {
        if (std::strcmp(argv[i], "--config") == 0)
          show_config = true;
        else if (path.empty())
          path = argv[i];
        else
          return usage_error("info takes one FILE");
      }
      if (path.empty()) return usage_error("info needs a FILE");
      return info(path, show_config);
    }
    if (cmd == "verify") {
      if (argc < 3) return usage_error("verify needs at least one FILE");
      int rc = 0;
      for (int i = 2; i < argc; ++i) {
        try {
          const std::vector<std::uint8_t> bytes = swarm::policy::read_model_file(argv[i]);
          swarm::policy::decode_actor(bytes, argv[i]);
          std::printf("%s: ok (checksum %s)\n", argv[i],
                      swarm::policy::actor_checksum(bytes).c_str());
        } catch (const swarm::policy::ModelError& e) {
          std::printf("%s\n", e.what());
          rc = 1;
        }
      }
      return rc;
    }
    if (cmd == "random") return random_model(argc, argv);
  } catch (const swarm::policy::ModelError& e) {
    std::cerr << "swarm-model: " << e.what() << "\n";
    return 1;
  }
  return usage_error("unknown command '" + cmd + "'");
}
