#include "kkt/kkt_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <utility>

namespace iceplan::kkt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// max|v_i|, NaN if any v_i is: the residual tests must fail on a NaN, not skip it.
double max_abs(const double* v, std::size_t n) {
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::abs(v[i]);
    if (std::isnan(a)) return a;
    largest = std::max(largest, a);
  }
  return largest;
}

// The stage of every row of the augmented system, in Ipopt's order [x | s | y_c | y_d]
// (IpStdAugSystemSolver.cpp). Ipopt's x is the NLP's variables without the fixed ones when
// they are made parameters (its default), or all of them (relax_bounds); c and d keep the
// NLP's row order. Empty when `dim` fits neither.

std::vector<int> augmented_row_stages(const StageMap& map, int dim) {
  std::vector<int> equality_stages, inequality_stages;
  for (std::size_t row = 0; row < map.constraint_stage.size(); ++row) {
    (map.constraint_equality[row] ? equality_stages : inequality_stages)
        .push_back(map.constraint_stage[row]);
  }
  const int rows_besides_x =
      static_cast<int>(equality_stages.size() + 2 * inequality_stages.size());
  const int num_variables = static_cast<int>(map.variable_stage.size());
  const int num_free = num_variables - static_cast<int>(std::count(map.variable_fixed.begin(),
                                                                   map.variable_fixed.end(), 1));
  std::vector<int> stages;
  if (dim == num_free + rows_besides_x) {
    for (int i = 0; i < num_variables; ++i) {
      if (!map.variable_fixed[i]) stages.push_back(map.variable_stage[i]);
    }
  } else if (dim == num_variables + rows_besides_x) {
    stages = map.variable_stage;
  } else {
    return {};
  }
  stages.insert(stages.end(), inequality_stages.begin(), inequality_stages.end());
  stages.insert(stages.end(), equality_stages.begin(), equality_stages.end());
  stages.insert(stages.end(), inequality_stages.begin(), inequality_stages.end());
  return stages;
}

}  // namespace

KktSolver::KktSolver(KktSolverSettings settings)
    : settings_(settings), mumps_(new Ipopt::MumpsSolverInterface()) {
  if (const char* path = std::getenv("ICEPLAN_KKT_SHADOW"); path != nullptr && *path != '\0') {
    shadow_file_ = std::fopen(path, "a");
    if (shadow_file_ != nullptr) shadow_ = new Ipopt::MumpsSolverInterface();
  }
}

KktSolver::~KktSolver() {
  if (shadow_file_ != nullptr) std::fclose(shadow_file_);
}

void KktSolver::start_solve(StageMap stages, const KktSolverSettings& settings) {
  stages_ = std::move(stages);
  settings_ = settings;
  record_ = KktSolverRecord{};
  mumps_active_ = settings_.factorization == Factorization::kMumps;
  if (shadow_file_ != nullptr) std::fprintf(shadow_file_, "# solve\n");
}

bool KktSolver::InitializeImpl(const Ipopt::OptionsList& options, const std::string& prefix) {
  if (Ipopt::IsValid(shadow_)) {
    shadow_->ReducedInitialize(Jnlst(), options, prefix);
    shadow_structure_known_ = false;
  }
  // MUMPS reads its own options (mumps_pivtol, ...) as it would inside Ipopt, but only in a
  // solve that uses it: most structured solves never do (Ipopt's options outlive the solve).
  options_ = &options;
  prefix_ = prefix;
  mumps_initialized_ = false;
  // Ipopt answers a singular system with delta_c = jacobian_regularization_value *
  // mu^jacobian_regularization_exponent (PDPerturbationHandler), never smaller than at mu_min.
  // A singularity threshold above that would call every system it regularises singular again,
  // and the delta_x that Ipopt then adds only raises max|K| further (docs/benchmarks/
  // 2026-12-23-kkt-stages.md): so the threshold stays below a tenth of it.
  double value = 1e-8, exponent = 0.25, mu_min = 1e-11;
  options.GetNumericValue("jacobian_regularization_value", value, prefix);
  options.GetNumericValue("jacobian_regularization_exponent", exponent, prefix);
  options.GetNumericValue("mu_min", mu_min, prefix);
  max_pivot_threshold_ = 0.1 * value * std::pow(mu_min, exponent);
  return !mumps_active_ || initialize_mumps();
}

