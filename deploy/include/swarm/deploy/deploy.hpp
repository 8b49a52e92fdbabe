// Deploying models over the air, without DDS: the operator's Ed25519 key pair, the
// signature of a model file for one UAV, the check of a received one (size, signature,
// checksum), and storing it atomically. The DDS adapters (swarm-ctl deploy, swarm-onboard)
// carry these in a ModelDeploy sample (idl/swarm/msg/ModelDeploy.idl). Ed25519 is
// libsodium's; nothing here is home-made cryptography.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm/world/limits.hpp"

namespace swarm::deploy {

// The IDL bound of ModelDeploy.data; a shipped model is about 80 KB.
constexpr std::size_t kMaxModelBytes = world::kMaxModelFileBytes;
constexpr std::size_t kSignatureBytes = 64;
constexpr std::size_t kPublicKeyBytes = 32;
constexpr std::size_t kSecretKeyBytes = 64;

class DeployError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using PublicKey = std::array<std::uint8_t, kPublicKeyBytes>;
using SecretKey = std::array<std::uint8_t, kSecretKeyBytes>;
using Signature = std::array<std::uint8_t, kSignatureBytes>;

// Writes a new key pair: PREFIX.key (secret, mode 0600) and PREFIX.pub (public), each one
// line of lower-case hex, creating PREFIX's missing parent folders (mode 0700). Refuses to
// overwrite either. Throws DeployError naming the file or folder.
void make_key_pair(const std::string& prefix);
// Reads a PREFIX.pub / PREFIX.key file as written above; errors name the file and line.
PublicKey read_public_key(const std::string& path);
SecretKey read_secret_key(const std::string& path);
// The public key's first 8 bytes in hex: names the key in logs.
std::string key_id(const PublicKey& key);

// The signature of a model for one UAV: over a fixed tag, the uav id, the deploy version,
// the declared checksum and the file's bytes (the signed message: docs/deploy.md), so a
// model signed for UAV 1 is not valid for UAV 0, nor under another version. `version` is
// the operator's counter for this UAV (at least 1): a UAV accepts only versions above the
// highest it has accepted, so a recorded older deployment cannot be replayed.
// Throws DeployError when `data` is over kMaxModelBytes or the version is 0.
Signature sign(const SecretKey& key, int uav_id, std::uint64_t version,
               const std::string& checksum, const std::vector<std::uint8_t>& data);
// "" when `data` (at most kMaxModelBytes) is signed by `key` for `uav_id` and `version` and
// its checksum (policy::actor_checksum) is `checksum`; else the reason. Never throws.
std::string check(const PublicKey& key, int uav_id, std::uint64_t version,
                  const std::string& checksum, const std::vector<std::uint8_t>& data,
                  const Signature& signature);

// "" when `checksum` has the form of policy::actor_checksum (exactly 16 lower-case hex
// digits), else the reason, which never quotes the string: a received checksum is untrusted
// and may carry control bytes meant for a log or a status detail.
std::string checksum_format_refusal(const std::string& checksum);

// Writes `data` to `path` atomically: a temporary file beside it, fsync, rename over
// `path`, fsync of the directory. A crash leaves the old file or the new one, never a mix.
// Throws DeployError naming the file.
void store_atomically(const std::string& path, const std::vector<std::uint8_t>& data);

// The highest deploy version a UAV has accepted, kept beside its stored model (one line,
// decimal). read_version returns 0 when `path` does not exist; throws DeployError naming the
// file and line when it is not one decimal number. write_version stores atomically.
std::uint64_t read_version(const std::string& path);
void write_version(const std::string& path, std::uint64_t version);

// Reads a model file of at most kMaxModelBytes; throws DeployError naming the file.
std::vector<std::uint8_t> read_model_file(const std::string& path);

}  // namespace swarm::deploy
