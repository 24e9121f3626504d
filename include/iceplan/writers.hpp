// Output files: CSV and summary.json with round-trip numbers (format_number, src/text.hpp), each
// written completely or not at all, into directories that iceplan owns.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "iceplan/team.hpp"

namespace iceplan {

// Writes `content` to a fresh temporary name beside `path` (created exclusively, never through a
// link, flushed to disk) and renames it into place: the file is complete or untouched, and a
// user's PATH.tmp is never touched. For a single file anywhere (an export's -o FILE);
// OutputDirectory stages a whole set. InputError when the directory is missing or `path` is a
// symbolic link or not a regular file; OutputError when it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// A directory iceplan may write into: created by iceplan (it leaves a marker file there),
// or empty. Anything else is a user's directory: InputError, nothing touched.
class OutputDirectory {
 public:
  static constexpr const char* kMarker = ".iceplan-output";
  // Present only while a set of files is being renamed into place: after a crash it says that
  // the files it lists may be a mix of the previous set and the new one.
  static constexpr const char* kWritingMarker = ".iceplan-writing";
  explicit OutputDirectory(std::string path);  // checks; creates the directory when absent

  const std::string& path() const { return path_; }

  // Writes every file to a temporary name first, then renames them all into place, so a
  // failure leaves the previous files, never a half-written one (InputError, nothing written,
  // when one of the names is a symbolic link or not a regular file).
  void write_files(const std::vector<std::pair<std::string, std::string>>& name_and_content) const;

 private:
  std::string path_;
};

// InputError when an earlier write of a file set into `directory` was cut short (its writing
// marker is still there), so that its files are not read as one run's.
void require_complete_output(const std::string& directory);

// The contents of waypoints.csv, inputs.csv, uncertainty.csv (when modelled),
// simulation.csv and summary.json (docs/outputs.md).
std::vector<std::pair<std::string, std::string>> solve_output_files(const Scenario& scenario,
                                                                    const Solution& solution,
                                                                    const PlanReport& report);

void write_solve_outputs(const std::string& directory, const Scenario& scenario,
                         const Solution& solution, const PlanReport& report);

// A team plan (solution.team): each UAV's one-UAV file set (solve_output_files of its views,
// uav_scenario and uav_solution) into <directory>/<name>/, then team_summary.json (docs/outputs.md)
// into <directory>, last: its presence says every UAV's set was written.
void write_team_outputs(const std::string& directory, const Scenario& scenario,
                        const Solution& solution, const TeamReport& report);

// The UAVs' file-set directories (relative to `directory`) of the team plan in `directory`, as
// its team_summary.json lists them; empty when it holds none (a one-UAV plan). InputError naming
// the file when it cannot be read as one.
std::vector<std::string> team_directories(const std::string& directory);

}  // namespace iceplan
