#include "ggtwin/params.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "ggtwin/error.h"
#include "ggtwin/shared_data.h"

namespace ggtwin {

std::string SourceMark::str() const {
  std::ostringstream s;
  s << file;
  if (line > 0) s << ':' << line << ':' << column;
  return s.str();
}

void ParamNode::fail(const std::string& message) const {
  std::string where = path.empty() ? "" : " (at " + path + ")";
  throw ConfigError(mark.str() + ": " + message + where);
}

ParamNodePtr ParamNode::find(const std::string& key) const {
  for (const auto& [k, v] : entries) {
    if (k == key) return v;
  }
  return nullptr;
}

std::string ParamNode::kind_name() const {
  switch (kind) {
    case Kind::null:
      return "null";
    case Kind::scalar:
      return "scalar";
    case Kind::list:
      return "list";
    case Kind::map:
      return "map";
  }
  return "?";
}

std::string ParamNode::as_string() const {
  used = true;
  if (kind != Kind::scalar) fail("expected a string, found a " + kind_name());
  return scalar;
}

double ParamNode::as_double() const {
  used = true;
  if (kind != Kind::scalar) fail("expected a number, found a " + kind_name());
  char* end = nullptr;
  const double v = std::strtod(scalar.c_str(), &end);
  if (scalar.empty() || end == nullptr || *end != '\0')
    fail("expected a number, found '" + scalar + "'");
  return v;
}

std::int64_t ParamNode::as_int() const {
  used = true;
  if (kind != Kind::scalar) fail("expected an integer, found a " + kind_name());
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(scalar.c_str(), &end, 10);
  if (scalar.empty() || end == nullptr || *end != '\0' || errno == ERANGE) {
    fail("expected an integer, found '" + scalar + "'");
  }
  return v;
}

bool ParamNode::as_bool() const {
  used = true;
  if (kind == Kind::scalar) {
    if (scalar == "true" || scalar == "True" || scalar == "yes" || scalar == "on") return true;
    if (scalar == "false" || scalar == "False" || scalar == "no" || scalar == "off") return false;
  }
  fail("expected true or false, found " +
       (kind == Kind::scalar ? "'" + scalar + "'" : "a " + kind_name()));
}

std::vector<double> ParamNode::as_doubles() const {
  used = true;
  if (kind != Kind::list) fail("expected a list of numbers, found a " + kind_name());
  std::vector<double> v;
  v.reserve(items.size());
  for (const auto& item : items) v.push_back(item->as_double());
  return v;
}

void ParamNode::mark_used_recursive() const {
  used = true;
  for (const auto& i : items) i->mark_used_recursive();
  for (const auto& [k, v] : entries) v->mark_used_recursive();
}

namespace {

// A default as listings show it: the shortest text, of at most 10 significant digits,
// that reads back as the same number (20, not 2e+01; pi shows as 3.141592654).
std::string format_number(double v) {
  std::string best;
  char buf[32];
  for (int digits = 1; digits <= 10; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v && (best.empty() || std::strlen(buf) < best.size()))
      best = buf;
  }
  return best.empty() ? std::string(buf) : best;  // not exact in 10 digits: those 10
}

std::string format_vector(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i > 0 ? ", " : "") + format_number(v[i]);
  return s + "]";
}

std::string vector_type(int size) { return "number[" + std::to_string(size) + "]"; }

// Bounds on what a file may expand to: an alias to the node it is part of would
// recurse for ever, and nested aliases multiply (a "billion laughs" file).
constexpr int kMaxYamlDepth = 64;
constexpr std::size_t kMaxYamlNodes = 100000;

struct ConvertBudget {
  std::size_t nodes = 0;
};

