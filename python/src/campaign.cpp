// SPDX-License-Identifier: BSD-3-Clause
// mrs.sweep: a campaign (mrs-campaign-1) run on threads, one result per job, as `mrs sweep`.

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "common.hpp"
#include "mrs/campaign/campaign.hpp"
#include "mrs/campaign/run.hpp"
#include "mrs/core/error.hpp"
#include <unistd.h>

namespace mrs::python {

namespace {

namespace cp = mrs::campaign;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def(
      "sweep",
      [](const py::object& campaign, const py::object& output, std::size_t jobs, bool resume) {
        std::shared_ptr<const cp::Campaign> parsed;
        if (py::isinstance<py::dict>(campaign)) {
          parsed = std::make_shared<const cp::Campaign>(
              cp::parse_campaign(json_text(campaign), "<campaign>", std::filesystem::current_path().string()));
        } else {
          const std::string path = py::str(py::module_::import("os").attr("fspath")(campaign)).cast<std::string>();
          parsed = std::make_shared<const cp::Campaign>(cp::read_campaign(path));
        }
        cp::RunOptions options;
        options.jobs = jobs;
        options.resume = resume;
        std::optional<std::filesystem::path> scratch;
        if (output.is_none()) {
          scratch = std::filesystem::temp_directory_path() /
                    fmt::format("mrs-sweep-{}-{}", ::getpid(), reinterpret_cast<std::uintptr_t>(parsed.get()));
          std::filesystem::create_directories(*scratch);
          options.output = (*scratch / "results.jsonl").string();
          options.failures_dir = (*scratch / "failures").string();
        } else {
          options.output = py::str(py::module_::import("os").attr("fspath")(output)).cast<std::string>();
        }
        cp::RunSummary summary;
        try {
          summary = run_interruptible([parsed, options] { return cp::run_campaign(*parsed, options); });
        } catch (...) {
          if (scratch) {
            std::error_code ignored;
            std::filesystem::remove_all(*scratch, ignored);
          }
          throw;
        }
        py::list results;
        for (const std::string& line : lines_of(options.output))
          results.append(to_python(nlohmann::ordered_json::parse(line)));
        if (scratch) {
          std::error_code ignored;
          std::filesystem::remove_all(*scratch, ignored);
        }
        py::dict out;
        out["results"] = results;
        out["total"] = summary.total;
        out["skipped"] = summary.skipped;
        out["ran"] = summary.ran;
        out["failed"] = summary.failed;
        out["workers"] = summary.workers;
        out["seconds"] = summary.seconds;
        return out;
      },
      py::arg("campaign"), py::arg("output") = py::none(), py::arg("jobs") = 0, py::arg("resume") = false,
      R"doc(Runs a campaign (an mrs-campaign-1 file name or dict) on `jobs` threads (0: every core), as `mrs sweep`.
With `output`, result lines are appended to that file as jobs finish (resume=True skips the ids already there).
Returns {'results': [one dict per result line, in the file's order], 'total', 'skipped', 'ran', 'failed',
'workers', 'seconds'}.)doc");
}

}  // namespace mrs::python
