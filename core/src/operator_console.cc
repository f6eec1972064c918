#include "ggtwin/operator_console.h"

#include <algorithm>

#include "ggtwin/error.h"

namespace ggtwin {

std::string OperatorConsole::read_line(const std::string& waiting_for) {
  std::string line;
  if (!std::getline(in_, line))
    throw InputError("the operator's input ended while waiting for " + waiting_for);
  // Scripts written on other systems end lines with \r\n.
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return line.substr(first, line.find_last_not_of(" \t") - first + 1);
}

void OperatorConsole::confirm(const std::string& prompt) {
  out_ << prompt << " [Enter] " << std::flush;
  read_line("the confirmation: " + prompt);
  out_ << "\n";
}

OperatorLabel OperatorConsole::ask_outcome(const std::string& about, const std::string& suggested) {
  const auto& words = operator_outcomes();
  const bool has_suggestion = std::find(words.begin(), words.end(), suggested) != words.end();
  OperatorLabel label;
  for (int tries = 0; tries < 3 && label.outcome.empty(); ++tries) {
    out_ << about << ": outcome? held/dropped/missed/collision (h/d/m/c)";
    if (has_suggestion) out_ << ", Enter for " << suggested;
    out_ << ": " << std::flush;
    std::string answer = read_line("the outcome of " + about);
    std::transform(answer.begin(), answer.end(), answer.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (answer.empty() && has_suggestion) {
      label.outcome = suggested;
      break;
    }
    for (const auto& w : words)
      if (answer == w || (answer.size() == 1 && answer[0] == w[0])) label.outcome = w;
    if (label.outcome.empty()) out_ << "\n'" << answer << "' is not an outcome\n";
  }
  if (label.outcome.empty()) throw InputError("no outcome of " + about + " after three answers");
  out_ << "\nnote (Enter for none): " << std::flush;
  label.note = read_line("the note on " + about);
  out_ << "\n";
  return label;
}

}  // namespace ggtwin
