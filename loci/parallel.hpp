#pragma once
/// \file parallel.hpp
/// A deterministic parallel-for over an index range, with a progress callback and a cancellation
/// flag. Every index is computed by exactly one call of the body, which must write only to the
/// slot of its own index; the result therefore does not depend on the number of threads or on
/// the order in which the indices are taken. Used by the design sweeps (design_sweep.hpp).

#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>

namespace pmloci::loci {

/// How to run a parallel loop.
struct ParallelOptions {
  /// Number of worker threads; 0 = std::thread::hardware_concurrency() (at least 1).
  unsigned threads = 0;
  /// Called after every completed index with (completed, total), serialised by a mutex (never
  /// concurrently), from whichever thread completed the index. May be empty.
  std::function<void(std::size_t completed, std::size_t total)> progress;
  /// When non-null and set to true, the workers stop taking new indices; indices already started
  /// are finished. May be set from another thread or from a signal handler.
  const std::atomic<bool>* cancel = nullptr;
  /// Starts one worker thread running its argument; empty: std::thread. When starting a worker
  /// fails (it throws, e.g. std::system_error from a pids limit, `ulimit -u` or an address-space
  /// limit), the loop runs on the workers already started and the calling thread, which always
  /// takes part: fewer threads, same result. Tests inject failures here.
  std::function<std::thread(std::function<void()>)> start_thread;
};

/// Outcome of parallel_for().
struct ParallelOutcome {
  std::size_t completed = 0;  ///< number of indices whose body returned
  bool cancelled = false;     ///< true if the cancellation flag stopped the loop early
  std::size_t threads = 0;    ///< threads that ran the loop (the caller's included)
};

/// Calls body(i) for every i in [first, last), on options.threads threads taking indices one at
/// a time from a shared counter (dynamic scheduling, for unequal costs).
/// If a body throws, the loop stops taking indices and the first exception is rethrown after all
/// workers have joined. @throws std::invalid_argument if first > last.
ParallelOutcome parallel_for(std::size_t first, std::size_t last,
                             const std::function<void(std::size_t)>& body,
                             const ParallelOptions& options);

/// The number of worker threads parallel_for() uses for `requested` (0 = all cores).
unsigned resolve_threads(unsigned requested);

}  // namespace pmloci::loci
