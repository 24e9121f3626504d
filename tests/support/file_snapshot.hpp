// What a directory holds, to assert that a command wrote nothing and changed no file: every
// entry under it (recursively) by relative path, with a regular file's content and a link's
// target (never followed).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace iceplan::testing {

using DirectorySnapshot = std::map<std::string, std::string>;

inline DirectorySnapshot snapshot_of(const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  DirectorySnapshot entries;
  if (!fs::exists(fs::symlink_status(directory))) return entries;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(directory)) {
    const std::string name = fs::relative(entry.path(), directory).string();
    const fs::file_status status = fs::symlink_status(entry.path());
    if (fs::is_symlink(status)) {
      entries[name] = "link to " + fs::read_symlink(entry.path()).string();
    } else if (fs::is_regular_file(status)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream content;
      content << in.rdbuf();
      entries[name] = "file: " + content.str();
    } else {
      entries[name] = fs::is_directory(status) ? "directory" : "special file";
    }
  }
  return entries;
}

// A file's whole content ("" when it cannot be read).
inline std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

}  // namespace iceplan::testing
