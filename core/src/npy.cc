#include "ggtwin/npy.h"

#include <bit>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "ggtwin/atomic_file.h"

namespace ggtwin {

static_assert(std::endian::native == std::endian::little,
              "the .npy reader assumes a little-endian host");

NpyError::~NpyError() = default;

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw NpyError(path.string() + ": " + what);
}

// Product of the dimensions; nullopt when a dimension is negative or the product
// overflows int64.
std::optional<std::int64_t> checked_product(const std::vector<std::int64_t>& shape) {
  std::int64_t n = 1;
  for (std::int64_t d : shape) {
    if (d < 0) return std::nullopt;
    if (d != 0 && n > std::numeric_limits<std::int64_t>::max() / d) return std::nullopt;
    n *= d;
  }
  return n;
}

std::string shape_string(const std::vector<std::int64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(shape[i]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

// The header is a Python dict literal such as
//   {'descr': '<f4', 'fortran_order': False, 'shape': (3, 4), }
// This parser accepts exactly that grammar: string keys, and values that are strings,
// True/False or tuples of non-negative integers.
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::filesystem::path& path)
      : text_(text), path_(path) {}

  struct Header {
    std::optional<std::string> descr;
    std::optional<bool> fortran_order;
    std::optional<std::vector<std::int64_t>> shape;
  };

  Header parse() {
    Header h;
    expect('{');
    while (true) {
      skip_space();
      if (peek() == '}') {
        ++pos_;
        break;
      }
      const std::string key = parse_string();
      expect(':');
      skip_space();
      if (key == "descr") {
        h.descr = parse_string();
      } else if (key == "fortran_order") {
        h.fortran_order = parse_bool();
      } else if (key == "shape") {
        h.shape = parse_tuple();
      } else {
        bad("unexpected header key '" + key + "'");
      }
      skip_space();
      if (peek() == ',') {
        ++pos_;
      } else if (peek() != '}') {
        bad("expected ',' or '}'");
      }
    }
    skip_space();
    if (pos_ != text_.size()) bad("text after the closing '}'");
    if (!h.descr || !h.fortran_order || !h.shape) {
      fail(path_, "header lacks one of 'descr', 'fortran_order', 'shape'");
    }
    return h;
  }

 private:
  [[noreturn]] void bad(const std::string& what) const {
    fail(path_, "malformed header (" + what + " at character " + std::to_string(pos_) + ")");
  }
  [[nodiscard]] char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])) != 0) {
      ++pos_;
    }
  }
  void expect(char c) {
    skip_space();
    if (peek() != c) bad(std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string parse_string() {
    skip_space();
    const char quote = peek();
    if (quote != '\'' && quote != '"') bad("expected a quoted string");
    const std::size_t end = text_.find(quote, pos_ + 1);
    if (end == std::string_view::npos) bad("unterminated string");
    std::string s(text_.substr(pos_ + 1, end - pos_ - 1));
    pos_ = end + 1;
    return s;
  }
  bool parse_bool() {
    if (text_.substr(pos_, 4) == "True") {
      pos_ += 4;
      return true;
    }
    if (text_.substr(pos_, 5) == "False") {
      pos_ += 5;
      return false;
    }
    bad("expected True or False");
  }
  std::vector<std::int64_t> parse_tuple() {
    std::vector<std::int64_t> dims;
    expect('(');
    while (true) {
      skip_space();
      if (peek() == ')') {
        ++pos_;
        return dims;
      }
      if (std::isdigit(static_cast<unsigned char>(peek())) == 0) bad("expected a dimension");
      std::int64_t d = 0;
      while (std::isdigit(static_cast<unsigned char>(peek())) != 0) {
        const int digit = peek() - '0';
        if (d > (std::numeric_limits<std::int64_t>::max() - digit) / 10) bad("dimension too large");
        d = d * 10 + digit;
        ++pos_;
      }
      dims.push_back(d);
      skip_space();
      if (peek() == ',') {
        ++pos_;
      } else if (peek() != ')') {
        bad("expected ',' or ')'");
      }
    }
  }

  std::string_view text_;
  const std::filesystem::path& path_;
  std::size_t pos_ = 0;
};

std::vector<char> read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open for reading");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  return bytes;
}

template <typename T>
void convert(const char* src, std::size_t count, std::vector<float>& out) {
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
    out[i] = static_cast<float>(v);
  }
}

}  // namespace

std::int64_t NpyArray::element_count() const {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  return n;
}

