// Layout: the node-major z layout, the segment-major g layout and the KKT stages.
#include "nlp/layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace iceplan {
namespace {

struct Shape {
  int segments;
  int targets;
};

class LayoutTest : public ::testing::TestWithParam<Shape> {};

TEST_P(LayoutTest, SizesFollowTheFormulation) {
  const auto [S, K] = GetParam();
  const Layout layout(S, K);
  EXPECT_EQ(layout.num_segments(), S);
  EXPECT_EQ(layout.num_nodes(), S + 1);
  EXPECT_EQ(layout.num_modelled_targets(), K);
  EXPECT_EQ(layout.num_states(), 4 + K);
  EXPECT_EQ(layout.node_size(), 6 + K);
  EXPECT_EQ(layout.num_variables(), (S + 1) * (6 + K));
  EXPECT_EQ(layout.num_constraints(), S * (4 + K));
}

TEST_P(LayoutTest, VariablesCoverZExactlyOnceNodeMajor) {
  const auto [S, K] = GetParam();
  const Layout layout(S, K);
  std::vector<int> seen(static_cast<std::size_t>(layout.num_variables()), 0);
  auto mark = [&](int index, int node) {
    ASSERT_GE(index, 0);
    ASSERT_LT(index, layout.num_variables());
    ++seen[static_cast<std::size_t>(index)];
    // Node-major: every index of node j lies in [node_begin(j), node_begin(j) + node_size()).
    EXPECT_GE(index, layout.node_begin(node));
    EXPECT_LT(index, layout.node_begin(node) + layout.node_size());
  };
  for (int j = 0; j < layout.num_nodes(); ++j) {
    EXPECT_EQ(layout.node_begin(j), j * layout.node_size());
    for (int i = 0; i < Layout::kNumUavStates; ++i) mark(layout.state(j, i), j);
    for (int i = 0; i < Layout::kNumInputs; ++i) mark(layout.input(j, i), j);
    for (int t = 0; t < K; ++t) {
      mark(layout.uncertainty(j, t), j);
      EXPECT_EQ(layout.uncertainty(j, t), layout.state(j, Layout::kNumUavStates + t));
    }
  }
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], 1) << "z index " << k;
  // The named UAV states and inputs are distinct within a node.
  EXPECT_EQ(layout.state(0, Layout::kNorth), 0);
  EXPECT_NE(layout.state(0, Layout::kNorth), layout.state(0, Layout::kEast));
  EXPECT_NE(layout.state(0, Layout::kSpeed), layout.state(0, Layout::kHeading));
  EXPECT_NE(layout.input(0, Layout::kAccel), layout.input(0, Layout::kBank));
  EXPECT_EQ(layout.input(S, Layout::kNumInputs - 1), layout.num_variables() - 1);
}

TEST_P(LayoutTest, DefectRowsCoverGExactlyOnce) {
  const auto [S, K] = GetParam();
  const Layout layout(S, K);
  std::vector<int> seen(static_cast<std::size_t>(layout.num_constraints()), 0);
  for (int s = 0; s < S; ++s) {
    EXPECT_EQ(layout.segment_begin(s), s * layout.num_states());
    EXPECT_EQ(layout.uav_rows(s), layout.segment_begin(s));
    for (int i = 0; i < layout.num_states(); ++i) {
      const int row = layout.defect_row(s, i);
      ASSERT_GE(row, 0);
      ASSERT_LT(row, layout.num_constraints());
      EXPECT_GE(row, layout.segment_begin(s));
      EXPECT_LT(row, layout.segment_begin(s) + layout.num_states());
      ++seen[static_cast<std::size_t>(row)];
    }
    for (int t = 0; t < K; ++t) {
      EXPECT_EQ(layout.target_row(s, t), layout.defect_row(s, Layout::kNumUavStates + t));
    }
  }
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], 1) << "g row " << k;
}

TEST_P(LayoutTest, StagesAreNodesAndDefectsGoToTheLaterNode) {
  const auto [S, K] = GetParam();
  const Layout layout(S, K);
  EXPECT_EQ(layout.num_stages(), S + 1);
  for (int j = 0; j < layout.num_nodes(); ++j) {
    for (int i = 0; i < layout.node_size(); ++i) {
      EXPECT_EQ(layout.variable_stage(layout.node_begin(j) + i), j);
    }
  }
  for (int s = 0; s < S; ++s) {
    for (int i = 0; i < layout.num_states(); ++i) {
      const int stage = layout.constraint_stage(layout.defect_row(s, i));
      EXPECT_EQ(stage, s + 1);
      EXPECT_LT(stage, layout.num_stages());
    }
  }
}

// The sizes a scenario is measured by before any Layout is made (src/nlp/memory_estimate) are
// the Layout's own, and stage_rows the largest stage's KKT rows.
TEST_P(LayoutTest, SizeOfMatchesTheLayoutItEstimates) {
  const auto [S, K] = GetParam();
  for (const auto& [zones, recovery] : {std::pair{0, false}, std::pair{2, true}}) {
    const Layout layout(S, K, zones, recovery);
    const Layout::Size size = Layout::size_of(S, K, zones, recovery);
    EXPECT_EQ(size.variables, layout.num_variables());
    EXPECT_EQ(size.constraints, layout.num_constraints());
    EXPECT_EQ(size.stages, layout.num_stages());
    std::vector<int> rows(static_cast<std::size_t>(layout.num_stages()), 0);
    for (int z = 0; z < layout.num_variables(); ++z) ++rows[layout.variable_stage(z)];
    for (int g = 0; g < layout.num_constraints(); ++g) ++rows[layout.constraint_stage(g)];
    EXPECT_EQ(size.stage_rows, *std::max_element(rows.begin(), rows.end()));
  }
}

// A named function, not a lambda (its parameter would shadow the macro's); names built with +=
// (GCC 12 -Wrestrict false positive on "S" + std::string, PR 105329).
std::string shape_name(const ::testing::TestParamInfo<Shape>& param_info) {
  std::string name = "S";
  name += std::to_string(param_info.param.segments);
  name += "K";
  name += std::to_string(param_info.param.targets);
  return name;
}

INSTANTIATE_TEST_SUITE_P(Shapes, LayoutTest,
                         ::testing::Values(Shape{1, 0}, Shape{1, 1}, Shape{1, 4}, Shape{2, 0},
                                           Shape{2, 1}, Shape{2, 4}, Shape{30, 0}, Shape{30, 1},
                                           Shape{30, 4}),
                         shape_name);

}  // namespace
}  // namespace iceplan
