// Who may speak for which UAV, without DDS Security too (docs/security.md, "Binding"):
// the ground station binds each uav_id to the status writer that announced it first, and
// then takes that UAV's statuses only from that writer and its actions only from writers
// of the same participant (the same onboard process). Everything else claiming the UAV is
// refused and counted per source. A new writer is bound to a UAV only after the bound one
// lost its liveliness (a restarted onboard process: a rejoin). No DDS here: writers are
// named by their 16-byte GUID (12-byte participant prefix, 4-byte entity id).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace swarm::groundstation {

struct WriterId {
  std::array<std::uint8_t, 16> guid{};  // participant prefix (12 bytes), entity id (4)
  bool same_participant(const WriterId& o) const;
  bool operator==(const WriterId& o) const { return guid == o.guid; }
  // The participant prefix in hex (24 characters), for logs and summaries.
  std::string participant_hex() const;
};

enum class StatusVerdict {
  kAccepted,  // from the UAV's bound writer
  kBound,     // the first status for this UAV: its writer is bound now
  kRebound,   // a new writer after the bound one was lost: bound now (a rejoin)
  kForeign,   // another writer while the bound one lives: refused, counted
};

class SenderBook {
 public:
  // One entry per possible uav_id (0..max_uavs-1) and per source counted; preallocated.
  explicit SenderBook(int max_uavs = 128, std::size_t max_sources = 32);

  // A status that claims `uav`, written by `w`. `uav` must be in [0, max_uavs).
  StatusVerdict on_status(int uav, const WriterId& w);
  // An action that claims `uav`, written by `w`: true when it may be used (from the
  // bound status writer's participant, or `uav` has no binding at all: the mission then
  // judges the id). False: refused and counted.
  bool action_ok(int uav, const WriterId& w);
  // The writer `w` lost its liveliness or unmatched: every UAV bound to it (now open to a
  // new writer), empty when none. One onboard process hosting several UAVs (--uav 0-5)
  // writes all their statuses with one writer, so all of them are bound to it. The
  // vector is the book's own (preallocated), valid until the next call.
  const std::vector<int>& on_writer_lost(const WriterId& w);
  // The liveliness of `w` is back: the UAVs bound to it whose binding was lost (held
  // again), empty when none; the same vector as on_writer_lost's.
  const std::vector<int>& on_writer_back(const WriterId& w);
  bool bound(int uav) const;
  bool lost(int uav) const;

  // Refused samples of one source (a participant), with the UAV it last claimed.
  struct Source {
    WriterId participant;  // the entity id bytes are zero
    int uav = -1;
    std::uint64_t statuses = 0;
    std::uint64_t actions = 0;
  };
  const std::vector<Source>& sources() const { return sources_; }
  std::uint64_t refused_statuses() const { return refused_statuses_; }
  std::uint64_t refused_actions() const { return refused_actions_; }
  // Refused samples from sources beyond max_sources (counted in the totals only).
  std::uint64_t uncounted_sources() const { return uncounted_; }
  // The last refusal's running count for its source (for a log that prints 1, 2, 4, 8...).
  std::uint64_t last_source_count() const { return last_count_; }

 private:
  struct Binding {
    bool bound = false;
    bool lost = false;
    WriterId writer;  // the status writer
  };
  void count(int uav, const WriterId& w, bool status);

  std::vector<Binding> uavs_;
  std::vector<int> changed_;  // on_writer_lost / on_writer_back's answer
  std::vector<Source> sources_;
  std::size_t max_sources_;
  std::uint64_t refused_statuses_ = 0;
  std::uint64_t refused_actions_ = 0;
  std::uint64_t uncounted_ = 0;
  std::uint64_t last_count_ = 0;
};

}  // namespace swarm::groundstation
