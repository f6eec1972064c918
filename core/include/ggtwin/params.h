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
#include <vector>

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
class Params {
 public:
  Params() = default;
  Params(ParamNodePtr map_node, std::filesystem::path base_dir);
  // An empty parameter map, for plugins created outside a scenario (tests, CLI).
  static Params empty(const std::string& label = "<none>");
  // Parses YAML text (for tests and the CLI); errors carry `label` as the file name.
  static Params from_yaml(const std::string& yaml_text, const std::string& label,
                          std::filesystem::path base_dir = {});

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] std::string get_string(const std::string& key) const;
  [[nodiscard]] std::string get_string(const std::string& key, const std::string& fallback) const;
  [[nodiscard]] double get_double(const std::string& key) const;
  [[nodiscard]] double get_double(const std::string& key, double fallback) const;
  [[nodiscard]] std::int64_t get_int(const std::string& key) const;
  [[nodiscard]] std::int64_t get_int(const std::string& key, std::int64_t fallback) const;
  [[nodiscard]] bool get_bool(const std::string& key, bool fallback) const;
  [[nodiscard]] std::vector<double> get_doubles(const std::string& key) const;
  // Fixed-size vector (e.g. xyz); wrong length is a ConfigError.
  [[nodiscard]] Eigen::VectorXd get_vector(const std::string& key, int size) const;
  [[nodiscard]] std::optional<Eigen::VectorXd> get_vector_opt(const std::string& key,
                                                              int size) const;
  // A path; relative paths are taken from the scenario file's folder; ${VAR} expands
  // from the environment (GGTWIN_SHARED_DATA defaults to the shared data folder).
  [[nodiscard]] std::filesystem::path get_path(const std::string& key) const;
  [[nodiscard]] std::filesystem::path get_path(const std::string& key,
                                               const std::filesystem::path& fallback) const;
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
  ParamNodePtr node_;
  std::filesystem::path base_dir_;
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
