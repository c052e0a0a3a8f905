// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The 3-D viewer page of `mrs view`: one self-contained HTML file (three.js r111 from Debian's libjs-three and the
/// page's own script inlined, no network) that shows a configuration as cubes coloured by function (merged
/// geometry of the exposed faces, patched when the step changes; render/README.md), with
/// an orbit camera, and optionally a plan (a step slider, play/pause and speed, the modules of the current step
/// highlighted) or an embedding (its images and path interiors coloured apart, the paths drawn as lines).
///
/// The data is compact: cells and moves as little-endian typed arrays in base64, so 4000 modules and 10 000 moves
/// take about 0.3 MB beside three.js' 0.85 MB. The page has two test modes, chosen by the URL's fragment:
/// `#selftest` steps to the end through the slider, renders, writes a JSON result (module and step counts, every
/// module's final cell, console errors, drawn pixels) into `<pre id="mrs-result">`, steps back to the start and
/// checks that it is the start again; `#bench` plays the plan and orbits the camera for about 16 s and writes the
/// frames presented per second (animation frames, each with a changed state) and the drawing buffer's size.

#include <cstdint>
#include <string>
#include <vector>

#include "mrs/graph/cell.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::render {

/// One move as the viewer plays it: `module` (an id of the viewed design) goes to `to`. `convex` moves are drawn
/// around their corner (through the cell they pass), slides straight.
struct ViewerMove {
  graph::ModuleId module;
  graph::Cell to;
  bool convex = false;
};

/// What an embedding shows on the viewed (super) design.
enum class ViewerRole : std::uint8_t { none = 0, image = 1, path_interior = 2 };

struct ViewerInput {
  /// The design shown; every module has a cell (a configuration). Precondition: design.has_cells().
  const graph::Design* design = nullptr;
  std::string title;  ///< empty: the design's name and module count
  /// The moves in the order they are played. Precondition: they are a valid plan of `design` (each move's module
  /// sits where the previous moves left it; checked by the caller, e.g. with proofs::check_plan).
  std::vector<ViewerMove> moves;
  /// Parallel steps: step k plays moves [step_ends[k-1], step_ends[k]) at once (step_ends[-1] = 0); strictly
  /// increasing, the last equal to moves.size(). Empty: one step per move.
  std::vector<std::size_t> step_ends;
  /// An embedding into `design`: per module its role (empty: no embedding), the label of the sub-design module
  /// whose image it is (for images), and each path's modules in order (both ends included).
  std::vector<ViewerRole> roles;
  std::vector<std::string> image_of;
  std::vector<std::vector<graph::ModuleId>> paths;
};

/// True when three.js was found when the library was built (else viewer_html throws).
[[nodiscard]] bool viewer_available();

/// The whole HTML page. Deterministic (same input, same bytes); every text from the input is escaped. Throws
/// mrs::InputError (source "view") when the library was built without three.js. O(modules + moves + path length).
[[nodiscard]] std::string viewer_html(const ViewerInput& input);

}  // namespace mrs::render
