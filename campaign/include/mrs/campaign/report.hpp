// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Figures and a table from a results file (`mrs sweep --report`): per job kind, a markdown table with one row per
/// parameter combination (seeds pooled: the mean of every counter and of the time) and SVG line charts of time,
/// iterations, energy (embed, like the thesis' Fig. 5.8–5.10) or cliques, packets, actions and energy (cluster,
/// like Fig. 4.3–4.6) against the size parameter, one line per algorithm or threshold pair.

#include <string>
#include <vector>

namespace mrs::campaign {

struct ReportSummary {
  std::size_t lines = 0;           ///< result lines read
  std::vector<std::string> files;  ///< files written (report.md first), relative to the folder
};

/// Reads `results` (JSON lines) and writes `report.md` and the SVG figures into `dir` (created if missing), all
/// built in a temporary folder and moved into place together (mrs::FolderOutput). Throws mrs::InputError naming
/// the file, line and JSON path for a line that is not a result line (a `status` that is not a string, a
/// `measured.seconds` that is not a number), and naming `dir` when it is a file, a device or a symbolic link
/// loop. Parameter text is escaped in report.md; figure names that would collide get a numeric suffix.
/// `shown_results` is the results file's name in report.md (default: `results`).
ReportSummary write_report(const std::string& results, const std::string& dir, const std::string& shown_results = "");

}  // namespace mrs::campaign
