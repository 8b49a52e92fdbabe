// swarm::onboard::ModelInbox: what a UAV does with a model deployed to it, without DDS.
// Refused without an operator key, when tampered, unsigned, signed with another key or for
// another UAV, when it does not fit (another mission), and when its version is not above
// the highest accepted (a replay), also after a restart; then nothing is stored and the
// flying model stays. A good one is stored atomically and staged; the flying one again is
// "active". Verification runs on the caller's thread (the deploy worker), never under the
// flight loop's lock: the flight loop's calls return at once during a deploy flood.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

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
  // Not copyable (it holds its locks): made in place.
  std::unique_ptr<ModelInbox> enabled_inbox() {
    auto inbox = std::make_unique<ModelInbox>(0);
    inbox->enable((dir / "op.pub").string(), (dir / "store").string());
    return inbox;
  }
  fs::path stored() const { return dir / "store" / "agent0.actor"; }
  // Another model for UAV 0: agent0's actor with another commit string (so another checksum).
  static std::vector<std::uint8_t> variant(const std::string& tag) {
    swarm::policy::Actor a = swarm::policy::decode_actor(model("navigate/agent0.actor"), "agent0");
    a.meta.git_commit = tag;
    return swarm::policy::encode_actor(a);
  }
  ModelInbox::Verdict deploy(ModelInbox& inbox, std::uint64_t version,
                             const std::vector<std::uint8_t>& data) {
    const std::string sum = swarm::policy::actor_checksum(data);
    return inbox.offer(sum, version, data, sd::sign(key, 0, version, sum, data), current);
  }

  fs::path dir;
  sd::SecretKey key, other;
  Agent current{0, std::string(SWARM_MODELS) + "/navigate/agent0.actor"};
};

TEST_F(ModelInbox_, GoodModelIsStoredAndStaged) {
  const auto owned = enabled_inbox();
  ModelInbox& inbox = *owned;
  const auto data = variant("new");  // same mission, role, dims and agent index
  const std::string sum = swarm::policy::actor_checksum(data);
  const auto v = inbox.offer(sum, 1, data, sd::sign(key, 0, 1, sum, data), current);
  EXPECT_EQ(v.result, ModelInbox::Result::kStaged) << v.note;
  EXPECT_EQ(v.note, "deploy of " + sum + " staged");
  ASSERT_TRUE(inbox.has_staged());
  EXPECT_EQ(sd::read_model_file(stored().string()), data);
  EXPECT_EQ(inbox.take_staged()->checksum(), sum);
  // The model flying already: nothing to do.
  const auto same = model("navigate/agent0.actor");
  const auto v2 = inbox.offer(current.checksum(), 2, same,
                              sd::sign(key, 0, 2, current.checksum(), same), current);
  EXPECT_EQ(v2.result, ModelInbox::Result::kAlreadyActive) << v2.note;
}

TEST_F(ModelInbox_, BadModelsAreRefusedAndNothingIsStored) {
  const auto data = model("navigate/agent1.actor");
  const std::string sum = swarm::policy::actor_checksum(data);
  ModelInbox off(0);
  EXPECT_NE(off.offer(sum, 1, data, sd::sign(key, 0, 1, sum, data), current).note.find("refused"),
            std::string::npos);
  const auto owned = enabled_inbox();
  ModelInbox& inbox = *owned;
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
      {"tampered", sum, tampered, sd::sign(key, 0, 1, sum, data), "bad signature"},
      {"unsigned", sum, data, sd::Signature{}, "bad signature"},
      {"foreign key", sum, data, sd::sign(other, 0, 1, sum, data), "bad signature"},
      {"for uav 1", sum, data, sd::sign(key, 1, 1, sum, data), "bad signature"},
      {"another version", sum, data, sd::sign(key, 0, 2, sum, data), "bad signature"},
      {"wrong mission", wrong_sum, wrong, sd::sign(key, 0, 1, wrong_sum, wrong), "does not fit"},
      {"agent1's actor for uav 0", sum, data, sd::sign(key, 0, 1, sum, data),
       "does not fit: model is the actor of agent index 1, this UAV flies agent index 0"},
  };
  for (const auto& c : cases) {
    const auto v = inbox.offer(c.checksum, 1, c.bytes, c.sig, current);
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
  const auto owned = enabled_inbox();
  ModelInbox& inbox = *owned;
  const auto data = model("navigate/agent0.actor");
  const std::string sum = swarm::policy::actor_checksum(data);
  for (const std::string& bad :
       {std::string("\x1b[2Jabcdef0123456"), sum.substr(0, 15), sum + "0",
        std::string(16, 'A'), std::string("0123456789abcde\n"), std::string(),
        std::string(32, 'f')}) {
    const auto v = inbox.offer(bad, 1, data, sd::sign(key, 0, 1, bad, data), current);
    EXPECT_EQ(v.result, ModelInbox::Result::kRefused);
    EXPECT_EQ(v.note.rfind("deploy refused: model_checksum is not 16 lower-case hex digits (", 0),
              0u)
        << v.note;
    for (const char c : v.note) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "control byte in " << v.note;
    if (!bad.empty()) {
      EXPECT_EQ(v.note.find(bad), std::string::npos) << v.note;
    }
  }
  EXPECT_FALSE(inbox.has_staged());
  EXPECT_NE(sd::check(sd::PublicKey{}, 0, 1, "ABCDEF0123456789", data, sd::Signature{})
                .find("16 lower-case hex digits"),
            std::string::npos);
}

