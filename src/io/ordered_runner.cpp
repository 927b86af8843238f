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

// The consumer is woken once a run of this many results is ready in order (or the run ends),
// not at each result: on a virtual machine every wake-up is a system call of several
// microseconds, which is a few percent of a sample.
constexpr std::size_t wake_batch = 16;

}  // namespace

std::size_t run_ordered(std::size_t count,
                        const std::function<analysis::sample_result(std::size_t)>& compute,
                        const std::function<void(analysis::sample_result&&)>& consume,
                        const ordered_run_settings& settings) {
  const unsigned threads = resolve_threads(settings.threads);
  if (threads == 1)
    return run_inline(count, compute, consume, settings.stop);
  const std::size_t window = settings.window > 0 ? settings.window : 64 * std::size_t{threads};
  const std::size_t batch = std::min(wake_batch, std::max<std::size_t>(1, window / 4));
  std::vector<std::optional<analysis::sample_result>> slots(window);
  std::mutex m;
  std::condition_variable work_cv;
  std::condition_variable result_cv;
  std::size_t next_task = 0;
  std::size_t consumed = 0;
  std::size_t ready = 0;  // results ready in order from `consumed` on
  unsigned running = threads;
  std::exception_ptr error;

  const auto stopped = [&] {  // with m held
    return error != nullptr || (settings.stop != nullptr && settings.stop->load());
  };
  // With m held: whether the consumer has enough to do to be worth waking. After a stop the
  // tasks still running deliver one by one, and the consumer sleeps until each arrives.
  const auto worth_consuming = [&] {
    return ready >= std::min(batch, count - consumed) || running == 0 || (ready > 0 && stopped());
  };
  const auto worker = [&] {
    while (true) {
      std::size_t k = 0;
      {
        std::unique_lock lock(m);
        // A short timeout so a stop request is seen by an idle worker.
        while (!(stopped() || next_task >= count || next_task < consumed + window))
          work_cv.wait_for(lock, std::chrono::milliseconds(50));
        if (stopped() || next_task >= count)
          break;
        k = next_task++;
      }
      try {
        analysis::sample_result r = compute(k);
        bool wake = false;
        {
          std::lock_guard lock(m);
          slots[k % window] = std::move(r);
          // Only up to the last task started: beyond it the ring wraps onto results held.
          while (consumed + ready < next_task && slots[(consumed + ready) % window].has_value())
            ++ready;
          wake = worth_consuming();
        }
        if (wake)
          result_cv.notify_one();
      } catch (...) {
        std::lock_guard lock(m);
        if (!error)
          error = std::current_exception();
        break;
      }
    }
    {
      std::lock_guard lock(m);
      --running;
    }
    result_cv.notify_all();
    work_cv.notify_all();
  };

  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back(worker);

  try {
    std::vector<analysis::sample_result> taken;
    taken.reserve(batch);
    while (consumed < count) {
      {
        std::unique_lock lock(m);
        result_cv.wait(lock, worth_consuming);
        if (ready == 0 && running == 0)
          break;  // every worker has stopped and this task was never started
        // Take what is ready; after a stop, whatever started still arrives (running > 0).
        for (std::size_t i = 0; i < ready; ++i) {
          auto& slot = slots[(consumed + i) % window];
          taken.push_back(std::move(*slot));
          slot.reset();
        }
      }
      for (analysis::sample_result& r : taken) {
        consume(std::move(r));
        std::lock_guard lock(m);
        ++consumed;
        --ready;
      }
      taken.clear();
      work_cv.notify_all();
    }
  } catch (...) {
    std::lock_guard lock(m);
    if (!error)
      error = std::current_exception();
  }
  work_cv.notify_all();
  for (std::thread& t : pool)
    t.join();
  if (error)
    std::rethrow_exception(error);
  return consumed;
}

}  // namespace reentry::io
