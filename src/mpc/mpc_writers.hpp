// The output directory of `iceplan mpc` (docs/outputs.md, "Online planning"): flown.csv,
// open_loop.csv, plans.csv, mpc_log.csv and summary.json, with round-trip numbers.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan {

// Columns of flown.csv and open_loop.csv: t_s,north_m,east_m,speed_mps,heading_rad,
// accel_mps2,bank_rad, then per target <name>_north_m,<name>_east_m,U_<name>.
std::vector<std::pair<std::string, std::string>> mpc_output_files(const Scenario& scenario,
                                                                  const MpcResult& result);

}  // namespace iceplan
