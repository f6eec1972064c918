// A plugin's or protocol's parameters as read from a scenario file: a tree of scalars,
// lists and maps where every node remembers file:line:column and its key path.
// Reading a key marks it used; unused keys are reported as unknown after configure.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ggtwin/param_record.h"

namespace ggtwin {

struct SourceMark {
  std::string file;
  int line = 0;                           // 1-based; 0 = unknown
  int column = 0;                         // 1-based
  [[nodiscard]] std::string str() const;  // "file:line:column"
};

class ParamNode;
using ParamNodePtr = std::shared_ptr<ParamNode>;

// One node of the tree. Scalars keep their YAML text; typed reads convert and report
// type errors at the node's mark.
class ParamNode {
 public:
  enum class Kind { null, scalar, list, map };

  Kind kind = Kind::null;
  SourceMark mark;
  std::string path;                                           // e.g. "plugins.camera.folder"
  std::string scalar;                                         // scalar text
  std::vector<ParamNodePtr> items;                            // list
  std::vector<std::pair<std::string, ParamNodePtr>> entries;  // map, in file order
  mutable bool used = false;

  [[nodiscard]] ParamNodePtr find(const std::string& key) const;
  [[nodiscard]] std::string as_string() const;
  [[nodiscard]] double as_double() const;
  [[nodiscard]] std::int64_t as_int() const;
  [[nodiscard]] bool as_bool() const;
  [[nodiscard]] std::vector<double> as_doubles() const;
  [[nodiscard]] std::string kind_name() const;
  // Marks this node and everything below it used.
  void mark_used_recursive() const;
  // "file:line:col: message (at key path)" as a ConfigError.
  [[noreturn]] void fail(const std::string& message) const;
};

// A view of one map node, with defaults. `base_dir` resolves relative paths (the
// directory of the scenario file).
//
// Each typed read takes the key, its fallback (or kRequired) and its meaning, e.g.
// get_double("step_s", 0.001, "the physics step"). In describe mode (describing()) every
// read is recorded with its type, default, unit and meaning for `ggtwin plugins --params`;
// a plugin lists only what it reads there, so a key read only behind has() is missed:
// read such keys with the _opt forms instead.
class Params {
 public:
  Params() = default;
  Params(ParamNodePtr map_node, std::filesystem::path base_dir);
  // An empty parameter map, for plugins created outside a scenario (tests, CLI).
  static Params empty(const std::string& label = "<none>");
  // Describe mode: an empty map whose reads go to `recorder`. A required key reads as a
  // placeholder (0, "", zeros, an empty path) instead of failing; plugins check
  // describing() to stop before they open devices or files.
  static Params describe_into(std::shared_ptr<ParamRecorder> recorder,
                              const std::string& label = "<describe>");
  // Parses YAML text (for tests and the CLI); errors carry `label` as the file name.
  static Params from_yaml(const std::string& yaml_text, const std::string& label,
                          std::filesystem::path base_dir = {});