bool KktSolver::initialize_mumps() {
  if (mumps_initialized_) return true;
  mumps_initialized_ = true;
  if (HaveIpData()) {
    return mumps_->Initialize(Jnlst(), IpNLP(), IpData(), IpCq(), *options_, prefix_);
  }
  return mumps_->ReducedInitialize(Jnlst(), *options_, prefix_);
}

Ipopt::ESymSolverStatus KktSolver::InitializeStructure(Ipopt::Index dim, Ipopt::Index nonzeros,
                                                       const Ipopt::Index* ia,
                                                       const Ipopt::Index* ja) {
  dim_ = dim;
  nonzeros_ = nonzeros;
  ia_ = ia;
  ja_ = ja;
  values_.assign(static_cast<std::size_t>(nonzeros), 0.0);
  mumps_structure_known_ = false;
  shadow_structure_known_ = false;
  refactor_pending_ = false;
  if (mumps_active_) return Ipopt::SYMSOLVER_SUCCESS;
  if (structure_unchanged(dim, nonzeros, ia, ja)) {
    // The blocks and destinations stay valid; only the quality a previous solve raised goes.
    ldlt_->set_pivot_tolerance(settings_.pivot_tolerance);
    ldlt_->set_max_pivot_threshold(max_pivot_threshold_);
    return Ipopt::SYMSOLVER_SUCCESS;
  }
  std::string why;
  if (!learn_structure(ia, ja, why)) {
    ldlt_.reset();
    mumps_active_ = true;
    record_.fell_back = true;
    record_.fallback_reason = why;
    return Ipopt::SYMSOLVER_SUCCESS;
  }
  learned_stages_ = stages_;
  learned_dim_ = dim;
  learned_eliminate_slacks_ = settings_.eliminate_slacks;
  learned_ia_.assign(ia, ia + nonzeros);
  learned_ja_.assign(ja, ja + nonzeros);
  return Ipopt::SYMSOLVER_SUCCESS;
}

bool KktSolver::structure_unchanged(Ipopt::Index dim, Ipopt::Index nonzeros, const Ipopt::Index* ia,
                                    const Ipopt::Index* ja) const {
  return ldlt_ != nullptr && dim == learned_dim_ &&
         settings_.eliminate_slacks == learned_eliminate_slacks_ &&
         static_cast<std::size_t>(nonzeros) == learned_ia_.size() && stages_ == learned_stages_ &&
         std::equal(learned_ia_.begin(), learned_ia_.end(), ia) &&
         std::equal(learned_ja_.begin(), learned_ja_.end(), ja);
}

