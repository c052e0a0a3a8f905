// SPDX-License-Identifier: BSD-3-Clause
// The MPI runner: rank 0 hands out job indices and writes the file; every other rank asks for a job, runs it,
// sends its line back and so asks for the next. A campaign thus ends at the pace of its slowest job, not of its
// slowest rank. Every rank parses the campaign itself (a shared file system, as on any cluster); rank 0 checks
// that all expanded the same number of jobs.
#include <chrono>
#include <memory>
#include <optional>
#include <cstdlib>
#include <string>
#include <thread>

#include "mrs/campaign/run.hpp"
#include "mrs/core/error.hpp"
#include "runner_detail.hpp"

#if defined(MRS_WITH_MPI)
#include <mpi.h>
#endif

namespace mrs::campaign {

bool mpi_built() {
#if defined(MRS_WITH_MPI)
  return true;
#else
  return false;
#endif
}

std::size_t mpi_launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    if (const char* v = std::getenv(name); v != nullptr && *v != '\0') return static_cast<std::size_t>(std::atoll(v));
  }
  // Slurm's srun (with --mpi=pmix) sets SLURM_NTASKS only together with the PMI variables above.
  return 0;
}

std::string mpi_instructions() {
  return "this mrs was built without MPI: install OpenMPI (apt-get install libopenmpi-dev openmpi-bin, or "
         "scripts/install-deps.sh) and rebuild (cmake -DMRS_WITH_MPI=ON, the default when OpenMPI is found); "
         "without mpirun, `mrs sweep --jobs N` uses this machine's cores";
}

#if !defined(MRS_WITH_MPI)

RunSummary run_campaign_mpi(const Campaign&, const RunOptions&) { throw InputError("sweep", "", mpi_instructions()); }

#else

namespace {

constexpr int kTagRequest = 1;  // worker -> 0: empty, "give me a job"
constexpr int kTagResult = 2;   // worker -> 0: a result line (and so a request for the next job)
constexpr int kTagJob = 3;      // 0 -> worker: a job index, or -1 for "no more jobs"

void send_index(long long index, int rank) { MPI_Send(&index, 1, MPI_LONG_LONG, rank, kTagJob, MPI_COMM_WORLD); }

struct Finalizer {
  ~Finalizer() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized == 0) MPI_Finalize();
  }
};

}  // namespace

RunSummary run_campaign_mpi(const Campaign& campaign, const RunOptions& options) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0) MPI_Init(nullptr, nullptr);
  Finalizer finalizer;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) return run_campaign(campaign, options);

  // Rank 0 opens the file first; if that fails, every rank must hear it before anyone waits for messages.
  const auto begin = std::chrono::steady_clock::now();
  std::unique_ptr<detail::ResultsFile> file;
  std::vector<std::size_t> order;
  RunSummary summary;
  summary.total = campaign.jobs.size();
  summary.workers = static_cast<std::size_t>(size - 1);
  summary.mpi = true;
  std::string failure;
  std::optional<InputError> open_error;
  if (rank == 0) {
    try {
      file = std::make_unique<detail::ResultsFile>(options.output, options.resume, campaign.source);
      order = detail::pending_jobs(campaign, options, summary.skipped);
    } catch (const InputError& e) {
      failure = e.what();
      open_error = e;
    }
  }
  long long jobs_here = static_cast<long long>(campaign.jobs.size());
  std::vector<long long> jobs_all(static_cast<std::size_t>(size));
  MPI_Gather(&jobs_here, 1, MPI_LONG_LONG, jobs_all.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (rank == 0 && failure.empty()) {
    for (int r = 1; r < size; ++r)
      if (jobs_all[static_cast<std::size_t>(r)] != jobs_here)
        failure = "rank " + std::to_string(r) + " expanded " + std::to_string(jobs_all[static_cast<std::size_t>(r)]) +
                  " jobs, rank 0 " + std::to_string(jobs_here) + ": do all ranks read the same campaign file?";
  }
  int ok = failure.empty() ? 1 : 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (ok == 0) {
    if (rank == 0) {
      if (open_error) throw *open_error;  // rank 0's message as it was (file: position: message)
      throw InputError("sweep", "", failure);
    }
    summary.writer = false;
    return summary;
  }

  if (rank != 0) {
    summary.writer = false;
    const JobContext context{detail::failures_dir(options)};
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
    for (;;) {
      long long index = -1;
      MPI_Recv(&index, 1, MPI_LONG_LONG, 0, kTagJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index < 0) break;
      const std::string line = run_job(campaign, campaign.jobs[static_cast<std::size_t>(index)], context);
      MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
      ++summary.ran;
    }
    return summary;
  }

  // Rank 0: poll with short sleeps rather than a blocking receive, which OpenMPI implements as a busy loop that
  // would take a core from the workers.
  std::size_t next = 0, stopped = 0;
  std::exception_ptr write_error;
  while (stopped < static_cast<std::size_t>(size - 1)) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string line(static_cast<std::size_t>(count), '\0');
    MPI_Recv(line.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kTagResult && !write_error) {
      try {
        file->append(line);
      } catch (...) {
        write_error = std::current_exception();
        next = order.size();  // hand out nothing more
      }
      ++summary.ran;
      if (!detail::line_ok(line)) ++summary.failed;
      if (options.on_progress) {
        options.on_progress({summary.ran, order.size(),
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count()});
      }
    }
    if (next < order.size()) {
      send_index(static_cast<long long>(order[next++]), status.MPI_SOURCE);
    } else {
      send_index(-1, status.MPI_SOURCE);
      ++stopped;
    }
  }
  if (write_error) std::rethrow_exception(write_error);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return summary;
}

#endif

}  // namespace mrs::campaign
