// The Mesh: uniform times as they always were, refined node times, splits, node weights.
#include "iceplan/mesh.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>

namespace iceplan {
namespace {

TEST(Mesh, UniformTimesAreMultiplesOfTheSegmentLength) {
  const Mesh mesh = Mesh::uniform(4, 0.3);
  EXPECT_TRUE(mesh.is_uniform());
  EXPECT_EQ(mesh.num_nodes(), 5);
  for (int j = 0; j <= 4; ++j) EXPECT_EQ(mesh.time_s(j), j * 0.3);
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(mesh.midpoint_s(s), (s + 0.5) * 0.3);
    EXPECT_EQ(mesh.length_s(s), 0.3);
    EXPECT_EQ(mesh.node_weight(s, 0.3), 1.0);
  }
  EXPECT_EQ(mesh.segment_at(0.65), 2);
  EXPECT_EQ(mesh.segment_at(99.0), 3);
  EXPECT_EQ(mesh.nearest_node(0.44), 1);
  EXPECT_EQ(mesh.nearest_node(0.46), 2);
}

TEST(Mesh, SplittingKeepsEveryNodeAndTheHorizon) {
  const Mesh mesh = Mesh::uniform(3, 2.0).split({1, 4, 2});
  ASSERT_FALSE(mesh.is_uniform());
  ASSERT_EQ(mesh.num_segments(), 7);
  const std::vector<double> expected = {0.0, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0};
  EXPECT_EQ(mesh.node_times_s(), expected);
  EXPECT_DOUBLE_EQ(mesh.shortest_s(), 0.5);
  EXPECT_DOUBLE_EQ(mesh.longest_s(), 2.0);
  EXPECT_EQ(mesh.segment_at(2.0), 1);  // a node starts the segment after it
  EXPECT_EQ(mesh.segment_at(4.9), 5);
  // The node weights integrate the horizon as the uniform weights do (trapezoid plus the
  // half first and last segments, as a uniform mesh's S + 1 ones sum to S + 1).
  double sum = 0.0;
  for (int j = 0; j < mesh.num_nodes(); ++j) sum += mesh.node_weight(j, 2.0);
  EXPECT_DOUBLE_EQ(sum, 6.0 / 2.0 + 0.5 * (2.0 + 1.0) / 2.0);
  EXPECT_DOUBLE_EQ(mesh.node_weight(1, 2.0), 0.5 * (2.0 + 0.5) / 2.0);
  // Splitting nothing changes nothing.
  const Mesh same = Mesh::uniform(3, 2.0).split({1, 1, 1});
  EXPECT_TRUE(same.is_uniform());
}

TEST(Mesh, NodeTimesMustStartAtZeroAndIncrease) {
  EXPECT_THROW(Mesh::from_node_times({0.0}), std::invalid_argument);
  EXPECT_THROW(Mesh::from_node_times({1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Mesh::from_node_times({0.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Mesh::uniform(0, 1.0), std::invalid_argument);
  EXPECT_THROW(Mesh::uniform(3, 2.0).split({1, 0, 1}), std::invalid_argument);
  EXPECT_NO_THROW(Mesh::from_node_times({0.0, 0.5, 2.0}));
}

}  // namespace
}  // namespace iceplan
