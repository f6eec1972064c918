#include "ggtwin/scenario_suite.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/params.h"
#include "ggtwin/scenario.h"
#include "ggtwin/wilson_interval.h"

namespace ggtwin {
namespace {

using Json = nlohmann::json;

std::string read_text(const std::filesystem::path& file, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": " + what + " not found");
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read " + what);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return Json();
  Json j = Json::parse(in, nullptr, false);
  return j.is_discarded() ? Json() : j;
}

Json suite_json(const Suite& suite, const RunOptions& options, const Json& members) {
  Json j = {{"suite", suite.name},
            {"suite_file", suite.file.string()},
            {"description", suite.description},
            {"members", members}};
  if (options.seed) j["seed"] = *options.seed;
  if (options.trials) j["trials"] = *options.trials;
  return j;
}

Json member_json(const SuiteMember& m) {
  Json j = {{"name", m.name},
            {"scenario_file", m.scenario_file.string()},
            {"folder", m.name},
            {"paper", Json::object()}};
  for (const auto& [k, v] : m.paper) j["paper"][k] = v;
  return j;
}

SuiteRow row_from(const std::string& experiment, const std::string& key, const Json& tally,
                  const Json& paper) {
  SuiteRow r;
  r.experiment = experiment;
  r.row = key;
  r.successes = tally.value("successes", std::int64_t{0});
  r.trials = tally.value("trials", std::int64_t{0});
  if (tally.contains("ci95") && tally["ci95"].size() == 2) {
    r.ci95_low = tally["ci95"][0].get<double>();
    r.ci95_high = tally["ci95"][1].get<double>();
  }
  if (paper.is_object() && paper.contains(key)) {
    r.paper = paper[key].get<std::string>();
    r.paper_fraction = paper_fraction(r.paper);
    if (const auto count = paper_count(r.paper, r.trials)) {
      const RateInterval ci = wilson_interval(count->first, count->second);
      r.paper_ci95_low = ci.low;
      r.paper_ci95_high = ci.high;
      const double rate = r.trials > 0 ? static_cast<double>(r.successes) / r.trials : 0.0;
      r.twin_inside_paper = r.trials > 0 && rate >= ci.low && rate <= ci.high;
    }
  }
  return r;
}

}  // namespace

bool is_suite_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return false;
  std::ifstream in(file);
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    const ParamNodePtr root = parse_yaml_tree(buffer.str(), file.string());
    return root->kind == ParamNode::Kind::map && root->find("suite") != nullptr;
  } catch (const InputError&) {
    return false;  // not YAML: the scenario loader says why
  }
}

Suite load_suite(const std::filesystem::path& file) {
  Suite s;
  s.file = file;
  const ParamNodePtr root = parse_yaml_tree(read_text(file, "suite file"), file.string());
  if (root->kind != ParamNode::Kind::map) {
    root->mark = SourceMark{file.string(), 1, 1};
    root->fail("a suite must be a YAML map (name, description, suite)");
  }
  const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : ".";
  Params top(root, base);
  s.name = top.get_string("name", file.stem().string());
  s.description = top.get_string("description", "");
  const ParamNodePtr list = root->find("suite");
  list->used = true;
  if (list->kind != ParamNode::Kind::list || list->items.empty())
    list->fail("'suite' must be a list of members ({scenario: FILE, ...})");
  std::set<std::string> names;
  for (const ParamNodePtr& item : list->items) {
    if (item->kind != ParamNode::Kind::map) item->fail("a suite member must be a map");
    item->used = true;
    Params p(item, base);
    SuiteMember m;
    m.scenario_file = p.get_path("scenario");
    // The member's scenario must load now, not after the members before it have run.
    const Scenario sc = load_scenario(m.scenario_file);
    m.name = p.get_string("name", sc.name);
    if (!names.insert(m.name).second)
      p.fail("scenario", "two members named '" + m.name + "' (give one a 'name')");
    m.expected_wall_min = p.get_double("expected_wall_min", 0.0);
    if (!(m.expected_wall_min >= 0.0)) p.fail("expected_wall_min", "must not be negative");
    if (const ParamNodePtr t = sc.protocol_params.node()->find("trials"))
      if (t->kind == ParamNode::Kind::scalar) m.trials = t->as_int();
    if (const ParamNodePtr paper = item->find("paper")) {
      paper->used = true;
      if (paper->kind != ParamNode::Kind::map)
        paper->fail("'paper' must map a row (e.g. closed_loop) to the paper's figure");
      for (const auto& [k, v] : paper->entries) {
        v->used = true;
        if (v->kind != ParamNode::Kind::scalar || !paper_fraction(v->scalar))
          v->fail("the paper's figure must read 'k/n' or 'p %'");
        m.paper[k] = v->scalar;
      }
    }
    if (const ParamNodePtr b = item->find("baseline")) {
      b->used = true;
      if (b->kind != ParamNode::Kind::list)
        b->fail("'baseline' must list members that run before this one");
      for (const auto& v : b->items) {
        v->used = true;
        if (v->kind != ParamNode::Kind::scalar || !names.count(v->scalar) || v->scalar == m.name)
          v->fail("'baseline' must name a member that runs before this one");
        m.baseline.push_back(v->scalar);
      }
    }
    p.require_all_used();
    s.members.push_back(std::move(m));
  }
  top.require_all_used();
  return s;
}

