// Why a failed attempt failed: one root-cause class per attempt, decided by a stated
// rule on its trial record and, where kept, its per-cycle evidence (`ggtwin run
// --record`). The rules are tried in the order an attempt unfolds (decision,
// approach, closing, lift), so the class is the first thing that went wrong.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ggtwin::cli {

struct FailureClass {
  std::string id;     // JSON key, e.g. "slip_in_lift"
  std::string label;  // for people, e.g. "slip in the lift"
  std::string rule;   // how it is decided
};

// Every class, in the order they are tried; "unexplained" last.
const std::vector<FailureClass>& failure_classes();

struct FailureVerdict {
  std::string cls;     // a FailureClass id
  std::string detail;  // what the evidence showed, e.g. "left finger with the table"
  double t_s = -1.0;   // the decisive moment, attempt time (-1: none)
  bool used_evidence = false;
};

// `evidence` may be null (not recorded): the rules that need it are skipped.
FailureVerdict classify_failure(const nlohmann::json& record, const nlohmann::json* evidence);

}  // namespace ggtwin::cli