bool KktSolver::learn_structure(const Ipopt::Index* ia, const Ipopt::Index* ja, std::string& why) {
  const std::vector<int> row_stage = augmented_row_stages(stages_, dim_);
  if (row_stage.empty()) {
    why = "the augmented system has " + std::to_string(dim_) +
          " rows, not the NLP's (e.g. Ipopt's extended limited-memory system)";
    return false;
  }
  // Ipopt's order is [x | s | y_c | y_d], so the slacks and their multipliers are the rows of
  // the d block. They are taken out only if each slack row meets nothing but its own diagonal
  // and its multiplier (the -I of the augmented system).
  const int num_slacks = static_cast<int>(
      std::count(stages_.constraint_equality.begin(), stages_.constraint_equality.end(), 0));
  first_slack_ = dim_ - (static_cast<int>(stages_.constraint_equality.size()) + num_slacks);
  const int first_multiplier = dim_ - num_slacks;
  const auto is_slack = [this, num_slacks](int row) {
    return row >= first_slack_ && row < first_slack_ + num_slacks;
  };
  bool eliminate = settings_.eliminate_slacks && num_slacks > 0;
  for (int k = 0; k < nonzeros_ && eliminate; ++k) {
    int r = ia[k] - 1;
    int c = ja[k] - 1;
    if (!is_slack(r)) std::swap(r, c);
    if (!is_slack(r)) continue;
    eliminate = c == r || c == first_multiplier + (r - first_slack_);
  }
  const int eliminated = eliminate ? num_slacks : 0;
  std::vector<int> sizes(static_cast<std::size_t>(stages_.num_stages), 0);
  stage_position_.assign(static_cast<std::size_t>(dim_), -1);
  std::vector<int> local(static_cast<std::size_t>(dim_), -1);
  for (int row = 0; row < dim_; ++row) {
    if (eliminated == 0 || !is_slack(row)) local[row] = sizes[row_stage[row]]++;
  }
  std::vector<int> offset(sizes.size() + 1, 0);
  for (std::size_t s = 0; s < sizes.size(); ++s) offset[s + 1] = offset[s] + sizes[s];
  for (int row = 0; row < dim_; ++row) {
    if (local[row] >= 0) stage_position_[row] = offset[row_stage[row]] + local[row];
  }

  ldlt_ = std::make_unique<BlockTridiagonalLdlt>(sizes);
  ldlt_->set_pivot_tolerance(settings_.pivot_tolerance);
  ldlt_->set_max_pivot_threshold(max_pivot_threshold_);
  destination_.resize(static_cast<std::size_t>(nonzeros_));
  slack_diagonal_.assign(static_cast<std::size_t>(eliminated), 0.0);
  slack_coupling_.assign(static_cast<std::size_t>(eliminated), 0.0);
  multiplier_position_.resize(static_cast<std::size_t>(eliminated));
  multiplier_diagonal_.resize(static_cast<std::size_t>(eliminated));
  multiplier_assigned_.assign(static_cast<std::size_t>(eliminated), 0);
  for (int i = 0; i < eliminated; ++i) {
    const int row = first_multiplier + i;
    multiplier_position_[i] = stage_position_[row];
    const int s = row_stage[row];
    multiplier_diagonal_[i] =
        ldlt_->diagonal_block(s) + static_cast<std::size_t>(local[row]) * (sizes[s] + 1);
  }
  for (int k = 0; k < nonzeros_; ++k) {
    int r = ia[k] - 1;  // Ipopt's triplets are 1-based
    int c = ja[k] - 1;
    if (eliminated > 0 && (is_slack(r) || is_slack(c))) {
      const int slack = (is_slack(r) ? r : c) - first_slack_;
      destination_[k] = r == c ? &slack_diagonal_[slack] : &slack_coupling_[slack];
      continue;
    }
    if (r == c && r >= first_multiplier && eliminated > 0) {
      multiplier_assigned_[r - first_multiplier] = 1;
    }
    if (row_stage[r] > row_stage[c] || (row_stage[r] == row_stage[c] && local[r] < local[c])) {
      std::swap(r, c);
    }
    const int sr = row_stage[r];
    const int sc = row_stage[c];
    if (sr == sc) {  // lower triangle of the diagonal block: row local[r] >= column local[c]
      destination_[k] =
          ldlt_->diagonal_block(sr) + static_cast<std::size_t>(local[c]) * sizes[sr] + local[r];
    } else if (sc == sr + 1) {  // rows of stage sr, columns of stage sr + 1
      destination_[k] =
          ldlt_->coupling_block(sr) + static_cast<std::size_t>(local[c]) * sizes[sr] + local[r];
    } else {
      why = "entry (" + std::to_string(r) + ", " + std::to_string(c) + ") couples stages " +
            std::to_string(sr) + " and " + std::to_string(sc) + ": not block-tridiagonal";
      return false;
    }
  }
  // Only the triplets' entries are ever written, so the factorizations need not look for
  // nonzeros anywhere else.
  std::vector<int> pattern_rows, pattern_columns;
  for (int k = 0; k < nonzeros_; ++k) {
    const int r = stage_position_[ia[k] - 1];
    const int c = stage_position_[ja[k] - 1];
    if (r < 0 || c < 0) continue;  // a slack's entry: it reaches only its multiplier's diagonal
    pattern_rows.push_back(r);
    pattern_columns.push_back(c);
  }
  for (int position : multiplier_position_) {
    pattern_rows.push_back(position);
    pattern_columns.push_back(position);
  }
  ldlt_->set_pattern(pattern_rows, pattern_columns);
  std::vector<int> by_destination(static_cast<std::size_t>(nonzeros_));
  for (int k = 0; k < nonzeros_; ++k) by_destination[k] = k;
  std::stable_sort(by_destination.begin(), by_destination.end(), [this](int a, int b) {
    return std::less<>{}(destination_[a], destination_[b]);
  });
  assigned_triplets_.clear();
  added_triplets_.clear();
  for (std::size_t i = 0; i < by_destination.size(); ++i) {
    const int k = by_destination[i];
    const bool first = i == 0 || destination_[by_destination[i - 1]] != destination_[k];
    (first ? assigned_triplets_ : added_triplets_).push_back(k);
  }
  // Each entry's additions in triplet order.
  std::sort(added_triplets_.begin(), added_triplets_.end());
  return true;
}

