// A trials.jsonl met on resume (TrialLog's opening), on arbitrary bytes: refused with
// file:line, or opened keeping only complete jobs, which reopening finds unchanged.
#include "fuzz_input.h"
#include "ggtwin/trial_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ggtwin::fuzz::write_input(data, size, "_trials.jsonl");
  ggtwin::fuzz::expect_refusal_or_success([&] {
    std::map<std::int64_t, std::vector<std::string>> kept;
    {
      const ggtwin::TrialLog log(file);
      kept = log.resumed();
    }
    const ggtwin::TrialLog again(file);
    if (again.resumed() != kept) std::abort();
  });
  return 0;
}
