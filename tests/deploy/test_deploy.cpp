// swarm::deploy: a model signed for one UAV verifies for it and for nothing else; any
// change to the bytes, the checksum or the uav id is refused; keys round-trip through their
// files; the store replaces a file atomically.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "swarm/deploy/deploy.hpp"
#include "swarm/policy/actor.hpp"

namespace fs = std::filesystem;
namespace sd = swarm::deploy;

namespace {

fs::path tmp_dir() {
  const fs::path d = fs::temp_directory_path() / ("swarm_deploy_test_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

struct Keys {
  Keys() {
    dir = tmp_dir() / ("k" + std::to_string(counter++));
    fs::remove_all(dir);
    fs::create_directories(dir);
    sd::make_key_pair((dir / "op").string());
    pub = sd::read_public_key((dir / "op.pub").string());
    key = sd::read_secret_key((dir / "op.key").string());
  }
  ~Keys() { fs::remove_all(dir); }
  static inline int counter = 0;
  fs::path dir;
  sd::PublicKey pub;
  sd::SecretKey key;
};

std::vector<std::uint8_t> shipped_model() {
  return sd::read_model_file(std::string(SWARM_MODEL_DIR) + "/agent0.actor");
}

TEST(Deploy, SignedModelVerifiesOnlyForItsUav) {
  Keys k;
  const auto data = shipped_model();
  const std::string sum = swarm::policy::actor_checksum(data);
  const sd::Signature sig = sd::sign(k.key, 0, 7, sum, data);
  EXPECT_EQ(sd::check(k.pub, 0, 7, sum, data, sig), "");
  EXPECT_NE(sd::check(k.pub, 1, 7, sum, data, sig), "") << "valid for another UAV";
  auto tampered = data;
  tampered[tampered.size() / 2] ^= 1;
  EXPECT_NE(sd::check(k.pub, 0, 7, sum, tampered, sig).find("signature"), std::string::npos);
  EXPECT_NE(sd::check(k.pub, 0, 7, "0000000000000000", data, sig), "");
  sd::Signature zero{};
  EXPECT_NE(sd::check(k.pub, 0, 7, sum, data, zero), "") << "unsigned accepted";
  Keys other;
  EXPECT_NE(sd::check(other.pub, 0, 7, sum, data, sig), "") << "another key accepted";
}

// The version is signed: a recorded deployment cannot be relabelled as a newer one.
TEST(Deploy, SignatureBindsTheVersion) {
  Keys k;
  const auto data = shipped_model();
  const std::string sum = swarm::policy::actor_checksum(data);
  const sd::Signature sig = sd::sign(k.key, 0, 3, sum, data);
  EXPECT_EQ(sd::check(k.pub, 0, 3, sum, data, sig), "");
  EXPECT_NE(sd::check(k.pub, 0, 4, sum, data, sig).find("bad signature"), std::string::npos);
  EXPECT_NE(sd::check(k.pub, 0, 3ull + (1ull << 32), sum, data, sig), "");
  EXPECT_THROW(sd::sign(k.key, 0, 0, sum, data), sd::DeployError);
  EXPECT_NE(sd::check(k.pub, 0, 0, sum, data, sig), "");
}

TEST(Deploy, VersionFileRoundTripsAndIsChecked) {
  const fs::path d = tmp_dir() / "versions";
  fs::create_directories(d);
  const std::string path = (d / "agent0.version").string();
  EXPECT_EQ(sd::read_version(path), 0u) << "no file: nothing accepted yet";
  sd::write_version(path, 18446744073709551615ull);
  EXPECT_EQ(sd::read_version(path), 18446744073709551615ull);
  sd::write_version(path, 5);
  EXPECT_EQ(sd::read_version(path), 5u);
  for (const char* bad : {"", "-1", "5 ", "0x5", "18446744073709551616", "abc"}) {
    std::ofstream(path) << bad << "\n";
    try {
      sd::read_version(path);
      ADD_FAILURE() << "read version file '" << bad << "'";
    } catch (const sd::DeployError& e) {
      EXPECT_NE(std::string(e.what()).find("agent0.version: line 1"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(d);
}

TEST(Deploy, CorrectlySignedWrongChecksumIsRefused) {
  Keys k;
  const auto data = shipped_model();
  const sd::Signature sig = sd::sign(k.key, 2, 1, "0123456789abcdef", data);
  EXPECT_NE(sd::check(k.pub, 2, 1, "0123456789abcdef", data, sig).find("checksum"),
            std::string::npos);
}

TEST(Deploy, OversizedModelIsRefusedBeforeAnything) {
  Keys k;
  const std::vector<std::uint8_t> huge(sd::kMaxModelBytes + 1, 0);
  EXPECT_THROW(sd::sign(k.key, 0, 1, "x", huge), sd::DeployError);
  EXPECT_NE(sd::check(k.pub, 0, 1, "x", huge, sd::Signature{}), "");
}

TEST(Deploy, KeyFilesAreCheckedAndNeverOverwritten) {
  Keys k;
  EXPECT_THROW(sd::make_key_pair((k.dir / "op").string()), sd::DeployError);
  std::ofstream((k.dir / "bad.pub").string()) << "abc\n";
  try {
    sd::read_public_key((k.dir / "bad.pub").string());
    ADD_FAILURE() << "a short key was read";
  } catch (const sd::DeployError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pub"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fs::status(k.dir / "op.key").permissions() & fs::perms::others_read, fs::perms::none);
}

TEST(Deploy, StoreReplacesTheFileAtomically) {
  const fs::path d = tmp_dir() / "store";
  fs::create_directories(d);
  const std::string path = (d / "agent0.actor").string();
  sd::store_atomically(path, {1, 2, 3});
  sd::store_atomically(path, {4, 5});
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got, (std::vector<char>{4, 5}));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u) << "a temporary file was left behind";
  fs::remove_all(d);
}

}  // namespace
