#include "ggcnn/model_file.h"

#include <array>
#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ggcnn/architectures.h"
#include "ggcnn/model_error.h"
#include "ggtwin/atomic_file.h"

namespace ggcnn {

static_assert(std::endian::native == std::endian::little,
              "the .ggcnn reader and writer assume a little-endian host");

namespace {

// Offsets of the fixed header: magic (8), version (uint32), payload length (uint64).
constexpr std::size_t kHeaderSize = 8 + 4 + 8;
constexpr std::size_t kChecksumSize = 4;
constexpr std::uint32_t kLayerKindCount = 4;
constexpr std::size_t kMaxNameLength = 4096;

std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

// Appends little-endian values to a byte buffer.
class Writer {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u32(std::uint32_t v) { put(&v, 4); }
  void i32(std::int32_t v) { put(&v, 4); }
  void u64(std::uint64_t v) { put(&v, 8); }
  void raw(const void* p, std::size_t n) { put(p, n); }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    put(s.data(), s.size());
  }
  void floats(const std::vector<float>& v) {
    u64(v.size());
    put(v.data(), v.size() * sizeof(float));
  }
  std::vector<unsigned char>& bytes() { return bytes_; }

 private:
  void put(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    bytes_.insert(bytes_.end(), c, c + n);
  }
  std::vector<unsigned char> bytes_;
};

// Reads little-endian values from the payload, failing cleanly past its end.
class Reader {
 public:
  Reader(const std::vector<unsigned char>& bytes, std::size_t begin, std::size_t end,
         const std::string& context)
      : bytes_(bytes), pos_(begin), end_(end), context_(context) {}

