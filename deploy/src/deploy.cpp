#include "swarm/deploy/deploy.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "swarm/policy/actor.hpp"

namespace swarm::deploy {

namespace fs = std::filesystem;

namespace {

// v2: the version is signed too (v1 signatures are not valid v2 ones: the tag differs).
constexpr char kTag[] = "swarm-model-deploy-v2";

void init_sodium() {
  static const int ok = sodium_init();
  if (ok < 0) throw DeployError("libsodium failed to initialise");
}

std::string to_hex(const std::uint8_t* p, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[p[i] >> 4];
    s += digits[p[i] & 15];
  }
  return s;
}

template <std::size_t N>
std::array<std::uint8_t, N> read_hex_file(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw DeployError(path + ": cannot open " + what);
  std::string line;
  std::getline(in, line);
  if (line.size() != 2 * N) {
    throw DeployError(path + ": line 1: expected " + std::to_string(2 * N) + " hex digits (" +
                      what + "), found " + std::to_string(line.size()) + " characters");
  }
  std::array<std::uint8_t, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    int v = 0;
    for (int k = 0; k < 2; ++k) {
      const char c = line[2 * i + k];
      const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
      if (d < 0) throw DeployError(path + ": line 1: not lowercase hex (" + what + ")");
      v = v * 16 + d;
    }
    out[i] = static_cast<std::uint8_t>(v);
  }
  return out;
}

void write_new_file(const std::string& path, const std::string& text, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) throw DeployError(path + ": cannot create: " + std::strerror(errno));
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
                  ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw DeployError(path + ": cannot write: " + std::strerror(errno));
}

// The signed message (docs/deploy.md): tag with its terminating zero, uav id (2 bytes,
// little endian), version (8 bytes, little endian), checksum length (1 byte) and bytes, data.
std::vector<std::uint8_t> message(int uav_id, std::uint64_t version, const std::string& checksum,
                                  const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> m(kTag, kTag + sizeof kTag);  // with the terminating zero
  m.push_back(static_cast<std::uint8_t>(uav_id & 0xff));
  m.push_back(static_cast<std::uint8_t>((uav_id >> 8) & 0xff));
  for (int b = 0; b < 8; ++b) m.push_back(static_cast<std::uint8_t>((version >> (8 * b)) & 0xff));
  m.push_back(static_cast<std::uint8_t>(checksum.size() & 0xff));
  m.insert(m.end(), checksum.begin(), checksum.end());
  m.insert(m.end(), data.begin(), data.end());
  return m;
}

}  // namespace

void make_key_pair(const std::string& prefix) {
  init_sodium();
  PublicKey pk{};
  SecretKey sk{};
  crypto_sign_keypair(pk.data(), sk.data());
  const std::string pub = prefix + ".pub", key = prefix + ".key";
  std::error_code ec;
  if (fs::exists(pub, ec) || fs::exists(key, ec)) {
    throw DeployError(prefix + ".pub or .key exists already: not overwritten");
  }
  // `--out ops/alice` with no ops/ yet: make the folders, 0700 (it holds a secret key).
  const fs::path dir = fs::path(prefix).parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw DeployError(dir.string() + ": cannot create the key's directory: " + ec.message());
    fs::permissions(dir, fs::perms::owner_all, ec);
  }
  write_new_file(key, to_hex(sk.data(), sk.size()) + "\n", 0600);
  write_new_file(pub, to_hex(pk.data(), pk.size()) + "\n", 0644);
  sodium_memzero(sk.data(), sk.size());
}

PublicKey read_public_key(const std::string& path) {
  return read_hex_file<kPublicKeyBytes>(path, "Ed25519 public key");
}

SecretKey read_secret_key(const std::string& path) {
  return read_hex_file<kSecretKeyBytes>(path, "Ed25519 secret key");
}

std::string key_id(const PublicKey& key) { return to_hex(key.data(), 8); }

Signature sign(const SecretKey& key, int uav_id, std::uint64_t version,
               const std::string& checksum, const std::vector<std::uint8_t>& data) {
  init_sodium();
  if (data.size() > kMaxModelBytes) {
    throw DeployError("model of " + std::to_string(data.size()) + " bytes is over the " +
                      std::to_string(kMaxModelBytes) + "-byte bound");
  }
  if (version == 0) throw DeployError("deploy version 0: versions start at 1");
  const std::vector<std::uint8_t> m = message(uav_id, version, checksum, data);
  Signature sig{};
  crypto_sign_detached(sig.data(), nullptr, m.data(), m.size(), key.data());
  return sig;
}

std::string checksum_format_refusal(const std::string& checksum) {
  constexpr std::size_t kDigits = 16;  // FNV-1a 64 in hex
  bool hex = checksum.size() == kDigits;
  for (const char c : checksum) hex = hex && ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'));
  if (hex) return "";
  return "model_checksum is not 16 lower-case hex digits (" + std::to_string(checksum.size()) +
         " characters)";
}

std::string check(const PublicKey& key, int uav_id, std::uint64_t version,
                  const std::string& checksum, const std::vector<std::uint8_t>& data,
                  const Signature& signature) {
  if (sodium_init() < 0) return "libsodium failed to initialise";
  if (data.size() > kMaxModelBytes) {
    return "model of " + std::to_string(data.size()) + " bytes is over the bound";
  }
  if (std::string why = checksum_format_refusal(checksum); !why.empty()) return why;
  if (uav_id < 0 || uav_id > 0xffff) return "uav id out of range";
  if (version == 0) return "deploy version 0 (versions start at 1)";
  const std::vector<std::uint8_t> m = message(uav_id, version, checksum, data);
  if (crypto_sign_verify_detached(signature.data(), m.data(), m.size(), key.data()) != 0) {
    return "bad signature (not signed for this UAV by the operator key " + key_id(key) + ")";
  }
  std::string actual;
  try {
    actual = policy::actor_checksum(data);
  } catch (const std::exception& e) {
    return std::string("not a model file: ") + e.what();
  }
  if (actual != checksum) return "checksum " + actual + ", declared " + checksum;
  return "";
}

void store_atomically(const std::string& path, const std::vector<std::uint8_t>& data) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string tmp = (dir / ("." + target.filename().string() + ".tmp")).string();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw DeployError(tmp + ": cannot create: " + std::strerror(errno));
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw DeployError(tmp + ": cannot write: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    throw DeployError(tmp + ": fsync failed: " + why);
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw DeployError(path + ": cannot rename the new file into place: " + why);
  }
  // The rename itself is durable only once the directory is synced.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

std::uint64_t read_version(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return 0;
  std::ifstream in(path);
  if (!in) throw DeployError(path + ": cannot open the deploy version file");
  std::string line;
  std::getline(in, line);
  bool digits = !line.empty() && line.size() <= 20;
  for (const char c : line) digits = digits && c >= '0' && c <= '9';
  errno = 0;
  const unsigned long long v = digits ? std::strtoull(line.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE) {
    throw DeployError(path + ": line 1: expected the highest accepted deploy version (a decimal "
                      "number)");
  }
  return v;
}

void write_version(const std::string& path, std::uint64_t version) {
  const std::string text = std::to_string(version) + "\n";
  store_atomically(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

std::vector<std::uint8_t> read_model_file(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw DeployError(path + ": cannot read: " + ec.message());
  if (size > kMaxModelBytes) {
    throw DeployError(path + ": " + std::to_string(size) + " bytes, over the " +
                      std::to_string(kMaxModelBytes) + "-byte bound of a deployed model");
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> data(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size))) {
    throw DeployError(path + ": cannot read");
  }
  return data;
}

}  // namespace swarm::deploy
