#include "nlp/coarse_to_fine.hpp"

namespace iceplan {

Scenario coarse_scenario(const Scenario& fine) {
  Scenario coarse = fine;
  const int S = fine.horizon.segments;
  coarse.horizon.segments = (S + 1) / 2;
  coarse.horizon.segment_length_s =
      S % 2 == 0 ? 2.0 * fine.horizon.segment_length_s
                 : S * fine.horizon.segment_length_s / coarse.horizon.segments;
  return coarse;
}

CoarseSolve coarse_solve_record(const Scenario& coarse, const SolveSummary& c, int fine_iterations,
                                bool fine_started_from_coarse) {
  CoarseSolve record;
  record.segments = coarse.horizon.segments;
  record.status = c.status;
  record.iterations = c.iterations;
  record.fine_iterations = fine_iterations;
  record.factorizations = c.structured_factorizations + c.mumps_factorizations;
  record.wall_time_s = c.wall_time_s;
  record.fine_started_from_coarse = fine_started_from_coarse;
  return record;
}

}  // namespace iceplan
