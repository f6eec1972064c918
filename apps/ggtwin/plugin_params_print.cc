#include "plugin_params_print.h"

#include <algorithm>
#include <array>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <string>

namespace ggtwin::cli {
namespace {

void print_json(const PluginParams& plugin, std::ostream& out) {
  nlohmann::json a = nlohmann::json::array();
  for (const ParamRecord& r : plugin.params) {
    a.push_back({{"key", r.key},
                 {"type", r.type},
                 {"default", r.default_value},
                 {"unit", r.unit},
                 {"meaning", r.meaning}});
  }
  out << a.dump(2) << "\n";
}

// A Markdown table cell: a pipe would end it early, and <name> would read as HTML.
std::string cell(const std::string& text) {
  std::string s;
  for (const char c : text) {
    if (c == '<') {
      s += "&lt;";
    } else if (c == '>') {
      s += "&gt;";
    } else {
      if (c == '|') s += '\\';
      s += c;
    }
  }
  return s;
}

void print_markdown(const PluginParams& plugin, std::ostream& out) {
  out << "## " << plugin.name << "\n\n"
      << "*" << to_string(plugin.kind) << "*: " << cell(plugin.description) << ".\n\n";
  if (plugin.params.empty()) {
    out << "No parameters.\n";
    return;
  }
  out << "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
  for (const ParamRecord& r : plugin.params) {
    const std::string shown = r.default_value.empty() ? "\"\"" : cell(r.default_value);
    out << "| `" << r.key << "` | " << r.type << " | " << shown << " | " << r.unit << " | "
        << cell(r.meaning) << " |\n";
  }
}

void print_table(const PluginParams& plugin, std::ostream& out) {
  out << plugin.name << " (" << to_string(plugin.kind) << "): " << plugin.description << "\n";
  if (plugin.params.empty()) {
    out << "no parameters\n";
    return;
  }
  const std::array<std::string, 4> head = {"key", "type", "default", "unit"};
  std::array<std::size_t, 4> width{};
  for (std::size_t c = 0; c < head.size(); ++c) width[c] = head[c].size();
  for (const ParamRecord& r : plugin.params) {
    const std::array<const std::string*, 4> row = {&r.key, &r.type, &r.default_value, &r.unit};
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c]->size());
  }
  auto line = [&](const std::array<const std::string*, 4>& row, const std::string& meaning) {
    for (std::size_t c = 0; c < row.size(); ++c)
      out << std::left << std::setw(static_cast<int>(width[c] + 2)) << *row[c];
    out << meaning << "\n";
  };
  line({&head[0], &head[1], &head[2], &head[3]}, "meaning");
  for (const ParamRecord& r : plugin.params)
    line({&r.key, &r.type, &r.default_value, &r.unit}, r.meaning);
}

}  // namespace

void print_plugin_params(const PluginParams& plugin, ParamsFormat format, std::ostream& out) {
  switch (format) {
    case ParamsFormat::json:
      print_json(plugin, out);
      return;
    case ParamsFormat::markdown:
      print_markdown(plugin, out);
      return;
    case ParamsFormat::table:
      print_table(plugin, out);
      return;
  }
}

}  // namespace ggtwin::cli
