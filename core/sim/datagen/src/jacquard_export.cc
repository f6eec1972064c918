#include "ggtwin/sim/datagen/jacquard_export.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

#include "ggtwin/atomic_file.h"
#include "ggtwin/dataset/ggtwin_format.h"
#include "ggtwin/error.h"

namespace ggtwin::sim::datagen {
namespace {

void put16(std::string& b, std::uint16_t v) {
  b.push_back(static_cast<char>(v & 0xFF));
  b.push_back(static_cast<char>(v >> 8));
}
void put32(std::string& b, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
}
// One IFD entry holding a single SHORT (type 3) or LONG (type 4) value.
void entry(std::string& b, std::uint16_t tag, bool is_long, std::uint32_t value) {
  put16(b, tag);
  put16(b, is_long ? 4 : 3);
  put32(b, 1);
  if (is_long) {
    put32(b, value);
  } else {
    put16(b, static_cast<std::uint16_t>(value));
    put16(b, 0);
  }
}

std::string stem(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "ggtwin_%06zu", index);
  return buf;
}

}  // namespace

void write_float_tiff(const std::filesystem::path& path, const DepthImage& depth) {
  if (depth.empty()) throw InputError(path.string() + ": empty depth image");
  const auto w = static_cast<std::uint32_t>(depth.width);
  const auto h = static_cast<std::uint32_t>(depth.height);
  const std::uint32_t bytes = w * h * 4;
  constexpr std::uint16_t kEntries = 11;
  constexpr std::uint32_t kDataOffset = 8 + 2 + kEntries * 12 + 4;
  std::string b;
  b.reserve(kDataOffset + bytes);
  b += "II";
  put16(b, 42);
  put32(b, 8);  // the IFD follows the header
  put16(b, kEntries);
  entry(b, 256, true, w);            // ImageWidth
  entry(b, 257, true, h);            // ImageLength
  entry(b, 258, false, 32);          // BitsPerSample
  entry(b, 259, false, 1);           // Compression: none
  entry(b, 262, false, 1);           // Photometric: BlackIsZero
  entry(b, 273, true, kDataOffset);  // StripOffsets
  entry(b, 277, false, 1);           // SamplesPerPixel
  entry(b, 278, true, h);            // RowsPerStrip: one strip
  entry(b, 279, true, bytes);        // StripByteCounts
  entry(b, 284, false, 1);           // PlanarConfiguration: chunky
  entry(b, 339, false, 3);           // SampleFormat: IEEE float
  put32(b, 0);                       // no next IFD
  for (float v : depth.depth_m) {
    std::uint32_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    put32(b, u);
  }
  write_file_atomically(path, [&b](std::ostream& out) {
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  });
}

JacquardExport export_jacquard(const std::filesystem::path& from_dir,
                               const std::filesystem::path& out_dir) {
  const dataset::GgtwinManifest m = dataset::read_ggtwin_manifest(from_dir);
  if (std::filesystem::exists(out_dir) && !std::filesystem::is_directory(out_dir))
    throw InputError("--out: " + out_dir.string() + " exists and is not a folder");
  JacquardExport r;
  for (std::size_t i = 0; i < m.count; ++i) {
    const dataset::GgtwinImage img = dataset::read_ggtwin_image(from_dir, i);
    const std::string s = stem(i);
    const std::filesystem::path dir = out_dir / s;
    std::filesystem::create_directories(dir);
    DepthImage depth = img.depth_m;
    for (float& v : depth.depth_m)
      if (!DepthImage::valid(v)) v = 0.0f;  // Jacquard loaders inpaint zeros
    write_float_tiff(dir / ("0_" + s + "_perfect_depth.tiff"), depth);
    std::ostringstream txt;
    txt.precision(7);
    for (const dataset::LabelledGrasp& g : img.grasps) {
      if (!g.success) continue;
      txt << g.rect.u_px << ';' << g.rect.v_px << ';' << -g.rect.angle_rad * 180.0 / M_PI << ';'
          << g.rect.opening_px << ';' << g.rect.jaw_px << '\n';
      ++r.positives;
    }
    write_text_atomically(dir / ("0_" + s + "_grasps.txt"), txt.str());
    ++r.images;
  }
  return r;
}

}  // namespace ggtwin::sim::datagen
