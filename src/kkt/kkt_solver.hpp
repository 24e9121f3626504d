// The linear solver behind every Ipopt step: the augmented (KKT) system
//
//   [ W + D_x + dx I      0        J_c^T    J_d^T ]   x
//   [      0          D_s + dx I     0       -I   ]   s (slacks of the inequalities)
//   [     J_c             0       -dc I      0    ]   y_c
//   [     J_d            -I         0      -dc I  ]   y_d
//
// arrives here as triplets from Ipopt's TSymLinearSolver. Ordered by stage (a node's variables
// and the rows that end at that node, see Layout::constraint_stage), it is block-tridiagonal,
// and BlockTridiagonalLdlt factors it with no analysis, fill or allocation. MUMPS stays
// behind the same interface: as the reference (`solver.linear_solver: mumps`), from the start
// when the system does not have the stage structure (e.g. Ipopt's extended limited-memory
// system), and for the rest of a solve when a structured factorization is not accurate.
#pragma once

#include <IpMumpsSolverInterface.hpp>
#include <IpSparseSymLinearSolverInterface.hpp>

#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "kkt/block_tridiagonal_ldlt.hpp"
#include "kkt/stage_map.hpp"

namespace iceplan::kkt {

enum class Factorization { kStructured, kMumps };

struct KktSolverSettings {
  Factorization factorization = Factorization::kStructured;
  // Relative to the largest entry of the matrix. Ipopt's barrier terms reach 1e10 and more
  // near active bounds, so any fixed relative threshold calls legitimate pivots singular there
  // (measured: B12 then ends "acceptable" after a failed step): only an exact zero is singular
  // at first, inaccuracy is caught by the residual test below, and IncreaseQuality() raises it.
  double pivot_tolerance = 0.0;
  // A structured solve whose relative residual stays above this after refinement hands the
  // solve to MUMPS (Ipopt's own refinement expects residual ratios of about 1e-10).
  double residual_tolerance = 1e-10;
  int max_refinement_steps = 3;
  // Take Ipopt's slack rows out of the stages before they are factored (each a positive 1x1
  // pivot onto its multiplier's diagonal): the stages lose a row per inequality, 18 of 106 for
  // three UAVs with separation, 4 of 58 for one. Exact, but it changes the rounding of every
  // solve, and Ipopt's path on the long field rows follows the rounding: see solve.cpp for
  // when it is on, docs/benchmarks/2026-12-24-team-iteration-cost.md for the measurements.
  bool eliminate_slacks = false;
  // Tests only: treat the structured factorization number N (1-based) as inaccurate.
  int fail_at_factorization = 0;
};

// What one Ipopt solve asked of the linear solver, for summary.json and the benchmarks.
struct KktSolverRecord {
  int structured_factorizations = 0;
  int mumps_factorizations = 0;
  int singular_reports = 0;   // structured factorizations reported singular to Ipopt
  int eliminated_slacks = 0;  // slack rows the last structured factorization took out first
  double factor_wall_s = 0.0;
  double solve_wall_s = 0.0;
  bool fell_back = false;
  int fallback_after_factorizations = 0;  // structured factorizations before the fallback
  std::string fallback_reason;
};

class KktSolver : public Ipopt::SparseSymLinearSolverInterface {
 public:
  explicit KktSolver(KktSolverSettings settings);
  ~KktSolver() override;

  const KktSolverRecord& record() const { return record_; }
  // Called before each Ipopt solve, with the NLP's stages as its bounds make them: a solve
  // starts with the chosen factorization again, and a fresh record.
  void start_solve(StageMap stages, const KktSolverSettings& settings);

  bool InitializeImpl(const Ipopt::OptionsList& options, const std::string& prefix) override;
  Ipopt::ESymSolverStatus InitializeStructure(Ipopt::Index dim, Ipopt::Index nonzeros,
                                              const Ipopt::Index* ia,
                                              const Ipopt::Index* ja) override;
  double* GetValuesArrayPtr() override;
  Ipopt::ESymSolverStatus MultiSolve(bool new_matrix, const Ipopt::Index* ia,
                                     const Ipopt::Index* ja, Ipopt::Index nrhs, double* rhs_vals,
                                     bool check_NegEVals, Ipopt::Index numberOfNegEVals) override;
  Ipopt::Index NumberOfNegEVals() const override;
  bool IncreaseQuality() override;
  bool ProvidesInertia() const override { return true; }
  EMatrixFormat MatrixFormat() const override { return Triplet_Format; }

 private:
  // Learns the stage of every row and where each triplet lands; false (with the reason) when
  // the system is not the NLP's or not block-tridiagonal in stage order.
  bool structure_unchanged(Ipopt::Index dim, Ipopt::Index nonzeros, const Ipopt::Index* ia,
                           const Ipopt::Index* ja) const;
  bool learn_structure(const Ipopt::Index* ia, const Ipopt::Index* ja, std::string& why);
  bool factor_structured();
  // Hands this and every later system of the solve to MUMPS.
  Ipopt::ESymSolverStatus fall_back(const std::string& reason, Ipopt::Index nrhs, double* rhs_vals,
                                    bool check_NegEVals, Ipopt::Index numberOfNegEVals);
  Ipopt::ESymSolverStatus mumps_solve(bool new_matrix, Ipopt::Index nrhs, double* rhs_vals,
                                      bool check_NegEVals, Ipopt::Index numberOfNegEVals);

