// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the thread runner and the MPI runner.
#include <string>
#include <vector>

#include "mrs/campaign/run.hpp"

namespace mrs::campaign::detail {

/// The results file, opened for appending and, when it is a regular file, locked (flock) for as long as
/// the object lives: a second writer is refused with the holder's pid (see run_campaign for what else is refused).
class ResultsFile {
 public:
  ResultsFile(const std::string& path, bool resume, const std::string& campaign_source);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;
  /// Appends `line` and a newline with one write(2) (retried only on a short write); a regular file that cannot
  /// take the whole line is cut back to where it was.
  void append(const std::string& line);

 private:
  void lock_or_refuse();
  std::string path_;
  int fd_ = -1;
  bool owned_ = false;
  bool regular_ = false;
};

/// Indices of the jobs still to run, largest weight first; `skipped` counts those already in the file.
std::vector<std::size_t> pending_jobs(const Campaign& campaign, const RunOptions& options, std::size_t& skipped);
std::string failures_dir(const RunOptions& options);
bool line_ok(const std::string& line);

}  // namespace mrs::campaign::detail
