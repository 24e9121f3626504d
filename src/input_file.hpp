// Reading files that come from outside: every input is bounded before it is read, so that an
// endless device, a fifo or a huge file by mistake gets a message instead of the machine's
// memory. The limits, each named where a message quotes it (docs/outputs.md lists them):
#pragma once

#include <cstdint>
#include <string>

namespace iceplan {

// Scenario and sweep files are hand-written and a GeoJSON of targets a short list.
inline constexpr std::uintmax_t kMaxYamlFileBytes = 16u * 1024u * 1024u;
// A plan directory's CSV and JSON files: a two-hour online flight writes about 15 MiB.
inline constexpr std::uintmax_t kMaxPlanFileBytes = 256u * 1024u * 1024u;
// One line of a plan CSV: uncertainty.csv's header names every target (at most 10000).
inline constexpr std::uintmax_t kMaxCsvLineBytes = 1024u * 1024u;

// The whole text of the regular file `path` if it has at most `max_bytes`; otherwise `problem`
// says what is wrong ("expected a regular file, ...") and `text` is empty. The size is checked
// before reading and again while reading, since a file may grow in between.
struct FileText {
  std::string text;
  std::string problem;
  bool ok() const { return problem.empty(); }
};
FileText read_regular_file(const std::string& path, std::uintmax_t max_bytes);

// "16 MiB", "1 MiB", "4096 bytes": a limit as a message quotes it.
std::string byte_count(std::uintmax_t bytes);

}  // namespace iceplan
