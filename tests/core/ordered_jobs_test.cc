// run_jobs_in_order: every job committed once, in job order, whatever the thread count;
// each thread's worker state is its own; the first failure stops the run and surfaces.
#include "ggtwin/ordered_jobs.h"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace ggtwin {
namespace {

// Jobs of uneven length, so later jobs often finish before earlier ones.
int slow_square(std::size_t job) {
  std::this_thread::sleep_for(std::chrono::microseconds((job * 7919) % 13 * 150));
  return static_cast<int>(job * job);
}

TEST(OrderedJobs, EveryJobIsCommittedOnceInJobOrderWhateverTheThreadCount) {
  for (const int threads : {1, 2, 3, 8}) {
    std::vector<std::size_t> order;
    std::vector<int> values;
    run_jobs_in_order<int>(
        40, threads, [] { return [](std::size_t job) { return slow_square(job); }; },
        [&](std::size_t job, int&& v) {
          order.push_back(job);
          values.push_back(v);
        });
    ASSERT_EQ(order.size(), 40u) << threads << " threads";
    for (std::size_t i = 0; i < order.size(); ++i) {
      EXPECT_EQ(order[i], i) << threads << " threads";
      EXPECT_EQ(values[i], static_cast<int>(i * i)) << threads << " threads";
    }
  }
}

TEST(OrderedJobs, EachThreadGetsItsOwnWorker) {
  std::mutex mutex;
  std::set<std::thread::id> worker_threads;
  int workers = 0;
  run_jobs_in_order<std::thread::id>(
      30, 3,
      [&] {
        std::lock_guard lock(mutex);
        ++workers;
        worker_threads.insert(std::this_thread::get_id());
        const auto made_in = std::this_thread::get_id();
        return [made_in](std::size_t job) {
          slow_square(job);
          EXPECT_EQ(std::this_thread::get_id(), made_in);  // a worker stays on its thread
          return made_in;
        };
      },
      [](std::size_t, std::thread::id&&) {});
  EXPECT_EQ(workers, 3);
  EXPECT_EQ(worker_threads.size(), 3u);
}

TEST(OrderedJobs, AFailingJobStopsTheRunAndNothingAtOrAfterItIsCommitted) {
  for (const int threads : {1, 3}) {
    std::vector<std::size_t> committed;
    EXPECT_THROW(run_jobs_in_order<int>(
                     50, threads,
                     [] {
                       return [](std::size_t job) {
                         if (job == 10) throw std::runtime_error("job 10 failed");
                         return slow_square(job);
                       };
                     },
                     [&](std::size_t job, int&&) { committed.push_back(job); }),
                 std::runtime_error);
    // A prefix of the jobs before the failed one (all of them with one thread).
    ASSERT_LE(committed.size(), 10u) << threads << " threads";
    if (threads == 1) {
      EXPECT_EQ(committed.size(), 10u);
    }
    for (std::size_t i = 0; i < committed.size(); ++i) EXPECT_EQ(committed[i], i);
  }
}

TEST(OrderedJobs, AFailingCommitStopsTheRun) {
  std::size_t commits = 0;
  EXPECT_THROW(run_jobs_in_order<int>(
                   100, 2, [] { return [](std::size_t job) { return slow_square(job); }; },
                   [&](std::size_t job, int&&) {
                     ++commits;
                     if (job == 4) throw std::runtime_error("disk full");
                   }),
               std::runtime_error);
  EXPECT_EQ(commits, 5u);
}

TEST(OrderedJobs, NoJobsIsNoWork) {
  int made = 0;
  run_jobs_in_order<int>(
      0, 4,
      [&] {
        ++made;
        return [](std::size_t) { return 0; };
      },
      [](std::size_t, int&&) { FAIL(); });
  EXPECT_LE(made, 1);
}

}  // namespace
}  // namespace ggtwin
