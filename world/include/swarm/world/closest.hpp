// "Did you mean ...?" for a mistyped name: a config key (MapReader::finish) or a
// command-line option (swarm::cli::parse).
#pragma once

#include <string>
#include <vector>

namespace swarm::world {

// The name of `known` closest to `typed` by edit distance (insertions, deletions,
// substitutions and swaps of two neighbours, ignoring case), if it is close enough to be a
// typo: at most 1 edit for up to 4 characters, 2 up to 8, 3 beyond. "" when none is.
std::string closest_name(const std::string& typed, const std::vector<std::string>& known);

}  // namespace swarm::world