double* KktSolver::GetValuesArrayPtr() {
  if (mumps_active_) {
    if (!mumps_structure_known_) {
      initialize_mumps();
      mumps_->InitializeStructure(dim_, nonzeros_, ia_, ja_);
      mumps_structure_known_ = true;
    }
    return mumps_->GetValuesArrayPtr();
  }
  return values_.data();
}

bool KktSolver::factor_structured() {
  const auto start = Clock::now();
  // The same sums as zeroing and adding every triplet in order: 0 + v1, then + v2, ...
  for (int k : assigned_triplets_) *destination_[k] = 0.0 + values_[k];
  for (int k : added_triplets_) *destination_[k] += values_[k];
  record_.eliminated_slacks = static_cast<int>(slack_diagonal_.size());
  if (!slack_diagonal_.empty()) augmented_scale_ = max_abs(values_.data(), values_.size());
  bool slacks_positive = true;
  for (std::size_t i = 0; i < slack_diagonal_.size(); ++i) {
    const double d = slack_diagonal_[i];
    const double c = slack_coupling_[i];
    slacks_positive = slacks_positive && d > 0.0 && std::isfinite(d);
    double& multiplier = *multiplier_diagonal_[i];
    multiplier = (multiplier_assigned_[i] ? multiplier : 0.0) - c * (c / d);
  }
  const bool ok = ldlt_->factor() && slacks_positive;
  record_.factor_wall_s += seconds_since(start);
  ++record_.structured_factorizations;
  negative_eigenvalues_ = ldlt_->negative_eigenvalues();
  return ok;
}

Ipopt::ESymSolverStatus KktSolver::MultiSolve(bool new_matrix, const Ipopt::Index*,
                                              const Ipopt::Index*, Ipopt::Index nrhs,
                                              double* rhs_vals, bool check_NegEVals,
                                              Ipopt::Index numberOfNegEVals) {
  if (mumps_active_) {
    return mumps_solve(new_matrix, nrhs, rhs_vals, check_NegEVals, numberOfNegEVals);
  }
  if (new_matrix || refactor_pending_) {
    refactor_pending_ = false;
    const bool factored = factor_structured();
    if (Ipopt::IsValid(shadow_)) shadow_factor(factored, check_NegEVals, numberOfNegEVals);
    if (!factored) {
      ++record_.singular_reports;
      return Ipopt::SYMSOLVER_SINGULAR;
    }
    if (settings_.fail_at_factorization == record_.structured_factorizations) {
      return fall_back("forced at structured factorization " +
                           std::to_string(record_.structured_factorizations) + " (test hook)",
                       nrhs, rhs_vals, check_NegEVals, numberOfNegEVals);
    }
  }
  if (check_NegEVals && negative_eigenvalues_ != numberOfNegEVals) {
    return Ipopt::SYMSOLVER_WRONG_INERTIA;
  }

  const auto start = Clock::now();
  const double residual =
      slack_diagonal_.empty() ? solve_in_stages(rhs_vals, nrhs) : solve_with_slacks(rhs_vals, nrhs);
  record_.solve_wall_s += seconds_since(start);
  if (!(residual <= settings_.residual_tolerance)) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3g", residual);
    return fall_back(std::string("relative residual ") + text + " after refinement", nrhs, rhs_vals,
                     check_NegEVals, numberOfNegEVals);
  }
  if (Ipopt::IsValid(shadow_)) {
    shadow_rhs_.assign(rhs_vals, rhs_vals + static_cast<std::size_t>(dim_) * nrhs);
  }
  write_solution(rhs_vals, nrhs);
  if (Ipopt::IsValid(shadow_)) shadow_solve(shadow_rhs_.data(), rhs_vals, nrhs, residual);
  return Ipopt::SYMSOLVER_SUCCESS;
}

