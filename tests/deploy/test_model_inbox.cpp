// swarm::onboard::ModelInbox: what a UAV does with a model deployed to it, without DDS.
// Refused without an operator key, when tampered, unsigned, signed with another key or for
// another UAV, and when it does not fit (another mission); then nothing is stored and the
// flying model stays. A good one is stored atomically and staged; the flying one again is
// "active".
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "swarm/deploy/deploy.hpp"
#include "swarm/onboard/model_inbox.hpp"
#include "swarm/policy/actor.hpp"

namespace fs = std::filesystem;
namespace sd = swarm::deploy;
using swarm::onboard::Agent;
using swarm::onboard::ModelInbox;

namespace {

struct ModelInbox_ : ::testing::Test {
  ModelInbox_() {
    dir = fs::temp_directory_path() / ("swarm_inbox_test_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "store");
    sd::make_key_pair((dir / "op").string());
    sd::make_key_pair((dir / "other").string());
    key = sd::read_secret_key((dir / "op.key").string());
    other = sd::read_secret_key((dir / "other.key").string());
  }
  ~ModelInbox_() override { fs::remove_all(dir); }

  static std::vector<std::uint8_t> model(const std::string& rel) {
    return sd::read_model_file(std::string(SWARM_MODELS) + "/" + rel);
  }
  ModelInbox enabled_inbox() {
    ModelInbox inbox(0);
    inbox.enable((dir / "op.pub").string(), (dir / "store").string());
    return inbox;
  }
  fs::path stored() const { return dir / "store" / "agent0.actor"; }

  fs::path dir;
  sd::SecretKey key, other;
  Agent current{0, std::string(SWARM_MODELS) + "/navigate/agent0.actor"};
};

TEST_F(ModelInbox_, GoodModelIsStoredAndStaged) {
  ModelInbox inbox = enabled_inbox();
  const auto data = model("navigate/agent1.actor");  // same mission, role and dims
  const std::string sum = swarm::policy::actor_checksum(data);
  const auto v = inbox.offer(sum, data, sd::sign(key, 0, sum, data), current);
  EXPECT_EQ(v.result, ModelInbox::Result::kStaged) << v.note;
  EXPECT_EQ(v.note, "deploy of " + sum + " staged");
  ASSERT_TRUE(inbox.has_staged());
  EXPECT_EQ(sd::read_model_file(stored().string()), data);
  EXPECT_EQ(inbox.take_staged()->checksum(), sum);
  // The model flying already: nothing to do.
  const auto same = model("navigate/agent0.actor");
  const auto v2 = inbox.offer(current.checksum(), same,
                              sd::sign(key, 0, current.checksum(), same), current);
  EXPECT_EQ(v2.result, ModelInbox::Result::kAlreadyActive) << v2.note;
}

TEST_F(ModelInbox_, BadModelsAreRefusedAndNothingIsStored) {
  const auto data = model("navigate/agent1.actor");
  const std::string sum = swarm::policy::actor_checksum(data);
  ModelInbox off(0);
  EXPECT_NE(off.offer(sum, data, sd::sign(key, 0, sum, data), current).note.find("refused"),
            std::string::npos);
  ModelInbox inbox = enabled_inbox();
  auto tampered = data;
  tampered[tampered.size() / 2] ^= 1;
  const auto wrong = model("roundup/agent0.actor");  // a pursuer of another mission
  const std::string wrong_sum = swarm::policy::actor_checksum(wrong);
  const struct {
    const char* what;
    std::string checksum;
    std::vector<std::uint8_t> bytes;
    sd::Signature sig;
    const char* reason;
  } cases[] = {
      {"tampered", sum, tampered, sd::sign(key, 0, sum, data), "bad signature"},
      {"unsigned", sum, data, sd::Signature{}, "bad signature"},
      {"foreign key", sum, data, sd::sign(other, 0, sum, data), "bad signature"},
      {"for uav 1", sum, data, sd::sign(key, 1, sum, data), "bad signature"},
      {"wrong mission", wrong_sum, wrong, sd::sign(key, 0, wrong_sum, wrong), "does not fit"},
  };
  for (const auto& c : cases) {
    const auto v = inbox.offer(c.checksum, c.bytes, c.sig, current);
    EXPECT_EQ(v.result, ModelInbox::Result::kRefused) << c.what;
    EXPECT_EQ(v.note.rfind("deploy of " + c.checksum + " refused: ", 0), 0u) << v.note;
    EXPECT_NE(v.note.find(c.reason), std::string::npos) << c.what << ": " << v.note;
  }
  EXPECT_FALSE(inbox.has_staged());
  EXPECT_FALSE(fs::exists(stored()));
  EXPECT_EQ(fs::directory_iterator(dir / "store"), fs::directory_iterator{}) << "a file was left";
}

// The declared checksum arrives over DDS unchecked: anything but 16 lower-case hex digits
// is refused first, and the reason never quotes it (it goes into status details and logs,
// where the ground station refuses control bytes).
TEST_F(ModelInbox_, MalformedChecksumIsRefusedWithoutQuotingIt) {
  ModelInbox inbox = enabled_inbox();
  const auto data = model("navigate/agent0.actor");
  const std::string sum = swarm::policy::actor_checksum(data);
  for (const std::string bad :
       {std::string("\x1b[2Jabcdef0123456"), sum.substr(0, 15), sum + "0",
        std::string(16, 'A'), std::string("0123456789abcde\n"), std::string(),
        std::string(32, 'f')}) {
    const auto v = inbox.offer(bad, data, sd::sign(key, 0, bad, data), current);
    EXPECT_EQ(v.result, ModelInbox::Result::kRefused);
    EXPECT_EQ(v.note.rfind("deploy refused: model_checksum is not 16 lower-case hex digits (", 0),
              0u)
        << v.note;
    for (const char c : v.note) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "control byte in " << v.note;
    if (!bad.empty()) EXPECT_EQ(v.note.find(bad), std::string::npos) << v.note;
  }
  EXPECT_FALSE(inbox.has_staged());
  EXPECT_NE(sd::check(sd::PublicKey{}, 0, "ABCDEF0123456789", data, sd::Signature{})
                .find("16 lower-case hex digits"),
            std::string::npos);
}

}  // namespace
