// `ggtwin datagen` end to end on small datasets, with real Bullet trials and real EGL
// rendering (raycast where no EGL display opens): a box singulated on the table yields
// positives, a bare table none; the files depend on the seed only (not on the thread
// count, not on stopping and resuming); the Jacquard export reads back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "cli_process.h"
#include "ggtwin/dataset/ggtwin_format.h"
#include "ggtwin/dataset/grasp_dataset.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/datagen/datagen_random.h"
#include "ggtwin/sim/datagen/dataset_generator.h"
#include "ggtwin/sim/datagen/jacquard_export.h"
#include "test_paths.h"

namespace ggtwin::sim::datagen {
namespace {

namespace fs = std::filesystem;

// A set with one 40 mm, 100 g box: graspable from the top at any angle.
fs::path box_manifest() {
  const fs::path dir = test::scratch_dir("datagen_manifest_" + std::to_string(getpid()));
  const fs::path file = dir / "test_box.yaml";
  std::ofstream(file)
      << "set: test_box\nobjects:\n  - name: box40\n    mass_kg: 0.1\n"
         "    friction: 0.9\n    parts:\n      - box: {size_m: [0.04, 0.04, 0.04]}\n";
  return file;
}

DatagenOptions box_options(const fs::path& out, std::size_t images, int threads) {
  static const fs::path manifest = box_manifest();
  DatagenOptions o;
  o.out_dir = out;
  o.images = images;
  o.seed = 11;
  o.threads = threads;
  o.objects = {manifest.string()};
  o.scene = "singulated";
  o.image.candidates.count = 10;
  return o;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file under `a` has a byte-identical twin under `b`, and vice versa.
void expect_same_tree(const fs::path& a, const fs::path& b) {
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_EQ(read_bytes(e.path()), read_bytes(b / rel)) << rel << " differs";
    ++files;
  }
  std::size_t other = 0;
  for (const auto& e : fs::recursive_directory_iterator(b)) other += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, other);
  // Two empty folders would compare equal: a dataset has its manifest and images.
  EXPECT_TRUE(fs::exists(a / "dataset.json")) << a;
  EXPECT_GE(files, 3u) << a;
}

class Datagen : public ::testing::Test {
 protected:
  // The 5-image box dataset, made once (one thread) and shared by the tests of this
  // process; ctest runs tests as parallel processes, so each makes its own copy.
  static const fs::path& box_dataset() {
    static const fs::path dir = [] {
      const fs::path d = test::scratch_dir("datagen_box5_" + std::to_string(getpid()));
      generate_dataset(box_options(d, 5, 1));
      return d;
    }();
    return dir;
  }
};

TEST(DatagenSeed, ImageSeedsDependOnSeedAndIndexOnly) {
  EXPECT_EQ(image_seed(1, 7), image_seed(1, 7));
  EXPECT_NE(image_seed(1, 7), image_seed(1, 8));
  EXPECT_NE(image_seed(1, 7), image_seed(2, 7));
}

TEST_F(Datagen, BoxOnTheTableYieldsPositivesAndNegatives) {
  // The plain SR300 over a bare table, so that every image shows the box whole; the
  // other cameras' looks and the distractors are pinned in sensor_randomisation_test.cc.
  const fs::path plain = test::scratch_dir("datagen_box5_plain_" + std::to_string(getpid()));
  DatagenOptions o = box_options(plain, 5, 1);
  o.image.sensor.enabled = false;
  o.image.scene.distractors.enabled = false;
  generate_dataset(o);
  const dataset::GgtwinManifest m = dataset::read_ggtwin_manifest(plain);
  ASSERT_EQ(m.count, 5U);
  int negatives = 0;
  for (std::size_t i = 0; i < m.count; ++i) {
    const dataset::GgtwinImage img = dataset::read_ggtwin_image(plain, i);
    EXPECT_EQ(img.depth_m.width, 400);
    EXPECT_EQ(img.intrinsics.width, 400);
    ASSERT_EQ(img.grasps.size(), 10U) << "image " << i;
    int positives = 0;
    for (const auto& g : img.grasps) {
      positives += g.success ? 1 : 0;
      negatives += g.success ? 0 : 1;
      EXPECT_EQ(g.success, g.outcome == "held") << g.outcome;
      EXPECT_GT(g.rect.opening_px, 0.0);
    }
    EXPECT_GT(positives, 0) << "image " << i << ": no grasp of the box held";
  }
  EXPECT_GT(negatives, 0);
  // The trainer's reader (--dataset ggtwin:DIR) opens it.
  const auto ds = dataset::open_dataset("ggtwin:" + plain.string());
  ASSERT_EQ(ds->size(), 5U);
  EXPECT_FALSE(ds->load(0).positives.empty());
}

TEST_F(Datagen, RandomisedImagesStillHoldTheBoxAndAllHaveDepthAndGrasps) {
  const dataset::GgtwinManifest m = dataset::read_ggtwin_manifest(box_dataset());
  ASSERT_EQ(m.count, 5U);
  int positives = 0;
  for (std::size_t i = 0; i < m.count; ++i) {
    const dataset::GgtwinImage img = dataset::read_ggtwin_image(box_dataset(), i);
    ASSERT_EQ(img.grasps.size(), 10U) << "image " << i;
    std::size_t valid = 0;
    for (const float z : img.depth_m.depth_m) valid += DepthImage::valid(z) ? 1 : 0;
    EXPECT_GT(valid, img.depth_m.depth_m.size() / 20) << "image " << i << " has no depth";
    for (const auto& g : img.grasps) positives += g.success ? 1 : 0;
  }
  EXPECT_GT(positives, 0);
}

TEST_F(Datagen, BareTableHasNoPositives) {
  const fs::path d = test::scratch_dir("datagen_bare");
  DatagenOptions o = box_options(d, 2, 1);
  o.objects = {"none"};
  const DatagenSummary s = generate_dataset(o);
  EXPECT_EQ(s.progress.done, 2U);
  EXPECT_GT(s.progress.grasps, 0U);
  EXPECT_EQ(s.progress.positives, 0U);
  for (std::size_t i = 0; i < 2; ++i)
    for (const auto& g : dataset::read_ggtwin_image(d, i).grasps) EXPECT_FALSE(g.success);
}

TEST_F(Datagen, SameSeedSameFilesWhateverTheThreadCount) {
  const fs::path d = test::scratch_dir("datagen_box5_2threads");
  generate_dataset(box_options(d, 5, 2));
  expect_same_tree(box_dataset(), d);
}

TEST_F(Datagen, ResumingAfterAStopGivesTheSameDataset) {
  const fs::path d = test::scratch_dir("datagen_box_resume");
  generate_dataset(box_options(d, 3, 1));
  EXPECT_EQ(dataset::read_ggtwin_manifest(d).count, 3U);
  const DatagenSummary s = generate_dataset(box_options(d, 5, 1));
  EXPECT_EQ(s.progress.resumed_from, 3U);
  expect_same_tree(box_dataset(), d);
}

TEST_F(Datagen, TwoShardsMergedAreTheUnshardedDatasetFileForFile) {
  const fs::path d = test::scratch_dir("datagen_box_shards");
  std::vector<fs::path> shards;
  for (int i = 1; i <= 2; ++i) {
    DatagenOptions o = box_options(d / ("shard" + std::to_string(i)), 5, 1);
    o.shard_index = i;
    o.shard_count = 2;
    const DatagenSummary s = generate_dataset(o);
    EXPECT_EQ(s.progress.total, i == 1 ? 2U : 3U);  // images [0, 2) and [2, 5)
    shards.push_back(o.out_dir);
  }
  // A shard alone is not the dataset, nor is a shard given twice.
  EXPECT_THROW(merge_dataset_shards(d / "half", {shards[0]}), InputError);
  EXPECT_THROW(merge_dataset_shards(d / "twice", {shards[0], shards[0], shards[1]}), InputError);
  EXPECT_EQ(merge_dataset_shards(d / "merged", {shards[1], shards[0]}), 5U);
  expect_same_tree(box_dataset(), d / "merged");
  // Another seed's shard belongs to another dataset.
  DatagenOptions other = box_options(d / "other", 5, 1);
  other.seed = 12;
  other.shard_index = 2;
  other.shard_count = 2;
  generate_dataset(other);
  EXPECT_THROW(merge_dataset_shards(d / "mixed", {shards[0], other.out_dir}), InputError);
}

TEST_F(Datagen, AnotherSeedInTheSameFolderIsRefused) {
  const fs::path d = test::scratch_dir("datagen_box_other_seed");
  generate_dataset(box_options(d, 1, 1));
  DatagenOptions o = box_options(d, 2, 1);
  o.seed = 12;
  EXPECT_THROW(generate_dataset(o), InputError);
}

TEST_F(Datagen, JacquardExportRoundTripsThroughTheJacquardReader) {
  const fs::path out = test::scratch_dir("datagen_jacquard_reader");
  const JacquardExport r = export_jacquard(box_dataset(), out);
  EXPECT_EQ(r.images, 5U);
  std::size_t total_positives = 0;
  const auto jacquard = dataset::open_dataset("jacquard:" + out.string());
  ASSERT_EQ(jacquard->size(), 5U);
  for (std::size_t i = 0; i < 5; ++i) {
    const dataset::GgtwinImage img = dataset::read_ggtwin_image(box_dataset(), i);
    const dataset::GraspSample s = jacquard->load(i);
    std::vector<dataset::GraspRectangle> positives;
    for (const auto& g : img.grasps)
      if (g.success) positives.push_back(g.rect);
    ASSERT_EQ(s.positives.size(), positives.size()) << "image " << i;
    total_positives += positives.size();
    for (std::size_t k = 0; k < positives.size(); ++k) {
      EXPECT_NEAR(s.positives[k].u_px, positives[k].u_px, 1e-3);
      EXPECT_NEAR(s.positives[k].v_px, positives[k].v_px, 1e-3);
      EXPECT_NEAR(std::remainder(s.positives[k].angle_rad - positives[k].angle_rad, M_PI), 0.0,
                  1e-5);
      EXPECT_NEAR(s.positives[k].opening_px, positives[k].opening_px, 1e-3);
      EXPECT_NEAR(s.positives[k].jaw_px, positives[k].jaw_px, 1e-3);
    }
    ASSERT_EQ(s.depth_m.width, img.depth_m.width);
    ASSERT_EQ(s.depth_m.height, img.depth_m.height);
    for (std::size_t p = 0; p < img.depth_m.depth_m.size(); ++p) {
      const float d = img.depth_m.depth_m[p];
      if (DepthImage::valid(d)) {
        ASSERT_EQ(s.depth_m.depth_m[p], d) << "pixel " << p;
      }
    }
  }
  EXPECT_EQ(r.positives, total_positives);  // one grasps.txt line per positive
}

TEST(DatagenOptions, BadOptionsAreInputErrors) {
  const fs::path d = test::scratch_dir("datagen_bad_options");
  DatagenOptions o = box_options(d, 1, 0);
  EXPECT_THROW(generate_dataset(o), InputError);  // 0 threads
  o = box_options(d, 1, 1);
  o.scene = "sideways";
  EXPECT_THROW(generate_dataset(o), InputError);
  o = box_options(d, 1, 1);
  o.objects = {"none", "household"};
  EXPECT_THROW(generate_dataset(o), InputError);
  o = box_options(d, 1, 1);
  o.renderer = "vulkan";
  EXPECT_THROW(generate_dataset(o), InputError);
  EXPECT_THROW(export_jacquard(d / "no_dataset", d / "out"), InputError);
  EXPECT_FALSE(fs::exists(d / "dataset.json"));
}

TEST(DatagenCli, BadArgumentsExitTwoWithOneLine) {
  const fs::path d = test::scratch_dir("datagen_cli");
  for (const std::string& args : std::vector<std::string>{
           "--images 0 --out " + d.string(), "--objects no_such_set --out " + d.string(),
           "--images 2", "--export png --from " + d.string() + " --out " + d.string(),
           "--images many --out " + d.string()}) {
    const test::ProcessResult r = test::run_ggtwin("datagen " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << ": " << r.output;
  }
}

TEST(DatagenCli, GeneratesAndReportsRates) {
  const fs::path d = test::scratch_dir("datagen_cli_run");
  const test::ProcessResult r = test::run_ggtwin(
      "datagen --out " + (d / "ds").string() +
      " --images 1 --objects procedural --scene clutter --grasps-per-image 6 --seed 3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("grasps labelled"), std::string::npos) << r.output;
  EXPECT_EQ(dataset::read_ggtwin_manifest(d / "ds").count, 1U);
}

}  // namespace
}  // namespace ggtwin::sim::datagen
