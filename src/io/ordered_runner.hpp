#pragma once
// Runs independent tasks on a pool of threads and hands their results back in task order, on the
// calling thread, through a bounded reorder buffer: at most `window` results are held at once, so
// memory does not grow with the number of tasks. Threads live here, in io, not in the core
// (DESIGN.md): the core's sample function is pure and the order of delivery makes the outputs
// independent of the number of threads.
#include <atomic>
#include <cstddef>
#include <functional>

#include "core/analysis/montecarlo.hpp"

namespace reentry::io {

struct ordered_run_settings {
  unsigned threads = 0;                     // 0: std::thread::hardware_concurrency()
  std::size_t window = 0;                   // results held at most; 0: 64 per thread
  const std::atomic<bool>* stop = nullptr;  // when it turns true no new task starts
};

// compute(k) for k = 0, 1, ..., count - 1; consume(result) in increasing k, on the calling thread
// (so MPI calls may be made from consume), which also computes: `threads` counts it (threads - 1
// helpers are started; with one thread, none). When *stop turns true, tasks already started
// finish and are consumed, no new one starts: what is consumed is always the prefix 0..n-1 of
// every task started, and n is returned. An exception thrown by compute or consume stops the run
// and is rethrown here after every thread has joined.
std::size_t run_ordered(std::size_t count,
                        const std::function<analysis::sample_result(std::size_t)>& compute,
                        const std::function<void(analysis::sample_result&&)>& consume,
                        const ordered_run_settings& settings);

unsigned resolve_threads(unsigned threads);

}  // namespace reentry::io
