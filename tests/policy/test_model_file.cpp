// Model file: round trip, and every kind of corruption gives a ModelError that says what.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "alloc_counter.hpp"
#include "swarm/policy/actor.hpp"

namespace swarm::policy {
namespace {

ActorMeta small_meta() {
  ActorMeta m;
  m.mission = "navigate";
  m.role = "uav";
  m.agent_index = 1;
  m.num_agents = 3;
  m.obs_dim = 4;
  m.act_dim = 2;
  m.obs_layout = "v2,p2";
  m.algorithm = "maddpg";
  m.train_config = "lr: 0.01\n";
  m.mission_config = "num_uavs: 3\n";
  m.git_commit = "abc123";
  return m;
}

// Byte offsets of fields in an encoding of small_meta() (docs/model-format.md).
constexpr std::size_t kVersionAt = 8;
constexpr std::size_t kSizeAt = 12;
constexpr std::size_t kMissionLenAt = 20;
constexpr std::size_t kObsDimAt = 20 + 4 + 8 + 4 + 3 + 8;  // after mission, role, 2 ints
std::size_t layer_table_at() {
  const ActorMeta m = small_meta();
  std::size_t at = kObsDimAt + 8;
  for (const std::string* s :
       {&m.obs_layout, &m.algorithm, &m.git_commit, &m.train_config, &m.mission_config}) {
    at += 4 + s->size();
  }
  return at + 4;  // layer count
}

void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(x >> (8 * i));
}
// Recomputes the checksum trailer, so a test reaches the checks behind it.
void reseal(std::vector<std::uint8_t>& b) {
  const std::uint64_t h = fnv1a64(b.data(), b.size() - 8);
  for (int i = 0; i < 8; ++i) b[b.size() - 8 + i] = static_cast<std::uint8_t>(h >> (8 * i));
}

void expect_error(const std::vector<std::uint8_t>& bytes, const std::string& fragment) {
  try {
    decode_actor(bytes, "test.model");
    FAIL() << "no error, expected one containing '" << fragment << "'";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("test.model: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

void expect_equal(const Actor& a, const Actor& b) {
  EXPECT_EQ(a.meta.mission, b.meta.mission);
  EXPECT_EQ(a.meta.role, b.meta.role);
  EXPECT_EQ(a.meta.agent_index, b.meta.agent_index);
  EXPECT_EQ(a.meta.num_agents, b.meta.num_agents);
  EXPECT_EQ(a.meta.obs_dim, b.meta.obs_dim);
  EXPECT_EQ(a.meta.act_dim, b.meta.act_dim);
  EXPECT_EQ(a.meta.obs_layout, b.meta.obs_layout);
  EXPECT_EQ(a.meta.algorithm, b.meta.algorithm);
  EXPECT_EQ(a.meta.train_config, b.meta.train_config);
  EXPECT_EQ(a.meta.mission_config, b.meta.mission_config);
  EXPECT_EQ(a.meta.git_commit, b.meta.git_commit);
  EXPECT_EQ(a.meta.example_input, b.meta.example_input);
  EXPECT_EQ(a.meta.example_output, b.meta.example_output);
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (std::size_t i = 0; i < a.layers.size(); ++i) {
    EXPECT_EQ(a.layers[i].act, b.layers[i].act);
    EXPECT_TRUE(a.layers[i].w == b.layers[i].w) << "layer " << i;  // bit-exact float32
    EXPECT_TRUE(a.layers[i].b == b.layers[i].b) << "layer " << i;
  }
}

std::string temp_path(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return (std::filesystem::temp_directory_path() /
          (std::string("swarm_") + info->name() + "_" + name))
      .string();
}

TEST(ModelFile, RoundTripBytes) {
  const Actor a = make_actor(small_meta(), {3, 5}, 7);
  const std::vector<std::uint8_t> bytes = encode_actor(a);
  expect_equal(a, decode_actor(bytes, "mem"));
  EXPECT_EQ(encode_actor(decode_actor(bytes, "mem")), bytes);
  EXPECT_EQ(actor_checksum(bytes).size(), 16u);
}

TEST(ModelFile, RoundTripFileIsAtomic) {
  ActorMeta meta = small_meta();
  meta.obs_dim = 18;
  const Actor a = make_actor(meta, {128, 128}, 3);
  const std::string path = temp_path("a.model");
  save_actor(path, a);
  expect_equal(a, load_actor(path));
  // Overwrite in place: the temp file is renamed away, nothing is left beside it.
  save_actor(path, make_actor(meta, {64}, 4));
  EXPECT_EQ(load_actor(path).layers.size(), 2u);
  const auto dir = std::filesystem::path(path).parent_path();
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(path + ".tmp"), std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(ModelFile, MissingFileNamesPath) {
  try {
    load_actor("/nonexistent/dir/x.model");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.model: cannot open"),
              std::string::npos);
  }
}

TEST(ModelFile, FlippedByteAfterHeaderIsChecksumError) {
  const std::vector<std::uint8_t> good = encode_actor(make_actor(small_meta(), {3}, 1));
  for (std::size_t i = 20; i < good.size(); ++i) {
    std::vector<std::uint8_t> bad = good;
    bad[i] ^= 0x10;
    expect_error(bad, "checksum mismatch");
  }
}

TEST(ModelFile, FlippedHeaderByteIsAnError) {
  const std::vector<std::uint8_t> good = encode_actor(make_actor(small_meta(), {3}, 1));
  for (std::size_t i = 0; i < 20; ++i) {
    for (std::uint8_t bit : {0x01, 0x80}) {
      std::vector<std::uint8_t> bad = good;
      bad[i] ^= bit;
      EXPECT_THROW(decode_actor(bad, "test.model"), ModelError) << "byte " << i;
    }
  }
}

TEST(ModelFile, TruncationAtEveryLengthIsClearError) {
  const std::vector<std::uint8_t> good = encode_actor(make_actor(small_meta(), {3, 5}, 1));
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::vector<std::uint8_t> cut(good.begin(), good.begin() + n);
    if (n == 0) {
      expect_error(cut, "empty");
    } else {
      expect_error(cut, "truncated");
    }
  }
}

TEST(ModelFile, TruncationOfLargeModel) {
  ActorMeta meta = small_meta();
  meta.obs_dim = 16;
  const std::vector<std::uint8_t> good = encode_actor(make_actor(meta, {128, 128}, 1));
  for (std::size_t n = 1; n < good.size(); n += 97) {
    expect_error(std::vector<std::uint8_t>(good.begin(), good.begin() + n), "truncated");
  }
}

TEST(ModelFile, TrailingBytesRejected) {
  std::vector<std::uint8_t> bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  bytes.push_back(0);
  expect_error(bytes, "trailing bytes");
}

TEST(ModelFile, WrongMagic) {
  std::vector<std::uint8_t> bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  bytes[0] = 'X';
  expect_error(bytes, "wrong magic");
  expect_error(std::vector<std::uint8_t>{'{', '"'}, "wrong magic");
}

TEST(ModelFile, WrongVersion) {
  std::vector<std::uint8_t> bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  put_u32(bytes, kVersionAt, 3);
  reseal(bytes);
  expect_error(bytes, "unsupported format version 3");
  put_u32(bytes, kVersionAt, 0);
  reseal(bytes);
  expect_error(bytes, "unsupported format version 0");
}

// Decodes `bytes` (expecting an error containing `fragment`) while counting allocations;
// returns the largest single allocation the decoder made.
std::size_t largest_allocation_decoding(const std::vector<std::uint8_t>& bytes,
                                        const std::string& fragment) {
  swarm::test::start_counting_allocations();
  std::string msg;
  try {
    decode_actor(bytes, "test.model");
  } catch (const ModelError& e) {
    msg = e.what();
  }
  const std::size_t count = swarm::test::stop_counting_allocations();
  const std::size_t largest = swarm::test::largest_allocation_bytes();
  EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  EXPECT_GT(count, 0u);  // the error message itself allocates: the counter is on
  return largest;
}

TEST(ModelFile, HugeStringLengthRejectedWithoutAllocating) {
  ASSERT_TRUE(swarm::test::allocation_counter_ready());
  std::vector<std::uint8_t> bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  put_u32(bytes, kMissionLenAt, 0xFFFFFFF0u);
  reseal(bytes);
  // The file is a few hundred bytes; no allocation may be anywhere near the declared 4 GiB.
  EXPECT_LT(largest_allocation_decoding(bytes, "1 MiB"), 4096u);
  put_u32(bytes, kMissionLenAt, 1000000);  // under the cap but past the end
  reseal(bytes);
  EXPECT_LT(largest_allocation_decoding(bytes, "truncated: mission"), 4096u);
}

// A 3.8 KB file with a valid checksum whose layer table declares 64 layers of 4096 x 4096
// (4 GiB of weights): refused before anything is sized from the table.
TEST(ModelFile, HugeLayerTableRejectedWithoutAllocating) {
  std::vector<std::uint8_t> b = {'S', 'W', 'A', 'R', 'M', 'A', 'C', 'T'};
  auto u32 = [&](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
  };
  auto str = [&](const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  };
  u32(2);
  for (int i = 0; i < 8; ++i) b.push_back(0);  // total size, set below
  str("navigate");
  str("uav");
  u32(0);     // agent index
  u32(3);     // agents
  u32(4096);  // obs_dim
  u32(4096);  // act_dim
  for (const char* s : {"v2", "maddpg", "abc", "", ""}) str(s);
  u32(64);
  for (int i = 0; i < 64; ++i) {
    u32(4096);
    u32(4096);
    u32(1);
  }
  u32(1);  // one example
  for (int i = 0; i < 8; ++i) b.push_back(0);  // checksum
  const std::uint64_t total = b.size();
  for (int i = 0; i < 8; ++i) b[12 + i] = static_cast<std::uint8_t>(total >> (8 * i));
  reseal(b);
  EXPECT_LT(b.size(), 4000u);
  EXPECT_LT(largest_allocation_decoding(b, "truncated: the layer table and example count declare"),
            65536u);
  // Declared weights that fall short of the bytes left are refused the same way.
  std::vector<std::uint8_t> good = encode_actor(make_actor(small_meta(), {3}, 1));
  good.insert(good.end() - 8, {0, 0, 0, 0});
  for (int i = 0; i < 8; ++i) good[12 + i] = static_cast<std::uint8_t>(good.size() >> (8 * i));
  reseal(good);
  expect_error(good, "unexpected bytes after the weights");
}

TEST(ModelFile, HugeLayerDimRejected) {
  std::vector<std::uint8_t> bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  put_u32(bytes, layer_table_at() + 4, 100000);  // output size of layer 0
  reseal(bytes);
  expect_error(bytes, "not in [1, 4096]");
}

TEST(ModelFile, DimsThatDoNotChain) {
  std::vector<std::uint8_t> bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  put_u32(bytes, kObsDimAt, 5);  // obs_dim 5, but layer 0 takes 4 inputs
  reseal(bytes);
  expect_error(bytes, "do not chain");

  bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  put_u32(bytes, layer_table_at() + 12, 4);  // layer 1 takes 4 inputs, layer 0 gives 3
  reseal(bytes);
  expect_error(bytes, "do not chain");

  // The writer refuses too.
  Actor a = make_actor(small_meta(), {3}, 1);
  a.meta.act_dim = 3;
  EXPECT_THROW(encode_actor(a), ModelError);
  try {
    save_actor(temp_path("bad.model"), a);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("refusing to save"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(temp_path("bad.model")));
}

TEST(ModelFile, NonFiniteWeightRejected) {
  const Actor a = make_actor(small_meta(), {3}, 1);
  std::vector<std::uint8_t> bytes = encode_actor(a);
  // The last layer's last bias sits just before the 8-byte trailer.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::uint32_t bits;
  std::memcpy(&bits, &nan, 4);
  put_u32(bytes, bytes.size() - 12, bits);
  reseal(bytes);
  expect_error(bytes, "non-finite");

  Actor b = a;
  b.layers[0].w(0, 0) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(encode_actor(b), ModelError);
}

TEST(ModelFile, ExampleOutputMustBeReproduced) {
  const Actor a = make_actor(small_meta(), {3}, 1);
  // Example output is the act_dim floats right before the weights.
  std::size_t weights = 0;
  for (const Layer& l : a.layers) weights += static_cast<std::size_t>(l.w.size() + l.b.size());
  // The last example's first output.
  const std::size_t out_at = encode_actor(a).size() - 8 - 4 * weights - 4 * 2;
  const float last = a.meta.example_output[a.meta.example_output.size() - 2];
  std::vector<std::uint8_t> bytes = encode_actor(a);
  float changed = last + 1e-3f;
  std::uint32_t bits;
  std::memcpy(&bits, &changed, 4);
  put_u32(bytes, out_at, bits);
  reseal(bytes);
  expect_error(bytes, "example output not reproduced");

  // Within tolerance is accepted.
  bytes = encode_actor(a);
  changed = last + 2e-6f;
  std::memcpy(&bits, &changed, 4);
  put_u32(bytes, out_at, bits);
  reseal(bytes);
  EXPECT_NO_THROW(decode_actor(bytes, "test.model"));

  Actor b = a;
  b.meta.example_output[1] += 0.5f;
  EXPECT_THROW(save_actor(temp_path("b.model"), b), ModelError);
}

TEST(ModelFile, SizeFieldMismatch) {
  std::vector<std::uint8_t> bytes = encode_actor(make_actor(small_meta(), {3}, 1));
  bytes[kSizeAt] ^= 0x01;
  EXPECT_THROW(decode_actor(bytes, "test.model"), ModelError);
}

TEST(ModelFile, UnknownRoleRejected) {
  Actor a = make_actor(small_meta(), {3}, 1);
  a.meta.role = "pilot";
  EXPECT_THROW(encode_actor(a), ModelError);
  a.meta.role = "uav";
  a.meta.agent_index = 3;  // == num_agents
  EXPECT_THROW(encode_actor(a), ModelError);
}

}  // namespace
}  // namespace swarm::policy