  std::uint8_t u8() { return take<std::uint8_t>(); }
  std::uint32_t u32() { return take<std::uint32_t>(); }
  std::int32_t i32() { return take<std::int32_t>(); }
  std::uint64_t u64() { return take<std::uint64_t>(); }
  std::string string(const char* what) {
    const std::uint32_t n = u32();
    if (n > kMaxNameLength || n > left()) corrupt(std::string(what) + " length out of range");
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::vector<float> floats(const std::string& what) {
    const std::uint64_t n = u64();
    if (n > left() / sizeof(float)) corrupt(what + " count out of range");
    std::vector<float> v(static_cast<std::size_t>(n));
    if (!v.empty()) std::memcpy(v.data(), bytes_.data() + pos_, v.size() * sizeof(float));
    pos_ += v.size() * sizeof(float);
    return v;
  }
  [[nodiscard]] std::size_t left() const { return end_ - pos_; }
  [[noreturn]] void corrupt(const std::string& what) const {
    throw ModelError(context_ + ": corrupt model file (" + what + " at byte " +
                     std::to_string(pos_) + ")");
  }

 private:
  template <typename T>
  T take() {
    if (left() < sizeof(T)) corrupt("payload ends early");
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  const std::vector<unsigned char>& bytes_;
  std::size_t pos_;
  std::size_t end_;
  const std::string& context_;
};

bool has_weights(const Layer& l) {
  return l.kind == LayerKind::conv || l.kind == LayerKind::conv_transpose;
}

// Empty when consistent, otherwise what is wrong.
std::string check_layer(const Layer& l) {
  const std::string who = "layer " + (l.name.empty() ? std::string("(unnamed)") : l.name) + ": ";
  if (l.name.size() > kMaxNameLength) return who + "name too long";
  const int ints[] = {l.in_channels, l.out_channels, l.kernel, l.stride,
                      l.dilation,    l.pool_size,    l.scale};
  for (int v : ints) {
    if (has_weights(l) && v < 1) return who + "non-positive shape field";
  }
  if (l.kind == LayerKind::max_pool && (l.pool_size < 1 || l.stride < 1)) {
    return who + "non-positive pool size";
  }
  if (l.kind == LayerKind::upsample_bilinear_align_corners && l.scale < 1) {
    return who + "non-positive scale";
  }
  const int pads[] = {l.pad_top,   l.pad_left,          l.pad_bottom,
                      l.pad_right, l.output_pad_bottom, l.output_pad_right};
  for (int v : pads) {
    if (v < 0) return who + "negative padding";
  }
  const std::size_t weights = weight_count(l);
  const std::size_t bias = has_weights(l) ? static_cast<std::size_t>(l.out_channels) : 0;
  if (l.weights.size() != weights) {
    return who + std::to_string(l.weights.size()) + " weights, shape needs " +
           std::to_string(weights);
  }
  if (l.bias.size() != bias) {
    return who + std::to_string(l.bias.size()) + " biases, shape needs " + std::to_string(bias);
  }
  return {};
}

void write_layer(Writer& w, const Layer& l) {
  w.u32(static_cast<std::uint32_t>(l.kind));
  w.string(l.name);
  for (int v :
       {l.in_channels, l.out_channels, l.kernel, l.stride, l.dilation, l.pad_top, l.pad_left,
        l.pad_bottom, l.pad_right, l.output_pad_bottom, l.output_pad_right, l.pool_size, l.scale}) {
    w.i32(v);
  }
  w.u8(l.relu ? 1 : 0);
  w.floats(l.weights);
  w.floats(l.bias);
}

Layer read_layer(Reader& r) {
  Layer l;
  const std::uint32_t kind = r.u32();
  if (kind >= kLayerKindCount) r.corrupt("unknown layer kind " + std::to_string(kind));
  l.kind = static_cast<LayerKind>(kind);
  l.name = r.string("layer name");
  for (int* v : {&l.in_channels, &l.out_channels, &l.kernel, &l.stride, &l.dilation, &l.pad_top,
                 &l.pad_left, &l.pad_bottom, &l.pad_right, &l.output_pad_bottom,
                 &l.output_pad_right, &l.pool_size, &l.scale}) {
    *v = r.i32();
  }
  const std::uint8_t relu = r.u8();
  if (relu > 1) r.corrupt("relu flag " + std::to_string(relu));
  l.relu = relu == 1;
  l.weights = r.floats("layer " + l.name + " weight");
  l.bias = r.floats("layer " + l.name + " bias");
  if (const std::string problem = check_layer(l); !problem.empty()) r.corrupt(problem);
  return l;
}

std::uint64_t read_u64_le(const unsigned char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = make_crc_table();
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void write_model_file(const std::filesystem::path& path, const NetworkModel& model) {
  const std::string context = path.string();
  auto check = [&](const Layer& l) {
    if (const std::string problem = check_layer(l); !problem.empty()) {
      throw ModelError(context + ": cannot write an inconsistent model (" + problem + ")");
    }
  };
  for (const auto& l : model.trunk) check(l);
  for (const auto& l : model.heads) {
    check(l);
    if (l.kind != LayerKind::conv) {
      throw ModelError(context + ": cannot write a model whose head " + l.name +
                       " is not a convolution");
    }
  }
  if (model.input_size < 1)
    throw ModelError(context + ": cannot write a model with input_size < 1");

  Writer w;
  w.raw(kModelFileMagic, sizeof kModelFileMagic);
  w.u32(kModelFileVersion);
  w.u64(0);  // payload length, patched below
  w.string(architecture_name(model.architecture));
  w.string(model.source.size() > kMaxNameLength ? model.source.substr(0, kMaxNameLength)
                                                : model.source);
  w.i32(model.input_size);
  w.u32(static_cast<std::uint32_t>(model.trunk.size()));
  for (const auto& l : model.trunk) write_layer(w, l);
  for (const auto& l : model.heads) write_layer(w, l);
  std::vector<unsigned char>& bytes = w.bytes();
  const std::uint64_t payload = bytes.size() - kHeaderSize;
  std::memcpy(bytes.data() + 12, &payload, 8);
  w.u32(crc32(bytes.data(), bytes.size()));

  try {
    ggtwin::write_file_atomically(path, [&](std::ostream& out) {
      out.write(reinterpret_cast<const char*>(w.bytes().data()),
                static_cast<std::streamsize>(w.bytes().size()));
    });
  } catch (const std::exception& e) {
    throw ModelError(context + ": cannot write model file (" + e.what() + ")");
  }
}

NetworkModel read_model_file(const std::filesystem::path& path,
                             std::optional<Architecture> expected) {
  const std::string context = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(context + ": cannot open for reading");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (in.bad()) throw ModelError(context + ": read error");

  if (bytes.size() < sizeof kModelFileMagic ||
      std::memcmp(bytes.data(), kModelFileMagic, sizeof kModelFileMagic) != 0) {
    throw ModelError(context + ": not a .ggcnn model file (unknown magic; expected \"GGCNNMDL\")");
  }
  if (bytes.size() < kHeaderSize + kChecksumSize) {
    throw ModelError(context + ": truncated model file (" + std::to_string(bytes.size()) +
                     " bytes, shorter than the header)");
  }
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + 8, 4);
  if (version != kModelFileVersion) {
    throw ModelError(context + ": unsupported .ggcnn format version " + std::to_string(version) +
                     " (this build reads version " + std::to_string(kModelFileVersion) + ")");
  }
  const std::uint64_t payload = read_u64_le(bytes.data() + 12);
  const std::uint64_t body = bytes.size() - kHeaderSize - kChecksumSize;
  if (payload > body) {
    throw ModelError(context + ": truncated model file (" + std::to_string(bytes.size()) +
                     " bytes, header announces " +
                     (payload > std::numeric_limits<std::uint64_t>::max() - 24
                          ? std::string("more")
                          : std::to_string(payload + kHeaderSize + kChecksumSize)) +
                     ")");
  }
  if (payload < body) {
    throw ModelError(context + ": corrupt model file (" + std::to_string(body - payload) +
                     " bytes beyond the announced length)");
  }
  std::uint32_t stored_crc;
  std::memcpy(&stored_crc, bytes.data() + bytes.size() - kChecksumSize, 4);
  const std::uint32_t actual_crc = crc32(bytes.data(), bytes.size() - kChecksumSize);
  if (stored_crc != actual_crc) {
    char detail[80];
    std::snprintf(detail, sizeof detail, "stored 0x%08x, computed 0x%08x", stored_crc, actual_crc);
    throw ModelError(context + ": checksum mismatch, the file is corrupt (" + detail + ")");
  }

  Reader r(bytes, kHeaderSize, bytes.size() - kChecksumSize, context);
  NetworkModel model;
  const std::string arch = r.string("architecture name");
  try {
    model.architecture = parse_architecture(arch);
  } catch (const std::invalid_argument&) {
    r.corrupt("unknown architecture '" + arch + "'");
  }
  if (expected && *expected != model.architecture) {
    throw ModelError(context + ": holds a " + arch + " model, but " + architecture_name(*expected) +
                     " was requested");
  }
  const std::string stored_source = r.string("source");
  model.source =
      context + " (.ggcnn" + (stored_source.empty() ? "" : ", from " + stored_source) + ")";
  model.input_size = r.i32();
  if (model.input_size < 1) r.corrupt("input size " + std::to_string(model.input_size));
  const std::uint32_t trunk = r.u32();
  if (trunk > r.left()) r.corrupt("trunk layer count " + std::to_string(trunk));
  model.trunk.reserve(trunk);
  for (std::uint32_t i = 0; i < trunk; ++i) model.trunk.push_back(read_layer(r));
  for (auto& head : model.heads) {
    head = read_layer(r);
    if (head.kind != LayerKind::conv) r.corrupt("head " + head.name + " is not a convolution");
  }
  if (r.left() != 0) r.corrupt(std::to_string(r.left()) + " unread payload bytes");
  return model;
}

}  // namespace ggcnn
