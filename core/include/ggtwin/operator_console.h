// Questions to the person at a real rig, answered line by line on a text stream (the
// terminal, or a script on standard input): confirm a placement before the arm moves,
// and say what an attempt did (held, dropped, missed, collision, with a free-text note).
#pragma once

#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ggtwin {

// The operator's words for an attempt's outcome; `success` only for held.
inline const std::vector<std::string>& operator_outcomes() {
  static const std::vector<std::string> words{"held", "dropped", "missed", "collision"};
  return words;
}

struct OperatorLabel {
  std::string outcome;  // one of operator_outcomes()
  std::string note;     // free text, may be empty
};

class OperatorConsole {
 public:
  OperatorConsole(std::istream& in, std::ostream& out) : in_(in), out_(out) {}
  // Prints `prompt` and waits for a line. Throws InputError once the input has ended:
  // a run must not move the arm without the operator's word.
  void confirm(const std::string& prompt);
  // Asks for an outcome (a word of operator_outcomes() or its first letter) and a note.
  // An empty answer takes `suggested` where it is one of the words. Asks again, up to
  // three times, on an answer it does not know; InputError after that or at the input's end.
  OperatorLabel ask_outcome(const std::string& about, const std::string& suggested);

 private:
  std::string read_line(const std::string& waiting_for);
  std::istream& in_;
  std::ostream& out_;
};

}  // namespace ggtwin
