#include "iceplan/simulate.hpp"

#include <algorithm>
#include <cmath>

namespace iceplan {
namespace {

// A step within this fraction of h of a whole one is whole: a duration of whole segments is
// flown in whole steps however its product with T was rounded.
constexpr double kWholeStepTolerance = 1e-9;

}  // namespace

FirstOrderHoldFlight::FirstOrderHoldFlight(const ContinuousModel& model,
                                           const Eigen::MatrixXd& inputs, const Mesh& mesh,
                                           double duration_s, double start_time_s, int substeps)
    : model_(model),
      inputs_(inputs),
      mesh_(mesh),
      substeps_(substeps),
      start_time_s_(start_time_s),
      duration_s_(duration_s),
      num_steps_(0),
      last_step_s_(0.0) {
  if (mesh_.is_uniform()) {
    num_steps_ = num_steps(duration_s, mesh_.length_s(0), substeps);
  } else if (duration_s > 0.0) {
    const int S = mesh_.num_segments();
    const int segment = duration_s >= mesh_.duration_s() ? S - 1 : mesh_.segment_at(duration_s);
    const double h = mesh_.length_s(segment) / substeps;
    const int within =
        static_cast<int>(std::ceil((duration_s - mesh_.time_s(segment)) / h - kWholeStepTolerance));
    num_steps_ = std::max(1, segment * substeps + within);
  }
  if (num_steps_ > 0) {
    const double whole = step_length_s(num_steps_ - 1);
    last_step_s_ = whole;
    const double last_s = duration_s - offset_s(num_steps_ - 1);
    if (last_s < whole * (1.0 - kWholeStepTolerance)) last_step_s_ = last_s;
  }
}

FirstOrderHoldFlight::FirstOrderHoldFlight(const ContinuousModel& model,
                                           const Eigen::MatrixXd& inputs, double segment_length_s,
                                           double duration_s, double start_time_s, int substeps)
    : FirstOrderHoldFlight(
          model, inputs,
          Mesh::uniform(std::max(1, static_cast<int>(inputs.rows()) - 1), segment_length_s),
          duration_s, start_time_s, substeps) {}

int FirstOrderHoldFlight::num_steps(double duration_s, double segment_length_s, int substeps) {
  if (!(duration_s > 0.0)) return 0;
  const double h_s = segment_length_s / substeps;
  return std::max(1, static_cast<int>(std::ceil(duration_s / h_s - kWholeStepTolerance)));
}

double FirstOrderHoldFlight::step_length_s(int boundary) const {
  const int segment = std::min(boundary / substeps_, mesh_.num_segments() - 1);
  return mesh_.length_s(segment) / substeps_;
}

double FirstOrderHoldFlight::offset_s(int boundary) const {
  if (mesh_.is_uniform()) return boundary * step_length_s(0);
  const int S = mesh_.num_segments();
  const int segment = boundary / substeps_;
  if (segment < S) return mesh_.time_s(segment) + (boundary % substeps_) * step_length_s(boundary);
  return mesh_.duration_s() + (boundary - S * substeps_) * step_length_s(boundary);
}

double FirstOrderHoldFlight::time_s(int boundary) const {
  if (boundary == num_steps_ && last_step_is_short()) return start_time_s_ + duration_s_;
  return start_time_s_ + offset_s(boundary);
}

Input FirstOrderHoldFlight::held(int segment, double weight) const {
  const int last = static_cast<int>(inputs_.rows()) - 1;
  if (segment >= last) return {inputs_(last, input::kAccel), inputs_(last, input::kBank)};
  const Input begin{inputs_(segment, input::kAccel), inputs_(segment, input::kBank)};
  const Input end{inputs_(segment + 1, input::kAccel), inputs_(segment + 1, input::kBank)};
  return {begin.accel_mps2 + weight * (end.accel_mps2 - begin.accel_mps2),
          begin.bank_rad + weight * (end.bank_rad - begin.bank_rad)};
}

Input FirstOrderHoldFlight::input(int boundary) const {
  if (boundary == num_steps_ && last_step_is_short()) {
    const int from = boundary - 1;
    return held(from / substeps_,
                (from % substeps_ + last_step_s_ / step_length_s(from)) / substeps_);
  }
  return held(boundary / substeps_, static_cast<double>(boundary % substeps_) / substeps_);
}

Eigen::VectorXd FirstOrderHoldFlight::step(int step, const Eigen::VectorXd& x) const {
  const int segment = step / substeps_;
  const int k = step % substeps_;
  const double whole = step_length_s(step);
  const bool short_step = step == num_steps_ - 1 && last_step_is_short();
  // The end of the step's ramp is computed within its own segment, also at a node, where it
  // can differ from the next node's input in the last bit.
  const double end_weight =
      short_step ? (k + last_step_s_ / whole) / substeps_ : static_cast<double>(k + 1) / substeps_;
  return rk4_step(model_, time_s(step), short_step ? last_step_s_ : whole, x, input(step),
                  held(segment, end_weight));
}

namespace {

Trajectory fly(const Eigen::VectorXd& x0, const FirstOrderHoldFlight& flight) {
  const int steps = flight.num_steps();
  Trajectory out;
  out.t_s.resize(static_cast<std::size_t>(steps + 1));
  out.states.resize(steps + 1, x0.size());
  Eigen::VectorXd x = x0;
  for (int i = 0;; ++i) {
    out.t_s[static_cast<std::size_t>(i)] = flight.time_s(i);
    out.states.row(i) = x.transpose();
    if (i == steps) break;
    x = flight.step(i, x);
  }
  return out;
}

}  // namespace

Trajectory simulate_inputs(const ContinuousModel& model, const Eigen::VectorXd& x0,
                           const Eigen::MatrixXd& inputs, double segment_length_s, int substeps,
                           double start_time_s) {
  const auto num_segments = static_cast<double>(inputs.rows() - 1);
  const FirstOrderHoldFlight flight(model, inputs, segment_length_s,
                                    num_segments * segment_length_s, start_time_s, substeps);
  return fly(x0, flight);
}

Trajectory simulate_inputs(const ContinuousModel& model, const Eigen::VectorXd& x0,
                           const Eigen::MatrixXd& inputs, const Mesh& mesh, int substeps,
                           double start_time_s) {
  if (mesh.is_uniform()) {
    return simulate_inputs(model, x0, inputs, mesh.length_s(0), substeps, start_time_s);
  }
  const FirstOrderHoldFlight flight(model, inputs, mesh, mesh.duration_s(), start_time_s, substeps);
  return fly(x0, flight);
}

Eigen::MatrixXd states_at_nodes(const Trajectory& flight, int num_nodes, int substeps) {
  Eigen::MatrixXd nodes(num_nodes, flight.states.cols());
  for (int j = 0; j < num_nodes; ++j) nodes.row(j) = flight.states.row(j * substeps);
  return nodes;
}

double max_position_deviation(const Trajectory& simulated, const Solution& plan, int substeps) {
  double worst = 0.0;
  for (int j = 0; j < plan.num_nodes(); ++j) {
    const int row = j * substeps;
    if (row >= simulated.states.rows()) break;
    const double dn = simulated.states(row, 0) - plan.states(j, 0);
    const double de = simulated.states(row, 1) - plan.states(j, 1);
    worst = std::max(worst, std::hypot(dn, de));
  }
  return worst;
}

}  // namespace iceplan
