// The one summary table of a batch (summary.csv, summary.md): a row per run, built from what
// the runs leave on disk (run.json by the batch, summary.json by iceplan solve).
#pragma once

#include <string>
#include <vector>

#include "output/csv.hpp"

namespace iceplan {

// Rows by run index; a cell is "" when it is not known.
using SummaryTable = CsvTable;

// Columns whose values are wall-clock times: the only ones that may differ between two
// batches of one sweep (e.g. --jobs 1 and --jobs 2).
bool is_timing_column(const std::string& column);

// The columns every summary has before its axis and per-target columns, and the metric names
// --sort accepts besides those (axis names and TARGET/metric columns).
const std::vector<std::string>& summary_metric_columns();

}  // namespace iceplan
