/// \file mpi_sweep_main.cpp
/// `mpirun -np N pmloci-mpi sweep MECH.json ...`: the design sweep of `pmloci sweep`
/// (loci/design_sweep.hpp) distributed over MPI processes, with the same options and the same
/// output. The flattened grid (or its --range) is cut into N contiguous blocks; rank k evaluates
/// block k on its own cores; rank 0 gathers the entries (doubles sent bit for bit), merges them
/// with loci::merge_sweeps and alone writes the output file and the summary. Every grid point is
/// computed by the same code whatever the process, so the file is byte-identical to the one of
/// `pmloci sweep` with the same options. A cancellation (SIGINT, forwarded by mpirun) on any rank
/// cancels the whole run and nothing is written. Built only when MPI is found (PMLOCI_WITH_MPI).

#include <mpi.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "loci/design_sweep.hpp"

namespace {

namespace loci = pmloci::loci;

// index, alpha1, alpha2, r, phi_av, volume, computed, emptiness, search_boxes, det_j_reference
constexpr std::size_t kFixedFields = 10;
constexpr std::size_t kStride = kFixedFields + loci::kConstraintKinds + 1;

std::vector<double> pack(const loci::SweepResult& part) {
  std::vector<double> out;
  out.reserve(part.entries.size() * kStride);
  for (const loci::SweepEntry& e : part.entries) {
    out.insert(out.end(), {static_cast<double>(e.index), e.alpha1, e.alpha2, e.r, e.phi_av,
                           e.volume, e.computed ? 1.0 : 0.0, static_cast<double>(e.emptiness),
                           static_cast<double>(e.search_boxes), static_cast<double>(e.det_j_reference)});
    for (int c : e.active_counts) out.push_back(static_cast<double>(c));
  }
  return out;
}

loci::SweepResult unpack(const double* data, std::size_t count, std::size_t first,
                         std::size_t total) {
  loci::SweepResult part;
  part.first = first;
  part.last = first + count;
  part.total = total;
  for (std::size_t k = 0; k < count; ++k) {
    const double* d = data + k * kStride;
    loci::SweepEntry e;
    e.index = static_cast<std::size_t>(d[0]);
    e.alpha1 = d[1];
    e.alpha2 = d[2];
    e.r = d[3];
    e.phi_av = d[4];
    e.volume = d[5];
    e.computed = d[6] != 0.0;
    e.emptiness = static_cast<loci::EmptinessStatus>(static_cast<int>(d[7]));
    e.search_boxes = static_cast<std::int64_t>(d[8]);
    e.det_j_reference = static_cast<loci::DetJDecision::Status>(static_cast<int>(d[9]));
    for (std::size_t c = 0; c < e.active_counts.size(); ++c) {
      e.active_counts[c] = static_cast<int>(d[kFixedFields + c]);
    }
    if (e.computed) ++part.completed;
    part.entries.push_back(e);
  }
  return part;
}

/// Evaluates [first, last) over all ranks of MPI_COMM_WORLD; the merged result on rank 0, an
/// empty (but equally cancelled or not) result on the other ranks.
loci::SweepResult evaluate_distributed(const loci::SweepSpec& spec, std::size_t first,
                                       std::size_t last, const loci::ParallelOptions& options) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::size_t n = last - first;
  const auto block_begin = [&](int k) {
    return first + n * static_cast<std::size_t>(k) / static_cast<std::size_t>(size);
  };
  // Every rank reaches the collectives below, even when its block fails, so that no rank waits
  // forever; a failure on any rank is then reported by all.
  loci::SweepResult part;
  std::string failure;
  try {
    part = loci::evaluate_sweep(spec, block_begin(rank), block_begin(rank + 1), options);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  int flags[2] = {part.cancelled ? 1 : 0, failure.empty() ? 0 : 1}, any[2] = {0, 0};
  MPI_Allreduce(flags, any, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (any[1] != 0) {
    throw std::runtime_error(failure.empty() ? "the sweep failed on another MPI process" : failure);
  }
  const int any_cancelled = any[0];

  const std::vector<double> mine = pack(part);
  const int my_count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size)), displs(static_cast<std::size_t>(size));
  MPI_Gather(&my_count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  if (rank == 0) {
    int offset = 0;
    for (int k = 0; k < size; ++k) {
      displs[static_cast<std::size_t>(k)] = offset;
      offset += counts[static_cast<std::size_t>(k)];
    }
    all.resize(static_cast<std::size_t>(offset));
  }
  MPI_Gatherv(mine.data(), my_count, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
              MPI_DOUBLE, 0, MPI_COMM_WORLD);

  loci::SweepResult result;
  if (rank == 0) {
    std::vector<loci::SweepResult> parts;
    for (int k = 0; k < size; ++k) {
      const auto entries = static_cast<std::size_t>(counts[static_cast<std::size_t>(k)]) / kStride;
      parts.push_back(unpack(all.data() + displs[static_cast<std::size_t>(k)], entries,
                             block_begin(k), part.total));
    }
    result = loci::merge_sweeps(std::move(parts));
  } else {
    result.first = first;
    result.last = last;
    result.total = part.total;
  }
  result.cancelled = any_cancelled != 0;
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int code = 0;
  {
    CLI::App app{"pmloci-mpi " PMLOCI_VERSION
                 ": the design sweep of `pmloci sweep` distributed over MPI processes "
                 "(mpirun -np N pmloci-mpi sweep ...); same options, same output file",
                 "pmloci-mpi"};
    app.set_version_flag("--version", pmloci::cli::version_text());
    app.require_subcommand(1);
    pmloci::cli::SweepBackend backend;
    backend.evaluate = evaluate_distributed;
    backend.writes_output = rank == 0;
    pmloci::cli::add_sweep_command(app, backend);
    code = pmloci::cli::run_app(app, argc, argv, "pmloci-mpi");
  }
  // Ranks agree on the exit code (the worst one): bad input is seen by every rank alike.
  int worst = 0;
  MPI_Allreduce(&code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}
