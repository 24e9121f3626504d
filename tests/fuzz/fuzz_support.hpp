// What the libFuzzer targets share: the input as text cut into named sections, a scratch
// directory of the process's own for the files a target must read from disk, and the rule
// that bad input may end only in iceplan's own input errors (ScenarioError, InputError):
// any other exception escapes to libFuzzer, which reports it as a crash with the input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"

namespace iceplan::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

struct Section {
  std::string name;  // the rest of the marker line
  std::string body;  // up to the next marker line
};

// Cuts `text` at lines that begin with `marker` (e.g. "#file "): each such line opens a section
// named by the rest of the line; text before the first marker is a section named "".
inline std::vector<Section> sections_of(const std::string& text, const std::string& marker) {
  std::vector<Section> sections(1);
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    if (line.compare(0, marker.size(), marker) == 0) {
      sections.push_back({line.substr(marker.size()), ""});
    } else {
      sections.back().body += line;
      if (end < text.size()) sections.back().body += '\n';
    }
    at = end + 1;
  }
  return sections;
}

// The lines of `text`, without their '\n'.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

// A directory of this process's own under the temp dir, removed when the process exits.
inline const std::filesystem::path& scratch_directory() {
  static const std::filesystem::path directory = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "iceplan-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_directory(), ignored);
    });
    return std::filesystem::path(pattern);
  }();
  return directory;
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// Runs `call`: bad input must end in iceplan's input errors, which are the expected outcome of
// most inputs; anything else is left to escape.
template <typename Call>
void expect_only_input_errors(Call&& call) {
  try {
    call();
  } catch (const ScenarioError&) {
  } catch (const InputError&) {
  }
}

}  // namespace iceplan::fuzz
