#include "io/parallel_for.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace reentry::io {

std::size_t thread_count(std::size_t requested) {
  if (requested > 0)
    return requested;
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

std::size_t parallel_for(std::size_t n, const std::function<void(std::size_t)>& fn,
                         const parallel_options& options) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex mutex;  // guards first_error and the progress calls

  const auto stopped = [&] { return failed.load() || (options.stop && options.stop->load()); };
  const auto work = [&] {
    while (!stopped()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n)
        return;
      try {
        fn(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first_error)
          first_error = std::current_exception();
        failed = true;
        return;
      }
      const std::size_t finished = done.fetch_add(1) + 1;
      if (options.progress) {
        const std::lock_guard lock(mutex);
        options.progress(finished, n);
      }
    }
  };

  const std::size_t threads = std::min(thread_count(options.threads), std::max<std::size_t>(n, 1));
  if (threads <= 1) {
    work();
  } else {
    // The calling thread is one of them (one thread fewer to start and to wait for).
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (std::size_t t = 0; t + 1 < threads; ++t)
      pool.emplace_back(work);
    work();
    for (auto& t : pool)
      t.join();
  }
  if (first_error)
    std::rethrow_exception(first_error);
  return done.load();
}

analysis::index_executor thread_executor(std::size_t threads) {
  return [threads](std::size_t n, const analysis::index_function& fn) {
    parallel_for(n, fn, {.threads = threads});
  };
}

}  // namespace reentry::io
