// Mesh refinement to a flown-deviation tolerance (horizon.mesh: refined). The plan is checked as
// it is flown: its inputs, held first-order, through RK4. Each segment is flown alone from its
// own planned node (its local error), and the whole plan from the start (the deviation the user
// sees). Segments are split where their share of that deviation is largest, in the spirit of
// Betts's order-reduction rule (with an order measured below Hermite-Simpson's p = 4) and of Haman
// and Rao's simulation-based error estimate; nlp/passes.hpp re-solves on the refined mesh.
#pragma once

#include <vector>

#include "iceplan/mesh.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

// Hermite-Simpson's local error in a state shrinks as T^5 per segment, so splitting a segment into
// n pieces should divide its contribution by n^4. Measured, one pass divided the flown deviation
// by n^1.6 to n^3.4 (f01 and f02 at T = 5 s, f03, B4: the segments that matter are far from the
// asymptotic range, where the heading error of a turn dominates): the rule assumes order 3, which
// brought f02 at T = 5 s within 1 m in one refined pass instead of two, and B4 in one as before
// (docs/benchmarks/2026-12-23-mesh-refinement.md).
inline constexpr double kRefinementOrder = 3.0;
// A pass aims at this share of the tolerance, so that the estimate's slack does not cost a pass.
inline constexpr double kRefinementTarget = 0.5;
// At most this many pieces of one segment per pass: the error model is asymptotic, and the next
// pass can split again.
inline constexpr int kMaxPiecesPerPass = 8;

// One segment flown from its planned node with the plan's inputs, against the planned next node
// (the UAV's states; the planner's model: its wind, its beliefs).
struct SegmentError {
  double position_m = 0.0;  // horizontal distance
  double speed_mps = 0.0;
  double heading_rad = 0.0;  // wrapped to [0, pi]
  // What the segment adds to the flown deviation at the end of the horizon, to first order: its
  // position error, and its speed and heading errors carried along for the time left after it.
  double contribution_m = 0.0;
};

std::vector<SegmentError> segment_errors(const Scenario& scenario, const Solution& plan,
                                         int substeps = kSimulationSubsteps);

// The largest horizontal distance between the RK4 flight of the whole plan from the start and
// its nodes, in the planner's model: the check evaluate_plan reports as
// rk4_max_position_deviation_m (which flies the targets' truth; the UAV's path is the same).
double flown_deviation_m(const Scenario& scenario, const Solution& plan);

// The segments of a team plan in which two UAVs' RK4 flights (the planner's model) come closer
// than the separation (rows_below_separation, iceplan/team.hpp): its rows hold at the nodes and
// midpoints only, and two UAVs passing each other can dip below it between them. Splitting such a
// segment puts rows where the dip was. Empty for one UAV or no separation_m.
std::vector<int> segments_below_separation(const Scenario& scenario, const Solution& plan,
                                           int substeps = kSimulationSubsteps);

// How many pieces each segment is split into, for a plan whose flight deviates by
// flown_deviation_m, to come within kRefinementTarget * tolerance_m: the estimated total
// (the sum of contributions), scaled down by the reduction the flight needs, is equidistributed
// over the segments, and a segment n times over its share is split into n^(1/kRefinementOrder)
// pieces (rounded up, at most kMaxPiecesPerPass). All ones when the flight is within the tolerance.
std::vector<int> refinement_pieces(const std::vector<SegmentError>& errors,
                                   double flown_deviation_m, double tolerance_m,
                                   int max_pieces = kMaxPiecesPerPass);

// The cap of a refined pass retried after one that failed: a gentler step from the same plan.
inline constexpr int kRetryPiecesPerPass = 2;

}  // namespace iceplan
