// The sweep's axes and runs: ranges, lists, fixed values, and the errors.
#include <gtest/gtest.h>

#include "sweep_plan.hpp"

using namespace flotsam::cli;

TEST(SweepPlan, RangeHasBothEndsAndEvenSteps) {
  const SweepAxis a = parse_sweep_axis("paddle.0.period=1.2:2.4:7");
  EXPECT_EQ(a.key, "paddle.0.period");
  const std::vector<std::string> expected = {"1.2", "1.4", "1.6", "1.8", "2", "2.2", "2.4"};
  ASSERT_EQ(a.values.size(), expected.size());
  // Read as the user wrote them, not 1.5999999999999999
  EXPECT_EQ(a.values, expected);
  EXPECT_EQ(a.values.front(), "1.2");
  EXPECT_EQ(a.values.back(), "2.4");
}

TEST(SweepPlan, DescendingRangeAndSingleValue) {
  const SweepAxis d = parse_sweep_axis("x=1:0:3");
  EXPECT_EQ(d.values, (std::vector<std::string>{"1", "0.5", "0"}));
  EXPECT_EQ(parse_sweep_axis("x=2:2:1").values, (std::vector<std::string>{"2"}));
}

TEST(SweepPlan, ListsOfNumbersAndWords) {
  EXPECT_EQ(parse_sweep_axis("fluid.integrator=verlet,symplectic").values,
            (std::vector<std::string>{"verlet", "symplectic"}));
  EXPECT_EQ(parse_sweep_axis("fluid.spacing=0.02").values, (std::vector<std::string>{"0.02"}));
  // A TOML array is one value, commas and all
  EXPECT_EQ(parse_sweep_axis("tank.size=[1.0, 0.5]").values, (std::vector<std::string>{"[1.0, 0.5]"}));
}

TEST(SweepPlan, BadSpecsNameTheArgument) {
  for (const char* bad : {"novalue", "=1", "x=", "x=1:2", "x=1:2:3:4", "x=a:2:3", "x=1:2:0", "x=1:2:2.5",
                          "x=1:2:1", "x=1,,2", "x=1:nan:3"}) {
    try {
      parse_sweep_axis(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const SweepSpecError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(SweepPlan, EveryCombinationFirstAxisSlowest) {
  const std::vector<SweepAxis> axes = {parse_sweep_axis("a=1,2"), parse_sweep_axis("b=x,y,z")};
  const std::vector<SweepRun> runs = expand_sweep(axes);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].overrides, (std::vector<std::string>{"a=1", "b=x"}));
  EXPECT_EQ(runs[2].overrides, (std::vector<std::string>{"a=1", "b=z"}));
  EXPECT_EQ(runs[3].overrides, (std::vector<std::string>{"a=2", "b=x"}));
  EXPECT_EQ(runs[5].values, (std::vector<std::string>{"2", "z"}));
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, i);
}

TEST(SweepPlan, NumbersRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, 2.0, -1.5e-7, 12345.678}) EXPECT_EQ(std::stod(format_sweep_number(v)), v);
  EXPECT_EQ(format_sweep_number(2.0), "2");
}
