// SPDX-License-Identifier: BSD-3-Clause
// The results file and the thread runner. One line is one write(2) on a descriptor opened with O_APPEND, so lines
// never interleave and a killed process leaves at most its unfinished jobs missing (never half a line after a
// complete one; a torn last line from a power cut is cut off by --resume).
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "mrs/campaign/run.hpp"
#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "runner_detail.hpp"

namespace mrs::campaign {

std::vector<std::string> completed_ids(const std::string& path, bool truncate) {
  std::vector<std::string> ids;
  struct stat st {};
  if (path == "-" || ::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return ids;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot read the results file: ") + std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  std::size_t at = 0, line = 0;
  while (at < complete) {
    const std::size_t end = text.find('\n', at);
    ++line;
    const std::string_view l(text.data() + at, end - at);
    at = end + 1;
    if (l.empty()) continue;
    const auto j = nlohmann::json::parse(l, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("id") || !j.at("id").is_string())
      throw InputError(path, "line " + std::to_string(line), "expected a result line with an \"id\" (a JSON object)");
    ids.push_back(j.at("id").get<std::string>());
  }
  // Cut only once every complete line was accepted: a refused --resume leaves the file as it was.
  if (complete < text.size() && truncate) {
    if (::truncate(path.c_str(), static_cast<off_t>(complete)) != 0)
      throw InputError(path, "", std::string("cannot cut off the unfinished last line: ") + std::strerror(errno));
  }
  return ids;
}

namespace detail {
namespace {

// The pid holding a flock(2) lock on the file open at `fd`, from /proc/locks (Linux); nothing when unknown.
std::optional<long> lock_holder(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return std::nullopt;
  std::ifstream locks("/proc/locks");
  const std::string inode = ":" + std::to_string(st.st_ino);
  for (std::string line; std::getline(locks, line);) {
    // "1: FLOCK  ADVISORY  WRITE 4242 08:01:1234567 0 EOF"
    std::istringstream fields(line);
    std::string number, type, mode, access, device_inode;
    long pid = 0;
    if (!(fields >> number >> type >> mode >> access >> pid >> device_inode) || type != "FLOCK") continue;
    const std::size_t last = device_inode.rfind(':');
    if (last == std::string::npos || device_inode.substr(last) != inode) continue;
    const std::string device = device_inode.substr(0, last);
    const std::size_t colon = device.find(':');
    if (colon == std::string::npos) continue;
    const unsigned long major = std::strtoul(device.substr(0, colon).c_str(), nullptr, 16);
    const unsigned long minor = std::strtoul(device.substr(colon + 1).c_str(), nullptr, 16);
    if (major == ::major(st.st_dev) && minor == ::minor(st.st_dev) && pid != ::getpid()) return pid;
  }
  return std::nullopt;
}

}  // namespace

ResultsFile::ResultsFile(const std::string& path, bool resume, const std::string& campaign_source) : path_(path) {
  if (path == "-") {
    fd_ = STDOUT_FILENO;
    return;
  }
  refuse_output_onto_input(path, {campaign_source});
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw InputError(path, "", "is a directory; expected a results file");
  fd_ = open_output(path, O_CREAT | O_APPEND);
  owned_ = true;
  if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode)) {
    regular_ = true;
    try {
      lock_or_refuse();
      // Checked under the lock: a second writer learns who holds the file, not that it already holds results.
      if (st.st_size > 0 && !resume)
        throw InputError(path, "", "already holds results: pass --resume to continue it, or remove it");
    } catch (...) {
      ::close(fd_);  // a constructor that throws runs no destructor
      throw;
    }
  }
}

void ResultsFile::lock_or_refuse() {
  // One writer at a time (two sweeps on one file wrote every job twice). flock(2) locks belong to the open file
  // description: the kernel drops them when the process ends however it ends, and, unlike fcntl record locks, closing
  // another descriptor of the same file (completed_ids reads it) does not drop them.
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  if (error != EWOULDBLOCK)
    throw InputError(path_, "", std::string("cannot lock the results file: ") + std::strerror(error));
  const std::optional<long> holder = lock_holder(fd_);
  throw InputError(path_, "",
                   "another process " + (holder ? "(pid " + std::to_string(*holder) + ") " : std::string()) +
                       "is writing this results file; wait for it to finish, or choose another file");
}

ResultsFile::~ResultsFile() {
  if (owned_) ::close(fd_);
}

void ResultsFile::append(const std::string& line) {
  std::string data = line + '\n';
  // A write that fails part way (a full disk) is taken back, so that the file never ends in a torn line.
  struct stat before {};
  const bool undo = regular_ && ::fstat(fd_, &before) == 0;
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      if (undo && left < data.size()) (void)::ftruncate(fd_, before.st_size);
      throw InputError(path_ == "-" ? "<stdout>" : path_, "", std::string("cannot write: ") + std::strerror(error));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

std::vector<std::size_t> pending_jobs(const Campaign& campaign, const RunOptions& options, std::size_t& skipped) {
  std::set<std::string> done;
  if (options.resume && options.output != "-") {
    for (auto& id : completed_ids(options.output, true)) done.insert(std::move(id));
  }
  std::vector<std::pair<double, std::size_t>> pending;  // (weight, index): each job built once, here
  skipped = 0;
  for (std::size_t i = 0; i < campaign.jobs.size(); ++i) {
    const Job job = campaign.jobs[i];
    if (done.count(job.id) != 0) {
      ++skipped;
      continue;
    }
    pending.emplace_back(job.weight, i);
  }
  // Largest first (longest-processing-time order), so that no big job starts last and the run ends evenly.
  std::stable_sort(pending.begin(), pending.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::size_t> order;
  order.reserve(pending.size());
  for (const auto& [weight, index] : pending) order.push_back(index);
  return order;
}

std::string failures_dir(const RunOptions& options) {
  if (!options.failures_dir.empty()) return options.failures_dir;
  return options.output == "-" ? std::string("mrs-sweep.failures") : options.output + ".failures";
}

bool line_ok(const std::string& line) { return line.find("\"status\":\"ok\"") != std::string::npos; }

}  // namespace detail

RunSummary run_campaign(const Campaign& campaign, const RunOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  detail::ResultsFile file(options.output, options.resume, campaign.source);
  RunSummary summary;
  summary.total = campaign.jobs.size();
  const std::vector<std::size_t> order = detail::pending_jobs(campaign, options, summary.skipped);
  std::size_t workers = options.jobs != 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  workers = std::max<std::size_t>(1, std::min(workers, order.size()));
  summary.workers = workers;
  const JobContext context{detail::failures_dir(options)};
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::exception_ptr write_error;
  const auto work = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= order.size()) return;
      const std::string line = run_job(campaign, campaign.jobs[order[k]], context);
      const std::lock_guard<std::mutex> guard(lock);
      if (write_error) return;
      try {
        file.append(line);
      } catch (...) {
        write_error = std::current_exception();
        next = order.size();
        return;
      }
      ++summary.ran;
      if (!detail::line_ok(line)) ++summary.failed;
      if (options.on_progress) {
        options.on_progress({summary.ran, order.size(),
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count()});
      }
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < workers; ++t) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  if (write_error) std::rethrow_exception(write_error);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return summary;
}

}  // namespace mrs::campaign
