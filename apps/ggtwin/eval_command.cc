// `ggtwin eval --model FILE --dataset KIND:PATH [--top K] [--split S] [--json]`: the rectangle
// metric over every selected image of a dataset, through the detector's own pipeline.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "eval_masks.h"
#include "ggcnn/model_loader.h"
#include "ggcnn/rectangle_evaluation.h"
#include "ggtwin/dataset/grasp_dataset.h"
#include "ggtwin/error.h"
#include "ggtwin/grasp_on_mask.h"

namespace ggtwin::cli {
namespace {

struct EvalArgs {
  std::string model, dataset, split = "all", out_dir;
  int top = 1;
  bool top_given = false;
  double tolerance_px = GraspOnMaskOptions{}.tolerance_px;
  double opening_m = GraspOnMaskOptions{}.opening_m;
  int threads = 2;
  double train_fraction = 0.9;
  bool json = false;
};

nlohmann::json grasp_json(const ImageGrasp& g) {
  return {{"u_px", g.u_px},
          {"v_px", g.v_px},
          {"angle_rad", g.angle_rad},
          {"width_px", g.width_px},
          {"quality", g.quality}};
}

constexpr const char* kMasksPrefix = "masks:";

int run_eval(const EvalArgs& a) {
  if (a.dataset.rfind(kMasksPrefix, 0) == 0) {
    MaskEvalArgs m;
    m.model = a.model;
    m.dir = a.dataset.substr(std::string(kMasksPrefix).size());
    m.out_dir = a.out_dir;
    m.top = a.top_given ? a.top : 3;
    m.threads = a.threads;
    m.tolerance_px = a.tolerance_px;
    m.opening_m = a.opening_m;
    m.json = a.json;
    return run_mask_eval(m);
  }
  if (a.model.empty()) throw InputError("--model is required for a rectangle-metric dataset");
  const ggcnn::NetworkModel model = ggcnn::load_network_model(a.model);
  const auto dataset = dataset::open_dataset(a.dataset);
  const std::vector<std::size_t> indices =
      dataset::select_split(dataset->size(), a.split, a.train_fraction);
  if (indices.empty()) throw InputError("split '" + a.split + "' of " + a.dataset + " is empty");
  ggcnn::RectangleEvalOptions options;
  options.top_k = a.top;
  options.threads = a.threads;
  const ggcnn::RectangleEvalResult r =
      ggcnn::evaluate_rectangles(model, *dataset, indices, options);
  if (a.json) {
    nlohmann::json images = nlohmann::json::array();
    for (const ggcnn::ImageResult& im : r.images) {
      nlohmann::json grasps = nlohmann::json::array();
      for (const ImageGrasp& g : im.grasps) grasps.push_back(grasp_json(g));
      images.push_back({{"index", im.index},
                        {"name", im.name},
                        {"correct", im.correct},
                        {"matched_rank", im.matched_rank},
                        {"positives", im.positives},
                        {"top_iou", im.best_iou},
                        {"grasps_network_px", grasps}});
    }
    const nlohmann::json out{
        {"model", a.model},
        {"architecture", model.architecture == ggcnn::Architecture::ggcnn ? "ggcnn" : "ggcnn2"},
        {"dataset", a.dataset},
        {"split", a.split},
        {"top_k", a.top},
        {"correct", r.correct},
        {"total", r.total},
        {"accuracy", r.accuracy()},
        {"images", images}};
    std::cout << out.dump(2) << "\n";
  } else {
    for (const ggcnn::ImageResult& im : r.images) {
      std::cout << (im.correct ? "correct  " : "wrong    ") << im.name << "  (top IoU "
                << std::fixed << std::setprecision(2) << im.best_iou << ")\n";
    }
    std::cout << "top-" << a.top << " rectangle metric: " << r.correct << " / " << r.total << " = "
              << std::setprecision(1) << 100.0 * r.accuracy() << " %\n";
  }
  return kExitOk;
}

}  // namespace

void add_eval_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "eval",
      "Score a GG-CNN model on a grasp dataset with the rectangle metric (no augmentation)");
  auto a = std::make_shared<EvalArgs>();
  cmd->add_option("--model", a->model,
                  "Weights: .ggcnn, legacy PyTorch .pt or Keras .hdf5 (masks: default the "
                  "detector's shipped model)");
  cmd->add_option("--dataset", a->dataset,
                  "KIND:PATH, KIND = cornell, jacquard or ggtwin (rectangle metric) or masks "
                  "(frame folders with depth_m.npy, mask.png, intrinsics.json)")
      ->required();
  cmd->add_option("--top", a->top,
                  "Count an image correct when any of the top K grasps matches (default 1; "
                  "masks: 3)")
      ->check(CLI::Range(1, 100))
      ->each([a](const std::string&) { a->top_given = true; });
  cmd->add_option("--tolerance-px", a->tolerance_px,
                  "masks: a grasp is on the object when its centre is this near the mask")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--opening-m", a->opening_m,
                  "masks: the hand's opening the object's extent across the fingers must fit")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 1.0));
  cmd->add_option("--out", a->out_dir,
                  "masks: write an overlay PNG per frame (mask outline, grasps) and results.json");
  cmd->add_option("--split", a->split,
                  "all, or train / val of the training split rule (sorted, first 90 % train)")
      ->capture_default_str()
      ->check(CLI::IsMember({"all", "train", "val"}));
  cmd->add_option("--train-fraction", a->train_fraction, "Training share of the split rule")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--threads", a->threads, "Threads for the network")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--json", a->json, "Print {correct, total, accuracy, images: [...]} as JSON");
  cmd->callback([&run, a] { run = [a] { return run_eval(*a); }; });
}

}  // namespace ggtwin::cli