ParamNodePtr convert(const YAML::Node& y, const std::string& file, const std::string& path,
                     int depth, ConvertBudget& budget) {
  auto n = std::make_shared<ParamNode>();
  n->mark = SourceMark{file, y.Mark().line + 1, y.Mark().column + 1};
  n->path = path;
  if (depth > kMaxYamlDepth)
    n->fail("nested deeper than " + std::to_string(kMaxYamlDepth) +
            " levels (an alias to a node that contains it?)");
  if (++budget.nodes > kMaxYamlNodes)
    n->fail("more than " + std::to_string(kMaxYamlNodes) + " values (aliases expanding?)");
  switch (y.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      n->kind = ParamNode::Kind::null;
      break;
    case YAML::NodeType::Scalar:
      n->kind = ParamNode::Kind::scalar;
      n->scalar = y.Scalar();
      break;
    case YAML::NodeType::Sequence: {
      n->kind = ParamNode::Kind::list;
      int i = 0;
      for (const auto& item : y) {
        n->items.push_back(
            convert(item, file, path + "[" + std::to_string(i++) + "]", depth + 1, budget));
      }
      break;
    }
    case YAML::NodeType::Map:
      n->kind = ParamNode::Kind::map;
      for (const auto& kv : y) {
        if (!kv.first.IsScalar()) {
          ParamNode key_node;
          key_node.mark = SourceMark{file, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
          key_node.path = path;
          key_node.fail("map keys must be plain strings");
        }
        const std::string key = kv.first.Scalar();
        if (n->find(key)) {
          ParamNode key_node;
          key_node.mark = SourceMark{file, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
          key_node.path = path.empty() ? key : path + "." + key;
          key_node.fail("duplicate key '" + key + "'");
        }
        auto child =
            convert(kv.second, file, path.empty() ? key : path + "." + key, depth + 1, budget);
        // A null value's mark points past the key; report at the key instead.
        if (child->kind == ParamNode::Kind::null) {
          child->mark = SourceMark{file, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
        }
        n->entries.emplace_back(key, std::move(child));
      }
      break;
  }
  return n;
}

}  // namespace

ParamNodePtr parse_yaml_tree(const std::string& text, const std::string& file_label) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceMark m{file_label, e.mark.line + 1, e.mark.column + 1};
    throw ConfigError(m.str() + ": YAML syntax error: " + e.msg);
  }
  ConvertBudget budget;
  return convert(root, file_label, "", 0, budget);
}

std::string expand_env(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "${") == 0) {
      const std::size_t end = text.find('}', i + 2);
      if (end == std::string::npos) throw InputError("unterminated ${ in '" + text + "'");
      const std::string var = text.substr(i + 2, end - i - 2);
      const char* value = std::getenv(var.c_str());
      if (value != nullptr && *value != '\0') {
        out += value;
      } else if (var == "GGTWIN_SHARED_DATA") {
        out += shared_data_dir().string();
      } else {
        throw InputError("environment variable '" + var + "' is not set (used in '" + text + "')");
      }
      i = end + 1;
    } else {
      out += text[i++];
    }
  }
  return out;
}

Params::Params(ParamNodePtr map_node, std::filesystem::path base_dir)
    : node_(std::move(map_node)), base_dir_(std::move(base_dir)) {
  if (!node_) {
    node_ = std::make_shared<ParamNode>();
    node_->kind = ParamNode::Kind::map;
  }
  if (node_->kind == ParamNode::Kind::null) {
    node_->kind = ParamNode::Kind::map;  // "camera:" with nothing below: no parameters
  }
  node_->used = true;
  if (node_->kind != ParamNode::Kind::map)
    node_->fail("expected a map, found a " + node_->kind_name());
}

Params Params::empty(const std::string& label) {
  auto n = std::make_shared<ParamNode>();
  n->kind = ParamNode::Kind::map;
  n->mark.file = label;
  return Params(n, {});
}

Params Params::describe_into(std::shared_ptr<ParamRecorder> recorder, const std::string& label) {
  Params p = empty(label);
  p.recorder_ = std::move(recorder);
  return p;
}

Params Params::from_yaml(const std::string& yaml_text, const std::string& label,
                         std::filesystem::path base_dir) {
  return Params(parse_yaml_tree(yaml_text, label), std::move(base_dir));
}

bool Params::has(const std::string& key) const {
  auto n = node_->find(key);
  return n && n->kind != ParamNode::Kind::null;
}

