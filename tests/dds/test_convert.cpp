// The DDS conversion of the mission message (swarm::dds::to_msg / from_msg) carries every
// field through a serialized sample, the observation config too (issue 19), and keeps an
// unknown value as it arrived, for link::check to refuse.
#include <gtest/gtest.h>

#include <string>

#include "swarm/dds/participant.hpp"
#include "swarm/link/validate.hpp"
#include "swarm/msg/MissionPubSubTypes.h"

namespace {

namespace link = swarm::link;
namespace msg = swarm::msg;
namespace world = swarm::world;

link::MissionInfo local_navigate() {
  link::MissionInfo m;
  m.mission_id = 11;
  m.kind = world::Mission::kNavigate;
  m.num_uavs = 2;
  m.fixed = {{0.5, -0.25}, {1.0, 2.0}};
  m.uavs = {{0, world::Role::kUav, "0123456789abcdef"}, {1, world::Role::kUav, ""}};
  m.dt = 0.1;
  m.step_limit = 25;
  m.observation.kind = world::ObservationKind::kLocal;
  m.observation.neighbours = 5;
  m.observation.landmarks = 6;
  m.observation.range = 3.25;
  return m;
}

// to_msg, serialize, deserialize, from_msg: what a receiving process gets.
link::MissionInfo over_the_wire(const msg::Mission& sample) {
  msg::MissionPubSubType type;
  msg::Mission copy = sample;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  EXPECT_TRUE(type.serialize(&copy, &payload));
  msg::Mission received;
  EXPECT_TRUE(type.deserialize(&payload, &received));
  link::MissionInfo out;
  swarm::dds::from_msg(received, out);
  return out;
}

}  // namespace

TEST(Convert, MissionObservationCrossesTheWire) {
  const link::MissionInfo m = local_navigate();
  msg::Mission sample;
  swarm::dds::to_msg(m, sample);
  EXPECT_EQ(sample.observation_kind(), 1);
  const link::MissionInfo got = over_the_wire(sample);
  EXPECT_EQ(got.observation, m.observation);
  EXPECT_EQ(got.num_uavs, 2);
  EXPECT_EQ(got.uavs[0].model_checksum, "0123456789abcdef");
  EXPECT_TRUE(link::check(got).ok()) << link::check(got).what();
  EXPECT_EQ(link::params_of(got).observation, m.observation);
}

TEST(Convert, FullObservationIsSentAsZeros) {
  link::MissionInfo m = local_navigate();
  m.observation = world::Observation{};
  msg::Mission sample;
  swarm::dds::to_msg(m, sample);
  EXPECT_EQ(sample.observation_kind(), 0);
  EXPECT_EQ(sample.observation_neighbours(), 0);
  EXPECT_EQ(sample.observation_range(), 0.0);
  const link::MissionInfo got = over_the_wire(sample);
  EXPECT_EQ(got.observation, world::Observation{});
  EXPECT_TRUE(link::check(got).ok()) << link::check(got).what();
}

// A peer may send any octet and any count: kept as sent, then refused by link::check.
TEST(Convert, UnknownObservationValuesAreKeptAndRefused) {
  msg::Mission sample;
  swarm::dds::to_msg(local_navigate(), sample);
  sample.observation_kind(200);
  link::MissionInfo got = over_the_wire(sample);
  EXPECT_EQ(static_cast<int>(got.observation.kind), 200);
  EXPECT_NE(std::string(link::check(got).what()).find("observation_kind"), std::string::npos);
  swarm::dds::to_msg(local_navigate(), sample);
  sample.observation_neighbours(65535);
  got = over_the_wire(sample);
  EXPECT_EQ(got.observation.neighbours, 65535);
  EXPECT_NE(std::string(link::check(got).what()).find("observation_neighbours 65535"), std::string::npos)
      << link::check(got).what();
}
