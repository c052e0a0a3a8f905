// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The exchange formats of two other sliding-cube tools, read and written so that their files open here and ours
/// in their viewers:
/// - **CubeSlider** (TU Eindhoven's applied geometric algorithms group): a saved world,
///   `{"_version": 1, "cubes": [{"x": 0, "y": 0, "z": 0, "color": [r, g, b]}, ...]}` (older saves name the list
///   `"squares"`; both are read, `"cubes"` is written). Cubes have no ids: module i is the i-th cube.
/// - **Pathfinder** (the Modular Robotics Group's planner and its WebVis viewer): a configuration,
///   `{"name": ..., "description": ..., "order": 3, "axisSize": N, "tensorPadding": 5, "modules": [{"position":
///   [x, y, z], "static": false, "properties": {"colorProperty": {"color": [r, g, b]}}}], "boundaries": []}`, and a
///   scenario (`.scen`, parse_scenario()) that also holds moves.
///
/// Functions and colours (the one table, kFunctionColours): a module with no function is CubeSlider's grey
/// (230, 230, 230); `grip` blue (68, 187, 248), `sense` red (248, 78, 94), `wheel` yellow (248, 230, 110), `propel`
/// purple (200, 90, 220) — CubeSlider's own palette. A colour outside the table is read as the function
/// `colour-rrggbb` (hexadecimal), which is written back as that colour, so their files round-trip through ours.
/// Writing a module with several functions, or one function outside the table, is refused (one colour cannot say
/// it). Coordinates are copied as they are (no axis is swapped). Lost on the way out: names of modules (ids become
/// file positions; .scen keeps integer ids), energies, links other than face adjacency; on the way in: Pathfinder's
/// `static` flags and boundaries.
///
/// Every reader returns a whole design or throws mrs::InputError naming the file, the JSON path or line, and what
/// was expected. Writers are deterministic.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::graph {

/// The formats `mrs convert` reads and writes.
enum class ExchangeFormat { mrs, cubeslider, pathfinder, scenario };

/// Recognises a format from the text alone: JSON with `"format": "mrs-design-1"` is ours, with `"_version"`,
/// `"cubes"` or `"squares"` CubeSlider's, with `"order"`, `"axisSize"` or `"modules"` of `"position"`s Pathfinder's;
/// text that is not a JSON object is a .scen. Throws mrs::InputError (naming `source`) for a JSON object that is
/// none of them. O(size of the text).
[[nodiscard]] ExchangeFormat detect_exchange_format(std::string_view text, const std::string& source);

/// An RGB colour, each channel 0..255.
struct Rgb {
  int r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// One row of the functions-to-colours table.
struct FunctionColour {
  std::string_view function;  ///< empty for a module without functions
  Rgb colour;
  std::string_view cubeslider_name;
};

inline constexpr std::array<FunctionColour, 5> kFunctionColours{{
    {"", {230, 230, 230}, "GRAY"},
    {"grip", {68, 187, 248}, "BLUE"},
    {"sense", {248, 78, 94}, "RED"},
    {"wheel", {248, 230, 110}, "YELLOW"},
    {"propel", {200, 90, 220}, "PURPLE"},
}};

/// The functions a colour stands for: the table's row, or `colour-rrggbb`.
[[nodiscard]] FunctionSet functions_of_colour(Rgb colour);
/// The colour of a module's functions. Throws mrs::InputError at (`source`, `position`) when no colour says them.
[[nodiscard]] Rgb colour_of_functions(const FunctionSet& functions, const std::string& source,
                                      const std::string& position);

/// CubeSlider's saved world. The design is named `name`. O(n).
[[nodiscard]] Design parse_cubeslider(std::string_view text, const std::string& source, const std::string& name);
/// Precondition: every module has a cell. Throws mrs::InputError (naming `source`) for a function set no colour says.
[[nodiscard]] std::string format_cubeslider(const Design& design, const std::string& source = "<design>");

/// Pathfinder's configuration. Named by its "name" when present, else `name`. O(n).
[[nodiscard]] Design parse_pathfinder(std::string_view text, const std::string& source, const std::string& name);
/// Precondition: every module has a cell. "axisSize" is the largest extent of the cells plus 2, as Pathfinder's
/// own tools write it.
[[nodiscard]] std::string format_pathfinder(const Design& design, const std::string& source = "<design>");

/// One move of a scenario: `module` (an id of the scenario's design) from `from` to `to`; `line` is its 1-based line
/// in the file (0 for moves built in memory).
struct ScenarioMove {
  ModuleId module;
  Cell from;
  Cell to;
  std::size_t line = 0;
  friend bool operator==(const ScenarioMove&, const ScenarioMove&) = default;
};

/// A Pathfinder / WebVis scenario (`.scen`): three header lines (name, description, module type `CUBE`), a blank
/// line, then blocks separated by blank lines: group lines `id, r, g, b, size` (size 1..100, the drawn cube's
/// percentage), module lines `id, group, x, y, z`, then one block per step of move lines `[*]id, animType, dx, dy,
/// dz` (the moves of one block happen at once; `*` marks a checkpoint; `//` starts a comment). animType < 0 is a
/// sliding move, > 0 a pivot; its magnitude names the axis of the first leg (1 x, 2 y, 3 z). Moves are read as
/// displacements of one cell along one axis (a slide) or along two (a convex transition); anything longer is not a
/// sliding-cube move and is refused. Whether the moves are legal is not judged here (see proofs::check_plan).
struct Scenario {
  Design design;  ///< the modules, with their ids as labels, functions from their groups' colours
  std::string description;
  std::vector<std::vector<ScenarioMove>> steps;  ///< one per move block, in order
};

/// Reads a .scen. O(size of the text).
[[nodiscard]] Scenario parse_scenario(std::string_view text, const std::string& source);
/// Writes a .scen of `start` and `steps` (empty for a configuration alone). Groups are one per colour used (size
/// 90); module ids are the labels when all are integers, else positions in the design; every step's first move is a
/// checkpoint; animType is minus the axis of the move's first leg. Preconditions: every module has a cell; the
/// moves replay from `start` (each move's `from` is where its module is). Throws mrs::InputError for a function set
/// no colour says.
[[nodiscard]] std::string format_scenario(const Design& start, const std::vector<std::vector<ScenarioMove>>& steps,
                                          const std::string& description = "written by mrs",
                                          const std::string& source = "<design>");

}  // namespace mrs::graph