NpyArray read_npy(const std::filesystem::path& path) {
  const std::vector<char> bytes = read_all(path);
  if (bytes.size() < kMagicSize || std::memcmp(bytes.data(), kMagic, kMagicSize) != 0) {
    fail(path, bytes.size() < kMagicSize ? "truncated (shorter than the .npy magic)"
                                         : "bad magic (not a .npy file)");
  }
  if (bytes.size() < kMagicSize + 2) fail(path, "truncated (no format version)");
  const auto major = static_cast<unsigned char>(bytes[6]);
  const auto minor = static_cast<unsigned char>(bytes[7]);
  if (major < 1 || major > 3 || minor != 0) {
    fail(path,
         "unsupported .npy format version " + std::to_string(major) + "." + std::to_string(minor));
  }
  // Version 1.0 stores the header length as uint16, 2.0 and 3.0 as uint32 (3.0 allows
  // UTF-8 in the header, which this reader treats as opaque bytes inside strings).
  const std::size_t length_size = major == 1 ? 2 : 4;
  const std::size_t prefix = kMagicSize + 2 + length_size;
  if (bytes.size() < prefix) fail(path, "truncated (no header length)");
  std::size_t header_length = 0;
  for (std::size_t i = 0; i < length_size; ++i) {
    header_length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
  }
  if (bytes.size() < prefix + header_length) {
    fail(path, "truncated (header of " + std::to_string(header_length) + " bytes, file has " +
                   std::to_string(bytes.size()) + ")");
  }
  const std::string_view header_text(bytes.data() + prefix, header_length);
  const HeaderParser::Header header = HeaderParser(header_text, path).parse();

  if (*header.fortran_order) fail(path, "fortran_order True is not supported (C order only)");
  const std::string& descr = *header.descr;
  std::size_t item_size = 0;
  if (descr == "<f4" || descr == "<i4") {
    item_size = 4;
  } else if (descr == "<f8") {
    item_size = 8;
  } else if (descr == "<u2") {
    item_size = 2;
  } else {
    fail(path, "unsupported dtype '" + descr + "' (expected <f4, <f8, <u2 or <i4)");
  }

  NpyArray array;
  array.shape = *header.shape;
  const std::optional<std::int64_t> count = checked_product(array.shape);
  const std::size_t available = bytes.size() - prefix - header_length;
  if (!count || static_cast<std::uint64_t>(*count) > available / item_size) {
    fail(path, "truncated (shape " + shape_string(array.shape) + " of " + descr + " needs " +
                   (count ? std::to_string(*count) : std::string("too many")) + " elements, only " +
                   std::to_string(available) + " data bytes)");
  }
  const auto n = static_cast<std::size_t>(*count);
  if (available != n * item_size) {
    fail(path, std::to_string(available - n * item_size) + " unexpected bytes after the data");
  }
  const char* data = bytes.data() + prefix + header_length;
  if (descr == "<f4") {
    convert<float>(data, n, array.data);
  } else if (descr == "<f8") {
    convert<double>(data, n, array.data);
  } else if (descr == "<u2") {
    convert<std::uint16_t>(data, n, array.data);
  } else {
    convert<std::int32_t>(data, n, array.data);
  }
  return array;
}

void write_npy(const std::filesystem::path& path, const std::vector<std::int64_t>& shape,
               const float* data) {
  const std::optional<std::int64_t> count = checked_product(shape);
  if (!count) fail(path, "cannot write shape " + shape_string(shape) + " (negative or too large)");
  if (*count > 0 && data == nullptr) fail(path, "cannot write: no data for a non-empty shape");

  std::string header =
      "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape_string(shape) + ", }";
  // Pad with spaces and a final newline so the data starts on a 64-byte boundary,
  // as NumPy does.
  // Format 1.0 holds the header length in a uint16; longer headers need 2.0.
  auto padded_end = [&](std::size_t prefix_size) {
    return (prefix_size + header.size() + 1 + 63) / 64 * 64;
  };
  const bool v1 = padded_end(kMagicSize + 4) - (kMagicSize + 4) <= 65535;
  const std::size_t prefix = kMagicSize + 2 + (v1 ? 2 : 4);
  const std::size_t total = padded_end(prefix);
  header.append(total - prefix - header.size() - 1, ' ');
  header.push_back('\n');

  const auto n = static_cast<std::size_t>(*count);
  std::vector<std::byte> out(total + n * sizeof(float));
  std::memcpy(out.data(), kMagic, kMagicSize);
  out[6] = std::byte{v1 ? std::uint8_t{1} : std::uint8_t{2}};
  out[7] = std::byte{0};
  const std::size_t header_length = header.size();
  for (std::size_t i = 0; i < prefix - 8; ++i) {
    out[8 + i] = static_cast<std::byte>((header_length >> (8 * i)) & 0xffu);
  }
  std::memcpy(out.data() + prefix, header.data(), header.size());
  if (n > 0) std::memcpy(out.data() + total, data, n * sizeof(float));
  try {
    write_file_atomically(path, [&](std::ostream& stream) {
      stream.write(reinterpret_cast<const char*>(out.data()),
                   static_cast<std::streamsize>(out.size()));
    });
  } catch (const std::exception& e) {
    throw NpyError(path.string() + ": cannot write (" + e.what() + ")");
  }
}

void write_npy(const std::filesystem::path& path, const NpyArray& array) {
  const std::optional<std::int64_t> count = checked_product(array.shape);
  if (!count || static_cast<std::uint64_t>(*count) != array.data.size()) {
    fail(path, "cannot write: shape " + shape_string(array.shape) + " does not match " +
                   std::to_string(array.data.size()) + " data values");
  }
  write_npy(path, array.shape, array.data.data());
}

}  // namespace ggtwin