double expected_wall_min(const Suite& suite, const RunOptions& options) {
  double total = 0.0;
  for (const SuiteMember& m : suite.members) {
    double scale = 1.0;
    if (options.trials && m.trials && *m.trials > 0)
      scale = static_cast<double>(*options.trials) / static_cast<double>(*m.trials);
    total += m.expected_wall_min * scale;
  }
  return total;
}

int run_suite(const Suite& suite, const PluginRegistry& registry, const RunOptions& options,
              std::ostream& out) {
  if (options.out_dir.empty())
    throw InputError(suite.file.string() + ": a suite writes its members' results: give --out DIR");
  if (!options.objects.empty())
    throw InputError("--objects does not apply to a suite (its members use other object sets)");
  std::vector<Scenario> scenarios;
  for (const SuiteMember& m : suite.members) {
    scenarios.push_back(load_scenario(m.scenario_file));
    check_plugins_available(scenarios.back(), registry);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: %zu experiments into %s; expected wall time on 2 cores about %.0f min\n",
                suite.name.c_str(), suite.members.size(), options.out_dir.string().c_str(),
                expected_wall_min(suite, options));
  out << buf << std::flush;
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec)
    throw InputError(options.out_dir.string() + ": cannot create output folder: " + ec.message());

  Json members = Json::array();
  for (const SuiteMember& m : suite.members) members.push_back(member_json(m));
  const auto suite_file = options.out_dir / "suite.json";
  write_text_atomically(suite_file, suite_json(suite, options, members).dump(2) + "\n");
  int first_failure = 0;
  for (std::size_t i = 0; i < suite.members.size(); ++i) {
    const SuiteMember& m = suite.members[i];
    std::snprintf(buf, sizeof buf, "[%zu/%zu] %s (%s), expected about %.1f min\n", i + 1,
                  suite.members.size(), m.name.c_str(), m.scenario_file.string().c_str(),
                  m.expected_wall_min);
    out << buf << std::flush;
    RunOptions member_options = options;
    member_options.out_dir = options.out_dir / m.name;
    for (const std::string& b : m.baseline)
      member_options.baseline_runs.push_back(options.out_dir / b);
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = run_scenario(scenarios[i], registry, member_options, out);
    members[i]["exit_code"] = rc;
    members[i]["wall_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_text_atomically(suite_file, suite_json(suite, options, members).dump(2) + "\n");
    if (rc != 0 && first_failure == 0) first_failure = rc;
  }
  out << "\n";
  print_suite_rows(suite_rows(options.out_dir), out);
  return first_failure;
}

