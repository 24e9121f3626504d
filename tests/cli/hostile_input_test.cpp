// Hostile input, as a careless pipeline or a hostile user gives it: every bound on what iceplan
// reads gives exit 2 with a message naming the file (and line or key) and the limit, writes
// nothing, and answers at once instead of eating the machine's memory.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "input_file.hpp"
#include "scenario/yaml_reader.hpp"
#include "support/cli_runner.hpp"
#include "support/file_snapshot.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;

const std::string kScenario =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/b09_uncertainty_1target.yaml";
const fs::path kOfflinePlan = fs::path(ICEPLAN_TEST_DATA_DIR) / "export" / "b09_geo";
const fs::path kFlownPlan = fs::path(ICEPLAN_TEST_DATA_DIR) / "export" / "flown";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = testing::scratch_dir("hostile_" + name);
  fs::create_directories(dir);
  return dir;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Exit 2, every one of `parts` in the message.
void expect_bad_input(const CliRun& run, const std::vector<std::string>& parts) {
  EXPECT_EQ(run.exit_code, 2) << run.output;
  for (const std::string& part : parts) {
    EXPECT_NE(run.output.find(part), std::string::npos)
        << "'" << part << "' not in: " << run.output;
  }
}

// YAML anchors that each repeat the previous one ten times: `levels` lines, 10^levels values.
std::string alias_bomb(const std::string& indent, int levels) {
  std::string text = indent + "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i <= levels; ++i) {
    const std::string previous = "*a" + std::to_string(i - 1);
    text += indent + "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + previous;
    text += "]\n";
  }
  return text;
}

// `csv` with field `column` (from 0) of line `line` (from 1) replaced by `value`.
std::string with_field(std::string csv, int line, int column, const std::string& value) {
  std::size_t begin = 0;
  for (int l = 1; l < line; ++l) begin = csv.find('\n', begin) + 1;
  for (int c = 0; c < column; ++c) begin = csv.find(',', begin) + 1;
  const std::size_t end = csv.find_first_of(",\n", begin);
  return csv.replace(begin, end - begin, value);
}

// A copy of a plan directory with `file` replaced by `text`.
fs::path edited_plan(const std::string& name, const fs::path& source, const std::string& file,
                     const std::string& text) {
  const fs::path dir = fresh_dir(name) / "plan";
  fs::copy(source, dir);
  write_text(dir / file, text);
  return dir;
}

// `iceplan export` of the directory refuses it and writes no mission.
void expect_export_refused(const fs::path& plan, const std::vector<std::string>& parts) {
  const fs::path mission = plan.parent_path() / "mission.kml";
  expect_bad_input(run_cli("export " + plan.string() + " --format kml -o " + mission.string()),
                   parts);
  EXPECT_FALSE(fs::exists(mission));
}

// ---- Input files -----------------------------------------------------------------------------

TEST(HostileInput, EndlessScenarioFileIsBadInputNamingTheFile) {
  // /dev/zero never ends: read as it was, it took gigabytes and never answered.
  expect_bad_input(run_cli("check /dev/zero"), {"/dev/zero", "regular file"});
  expect_bad_input(run_cli("batch /dev/zero --list"), {"/dev/zero", "regular file"});
}

TEST(HostileInput, OversizedScenarioFileIsBadInputNamingTheLimit) {
  const fs::path big = fresh_dir("oversized") / "big.yaml";
  write_text(big, "# a comment, then a sparse hole\n");
  fs::resize_file(big, kMaxYamlFileBytes + 1);
  expect_bad_input(run_cli("check " + big.string()), {big.string(), "16 MiB"});
}

TEST(HostileInput, NumberOverflowInSummaryIsBadInputNotAnInternalError) {
  const fs::path dir = fresh_dir("overflow");
  const fs::path plan = dir / "plan";
  const CliRun solved = run_cli("solve " + kScenario + " --quiet --out " + plan.string());
  ASSERT_EQ(solved.exit_code, 0) << solved.output;
  std::string text = testing::text_of(plan / "summary.json");
  const std::string key = "\"objective_value\": ";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at + key.size(), text.find_first_of(",\n}", at + key.size()) - at - key.size(),
               "1e4000");
  write_text(plan / "summary.json", text);
  const fs::path mission = dir / "mission.geojson";
  expect_bad_input(run_cli("export " + plan.string() + " --format geojson --origin=75,-10 -o " +
                           mission.string()),
                   {"summary.json"});
  EXPECT_FALSE(fs::exists(mission));
}

