// Tests of loci::parallel_for (parallel.hpp) when worker threads cannot be created: the loop
// runs on the threads that did start (at least the caller) with the same result. Oracle: the
// sequential loop (every index computed exactly once, each writing its own slot).

#include "loci/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <system_error>
#include <thread>
#include <vector>

namespace pmloci::loci {
namespace {

std::vector<double> squares(const ParallelOptions& options, ParallelOutcome* outcome) {
  std::vector<double> out(1000, -1.0);
  *outcome = parallel_for(0, out.size(),
                          [&](std::size_t i) { out[i] = std::sqrt(static_cast<double>(i)); },
                          options);
  return out;
}

TEST(Parallel, ThreadCreationFailureFallsBackToFewerThreads) {
  ParallelOptions sequential;
  sequential.threads = 1;
  ParallelOutcome reference_outcome;
  const std::vector<double> reference = squares(sequential, &reference_outcome);
  EXPECT_EQ(reference_outcome.threads, 1u);

  // The system refuses every thread (pids limit): the caller does all the work.
  ParallelOptions none;
  none.threads = 4;
  none.start_thread = [](std::function<void()>) -> std::thread {
    throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again),
                            "thread creation refused");
  };
  ParallelOutcome outcome;
  EXPECT_EQ(squares(none, &outcome), reference);
  EXPECT_EQ(outcome.threads, 1u);
  EXPECT_EQ(outcome.completed, reference.size());

  // The second worker cannot be created: 2 threads (caller + the first worker).
  std::atomic<int> started{0};
  ParallelOptions some;
  some.threads = 4;
  some.start_thread = [&started](std::function<void()> work) -> std::thread {
    if (started.fetch_add(1) >= 1) {
      throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again),
                              "thread creation refused");
    }
    return std::thread(std::move(work));
  };
  EXPECT_EQ(squares(some, &outcome), reference);
  EXPECT_EQ(outcome.threads, 2u);
  EXPECT_EQ(outcome.completed, reference.size());
}

}  // namespace
}  // namespace pmloci::loci
