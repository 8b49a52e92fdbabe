// Command-line parsing shared by every program: CLI11 with the project's exit statuses
// (docs/runtime.md): 0 after --help, 2 on a usage error (CLI11's own codes are 105-109),
// a mistyped or missing subcommand names the valid ones, and a mistyped option the closest
// existing one ("did you mean --episodes?").
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "swarm/world/closest.hpp"

namespace swarm::cli {

// Every long option name of `app` and its subcommands, as typed: --name.
inline void option_names(const CLI::App& app, std::vector<std::string>& out) {
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& n : o->get_lnames()) out.push_back("--" + n);
  }
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) {
    option_names(*s, out);
  }
}

// After a usage error: for each option in argv that no (sub)command has, the
// closest one that exists, if it is close enough to be a typo (world::closest_name).
inline void suggest_options(const CLI::App& app, int argc, char** argv, const std::string& self) {
  std::vector<std::string> known;
  option_names(app, known);
  for (int i = 1; i < argc; ++i) {
    // Long options only: a one-letter option is one edit from every other one.
    std::string typed = argv[i];
    if (typed.size() < 3 || typed.compare(0, 2, "--") != 0) continue;
    typed = typed.substr(0, typed.find('='));
    if (std::find(known.begin(), known.end(), typed) != known.end()) continue;
    const std::string near = world::closest_name(typed, known);
    if (near.empty()) continue;
    std::fprintf(stderr, "%s: unknown option %s; did you mean %s?\n", self.c_str(), typed.c_str(),
                 near.c_str());
  }
}

// Parses argv into `app`. Returns -1 when the program goes on, else the exit status.
inline int parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the help, or the error and "Run with --help ..."
    if (e.get_exit_code() == 0) return 0;
    {
      std::string self = app.get_name();
      self = self.substr(self.find_last_of('/') + 1);  // npos + 1 = 0
      // Also after another error (a required option missing: the one mistyped, perhaps).
      suggest_options(app, argc, argv, self);
    }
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
