#include "swarm/groundstation/map_server.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "web_assets.hpp"

namespace swarm::groundstation {

namespace {

using Clock = std::chrono::steady_clock;

// The browser gets at most this many updates per second, whatever the mission's rate.
constexpr std::chrono::milliseconds kMinEventGap{50};
// A comment line this often keeps the stream open and finds closed tabs.
constexpr std::chrono::seconds kKeepAlive{5};
// How long a command from the page waits for the ground station's answer.
constexpr std::chrono::seconds kAnswerWait{10};

bool same_token(const std::string& a, const std::string& b) {
  // Constant time in the content, so the token cannot be guessed byte by byte.
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    diff |= static_cast<unsigned>(a[i] ^ b[i]);
  }
  return diff == 0 && !b.empty();
}

void reply(httplib::Response& res, int status, const nlohmann::json& j) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

bool finished_outcome(const std::string& o) {
  return o == "succeeded" || o == "failed" || o == "aborted" || o == "error";
}

// The body of POST /api/command: {"command": "abort"} or {"command": "replace", "places":
// [[x, y], ...]} in m. Checked as swarm-ctl checks a places file (the ground station then
// checks the count and the arena). Throws std::invalid_argument with the reason.
link::MissionInfo parse_command(const std::string& body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("the body is not a JSON object");
  if (!j.contains("command") || !j["command"].is_string()) {
    throw std::invalid_argument("\"command\" (abort | replace) is missing");
  }
  link::MissionInfo c;
  const std::string name = j["command"].get<std::string>();
  if (name == "abort") {
    c.command = link::Command::kAbort;
    return c;
  }
  if (name != "replace") throw std::invalid_argument("unknown command '" + name + "' (abort | replace)");
  c.command = link::Command::kReplace;
  const auto it = j.find("places");
  if (it == j.end() || !it->is_array() || it->empty()) {
    throw std::invalid_argument("places: expected a list of [x, y]");
  }
  if (it->size() > 64) throw std::invalid_argument("places: at most 64 (Mission.idl)");
  for (std::size_t k = 0; k < it->size(); ++k) {
    const nlohmann::json& p = (*it)[k];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      throw std::invalid_argument("places: entry " + std::to_string(k + 1) +
                                  " is not [x, y] in m");
    }
    const world::Vec2 v{p[0].get<double>(), p[1].get<double>()};
    if (!world::finite(v)) {
      throw std::invalid_argument("places: entry " + std::to_string(k + 1) + " is not finite");
    }
    c.fixed.push_back(v);
  }
  return c;
}

}  // namespace

HttpAddress parse_http_address(const std::string& text) {
  HttpAddress a;
  a.host = "127.0.0.1";
  std::string port = text;
  const std::size_t colon = text.rfind(':');
  if (colon != std::string::npos) {
    if (colon > 0) a.host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']') {
    a.host = a.host.substr(1, a.host.size() - 2);
  }
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 0 || p > 65535) {
    throw std::invalid_argument("--http " + text + ": expected HOST:PORT (port 0-65535)");
  }
  a.port = static_cast<int>(p);
  return a;
}

namespace {

// A decimal number of 1 to `max_digits` digits, at most `max`: no sign, no spaces.
bool decimal(const std::string& s, std::size_t max_digits, long max) {
  if (s.empty() || s.size() > max_digits) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return std::strtol(s.c_str(), nullptr, 10) <= max;
}

// Dotted-quad IPv4 (four decimal octets 0-255) whose first octet is 127.
bool loopback_ipv4(const std::string& host) {
  int parts = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = host.find('.', start);
    const std::string octet = host.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!decimal(octet, 3, 255)) return false;
    if (parts == 0 && octet != "127") return false;
    ++parts;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts == 4;
}

}  // namespace

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || loopback_ipv4(host);
}

bool is_loopback_host_header(const std::string& value) {
  std::string host = value;
  if (!host.empty() && host.front() == '[') {
    // [IPv6] or [IPv6]:port; only ::1 is a loopback name here.
    const std::size_t close = host.find(']');
    if (close == std::string::npos) return false;
    const std::string rest = host.substr(close + 1);
    if (!rest.empty() && (rest.front() != ':' || !decimal(rest.substr(1), 5, 65535))) return false;
    return host.substr(1, close - 1) == "::1";
  }
  const std::size_t colon = host.find(':');
  if (colon != std::string::npos) {
    if (!decimal(host.substr(colon + 1), 5, 65535)) return false;
    host = host.substr(0, colon);
  }
  return host == "localhost" || loopback_ipv4(host);
}

struct MapServer::Impl {
  LiveMap& map;
  HttpAddress address;
  std::string token;
  httplib::Server server;
  std::thread thread;

  Impl(LiveMap& m, HttpAddress a, std::string t)
      : map(m), address(std::move(a)), token(std::move(t)) {}

