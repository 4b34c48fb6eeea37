// Tests of librl/learning_curve.cc: exact CSV round trips with extra columns, one-line parse
// errors naming the line, timing-blind comparison, and the SVG's reference lines.
#include "librl/learning_curve.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "librl/binary_io.h"

namespace stormer::rl {
namespace {

std::vector<CurvePoint> Curve() {
  CurvePoint p;
  p.cycle = 1;
  p.updates = 12345;
  p.seconds = 1.23456789;
  p.cycle_seconds = 0.5;
  p.progress = {300, 270, 0.9, {0.876543210123, 0.93}, 4.123456789};
  p.train_success = 0.8125;
  p.extra = {260.0, 260.0 / 300.0};
  CurvePoint q = p;
  q.cycle = 2;
  q.updates = 23456;
  return {p, q};
}

const std::vector<std::string> kExtra = {"successes_observed", "rate_observed"};

TEST(LearningCurveTest, ExactCsvRoundTripsAndTimingIsIgnoredInComparisons) {
  const std::vector<CurvePoint> curve = Curve();
  const std::vector<CurvePoint> back = ParseCurveCsv(CurveCsv(curve, kExtra, true), kExtra, "x");
  EXPECT_EQ(back, curve);
  std::vector<CurvePoint> other = curve;
  other[1].seconds = 99.0;
  EXPECT_TRUE(SameCurveIgnoringTiming(curve, other));
  other[1].progress.successes = 1;
  EXPECT_FALSE(SameCurveIgnoringTiming(curve, other));
  // The readable form parses too (rounded).
  EXPECT_EQ(ParseCurveCsv(CurveCsv(curve, kExtra), kExtra, "x").size(), 2u);
}

TEST(LearningCurveTest, BadCsvIsAnErrorNamingTheLine) {
  const std::string csv = CurveCsv(Curve(), kExtra, true);
  const auto message = [](const std::string& text, const std::vector<std::string>& extra) {
    try {
      ParseCurveCsv(text, extra, "c.csv");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(csv, {}).find("line 1"), std::string::npos);  // other extra columns
  std::string broken = csv;
  broken.replace(broken.rfind("0.9,"), 3, "nan");
  EXPECT_NE(message(broken, kExtra).find("line 3"), std::string::npos);
  EXPECT_NE(message(csv + "1,2\n", kExtra).find("line 4"), std::string::npos);
  EXPECT_NE(message("", kExtra).find("empty"), std::string::npos);
}

TEST(LearningCurveTest, SvgDrawsTheCurveAndItsReferenceLines) {
  CurvePlot plot;
  plot.title = "a <title>";
  plot.references = {{0.95, "paper: 95%"}, {0.35, ""}};
  const std::string svg = CurveSvg(Curve(), plot);
  EXPECT_NE(svg.find("a &lt;title&gt;"), std::string::npos);
  EXPECT_NE(svg.find("paper: 95%"), std::string::npos);
  EXPECT_NE(svg.find(">35%<"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(CurveSvg({}, plot).find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace stormer::rl
