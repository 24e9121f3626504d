// build_sparsity: the Jacobian and Hessian triplet structures, checked against the Layout and
// against what CollocationNlp reports to Ipopt.
#include "nlp/sparsity.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "nlp/collocation_nlp.hpp"
#include "nlp/kernel_params.hpp"
#include "nlp/layout.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// K = 0 needs a non-uncertainty objective (only that kind models targets); K = 1, 4 use it.
Scenario scenario_with_modelled_targets(int k, int segments) {
  if (k == 0) return testing::small_scenario(ObjectiveKind::kQuadratic, segments, 1);
  return testing::small_scenario(ObjectiveKind::kUncertainty, segments, k);
}

class SparsityTest : public ::testing::TestWithParam<int> {
 protected:
  static constexpr int kSegments = 3;
  SparsityTest()
      : scenario_(scenario_with_modelled_targets(GetParam(), kSegments)),
        layout_(scenario_.horizon.segments, scenario_.num_modelled_targets()),
        params_(scenario_, layout_),
        sparsity_(build_sparsity(layout_, params_)) {}

  Scenario scenario_;
  Layout layout_;
  KernelParameters params_;
  Sparsity sparsity_;
};

TEST_P(SparsityTest, ModelsTheRequestedTargets) {
  EXPECT_EQ(layout_.num_modelled_targets(), GetParam());
  EXPECT_EQ(layout_.num_segments(), kSegments);
}

TEST_P(SparsityTest, HessianIsLowerTriangleWithoutDuplicates) {
  const auto& rows = sparsity_.hessian_rows;
  const auto& cols = sparsity_.hessian_cols;
  ASSERT_EQ(rows.size(), cols.size());
  ASSERT_FALSE(rows.empty());
  std::set<std::pair<int, int>> entries;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_GE(rows[k], cols[k]) << "entry " << k;
    EXPECT_GE(cols[k], 0);
    EXPECT_LT(rows[k], layout_.num_variables());
    EXPECT_TRUE(entries.emplace(rows[k], cols[k]).second)
        << "duplicate (" << rows[k] << ", " << cols[k] << ")";
  }
}

TEST_P(SparsityTest, JacobianEntriesAreDefectsOfTheSegmentHoldingTheirColumn) {
  const auto& rows = sparsity_.jacobian_rows;
  const auto& cols = sparsity_.jacobian_cols;
  ASSERT_EQ(rows.size(), cols.size());
  ASSERT_FALSE(rows.empty());
  std::set<int> rows_touched;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_GE(rows[k], 0);
    ASSERT_LT(rows[k], layout_.num_constraints());
    ASSERT_GE(cols[k], 0);
    ASSERT_LT(cols[k], layout_.num_variables());
    const int segment = rows[k] / layout_.num_states();
    const int node = layout_.variable_stage(cols[k]);
    EXPECT_TRUE(node == segment || node == segment + 1)
        << "row " << rows[k] << " (segment " << segment << ") has column " << cols[k] << " of node "
        << node;
    rows_touched.insert(rows[k]);
  }
  // Every defect row depends on something.
  EXPECT_EQ(static_cast<int>(rows_touched.size()), layout_.num_constraints());
}

TEST_P(SparsityTest, HessianDestinationsAreInRangeAndCoverEveryEntry) {
  const auto& destination = sparsity_.hessian_destination;
  const int nnz = static_cast<int>(sparsity_.hessian_rows.size());
  EXPECT_GE(static_cast<int>(destination.size()), nnz);
  std::vector<int> hits(static_cast<std::size_t>(nnz), 0);
  for (const int d : destination) {
    ASSERT_GE(d, 0);
    ASSERT_LT(d, nnz);
    ++hits[static_cast<std::size_t>(d)];
  }
  for (int k = 0; k < nnz; ++k) EXPECT_GT(hits[static_cast<std::size_t>(k)], 0) << "entry " << k;
}

TEST_P(SparsityTest, CountsMatchCollocationNlpInfo) {
  CollocationNlp nlp(scenario_);
  Ipopt::Index n = 0, m = 0, nnz_jac = 0, nnz_hess = 0;
  Ipopt::TNLP::IndexStyleEnum style = Ipopt::TNLP::FORTRAN_STYLE;
  ASSERT_TRUE(nlp.get_nlp_info(n, m, nnz_jac, nnz_hess, style));
  EXPECT_EQ(style, Ipopt::TNLP::C_STYLE);
  EXPECT_EQ(n, layout_.num_variables());
  EXPECT_EQ(m, layout_.num_constraints());
  EXPECT_EQ(nnz_jac, static_cast<Ipopt::Index>(sparsity_.jacobian_rows.size()));
  EXPECT_EQ(nnz_hess, static_cast<Ipopt::Index>(sparsity_.hessian_rows.size()));
  EXPECT_EQ(nlp.sparsity().hessian_rows, sparsity_.hessian_rows);
  EXPECT_EQ(nlp.sparsity().jacobian_cols, sparsity_.jacobian_cols);
}

// A named function, not a lambda (its parameter would shadow the macro's); += rather than
// "K" + std::string (GCC 12 -Wrestrict false positive, PR 105329).
std::string targets_name(const ::testing::TestParamInfo<int>& param_info) {
  std::string name = "K";
  name += std::to_string(param_info.param);
  return name;
}

INSTANTIATE_TEST_SUITE_P(ModelledTargets, SparsityTest, ::testing::Values(0, 1, 4), targets_name);

}  // namespace
}  // namespace iceplan
