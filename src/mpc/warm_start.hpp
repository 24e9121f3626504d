// The hot start of a receding-horizon re-solve (thesis 3.9.1 / 4.11): the previous plan
// shifted by the nodes flown since it was solved, its tail extended by straight flight, node 0
// replaced by the measured state, every bounded value strictly inside its bounds, and the
// multipliers shifted the same way. A pure function of its arguments, so it is unit-tested
// alone (tests/warm_start_test.cpp); the Ipopt options that go with it are in mpc.cpp.
#pragma once

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "iceplan/solve.hpp"

namespace iceplan {

struct ShiftSettings {
  ShiftGuess primal = ShiftGuess::kCopy;  // how nodes 1..S are made (mpc.hpp)
  // Every bounded value of the guess is put at least this far inside its bounds (relative to
  // max(1, |bound|), and never past the middle of the range): Ipopt then has nothing to push.
  double interior_margin = 1e-8;
  // Shift the multipliers along with the primal point (Ipopt's warm_start_init_point); false
  // gives a primal-only warm start (empty multiplier vectors).
  bool multipliers = true;
};

// `previous` solved a plan starting `elapsed_nodes` segments ago (0 <= elapsed_nodes <= S, same
// shape as `next`). `next` is the scenario of the new solve: its start state and each modelled
// target's uncertainty.initial are the measured plant state, its targets the latest beliefs.
// Returns, in the NLP layout of `next` (node-major z, segment-major multipliers):
//   nodes j = 1 .. S - e     the previous plan's node j + e (inputs unchanged; states as
//                            settings.primal says)
//   nodes j > S - e          straight flight from node S - e: RK4 with zero inputs in the
//                            planner's model of `next`, T/10 steps, uncertainty included
//   node 0                   states = the measured state exactly (they are fixed by bounds);
//                            inputs = the previous plan's node e
// then clamped strictly inside the bounds (speed, acceleration, bank). Multipliers: segment s
// and node j take the previous segment s + e / node j + e; the tail repeats the last ones.
WarmStart shifted_warm_start(const Solution& previous, int elapsed_nodes, const Scenario& next,
                             const ShiftSettings& settings = {});

}  // namespace iceplan
