// SPDX-License-Identifier: BSD-3-Clause
// `mrs view` pages in a real browser: Debian's chromium, headless, with software WebGL (SwiftShader). Each page is
// opened with the fragment #selftest, which drags the step slider to its end, renders, and writes a JSON result into
// the DOM (read here with --dump-dom); the test compares the page's module and step counts with the inputs and every
// module's final cell with the plan's own end state, requires no console message but the driver's performance notes,
// and writes a screenshot into test-artifacts/ of the build folder. A 4000-module, 10 000-move page is measured with
// #bench, driven over the DevTools pipe (frames presented per second while playing and orbiting, printed and
// recorded, not asserted). Skipped only when chromium is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "devtools_pipe.hpp"
#include "tool_runner.hpp"

namespace {

using mrs::testing::run_tool;
using mrs::testing::slurp;
using mrs::testing::TempDir;
using Cells = std::map<std::string, std::vector<int>>;  // module label -> cell

std::string chromium_path() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (std::filesystem::exists(candidate)) return candidate;
  return {};
}

struct BrowserRun {
  int exit_code = -1;
  std::string dom;
  std::string log;  // chromium's standard error with --enable-logging=stderr (console messages: "CONSOLE")
};

// The flags of every run: headless, software WebGL (SwiftShader), a fresh profile, no network services, a
// 1000 x 700 window (the page's viewport is 1000 x 557 of it), console messages on standard error.
std::vector<std::string> browser_flags(const std::string& profile) {
  return {"--headless",
          "--no-sandbox",
          "--disable-gpu",
          "--disable-quic",
          "--no-first-run",
          "--disable-background-networking",
          "--disable-component-update",
          "--disable-sync",
          "--use-angle=swiftshader",
          "--enable-unsafe-swiftshader",
          "--hide-scrollbars",
          "--window-size=1000,700",
          "--enable-logging=stderr",
          "--user-data-dir=" + profile};
}

// One headless chromium run on a fresh profile; `action` is --dump-dom or --screenshot=FILE.
BrowserRun run_chromium(const TempDir& dir, const std::string& page, const std::string& fragment,
                        const std::string& action) {
  static int runs = 0;
  const std::string profile = dir.file("profile-" + std::to_string(runs++));
  const std::string out = dir.file("chromium.out");
  const std::string err = dir.file("chromium.err");
  std::string command = "timeout 180 " + chromium_path();
  for (const std::string& flag : browser_flags(profile)) command += " " + flag;
  command += " " + action + " 'file://" + page + fragment + "' >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  BrowserRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.dom = slurp(out);
  run.log = slurp(err);
  std::filesystem::remove_all(profile);
  return run;
}

// A page opened with #bench, which measures itself over about 23 s of animation frames: its JSON result, read
// over the DevTools pipe once the page says it is done (null if it never does within 150 s).
nlohmann::json run_bench(const TempDir& dir, const std::string& page) {
  const std::string profile = dir.file("profile-bench");
  std::vector<std::string> arguments = browser_flags(profile);
  arguments.push_back("file://" + page + "#bench");
  std::optional<std::string> text;
  {
    mrs::testing::DevToolsPipe browser(chromium_path(), arguments, dir.file("bench.err"));
    text = browser.poll_page("window.mrsBenchDone ? document.getElementById('mrs-result').textContent : null", 150);
  }
  std::filesystem::remove_all(profile);
  if (!text) return nullptr;
  return nlohmann::json::parse(*text);
}

// Console messages other than the GL driver's performance notes (e.g. "GPU stall due to ReadPixels", which the
// self-test's pixel count causes).
std::vector<std::string> console_messages(const std::string& log) {
  std::vector<std::string> found;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(":CONSOLE") == std::string::npos) continue;
    if (line.find("GL Driver Message") != std::string::npos && line.find("Performance") != std::string::npos) continue;
    found.push_back(line);
  }
  return found;
}

// The JSON the page wrote into <pre id="mrs-result">, with the DOM's entities undone.
nlohmann::json page_result(const std::string& dom) {
  const std::string open = "<pre id=\"mrs-result\">";
  const std::size_t at = dom.find(open);
  if (at == std::string::npos) return nullptr;
  const std::size_t end = dom.find("</pre>", at);
  std::string text = dom.substr(at + open.size(), end - at - open.size());
  std::string plain;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 5, "&amp;") == 0) {
      plain += '&';
      i += 4;
    } else if (text.compare(i, 4, "&lt;") == 0) {
      plain += '<';
      i += 3;
    } else if (text.compare(i, 4, "&gt;") == 0) {
      plain += '>';
      i += 3;
    } else if (text.compare(i, 6, "&quot;") == 0) {
      plain += '"';
      i += 5;
    } else
      plain += text[i];
  }
  if (plain.empty()) return nullptr;
  return nlohmann::json::parse(plain);
}

