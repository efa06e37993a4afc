#include "loci/parallel.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "geometry/check.hpp"

namespace pmloci::loci {

unsigned resolve_threads(unsigned requested) {
  if (requested != 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

ParallelOutcome parallel_for(std::size_t first, std::size_t last,
                             const std::function<void(std::size_t)>& body,
                             const ParallelOptions& options) {
  PMLOCI_CHECK_ARG(first <= last, "first must be <= last, got [" << first << ", " << last << ")");
  const std::size_t total = last - first;
  ParallelOutcome outcome;
  if (total == 0) return outcome;
  const std::size_t workers =
      std::min<std::size_t>(resolve_threads(options.threads), total);
  std::atomic<std::size_t> next{first};
  std::atomic<std::size_t> completed{0};
  std::atomic<bool> failed{false};
  std::atomic<bool> cancelled{false};
  std::mutex mutex;
  std::exception_ptr error;
  auto work = [&] {
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
        cancelled.store(true);
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= last) return;
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed.store(true);
        return;
      }
      const std::size_t done = completed.fetch_add(1) + 1;
      if (options.progress) {
        std::lock_guard<std::mutex> lock(mutex);
        options.progress(done, total);
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (std::size_t w = 1; w < workers; ++w) {
    try {
      std::thread t = options.start_thread ? options.start_thread(work) : std::thread(work);
      if (!t.joinable()) break;
      pool.push_back(std::move(t));
    } catch (...) {
      break;  // no more threads: the ones started and this one do the work
    }
  }
  outcome.threads = pool.size() + 1;
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  outcome.completed = completed.load();
  outcome.cancelled = cancelled.load() && outcome.completed < total;
  return outcome;
}

}  // namespace pmloci::loci
