// The model file (docs/model-format.md): encoding, decoding with every length checked
// before it is used, and an atomic save.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "swarm/policy/actor.hpp"
#include "swarm/world/file.hpp"

namespace swarm::policy {
namespace {

constexpr char kMagic[8] = {'S', 'W', 'A', 'R', 'M', 'A', 'C', 'T'};
// Version 2 added the example count (several examples) and stores the effective world in
// the mission config; version 1 files (one example) are still read.
constexpr std::uint32_t kFormatVersion = 2;
constexpr std::uint32_t kOldestVersion = 1;
// magic (8) + version (4) + total size (8); the checksum trailer is 8 more.
constexpr std::size_t kHeaderBytes = 20;
constexpr std::size_t kTrailerBytes = 8;

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
  throw ModelError(what + ": " + problem);
}

// Little-endian writer, byte by byte so the file is the same on any host.
class Writer {
 public:
  void u32(std::uint32_t x) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
  }
  void u64(std::uint64_t x) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
  }
  void i32(int x) { u32(static_cast<std::uint32_t>(x)); }
  void f32(float x) {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    u32(bits);
  }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void raw(const char* p, std::size_t n) { bytes_.insert(bytes_.end(), p, p + n); }
  void patch_u64(std::size_t at, std::uint64_t x) {
    for (int i = 0; i < 8; ++i) bytes_[at + i] = static_cast<std::uint8_t>(x >> (8 * i));
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// Bounds-checked little-endian reader over [begin, end). Every read names the field, so a
// truncated or corrupt file says where it broke.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t begin, std::size_t end, const std::string& what)
      : data_(data), pos_(begin), end_(end), what_(what) {}

  std::uint32_t u32(const char* field) {
    need(4, field);
    std::uint32_t x = 0;
    for (int i = 0; i < 4; ++i) x |= static_cast<std::uint32_t>(data_[pos_ + i]) << (8 * i);
    pos_ += 4;
    return x;
  }
  std::uint64_t u64(const char* field) {
    need(8, field);
    std::uint64_t x = 0;
    for (int i = 0; i < 8; ++i) x |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += 8;
    return x;
  }
  int i32(const char* field) { return static_cast<int>(static_cast<std::int32_t>(u32(field))); }
  float f32(const char* field) {
    const std::uint32_t bits = u32(field);
    float x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }
  std::string str(const char* field) {
    const std::uint32_t n = u32(field);
    if (n > kMaxStringBytes) {
      fail(what_, std::string(field) + " is " + std::to_string(n) +
                      " bytes long, more than the 1 MiB limit (corrupt length?)");
    }
    need(n, field);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  // Reads n floats; n is checked against the bytes left before anything is allocated.
  void floats(float* out, std::size_t n, const char* field) {
    need(n * 4, field);
    for (std::size_t i = 0; i < n; ++i) out[i] = f32(field);
  }
  std::size_t pos() const { return pos_; }
  std::size_t left() const { return end_ - pos_; }

 private:
  void need(std::size_t n, const char* field) const {
    if (n > end_ - pos_) {
      fail(what_, std::string("truncated: ") + field + " at byte " + std::to_string(pos_) +
                      " needs " + std::to_string(n) + " bytes, " + std::to_string(end_ - pos_) +
                      " left");
    }
  }

  const std::uint8_t* data_;
  std::size_t pos_;
  std::size_t end_;
  const std::string& what_;
};

std::string hex16(std::uint64_t x) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

int checked_dim(std::uint32_t d, const std::string& what, const std::string& field) {
  if (d < 1 || d > static_cast<std::uint32_t>(kMaxLayerDim)) {
    fail(what, field + " is " + std::to_string(d) + ", not in [1, 4096]");
  }
  return static_cast<int>(d);
}

}  // namespace

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string actor_checksum(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < kHeaderBytes + kTrailerBytes) {
    throw ModelError("actor_checksum: " + std::to_string(bytes.size()) +
                     " bytes is shorter than any model file");
  }
  return hex16(fnv1a64(bytes.data(), bytes.size() - kTrailerBytes));
}