std::vector<SuiteRow> suite_rows(const std::filesystem::path& out_dir) {
  const Json suite = read_json(out_dir / "suite.json");
  if (!suite.is_object() || !suite.contains("members"))
    throw InputError(out_dir.string() + ": no suite.json (run a suite file with --out first)");
  std::vector<SuiteRow> rows;
  for (const Json& m : suite["members"]) {
    const std::string name = m.value("name", "");
    const Json s = read_json(out_dir / m.value("folder", name) / "summary.json");
    if (!s.is_object()) continue;
    const Json& paper = m.contains("paper") ? m["paper"] : Json();
    if (s.value("protocol", "") == "kinematic_error" && s.contains("per_set_controller_sigma")) {
      for (const auto& [set, by_ctrl] : s["per_set_controller_sigma"].items())
        for (const auto& [ctrl, by_sigma] : by_ctrl.items())
          for (const auto& [sigma, t] : by_sigma.items())
            rows.push_back(row_from(name, set + "/" + ctrl + "/" + sigma, t, paper));
    } else if (s.contains("per_controller")) {
      for (const auto& [ctrl, t] : s["per_controller"].items())
        rows.push_back(row_from(name, ctrl, t, paper));
    }
  }
  return rows;
}

void print_suite_rows(const std::vector<SuiteRow>& rows, std::ostream& out) {
  char buf[360];
  std::snprintf(buf, sizeof buf, "%-22s %-28s %-11s %-7s %-15s %-9s %-15s %s\n", "experiment",
                "row", "successes", "%", "95 % (Wilson)", "paper", "paper's 95 %", "twin inside");
  out << buf;
  for (const SuiteRow& r : rows) {
    const double rate = r.trials > 0 ? static_cast<double>(r.successes) / r.trials : 0.0;
    const std::string count = std::to_string(r.successes) + "/" + std::to_string(r.trials);
    char ci[48], paper_ci[48] = "";
    std::snprintf(ci, sizeof ci, "%.1f-%.1f", 100 * r.ci95_low, 100 * r.ci95_high);
    if (r.twin_inside_paper)
      std::snprintf(paper_ci, sizeof paper_ci, "%.1f-%.1f", 100 * r.paper_ci95_low,
                    100 * r.paper_ci95_high);
    const char* inside = !r.twin_inside_paper ? "" : *r.twin_inside_paper ? "yes" : "no";
    std::snprintf(buf, sizeof buf, "%-22s %-28s %-11s %-7.1f %-15s %-9s %-15s %s\n",
                  r.experiment.c_str(), r.row.c_str(), count.c_str(), 100 * rate, ci,
                  r.paper.c_str(), paper_ci, inside);
    out << buf;
  }
}

std::optional<double> paper_fraction(const std::string& figure) {
  int k = 0, n = 0;
  char rest = 0;
  if (std::sscanf(figure.c_str(), "%d/%d%c", &k, &n, &rest) == 2 && n > 0 && k >= 0 && k <= n)
    return static_cast<double>(k) / n;
  if (figure.find('/') != std::string::npos) return std::nullopt;
  double p = 0.0;
  if (std::sscanf(figure.c_str(), "%lf %%%c", &p, &rest) == 1 && p >= 0.0 && p <= 100.0)
    return p / 100.0;
  return std::nullopt;
}

std::optional<std::pair<std::int64_t, std::int64_t>> paper_count(const std::string& figure,
                                                                 std::int64_t attempts) {
  const auto f = paper_fraction(figure);
  if (!f) return std::nullopt;
  if (figure.find('/') != std::string::npos) {
    long long k = 0, n = 0;
    std::sscanf(figure.c_str(), "%lld/%lld", &k, &n);
    return std::make_pair(static_cast<std::int64_t>(k), static_cast<std::int64_t>(n));
  }
  if (attempts <= 0) return std::nullopt;
  return std::make_pair(static_cast<std::int64_t>(std::lround(*f * static_cast<double>(attempts))),
                        attempts);
}

}  // namespace ggtwin
