// Shared by the fuzz targets: the readers under test take file paths, so an input is
// written to a file in a private temporary folder first; and a failure that is not the
// reader's own documented error stops the run (a crash libFuzzer keeps as an artifact).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace swarm::fuzz {

// One folder per process, removed at exit.
inline const std::filesystem::path& temp_dir() {
  static const std::filesystem::path dir = [] {
    // Shared memory when there is some: a file is written for every input.
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("swarm_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(temp_dir(), ec);
    });
    return d;
  }();
  return dir;
}

inline std::string write_temp(const std::string& name, const char* data, std::size_t size) {
  const std::filesystem::path p = temp_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", p.string().c_str());
    std::abort();
  }
  return p.string();
}

// An exception the reader does not document: a finding.
[[noreturn]] inline void unexpected(const char* target, const char* what) {
  std::fprintf(stderr, "fuzz %s: unexpected exception: %s\n", target, what);
  std::abort();
}

}  // namespace swarm::fuzz