std::vector<std::uint8_t> encode_actor(const Actor& actor) {
  validate_actor(actor, "encode_actor");
  const ActorMeta& m = actor.meta;
  for (const std::string* s : {&m.mission, &m.role, &m.obs_layout, &m.algorithm, &m.git_commit,
                               &m.train_config, &m.mission_config}) {
    if (s->size() > kMaxStringBytes) fail("encode_actor", "a text field is over 1 MiB");
  }
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  w.u32(kFormatVersion);
  w.u64(0);  // total size, patched below
  w.str(m.mission);
  w.str(m.role);
  w.i32(m.agent_index);
  w.i32(m.num_agents);
  w.i32(m.obs_dim);
  w.i32(m.act_dim);
  w.str(m.obs_layout);
  w.str(m.algorithm);
  w.str(m.git_commit);
  w.str(m.train_config);
  w.str(m.mission_config);
  w.u32(static_cast<std::uint32_t>(actor.layers.size()));
  for (const Layer& l : actor.layers) {
    w.u32(static_cast<std::uint32_t>(l.in_dim()));
    w.u32(static_cast<std::uint32_t>(l.out_dim()));
    w.u32(static_cast<std::uint32_t>(l.act));
  }
  w.u32(static_cast<std::uint32_t>(m.num_examples()));
  for (float x : m.example_input) w.f32(x);
  for (float x : m.example_output) w.f32(x);
  for (const Layer& l : actor.layers) {
    for (Eigen::Index r = 0; r < l.w.rows(); ++r) {
      for (Eigen::Index c = 0; c < l.w.cols(); ++c) w.f32(l.w(r, c));  // row-major
    }
    for (Eigen::Index r = 0; r < l.b.size(); ++r) w.f32(l.b(r));
  }
  std::vector<std::uint8_t>& bytes = w.bytes();
  w.patch_u64(12, bytes.size() + kTrailerBytes);
  w.u64(fnv1a64(bytes.data(), bytes.size()));
  return std::move(bytes);
}

Actor decode_actor(const std::vector<std::uint8_t>& bytes, const std::string& what) {
  const std::size_t n = bytes.size();
  // The header in order: magic, version, size, checksum, so each error names its cause.
  if (n == 0) fail(what, "empty file");
  if (std::memcmp(bytes.data(), kMagic, std::min(n, sizeof kMagic)) != 0) {
    fail(what, "not a swarm model file (wrong magic; expected \"SWARMACT\")");
  }
  const std::size_t min_size = kHeaderBytes + kTrailerBytes;
  if (n < min_size) {
    fail(what, "truncated: " + std::to_string(n) + " bytes, a model file has at least " +
                   std::to_string(min_size));
  }
  Reader header(bytes.data(), sizeof kMagic, kHeaderBytes, what);
  const std::uint32_t version = header.u32("format version");
  if (version < kOldestVersion || version > kFormatVersion) {
    fail(what, "unsupported format version " + std::to_string(version) +
                   " (this build reads versions " + std::to_string(kOldestVersion) + " to " +
                   std::to_string(kFormatVersion) + ")");
  }
  const std::uint64_t total = header.u64("total size");
  if (total > n) {
    fail(what, "truncated: the file has " + std::to_string(n) + " bytes, its header says " +
                   std::to_string(total));
  }
  if (total < n) {
    fail(what, "the file has " + std::to_string(n) + " bytes, its header says " +
                   std::to_string(total) + " (trailing bytes or corrupt size)");
  }
  const std::size_t body_end = n - kTrailerBytes;
  Reader trailer(bytes.data(), body_end, n, what);
  const std::uint64_t stored = trailer.u64("checksum");
  const std::uint64_t computed = fnv1a64(bytes.data(), body_end);
  if (stored != computed) {
    fail(what, "checksum mismatch: stored " + hex16(stored) + ", computed " + hex16(computed) +
                   " (the file is corrupt)");
  }

  Reader r(bytes.data(), kHeaderBytes, body_end, what);
  Actor actor;
  ActorMeta& m = actor.meta;
  m.mission = r.str("mission");
  m.role = r.str("role");
  m.agent_index = r.i32("agent index");
  m.num_agents = r.i32("num agents");
  m.obs_dim = static_cast<int>(checked_dim(r.u32("obs_dim"), what, "obs_dim"));
  m.act_dim = static_cast<int>(checked_dim(r.u32("act_dim"), what, "act_dim"));
  m.obs_layout = r.str("observation layout");
  m.algorithm = r.str("algorithm");
  m.git_commit = r.str("git commit");
  m.train_config = r.str("training config");
  m.mission_config = r.str("mission config");
  const std::uint32_t num_layers = r.u32("layer count");
  if (num_layers < 1 || num_layers > static_cast<std::uint32_t>(kMaxLayers)) {
    fail(what, "layer count " + std::to_string(num_layers) + " not in [1, 64]");
  }
  // The layer table first, into a small fixed array: nothing is sized from it until the
  // bytes it declares are known to be in the file.
  struct Shape {
    int in = 0, out = 0;
    std::uint32_t act = 0;
  };
  Shape shapes[kMaxLayers];
  for (std::uint32_t i = 0; i < num_layers; ++i) {
    const std::string name = "layer " + std::to_string(i);
    Shape& sh = shapes[i];
    sh.in = checked_dim(r.u32("layer table"), what, name + " input size");
    sh.out = checked_dim(r.u32("layer table"), what, name + " output size");
    sh.act = r.u32("layer table");
    if (sh.act > static_cast<std::uint32_t>(Activation::kTanh)) {
      fail(what, name + " has unknown activation code " + std::to_string(sh.act));
    }
    const int prev = i == 0 ? m.obs_dim : shapes[i - 1].out;
    if (sh.in != prev) {
      fail(what, "layer dims do not chain: " + name + " takes " + std::to_string(sh.in) +
                     " inputs, previous size is " + std::to_string(prev) +
                     (i == 0 ? " (obs_dim)" : ""));
    }
  }
  if (shapes[num_layers - 1].out != m.act_dim) {
    fail(what, "layer dims do not chain: last layer gives " +
                   std::to_string(shapes[num_layers - 1].out) + " outputs, act_dim is " +
                   std::to_string(m.act_dim));
  }
  const std::uint32_t examples = version >= 2 ? r.u32("example count") : 1;
  if (examples < 1 || examples > static_cast<std::uint32_t>(kMaxExamples)) {
    fail(what, "example count " + std::to_string(examples) + " not in [1, 64]");
  }
  // Every float the rest of the file must hold, against the bytes that are left. At most
  // 64 x 4096 x 4097 + 64 x 8192 floats, so the sum cannot overflow 64 bits.
  std::uint64_t floats = std::uint64_t{examples} * static_cast<std::uint64_t>(m.obs_dim + m.act_dim);
  for (std::uint32_t i = 0; i < num_layers; ++i) {
    floats += static_cast<std::uint64_t>(shapes[i].out) * static_cast<std::uint64_t>(shapes[i].in + 1);
  }
  if (floats * 4 != r.left()) {
    fail(what, std::string(floats * 4 > r.left() ? "truncated: " : "") + "the layer table and " +
                   "example count declare " + std::to_string(floats * 4) +
                   " bytes of examples and weights, the file has " + std::to_string(r.left()) +
                   " left" + (floats * 4 > r.left() ? "" : " (unexpected bytes after the weights)"));
  }
  actor.layers.resize(num_layers);
  for (std::uint32_t i = 0; i < num_layers; ++i) {
    actor.layers[i].w.resize(shapes[i].out, shapes[i].in);
    actor.layers[i].b.resize(shapes[i].out);
    actor.layers[i].act = static_cast<Activation>(shapes[i].act);
  }
  m.format_version = version;
  m.example_input.resize(std::size_t{examples} * static_cast<std::size_t>(m.obs_dim));
  r.floats(m.example_input.data(), m.example_input.size(), "example input");
  m.example_output.resize(std::size_t{examples} * static_cast<std::size_t>(m.act_dim));
  r.floats(m.example_output.data(), m.example_output.size(), "example output");
  for (std::uint32_t i = 0; i < num_layers; ++i) {
    Layer& l = actor.layers[i];
    // Row-major in the file; Eigen's default storage is column-major.
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w(l.w.rows(), l.w.cols());
    r.floats(w.data(), static_cast<std::size_t>(w.size()), "weights");
    l.w = w;
    r.floats(l.b.data(), static_cast<std::size_t>(l.b.size()), "biases");
  }
  if (r.pos() != body_end) {
    fail(what, std::to_string(body_end - r.pos()) + " unexpected bytes after the weights");
  }
  validate_actor(actor, what);
  return actor;
}

