// DDS Security on loopback: who may say what. A real ground-station adapter (GsNode, with
// the ground station's identity) counts what it accepts while rogue participants talk to
// it: one without a certificate, one whose certificate comes from a foreign CA, and a UAV
// whose (valid) certificate is for another id. Each test has its own domain and topics
// and waits with timeouts (secure matching takes about a second).
// Keystores: made at test time by scripts/swarm-keys (fixture secure_keys, CMakeLists.txt)
// in the build tree (SWARM_TEST_KEYS/main and SWARM_TEST_KEYS/foreign).
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>

#include "swarm/dds/participant.hpp"
#include "swarm/groundstation/gs_node.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
using swarm::dds::Participant;
using TopicId = Participant::TopicId;
using Clock = std::chrono::steady_clock;

int g_test = 0;  // per test: its own domain and topic prefix

swarm::dds::Options options(const std::string& keystore, const std::string& identity, int uav) {
  swarm::dds::Options o;
  o.domain = 206 + static_cast<int>(getpid() % 4) * 6 + g_test;  // 206..229
  o.qos_file = swarm::dds::find_qos_file("");
  o.topic_prefix = "secure_test_" + std::to_string(getpid()) + "_" + std::to_string(g_test);
  o.keystore = keystore;
  o.identity = identity;
  o.uav_id = uav;
  o.name = identity.empty() ? "rogue" : identity;
  return o;
}

class Secure : public ::testing::Test {
 protected:
  void SetUp() override {
    ++g_test;
  }
  std::string keys_ = std::string(SWARM_TEST_KEYS) + "/main";
  std::string foreign_ = std::string(SWARM_TEST_KEYS) + "/foreign";
};

// A participant speaking as UAV `uav` that keeps publishing statuses and actions claiming
// to be UAV `claimed`.
struct Talker {
  Talker(const swarm::dds::Options& o, int claimed) : p(o), claimed(claimed) {
    status = p.writer(TopicId::kAgentStatus, swarm::dds::kStatusWriterProfile);
    action = p.writer(TopicId::kAction, swarm::dds::kActionWriterProfile);
  }
  void talk(int step) {
    swarm::msg::AgentStatus s;
    s.uav_id(static_cast<std::uint16_t>(claimed));
    s.state(swarm::msg::LIFECYCLE_READY);
    s.role("uav");
    s.last_step(step);
    status->write(&s);
    status->assert_liveliness();
    swarm::msg::ActionCommand a;
    a.uav_id(static_cast<std::uint16_t>(claimed));
    a.step(step);
    a.ax(0.5f);
    action->write(&a);
  }
  Participant p;
  int claimed;
  fdds::DataWriter* status = nullptr;
  fdds::DataWriter* action = nullptr;
};

struct Counts {
  int statuses[8] = {};
  int actions[8] = {};
};

// Lets the talkers talk every 50 ms and counts, per claimed uav id, what the ground
// station accepts, until `done` holds or `seconds` pass.
Counts listen(swarm::groundstation::GsNode& gs, const std::vector<Talker*>& talkers,
              double seconds, const std::function<bool(const Counts&)>& done) {
  Counts c;
  swarm::groundstation::Inbox inbox;
  inbox.reserve(8);
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  int step = 0;
  while (Clock::now() < until && !done(c)) {
    for (Talker* t : talkers) t->talk(step);
    ++step;
    inbox.clear();
    gs.poll(Clock::now() + std::chrono::milliseconds(50), inbox);
    for (std::size_t i = 0; i < inbox.status_count; ++i) {
      const int id = inbox.statuses[i].uav_id;
      if (id >= 0 && id < 8) ++c.statuses[id];
    }
    for (const auto& a : inbox.actions) {
      if (a.uav_id >= 0 && a.uav_id < 8) ++c.actions[a.uav_id];
    }
  }
  return c;
}

// The legitimate UAV 1 talks beside the rogue, so each test also shows that the secure
// channel works (its samples arrive) while the rogue's claims for UAV 0 never do.
void expect_refused(const std::string& keys, const swarm::dds::Options& rogue_options,
                    bool counted_as_unauthorised) {
  swarm::groundstation::GsNode gs(options(keys, "groundstation", -1));
  Talker legit(options(keys, "uav1", 1), 1);
  Talker rogue(rogue_options, 0);
  const auto t0 = Clock::now();
  // Until the legitimate UAV has been heard for 2 s (secure matching takes about 1 s, so
  // the rogue, created at the same time, had as long), at most 20 s.
  Clock::time_point heard{};
  const Counts c = listen(gs, {&legit, &rogue}, 20.0, [&heard](const Counts& c) {
    if (c.statuses[1] == 0 || c.actions[1] == 0) return false;
    if (heard == Clock::time_point{}) heard = Clock::now();
    return Clock::now() - heard > std::chrono::seconds(2);
  });
  std::printf("legitimate uav 1 heard: %d statuses, %d actions, first after %.2f s; rogue claims for "
              "uav 0 accepted: %d statuses, %d actions; refused as unauthorised: %llu\n",
              c.statuses[1], c.actions[1],
              std::chrono::duration<double>(heard - t0).count(), c.statuses[0],
              c.actions[0], static_cast<unsigned long long>(gs.rejected_unauthorised()));
  EXPECT_GE(c.statuses[1], 20) << "the legitimate UAV was not heard: the test shows nothing";
  EXPECT_GE(c.actions[1], 20);
  EXPECT_EQ(c.statuses[0], 0) << "a rogue status was accepted";
  EXPECT_EQ(c.actions[0], 0) << "a rogue action was accepted";
  if (counted_as_unauthorised) {
    EXPECT_GT(gs.rejected_unauthorised(), 0u) << "the forged samples never even arrived";
  } else {
    EXPECT_EQ(gs.rejected_unauthorised(), 0u) << "an unauthenticated writer was matched";
  }
}

