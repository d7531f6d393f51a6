#include "meander/eval/localization_trace.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "meander/eval/coverage_drawing.hpp"

namespace meander::eval {
namespace {

// 100 s on a part with a small error, then a collapse on a transit: 1 m off from t = 100 s on.
std::vector<LocalizationSample> CollapseAtHundredSeconds() {
  std::vector<LocalizationSample> trace;
  for (int t = 0; t < 200; ++t)
    trace.push_back({double(t), t < 100 ? 0 : kTransitStretch, Pose2(0.01 * t, 0.0, 0.0),
                     Pose2(0.01 * t, t < 100 ? 0.05 : 1.0, t < 100 ? -0.02 : 0.4)});
  return trace;
}

TEST(LocalizationTrace, SummaryFindsWhenTheEstimateWasLost) {
  const LocalizationSummary s = SummarizeLocalization(CollapseAtHundredSeconds());
  EXPECT_NEAR(s.mean_position_error_m, 0.525, 1e-12);
  EXPECT_DOUBLE_EQ(s.max_position_error_m, 1.0);
  EXPECT_DOUBLE_EQ(s.max_abs_heading_error_rad, 0.4);
  EXPECT_DOUBLE_EQ(s.lost_share, 0.5);
  EXPECT_DOUBLE_EQ(s.first_lost_time_s, 100.0);
  EXPECT_DOUBLE_EQ(s.heading_lost_share, 0.5);  // 0.4 rad from t = 100 s on
  EXPECT_DOUBLE_EQ(s.first_heading_lost_time_s, 100.0);
  const LocalizationSummary none = SummarizeLocalization({{0.0, 0, {}, Pose2(0.1, 0.0, 0.0)}, {1.0, 0, {}, Pose2(0.0, 0.3, 0.0)}});
  EXPECT_DOUBLE_EQ(none.lost_share, 0.0);  // 0.3 m is the threshold, not beyond it
  EXPECT_DOUBLE_EQ(none.first_lost_time_s, -1.0);
  EXPECT_DOUBLE_EQ(none.heading_lost_share, 0.0);
  EXPECT_DOUBLE_EQ(none.first_heading_lost_time_s, -1.0);
}

TEST(LocalizationTrace, CsvHasAHeaderAndARowPerSample) {
  std::istringstream csv(LocalizationCsv(CollapseAtHundredSeconds()));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time_s,position_error_m,heading_error_rad,motion,part,true_x,true_y,true_theta,est_x,est_y,est_theta");
  std::getline(csv, line);
  EXPECT_EQ(line, "0.0,0.0500,-0.0200,part,0,0.0000,0.0000,0.0000,0.0000,0.0500,-0.0200");
  int rows = 1;
  std::string last;
  while (std::getline(csv, line)) ++rows, last = line;
  EXPECT_EQ(rows, 200);
  EXPECT_EQ(last, "199.0,1.0000,0.4000,transit,-1,1.9900,0.0000,0.0000,1.9900,1.0000,0.4000");
}

// The topmost dark pixel of the error curve in a picture column, in the upper panel.
int TopmostDarkRow(const io::Canvas& c, int col) {
  for (int row = 70; row < 300; ++row) {
    const io::Rgb p = c.GetPixel(col, row);
    if (p.r < 60 && p.g < 60 && p.b < 60) return row;
  }
  return -1;
}

TEST(LocalizationTrace, PictureShowsTheStepOfTheCollapse) {
  const io::Canvas c = DrawLocalizationError(CollapseAtHundredSeconds(), "test");
  ASSERT_EQ(c.width(), 1200);
  const int before = TopmostDarkRow(c, 64 + 1112 / 4), after = TopmostDarkRow(c, 64 + 3 * 1112 / 4);
  ASSERT_GT(before, 0);
  ASSERT_GT(after, 0);
  EXPECT_LT(after + 100, before);  // 1 m is drawn well above 0.05 m
  EXPECT_THROW(DrawLocalizationError({}, "empty"), std::invalid_argument);
}

}  // namespace
}  // namespace meander::eval