std::string model_path(const std::string& dir, int agent) {
  return (std::filesystem::path(dir) / ("agent" + std::to_string(agent) + ".actor")).string();
}

std::string shared_model_path(const std::string& dir) {
  return (std::filesystem::path(dir) / kSharedModelFile).string();
}

std::vector<std::uint8_t> read_model_file(const std::string& path) {
  try {
    const std::string bytes = world::read_file(path);
    return {bytes.begin(), bytes.end()};
  } catch (const world::FileError& e) {
    throw ModelError(e.what());
  }
}

Actor load_actor(const std::string& path) { return decode_actor(read_model_file(path), path); }

void save_actor(const std::string& path, const Actor& actor) {
  const std::vector<std::uint8_t> bytes = [&] {
    try {
      return encode_actor(actor);
    } catch (const ModelError& e) {
      // Re-label with the destination so the error names the file being written.
      std::string msg = e.what();
      const std::string prefix = "encode_actor: ";
      if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
      throw ModelError(path + ": refusing to save: " + msg);
    }
  }();
  // Same directory as the target, so rename() is atomic (one filesystem).
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(path, "cannot create " + tmp + ": " + std::strerror(errno));
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      fail(path, "write to " + tmp + " failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(tmp.c_str());
    fail(path, "cannot rename " + tmp + " into place: " + err);
  }
}

}  // namespace swarm::policy
