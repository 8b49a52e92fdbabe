// Who may speak for which UAV, without DDS Security too (docs/security.md, "Binding";
// docs/runtime.md, "Restart or conflict"): the ground station binds each uav_id to the
// status writer that announced it first, and then takes that UAV's statuses only from that
// writer and its actions only from writers of the same participant (the same onboard
// process). A second participant that announces a bound UAV is a claimant: its status and
// its latest action are held, neither used nor refused yet, until one of the two is gone:
//   - the bound writer loses its liveliness (or unmatches): a restart. The claimant is bound
//     at once and its held status and action are used (its answer to the step in flight
//     counts; the onboard never answers a step twice).
//   - the claimant's writer loses its liveliness: the claim is withdrawn, its held samples
//     refused (counted for its source).
//   - both are still alive kClaimWindow after the claim: a conflict, two live participants
//     claiming one UAV. Reported once (naming both); the UAV stays with the bound writer
//     and the claimant's samples are refused and counted from then on. Before the start the
//     ground station refuses to fly (controller.cpp).
// Anything else claiming a UAV is refused and counted per source. No DDS here: writers are
// named by their 16-byte GUID (12-byte participant prefix, 4-byte entity id), times are
// passed in (ns on the caller's steady clock).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/link/messages.hpp"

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
  kClaimed,   // a second participant while the bound writer lives: held (a new claim)
  kHeld,      // the pending claimant again: its status replaces the held one
  kForeign,   // refused, counted: a third writer, or a claimant in conflict
};

enum class ActionVerdict {
  kUse,      // from the bound participant, or for a UAV with no binding (the mission judges)
  kHeld,     // from the pending claimant's participant: kept until the claim is settled
  kRefused,  // counted
};

// Two live participants claiming one UAV.
struct Conflict {
  int uav = -1;
  WriterId bound;     // the status writer bound first
  WriterId claimant;  // the other one
};

class SenderBook {
 public:
  // A claim becomes a conflict when both writers are still alive this long after it:
  // three status-writer leases (500 ms, config/qos), so a killed process's writer has
  // lapsed well before it.
  static constexpr std::int64_t kClaimWindowNs = 1'500'000'000;

  // One entry per possible uav_id (0..max_uavs-1) and per source counted; preallocated.
  explicit SenderBook(int max_uavs = 128, std::size_t max_sources = 32);

  // A status that claims `uav`, written by `w`, at `now_ns`. `uav` must be in
  // [0, max_uavs). kClaimed / kHeld keep `s` (held_status).
  StatusVerdict on_status(int uav, const WriterId& w, const link::AgentStatusMsg& s,
                          std::int64_t now_ns);
  StatusVerdict on_status(int uav, const WriterId& w) { return on_status(uav, w, {}, 0); }
  // An action that claims `a.uav_id`, written by `w`; kHeld keeps it (held_action).
  ActionVerdict on_action(const link::ActionMsg& a, const WriterId& w);
  // An action that claims `uav`, written by `w`: true when it may be used (from the
  // bound status writer's participant, or `uav` has no binding at all: the mission then
  // judges the id). False: refused and counted. Holds nothing.
  bool action_ok(int uav, const WriterId& w);
  // The writer `w` lost its liveliness or unmatched: every UAV bound to it, empty when
  // none. One onboard process hosting several UAVs (--uav 0-5) writes all their statuses
  // with one writer, so all of them are bound to it. Those with a pending claimant are
  // bound to it at once (promoted(): a restart), the others are open to a new writer. A
  // claim by `w` is withdrawn. The vector is the book's own, valid until the next call.
  const std::vector<int>& on_writer_lost(const WriterId& w);
  // The UAVs of the last on_writer_lost whose claimant was bound: take held_status and
  // held_action (if any) of each and use them.
  const std::vector<int>& promoted() const { return promoted_; }
  // The liveliness of `w` is back: the UAVs bound to it whose binding was lost (held
  // again), empty when none; the same vector as on_writer_lost's.
  const std::vector<int>& on_writer_back(const WriterId& w);
  // Claims older than kClaimWindowNs at `now_ns` with both writers alive: the conflicts
  // declared by this call (each once). The vector is the book's own.
  const std::vector<Conflict>& settle(std::int64_t now_ns);

  bool bound(int uav) const;
  bool lost(int uav) const;
  // Claims neither withdrawn, promoted nor declared conflicts yet.
  int claims_pending() const;
  // Bindings made (bound, rebound, promoted) and claims raised, since the book was made.
  std::uint64_t changes() const { return changes_; }
  const link::AgentStatusMsg* held_status(int uav) const;
  const link::ActionMsg* held_action(int uav) const;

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
    bool claimed = false;   // a claimant is pending (or in conflict)
    bool conflict = false;  // declared
    WriterId claimant;      // its status writer
    std::int64_t claim_ns = 0;
    bool has_status = false, has_action = false;
    link::AgentStatusMsg status;  // the claimant's, held
    link::ActionMsg action;       // the claimant's latest, held
  };
  void count(int uav, const WriterId& w, bool status);
  void drop_claim(Binding& b);

  std::vector<Binding> uavs_;
  std::vector<int> changed_;   // on_writer_lost / on_writer_back's answer
  std::vector<int> promoted_;  // on_writer_lost's restarts
  std::vector<Conflict> conflicts_;  // settle()'s answer
  std::uint64_t changes_ = 0;
  std::vector<Source> sources_;
  std::size_t max_sources_;
  std::uint64_t refused_statuses_ = 0;
  std::uint64_t refused_actions_ = 0;
  std::uint64_t uncounted_ = 0;
  std::uint64_t last_count_ = 0;
};

}  // namespace swarm::groundstation