// ---- YAML nesting and aliases ----------------------------------------------------------------

TEST(HostileInput, DeeplyNestedScenarioNamesTheLimit) {
  const fs::path file = fresh_dir("deep") / "deep.yaml";
  write_text(file,
             "name: deep\nfoo: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  expect_bad_input(run_cli("check " + file.string()),
                   {file.string() + ":2:", "nested more than 64 levels"});
  // Just past the limit, in block style, so that it is our bound and not the parser's.
  std::string block = "name: deep\n";
  for (int level = 0; level <= kMaxYamlDepth; ++level) {
    block += std::string(static_cast<std::size_t>(2 * level), ' ') + "k:\n";
  }
  write_text(file, block);
  expect_bad_input(run_cli("check " + file.string()), {file.string(), "nested more than 64"});
}

TEST(HostileInput, AliasBombInASweepAxisIsRefusedBeforeItExpands) {
  const fs::path dir = fresh_dir("bomb_axis");
  const fs::path sweep = dir / "bomb.sweep.yaml";
  write_text(sweep, "base: " + kScenario + "\noutput: " + (dir / "out").string() +
                        "\naxes:\n  solver.tol:\n" + alias_bomb("    ", 8));
  // Expanded, 10^9 values: it ran for minutes and took gigabytes.
  expect_bad_input(run_cli("batch " + sweep.string() + " --list"), {sweep.string() + ":", "alias"});
  expect_bad_input(run_cli("batch " + sweep.string()), {sweep.string() + ":", "alias"});
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(HostileInput, AliasBombInASweepSetIsRefused) {
  const fs::path dir = fresh_dir("bomb_set");
  const fs::path sweep = dir / "bomb.sweep.yaml";
  write_text(sweep, "base: " + kScenario + "\noutput: " + (dir / "out").string() +
                        "\nset:\n  solver.ipopt:\n" + alias_bomb("    ", 8));
  expect_bad_input(run_cli("batch " + sweep.string()), {sweep.string() + ":", "alias"});
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(HostileInput, AliasBombInASetOverrideNamesTheKey) {
  std::string value = "{a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";
  std::string previous = "a";
  for (const char* name : {"b", "c", "d", "e", "f", "g", "h"}) {
    value += std::string(", ") + name + ": &" + name + " [";
    for (int k = 0; k < 10; ++k) value += (k ? ", *" : "*") + previous;
    value += "]";
    previous = name;
  }
  value += "}";
  const fs::path out = fresh_dir("bomb_override") / "out";
  expect_bad_input(run_cli("solve " + kScenario + " --out " + out.string() +
                           " --set 'solver.ipopt=" + value + "'"),
                   {"--set", "solver.ipopt", "alias"});
  EXPECT_FALSE(fs::exists(out));
}

// ---- Problem size ----------------------------------------------------------------------------

TEST(HostileInput, ProblemTooLargeForMemoryIsRefusedBeforeAnythingIsAllocated) {
  const fs::path out = fresh_dir("too_large") / "out";
  // Millisecond segments: the horizon stays within its range (a day), the NLP does not.
  for (const char* segments : {"100000", "10000000"}) {
    const CliRun run = run_cli("solve " + kScenario + " --out " + out.string() +
                               " --set horizon.segments=" + std::string(segments) +
                               " --set horizon.segment_length_s=0.001");
    expect_bad_input(
        run, {kScenario, "solver.max_memory_mb", "horizon.segments = " + std::string(segments)});
    EXPECT_FALSE(fs::exists(out));
  }
  // 5000 targets: dense KKT stage blocks of 10010 rows.
  expect_bad_input(run_cli("check " + kScenario +
                           " --set 'targets=[{grid: {origin_north_m: 0, origin_east_m: 0, rows: "
                           "50, cols: 100, spacing_m: 10, name_prefix: g}}]'"),
                   {"solver.max_memory_mb", "5000 targets", "10010 rows"});
}

TEST(HostileInput, MemoryLimitIsTheScenariosToSet) {
  // 2000 segments (an estimated 56 MiB) fit the default, not 1 MiB, and 64 MiB again.
  const std::string large = "check " + kScenario + " --set horizon.segments=2000";
  EXPECT_EQ(run_cli(large).exit_code, 0);
  expect_bad_input(run_cli(large + " --set solver.max_memory_mb=1"),
                   {"solver.max_memory_mb", "within 1 MiB", "estimated 56 MiB"});
  EXPECT_EQ(run_cli(large + " --set solver.max_memory_mb=64").exit_code, 0);
  expect_bad_input(run_cli("check " + kScenario + " --set solver.max_memory_mb=0"),
                   {"solver.max_memory_mb", "[1, 1048576]"});
}

// ---- Plan directories ------------------------------------------------------------------------

TEST(HostileInput, PlanCsvLineLongerThanTheLimitIsRefused) {
  std::string waypoints = testing::text_of(kOfflinePlan / "waypoints.csv");
  waypoints.insert(waypoints.find('\n') + 1, std::string(kMaxCsvLineBytes + 10, '1'));
  const fs::path plan = edited_plan("long_line", kOfflinePlan, "waypoints.csv", waypoints);
  expect_export_refused(plan, {"waypoints.csv:2", "longer than 1 MiB"});
}

TEST(HostileInput, PlanFileLargerThanTheLimitIsRefusedUnread) {
  const fs::path plan = edited_plan("large_csv", kOfflinePlan, "inputs.csv",
                                    testing::text_of(kOfflinePlan / "inputs.csv"));
  fs::resize_file(plan / "inputs.csv", kMaxPlanFileBytes + 1);  // a sparse hole
  expect_export_refused(plan, {"inputs.csv", "at most 256 MiB"});
  const fs::path summary = edited_plan("large_json", kOfflinePlan, "summary.json",
                                       testing::text_of(kOfflinePlan / "summary.json"));
  fs::resize_file(summary / "summary.json", kMaxPlanFileBytes + 1);
  expect_export_refused(summary, {"summary.json", "at most 256 MiB"});
}

TEST(HostileInput, PlanFileThatIsAFifoIsRefusedWithoutBlocking) {
  const fs::path plan = fresh_dir("fifo") / "plan";
  fs::copy(kOfflinePlan, plan);
  fs::remove(plan / "uncertainty.csv");
  ASSERT_EQ(::mkfifo((plan / "uncertainty.csv").c_str(), 0600), 0);
  expect_export_refused(plan, {"uncertainty.csv", "regular file"});
}

TEST(HostileInput, WaypointsCutAtARowBoundaryDoNotExport) {
  // 19 of 31 rows, cut exactly after a line: every row is whole, summary.json says 30 segments.
  std::istringstream full(testing::text_of(kOfflinePlan / "waypoints.csv"));
  std::string cut;
  std::string line;
  for (int i = 0; i < 20 && std::getline(full, line); ++i) cut += line + "\n";
  const fs::path plan = edited_plan("cut_rows", kOfflinePlan, "waypoints.csv", cut);
  fs::remove(plan / "inputs.csv");
  fs::remove(plan / "uncertainty.csv");
  expect_export_refused(plan, {"waypoints.csv has 19 rows", "30 segments", "partial"});
}

TEST(HostileInput, FlownPathCutShortOfTheFlightDoesNotExport) {
  std::istringstream full(testing::text_of(kFlownPlan / "flown.csv"));
  std::string cut;
  std::string line;
  std::getline(full, line);
  cut += line + "\n";
  while (std::getline(full, line) && std::stod(line.substr(0, line.find(','))) <= 10.0) {
    cut += line + "\n";
  }
  const fs::path plan = edited_plan("cut_flight", kFlownPlan, "flown.csv", cut);
  expect_export_refused(plan, {"flown.csv ends at t = 10 s", "lasted 30 s", "truncated"});
}

TEST(HostileInput, NotANumberInAnyExportedColumnIsRefused) {
  // Line 5's acceleration (after node and t_s) becomes nan.
  const std::string inputs = with_field(testing::text_of(kOfflinePlan / "inputs.csv"), 5, 2, "nan");
  const fs::path plan = edited_plan("nan_input", kOfflinePlan, "inputs.csv", inputs);
  expect_export_refused(plan, {"inputs.csv:5", "finite number", "nan"});
}

TEST(HostileInput, RowsOutOfTimeOrderAreRefused) {
  // Node 3's time (line 5) becomes node 1's.
  const std::string waypoints =
      with_field(testing::text_of(kOfflinePlan / "waypoints.csv"), 5, 1, "1");
  const fs::path plan = edited_plan("time_order", kOfflinePlan, "waypoints.csv", waypoints);
  expect_export_refused(plan, {"waypoints.csv:5", "t_s", "expected a time after 2"});
}

}  // namespace
}  // namespace iceplan
