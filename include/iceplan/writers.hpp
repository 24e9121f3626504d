// Output files: CSV and summary.json with round-trip numbers (format_number, src/text.hpp), each
// written completely or not at all, into directories that iceplan owns.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

// Writes `path` + ".tmp" and renames it into place: the file is complete or untouched. For a
// single file anywhere (an export's -o FILE); OutputDirectory stages a whole set.
void write_file_atomically(const std::string& path, const std::string& content);

// A directory iceplan may write into: created by iceplan (it leaves a marker file there),
// or empty. Anything else is a user's directory: InputError, nothing touched.
class OutputDirectory {
 public:
  static constexpr const char* kMarker = ".iceplan-output";
  explicit OutputDirectory(std::string path);  // checks; creates the directory when absent

  const std::string& path() const { return path_; }

  // Writes every file to a temporary name first, then renames them all into place, so a
  // failure leaves the previous files, never a half-written one.
  void write_files(const std::vector<std::pair<std::string, std::string>>& name_and_content) const;

 private:
  std::string path_;
};

// The contents of waypoints.csv, inputs.csv, uncertainty.csv (when modelled),
// simulation.csv and summary.json (docs/outputs.md).
std::vector<std::pair<std::string, std::string>> solve_output_files(const Scenario& scenario,
                                                                    const Solution& solution,
                                                                    const PlanReport& report);

void write_solve_outputs(const std::string& directory, const Scenario& scenario,
                         const Solution& solution, const PlanReport& report);

}  // namespace iceplan
