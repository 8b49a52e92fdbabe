#include "swarm/groundstation/sender_book.hpp"

#include <algorithm>
#include <cstdio>

namespace swarm::groundstation {

bool WriterId::same_participant(const WriterId& o) const {
  return std::equal(guid.begin(), guid.begin() + 12, o.guid.begin());
}

std::string WriterId::participant_hex() const {
  char buf[25];
  for (int i = 0; i < 12; ++i) std::snprintf(buf + 2 * i, 3, "%02x", guid[i]);
  return std::string(buf, 24);
}

SenderBook::SenderBook(int max_uavs, std::size_t max_sources)
    : uavs_(static_cast<std::size_t>(std::max(0, max_uavs))), max_sources_(max_sources) {
  sources_.reserve(max_sources_);
  changed_.reserve(uavs_.size());
  promoted_.reserve(uavs_.size());
  conflicts_.reserve(uavs_.size());
  for (Binding& b : uavs_) {  // held statuses are overwritten in place (AgentStatus.idl bounds)
    b.status.model_checksum.reserve(32);
    b.status.role.reserve(16);
    b.status.detail.reserve(200);
  }
}

StatusVerdict SenderBook::on_status(int uav, const WriterId& w, const link::AgentStatusMsg& s,
                                    std::int64_t now_ns) {
  Binding& b = uavs_[static_cast<std::size_t>(uav)];
  if (!b.bound || b.lost) {
    const bool rebound = b.bound;
    drop_claim(b);
    b.bound = true;
    b.lost = false;
    b.writer = w;
    ++changes_;
    return rebound ? StatusVerdict::kRebound : StatusVerdict::kBound;
  }
  if (b.writer == w) return StatusVerdict::kAccepted;
  if (b.claimed && !b.conflict && b.claimant == w) {
    b.status = s;
    b.has_status = true;
    return StatusVerdict::kHeld;
  }
  if (!b.claimed && !b.writer.same_participant(w)) {
    b.claimed = true;
    b.claimant = w;
    b.claim_ns = now_ns;
    b.status = s;
    b.has_status = true;
    b.has_action = false;
    ++changes_;
    return StatusVerdict::kClaimed;
  }
  count(uav, w, true);
  return StatusVerdict::kForeign;
}

ActionVerdict SenderBook::on_action(const link::ActionMsg& a, const WriterId& w) {
  if (a.uav_id < 0 || a.uav_id >= static_cast<int>(uavs_.size())) return ActionVerdict::kUse;
  Binding& b = uavs_[static_cast<std::size_t>(a.uav_id)];
  if (!b.bound || b.writer.same_participant(w)) return ActionVerdict::kUse;
  if (b.claimed && !b.conflict && b.claimant.same_participant(w)) {
    b.action = a;
    b.has_action = true;
    return ActionVerdict::kHeld;
  }
  count(a.uav_id, w, false);
  return ActionVerdict::kRefused;
}

bool SenderBook::action_ok(int uav, const WriterId& w) {
  if (uav < 0 || uav >= static_cast<int>(uavs_.size())) return true;  // the mission judges it
  const Binding& b = uavs_[static_cast<std::size_t>(uav)];
  if (!b.bound || b.writer.same_participant(w)) return true;
  count(uav, w, false);
  return false;
}

const std::vector<int>& SenderBook::on_writer_lost(const WriterId& w) {
  changed_.clear();
  for (int u : promoted_) {  // taken by the caller since
    uavs_[static_cast<std::size_t>(u)].has_status = false;
    uavs_[static_cast<std::size_t>(u)].has_action = false;
  }
  promoted_.clear();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    Binding& b = uavs_[i];
    if (b.claimed && b.claimant == w) {  // a claimant that died: withdrawn
      if (!b.conflict && b.has_status) count(static_cast<int>(i), w, true);  // never used
      if (!b.conflict && b.has_action) count(static_cast<int>(i), w, false);
      drop_claim(b);
    }
    if (!b.bound || !(b.writer == w)) continue;
    changed_.push_back(static_cast<int>(i));
    if (b.claimed && !b.conflict) {  // a restart: the claimant speaks for it now
      b.writer = b.claimant;
      b.lost = false;
      b.claimed = false;
      ++changes_;
      promoted_.push_back(static_cast<int>(i));
    } else {
      b.lost = true;
    }
  }
  return changed_;
}

const std::vector<int>& SenderBook::on_writer_back(const WriterId& w) {
  changed_.clear();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    Binding& b = uavs_[i];
    if (b.bound && b.lost && b.writer == w) {
      b.lost = false;
      changed_.push_back(static_cast<int>(i));
    }
  }
  return changed_;
}

const std::vector<Conflict>& SenderBook::settle(std::int64_t now_ns) {
  conflicts_.clear();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    Binding& b = uavs_[i];
    if (!b.claimed || b.conflict || now_ns - b.claim_ns < kClaimWindowNs) continue;
    b.conflict = true;
    const int uav = static_cast<int>(i);
    conflicts_.push_back({uav, b.writer, b.claimant});
    // What it held is refused now, and counted for its source.
    if (b.has_status) count(uav, b.claimant, true);
    if (b.has_action) count(uav, b.claimant, false);
    b.has_status = b.has_action = false;
  }
  return conflicts_;
}

void SenderBook::drop_claim(Binding& b) {
  b.claimed = false;
  b.conflict = false;
  b.has_status = false;
  b.has_action = false;
}

bool SenderBook::bound(int uav) const { return uavs_[static_cast<std::size_t>(uav)].bound; }
bool SenderBook::lost(int uav) const { return uavs_[static_cast<std::size_t>(uav)].lost; }

int SenderBook::claims_pending() const {
  int n = 0;
  for (const Binding& b : uavs_) n += b.claimed && !b.conflict ? 1 : 0;
  return n;
}

const link::AgentStatusMsg* SenderBook::held_status(int uav) const {
  const Binding& b = uavs_[static_cast<std::size_t>(uav)];
  return b.has_status ? &b.status : nullptr;
}

const link::ActionMsg* SenderBook::held_action(int uav) const {
  const Binding& b = uavs_[static_cast<std::size_t>(uav)];
  return b.has_action ? &b.action : nullptr;
}

void SenderBook::count(int uav, const WriterId& w, bool status) {
  (status ? refused_statuses_ : refused_actions_) += 1;
  WriterId p;
  std::copy(w.guid.begin(), w.guid.begin() + 12, p.guid.begin());
  auto it = std::find_if(sources_.begin(), sources_.end(),
                         [&](const Source& s) { return s.participant == p; });
  if (it == sources_.end()) {
    if (sources_.size() == max_sources_) {  // bounded: a flood of sources cannot grow it
      ++uncounted_;
      last_count_ = 0;
      return;
    }
    sources_.push_back({p, uav, 0, 0});
    it = sources_.end() - 1;
  }
  it->uav = uav;
  (status ? it->statuses : it->actions) += 1;
  last_count_ = it->statuses + it->actions;
}

}  // namespace swarm::groundstation
