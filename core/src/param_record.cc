#include "ggtwin/param_record.h"

#include <algorithm>
#include <array>
#include <utility>

namespace ggtwin {

void ParamRecorder::record(ParamRecord record) {
  auto same = std::find_if(records_.begin(), records_.end(),
                           [&record](const ParamRecord& r) { return r.key == record.key; });
  if (same == records_.end()) {
    records_.push_back(std::move(record));
  } else if (same->meaning.empty()) {
    same->meaning = std::move(record.meaning);
  }
}

std::string param_unit(std::string_view key) {
  // Longer suffixes first where a shorter one would also match ("_per_s" ends in "_s").
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 15> kSuffixes{{
      {"_per_s", "1/s"},
      {"_per_m2", "m/m²"},  // a depth's sigma, in metres, per square metre of depth
      {"_mps2", "m/s²"},
      {"_radps", "rad/s"},
      {"_mps", "m/s"},
      {"_rad", "rad"},
      {"_deg", "deg"},
      {"_mm", "mm"},
      {"_ms", "ms"},
      {"_hz", "Hz"},
      {"_kg", "kg"},
      {"_px", "px"},
      {"_m", "m"},
      {"_s", "s"},
      {"_n", "N"},
  }};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (key.size() > suffix.size() && key.ends_with(suffix)) return std::string(unit);
  }
  return {};
}

}  // namespace ggtwin
