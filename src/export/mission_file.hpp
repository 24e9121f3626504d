// Where an export's mission file goes, and when iceplan may replace a file already there: the
// rule of output directories (iceplan never overwrites a file it did not write) for one file.
#pragma once

#include <string>

#include "iceplan/export.hpp"

namespace iceplan {

// Lists, one name a line, the mission files iceplan wrote into a plan directory that is not
// iceplan's own (one without OutputDirectory's marker, e.g. a copy of a plan's files).
inline constexpr const char* kExportRecordFile = ".iceplan-exports";

struct MissionFileTarget {
  std::string plan_directory;
  std::string output;  // -o FILE; "" for plan_directory/mission.<ext>
  ExportFormat format = ExportFormat::kQgcPlan;
  bool force = false;  // --force: replace an existing file whoever wrote it
};

// The path the mission file will have. Throws InputError, before anything is written, when the
// path is a symbolic link or not a regular file, or holds a file iceplan may not replace: an
// existing -o FILE, or a mission.<ext> in a directory that is not iceplan's and whose record
// does not name it (both allowed with --force).
std::string checked_mission_path(const MissionFileTarget& target);

// Writes `text` atomically to checked_mission_path(target) and, in a plan directory that is
// not iceplan's, records the default mission file as iceplan's. Returns the path written.
std::string write_mission_file(const MissionFileTarget& target, const std::string& text);

}  // namespace iceplan
