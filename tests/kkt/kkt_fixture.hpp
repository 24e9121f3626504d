// What the KktSolver tests share: an augmented system as Ipopt's StdAugSystemSolver hands it to
// the linear solver (triplets in Ipopt's row order), and a KktSolver held as Ipopt holds it.
#pragma once

#include <gtest/gtest.h>
#include <IpIpoptApplication.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <sstream>
#include <vector>

#include "kkt/kkt_solver.hpp"
#include "kkt/stage_map.hpp"

namespace iceplan::testing {

// Rows [x (free variables) | s | y_c | y_d], lower- or upper-triangle triplets, 1-based,
// duplicates allowed (they add up).
struct AugmentedSystem {
  int dim = 0;
  int num_constraints = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;

  void add(int r, int c, double v) {
    rows.push_back(r + 1);
    cols.push_back(c + 1);
    values.push_back(v);
  }
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(dim, dim);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const int r = rows[i] - 1;
      const int c = cols[i] - 1;
      k(r, c) += values[i];
      if (r != c) k(c, r) += values[i];
    }
    return k;
  }
};

// A solver as Ipopt holds it, initialised with Ipopt's registered options (MUMPS reads its
// own when the solver falls back).
class SolverFixture {
 public:
  explicit SolverFixture(kkt::StageMap stages, kkt::KktSolverSettings settings = {})
      : app_(IpoptApplicationFactory()), solver_(new kkt::KktSolver(settings)) {
    std::istringstream no_options;
    app_->Options()->SetIntegerValue("print_level", 0);
    EXPECT_EQ(app_->Initialize(no_options), Ipopt::Solve_Succeeded);
    EXPECT_TRUE(solver_->ReducedInitialize(*app_->Jnlst(), *app_->Options(), ""));
    solver_->start_solve(std::move(stages), settings);
  }
  kkt::KktSolver& solver() { return *solver_; }
  // What Planner::solve does before the next Ipopt solve (a new TSymLinearSolver passes its
  // own copy of the same pattern): the structure is learned again or kept.
  void next_solve(kkt::StageMap stages, kkt::KktSolverSettings settings = {}) {
    solver_->start_solve(std::move(stages), settings);
    structure_known_ = false;
  }

  // New values, then the rhs' columns (dim rows each) are solved in place. expected_negative < 0
  // asks for no inertia check.
  Ipopt::ESymSolverStatus factor_and_solve(const AugmentedSystem& system, double* rhs, int nrhs,
                                           int expected_negative) {
    if (!structure_known_) {
      EXPECT_EQ(solver_->InitializeStructure(system.dim, static_cast<int>(system.values.size()),
                                             system.rows.data(), system.cols.data()),
                Ipopt::SYMSOLVER_SUCCESS);
      structure_known_ = true;
    }
    std::copy(system.values.begin(), system.values.end(), solver_->GetValuesArrayPtr());
    return solver_->MultiSolve(true, system.rows.data(), system.cols.data(), nrhs, rhs,
                               expected_negative >= 0, expected_negative);
  }
  Ipopt::ESymSolverStatus factor_and_solve(const AugmentedSystem& system, Eigen::VectorXd& rhs,
                                           int expected_negative) {
    return factor_and_solve(system, rhs.data(), 1, expected_negative);
  }
  // The same matrix again (Ipopt's new_matrix = false), as for a second right-hand side.
  Ipopt::ESymSolverStatus solve_again(const AugmentedSystem& system, double* rhs, int nrhs,
                                      int expected_negative) {
    return solver_->MultiSolve(false, system.rows.data(), system.cols.data(), nrhs, rhs,
                               expected_negative >= 0, expected_negative);
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<kkt::KktSolver> solver_;
  bool structure_known_ = false;
};

}  // namespace iceplan::testing