void KktSolver::reserve_solve_buffers(int nrhs) {
  const std::size_t reduced = static_cast<std::size_t>(ldlt_->dimension()) * nrhs;
  const std::size_t full = static_cast<std::size_t>(dim_) * nrhs;
  if (rhs_.size() < reduced) {
    rhs_.resize(reduced);
    solution_.resize(reduced);
    work_.resize(reduced);
  }
  if (!slack_diagonal_.empty() && full_solution_.size() < full) {
    full_solution_.resize(full);
    full_residual_.resize(full);
    full_correction_.resize(full);
  }
}

double KktSolver::solve_in_stages(const double* b, int nrhs) {
  reserve_solve_buffers(nrhs);
  for (Ipopt::Index j = 0; j < nrhs; ++j) {
    const std::size_t column = static_cast<std::size_t>(j) * dim_;
    for (int row = 0; row < dim_; ++row) rhs_[column + stage_position_[row]] = b[column + row];
  }
  return ldlt_->solve_refined(rhs_.data(), solution_.data(), work_.data(), nrhs,
                              settings_.max_refinement_steps, 1e-14);
}

void KktSolver::write_solution(double* x, int nrhs) const {
  if (!slack_diagonal_.empty()) {
    std::copy(full_solution_.begin(),
              full_solution_.begin() + static_cast<std::ptrdiff_t>(dim_) * nrhs, x);
    return;
  }
  for (Ipopt::Index j = 0; j < nrhs; ++j) {
    const std::size_t column = static_cast<std::size_t>(j) * dim_;
    for (int row = 0; row < dim_; ++row) x[column + row] = solution_[column + stage_position_[row]];
  }
}

void KktSolver::solve_eliminated(const double* b, double* x, int nrhs) {
  const int reduced = ldlt_->dimension();
  for (Ipopt::Index j = 0; j < nrhs; ++j) {
    const double* in = b + static_cast<std::size_t>(j) * dim_;
    double* out = rhs_.data() + static_cast<std::size_t>(j) * reduced;
    for (int row = 0; row < dim_; ++row) {
      if (stage_position_[row] >= 0) out[stage_position_[row]] = in[row];
    }
    for (std::size_t i = 0; i < slack_diagonal_.size(); ++i) {
      out[multiplier_position_[i]] -=
          slack_coupling_[i] / slack_diagonal_[i] * in[first_slack_ + i];
    }
  }
  ldlt_->solve(rhs_.data(), nrhs);
  for (Ipopt::Index j = 0; j < nrhs; ++j) {
    const double* in = b + static_cast<std::size_t>(j) * dim_;
    double* out = x + static_cast<std::size_t>(j) * dim_;
    const double* y = rhs_.data() + static_cast<std::size_t>(j) * reduced;
    for (std::size_t i = 0; i < slack_diagonal_.size(); ++i) {
      out[first_slack_ + i] =
          (in[first_slack_ + i] - slack_coupling_[i] * y[multiplier_position_[i]]) /
          slack_diagonal_[i];
    }
    for (int row = 0; row < dim_; ++row) {
      if (stage_position_[row] >= 0) out[row] = y[stage_position_[row]];
    }
  }
}

