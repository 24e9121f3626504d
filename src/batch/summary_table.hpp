// The one summary table of a batch (summary.csv, summary.md): a row per run, built from what
// the runs leave on disk (run.json by the batch, summary.json by iceplan solve), so that a
// batch, a shard and a merge of shards all build it the same way.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/summary.hpp"
#include "output/csv.hpp"

namespace iceplan {

// Rows by run index; a cell is "" when it is not known.
using SummaryTable = CsvTable;

// A run as its folder has it.
struct LoadedRun {
  nlohmann::json record;               // run.json
  std::optional<SummaryFile> summary;  // the run's summary.json, when it wrote one
};

std::size_t count_solved(const std::vector<LoadedRun>& runs);

// obj[key] without inserting or asserting: null when obj is not an object or lacks the key.
const nlohmann::json& field(const nlohmann::json& obj, const char* key);

// A JSON value as a table cell: numbers round-trip (format_number), null is "".
std::string cell(const nlohmann::json& value);

// The axis names of a batch manifest (batch.json), in axis order.
std::vector<std::string> axis_names_of(const nlohmann::json& manifest);

// The columns of a batch whose runs have these records (their `targets` give the per-target
// columns, their `zones` the per-zone ones, and `vessel`, when any is true, the final
// distance to the vessel).
std::vector<std::string> table_columns(const std::vector<std::string>& axis_names,
                                       const std::vector<const nlohmann::json*>& records);

SummaryTable build_table(const std::vector<std::string>& axis_names,
                         const std::vector<LoadedRun>& runs);

// `sort_metric` (COLUMN, COLUMN:asc, COLUMN:desc or -COLUMN) names one of `columns`;
// InputError listing them otherwise.
void check_sort(const std::string& sort_metric, const std::vector<std::string>& columns);

// summary.md: the table sorted by `sort_metric`, numbers rounded for the eye, then what
// became of every run that did not solve.
std::string to_markdown(const SummaryTable& table, const nlohmann::json& manifest,
                        const std::vector<LoadedRun>& runs, const std::string& sort_metric);

// Columns whose values are wall-clock times: the only ones that may differ between two
// batches of one sweep (e.g. --jobs 1 and --jobs 2).
bool is_timing_column(const std::string& column);

// The columns every summary has before its axis and per-target columns, and the metric names
// --sort accepts besides those (axis names and TARGET/metric columns).
const std::vector<std::string>& summary_metric_columns();

}  // namespace iceplan
