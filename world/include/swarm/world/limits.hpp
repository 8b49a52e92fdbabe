// One set of limits for a mission: the mission and training config readers refuse what
// exceeds them (naming the key), world::validate enforces them, and the DDS messages are
// sized by them. The bounds in idl/swarm/msg/*.idl must equal these numbers:
// tests/world/test_limits.cpp reads every IDL file and fails when they disagree.
// No DDS here.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swarm::world {

// Agents in one mission (navigate UAVs; roundup pursuers plus targets). The IDL carries
// every agent's state, assignment and flags in sequence<..., 128>.
constexpr int kMaxAgents = 128;
// Landmarks (navigate) or obstacles (roundup): Mission.places is sequence<Point2, 128>.
// As many as agents: a navigate mission's landmarks default to its UAVs, so the largest
// navigate mission (kMaxAgents UAVs) fits without a `landmarks:` key.
constexpr int kMaxPlaces = 128;
// Bytes of one model file sent over DDS to a UAV (ModelDeploy.data is
// sequence<octet, 262144>; a shipped actor is about 80 KB).
constexpr int kMaxModelFileBytes = 262144;
// Roundup in groups (MissionParams::group_size): pursuers per group, and targets (the
// assignment searches every partition, so it stays small: 12!/(3!^4) = 369,600 at most).
constexpr int kMaxGroupSize = 8;
constexpr int kMaxGroupTargets = 4;
// Navigate in groups: at most this many UAVs, in any number of groups (the matching is a
// dynamic program over 2^N sets of landmarks; the most partitions of 12 landmarks, 15,400,
// are fours of 3; groups of 1 have one).
constexpr int kMaxNavGroupUavs = 12;
// Steps in one episode.
constexpr int kMaxEpisodeLength = 1000000;

// Memory one episode's record may take: the ground station keeps every agent's trajectory
// row and reward of every step (about kEpisodeBytesPerAgentStep bytes each), so a mission
// whose (episode_length + 1) x agents x that exceeds kMaxEpisodeBytes is refused when it is
// read, instead of ending in std::bad_alloc.
constexpr std::uint64_t kEpisodeBytesPerAgentStep = 64;
constexpr std::uint64_t kMaxEpisodeBytes = std::uint64_t{1} << 30;  // 1 GiB

// Estimated memory of one episode's record, bytes (see kMaxEpisodeBytes).
constexpr std::uint64_t episode_record_bytes(int episode_length, int agents) {
  return (static_cast<std::uint64_t>(episode_length) + 1) * static_cast<std::uint64_t>(agents) *
         kEpisodeBytesPerAgentStep;
}

// A config file (mission or training) is stored whole in every model file trained from it,
// whose text fields hold at most 1 MiB (policy::kMaxStringBytes): a longer file is refused
// when it is read, not after training.
constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;

// Error messages quote at most this many characters of a value or key from a file.
constexpr std::size_t kMaxQuotedChars = 64;

}  // namespace swarm::world
