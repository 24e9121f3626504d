#include "output/csv.hpp"

#include <algorithm>
#include <utility>

#include "iceplan/errors.hpp"
#include "input_file.hpp"

namespace iceplan {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string where(const std::string& file, int line) { return file + ":" + std::to_string(line); }

}  // namespace

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (c > 0) out += ',';
    out += csv_field(cells[c]);
  }
  out += '\n';
  return out;
}

std::string to_csv(const CsvTable& table) {
  std::string out = csv_line(table.columns);
  for (const auto& row : table.rows) out += csv_line(row);
  return out;
}

CsvTable parse_csv(std::string_view text, const std::string& file) {
  CsvTable table;
  bool header = true;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  bool blank = true;  // nothing but '\r' on the row so far
  int line = 1;
  int row_line = 1;
  int quote_line = 0;
  const auto end_row = [&] {
    row.push_back(std::move(field));
    field.clear();
    if (header) {
      table.columns = std::move(row);
      header = false;
    } else if (row.size() != table.columns.size()) {
      throw InputError(where(file, row_line) + ": " + std::to_string(row.size()) +
                       " fields, the header has " + std::to_string(table.columns.size()) +
                       ": the file is truncated or not iceplan's");
    } else {
      table.rows.push_back(std::move(row));
      table.lines.push_back(row_line);
    }
    row.clear();
  };
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (i - line_start >= kMaxCsvLineBytes) {
      throw InputError(where(file, line) + ": a line longer than " + byte_count(kMaxCsvLineBytes) +
                       "; expected lines of an iceplan CSV file");
    }
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    }
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '\n') {
      if (!blank) end_row();
      field.clear();
      blank = true;
      row_line = line;
      continue;
    }
    if (c == '\r') continue;  // CRLF files read as LF ones
    blank = false;
    if (c == '"') {
      quoted = true;
      quote_line = line;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (quoted) throw InputError(where(file, quote_line) + ": a quoted field that never ends");
  if (!blank) end_row();
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  const FileText file = read_regular_file(path, kMaxPlanFileBytes);
  if (!file.ok()) throw InputError("'" + path + "': " + file.problem);
  return parse_csv(file.text, path);
}

}  // namespace iceplan
