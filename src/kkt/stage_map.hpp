// Where the NLP's variables and constraints sit in the stage order of its KKT system: what
// the NLP tells the structured linear solver (src/kkt/kkt_solver.hpp), and all it tells it.
#pragma once

#include <vector>

namespace iceplan::kkt {

struct StageMap {
  int num_stages = 0;
  std::vector<int> variable_stage;        // per NLP variable
  std::vector<char> variable_fixed;       // x_l == x_u: Ipopt removes it (make_parameter)
  std::vector<int> constraint_stage;      // per NLP constraint row
  std::vector<char> constraint_equality;  // g_l == g_u: Ipopt's c rows, else d rows
};

}  // namespace iceplan::kkt
