// The live map's anti-rebinding check (swarm::groundstation::is_loopback_host_header): a
// request is served on a loopback address only when its Host header names this host.
#include <gtest/gtest.h>

#include "swarm/groundstation/map_server.hpp"

namespace sg = swarm::groundstation;

TEST(MapServerHost, LoopbackHostsWithAndWithoutPort) {
  for (const char* host : {"127.0.0.1", "127.0.0.1:8080", "127.1.2.3:1", "127.255.255.255",
                           "localhost", "localhost:65535", "[::1]", "[::1]:8080"}) {
    EXPECT_TRUE(sg::is_loopback_host_header(host)) << host;
  }
}

TEST(MapServerHost, NamesThatOnlyLookLoopbackAreRefused) {
  for (const char* host :
       {"127.evil.example", "127.evil.example:8080", "127.0.0.1.evil.example", "127.0.0",
        "127.0.0.1.", "127.0.0.256", "127.0.0.-1", "127..0.1", "128.0.0.1", "1127.0.0.1",
        "localhost.", "localhost.evil.example", "evil.localhost", "[::1]x", "[::1]:",
        "[::1]:99999", "[::2]:80", "[::1", "::1", "127.0.0.1:", "127.0.0.1:80a",
        "127.0.0.1:8080:1", "", "example.com"}) {
    EXPECT_FALSE(sg::is_loopback_host_header(host)) << host;
  }
}

TEST(MapServerHost, BindAddressLoopback) {
  EXPECT_TRUE(sg::is_loopback("127.0.0.1"));
  EXPECT_TRUE(sg::is_loopback("127.3.2.1"));
  EXPECT_TRUE(sg::is_loopback("::1"));
  EXPECT_TRUE(sg::is_loopback("localhost"));
  EXPECT_FALSE(sg::is_loopback("127.evil.example"));
  EXPECT_FALSE(sg::is_loopback("0.0.0.0"));
  EXPECT_FALSE(sg::is_loopback("127.0.0.1:80"));
}
