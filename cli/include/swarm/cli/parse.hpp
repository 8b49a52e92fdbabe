// Command-line parsing shared by every program: CLI11 with the project's exit statuses
// (docs/runtime.md): 0 after --help, 2 on a usage error (CLI11's own codes are 105-109),
// and a mistyped or missing subcommand names the valid ones.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstring>
#include <string>

namespace swarm::cli {

// Parses argv into `app`. Returns -1 when the program goes on, else the exit status.
inline int parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the help, or the error and "Run with --help ..."
    if (e.get_exit_code() == 0) return 0;
    const auto all = app.get_subcommands([](const CLI::App*) { return true; });
    if (!all.empty() && app.get_subcommands().empty()) {
      std::string names;
      for (const CLI::App* s : all) names += (names.empty() ? "" : ", ") + s->get_name();
      std::string self = app.get_name();
      self = self.substr(self.find_last_of('/') + 1);  // npos + 1 = 0
      // The first word that is not an option or an option's value: the mistyped subcommand.
      std::string typed;
      for (int i = 1; i < argc && typed.empty(); ++i) {
        const bool value = i > 1 && argv[i - 1][0] == '-' && !std::strchr(argv[i - 1], '=');
        if (argv[i][0] != '-' && !value) typed = argv[i];
      }
      if (!typed.empty()) std::fprintf(stderr, "%s: '%s' is not a subcommand\n", self.c_str(), typed.c_str());
      std::fprintf(stderr, "%s: valid subcommands: %s\n", self.c_str(), names.c_str());
    }
    return 2;
  }
}

}  // namespace swarm::cli

// Use in main() in place of CLI11_PARSE.
#define SWARM_CLI_PARSE(app, argc, argv)                          \
  do {                                                            \
    const int swarm_cli_rc_ = ::swarm::cli::parse(app, argc, argv); \
    if (swarm_cli_rc_ >= 0) return swarm_cli_rc_;                 \
  } while (0)
