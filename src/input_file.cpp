#include "input_file.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace iceplan {

std::string byte_count(std::uintmax_t bytes) {
  constexpr std::uintmax_t kMiB = 1024u * 1024u;
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

FileText read_regular_file(const std::string& path, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  FileText file;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) {
    file.problem = "cannot open file: it does not exist";
    return file;
  }
  if (fs::is_directory(status)) {
    file.problem = "cannot open file: it is a directory";
    return file;
  }
  if (!fs::is_regular_file(status)) {
    file.problem = "expected a regular file, not a device, fifo or socket";
    return file;
  }
  const std::string too_large = "expected a file of at most " + byte_count(max_bytes) + ", got ";
  const std::uintmax_t size = fs::file_size(path, error);
  if (!error && size > max_bytes) {
    file.problem = too_large + std::to_string(size) + " bytes";
    return file;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    file.problem = "cannot open file";
    return file;
  }
  // Read in chunks up to one byte past the limit: a file that grew since its size was taken, or
  // whose size the file system does not know, is still refused.
  std::string text;
  if (!error) text.reserve(static_cast<std::size_t>(size));
  char chunk[65536];
  while (in && text.size() <= max_bytes) {
    in.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    file.problem = "cannot read file";
    return file;
  }
  if (text.size() > max_bytes) {
    file.problem = too_large + "more while it was read";
    return file;
  }
  file.text = std::move(text);
  return file;
}

}  // namespace iceplan
