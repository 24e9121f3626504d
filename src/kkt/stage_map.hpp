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

inline bool operator==(const StageMap& a, const StageMap& b) {
  return a.num_stages == b.num_stages && a.variable_stage == b.variable_stage &&
         a.variable_fixed == b.variable_fixed && a.constraint_stage == b.constraint_stage &&
         a.constraint_equality == b.constraint_equality;
}
inline bool operator!=(const StageMap& a, const StageMap& b) { return !(a == b); }

}  // namespace iceplan::kkt
