#include "output/staged_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <random>
#include <utility>

#include "iceplan/errors.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

// Enough of the final name to recognise the temporary by, short enough that the temporary's
// name stays within NAME_MAX (255) whatever the final name's length.
constexpr std::size_t kTempNameStemChars = 120;
// O_EXCL fails on a name that exists; a fresh random name is tried then, this many times.
constexpr int kTempNameAttempts = 64;

std::string error_text(int error) { return std::strerror(error); }

fs::path temp_path_for(const fs::path& final_path, std::uint64_t random) {
  const std::string stem = final_path.filename().string().substr(0, kTempNameStemChars);
  return final_path.parent_path() /
         fmt::format(".{}.iceplan-{}-{:016x}.tmp", stem, static_cast<long>(getpid()), random);
}

// Writes all of `content` to `fd`, flushes it to disk and closes it; the errno of the first
// failure, 0 when everything succeeded.
int write_sync_close(int fd, const std::string& content) {
  int error = 0;
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0 && error == 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno != EINTR) error = errno;
      continue;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  return error;
}

}  // namespace

void require_replaceable(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (ec || status.type() == fs::file_type::not_found || fs::is_regular_file(status)) return;
  if (fs::is_symlink(status)) {
    throw InputError("'" + path.string() +
                     "' is a symbolic link: iceplan neither writes through nor replaces one; "
                     "give the path of a regular file, or remove the link");
  }
  throw InputError("'" + path.string() + "' exists and is not a regular file (" +
                   (fs::is_directory(status) ? "a directory" : "a device, pipe or socket") +
                   "); choose another path");
}

StagedFile::StagedFile(fs::path final_path, const std::string& content)
    : final_path_(std::move(final_path)) {
  std::random_device entropy;
  int fd = -1;
  int error = 0;
  for (int attempt = 0; attempt < kTempNameAttempts && fd < 0; ++attempt) {
    const std::uint64_t random = (std::uint64_t{entropy()} << 32) ^ entropy();
    temp_path_ = temp_path_for(final_path_, random);
    // 0666: the umask decides the rest, as for any file a program creates.
    fd = ::open(temp_path_.c_str(), O_CREAT | O_EXCL | O_NOFOLLOW | O_WRONLY | O_CLOEXEC, 0666);
    error = fd < 0 ? errno : 0;
    if (fd < 0 && error != EEXIST) break;
  }
  if (fd < 0) {
    const fs::path attempted = std::exchange(temp_path_, {});
    throw OutputError(fmt::format("cannot create '{}' (for '{}'): {}", attempted.string(),
                                  final_path_.string(), error_text(error)));
  }
  error = write_sync_close(fd, content);
  if (error != 0) {
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
    throw OutputError(
        fmt::format("cannot write '{}': {}", final_path_.string(), error_text(error)));
  }
}

StagedFile::~StagedFile() {
  if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : final_path_(std::move(other.final_path_)), temp_path_(std::exchange(other.temp_path_, {})) {}

void StagedFile::commit() {
  // rename() replaces a link at final_path_ rather than following it; require_replaceable()
  // has refused links already, so this only matters for one created since.
  if (::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const int error = errno;
    throw OutputError(fmt::format("cannot rename '{}' into '{}': {}", temp_path_.string(),
                                  final_path_.string(), error_text(error)));
  }
  temp_path_.clear();
}

void sync_directory(const fs::path& directory) {
  const int fd =
      ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace iceplan
