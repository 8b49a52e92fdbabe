#include "swarm/onboard/uav_list.hpp"

#include <algorithm>
#include <stdexcept>

#include "swarm/world/limits.hpp"

namespace swarm::onboard {

namespace {

int parse_id(const std::string& part, const std::string& s) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument("--uav: '" + part + "' is not an id or a range A-B");
  }
  const int id = std::stoi(s);
  if (id >= world::kMaxAgents) {
    throw std::invalid_argument("--uav: id " + s + " is out of range [0, " +
                                std::to_string(world::kMaxAgents - 1) +
                                "] (world::kMaxAgents, swarm/world/limits.hpp)");
  }
  return id;
}

}  // namespace

std::vector<int> parse_uav_list(const std::string& text) {
  if (text.size() > 1000) throw std::invalid_argument("--uav: list longer than 1000 characters");
  std::vector<int> ids;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t dash = part.find('-');
    if (dash == std::string::npos) {
      ids.push_back(parse_id(part, part));
    } else {
      const int a = parse_id(part, part.substr(0, dash));
      const int b = parse_id(part, part.substr(dash + 1));
      if (b < a) throw std::invalid_argument("--uav: range '" + part + "' is reversed");
      for (int i = a; i <= b; ++i) ids.push_back(i);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  if (dup != ids.end()) {
    throw std::invalid_argument("--uav: id " + std::to_string(*dup) + " is given twice");
  }
  return ids;
}

std::string format_uav_list(const std::vector<int>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(ids[i]);
    if (j > i) out += '-' + std::to_string(ids[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace swarm::onboard
