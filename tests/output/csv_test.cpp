// The one CSV reader and writer (src/output/csv.hpp).
#include "output/csv.hpp"
#include "input_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"

namespace iceplan {
namespace {

// The InputError's message, or "" when `read` throws none.
std::string input_error(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(Csv, RoundTripsEveryFieldWhateverItHolds) {
  CsvTable table;
  table.columns = {"name", "note", "value"};
  table.rows = {{"plain", "", "1.5"},
                {"a,b", "say \"hi\"", "-0"},
                {"two\nlines", "cr\rinside", ""},
                {"\"", ",", "\"\""}};
  const CsvTable back = parse_csv(to_csv(table), "t.csv");
  EXPECT_EQ(back.columns, table.columns);
  EXPECT_EQ(back.rows, table.rows);
}

TEST(Csv, QuotesOnlyFieldsWithACommaAQuoteOrALineBreak) {
  EXPECT_EQ(csv_line({"a", "b c", "1e-08"}), "a,b c,1e-08\n");
  EXPECT_EQ(csv_line({"x,y", "say \"hi\"", "two\nlines", ""}),
            "\"x,y\",\"say \"\"hi\"\"\",\"two\nlines\",\n");
  EXPECT_EQ(csv_line({}), "\n");
}

TEST(Csv, NumbersTheLineEachRowStartsOnAndSkipsBlankLines) {
  const CsvTable table = parse_csv("a,b\r\n1,2\r\n\n\"multi\nline\",3\n4,5", "t.csv");
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.columns, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"multi\nline", "3"}));
  EXPECT_EQ(table.rows[2], (std::vector<std::string>{"4", "5"}));  // no final line break
  EXPECT_EQ(table.lines, (std::vector<int>{2, 4, 6}));
  EXPECT_EQ(table.column("b"), 1u);
  EXPECT_FALSE(table.column("c").has_value());
}

TEST(Csv, EmptyTextHasNoColumns) {
  EXPECT_TRUE(parse_csv("", "t.csv").columns.empty());
  const CsvTable header_only = parse_csv("a,b\n", "t.csv");
  EXPECT_EQ(header_only.columns.size(), 2u);
  EXPECT_TRUE(header_only.rows.empty());
}

TEST(Csv, ARowThatDoesNotFitTheHeaderNamesItsFileAndLine) {
  EXPECT_EQ(input_error([] { parse_csv("a,b\n1,2\n\n3\n", "t.csv"); }),
            "t.csv:4: 1 fields, the header has 2: the file is truncated or not iceplan's");
  EXPECT_EQ(input_error([] { parse_csv("a,b\n1,2,3\n", "t.csv"); }),
            "t.csv:2: 3 fields, the header has 2: the file is truncated or not iceplan's");
  EXPECT_EQ(input_error([] { parse_csv("a,b\n1,2\n\"open,3\n4,5\n", "t.csv"); }),
            "t.csv:3: a quoted field that never ends");
}

TEST(Csv, ReadsAFileAndSaysWhenItCannot) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "iceplan_csv_test.csv";
  std::ofstream(path, std::ios::binary) << "t_s,north_m\n0,1\n";
  const CsvTable table = read_csv_file(path.string());
  EXPECT_EQ(table.rows, (std::vector<std::vector<std::string>>{{"0", "1"}}));
  std::filesystem::remove(path);
  std::string missing = "'";  // += (GCC 12 -Wrestrict false positive, PR 105329)
  missing += path.string();
  missing += "': cannot open file: it does not exist";
  EXPECT_EQ(input_error([&] { read_csv_file(path.string()); }), missing);
  EXPECT_EQ(input_error([] { read_csv_file("/dev/zero"); }),
            "'/dev/zero': expected a regular file, not a device, fifo or socket");
}

TEST(Csv, LinesLongerThanTheLimitAreRefusedWhereTheyStart) {
  // Built with += (GCC 12 -Wrestrict false positive on string + string, PR 105329).
  const std::string longest(kMaxCsvLineBytes - 3, '7');  // with ",8" the line has the limit
  std::string text = "a,b\n1,2\n";
  text += longest;
  text += ",8\n";
  EXPECT_EQ(parse_csv(text, "t.csv").rows[1], (std::vector<std::string>{longest, "8"}));
  std::string longer = "a,b\n1,2\n";
  longer += longest;
  longer += "7,8\n";
  EXPECT_EQ(input_error([&] { parse_csv(longer, "t.csv"); }),
            "t.csv:3: a line longer than 1 MiB; expected lines of an iceplan CSV file");
}

}  // namespace
}  // namespace iceplan
