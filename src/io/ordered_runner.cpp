#include "io/ordered_runner.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace reentry::io {

unsigned resolve_threads(unsigned threads) {
  if (threads > 0)
    return threads;
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? n : 1;
}

namespace {

// One thread: compute and consume alternate on the caller, with no pool and no locking, so that
// the one-thread figure a speed-up is measured against carries no synchronization cost.
std::size_t run_inline(std::size_t count,
                       const std::function<analysis::sample_result(std::size_t)>& compute,
                       const std::function<void(analysis::sample_result&&)>& consume,
                       const std::atomic<bool>* stop) {
  std::size_t k = 0;
  for (; k < count && !(stop != nullptr && stop->load()); ++k)
    consume(compute(k));
  return k;
}

}  // namespace

// The calling thread is one of the `threads` workers and the only consumer: between its own
// tasks it consumes, in order, whatever the helper threads have finished, and it sleeps only
// when it has no task left to take and the next result is not ready. So no thread is ever woken
// per result (on this VM each wake-up is a system call of several microseconds, and a third
// thread beside two workers on two cores took 10-15% of the throughput).
std::size_t run_ordered(std::size_t count,
                        const std::function<analysis::sample_result(std::size_t)>& compute,
                        const std::function<void(analysis::sample_result&&)>& consume,
                        const ordered_run_settings& settings) {
  const unsigned threads = resolve_threads(settings.threads);
  if (threads == 1)
    return run_inline(count, compute, consume, settings.stop);
  const std::size_t window = settings.window > 0 ? settings.window : 64 * std::size_t{threads};
  std::vector<std::optional<analysis::sample_result>> slots(window);
  std::mutex m;
  std::condition_variable work_cv;    // helpers waiting for room in the window
  std::condition_variable result_cv;  // the caller waiting for the next result
  std::size_t next_task = 0;
  std::size_t consumed = 0;
  std::size_t ready = 0;  // results ready in order from `consumed` on
  unsigned helpers_running = threads - 1;
  unsigned helpers_waiting = 0;
  bool caller_waiting = false;
  std::exception_ptr error;

  // All with m held.
  const auto stopped = [&] {
    return error != nullptr || (settings.stop != nullptr && settings.stop->load());
  };
  const auto no_task_left = [&] { return stopped() || next_task >= count; };
  const auto window_full = [&] { return next_task >= consumed + window; };
  const auto fail = [&](std::exception_ptr e) {
    if (!error)
      error = std::move(e);
  };
  const auto store = [&](std::size_t k, analysis::sample_result&& r) {
    slots[k % window] = std::move(r);
    // Only up to the last task started: beyond it the ring wraps onto results held.
    while (consumed + ready < next_task && slots[(consumed + ready) % window].has_value())
      ++ready;
  };
  // Takes the next task (the caller has checked there is one and room for it), computes it with
  // m released and stores its result, or the error; m is held again on return.
  const auto run_next = [&](std::unique_lock<std::mutex>& lock) {
    const std::size_t k = next_task++;
    lock.unlock();
    try {
      analysis::sample_result r = compute(k);
      lock.lock();
      store(k, std::move(r));
    } catch (...) {
      lock.lock();
      fail(std::current_exception());
    }
  };

  const auto helper = [&] {
    std::unique_lock lock(m);
    while (!no_task_left()) {
      if (window_full()) {
        // A short timeout so that a stop request is seen by a waiting helper.
        ++helpers_waiting;
        work_cv.wait_for(lock, std::chrono::milliseconds(50));
        --helpers_waiting;
        continue;
      }
      run_next(lock);
      if (caller_waiting)
        result_cv.notify_one();
    }
    --helpers_running;
    if (caller_waiting)
      result_cv.notify_one();
  };

  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 0; t + 1 < threads; ++t)
    pool.emplace_back(helper);

  std::vector<analysis::sample_result> taken;
  std::unique_lock lock(m);
  while (consumed < count) {
    if (ready > 0) {
      for (std::size_t i = 0; i < ready; ++i) {
        auto& slot = slots[(consumed + i) % window];
        taken.push_back(std::move(*slot));
        slot.reset();
      }
      lock.unlock();
      std::size_t done = 0;
      try {
        for (analysis::sample_result& r : taken) {
          consume(std::move(r));
          ++done;
        }
      } catch (...) {
        lock.lock();
        fail(std::current_exception());
        consumed += done;
        ready -= taken.size();  // the rest is dropped: the run stops here
        taken.clear();
        break;
      }
      lock.lock();
      consumed += done;
      ready -= done;
      taken.clear();
      if (helpers_waiting > 0)
        work_cv.notify_all();
      continue;
    }
    if (!no_task_left() && !window_full()) {
      run_next(lock);
      continue;
    }
    if (helpers_running == 0)
      break;  // stopped, and every task started has been consumed
    caller_waiting = true;
    result_cv.wait(lock, [&] { return ready > 0 || helpers_running == 0; });
    caller_waiting = false;
  }
  const std::size_t result = consumed;
  lock.unlock();
  work_cv.notify_all();
  for (std::thread& t : pool)
    t.join();
  if (error)
    std::rethrow_exception(error);
  return result;
}

}  // namespace reentry::io