double KktSolver::residual_of_augmented_system(const double* x, const double* b, double* r,
                                               int nrhs) const {
  double largest = 0.0;
  for (Ipopt::Index j = 0; j < nrhs; ++j) {
    const std::size_t column = static_cast<std::size_t>(j) * dim_;
    std::copy(b + column, b + column + dim_, r + column);
    for (int k = 0; k < nonzeros_; ++k) {
      const int row = learned_ia_[k] - 1;
      const int col = learned_ja_[k] - 1;
      r[column + row] -= values_[k] * x[column + col];
      if (row != col) r[column + col] -= values_[k] * x[column + row];
    }
    largest = std::max(largest, max_abs(r + column, static_cast<std::size_t>(dim_)));
  }
  return largest;
}

double KktSolver::solve_with_slacks(const double* b, int nrhs) {
  reserve_solve_buffers(nrhs);
  const std::size_t total = static_cast<std::size_t>(dim_) * nrhs;
  double* x = full_solution_.data();
  solve_eliminated(b, x, nrhs);
  const double b_norm = max_abs(b, total);
  for (int step = 0;; ++step) {
    const double r_norm = residual_of_augmented_system(x, b, full_residual_.data(), nrhs);
    const double denom = augmented_scale_ * max_abs(x, total) + b_norm;
    const double rel = denom == 0.0 ? 0.0 : r_norm / denom;  // NaN stays NaN (fails the test)
    if (rel <= 1e-14 || step >= settings_.max_refinement_steps) return rel;
    solve_eliminated(full_residual_.data(), full_correction_.data(), nrhs);
    for (std::size_t i = 0; i < total; ++i) x[i] += full_correction_[i];
  }
}

void KktSolver::shadow_factor(bool structured_ok, bool check_NegEVals,
                              Ipopt::Index numberOfNegEVals) {
  if (!shadow_structure_known_) {
    shadow_->InitializeStructure(dim_, nonzeros_, ia_, ja_);
    shadow_structure_known_ = true;
  }
  std::copy(values_.begin(), values_.end(), shadow_->GetValuesArrayPtr());
  std::vector<double> rhs(static_cast<std::size_t>(dim_), 0.0);
  shadow_status_ = shadow_->MultiSolve(true, ia_, ja_, 1, rhs.data(), false, 0);
  ++shadow_factorizations_;
  const bool mumps_ok = shadow_status_ == Ipopt::SYMSOLVER_SUCCESS;
  const int mumps_neg = mumps_ok ? shadow_->NumberOfNegEVals() : -1;
  const char* verdict = "";
  if (structured_ok != mumps_ok) {
    verdict = "  STATUS-DIFFERS";
  } else if (structured_ok && mumps_neg != ldlt_->negative_eigenvalues()) {
    verdict = "  INERTIA-DIFFERS";
  }
  std::fprintf(shadow_file_,
               "F %d structured %s neg %d pos %d zero %d | mumps %s neg %d | want %d | growth "
               "%.3g scale %.3g tol %.3g threshold %.3g%s\n",
               record_.structured_factorizations, structured_ok ? "ok" : "singular",
               ldlt_->negative_eigenvalues(), ldlt_->positive_eigenvalues(),
               ldlt_->zero_eigenvalues(), mumps_ok ? "ok" : "singular/error", mumps_neg,
               check_NegEVals ? numberOfNegEVals : -1, ldlt_->growth(), ldlt_->scale(),
               ldlt_->pivot_tolerance(), ldlt_->pivot_threshold(), verdict);
}

