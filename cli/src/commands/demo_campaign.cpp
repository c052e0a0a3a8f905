// SPDX-License-Identifier: BSD-3-Clause
// Demo section "campaign" (thesis §5.4 Fig. 5.8–5.10): the thesis' chapter 5 grid run as a campaign on every core
// (mrs::campaign, as `mrs sweep campaigns/thesis-ch5-embedding.json` does), and its figures drawn from the results file
// by the report writer (as `mrs sweep --report`), beside the thesis' claims.
#if defined(MRS_HAVE_CAMPAIGN)

#include <fmt/format.h>

#include <filesystem>
#include <string>

#include "mrs/campaign/campaign.hpp"
#include "mrs/campaign/report.hpp"
#include "mrs/campaign/run.hpp"
#include "registry.hpp"

namespace {

// The grid of campaigns/thesis-ch5-embedding.json; --quick runs its two smallest sub and super sizes.
std::string chapter5_campaign(bool quick) {
  const std::string subs = quick ? "[100, 200]" : "[100, 200, 300, 1000, 2000]";
  const std::string supers = quick ? "[500, 950]" : "[500, 950, 2000, 4000]";
  return fmt::format(R"({{
  "format": "mrs-campaign-1",
  "name": "thesis-ch5-embedding",
  "kind": "embed",
  "params": {{"sub": "contraction", "super": "polycube-tree"}},
  "grid": [
    {{"sub_modules": {0}, "super_modules": {1}, "algorithm": ["set", "fset-ranked"], "seed": [1]}},
    {{"sub_modules": {0}, "super_modules": {1}, "algorithm": ["fset"], "stop_after_candidates": [true],
      "ts": [5, 10, 15, 20], "seed": [1]}}
  ],
  "require": [["sub_modules", "<=", "super_modules"]]
}})",
                     subs, supers);
}

const mrs::cli::DemoRegistrar kCampaign{
    "campaign", 35, [](mrs::cli::DemoContext& context) {
      const auto campaign = mrs::campaign::parse_campaign(chapter5_campaign(context.quick), "demo campaign");
      const auto results = context.output_dir / "campaign-ch5.jsonl";
      const auto folder = context.output_dir / "campaign-ch5";
      std::filesystem::remove(results);  // a rerun of the demo into the same folder starts the campaign afresh
      mrs::campaign::RunOptions options;
      options.output = results.string();
      options.jobs = 0;  // every core
      const mrs::campaign::RunSummary run = mrs::campaign::run_campaign(campaign, options);
      const mrs::campaign::ReportSummary report =
          mrs::campaign::write_report(results.string(), folder.string(), "campaign-ch5.jsonl");
      fmt::print("   chapter 5 grid: {} jobs on {} workers in {:.1f} s, {} failed; report in {}\n", run.ran,
                 run.workers, run.seconds, run.failed, (context.shown_dir / "campaign-ch5").string());

      std::string md = fmt::format(
          "## Campaign: the thesis' chapter 5 grid (§5.4, Fig. 5.8–5.10)\n\n"
          "{} jobs (sub sizes × super sizes × algorithms, FSET at Ts 5/10/15/20 % stopped after its candidates) run by "
          "`mrs::campaign` on {} worker threads in {:.1f} s, {} failed; the results file is `campaign-ch5.jsonl`, the "
          "same lines as `mrs sweep campaigns/thesis-ch5-embedding.json` (or the same under `mpirun`). The figures "
          "below "
          "are drawn from that file by the report writer (`mrs sweep --report campaign-ch5.jsonl -o campaign-ch5`); "
          "the "
          "thesis claims FSET 10–37 % faster than SET with ≥ 30 % fewer iterations and up to 68 % less energy. The "
          "full comparison with both readings of FSET and naive SET is in embedding/README.md.\n\n",
          run.ran, run.workers, run.seconds, run.failed);
      for (const std::string& file : report.files) {
        // Time, iterations and energy, as in Fig. 5.8–5.10 (the messages figure stays in the folder).
        const bool figure = file.size() > 4 && file.substr(file.size() - 4) == ".svg";
        if (figure && file.find("-messages-") == std::string::npos)
          md += fmt::format("![{0}](campaign-ch5/{0})\n", file);
      }
      md += "\nThe table of every grid point: [campaign-ch5/report.md](campaign-ch5/report.md).\n\n";
      context.report_markdown += md;
    }};

}  // namespace

#endif  // MRS_HAVE_CAMPAIGN
