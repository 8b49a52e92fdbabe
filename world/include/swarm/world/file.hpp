// Reading a whole file into memory: the one reader behind mission and training YAML files
// and model files.
#pragma once

#include <stdexcept>
#include <string>

namespace swarm::world {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The file's bytes. Throws FileError "PATH: cannot open: <reason>" or "PATH: read error: <reason>".
std::string read_file(const std::string& path);

}  // namespace swarm::world
