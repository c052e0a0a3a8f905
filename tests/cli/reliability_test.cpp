// SPDX-License-Identifier: BSD-3-Clause
// The tool as a hostile but ordinary user meets it. Every case runs the built tool.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <filesystem>
#include <string>

#include "tool_runner.hpp"

namespace mrs::testing {
namespace {

namespace fs = std::filesystem;

bool one_line(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

bool is_character_device(const std::string& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
}

// --- Damage 1: output onto something that is not a regular file -------------------------------------------------

TEST(OutputTarget, ACharacterDeviceIsWrittenInPlaceNotReplaced) {
  TempDir dir;
  const std::string device = dir.file("null-device");
  if (::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) GTEST_SKIP() << "mknod needs root";
  const auto run = run_tool("generate chair --modules 30 -o " + device);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(is_character_device(device)) << "the device was replaced by a regular file";
}

TEST(OutputTarget, DevNullStaysADevice) {
  ASSERT_TRUE(is_character_device("/dev/null"));
  const auto run = run_tool("generate chair --modules 30 -o /dev/null");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(is_character_device("/dev/null"));
}

TEST(OutputTarget, ADirectoryIsRefused) {
  TempDir dir;
  fs::create_directory(dir.path() / "out");
  const auto run = run_tool("generate chair --modules 30 -o " + dir.file("out"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_NE(run.err.find("found a directory"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::is_directory(dir.path() / "out"));
  EXPECT_TRUE(fs::is_empty(dir.path() / "out"));
}

TEST(OutputTarget, ASymbolicLinkKeepsPointingAtTheReplacedFile) {
  TempDir dir;
  const auto real = dir.write("real.json", "old");
  fs::create_symlink(real, dir.path() / "link.json");
  ASSERT_EQ(run_tool("generate chain --modules 3 -o " + dir.file("link.json")).exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link.json"));
  EXPECT_NE(slurp(real).find("mrs-design-1"), std::string::npos);
}

// --- Damage 2: an output path that is an input ---------------------------------------------------------------------

TEST(OutputOntoInput, RenderRefusesToOverwriteItsInput) {
  TempDir dir;
  const auto in = dir.file("in.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + in).exit_code, 0);
  const std::string before = slurp(in);
  for (const std::string& spelling : {in, dir.path().string() + "/./in.json"}) {
    const auto run = run_tool("render " + in + " -o " + spelling);
    EXPECT_EQ(run.exit_code, 2) << spelling;
    EXPECT_TRUE(one_line(run.err)) << run.err;
    EXPECT_NE(run.err.find("refusing to overwrite"), std::string::npos) << run.err;
    EXPECT_EQ(slurp(in), before);
  }
}

TEST(OutputOntoInput, PlanRefusesToOverwriteEitherInputEvenThroughAHardLink) {
  TempDir dir;
  const auto a = dir.file("a.json"), b = dir.file("b.json");
  ASSERT_EQ(run_tool("generate chair --modules 12 -o " + a).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 12 -o " + b).exit_code, 0);
  fs::create_hard_link(b, dir.path() / "b-again.json");
  const std::string before_a = slurp(a), before_b = slurp(b);
  for (const std::string& output : {a, dir.file("b-again.json")}) {
    const auto run = run_tool("plan " + a + " " + b + " -o " + output);
    EXPECT_EQ(run.exit_code, 2) << output;
    EXPECT_EQ(run.out, "");
    EXPECT_NE(run.err.find("refusing to overwrite"), std::string::npos) << run.err;
  }
  EXPECT_EQ(slurp(a), before_a);
  EXPECT_EQ(slurp(b), before_b);
}

// --- Damage 3: write errors on standard output -----------------------------------------------------------------------

class FullStdout : public ::testing::TestWithParam<const char*> {};

TEST_P(FullStdout, IsAnErrorWithExitCode2) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TempDir dir;
  const auto chair = dir.file("chair.json"), table = dir.file("table.json"), csv = dir.file("readings.csv");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + chair).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 30 -o " + table).exit_code, 0);
  (void)dir.write("readings.csv", "temperature,salinity,humidity\n20,34.5,30\n21,34.6,31\n");
  std::string command = GetParam();
  for (const auto& [key, value] : {std::pair{"CHAIR", chair}, {"TABLE", table}, {"CSV", csv}}) {
    for (auto at = command.find(key); at != std::string::npos; at = command.find(key))
      command.replace(at, std::string(key).size(), value);
  }
  // run_tool redirects standard output itself, so this case runs the shell directly.
  const std::string err_file = dir.file("err.txt");
  const int status = std::system((std::string(MRS_TOOL) + " " + command + " >/dev/full 2>" + err_file).c_str());
  ToolRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = slurp(err_file);
  EXPECT_EQ(run.exit_code, 2) << command << "\n" << run.err;
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_NE(run.err.find("<stdout>"), std::string::npos) << run.err;
}

INSTANTIATE_TEST_SUITE_P(EveryPrintingCommand, FullStdout,
                         ::testing::Values("show CHAIR", "show --json CHAIR", "show --dot CHAIR",
                                           "generate chair --modules 30", "plan CHAIR TABLE --json",
                                           "embed CHAIR TABLE", "cluster CHAIR --energy 20", "decide CSV",
                                           "scenario sensing --periods 1"));

// --- Damage 4: nothing printed before an error
// ------------------------------------------------------------------------

TEST(ValidateFirst, ScenarioRoombotsWithAFileAsItsFolderPrintsNothing) {
  TempDir dir;
  const auto file = dir.write("existing", "keep me");
  const auto run = run_tool("scenario roombots --modules 10 -o " + file);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_EQ(slurp(file), "keep me");
}

TEST(ValidateFirst, MissionsWithBadParametersPrintNothing) {
  for (const char* command :
       {"scenario mtran --modules 9", "mission roombots --modules 9", "mission mtran --energy inf",
        "mission mtran --energy -1", "mission roombots --modules 0", "scenario mtran --modules 0"}) {
    const auto run = run_tool(command);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_EQ(run.out, "") << command;
    EXPECT_TRUE(one_line(run.err)) << command << ": " << run.err;
  }
}

// --- Silently wrong 5, 6 and messages 15: numbers are never wrapped, clamped or defaulted
// -------------------------------

struct BadFlag {
  const char* command;
  const char* message;  // expected on standard error (a substring)
};

class RejectsFlag : public ::testing::TestWithParam<BadFlag> {};

TEST_P(RejectsFlag, WithOneLineAndExitCode2) {
  TempDir dir;
  const auto chair = dir.file("chair.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + chair).exit_code, 0);
  std::string command = GetParam().command;
  if (const auto at = command.find("CHAIR"); at != std::string::npos) command.replace(at, 5, chair);
  const auto run = run_tool(command);
  EXPECT_EQ(run.exit_code, 2) << command;
  EXPECT_EQ(run.out, "") << command;
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_NE(run.err.find(GetParam().message), std::string::npos) << command << ": " << run.err;
  EXPECT_EQ(run.err.rfind("mrs: ", 0), 0U) << run.err;
}

INSTANTIATE_TEST_SUITE_P(
    NumericFlags, RejectsFlag,
    ::testing::Values(
        BadFlag{"cluster CHAIR --energy 20 --actions 4294967297",
                "--actions: expected an integer from 0 to 4294967295"},
        BadFlag{"generate polycube --modules 10 --seed -1", "--seed: expected an integer from 0 to"},
        BadFlag{"generate polycube --modules 10 --seed 18446744073709551616", "--seed: expected an integer"},
        BadFlag{"generate polycube --modules 10 --seed 1e20", "--seed: expected an integer"},
        BadFlag{"cluster CHAIR --energy 20 --T 99999999999999999999", "--T: expected an integer from 0 to 4294967295"},
        BadFlag{"cluster CHAIR --energy -1", "--energy: expected a number from 0"},
        BadFlag{"cluster CHAIR --energy nan", "--energy: expected a number from 0"},
        BadFlag{"plan CHAIR CHAIR --time-limit nan", "--time-limit: expected a number from 0 to 1e+09, got nan"},
        BadFlag{"embed CHAIR CHAIR --ts nan", "--ts: expected a number greater than 0 and at most 100, got nan"},
        BadFlag{"generate chair --modules -1", "mrs: --modules: expected an integer from 1 to 10000000, got -1"},
        BadFlag{"generate chair --modules 1e400", "--modules: expected an integer from 1 to 10000000"},
        BadFlag{"decide CHAIR --epsilon nan", "--epsilon: expected a number greater than 0"},
        BadFlag{"bogus", "mrs: unknown subcommand 'bogus'"}, BadFlag{"generate", "mrs: "}));

TEST(RejectsFlag, AHundredThousandDigitNumberIsNotEchoed) {
  // One argument may hold at most 128 KiB on Linux, so the flag gets 10^5 digits (the JSON readers get 10^6).
  TempDir dir;
  const auto digits = dir.write("n", std::string(100'000, '7'));
  const auto run = run_tool("generate chain --modules $(cat " + digits + ")");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(one_line(run.err));
  EXPECT_LT(run.err.size(), 200U) << run.err.substr(0, 200);
}

// --- Messages 14, 16, 17 ---------------------------------------------------------------------------------------------

TEST(InputMessages, NameWhatTheInputIsInOneLine) {
  TempDir dir;
  fs::create_directory(dir.path() / "folder");
  const auto nul = dir.file("nul.json");
  ASSERT_EQ(std::system(("printf '{\\n  \"format\": \\000}' > " + nul).c_str()), 0);
  (void)dir.write("bom.csv", "\xEF\xBB\xBFtemperature,salinity,humidity\n20,34.5,30\n");
  (void)dir.write("id.json", "{\"format\": \"mrs-design-1\", \"modules\": [{\"id\": \"a\\nb\"}, {\"id\": \"a\\nb\"}]}");
  struct Case {
    std::string command;
    std::string message;
  };
  const std::vector<Case> cases{
      {"show " + dir.file("folder"), dir.file("folder") + ": expected a file to read, found a directory"},
      {"decide " + dir.file("folder"), dir.file("folder") + ": expected a file to read, found a directory"},
      {"show " + nul, nul + ": line 2, column 13: expected text, found a NUL byte (binary data)"},
      {"show /bin/sh", "/bin/sh: line 1, column "},
      {"show " + dir.file("id.json"), "\\n"},
      {"plan - - <" + nul, "<stdin>"},
  };
  for (const Case& c : cases) {
    const auto run = run_tool(c.command);
    EXPECT_EQ(run.exit_code, 2) << c.command;
    EXPECT_EQ(run.out, "") << c.command;
    EXPECT_TRUE(one_line(run.err)) << c.command << ": " << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.command << ": " << run.err;
  }
  const auto twice = run_tool("plan - - < /dev/null");
  EXPECT_NE(twice.err.find("<stdin>"), std::string::npos) << twice.err;
  const auto bom = run_tool("decide " + dir.file("bom.csv"));
  EXPECT_EQ(bom.exit_code, 0) << bom.err;
}

TEST(InputMessages, StandardInputCanBeReadOnceAndSaysSo) {
  TempDir dir;
  const auto chair = dir.file("chair.json");
  ASSERT_EQ(run_tool("generate chair --modules 12 -o " + chair).exit_code, 0);
  const auto run = run_tool("plan - - <" + chair);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "mrs: <stdin>: standard input can be read only once; give a file for the other input\n");
}

// --- Silently wrong 7 and 8: plans are checked wherever they are read; the README's cluster line works
// -----------------

TEST(PlanInputs, RenderAndClusterRefuseAPlanTheCheckerRejects) {
  TempDir dir;
  const auto chair = dir.file("chair.json"), table = dir.file("table.json"), plan = dir.file("plan.json");
  ASSERT_EQ(run_tool("generate chair --modules 12 -o " + chair).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 12 -o " + table).exit_code, 0);
  ASSERT_EQ(run_tool("plan " + chair + " " + table + " --place overlap -o " + plan).exit_code, 0);
  ASSERT_EQ(run_tool("render " + chair + " --plan " + plan + " -o " + dir.file("ok.svg")).exit_code, 0);
  ASSERT_EQ(run_tool("cluster " + chair + " --energy 20 --plan " + plan).exit_code, 0);
  const std::string good = slurp(plan);
  // Each mutation breaks the plan in one way; a python-free edit by string replacement keeps the test small.
  struct Mutation {
    std::string name, from, to;
  };
  const auto first_to = good.find("\"to\"");
  ASSERT_NE(first_to, std::string::npos);
  const std::vector<Mutation> mutations{
      {"unverified", "\"verified\": true", "\"verified\": false"},
      {"wrong kind",
       good.find("\"kind\": \"slide\"") != std::string::npos ? "\"kind\": \"slide\"" : "\"kind\": \"convex\"",
       good.find("\"kind\": \"slide\"") != std::string::npos ? "\"kind\": \"convex\"" : "\"kind\": \"slide\""},
      {"far target", good.substr(first_to, good.find(']', first_to) - first_to + 1), "\"to\": [40, 40, 40]"},
  };
  for (const Mutation& m : mutations) {
    std::string text = good;
    const auto at = text.find(m.from);
    ASSERT_NE(at, std::string::npos) << m.name;
    text.replace(at, m.from.size(), m.to);
    const auto bad = dir.write("bad.json", text);
    for (const std::string& command : {"render " + chair + " --plan " + bad + " -o " + dir.file("bad.svg"),
                                       "cluster " + chair + " --energy 20 --plan " + bad}) {
      const auto run = run_tool(command);
      EXPECT_EQ(run.exit_code, 2) << m.name << ": " << command;
      EXPECT_EQ(run.out, "") << m.name;
      EXPECT_TRUE(one_line(run.err)) << run.err;
    }
    EXPECT_FALSE(fs::exists(dir.file("bad.svg"))) << m.name;
  }
}

TEST(PlanInputs, ClusterOnAGeneratedChairDefaultsTheEnergyAndSaysSo) {
  TempDir dir;
  const auto chair = dir.file("chair.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + chair).exit_code, 0);
  const auto run = run_tool("cluster " + chair + " --n 3 --N 3 --T 6 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"energy_note\": \"30 modules without energy start with 20 units"), std::string::npos)
      << run.out.substr(0, 400);
}

}  // namespace
}  // namespace mrs::testing
