// `ggtwin merge OUT SHARD_DIR...`: one run's (or one suite's) shard folders joined into
// the folder one machine would have written (shard_merge.h).
#include <iostream>

#include "commands.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/datagen/dataset_generator.h"
#include "shard_merge.h"

namespace ggtwin::cli {

void add_merge_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "merge", "Join the shard folders of one run, suite or dataset (--shard I/N)");
  auto out = std::make_shared<std::string>();
  auto dirs = std::make_shared<std::vector<std::string>>();
  cmd->add_option("out", *out, "Folder for the merged run (new or empty)")->required();
  cmd->add_option("shards", *dirs, "Every shard's folder")->required();
  cmd->callback([&run, out, dirs] {
    run = [out, dirs] {
      std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
      if (std::filesystem::exists(paths.front() / "dataset.json")) {
        const std::size_t n = sim::datagen::merge_dataset_shards(*out, paths);
        std::cout << "merged " << paths.size() << " dataset shards into " << *out << ": " << n
                  << " images\n";
      } else if (std::filesystem::exists(paths.front() / "suite.json")) {
        merge_suite_shards(*out, paths, std::cout);
      } else {
        const MergeResult r = merge_shards(*out, paths);
        std::cout << "merged " << r.shards << " shards into " << *out << ": " << r.jobs << " jobs, "
                  << r.attempts << " attempts, " << r.successes << " held\n";
      }
      return 0;
    };
  });
}

}  // namespace ggtwin::cli
