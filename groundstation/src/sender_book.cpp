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
}

StatusVerdict SenderBook::on_status(int uav, const WriterId& w) {
  Binding& b = uavs_[static_cast<std::size_t>(uav)];
  if (!b.bound) {
    b = {true, false, w};
    return StatusVerdict::kBound;
  }
  if (b.writer == w) return StatusVerdict::kAccepted;
  if (b.lost) {
    b = {true, false, w};
    return StatusVerdict::kRebound;
  }
  count(uav, w, true);
  return StatusVerdict::kForeign;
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
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    Binding& b = uavs_[i];
    if (b.bound && b.writer == w) {
      b.lost = true;
      changed_.push_back(static_cast<int>(i));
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

bool SenderBook::bound(int uav) const { return uavs_[static_cast<std::size_t>(uav)].bound; }
bool SenderBook::lost(int uav) const { return uavs_[static_cast<std::size_t>(uav)].lost; }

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