std::string label_text(const nlohmann::json& id) { return id.is_string() ? id.get<std::string>() : id.dump(); }

// The cells of a design file, by label.
Cells design_cells(const std::string& path) {
  Cells cells;
  const nlohmann::json document = nlohmann::json::parse(slurp(path));
  for (const auto& module : document.at("modules"))
    cells[label_text(module.at("id"))] = module.at("cell").get<std::vector<int>>();
  return cells;
}

// The plan's end state: the design's cells with every move applied, in step order when the plan has steps.
Cells plan_end(Cells cells, const nlohmann::json& plan) {
  const auto apply = [&](const nlohmann::json& move) {
    cells[label_text(move.at("module"))] = move.at("to").get<std::vector<int>>();
  };
  if (plan.contains("steps")) {
    for (const auto& step : plan.at("steps"))
      for (const auto& index : step) apply(plan.at("moves").at(index.get<std::size_t>()));
  } else {
    for (const auto& move : plan.at("moves")) apply(move);
  }
  return cells;
}

Cells page_cells(const nlohmann::json& result) {
  Cells cells;
  for (const auto& entry : result.at("final_cells"))
    cells[entry.at(0).get<std::string>()] = {entry.at(1).get<int>(), entry.at(2).get<int>(), entry.at(3).get<int>()};
  return cells;
}

// Faces of the cubes that touch no other cube: what the page draws (it drops the others).
std::size_t exposed_faces(const Cells& cells) {
  std::set<std::vector<int>> occupied;
  for (const auto& [label, cell] : cells) occupied.insert(cell);
  std::size_t faces = 0;
  for (const auto& cell : occupied) {
    for (int axis = 0; axis < 3; ++axis) {
      for (const int step : {-1, 1}) {
        std::vector<int> next = cell;
        next[axis] += step;
        faces += occupied.count(next) == 0 ? 1 : 0;
      }
    }
  }
  return faces;
}

std::filesystem::path artifact(const std::string& name) {
  std::filesystem::create_directories(MRS_ARTIFACT_DIR);
  return std::filesystem::path(MRS_ARTIFACT_DIR) / name;
}

// Loads a page in the self-test mode and checks what every page must show; returns the result.
nlohmann::json self_test(const TempDir& dir, const std::string& page, const std::string& screenshot_name) {
  const BrowserRun run = run_chromium(dir, page, "#selftest", "--dump-dom");
  EXPECT_EQ(run.exit_code, 0) << run.log;
  const std::vector<std::string> messages = console_messages(run.log);
  EXPECT_TRUE(messages.empty()) << "console: " << (messages.empty() ? "" : messages.front());
  const nlohmann::json result = page_result(run.dom);
  EXPECT_FALSE(result.is_null()) << "the page wrote no result; log: " << run.log.substr(0, 2000);
  if (result.is_null()) return result;
  EXPECT_TRUE(result.at("webgl").get<bool>());
  EXPECT_EQ(result.at("three").get<std::string>(), "111");
  EXPECT_TRUE(result.at("errors").empty()) << result.at("errors").dump();
  EXPECT_GT(result.at("final_pixels").get<int>(), 1000) << "no cubes drawn";
  EXPECT_TRUE(result.at("stepped_back_to_start").get<bool>());
  EXPECT_TRUE(result.at("patched_faces_as_rebuilt").get<bool>());
  // The merged rectangles cover exactly the exposed faces, and there are no more of them than faces.
  EXPECT_EQ(result.at("final_drawn_face_area"), result.at("final_visible_faces"));
  EXPECT_LE(result.at("final_quads").get<std::size_t>(), result.at("final_visible_faces").get<std::size_t>());
  if (result.at("steps").get<std::size_t>() > 1) {
    // Playing at 15 steps per second, two frames 90 ms apart: one step done, 0.35 of the next, then paused.
    const nlohmann::json& played = result.at("played");
    EXPECT_TRUE(played.at("playing").get<bool>());
    EXPECT_EQ(played.at("steps_done").get<int>(), 1);
    EXPECT_NEAR(played.at("fraction").get<double>(), 0.35, 1e-6);
    EXPECT_TRUE(played.at("midway").get<bool>());
    EXPECT_TRUE(played.at("patched_faces_as_rebuilt").get<bool>());
    EXPECT_EQ(played.at("paused_at").get<int>(), 1);
  }
  // A screenshot of the final configuration (the self-test ends there), kept as a test artifact.
  const std::filesystem::path png = artifact(screenshot_name);
  std::filesystem::remove(png);
  const BrowserRun shot = run_chromium(dir, page, "#selftest", "--screenshot=" + png.string());
  EXPECT_EQ(shot.exit_code, 0) << shot.log;
  EXPECT_TRUE(std::filesystem::exists(png));
  if (std::filesystem::exists(png)) {
    EXPECT_GT(std::filesystem::file_size(png), 5000u);
  }
  return result;
}