void KktSolver::shadow_solve(const double* rhs_in, const double* structured_x, Ipopt::Index nrhs,
                             double structured_residual) {
  if (shadow_status_ != Ipopt::SYMSOLVER_SUCCESS) {
    std::fprintf(shadow_file_, "S structured residual %.3g | mumps not factored\n",
                 structured_residual);
    return;
  }
  const std::size_t total = static_cast<std::size_t>(dim_) * static_cast<std::size_t>(nrhs);
  std::vector<double> mumps_x(rhs_in, rhs_in + total);
  shadow_->MultiSolve(false, ia_, ja_, nrhs, mumps_x.data(), false, 0);
  // Both solutions' residuals by the structured solver's measure, in stage order.
  std::vector<double> b(total), x(total), r(total);
  double x_max = 0.0;
  double diff_max = 0.0;
  for (std::size_t i = 0; i < total; ++i) {
    x_max = std::max(x_max, std::abs(mumps_x[i]));
    diff_max = std::max(diff_max, std::abs(mumps_x[i] - structured_x[i]));
  }
  double r_max = 0.0;
  double denom = 0.0;
  if (slack_diagonal_.empty()) {
    for (Ipopt::Index j = 0; j < nrhs; ++j) {
      const std::size_t column = static_cast<std::size_t>(j) * dim_;
      for (int row = 0; row < dim_; ++row) {
        b[column + stage_position_[row]] = rhs_in[column + row];
        x[column + stage_position_[row]] = mumps_x[column + row];
      }
    }
    r_max = ldlt_->residual(x.data(), b.data(), r.data(), nrhs);
    double b_max = 0.0;
    for (double v : b) b_max = std::max(b_max, std::abs(v));
    denom = ldlt_->scale() * x_max + b_max;
  } else {  // the stages hold the reduced system: measure on K itself
    r_max = residual_of_augmented_system(mumps_x.data(), rhs_in, r.data(), nrhs);
    denom = augmented_scale_ * x_max + max_abs(rhs_in, total);
  }
  std::fprintf(shadow_file_,
               "S structured residual %.3g | mumps residual %.3g | relative difference %.3g\n",
               structured_residual, denom > 0.0 ? r_max / denom : 0.0,
               x_max > 0.0 ? diff_max / x_max : diff_max);
}

Ipopt::ESymSolverStatus KktSolver::fall_back(const std::string& reason, Ipopt::Index nrhs,
                                             double* rhs_vals, bool check_NegEVals,
                                             Ipopt::Index numberOfNegEVals) {
  record_.fell_back = true;
  record_.fallback_reason = reason;
  record_.fallback_after_factorizations = record_.structured_factorizations;
  mumps_active_ = true;
  std::copy(values_.begin(), values_.end(), GetValuesArrayPtr());
  return mumps_solve(true, nrhs, rhs_vals, check_NegEVals, numberOfNegEVals);
}

Ipopt::ESymSolverStatus KktSolver::mumps_solve(bool new_matrix, Ipopt::Index nrhs, double* rhs_vals,
                                               bool check_NegEVals, Ipopt::Index numberOfNegEVals) {
  if (!mumps_structure_known_) GetValuesArrayPtr();
  const auto start = Clock::now();
  const Ipopt::ESymSolverStatus status =
      mumps_->MultiSolve(new_matrix, ia_, ja_, nrhs, rhs_vals, check_NegEVals, numberOfNegEVals);
  (new_matrix ? record_.factor_wall_s : record_.solve_wall_s) += seconds_since(start);
  if (new_matrix) ++record_.mumps_factorizations;
  return status;
}

Ipopt::Index KktSolver::NumberOfNegEVals() const {
  return mumps_active_ ? mumps_->NumberOfNegEVals() : negative_eigenvalues_;
}

bool KktSolver::IncreaseQuality() {
  if (mumps_active_) return mumps_->IncreaseQuality();
  constexpr double kFirstStrictTolerance = 1e-16;
  if (ldlt_->pivot_tolerance() < kFirstStrictTolerance) {
    ldlt_->set_pivot_tolerance(kFirstStrictTolerance);
  } else if (!ldlt_->increase_quality()) {
    return false;
  }
  // Ipopt may re-solve without new values: the stricter factorization is made then.
  refactor_pending_ = true;
  if (shadow_file_ != nullptr) {
    std::fprintf(shadow_file_, "Q pivot tolerance %.3g\n", ldlt_->pivot_tolerance());
  }
  return true;
}

}  // namespace iceplan::kkt