  void routes() {
    // With a loopback address, only requests naming it (no DNS rebinding from a web page).
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (!is_loopback(address.host)) return httplib::Server::HandlerResponse::Unhandled;
      if (is_loopback_host_header(req.get_header_value("Host"))) {
        return httplib::Server::HandlerResponse::Unhandled;
      }
      res.status = 421;
      res.set_content("the live map answers only to a loopback Host\n", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    });
    server.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(web::kIndexHtml, "text/html; charset=utf-8");
    });
    server.Get("/map.js", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(web::kMapJs, "text/javascript; charset=utf-8");
    });
    server.Get("/map.css", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(web::kMapCss, "text/css; charset=utf-8");
    });
    // The page polls `?since=SEQ&trails=0` (204 when nothing is newer): short requests let
    // it finish loading and let a headless virtual-time budget run out, which an open
    // event stream never does (tests/dds/browser_map_test.py).
    server.Get("/api/state", [this](const httplib::Request& req, httplib::Response& res) {
      const MapSnapshot s = map.snapshot();
      res.set_header("Cache-Control", "no-store");
      if (req.has_param("since")) {
        char* end = nullptr;
        const std::string since = req.get_param_value("since");
        const unsigned long long seen = std::strtoull(since.c_str(), &end, 10);
        if (end != nullptr && *end == '\0' && !since.empty() && s.seq <= seen) {
          res.status = 204;
          return;
        }
      }
      if (req.get_param_value("trails") == "0") {
        res.set_content(LiveMap::to_json(s), "application/json");
        return;
      }
      const auto trails = map.trails();
      res.set_content(LiveMap::to_json(s, &trails), "application/json");
    });
    server.Get("/trajectory.csv", [this](const httplib::Request&, httplib::Response& res) {
      if (!map.finished()) {
        res.status = 404;
        res.set_content("the mission is still running\n", "text/plain");
        return;
      }
      res.set_header("Cache-Control", "no-store");
      res.set_content(map.trajectory_csv(), "text/csv");
    });
    server.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      auto last = std::make_shared<std::uint64_t>(0);
      auto sent_at = std::make_shared<Clock::time_point>(Clock::time_point{});
      res.set_chunked_content_provider(
          "text/event-stream", [this, last, sent_at](std::size_t, httplib::DataSink& sink) {
            if (map.closed()) return false;
            const std::uint64_t seq = map.wait_newer(*last, Clock::now() + kKeepAlive);
            if (map.closed() || !sink.is_writable()) return false;
            if (seq <= *last) {
              static const char kAlive[] = ": keep-alive\n\n";
              return sink.write(kAlive, sizeof kAlive - 1);
            }
            // The cap: never more than one event per kMinEventGap; the latest wins.
            const Clock::time_point next = *sent_at + kMinEventGap;
            if (Clock::now() < next) std::this_thread::sleep_until(next);
            const MapSnapshot s = map.snapshot();
            *last = s.seq;
            *sent_at = Clock::now();
            const std::string data = "data: " + LiveMap::to_json(s) + "\n\n";
            return sink.write(data.data(), data.size());
          });
    });
    server.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
      if (!same_token(req.get_header_value("X-Swarm-Token"), token)) {
        reply(res, 403, {{"ok", false},
                         {"reply", "no valid operator token (printed by swarm-groundstation at "
                                   "start)"}});
        return;
      }
      link::MissionInfo c;
      try {
        c = parse_command(req.body);
      } catch (const std::invalid_argument& e) {
        reply(res, 400, {{"ok", false}, {"reply", std::string("refused: ") + e.what()}});
        return;
      }
      const MapSnapshot before = map.snapshot();
      if (finished_outcome(before.outcome) || !map.push_command(c)) {
        reply(res, 409, {{"ok", false}, {"reply", "the mission has ended (" + before.outcome +
                                                      ") or too many commands are queued"}});
        return;
      }
      // Wait for the answer, as swarm-ctl does: the next answered command, or the end.
      const Clock::time_point until = Clock::now() + kAnswerWait;
      std::uint64_t seq = before.seq;
      while (Clock::now() < until && !map.closed()) {
        seq = map.wait_newer(seq, until);
        const MapSnapshot s = map.snapshot();
        if (s.commands_handled > before.commands_handled) {
          reply(res, s.last_command_ok ? 200 : 422,
                {{"ok", s.last_command_ok}, {"reply", s.last_command_reply},
                 {"revision", s.revision}, {"step", s.step}});
          return;
        }
        if (finished_outcome(s.outcome)) {
          reply(res, 409, {{"ok", false}, {"reply", "the mission ended (" + s.outcome +
                                                        ") before the command was carried out"}});
          return;
        }
      }
      reply(res, 504, {{"ok", false}, {"reply", "no answer from the mission loop"}});
    });
  }
};

MapServer::MapServer(LiveMap& map, const HttpAddress& address, std::string token)
    : impl_(std::make_unique<Impl>(map, address, std::move(token))) {
  impl_->server.set_payload_max_length(64 * 1024);  // a command is small
  impl_->routes();
  const std::string where = address.host + ":" + std::to_string(address.port);
  if (address.port == 0) {
    const int port = impl_->server.bind_to_any_port(address.host);
    if (port < 0) throw std::runtime_error("--http " + where + ": cannot listen");
    impl_->address.port = port;
  } else if (!impl_->server.bind_to_port(address.host, address.port)) {
    throw std::runtime_error("--http " + where + ": cannot listen (address in use?)");
  }
  impl_->thread = std::thread([this] { impl_->server.listen_after_bind(); });
}

MapServer::~MapServer() {
  impl_->map.close();
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int MapServer::port() const { return impl_->address.port; }

std::string MapServer::url() const {
  const bool v6 = impl_->address.host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + impl_->address.host + "]" : impl_->address.host) + ":" +
         std::to_string(impl_->address.port) + "/";
}

}  // namespace swarm::groundstation