// A recorded, validly signed older deployment replayed: refused with the reason, the store
// keeps the newer model, and the highest version survives a restart (a new inbox on the
// same store). A rollback is the old file deployed again under a higher version.
TEST_F(ModelInbox_, OlderOrEqualVersionsAreRefusedAlsoAfterARestart) {
  const auto a = variant("a"), b = variant("b");
  {
    const auto owned = enabled_inbox();
  ModelInbox& inbox = *owned;
    EXPECT_EQ(inbox.highest_version(), 0u);
    EXPECT_EQ(deploy(inbox, 3, a).result, ModelInbox::Result::kStaged);
    EXPECT_EQ(deploy(inbox, 3, a).result, ModelInbox::Result::kStaged) << "the same again";
    const auto v = deploy(inbox, 5, b);
    EXPECT_EQ(v.result, ModelInbox::Result::kStaged) << v.note;
    const auto replay = deploy(inbox, 3, a);
    EXPECT_EQ(replay.result, ModelInbox::Result::kRefused);
    EXPECT_NE(replay.note.find("version 3 is not above 5, the highest this UAV has accepted"),
              std::string::npos)
        << replay.note;
    EXPECT_EQ(deploy(inbox, 5, a).result, ModelInbox::Result::kRefused) << "equal, other file";
    EXPECT_EQ(inbox.take_staged()->checksum(), swarm::policy::actor_checksum(b));
  }
  EXPECT_EQ(sd::read_model_file(stored().string()), b);
  const auto owned = enabled_inbox();
  ModelInbox& restarted = *owned;
  EXPECT_EQ(restarted.highest_version(), 5u);
  EXPECT_EQ(deploy(restarted, 4, a).result, ModelInbox::Result::kRefused);
  EXPECT_EQ(sd::read_model_file(stored().string()), b) << "a replay overwrote the store";
  const auto rollback = deploy(restarted, 6, a);
  EXPECT_EQ(rollback.result, ModelInbox::Result::kStaged) << rollback.note;
  EXPECT_EQ(sd::read_model_file(stored().string()), a);
  EXPECT_EQ(restarted.highest_version(), 6u);
}

// The flight loop's side of the inbox (set_flying, has_staged, take_staged: what it calls
// at a step boundary) never waits for a verification: the deploy worker verifies a flood of
// 256 KiB forged samples and then a valid deploy while the flight loop holds its own lock
// throughout and keeps calling. Were a call to wait for the verification under way, the
// flight side would spend most of the worker's time inside its calls; it spends almost none.
TEST_F(ModelInbox_, VerificationRunsOffTheFlightLock) {
  const auto owned = enabled_inbox();
  ModelInbox& inbox = *owned;
  inbox.set_flying(current);
  const auto good = variant("good");
  const std::string good_sum = swarm::policy::actor_checksum(good);
  const std::vector<std::uint8_t> junk(sd::kMaxModelBytes, 0x5a);
  const std::string junk_sum = "0123456789abcdef";
  // Well-formed but by another key: verified in full (a zero signature is refused early).
  const sd::Signature forged = sd::sign(other, 0, 1, junk_sum, junk);
  constexpr int kFlood = 200;
  std::mutex flight_lock;  // stands for OnboardNode's agent_mutex_
  std::unique_lock<std::mutex> flying(flight_lock);
  using Clock = std::chrono::steady_clock;
  std::atomic<bool> done{false};
  std::atomic<double> worker_s{0.0};
  std::thread worker([&] {
    const auto t0 = Clock::now();
    for (int i = 0; i < kFlood; ++i) inbox.offer(junk_sum, 1, junk, forged);
    inbox.offer(good_sum, 1, good, sd::sign(key, 0, 1, good_sum, good));
    worker_s = std::chrono::duration<double>(Clock::now() - t0).count();
    done = true;
  });
  double worst_s = 0.0, inside_s = 0.0;
  long calls = 0;
  std::unique_ptr<Agent> swapped;
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!swapped && Clock::now() < deadline) {
    const auto t0 = Clock::now();
    inbox.set_flying(current);
    if (inbox.has_staged()) swapped = inbox.take_staged();
    const double call_s = std::chrono::duration<double>(Clock::now() - t0).count();
    worst_s = std::max(worst_s, call_s);
    inside_s += call_s;
    ++calls;
    std::this_thread::yield();
  }
  worker.join();
  flying.unlock();
  ASSERT_TRUE(done.load());
  ASSERT_TRUE(swapped) << "the valid deploy never became ready";
  EXPECT_EQ(swapped->checksum(), good_sum);
  std::printf("worker %.1f ms for %d offers; %ld flight-side calls meanwhile, %.3f ms inside "
              "them, longest %.3f ms\n",
              worker_s.load() * 1e3, kFlood + 1, calls, inside_s * 1e3, worst_s * 1e3);
  EXPECT_GE(calls, 2);
  EXPECT_LT(inside_s, 0.1 * worker_s.load()) << "the flight side waited for verifications";
}

}  // namespace
