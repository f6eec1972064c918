// Jobs run on several threads, their results handed on in job order: what a run writes
// is then the same whatever the thread count (the same seed gives the same file).
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace ggtwin {

// Runs jobs 0 .. count-1 on `threads` threads, the caller's among them. make_worker()
// is called once in each thread and returns that thread's job function (so a thread can
// keep state, e.g. its own physics world): Result work(std::size_t job). commit(job,
// Result&&) is called for every job in job order, one call at a time, as soon as the jobs
// before it are committed, on whichever thread is free. The first exception from a job or
// a commit stops the run and is rethrown once every thread has stopped: what was
// committed is jobs 0 .. k-1 for some k, never a job at or after the one that failed.
template <class Result, class MakeWorker, class Commit>
void run_jobs_in_order(std::size_t count, int threads, MakeWorker make_worker, Commit commit) {
  std::mutex mutex;  // everything below but `next` and `stop`
  std::map<std::size_t, Result> done;
  std::size_t next_commit = 0;
  bool committing = false;
  std::exception_ptr error;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};

  const auto body = [&] {
    try {
      auto work = make_worker();
      for (std::size_t job = next++; job < count && !stop; job = next++) {
        Result result = work(job);
        std::unique_lock lock(mutex);
        done.emplace(job, std::move(result));
        if (committing) continue;  // the committing thread will find it
        committing = true;
        for (auto it = done.find(next_commit); it != done.end() && !stop;
             it = done.find(next_commit)) {
          Result ready = std::move(it->second);
          done.erase(it);
          const std::size_t at = next_commit++;
          lock.unlock();
          try {
            commit(at, std::move(ready));
          } catch (...) {
            lock.lock();
            committing = false;
            stop = true;  // before the lock is let go: no other thread commits after it
            throw;
          }
          lock.lock();
        }
        committing = false;
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };

  const std::size_t helpers =
      threads > 1 && count > 1 ? std::min<std::size_t>(static_cast<std::size_t>(threads), count) - 1
                               : 0;
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(body);
  body();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ggtwin
