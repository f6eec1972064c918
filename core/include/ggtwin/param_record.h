// What a parameter read says about itself: the one-line meaning written at the read
// site (ParamDoc), and the record a read leaves in describe mode (ParamRecord), so that
// `ggtwin plugins --params NAME` lists a plugin's parameters from the code that reads them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ggtwin {

// The meaning of one read, e.g. p.get_double("step_s", 0.001, "the physics step").
// `shown_default` replaces the default's value in listings where that value is computed
// rather than a constant (a file in the source tree, the run's seed, another key).
struct ParamDoc {
  const char* meaning = "";
  const char* shown_default = nullptr;
  constexpr ParamDoc() = default;
  // Implicit, so that a string literal at the read site is the meaning.
  constexpr ParamDoc(const char* what) : meaning(what) {}  // NOLINT(google-explicit-constructor)
  constexpr ParamDoc(const char* what, const char* shown) : meaning(what), shown_default(shown) {}
};

// Marks a read whose key must be given: p.get_path("folder", kRequired, "...").
struct RequiredKey {};
inline constexpr RequiredKey kRequired{};

// One parameter as a plugin reads it.
struct ParamRecord {
  std::string key;            // relative to the plugin's map; "a.b" below a child map
  std::string type;           // number, integer, bool, string, path, names, number[3], ...
  std::string default_value;  // the fallback as text, "required", or "none" (optional)
  std::string unit;           // from the key's suffix (param_unit); empty if none
  std::string meaning;        // one line; empty where the read carries none
};

// The reads of one describe-mode configure, in the order first made. A key read again
// keeps its first record; a later read only fills in a meaning the first lacked.
class ParamRecorder {
 public:
  void record(ParamRecord record);
  [[nodiscard]] const std::vector<ParamRecord>& records() const { return records_; }

 private:
  std::vector<ParamRecord> records_;
};

// The unit a key's suffix names: _m metres, _mm, _s, _hz, _n, _mps, _mps2, _radps, _rad,
// _deg, _kg, _px, _per_s; empty for a key without one.
std::string param_unit(std::string_view key);

}  // namespace ggtwin
