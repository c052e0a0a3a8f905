// SPDX-License-Identifier: BSD-3-Clause
// `mrs sweep CAMPAIGN -o RESULTS.jsonl [--jobs N] [--resume]` and `mrs sweep --report RESULTS.jsonl -o DIR`
// (docs/cli.md, docs/design/campaigns.md): runs a campaign on this machine's cores, or under mpirun across ranks, and
// draws its figures. Everything is in mrs::campaign; this file parses flags and prints progress.
#if defined(MRS_HAVE_CAMPAIGN)

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "mrs/campaign/campaign.hpp"
#include "mrs/campaign/report.hpp"
#include "mrs/campaign/run.hpp"
#include "mrs/core/error.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace {

struct SweepOptions {
  std::string campaign;
  std::string output;
  std::string report;
  std::size_t jobs = 0;
  bool resume = false;
  bool mpi = false;
  bool quiet = false;
};

std::string duration(double s) {
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.0f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

const mrs::cli::CommandRegistrar kSweep{
    "sweep", 85, [](CLI::App& app) {
      auto o = std::make_shared<SweepOptions>();
      auto* sub = app.add_subcommand("sweep", "Run a campaign (mrs-campaign-1: a grid of " +
                                                  mrs::name_list(mrs::campaign::kJobKinds) +
                                                  " jobs) on this machine's cores or under mpirun, one JSON line per "
                                                  "job; or draw a results file's figures");
      sub->add_option("campaign", o->campaign, "the campaign file (see campaign/README.md)");
      sub->add_option("-o,--output", o->output,
                      "results file (JSON lines; - for standard output), or with --report the "
                      "folder for report.md and the SVG figures")
          ->required();
      sub->add_option("--jobs", o->jobs,
                      "worker threads (default: every core); under mpirun each rank runs one job at a time")
          ->check(mrs::cli::integer_in(1, 4096));
      sub->add_flag("--resume", o->resume, "keep the results already in the file and run only the missing jobs");
      sub->add_flag("--mpi", o->mpi, "require MPI (the default under mpirun when this mrs is built with MPI)");
      sub->add_option("--report", o->report, "draw report.md and SVG figures from this results file into -o DIR");
      sub->add_flag("--quiet", o->quiet, "no summary line");
      return mrs::cli::Handler{[o] {
        namespace cp = mrs::campaign;
        if (!o->report.empty()) {
          if (!o->campaign.empty())
            throw mrs::InputError("sweep", "", "give either a CAMPAIGN or --report RESULTS, not both");
          const cp::ReportSummary r = cp::write_report(o->report, o->output);
          if (!o->quiet)
            fmt::print("{} result lines -> {}/report.md and {} figures\n", r.lines, o->output, r.files.size() - 1);
          return 0;
        }
        if (o->campaign.empty())
          throw mrs::InputError("sweep", "", "expected a CAMPAIGN file (or --report RESULTS.jsonl)");
        const std::size_t launched = cp::mpi_launcher_size();
        const bool use_mpi = o->mpi || launched > 1;
        if (use_mpi && !cp::mpi_built()) {
          throw mrs::InputError(
              "sweep", "",
              (launched > 1 ? fmt::format("started by an MPI launcher with {} ranks, but ", launched) : std::string()) +
                  cp::mpi_instructions());
        }
        const cp::Campaign campaign = cp::read_campaign(o->campaign);
        cp::RunOptions options;
        options.output = o->output;
        options.jobs = o->jobs;
        options.resume = o->resume;
        if (isatty(STDERR_FILENO) != 0) {
          options.on_progress = [](const cp::Progress& p) {
            const double rate = p.seconds > 0 ? static_cast<double>(p.done) / p.seconds : 0;
            const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0;
            std::fprintf(stderr, "\r%zu / %zu jobs, %.2f jobs/s, ETA %s   %s", p.done, p.total, rate,
                         duration(eta).c_str(), p.done == p.total ? "\n" : "");
            std::fflush(stderr);
          };
        }
        const cp::RunSummary s =
            use_mpi ? cp::run_campaign_mpi(campaign, options) : cp::run_campaign(campaign, options);
        if (!s.writer) return 0;  // an MPI worker rank: rank 0 reports
        if (!o->quiet) {
          std::fprintf(stderr, "%s: %zu jobs, %zu already done, %zu run on %zu %s in %.2f s, %zu not ok\n",
                       campaign.name.c_str(), s.total, s.skipped, s.ran, s.workers, s.mpi ? "worker ranks" : "threads",
                       s.seconds, s.failed);
        }
        return 0;
      }};
    }};

}  // namespace

#endif  // MRS_HAVE_CAMPAIGN