ParamNodePtr Params::required(const std::string& key) const {
  auto n = node_->find(key);
  if (!n || n->kind == ParamNode::Kind::null) {
    if (n) n->used = true;
    fail(key, "missing required key '" + key + "'");
  }
  return n;
}

void Params::note(const std::string& key, const std::string& type, const std::string& shown,
                  const ParamDoc& doc) const {
  if (!recorder_) return;
  recorder_->record(ParamRecord{prefix_ + key, type,
                                doc.shown_default != nullptr ? doc.shown_default : shown,
                                param_unit(key), doc.meaning});
}

bool Params::placeholder(const std::string& key, const std::string& type,
                         const ParamDoc& doc) const {
  if (!recorder_) return false;
  note(key, type, "required", doc);
  return !has(key);
}

std::string Params::get_string(const std::string& key, RequiredKey, const ParamDoc& doc) const {
  if (placeholder(key, "string", doc)) return {};
  return required(key)->as_string();
}
std::string Params::get_string(const std::string& key, const std::string& fallback,
                               const ParamDoc& doc) const {
  if (recorder_) note(key, "string", fallback, doc);
  return has(key) ? required(key)->as_string() : fallback;
}
std::optional<std::string> Params::get_string_opt(const std::string& key,
                                                  const ParamDoc& doc) const {
  if (recorder_) note(key, "string", "none", doc);
  if (!has(key)) return std::nullopt;
  return required(key)->as_string();
}

double Params::get_double(const std::string& key, RequiredKey, const ParamDoc& doc) const {
  if (placeholder(key, "number", doc)) return 0.0;
  return required(key)->as_double();
}
double Params::get_double(const std::string& key, double fallback, const ParamDoc& doc) const {
  if (recorder_) note(key, "number", format_number(fallback), doc);
  return has(key) ? required(key)->as_double() : fallback;
}
std::optional<double> Params::get_double_opt(const std::string& key, const ParamDoc& doc) const {
  if (recorder_) note(key, "number", "none", doc);
  if (!has(key)) return std::nullopt;
  return required(key)->as_double();
}

std::int64_t Params::get_int(const std::string& key, RequiredKey, const ParamDoc& doc) const {
  if (placeholder(key, "integer", doc)) return 0;
  return required(key)->as_int();
}
std::int64_t Params::get_int(const std::string& key, std::int64_t fallback,
                             const ParamDoc& doc) const {
  if (recorder_) note(key, "integer", std::to_string(fallback), doc);
  return has(key) ? required(key)->as_int() : fallback;
}

bool Params::get_bool(const std::string& key, bool fallback, const ParamDoc& doc) const {
  if (recorder_) note(key, "bool", fallback ? "true" : "false", doc);
  return has(key) ? required(key)->as_bool() : fallback;
}

std::vector<double> Params::get_doubles(const std::string& key, const ParamDoc& doc) const {
  if (placeholder(key, "number list", doc)) return {};
  return required(key)->as_doubles();
}