  [[nodiscard]] bool describing() const { return recorder_ != nullptr; }
  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] std::string get_string(const std::string& key, RequiredKey = kRequired,
                                       const ParamDoc& doc = {}) const;
  [[nodiscard]] std::string get_string(const std::string& key, const std::string& fallback,
                                       const ParamDoc& doc = {}) const;
  [[nodiscard]] std::optional<std::string> get_string_opt(const std::string& key,
                                                          const ParamDoc& doc = {}) const;
  [[nodiscard]] double get_double(const std::string& key, RequiredKey = kRequired,
                                  const ParamDoc& doc = {}) const;
  [[nodiscard]] double get_double(const std::string& key, double fallback,
                                  const ParamDoc& doc = {}) const;
  [[nodiscard]] std::optional<double> get_double_opt(const std::string& key,
                                                     const ParamDoc& doc = {}) const;
  [[nodiscard]] std::int64_t get_int(const std::string& key, RequiredKey = kRequired,
                                     const ParamDoc& doc = {}) const;
  [[nodiscard]] std::int64_t get_int(const std::string& key, std::int64_t fallback,
                                     const ParamDoc& doc = {}) const;
  [[nodiscard]] bool get_bool(const std::string& key, bool fallback,
                              const ParamDoc& doc = {}) const;
  // A meaning given where the fallback belongs would read as `true`.
  bool get_bool(const std::string& key, const char* meaning) const = delete;
  [[nodiscard]] std::vector<double> get_doubles(const std::string& key,
                                                const ParamDoc& doc = {}) const;
  // Fixed-size vector (e.g. xyz); wrong length is a ConfigError.
  [[nodiscard]] Eigen::VectorXd get_vector(const std::string& key, int size,
                                           const ParamDoc& doc = {}) const;
  // With a fallback, whose size is the size expected.
  [[nodiscard]] Eigen::VectorXd get_vector(const std::string& key, const Eigen::VectorXd& fallback,
                                           const ParamDoc& doc = {}) const;
  [[nodiscard]] std::optional<Eigen::VectorXd> get_vector_opt(const std::string& key, int size,
                                                              const ParamDoc& doc = {}) const;
  // A path; relative paths are taken from the scenario file's folder; ${VAR} expands
  // from the environment (GGTWIN_SHARED_DATA defaults to the shared data folder).
  [[nodiscard]] std::filesystem::path get_path(const std::string& key, RequiredKey = kRequired,
                                               const ParamDoc& doc = {}) const;
  [[nodiscard]] std::filesystem::path get_path(const std::string& key,
                                               const std::filesystem::path& fallback,
                                               const ParamDoc& doc = {}) const;
  [[nodiscard]] std::optional<std::filesystem::path> get_path_opt(const std::string& key,
                                                                  const ParamDoc& doc = {}) const;
  // A name or a list of names, each with its node (for error marks); none if absent.
  [[nodiscard]] std::vector<std::pair<std::string, ParamNodePtr>> get_names(
      const std::string& key, const ParamDoc& doc = {}) const;
  [[nodiscard]] Params child(const std::string& key) const;
  [[nodiscard]] std::vector<std::string> keys() const;

  // Throws ConfigError at the first key nobody read ("unknown key").
  void require_all_used() const;
  // "file:line:col: message (at path)" as a ConfigError for `key` (or the map itself).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[nodiscard]] const SourceMark& mark() const;
  [[nodiscard]] const std::string& path() const;
  [[nodiscard]] const std::filesystem::path& base_dir() const { return base_dir_; }
  [[nodiscard]] const ParamNodePtr& node() const { return node_; }

 private:
  [[nodiscard]] ParamNodePtr required(const std::string& key) const;
  [[nodiscard]] std::filesystem::path resolve_path(const std::string& key) const;
  [[nodiscard]] Eigen::VectorXd read_vector(const std::string& key, int size) const;
  // Describe mode: records a read of `key` whose default reads `shown`.
  void note(const std::string& key, const std::string& type, const std::string& shown,
            const ParamDoc& doc) const;
  // Describe mode: records a required read; true when the key is missing, so that the
  // caller returns a placeholder.
  [[nodiscard]] bool placeholder(const std::string& key, const std::string& type,
                                 const ParamDoc& doc) const;
  ParamNodePtr node_;
  std::filesystem::path base_dir_;
  std::shared_ptr<ParamRecorder> recorder_;  // describe mode only
  std::string prefix_;                       // key path of a child map, for the records
};

// Expands ${VAR} from the environment; ${GGTWIN_SHARED_DATA} falls back to
// shared_data_dir(). An undefined variable is an InputError.
std::string expand_env(const std::string& text);

// A deep copy of a tree with every node unused: one run's plugins can then be built
// many times (and on several threads) from one scenario, each checking its own keys.
ParamNodePtr clone_tree(const ParamNodePtr& node);

// Parses YAML into a ParamNode tree. Syntax errors become ConfigError "file:line:col: ...".
ParamNodePtr parse_yaml_tree(const std::string& text, const std::string& file_label);

}  // namespace ggtwin
