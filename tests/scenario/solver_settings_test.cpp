// The solver: section: multi-start counts, scaling and coarse-to-fine, and the Ipopt options the
// loader refuses itself (an integer out of int's range, mehrotra_algorithm).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/scenario_fixtures.hpp"

namespace iceplan {
namespace {

using testing::find_option;
using testing::kMinimal;
using testing::load_minimal;
using testing::text_error;

TEST(ScenarioValidation, MehrotraAlgorithmIsRefusedBecauseIpoptCrashesWithIt) {
  const auto error = text_error(kMinimal, {"solver.ipopt.mehrotra_algorithm=yes"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "solver.ipopt.mehrotra_algorithm");
  EXPECT_NE(std::string(error->what()).find("crashes in its restoration phase"), std::string::npos)
      << error->what();
  const auto in_file =
      text_error(std::string(kMinimal) + "solver:\n  ipopt: {mehrotra_algorithm: \"yes\"}\n");
  ASSERT_TRUE(in_file);
  EXPECT_EQ(std::string(in_file->what()).rfind("inline.yaml:", 0), 0u) << in_file->what();
  const Scenario off = load_minimal({"solver.ipopt.mehrotra_algorithm=no"});
  ASSERT_NE(find_option(off.solver, "mehrotra_algorithm"), nullptr);
}

TEST(ScenarioValidation, IpoptIntegerOutOfRange) {
  const auto error = text_error(kMinimal, {"solver.ipopt.max_iter=99999999999"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "solver.ipopt.max_iter");
  EXPECT_NE(std::string(error->what()).find("within the range of int"), std::string::npos);
}

TEST(LoadScenario, SolverStartsIsRead) {
  EXPECT_EQ(load_minimal({"solver.starts=4"}).solver.starts, 4);
  EXPECT_EQ(load_scenario_text(std::string(kMinimal) + "solver: {starts: 16}\n", "inline.yaml")
                .solver.starts,
            kMaxSolverStarts);
}

TEST(ScenarioValidation, SolverStartsOutOfRangeNamesTheKey) {
  for (const char* bad : {"0", "-3", "17", "1000000", "99999999999", "2.5", "many"}) {
    const auto error = text_error(kMinimal, {std::string("solver.starts=") + bad});
    ASSERT_TRUE(error) << bad;
    EXPECT_EQ(error->key(), "solver.starts") << bad;
    EXPECT_NE(std::string(error->what()).find("expected an integer"), std::string::npos)
        << error->what();
  }
  const auto in_file = text_error(std::string(kMinimal) + "solver: {starts: 0}\n", {});
  ASSERT_TRUE(in_file);
  EXPECT_EQ(std::string(in_file->what()).rfind("inline.yaml:", 0), 0u) << in_file->what();
  EXPECT_NE(
      std::string(in_file->what()).find("solver.starts: expected an integer in [1, 16], got 0"),
      std::string::npos)
      << in_file->what();
}

TEST(SolverSettings, ScalingAndCoarseToFineDefaultOffAndAreRead) {
  const Scenario defaults = load_minimal({});
  EXPECT_EQ(defaults.solver.scaling, NlpScaling::kNone);
  EXPECT_FALSE(defaults.solver.coarse_to_fine);
  const Scenario s = load_minimal({"solver.scaling=layout", "solver.coarse_to_fine=true"});
  EXPECT_EQ(s.solver.scaling, NlpScaling::kLayout);
  EXPECT_TRUE(s.solver.coarse_to_fine);
  EXPECT_STREQ(to_string(NlpScaling::kNone), "none");
  EXPECT_STREQ(to_string(NlpScaling::kLayout), "layout");
}

TEST(SolverSettings, BadScalingOrCoarseToFineNamesTheKey) {
  const auto scaling = text_error(std::string(kMinimal) + "solver: {scaling: gradient}\n");
  ASSERT_TRUE(scaling);
  EXPECT_EQ(std::string(scaling->what()),
            "inline.yaml:10:19: solver.scaling: expected one of none, layout, got 'gradient'");
  const auto coarse = text_error(kMinimal, {"solver.coarse_to_fine=2"});
  ASSERT_TRUE(coarse);
  EXPECT_EQ(coarse->key(), "solver.coarse_to_fine");
  EXPECT_NE(std::string(coarse->what()).find("expected"), std::string::npos);
}

}  // namespace
}  // namespace iceplan
