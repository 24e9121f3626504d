// What the batch tests share: the small sweeps of tests/data/sweeps/ (S = 10..15, one target,
// so every solve takes a fraction of a second), the files a batch writes read back, and a batch
// run in-process by a stand-in for iceplan solve.
#pragma once

#include <sys/stat.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "batch/summary_table.hpp"
#include "iceplan/batch.hpp"
#include "output/csv.hpp"
#include "support/cli_runner.hpp"

namespace iceplan::testing {

namespace fs = std::filesystem;

inline const std::string kSweepDir = std::string(ICEPLAN_TEST_DATA_DIR) + "/sweeps";
inline const std::string kSmallSweep = kSweepDir + "/small.sweep.yaml";
inline const std::string kBase = kSweepDir + "/base_small.yaml";

inline fs::path batch_scratch_dir(const std::string& name) { return scratch_dir("batch_" + name); }

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

inline std::string write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

inline SummaryTable read_summary(const fs::path& dir) {
  return read_csv_file((dir / "summary.csv").string());
}

// The table without its wall-clock columns.
inline SummaryTable without_timing(const SummaryTable& table) {
  SummaryTable out;
  std::vector<std::size_t> keep;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (!is_timing_column(table.columns[c])) {
      keep.push_back(c);
      out.columns.push_back(table.columns[c]);
    }
  }
  for (const auto& row : table.rows) {
    std::vector<std::string> cells;
    for (const std::size_t c : keep) cells.push_back(c < row.size() ? row[c] : "<missing>");
    out.rows.push_back(std::move(cells));
  }
  return out;
}

inline const std::string& cell(const SummaryTable& table, std::size_t row,
                               const std::string& column) {
  static const std::string missing = "<no such column>";
  const auto c = table.column(column);
  return c ? table.rows.at(row).at(*c) : missing;
}

inline double number(const SummaryTable& table, std::size_t row, const std::string& column) {
  return std::stod(cell(table, row, column));
}

// The small sweep run in-process by a stand-in for iceplan solve: a shell script, whose $5
// is its --out (the run folder).
struct FakeBatch {
  FakeBatch(const std::string& name, const std::string& script) : dir(batch_scratch_dir(name)) {
    options.executable = write_file(dir / "fake_iceplan.sh", script);
    chmod(options.executable.c_str(), 0755);
    options.out_dir = (dir / "out").string();
    options.jobs = 2;
  }
  ~FakeBatch() { fs::remove_all(dir); }
  FakeBatch(const FakeBatch&) = delete;
  FakeBatch& operator=(const FakeBatch&) = delete;

  BatchResult run(const std::function<void(const BatchProgress&)>& progress = {}) const {
    return run_batch(sweep, runs, options, progress);
  }
  fs::path run_dir(std::size_t r) const { return dir / "out" / runs.at(r).name; }

  fs::path dir;
  Sweep sweep = load_sweep(kSmallSweep);
  std::vector<SweepRun> runs = expand_sweep(sweep);
  BatchOptions options;
};

}  // namespace iceplan::testing
