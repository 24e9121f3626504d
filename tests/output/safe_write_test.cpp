// Safe writes on a hostile file system: temporary files created exclusively under fresh names
// (a link or a user's file where the old fixed `.tmp` name was is never touched), no write
// through or over a symbolic link, nothing left behind, and the umask respected. The cases of
// issue 12 ("Why", 1) as a user would meet them, through the CLI.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "iceplan/errors.hpp"
#include "iceplan/writers.hpp"
#include "support/cli_runner.hpp"
#include "support/file_snapshot.hpp"

namespace {

namespace fs = std::filesystem;
using iceplan::testing::CliRun;
using iceplan::testing::run_cli;
using iceplan::testing::snapshot_of;
using iceplan::testing::text_of;

const fs::path kPlanDir = fs::path(ICEPLAN_TEST_DATA_DIR) / "export" / "b09_geo";
const std::string kScenario =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/b09_uncertainty_1target.yaml";
const std::string kVictimText = "a file of the user's that no link may lead iceplan to\n";

// A scratch directory holding a copy of a plan directory (PLAN/) and a victim file.
fs::path hostile_dir(const std::string& name) {
  const fs::path dir = iceplan::testing::scratch_dir("safe_write_" + name);
  fs::create_directories(dir);
  fs::copy(kPlanDir, dir / "PLAN");
  std::ofstream(dir / "victim.txt") << kVictimText;
  return dir;
}

// DIR/OUT as an earlier iceplan solve leaves it: with the marker.
fs::path iceplans_output_directory(const fs::path& dir) {
  const fs::path out = dir / "OUT";
  fs::create_directory(out);
  std::ofstream(out / iceplan::OutputDirectory::kMarker) << "";
  return out;
}

bool has_temp_files(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().extension() == ".tmp" &&
        entry.path().filename().string().find(".iceplan-") != std::string::npos) {
      return true;
    }
  }
  return false;
}

TEST(SafeWrite, ExportNeverWritesThroughALinkOrAUsersFileAtTheOldTempName) {
  const fs::path dir = hostile_dir("old_temp_names");
  fs::create_symlink("victim.txt", dir / "sym.kml.tmp");
  std::ofstream(dir / "new.kml.tmp") << "the user's own .tmp\n";
  for (const char* name : {"sym.kml", "new.kml"}) {
    const CliRun run =
        run_cli("export " + (dir / "PLAN").string() + " --format kml -o " + (dir / name).string());
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(text_of(dir / name).find("</kml>"), std::string::npos) << name;
  }
  EXPECT_EQ(text_of(dir / "victim.txt"), kVictimText);
  EXPECT_EQ(fs::read_symlink(dir / "sym.kml.tmp"), "victim.txt");
  EXPECT_EQ(text_of(dir / "new.kml.tmp"), "the user's own .tmp\n");
  EXPECT_FALSE(has_temp_files(dir));
  fs::remove_all(dir);
}

TEST(SafeWrite, ExportRefusesAnOutputFileThatIsALinkOrNotARegularFileEvenWithForce) {
  const fs::path dir = hostile_dir("final_link");
  fs::create_symlink("victim.txt", dir / "link.kml");
  fs::create_symlink("no-such-file", dir / "dangling.kml");
  ASSERT_EQ(mkfifo((dir / "fifo.kml").c_str(), 0600), 0);
  fs::create_directory(dir / "folder.kml");
  const auto before = snapshot_of(dir);
  for (const char* name : {"link.kml", "dangling.kml", "fifo.kml", "folder.kml"}) {
    for (const char* force : {"", " --force"}) {
      const CliRun run = run_cli("export " + (dir / "PLAN").string() + " --format kml -o " +
                                 (dir / name).string() + force);
      EXPECT_EQ(run.exit_code, 2) << name << force << ": " << run.output;
      EXPECT_NE(run.output.find((dir / name).string()), std::string::npos) << run.output;
      const bool link = std::string(name).find("link") != std::string::npos ||
                        std::string(name).find("dangling") != std::string::npos;
      EXPECT_NE(run.output.find(link ? "symbolic link" : "not a regular file"), std::string::npos)
          << run.output;
    }
  }
  EXPECT_EQ(snapshot_of(dir), before);  // nothing written, the victim and the links unchanged
  fs::remove_all(dir);
}

