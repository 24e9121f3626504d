// Online re-routing (src/mpc/reroute.*): targets reported late (mpc.reports) are unknown to the
// planner before their report, and a change of beliefs makes the next re-plan route afresh.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/mpc.hpp"
#include "iceplan/route.hpp"
#include "iceplan/scenario.hpp"
#include "mpc/reroute.hpp"

namespace iceplan {
namespace {

Scenario load(const std::vector<std::string>& overrides = {}) {
  std::vector<Override> parsed;
  for (const std::string& text : overrides) parsed.push_back(parse_override(text));
  return load_scenario(std::string(ICEPLAN_TEST_DATA_DIR) + "/mpc/late_report.yaml", parsed);
}

TEST(LateReport, AnUnreportedTargetHasNoObservationRateForThePlannerOnly) {
  Scenario s = load();
  s.targets[2].reported = false;
  EXPECT_DOUBLE_EQ(planner_model(s).targets[2].uncertainty.b, 0.0);
  EXPECT_DOUBLE_EQ(planner_targets(s)[2].uncertainty.b, 0.0);
  EXPECT_DOUBLE_EQ(planner_model(s).targets[0].uncertainty.b, 5.0);
  EXPECT_DOUBLE_EQ(true_model(s).targets[2].uncertainty.b, 5.0);  // the world has it all along
}

TEST(LateReport, TheRouteLeavesOutAnUnreportedTargetAndSaysWhy) {
  Scenario s = load();
  s.targets[2].reported = false;
  const Route route = plan_route(s);
  for (const RouteVisit& visit : route.visits) EXPECT_NE(visit.target, 2);
  bool named = false;
  for (const RouteSkip& skip : route.skipped) {
    if (skip.target == 2) named = skip.why == RouteExclusion::kUnreported;
  }
  EXPECT_TRUE(named);
  EXPECT_STREQ(to_string(RouteExclusion::kUnreported), "unreported");
}

TEST(RerouteTrigger, FiresOnAReportAndOnATargetMovedFarFromItsRoutedPosition) {
  Scenario s = load();
  s.targets[2].reported = false;
  RerouteTrigger trigger(s);
  trigger.routed(s, 0.0);
  EXPECT_EQ(trigger.reason(s, 2.0), "");
  s.targets[0].north_m += 0.5 * kRerouteFootprints / 0.05;  // half the threshold: holds
  EXPECT_EQ(trigger.reason(s, 2.0), "");
  s.targets[2].reported = true;
  EXPECT_EQ(trigger.reason(s, 4.0), "berg-c reported");
  trigger.routed(s, 4.0);
  EXPECT_EQ(trigger.reason(s, 6.0), "");
  s.targets[1].east_m += 1.2 * kRerouteFootprints / 0.05;  // 72 m: past 3 / k = 60 m
  EXPECT_EQ(trigger.reason(s, 6.0), "berg-b 72 m from where the route had it");
}

TEST(RerouteTrigger, IsOffWithoutTheRouteStartOrWithRerouteFalse) {
  for (const char* off : {"initial_guess=straight", "mpc.reroute=false"}) {
    Scenario s = load({off});
    s.targets[2].reported = false;
    RerouteTrigger trigger(s);
    trigger.routed(s, 0.0);
    s.targets[2].reported = true;
    EXPECT_EQ(trigger.reason(s, 2.0), "") << off;
  }
}

// End to end: the re-plan at the report is cold and re-routed, every other one hot; with
// mpc.reroute false the flight hot-starts throughout.
TEST(MpcReroute, TheReplanAtALateReportIsSolvedColdFromANewRoute) {
  const MpcResult result = run_mpc(load());
  ASSERT_EQ(result.log.size(), 6u);
  EXPECT_EQ(result.summary.failed_steps, 0);
  EXPECT_EQ(result.summary.reroutes, 1);
  for (const MpcStep& step : result.log) {
    const bool at_report = step.step == 3;  // t = 6 s
    EXPECT_EQ(step.rerouted, at_report) << "step " << step.step;
    if (step.step > 0) {
      EXPECT_EQ(step.warm_start, !at_report) << "step " << step.step;
    }
    if (at_report) {
      EXPECT_EQ(step.event.rfind("re-routed: berg-c reported", 0), 0u) << step.event;
    }
  }
  const MpcResult hot = run_mpc(load({"mpc.reroute=false"}));
  EXPECT_EQ(hot.summary.reroutes, 0);
  EXPECT_EQ(hot.summary.warm_steps, 5);
}

TEST(LateReport, ABadReportIsBadInputNamingItsKey) {
  struct Case {
    std::string set, key, expected;
  };
  const Case cases[] = {
      {"mpc.reports=[{target: berg-z, at_s: 2.0}]", "mpc.reports[0].target",
       "expected the name of a target, got 'berg-z'"},
      {"mpc.reports=[{target: berg-c, at_s: 2.0}, {target: berg-c, at_s: 4.0}]",
       "mpc.reports[1].target", "expected one report per target"},
      {"mpc.reports=[{target: berg-c, at_s: 30.0}]", "mpc.reports[0].at_s",
       "expected a number in [0, 12], got 30"},
      {"mpc.reports=[{target: berg-c}]", "mpc.reports[0]", "at_s"},
  };
  for (const Case& c : cases) {
    try {
      load({c.set});
      ADD_FAILURE() << c.set << " was accepted";
    } catch (const std::exception& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.key), std::string::npos) << message;
      EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace iceplan
