// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Running a campaign: one job into one JSON result line, a results file that an interrupted run resumes, and
/// two runners over the same jobs and the same line format: worker threads on this machine, and MPI ranks
/// (rank 0 hands out job indices and writes the file; workers ask for the next job when they finish one).
///
/// A result line (one JSON object, keys in this order):
///   {"id": ..., "kind": ..., "params": {...}, "status": "ok" | "error" | "disagree", "answer": ...,
///    "counters": {...}, "measured": {"seconds": s, "peak_rss_kib": k}}
/// `measured` holds the only fields that depend on the machine, the load or the number of workers (wall time
/// of the job, and the process' peak resident memory when the job finished: an upper bound of the job's own
/// when several run at once). Everything else is a function of the job's parameters alone: without a
/// `time_limit` parameter no limit is a clock, so the line set minus `measured` is the same whatever the
/// number of threads or ranks (tested).

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mrs/campaign/campaign.hpp"

namespace mrs::campaign {

/// Where a job may write files (an oracle's failing case as a reproducible design pair).
struct JobContext {
  std::string failures_dir;  ///< created on first use; empty: failing cases are only counted
};

/// Runs one job and returns its result line (without the newline). Never throws for a job's own failure: an
/// input error or an exception inside the job becomes `"status": "error"` with the message in "error".
[[nodiscard]] std::string run_job(const Campaign& campaign, const Job& job, const JobContext& context);

/// The line with its `measured` member removed, for comparing runs. Throws mrs::InputError if it is not JSON.
[[nodiscard]] std::string without_measured(const std::string& line);

/// Progress after each finished job.
struct Progress {
  std::size_t done = 0;   ///< jobs finished in this run
  std::size_t total = 0;  ///< jobs this run has to do (after --resume skipped some)
  double seconds = 0;     ///< since this run started
};

struct RunOptions {
  std::string output;        ///< results file (JSON lines), `-` for standard output
  std::size_t jobs = 0;      ///< worker threads; 0: every core (std::thread::hardware_concurrency)
  bool resume = false;       ///< keep the lines already in `output` and skip their ids
  std::string failures_dir;  ///< empty: `output` + ".failures"
  std::function<void(const Progress&)> on_progress;  ///< called under the writer's lock; may be empty
};

struct RunSummary {
  std::size_t total = 0;    ///< jobs in the campaign
  std::size_t skipped = 0;  ///< already in the file (--resume)
  std::size_t ran = 0;      ///< run now
  std::size_t failed = 0;   ///< of those, lines whose status is not "ok"
  std::size_t workers = 0;  ///< threads, or MPI worker ranks
  double seconds = 0;
  bool writer = true;  ///< false on MPI ranks other than 0 (they write nothing and print nothing)
  bool mpi = false;    ///< true when MPI ranks ran the jobs (false: threads, also for one MPI rank)
};

/// The ids already in a results file, from its complete lines (a last line without its newline, the trace of a
/// crash, is dropped: `truncate` cuts it off the file). A missing file has none. Throws mrs::InputError naming
/// the file and line for a complete line that is not a result line.
[[nodiscard]] std::vector<std::string> completed_ids(const std::string& path, bool truncate);

/// Runs the jobs not yet in the file on `options.jobs` threads, largest weight first; each line is appended with
/// one write(2) as its job finishes, so a crash loses only running jobs and never leaves a half line behind a
/// complete one. Without --resume an existing non-empty regular file is refused (InputError), as is an output
/// that is the campaign file itself; a device or FIFO is written in place.
RunSummary run_campaign(const Campaign& campaign, const RunOptions& options);

/// Whether this build has MPI (CMake option MRS_WITH_MPI).
[[nodiscard]] bool mpi_built();
/// The world size that the environment of mpirun/srun announces (OMPI_COMM_WORLD_SIZE, PMI_SIZE,
/// PMIX_SIZE?), 0 when not started by an MPI launcher.
[[nodiscard]] std::size_t mpi_launcher_size();
/// How to get an MPI build, for messages.
[[nodiscard]] std::string mpi_instructions();

/// Runs the campaign across MPI ranks (MPI_Init and MPI_Finalize inside). With one rank it runs the thread
/// runner. Throws mrs::InputError (source "sweep") with mpi_instructions() when MPI is not built.
RunSummary run_campaign_mpi(const Campaign& campaign, const RunOptions& options);

}  // namespace mrs::campaign
