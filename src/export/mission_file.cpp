#include "iceplan/export.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/writers.hpp"
#include "output/staged_file.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

// A record lists at most the four default mission files; anything much larger is not one.
constexpr std::uintmax_t kMaxExportRecordBytes = 4096;

bool is_regular_file_here(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(path, ec));
}

bool directory_is_iceplans(const fs::path& directory) {
  return is_regular_file_here(directory / OutputDirectory::kMarker);
}

// The names the record lists; none when there is no record (require_replaceable() has refused
// a record that is a link or not a regular file).
std::vector<std::string> recorded_exports(const fs::path& record) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!is_regular_file_here(record)) return names;
  if (fs::file_size(record, ec) > kMaxExportRecordBytes || ec) {
    throw InputError("'" + record.string() + "' is not a record of iceplan's (over " +
                     std::to_string(kMaxExportRecordBytes) + " bytes); remove it");
  }
  std::ifstream in(record);
  for (std::string line; std::getline(in, line);) names.push_back(line);
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::string checked_mission_path(const MissionFileDestination& destination) {
  const fs::path directory(destination.plan_directory);
  const bool default_path = destination.output.empty();
  const std::string name = default_export_file_name(destination.format, destination.uav);
  const std::string path = default_path ? (directory / name).string() : destination.output;
  require_replaceable(path);
  if (default_path) require_replaceable(directory / kExportRecordFile);
  std::error_code ec;
  if (destination.force || !fs::exists(fs::symlink_status(path, ec))) return path;
  if (!default_path) {
    throw InputError(path +
                     ": exists, and iceplan does not replace a file it may not have written; "
                     "choose another -o FILE or pass --force");
  }
  if (directory_is_iceplans(directory) ||
      contains(recorded_exports(directory / kExportRecordFile), name)) {
    return path;
  }
  throw InputError(path + ": exists, and iceplan may not have written it ('" +
                   destination.plan_directory + "' has no " + OutputDirectory::kMarker +
                   " and its " + kExportRecordFile +
                   " does not name the file); choose -o FILE or pass --force");
}

std::string write_mission_file(const MissionFileDestination& destination, const std::string& text) {
  const std::string path = checked_mission_path(destination);
  write_file_atomically(path, text);
  const fs::path directory(destination.plan_directory);
  if (destination.output.empty() && !directory_is_iceplans(directory)) {
    const fs::path record = directory / kExportRecordFile;
    std::vector<std::string> names = recorded_exports(record);
    const std::string name = default_export_file_name(destination.format, destination.uav);
    if (!contains(names, name)) {
      names.push_back(name);
      std::string lines;
      for (const std::string& n : names) lines += n + '\n';
      write_file_atomically(record.string(), lines);
    }
  }
  return path;
}

}  // namespace iceplan
