// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// SVG pictures of designs (`mrs render`):
/// - lattice configurations as isometric cubes, seen from (+x, +y, +z): drawn back to front (painter's order),
///   top faces light, +y ("left") faces mid, +x ("right") faces dark, coloured by function set, with a legend;
///   only faces whose neighbouring cell is empty are drawn, so a 4000-module robot stays a few hundred kB;
/// - abstract designs (no cells) as a 2-D layered drawing: breadth-first layers from the first module of each
///   component, links as lines;
/// - plans as a strip (or an SMIL animation) of frames, the modules moved since the previous frame highlighted.
/// Output is a complete, deterministic SVG document.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::render {

/// How to draw one design.
struct RenderOptions {
  std::string title;     ///< shown above the picture; empty: "<name> — <n> modules"
  int max_pixels = 800;  ///< width/height attributes: the longer side of the picture, in pixels
  bool legend = true;    ///< list each function set with its colour and count
  /// Cube outlines: drawn when a cube edge is at least this many pixels long, so that small robots show their
  /// modules and large ones do not turn into a mesh of lines.
  double outline_min_pixels = 6.0;
  std::vector<graph::ModuleId> highlight;  ///< modules drawn in the highlight colour (e.g. a moved module)
};

/// The picture of `design`: isometric cubes if every module has a cell, a layered node-link drawing otherwise.
/// An empty design gives a picture with its title only. Complexity O(n log n).
[[nodiscard]] std::string render_svg(const graph::Design& design, const RenderOptions& options = {});

/// How to draw a sequence of configurations (a plan).
struct FramesOptions {
  RenderOptions frame;             ///< per-frame options (the title is the caption above the strip)
  std::size_t max_frames = 24;     ///< more frames are sampled evenly, the first and the last always kept
  std::size_t columns = 0;         ///< frames per row of the strip; 0: up to 6
  bool animate = false;            ///< one SMIL-animated picture (frames shown in turn, looping) instead of a strip
  double seconds_per_frame = 0.6;  ///< for `animate`
  /// The step each frame shows in its caption (a plan's move count before it); empty: the frame's index. Given
  /// when the frames are already a sample (sampled_frames) of a longer sequence.
  std::vector<std::size_t> steps;
};

/// Which of `count` frames a strip of at most `max_frames` shows: all when they fit, else an even sample that keeps
/// the first and the last (max_frames below 2 counts as 2). Callers with many frames (a long plan) build only these
/// and pass them to render_frames_svg, so that memory follows max_frames, not the plan's length. O(max_frames).
[[nodiscard]] std::vector<std::size_t> sampled_frames(std::size_t count, std::size_t max_frames);

/// A strip of frames, or an animation: frame i highlights the modules whose cell differs from frame i - 1 and
/// outlines (dashed) the cells they left. All frames share one view, so modules do not jump between frames.
/// Preconditions: every frame has cells; frames with the same module count name modules by the same ids.
/// Complexity O(total modules · log).
[[nodiscard]] std::string render_frames_svg(const std::vector<graph::Design>& frames,
                                            const FramesOptions& options = {});

/// Frames handed out one at a time: called with a visitor, a source calls it once for each frame, in order. The
/// frame passed need live only during the call.
using FrameVisitor = std::function<void(const graph::Design&)>;
using FrameSource = std::function<void(const FrameVisitor&)>;

/// render_frames_svg for sequences too long to hold (`mrs render --plan` on a 4000-module plan): every frame `source`
/// visits is shown (no sampling: visit only the frames to draw, see sampled_frames), and the SVG is handed to `sink`
/// piece by piece, one frame at a time. `source` is called twice: once to size the common view and collect the colours,
/// once to draw. At most two frames are held at once, so memory is O(modules), whatever the frame count.
/// `options.steps[j]` captions the j-th frame visited (its index when absent); an empty title names the first frame and
/// the count. Same preconditions and output as render_frames_svg.
void write_frames_svg(const FrameSource& source, const FramesOptions& options,
                      const std::function<void(std::string_view)>& sink);

/// The legend entry of a module: its functions joined with '+', or "plain" for a module without functions.
[[nodiscard]] std::string function_key(const graph::Module& module);

}  // namespace mrs::render