  StageMap stages_;
  KktSolverSettings settings_;
  KktSolverRecord record_;

  int dim_ = 0;
  int nonzeros_ = 0;
  const Ipopt::Index* ia_ = nullptr;
  const Ipopt::Index* ja_ = nullptr;
  std::vector<double> values_;  // Ipopt writes the triplet values here

  // What learn_structure() last learned from: a solve whose system has the same stages and
  // triplet pattern (every re-solve of an mpc flight) keeps ldlt_ and destination_.
  StageMap learned_stages_;
  int learned_dim_ = 0;
  bool learned_eliminate_slacks_ = false;
  std::vector<Ipopt::Index> learned_ia_, learned_ja_;
  std::unique_ptr<BlockTridiagonalLdlt> ldlt_;
  std::vector<int> stage_position_;  // row of the augmented system -> row in stage order
                                     // (-1 for a slack row taken out of the stages)
  // Ipopt's slack rows, eliminated before the stages are factored: slack i is row first_slack_ +
  // i, with the diagonal slack_diagonal_[i] (D_s + delta_x > 0) and the entry slack_coupling_[i]
  // (-1) in its multiplier's row, at multiplier_position_[i] in stage order. Each is a positive
  // 1x1 pivot that only changes its multiplier's diagonal (multiplier_diagonal_[i], which
  // multiplier_assigned_[i] says whether a triplet assigns), so the dense stages lose a row per
  // inequality and the inertia gains exactly one positive eigenvalue per slack.
  int first_slack_ = 0;
  std::vector<double> slack_diagonal_, slack_coupling_;
  std::vector<int> multiplier_position_;
  std::vector<double*> multiplier_diagonal_;
  std::vector<char> multiplier_assigned_;
  std::vector<double*> destination_;  // triplet -> the block entry it adds into
  // The triplets by destination: each entry's first triplet is assigned, the others added in
  // triplet order, so no factorization has to zero the blocks first (entries no triplet
  // reaches stay zero from learn_structure()).
  std::vector<int> assigned_triplets_, added_triplets_;
  std::vector<double> rhs_, solution_, work_;  // in stage order
  // With eliminated slacks, in Ipopt's order: the solution, and the refinement's residual and
  // correction.
  std::vector<double> full_solution_, full_residual_, full_correction_;
  // Max abs triplet value of the last factorization: the residual test's scale of K with the
  // slacks (a diagonal split over two triplets counts each part, within a factor 2 of K's).
  double augmented_scale_ = 0.0;
  bool refactor_pending_ = false;  // IncreaseQuality() asks for a stricter factorization
  // The singularity threshold's ceiling (BlockTridiagonalLdlt::set_max_pivot_threshold): a tenth
  // of the smallest delta_c Ipopt regularises a singular system with, read from its options.
  double max_pivot_threshold_ = std::numeric_limits<double>::infinity();  // until InitializeImpl
  int negative_eigenvalues_ = 0;

  // Solve K x = b and return the relative residual after refinement; write_solution then puts x
  // into Ipopt's row order. Without eliminated slacks the stages hold K itself (x is solution_,
  // in stage order); with them, they hold the reduced system, whose max|K| has the -c^2/d terms
  // (up to 1/delta_x) and would make its relative residual look small, so the refinement
  // measures and corrects K's own residual (x is full_solution_).
  double solve_in_stages(const double* b, int nrhs);
  double solve_with_slacks(const double* b, int nrhs);
  void write_solution(double* x, int nrhs) const;
  void reserve_solve_buffers(int nrhs);
  // One solve with the eliminated slacks: reduce b, solve the stages, recover the slacks.
  void solve_eliminated(const double* b, double* x, int nrhs);
  // r = b - K x over Ipopt's triplets (symmetric, one triangle); returns max|r|.
  double residual_of_augmented_system(const double* x, const double* b, double* r, int nrhs) const;

  // Reads MUMPS's options once per solve, when the solve first needs MUMPS.
  bool initialize_mumps();

  Ipopt::SmartPtr<Ipopt::MumpsSolverInterface> mumps_;
  bool mumps_active_ = false;
  bool mumps_structure_known_ = false;
  bool mumps_initialized_ = false;
  const Ipopt::OptionsList* options_ = nullptr;  // Ipopt's, valid for the solve
  std::string prefix_;

  // Debugging aid (environment ICEPLAN_KKT_SHADOW=FILE): every structured system is also
  // factored and solved by a second MUMPS, and one line per factorization and solve compares
  // status, inertia and residuals (see shadow_factor / shadow_solve).
  void shadow_factor(bool structured_ok, bool check_NegEVals, Ipopt::Index numberOfNegEVals);
  void shadow_solve(const double* rhs_in, const double* structured_x, Ipopt::Index nrhs,
                    double structured_residual);
  std::FILE* shadow_file_ = nullptr;
  Ipopt::SmartPtr<Ipopt::MumpsSolverInterface> shadow_;
  bool shadow_structure_known_ = false;
  Ipopt::ESymSolverStatus shadow_status_ = Ipopt::SYMSOLVER_SUCCESS;
  int shadow_factorizations_ = 0;
  std::vector<double> shadow_rhs_, shadow_x_, shadow_work_;
};

}  // namespace iceplan::kkt
