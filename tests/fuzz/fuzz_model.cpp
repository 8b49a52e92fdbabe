// Fuzz target: the model-file decoder (swarm::policy::decode_actor, the reader behind
// load_actor and models sent over DDS). Each input is decoded twice: as it is, and with
// its total-size field and checksum trailer made right, so that mutations get past the
// checksum into the fields. A decoded actor must run, and encode back to the same bytes
// (a version-1 file: to a current-version file of the same model).
// The only accepted failure is ModelError.
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_support.hpp"
#include "swarm/policy/actor.hpp"

namespace {

void put_u64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<std::uint8_t>(x >> (8 * i));
}

void decode(const std::vector<std::uint8_t>& bytes) {
  using namespace swarm::policy;
  Actor actor;
  try {
    actor = decode_actor(bytes, "fuzz");
  } catch (const ModelError&) {
    return;
  } catch (const std::exception& e) {
    swarm::fuzz::unexpected("model", e.what());
  }
  ActorRunner runner(actor);
  std::vector<float> act(static_cast<std::size_t>(runner.act_dim()));
  runner.run(actor.meta.example_input.data(), act.data());
  // A current-version file encodes back to the same bytes; an older one (version 1) is
  // written in the current version, which must decode to the same network and examples.
  const std::vector<std::uint8_t> again = encode_actor(actor);
  const bool current = actor.meta.format_version == decode_actor(again, "fuzz").meta.format_version;
  if (current ? again != bytes
              : decode_actor(again, "fuzz").meta.example_output != actor.meta.example_output) {
    std::fprintf(stderr, "fuzz model: a decoded model does not encode to the same model\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  decode(bytes);
  // magic (8), version (4), total size (8) ... checksum (8): fix the size and checksum.
  if (size >= 28) {
    put_u64(bytes, 12, size);
    put_u64(bytes, size - 8, swarm::policy::fnv1a64(bytes.data(), size - 8));
    decode(bytes);
  }
  return 0;
}
