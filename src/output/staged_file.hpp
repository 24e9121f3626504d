// Writing a file so that a crash, a full disk or a hostile directory never leaves a half-written
// file and never writes into a file iceplan did not create: the content goes to a fresh temporary
// name beside the final one (created exclusively, so a symbolic link or a user's file of that
// name is never opened), is flushed to disk, and is renamed into place only when whole.
#pragma once

#include <filesystem>
#include <string>

namespace iceplan {

// Throws InputError when `path` exists and is not a regular file: a symbolic link (iceplan
// neither writes through one nor replaces it), a directory, a device or a pipe.
void require_replaceable(const std::filesystem::path& path);

// The content of one file, written whole under a temporary name in the final file's directory
// (".NAME.iceplan-PID-RANDOM.tmp", mode 0666 minus the umask) and not yet visible as NAME.
// Throws OutputError when it cannot be written whole (nothing is left behind then).
class StagedFile {
 public:
  StagedFile(std::filesystem::path final_path, const std::string& content);
  ~StagedFile();  // removes the temporary file unless it was committed
  StagedFile(StagedFile&& other) noexcept;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  StagedFile& operator=(StagedFile&&) = delete;

  // Renames the temporary file into place (OutputError when the rename fails).
  void commit();

  const std::filesystem::path& final_path() const { return final_path_; }

 private:
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;  // empty once committed or moved from
};

// Makes the renames into `directory` survive a power cut (fsync of the directory); best effort,
// as some file systems cannot sync a directory.
void sync_directory(const std::filesystem::path& directory);

}  // namespace iceplan
