#include "swarm/world/file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace swarm::world {

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw FileError(path + ": cannot open: " + std::strerror(errno));
  std::string bytes;
  char buf[65536];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.append(buf, got);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) throw FileError(path + ": read error: " + std::strerror(err));
  return bytes;
}

}  // namespace swarm::world
