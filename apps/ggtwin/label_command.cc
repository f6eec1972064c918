// `ggtwin label DIR [--all]`: the operator says afterwards what each attempt of a real
// run did (held, dropped, missed, collision, a note), on the terminal. The operator's
// word becomes the outcome, the gripper's reading stays in gripper_check; trials.jsonl
// and summary.json are rewritten whole (atomically) after every answer, so stopping
// part way keeps the answers given.
#include <fstream>
#include <iostream>

#include "commands.h"
#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/operator_console.h"
#include "ggtwin/sim/grasp_summary.h"
#include "trial_records.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

struct LabelArgs {
  std::string dir;
  bool all = false;
};

void write_run(const std::filesystem::path& dir, const std::vector<Json>& records,
               const Json& old_summary) {
  std::string text;
  for (const Json& r : records) text += r.dump() + "\n";
  write_text_atomically(dir / "trials.jsonl", text);
  sim::SummaryInputs in;
  in.scenario = old_summary.value("scenario", "");
  in.protocol = old_summary.value("protocol", "");
  in.seed = old_summary.value("seed", std::uint64_t{0});
  in.wall_time_s = old_summary.value("wall_time_s", 0.0);
  in.threads = old_summary.value("threads", 1);
  write_text_atomically(dir / "summary.json", sim::summarize_trials(records, in).dump(2) + "\n");
}

int label_run(const LabelArgs& args, std::istream& in, std::ostream& prompts, std::ostream& out) {
  const std::filesystem::path dir = args.dir;
  std::vector<Json> records = read_trial_records(dir / "trials.jsonl");
  for (const Json& r : records)
    if (r.value("rig", "") != "real")
      throw InputError(dir.string() + " is a twin run (job " + std::to_string(r.value("job", -1)) +
                       "): its outcomes come from the physics, not an operator");
  Json summary = Json::object();
  if (std::ifstream s(dir / "summary.json"); s) summary = Json::parse(s, nullptr, false);
  if (!summary.is_object()) throw InputError((dir / "summary.json").string() + " is not JSON");
  OperatorConsole console(in, prompts);
  int asked = 0;
  for (Json& r : records) {
    if (r.contains("operator") && !args.all) continue;
    const std::string about =
        "job " + std::to_string(r.value("job", -1)) + ", " + r.value("object", "?") + " attempt " +
        std::to_string(r.value("attempt", -1) + 1) + " (" + r.value("controller", "?") + ")";
    const std::string gripper =
        r.contains("gripper_check") ? r["gripper_check"].value("outcome", "") : std::string();
    prompts << about << ": the gripper said " << (gripper.empty() ? "nothing" : gripper);
    if (r.contains("operator"))
      prompts << ", labelled " << r["operator"].value("outcome", "?") << " before";
    if (r.contains("frame_file"))
      prompts << "; frame " << (dir / r["frame_file"].get<std::string>()).string();
    prompts << "\n";
    const OperatorLabel label = console.ask_outcome(about, r.value("outcome", gripper));
    r["operator"] = {{"outcome", label.outcome}, {"note", label.note}};
    r["outcome"] = label.outcome;
    r["success"] = label.outcome == "held";
    r["outcome_source"] = "operator";
    write_run(dir, records, summary);
    ++asked;
  }
  const auto held = std::count_if(records.begin(), records.end(),
                                  [](const Json& r) { return r.value("success", false); });
  out << "labelled " << asked << " attempt(s) of " << records.size() << " in " << dir.string()
      << ": " << held << " held\n";
  return 0;
}

}  // namespace

void add_label_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "label", "Say what each attempt of a real run did (held/dropped/missed/collision)");
  auto args = std::make_shared<LabelArgs>();
  cmd->add_option("dir", args->dir, "The real run's folder (trials.jsonl)")->required();
  cmd->add_flag("--all", args->all, "Ask again for attempts already labelled");
  cmd->callback(
      [&run, args] { run = [args] { return label_run(*args, std::cin, std::cerr, std::cout); }; });
}

}  // namespace ggtwin::cli