TEST_F(Secure, RogueWithoutCertificateGetsNothingAccepted) {
  swarm::dds::Options rogue = options("", "", 0);  // plain participant, same domain and topics
  expect_refused(keys_, rogue, false);
}

TEST_F(Secure, RogueWithForeignCaGetsNothingAccepted) {
  expect_refused(keys_, options(foreign_, "uav0", 0), false);
}

TEST_F(Secure, UavWithAnotherIdsCertificateGetsNothingAccepted) {
  // uav1's valid certificate, writing in its own partition, claiming to be UAV 0.
  expect_refused(keys_, options(keys_, "uav1", 1), true);
}

TEST_F(Secure, PermissionsRefuseWritersOutsideTheRole) {
  // Locally enforced: the permissions of each identity allow only its own topics.
  const auto refuses = [](const swarm::dds::Options& o, TopicId t, const char* profile) {
    Participant p(o);
    EXPECT_THROW(p.writer(t, profile), swarm::dds::DdsError) << o.identity;
  };
  refuses(options(keys_, "uav1", 0), TopicId::kAction, swarm::dds::kActionWriterProfile);
  refuses(options(keys_, "uav1", 1), TopicId::kState, swarm::dds::kStateWriterProfile);
  refuses(options(keys_, "uav1", 1), TopicId::kMission, swarm::dds::kMissionWriterProfile);
  refuses(options(keys_, "uav1", 1), TopicId::kCommand, swarm::dds::kCommandWriterProfile);
  refuses(options(keys_, "operator", -1), TopicId::kState, swarm::dds::kStateWriterProfile);
  refuses(options(keys_, "operator", -1), TopicId::kMission, swarm::dds::kMissionWriterProfile);
  refuses(options(keys_, "operator", 3), TopicId::kAction, swarm::dds::kActionWriterProfile);
  refuses(options(keys_, "groundstation", -1), TopicId::kCommand,
          swarm::dds::kCommandWriterProfile);
  refuses(options(keys_, "groundstation", 0), TopicId::kAgentStatus,
          swarm::dds::kStatusWriterProfile);
  // And each role's own writers are created.
  Participant uav(options(keys_, "uav2", 2));
  EXPECT_NO_THROW(uav.writer(TopicId::kAction, swarm::dds::kActionWriterProfile));
  Participant op(options(keys_, "operator", -1));
  EXPECT_NO_THROW(op.writer(TopicId::kCommand, swarm::dds::kCommandWriterProfile));
}

TEST_F(Secure, StatesFromARogueNeverReachAUav) {
  Participant uav(options(keys_, "uav0", 0));
  fdds::DataReader* r = uav.reader(TopicId::kState, swarm::dds::kStateReaderProfile);
  Participant gs(options(keys_, "groundstation", -1));
  fdds::DataWriter* real = gs.writer(TopicId::kState, swarm::dds::kStateWriterProfile);
  Participant plain(options("", "", -1));
  fdds::DataWriter* fake = plain.writer(TopicId::kState, swarm::dds::kStateWriterProfile);
  Participant foreign(options(foreign_, "groundstation", -1));
  fdds::DataWriter* foreign_w = foreign.writer(TopicId::kState, swarm::dds::kStateWriterProfile);
  int real_got = 0, fake_got = 0;
  const auto until = Clock::now() + std::chrono::seconds(20);
  for (int i = 0; Clock::now() < until && real_got < 20; ++i) {
    swarm::msg::StepStates s;
    s.step(i);
    s.mission_id(1);  // the real ground station's
    real->write(&s);
    s.mission_id(666);  // the rogues'
    fake->write(&s);
    foreign_w->write(&s);
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50000000));
    fdds::SampleInfo info;
    swarm::msg::StepStates got;
    while (r->take_next_sample(&got, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      (got.mission_id() == 1 ? real_got : fake_got)++;
    }
  }
  EXPECT_GE(real_got, 20) << "the ground station's states did not arrive";
  EXPECT_EQ(fake_got, 0) << "a rogue's states reached the UAV";
}

TEST_F(Secure, MultihostProfileNeedsSecurityOrInsecureFlag) {
  setenv("SWARM_DDS_PARTICIPANT_PROFILE", swarm::dds::kMultihostProfile, 1);
  swarm::dds::Options o = options("", "", -1);
  try {
    Participant p(o);
    ADD_FAILURE() << "the multihost profile ran without security";
  } catch (const swarm::dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("--insecure"), std::string::npos) << e.what();
  }
  unsetenv("SWARM_DDS_PARTICIPANT_PROFILE");
}

}  // namespace