class Viewer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (chromium_path().empty())
      GTEST_SKIP() << "chromium is not installed (Debian package chromium): browser tests skipped";
  }
  TempDir dir_;
};

TEST_F(Viewer, PlanPageStepsToThePlansFinalConfiguration) {
  const auto chair = dir_.file("chair.json"), table = dir_.file("table.json"), plan = dir_.file("plan.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + chair).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 30 -o " + table).exit_code, 0);
  ASSERT_EQ(run_tool("plan " + chair + " " + table + " --place overlap -o " + plan).exit_code, 0);
  const auto page = dir_.file("view.html");
  const auto view = run_tool("view " + chair + " --plan " + plan + " -o " + page);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const nlohmann::json plan_json = nlohmann::json::parse(slurp(plan));
  const nlohmann::json result = self_test(dir_, page, "viewer-plan-chair-to-table-30.png");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(result.at("modules").get<std::size_t>(), 30u);
  EXPECT_EQ(result.at("steps").get<std::size_t>(), plan_json.at("moves").size());
  EXPECT_FALSE(result.at("parallel").get<bool>());
  const Cells start = design_cells(chair);
  const Cells expected = plan_end(start, plan_json);
  EXPECT_NE(expected, start);
  EXPECT_EQ(page_cells(result), expected);
  EXPECT_EQ(result.at("final_visible_faces").get<std::size_t>(), exposed_faces(expected));
}

TEST_F(Viewer, ParallelPlanPagePlaysOneStepAtATime) {
  const auto chair = dir_.file("chair.json"), table = dir_.file("table.json"), plan = dir_.file("steps.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + chair).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 30 -o " + table).exit_code, 0);
  ASSERT_EQ(run_tool("plan " + chair + " " + table + " --place overlap --parallel -o " + plan).exit_code, 0);
  const auto page = dir_.file("steps.html");
  ASSERT_EQ(run_tool("view " + chair + " --plan " + plan + " -o " + page).exit_code, 0);
  const nlohmann::json plan_json = nlohmann::json::parse(slurp(plan));
  ASSERT_TRUE(plan_json.contains("steps"));
  const nlohmann::json result = self_test(dir_, page, "viewer-steps-chair-to-table-30.png");
  ASSERT_FALSE(result.is_null());
  EXPECT_TRUE(result.at("parallel").get<bool>());
  EXPECT_EQ(result.at("steps").get<std::size_t>(), plan_json.at("steps").size());
  EXPECT_LT(result.at("steps").get<std::size_t>(), plan_json.at("moves").size());
  EXPECT_EQ(page_cells(result), plan_end(design_cells(chair), plan_json));
  EXPECT_EQ(result.at("final_visible_faces").get<std::size_t>(),
            exposed_faces(plan_end(design_cells(chair), plan_json)));
  // The same with the occupancy in a Map (what a plan that spreads over more than 4 M cells gets).
  const BrowserRun mapped = run_chromium(dir_, page, "#selftest-map", "--dump-dom");
  const nlohmann::json with_map = page_result(mapped.dom);
  ASSERT_FALSE(with_map.is_null()) << mapped.log.substr(0, 2000);
  EXPECT_EQ(result.at("occupancy").get<std::string>(), "grid");
  EXPECT_EQ(with_map.at("occupancy").get<std::string>(), "map");
  EXPECT_TRUE(with_map.at("errors").empty()) << with_map.at("errors").dump();
  EXPECT_TRUE(with_map.at("patched_faces_as_rebuilt").get<bool>());
  EXPECT_TRUE(with_map.at("played").at("patched_faces_as_rebuilt").get<bool>());
  EXPECT_EQ(page_cells(with_map), page_cells(result));
  EXPECT_EQ(with_map.at("final_visible_faces"), result.at("final_visible_faces"));
}