TEST(SafeWrite, SolveNeverWritesThroughALinkAtTheOldTempNameOfItsOutputDirectory) {
  const fs::path dir = hostile_dir("solve_old_temp");
  const fs::path out = iceplans_output_directory(dir);
  fs::create_symlink("../victim.txt", out / ".waypoints.csv.tmp");
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(text_of(dir / "victim.txt"), kVictimText);
  EXPECT_EQ(fs::read_symlink(out / ".waypoints.csv.tmp"), "../victim.txt");
  EXPECT_EQ(text_of(out / "waypoints.csv").rfind("node,t_s,", 0), 0u);
  EXPECT_FALSE(fs::exists(out / iceplan::OutputDirectory::kWritingMarker));
  EXPECT_FALSE(has_temp_files(dir));
  fs::remove_all(dir);
}

TEST(SafeWrite, SolveRefusesAnOutputFileThatIsALinkAndWritesNothing) {
  const fs::path dir = hostile_dir("solve_final_link");
  const fs::path out = iceplans_output_directory(dir);
  fs::create_symlink("../victim.txt", out / "inputs.csv");
  const auto before = snapshot_of(dir);
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find((out / "inputs.csv").string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("symbolic link"), std::string::npos) << run.output;
  EXPECT_EQ(snapshot_of(dir), before);
  fs::remove_all(dir);
}

TEST(SafeWrite, AMarkerThatIsALinkDoesNotMakeADirectoryIceplans) {
  const fs::path dir = hostile_dir("marker_link");
  const fs::path out = dir / "OUT";
  fs::create_directory(out);
  fs::create_symlink("../victim.txt", out / iceplan::OutputDirectory::kMarker);
  const auto before = snapshot_of(dir);
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(iceplan::OutputDirectory::kMarker), std::string::npos) << run.output;
  EXPECT_EQ(snapshot_of(dir), before);
  fs::remove_all(dir);
}

// A set cut short between its renames leaves the writing marker: the directory's files may be
// of two runs, and export says so instead of reading them as one.
TEST(SafeWrite, ExportRefusesADirectoryWhoseLastWriteWasCutShort) {
  const fs::path dir = hostile_dir("cut_short");
  std::ofstream(dir / "PLAN" / iceplan::OutputDirectory::kWritingMarker) << "waypoints.csv\n";
  const auto before = snapshot_of(dir);
  const CliRun run = run_cli("export " + (dir / "PLAN").string() + " --format qgc");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(iceplan::OutputDirectory::kWritingMarker), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("cut short"), std::string::npos) << run.output;
  EXPECT_EQ(snapshot_of(dir), before);
  fs::remove_all(dir);
}

TEST(SafeWrite, FilesGetTheUmasksModeAndLeaveNoTemporaryBehind) {
  const fs::path dir = iceplan::testing::scratch_dir("safe_write_umask");
  fs::create_directories(dir);
  const mode_t previous = umask(027);
  iceplan::write_file_atomically((dir / "one.txt").string(), "one\n");
  iceplan::OutputDirectory((dir / "OUT").string())
      .write_files({{"a.csv", "a\n"}, {"b.csv", "b\n"}});
  umask(previous);
  for (const char* name : {"one.txt", "OUT/a.csv", "OUT/b.csv", "OUT/.iceplan-output"}) {
    struct stat info {};
    ASSERT_EQ(stat((dir / name).c_str(), &info), 0) << name;
    EXPECT_EQ(info.st_mode & 0777, 0640u) << name;
  }
  EXPECT_EQ(text_of(dir / "OUT" / "b.csv"), "b\n");
  EXPECT_FALSE(fs::exists(dir / "OUT" / iceplan::OutputDirectory::kWritingMarker));
  EXPECT_FALSE(has_temp_files(dir));
  fs::remove_all(dir);
}

TEST(SafeWrite, AFileSetWithALinkAmongItsNamesIsRefusedBeforeAnyIsWritten) {
  const fs::path dir = iceplan::testing::scratch_dir("safe_write_set");
  fs::create_directories(dir);
  const iceplan::OutputDirectory out(dir.string());
  out.write_files({{"a.csv", "old a\n"}, {"b.csv", "old b\n"}});
  fs::remove(dir / "b.csv");
  fs::create_symlink("a.csv", dir / "b.csv");
  const auto before = snapshot_of(dir);
  EXPECT_THROW(out.write_files({{"a.csv", "new a\n"}, {"b.csv", "new b\n"}}), iceplan::InputError);
  EXPECT_EQ(snapshot_of(dir), before);
  fs::remove_all(dir);
}

}  // namespace
