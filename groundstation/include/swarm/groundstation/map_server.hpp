// The live map over HTTP (cpp-httplib): serves the page (groundstation/web, embedded in the
// binary), the mission as JSON and as server-sent events (at most 20 per second), the
// finished mission's trajectory.csv, and takes the page's operator commands when they carry
// the token. Reads only LiveMap; no DDS here. Runs on its own threads.
#pragma once

#include <memory>
#include <string>

#include "swarm/groundstation/live_map.hpp"

namespace swarm::groundstation {

struct HttpAddress {
  std::string host;
  int port = 0;
};
// "HOST:PORT" or ":PORT"/"PORT" (host 127.0.0.1); throws std::invalid_argument naming the text.
HttpAddress parse_http_address(const std::string& text);
// A dotted IPv4 address in 127.0.0.0/8 (four decimal octets), ::1 or localhost.
bool is_loopback(const std::string& host);
// An HTTP Host header naming this host: a dotted IPv4 in 127.0.0.0/8, "localhost" or
// "[::1]", each with an optional ":PORT". Anything else ("127.evil.example", "[::1]x",
// "localhost.") is not, so a DNS-rebinding page cannot reach the loopback map.
bool is_loopback_host_header(const std::string& value);

class MapServer {
 public:
  // Binds and starts serving; throws std::runtime_error naming the address when it cannot.
  MapServer(LiveMap& map, const HttpAddress& address, std::string token);
  ~MapServer();  // closes the event streams, stops and joins the server thread
  MapServer(const MapServer&) = delete;
  MapServer& operator=(const MapServer&) = delete;

  int port() const;          // the bound port (useful with port 0)
  std::string url() const;   // http://HOST:PORT/

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::groundstation
