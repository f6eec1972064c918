// `ggtwin train --dataset KIND:PATH [--val KIND:PATH] --arch ggcnn|ggcnn2 --epochs N --out DIR
// [--seed S] [--resume FILE]`: GG-CNN training on the CPU (libtorch), a checkpoint per epoch.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ggcnn/architectures.h"
#include "ggtwin/dataset/grasp_dataset.h"
#include "ggtwin/error.h"
#ifdef GGTWIN_WITH_TRAINING
#include "ggcnn/model_file.h"
#include "ggcnn/train/train_loop.h"
#endif

namespace ggtwin::cli {
namespace {

struct TrainArgs {
  std::string dataset, val, arch = "ggcnn", out, resume, init;
  int epochs = 0;
  int batch = 8;
  double lr = 1e-3;
  double grasp_pixel_weight = 1.0;
  std::uint64_t seed = 0;
  int threads = 2;
  std::size_t batches_per_epoch = 0;
  double train_fraction = 0.9;
  bool no_augment = false;
  bool json = false;
  bool arch_given = false;
};

int run_train(const TrainArgs& a) {
#ifdef GGTWIN_WITH_TRAINING
  namespace ds = dataset;
  const auto train_set = ds::open_dataset(a.dataset);
  std::unique_ptr<ds::GraspDataset> val_set;
  std::vector<std::size_t> train_idx, val_idx;
  if (!a.val.empty()) {
    val_set = ds::open_dataset(a.val);
    train_idx = ds::select_split(train_set->size(), "all");
    val_idx = ds::select_split(val_set->size(), "all");
  } else {
    const ds::SplitIndices s = ds::split_dataset(train_set->size(), a.train_fraction);
    train_idx = s.train;
    val_idx = s.val;
  }
  if (train_idx.empty()) throw InputError(a.dataset + ": no training images after the split");
  ggcnn::train::TrainOptions o;
  o.architecture = ggcnn::parse_architecture(a.arch);
  o.epochs = a.epochs;
  o.batch_size = a.batch;
  o.learning_rate = a.lr;
  o.grasp_pixel_weight = a.grasp_pixel_weight;
  o.seed = a.seed;
  o.threads = a.threads;
  o.augment = !a.no_augment;
  o.batches_per_epoch = a.batches_per_epoch;
  o.out_dir = a.out;
  if (!a.init.empty()) o.init = a.init;
  if (!a.resume.empty()) {
    o.resume = a.resume;
    // The checkpoint decides the architecture; a contradicting --arch is an error.
    const ggcnn::NetworkModel m = ggcnn::read_model_file(
        a.resume, a.arch_given ? std::optional(o.architecture) : std::nullopt);
    o.architecture = m.architecture;
  }
  std::cerr << "training " << ggcnn::architecture_name(o.architecture) << " on " << train_idx.size()
            << " images of " << a.dataset << ", validating on " << val_idx.size() << " images of "
            << (a.val.empty() ? a.dataset : a.val) << "\n";
  const ds::GraspDataset* val = val_set ? val_set.get() : train_set.get();
  const auto epochs = ggcnn::train::train_ggcnn(*train_set, train_idx, val, val_idx, o);
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : epochs) {
      out.push_back({{"epoch", e.epoch},
                     {"mean_loss", e.mean_loss},
                     {"images_per_s", e.images_per_s},
                     {"val_correct", e.val_correct},
                     {"val_total", e.val_total},
                     {"val_accuracy", e.val_accuracy},
                     {"checkpoint", e.checkpoint.string()}});
    }
    std::cout << nlohmann::json{{"epochs", out}, {"out", a.out}}.dump(2) << "\n";
  } else {
    for (const auto& e : epochs) {
      std::cout << "epoch " << e.epoch << ": loss " << e.mean_loss << ", " << e.images_per_s
                << " img/s, validation " << e.val_correct << "/" << e.val_total << " -> "
                << e.checkpoint.string() << "\n";
    }
    if (epochs.empty())
      std::cout << "nothing to do: the checkpoint already has " << a.epochs << " epochs\n";
  }
  return kExitOk;
#else
  (void)a;
  std::cerr << "ggtwin: error: this build has no training (libtorch was not found)\n";
  return kExitFailure;
#endif
}

}  // namespace

void add_train_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("train", "Train GG-CNN / GG-CNN2 on a grasp dataset (CPU)");
  auto a = std::make_shared<TrainArgs>();
  cmd->add_option("--dataset", a->dataset, "Training data, KIND:PATH (cornell, jacquard, ggtwin)")
      ->required();
  cmd->add_option("--val", a->val,
                  "Validation data, KIND:PATH (default: the last 10 % of --dataset, sorted)");
  cmd->add_option("--arch", a->arch, "ggcnn or ggcnn2")
      ->capture_default_str()
      ->check(CLI::IsMember({"ggcnn", "ggcnn2"}));
  cmd->add_option("--epochs", a->epochs, "Total epochs (a resumed run continues up to this)")
      ->required()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--out", a->out, "Folder for checkpoints and the training log")->required();
  cmd->add_option("--seed", a->seed, "Seed of initialisation, shuffling and augmentation")
      ->capture_default_str();
  cmd->add_option("--resume", a->resume, "Continue from a checkpoint OUT/epoch_NNN.ggcnn");
  cmd->add_option("--init", a->init,
                  "Start from these weights (fine-tuning): .ggcnn, official PyTorch .pt or Keras "
                  ".hdf5; the checkpoints record the file");
  cmd->add_option("--batch", a->batch, "Batch size")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--lr", a->lr, "Adam learning rate")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", a->threads,
                  "Threads (results are reproducible for a fixed seed and thread count)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--batches-per-epoch", a->batches_per_epoch,
                  "Batches per epoch (0 = one pass over the training images)")
      ->capture_default_str();
  cmd->add_option("--train-fraction", a->train_fraction,
                  "Training share when --val is not given (sorted file list, first part trains)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option(
         "--grasp-pixel-weight", a->grasp_pixel_weight,
         "Weight of the four heads' errors on grasp pixels (1: plain MSE, as the reference)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-augment", a->no_augment, "No random rotation and zoom");
  cmd->add_flag("--json", a->json, "Print the per-epoch summary as JSON");
  cmd->callback([&run, a, cmd] {
    a->arch_given = cmd->count("--arch") > 0;
    run = [a] { return run_train(*a); };
  });
}

}  // namespace ggtwin::cli
