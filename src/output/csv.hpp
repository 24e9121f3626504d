// The one CSV reader and writer: a header row, then rows of fields, a field quoted (RFC 4180)
// only when it holds a comma, a quote or a line break. Reading checks every row against the
// header and names the file and line of one that does not fit.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace iceplan {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // where each row starts in the file read (1-based); empty when built

  std::optional<std::size_t> column(const std::string& name) const;
};

// One line of a CSV file, its '\n' included.
std::string csv_line(const std::vector<std::string>& cells);

// The header and the rows.
std::string to_csv(const CsvTable& table);

// `text` as a table; blank lines are skipped. InputError "FILE:LINE: ..." for a line longer
// than kMaxCsvLineBytes (input_file.hpp), a row with
// another number of fields than the header or a quoted field that never ends.
CsvTable parse_csv(std::string_view text, const std::string& file);

// The same for a file; InputError when it cannot be read, is not a regular file, is larger
// than kMaxPlanFileBytes or has a line longer than kMaxCsvLineBytes (input_file.hpp).
CsvTable read_csv_file(const std::string& path);

}  // namespace iceplan