Eigen::VectorXd Params::read_vector(const std::string& key, int size) const {
  auto n = required(key);
  const std::vector<double> v = n->as_doubles();
  if (static_cast<int>(v.size()) != size) {
    n->fail("expected " + std::to_string(size) + " numbers, found " + std::to_string(v.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), size);
}

Eigen::VectorXd Params::get_vector(const std::string& key, int size, const ParamDoc& doc) const {
  if (placeholder(key, vector_type(size), doc)) return Eigen::VectorXd::Zero(size);
  return read_vector(key, size);
}

Eigen::VectorXd Params::get_vector(const std::string& key, const Eigen::VectorXd& fallback,
                                   const ParamDoc& doc) const {
  const int size = static_cast<int>(fallback.size());
  if (recorder_) note(key, vector_type(size), format_vector(fallback), doc);
  return has(key) ? read_vector(key, size) : fallback;
}

std::optional<Eigen::VectorXd> Params::get_vector_opt(const std::string& key, int size,
                                                      const ParamDoc& doc) const {
  if (recorder_) note(key, vector_type(size), "none", doc);
  if (!has(key)) return std::nullopt;
  return read_vector(key, size);
}

std::filesystem::path Params::resolve_path(const std::string& key) const {
  auto n = required(key);
  std::filesystem::path p;
  try {
    p = expand_env(n->as_string());
  } catch (const ConfigError&) {
    throw;
  } catch (const InputError& e) {
    n->fail(e.what());
  }
  if (p.is_relative() && !base_dir_.empty()) p = base_dir_ / p;
  return p;
}

std::filesystem::path Params::get_path(const std::string& key, RequiredKey,
                                       const ParamDoc& doc) const {
  if (placeholder(key, "path", doc)) return {};
  return resolve_path(key);
}

std::filesystem::path Params::get_path(const std::string& key,
                                       const std::filesystem::path& fallback,
                                       const ParamDoc& doc) const {
  if (recorder_) note(key, "path", fallback.string(), doc);
  return has(key) ? resolve_path(key) : fallback;
}

std::optional<std::filesystem::path> Params::get_path_opt(const std::string& key,
                                                          const ParamDoc& doc) const {
  if (recorder_) note(key, "path", "none", doc);
  if (!has(key)) return std::nullopt;
  return resolve_path(key);
}

std::vector<std::pair<std::string, ParamNodePtr>> Params::get_names(const std::string& key,
                                                                    const ParamDoc& doc) const {
  if (recorder_) note(key, "names", "none", doc);
  std::vector<std::pair<std::string, ParamNodePtr>> out;
  const ParamNodePtr n = node_->find(key);
  if (!n) return out;
  n->used = true;
  if (n->kind == ParamNode::Kind::scalar) {
    out.emplace_back(n->as_string(), n);
    return out;
  }
  if (n->kind != ParamNode::Kind::list) n->fail(key + " must be a name or a list of names");
  for (const auto& item : n->items) out.emplace_back(item->as_string(), item);
  return out;
}

Params Params::child(const std::string& key) const {
  auto n = node_->find(key);
  if (!n) {
    n = std::make_shared<ParamNode>();
    n->kind = ParamNode::Kind::map;
    n->mark = node_->mark;
    n->path = node_->path.empty() ? key : node_->path + "." + key;
  }
  Params c(n, base_dir_);
  c.recorder_ = recorder_;
  c.prefix_ = prefix_ + key + ".";
  return c;
}

std::vector<std::string> Params::keys() const {
  std::vector<std::string> k;
  for (const auto& [key, v] : node_->entries) k.push_back(key);
  return k;
}

namespace {
const ParamNode* first_unused(const ParamNode& n) {
  for (const auto& [k, v] : n.entries) {
    if (!v->used) return v.get();
    if (const ParamNode* u = first_unused(*v)) return u;
  }
  for (const auto& i : n.items) {
    if (i->kind == ParamNode::Kind::map) {
      if (const ParamNode* u = first_unused(*i)) return u;
    }
  }
  return nullptr;
}
}  // namespace

void Params::require_all_used() const {
  if (const ParamNode* u = first_unused(*node_)) {
    const std::size_t dot = u->path.rfind('.');
    const std::string key = dot == std::string::npos ? u->path : u->path.substr(dot + 1);
    u->fail("unknown key '" + key + "'");
  }
}

void Params::fail(const std::string& key, const std::string& message) const {
  ParamNode where;
  auto n = node_->find(key);
  where.mark = n ? n->mark : node_->mark;
  where.path = n ? n->path : (node_->path.empty() ? key : node_->path + "." + key);
  where.fail(message);
}

const SourceMark& Params::mark() const { return node_->mark; }
const std::string& Params::path() const { return node_->path; }

ParamNodePtr clone_tree(const ParamNodePtr& node) {
  if (!node) return nullptr;
  auto copy = std::make_shared<ParamNode>();
  copy->kind = node->kind;
  copy->mark = node->mark;
  copy->path = node->path;
  copy->scalar = node->scalar;
  copy->items.reserve(node->items.size());
  for (const auto& item : node->items) copy->items.push_back(clone_tree(item));
  copy->entries.reserve(node->entries.size());
  for (const auto& [key, value] : node->entries) copy->entries.emplace_back(key, clone_tree(value));
  return copy;
}

}  // namespace ggtwin