TEST_F(Viewer, EmbeddingPageShowsEveryPath) {
  const auto small = dir_.file("small.json"), big = dir_.file("big.json"), answer = dir_.file("answer.json");
  ASSERT_EQ(run_tool("generate table --modules 40 -o " + small).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 120 -o " + big).exit_code, 0);
  const auto embed = run_tool("embed " + small + " " + big + " --json");
  ASSERT_EQ(embed.exit_code, 0) << embed.err;
  std::ofstream(answer) << embed.out;
  const auto page = dir_.file("embedding.html");
  const auto view = run_tool("view " + big + " --embedding " + answer + " --sub " + small + " -o " + page);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const nlohmann::json result = self_test(dir_, page, "viewer-embedding-table-40-in-120.png");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(result.at("modules").get<std::size_t>(), 120u);
  EXPECT_EQ(result.at("steps").get<std::size_t>(), 0u);
  EXPECT_EQ(result.at("embedding").at("paths").get<std::size_t>(),
            nlohmann::json::parse(slurp(answer)).at("paths").size());
  EXPECT_EQ(page_cells(result), design_cells(big));  // nothing moves
  EXPECT_EQ(result.at("final_visible_faces").get<std::size_t>(), exposed_faces(design_cells(big)));
}

// A 4000-module slab (80 × 50, one corner cell left out) and one module on it that slides 10 000 times along
// the top face, back and forth: a long, valid plan written without a planner.
void write_long_plan(const std::string& design_path, const std::string& plan_path) {
  nlohmann::ordered_json design = {{"format", "mrs-design-1"}, {"name", "slab"}, {"modules", nlohmann::json::array()}};
  int id = 0;
  for (int x = 0; x < 80; ++x)
    for (int y = 0; y < 50; ++y)
      if (x != 79 || y != 49) design["modules"].push_back({{"id", id++}, {"cell", {x, y, 0}}});
  const int walker = id;
  design["modules"].push_back({{"id", walker}, {"functions", {"sense"}}, {"cell", {0, 25, 1}}});
  std::ofstream(design_path) << design.dump();
  nlohmann::ordered_json moves = nlohmann::json::array();
  int x = 0, direction = 1;
  for (int k = 0; k < 10'000; ++k) {
    if (x + direction < 0 || x + direction > 79) direction = -direction;
    moves.push_back({{"module", walker}, {"from", {x, 25, 1}}, {"to", {x + direction, 25, 1}}, {"kind", "slide"}});
    x += direction;
  }
  nlohmann::ordered_json actions = nlohmann::json::array();
  for (int i = 0; i <= walker; ++i) actions.push_back({i, i == walker ? 10'000 : 0});
  const nlohmann::ordered_json plan = {
      {"moves", moves},
      {"actions", actions},
      {"placement", {{"rotation", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {"translation", {0, 0, 0}}}},
      {"verified", true}};
  std::ofstream(plan_path) << plan.dump();
}

TEST_F(Viewer, FourThousandModulesAndTenThousandMovesFitInThreeMegabytesAndPlay) {
  const auto design = dir_.file("slab.json"), plan = dir_.file("long.json"), page = dir_.file("long.html");
  write_long_plan(design, plan);
  const auto view = run_tool("view " + design + " --plan " + plan + " -o " + page);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const auto bytes = std::filesystem::file_size(page);
  EXPECT_LE(bytes, 3'000'000u);
  std::printf("page of 4000 modules, 10000 moves: %ju bytes\n", static_cast<std::uintmax_t>(bytes));
  RecordProperty("page_bytes", std::to_string(bytes));
  const nlohmann::json result = self_test(dir_, page, "viewer-slab-4000-modules-10000-moves.png");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(result.at("modules").get<std::size_t>(), 4000u);
  EXPECT_EQ(result.at("steps").get<std::size_t>(), 10'000u);
  const Cells end = plan_end(design_cells(design), nlohmann::json::parse(slurp(plan)));
  EXPECT_EQ(page_cells(result), end);
  EXPECT_EQ(result.at("final_visible_faces").get<std::size_t>(), exposed_faces(end));
  // Frames presented per second (the animation-frame cadence) while playing at 15 steps per second from the
  // start, the middle and near the end of the plan, at 1000 steps per second and while orbiting: printed and
  // recorded, not asserted (they depend on the machine and its load); asserted is that every counted frame showed
  // a changed state.
  const nlohmann::json measured = run_bench(dir_, page);
  ASSERT_FALSE(measured.is_null()) << slurp(dir_.file("bench.err")).substr(0, 2000);
  EXPECT_TRUE(measured.at("errors").empty()) << measured.at("errors").dump();
  double load = 0.0;
  std::ifstream("/proc/loadavg") >> load;
  for (const char* phase : {"play", "play_middle", "play_end", "play_fast", "orbit", "play_full_resolution"}) {
    const nlohmann::json& figures = measured.at("phases").at(phase);
    EXPECT_GE(figures.at("frames").get<int>(), 2) << phase;
    EXPECT_EQ(figures.at("changed_frames").get<int>(), figures.at("frames").get<int>()) << phase;
    std::printf(
        "headless chromium (%s), 4000 modules, %s: %.1f frames/s presented (%d frames, drawing buffer %s), "
        "load average %.2f\n",
        measured.at("software_renderer").get<bool>() ? "software WebGL" : "hardware WebGL", phase,
        figures.at("fps").get<double>(), figures.at("frames").get<int>(),
        figures.at("buffer").get<std::string>().c_str(), load);
    RecordProperty(std::string(phase) + "_fps", std::to_string(figures.at("fps").get<double>()));
  }
}

}  // namespace
