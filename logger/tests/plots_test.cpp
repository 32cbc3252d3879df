// What the standard plots show, read from the gnuplot script they run (no gnuplot needed): the
// y range comes from the data after settling, the settling and the steady window are shaded,
// the title names the scenario and the commit, wheel pairs are told apart by dash type or
// merged when equal; and the palette has ten and more colours a reader tells apart.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <string>

#include "rovercosim/logger/gnuplot.hpp"
#include "rovercosim/logger/plots.hpp"

namespace rovercosim::logger {
namespace {

// A 3 s run, settling until 1 s (the front left wheel up to 950 N while the rover drops onto the
// soil), released at 1 s (the front wheels swing 0 .. 700 N for 0.3 s), then steady: front and
// rear wheels equal left and right, the middle ones 20 N apart.
std::vector<StepRecord> syntheticRun() {
  std::vector<StepRecord> steps;
  for (int k = 0; k <= 300; ++k) {
    StepRecord r;
    const double t = 0.01 * k;
    r.kinematics.step = static_cast<std::uint64_t>(k);
    r.kinematics.time_s = t;
    const double wave = 5.0 * std::sin(7.0 * t);
    const double settling = t < 1.0 ? 700.0 * std::exp(-5.0 * t) : 0.0;  // 950 N at t = 0
    const double release = t >= 1.0 && t < 1.3 ? 450.0 * std::sin(30.0 * t) : 0.0;
    r.contacts.force_normal_N = {250.0 + settling + release + wave, 250.0 + release + wave, 300.0 + wave,
                                 320.0 + wave,                      200.0 + wave,           200.0 + wave};
    for (int w = 0; w < kWheelCount; ++w) r.contacts.slip[w] = t < 1.0 ? 0.0 : 0.3 + 0.01 * std::sin(3.0 * t);
    steps.push_back(r);
  }
  return steps;
}

PlotInput inputOf(const std::vector<StepRecord>& steps, double settle_s) {
  PlotInput in;
  in.label = "torque-step-test";
  in.steps = &steps;
  in.settle_s = settle_s;
  in.summary.steady_start_s = 2.0;
  in.summary.steady_end_s = 2.75;
  return in;
}

std::string scriptOf(const std::vector<PlotInput>& inputs, double release_s = kReleaseTransient_s) {
  PlotParams params;
  params.svg = false;
  params.commit = "abc1234-dirty";
  params.release_s = release_s;
  std::vector<std::string> data;
  for (std::size_t i = 0; i < inputs.size(); ++i) data.push_back("/d/run" + std::to_string(i) + ".dat");
  return standardPlotScript(inputs, data, "/d/steady.dat", "/out", params).text;
}

// The commands that draw one figure: from its "set output" to the next.
std::string figure(const std::string& script, const std::string& name) {
  const std::string start = "set output '/out/" + name + ".png'\n";
  const std::size_t a = script.find(start);
  EXPECT_NE(a, std::string::npos) << name;
  if (a == std::string::npos) return {};
  return script.substr(a, script.find("set output\n", a) - a);
}

std::pair<double, double> yrange(const std::string& fig) {
  std::smatch m;
  const std::regex re(R"(set yrange \[([-0-9.e+]+):([-0-9.e+]+)\])");
  EXPECT_TRUE(std::regex_search(fig, m, re)) << fig;
  if (m.empty()) return {NAN, NAN};
  return {std::stod(m[1]), std::stod(m[2])};
}

TEST(Plots, YRangeIsTheDataAfterSettlingAndReleaseWithASmallMargin) {
  ASSERT_EQ(kReleaseTransient_s, 0.5);
  const auto steps = syntheticRun();
  const auto [lo, hi] = yrange(figure(scriptOf({inputOf(steps, 1.0)}), "normal_forces"));
  // From 1.5 s: 195 .. 325 N (the 950 N of the settling and the 0 .. 700 N of the release left out).
  double min = 1e9, max = -1e9;
  for (const auto& r : steps) {
    if (r.kinematics.time_s < 1.5) continue;
    for (double f : r.contacts.force_normal_N) min = std::min(min, f), max = std::max(max, f);
  }
  const double span = max - min;
  EXPECT_LT(lo, min);
  EXPECT_GT(lo, min - 0.1 * span);
  EXPECT_GT(hi, max);
  EXPECT_LT(hi, max + 0.1 * span);
}

TEST(Plots, WithoutSettlingTheYRangeTakesInTheTransient) {
  const auto steps = syntheticRun();
  const auto [lo, hi] = yrange(figure(scriptOf({inputOf(steps, 0.0)}, 0.0), "normal_forces"));
  EXPECT_GT(hi, 950.0);
  EXPECT_LT(lo, 0.0);
}

TEST(Plots, ARecordingEndingInItsReleaseIsRangedFromSettling) {
  auto steps = syntheticRun();
  steps.resize(121);  // ends at 1.2 s
  const auto [lo, hi] = yrange(figure(scriptOf({inputOf(steps, 1.0)}), "normal_forces"));
  EXPECT_GT(hi, 600.0);  // the release swing, not the 950 N of the settling
  EXPECT_LT(hi, 950.0);
}

TEST(Plots, SettlingAndSteadyWindowAreShaded) {
  const auto steps = syntheticRun();
  const std::string script = scriptOf({inputOf(steps, 1.0)});
  for (const char* name : {"normal_forces", "nfd", "slip", "drawbar_pull"}) {
    const std::string fig = figure(script, name);
    EXPECT_NE(fig.find("set object rectangle from first 0, graph 0 to first 1, graph 1"), std::string::npos) << fig;
    EXPECT_NE(fig.find("set object rectangle from first 1, graph 0 to first 1.5, graph 1"), std::string::npos) << fig;
    EXPECT_NE(fig.find("set object rectangle from first 2, graph 0 to first 2.75, graph 1"), std::string::npos) << fig;
    EXPECT_NE(fig.find("transparent solid"), std::string::npos) << fig;
    EXPECT_NE(fig.find("behind"), std::string::npos) << fig;
  }
}

TEST(Plots, FurtherSteadyWindowsAreShadedAndNamed) {
  const auto steps = syntheticRun();
  PlotInput in = inputOf(steps, 1.0);
  in.summary.windows.push_back({"T0", {}});
  in.summary.windows.back().stats.steady_start_s = 1.5;
  in.summary.windows.back().stats.steady_end_s = 1.75;
  const std::string fig = figure(scriptOf({in}), "slip");
  EXPECT_NE(fig.find("set object rectangle from first 1.5, graph 0 to first 1.75, graph 1"), std::string::npos) << fig;
  EXPECT_NE(fig.find("set label 'T0' at first 1.5"), std::string::npos) << fig;
  EXPECT_NE(fig.find("set label 'steady window' at first 2,"), std::string::npos) << fig;
}

TEST(Plots, TitleNamesTheScenarioAndTheCommit) {
  const auto steps = syntheticRun();
  const std::string fig = figure(scriptOf({inputOf(steps, 1.0)}), "slip");
  EXPECT_NE(fig.find("set title 'Wheel longitudinal slip: torque-step-test (commit abc1234-dirty)'"), std::string::npos)
      << fig;
}

TEST(Plots, SeveralRecordingsAreCountedInTheTitleAndLabelEachShadingOnce) {
  const auto steps = syntheticRun();
  PlotInput other = inputOf(steps, 0.5);
  other.label = "other";
  other.summary.steady_start_s = 1.75;
  const std::string fig = figure(scriptOf({inputOf(steps, 1.0), other}), "nfd");
  EXPECT_NE(fig.find("set title 'Normal force dispersion η (population form): 2 recordings (commit abc1234-dirty)'"),
            std::string::npos)
      << fig;
  EXPECT_NE(fig.find("from first 1.75, graph 0 to first 2.75"), std::string::npos) << fig;
  EXPECT_NE(fig.find("from first 2, graph 0 to first 2.75"), std::string::npos) << fig;
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = fig.find(what); at != std::string::npos; at = fig.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("set label 'steady window'"), 1u);
  EXPECT_EQ(count("set label 'settling'"), 1u);
  EXPECT_EQ(count("title 'other η'"), 1u);
}

TEST(Plots, EqualWheelPairsAreOneCurveOthersDashedOnTheRight) {
  const auto steps = syntheticRun();
  const std::string fig = figure(scriptOf({inputOf(steps, 1.0)}), "normal_forces");
  // Front and rear agree left and right once settled (front left alone carries the settling
  // spike): one curve each; the middle pair differs.
  EXPECT_NE(fig.find("title 'front (L=R)'"), std::string::npos) << fig;
  EXPECT_NE(fig.find("title 'rear (L=R)'"), std::string::npos) << fig;
  EXPECT_EQ(fig.find("title 'FL'"), std::string::npos) << fig;
  std::smatch ml, mr;
  ASSERT_TRUE(std::regex_search(fig, ml, std::regex(R"(lc rgb '(#[0-9a-f]{6})' dt (\d+) title 'ML')"))) << fig;
  ASSERT_TRUE(std::regex_search(fig, mr, std::regex(R"(lc rgb '(#[0-9a-f]{6})' dt (\d+) title 'MR')"))) << fig;
  EXPECT_EQ(ml[1], mr[1]) << "one colour per axle";
  EXPECT_NE(ml[2], mr[2]) << "left and right in different dash types";
  // Every curve of the figure has its own look.
  std::set<std::string> looks;
  std::size_t curves = 0;
  const std::regex look(R"(lc rgb '#[0-9a-f]{6}' dt \d+)");
  for (auto it = std::sregex_iterator(fig.begin(), fig.end(), look); it != std::sregex_iterator(); ++it, ++curves) {
    looks.insert(it->str());
  }
  EXPECT_EQ(curves, 4u);
  EXPECT_EQ(looks.size(), curves);
}

TEST(Plots, PaletteHasTenAndMoreColoursThatLookDifferent) {
  const auto& palette = plotPalette();
  ASSERT_GE(palette.size(), 10u);
  const auto rgb = [](const std::string& c) {
    return std::array<int, 3>{std::stoi(c.substr(1, 2), nullptr, 16), std::stoi(c.substr(3, 2), nullptr, 16),
                              std::stoi(c.substr(5, 2), nullptr, 16)};
  };
  for (std::size_t i = 0; i < palette.size(); ++i) {
    for (std::size_t j = i + 1; j < palette.size(); ++j) {
      const auto a = rgb(palette[i]), b = rgb(palette[j]);
      const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      EXPECT_GT(d, 60.0) << palette[i] << " and " << palette[j] << " are too alike";
    }
  }
  // Past the palette the dash type moves on: 30 curves, 30 looks.
  std::set<std::string> styles;
  for (std::size_t i = 0; i < 30; ++i) styles.insert(gnuplotLineStyle(i));
  EXPECT_EQ(styles.size(), 30u);
}

TEST(Plots, RangeOfAFlatSeriesIsNotEmpty) {
  ValueRange r;
  r.add(0.0);
  r.add(NAN);
  EXPECT_EQ(gnuplotRange(r), "[-1:1]");
  EXPECT_EQ(gnuplotRange(ValueRange{}), "[*:*]");
}

}  // namespace
}  // namespace rovercosim::logger
