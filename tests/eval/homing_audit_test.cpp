// The homing audit: it passes results through unchanged and scores them against the true capture
// poses (a compass off by a known amount is counted as false).

#include "meander/eval/homing_audit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "meander/core/angles.hpp"
#include "meander/sim/noise_model_homing.hpp"

namespace meander::eval {
namespace {

// Exact homing, then its compass turned by `compass_offset` on every second call.
class ExactWithAFalseCompass final : public homing::HomingMethod {
 public:
  ExactWithAFalseCompass(const sim::CaptureLog& log, double compass_offset) : log_(log), offset_(compass_offset) {}
  homing::HomingMeasurement Home(const homing::View& snapshot, const homing::View& current,
                                 const std::optional<homing::HomingPrediction>&) override {
    homing::HomingMeasurement m = sim::TrueHoming(log_.Get(snapshot.capture_id).true_pose, log_.Get(current.capture_id).true_pose);
    if (calls_++ % 2 == 1) m.compass = WrapAngle(m.compass + offset_);
    return m;
  }
  bool NeedsImages() const override { return false; }

 private:
  const sim::CaptureLog& log_;
  double offset_;
  int calls_ = 0;
};

TEST(HomingAudit, RecordsTheTruthAndPassesResultsThrough) {
  sim::CaptureLog log;
  const int64_t snap = log.Add(1.0, Pose2(1.0, 1.0, 0.5));
  const int64_t cur = log.Add(2.0, Pose2(0.0, 1.0, -0.2));
  AuditedHoming audit(std::make_unique<ExactWithAFalseCompass>(log, 0.7), log);
  homing::View s{snap, 1.0, nullptr}, c{cur, 2.0, nullptr};
  const homing::HomingMeasurement first = audit.Home(s, c, homing::HomingPrediction{0.1, 0.6});
  const homing::HomingMeasurement second = audit.Home(s, c, std::nullopt);
  // Passed through: the second call's compass carries the offset.
  EXPECT_NEAR(AngleDiff(second.compass, first.compass), 0.7, 1e-12);

  ASSERT_EQ(audit.records().size(), 2u);
  const HomingAuditRecord& a = audit.records()[0];
  EXPECT_DOUBLE_EQ(a.time_s, 2.0);
  EXPECT_NEAR(a.distance_m, 1.0, 1e-12);
  EXPECT_NEAR(a.true_home_angle, 0.2, 1e-12);  // snapshot due east, robot facing -0.2
  EXPECT_NEAR(a.true_compass, 0.7, 1e-12);     // 0.5 − (−0.2)
  EXPECT_NEAR(a.CompassError(), 0.0, 1e-12);
  EXPECT_TRUE(a.predicted);
  EXPECT_DOUBLE_EQ(a.predicted_compass, 0.6);
  EXPECT_NEAR(audit.records()[1].CompassError(), 0.7, 1e-12);
  EXPECT_FALSE(audit.records()[1].predicted);

  // The summary scores the predicted call (a landmark measurement) and counts the full search
  // apart.
  HomingAuditSummary sum = SummarizeHomingAudit(audit.records());
  EXPECT_EQ(sum.valid, 1);
  EXPECT_DOUBLE_EQ(sum.false_compass_share, 0.0);
  EXPECT_EQ(sum.full_searches, 1);
  EXPECT_EQ(sum.full_search_valid, 1);
  audit.Home(s, c, homing::HomingPrediction{0.1, 0.6});
  audit.Home(s, c, homing::HomingPrediction{0.1, 0.6});  // the fourth call: the offset
  sum = SummarizeHomingAudit(audit.records());
  EXPECT_EQ(sum.valid, 3);
  EXPECT_NEAR(sum.false_compass_share, 1.0 / 3.0, 1e-12);

  std::istringstream csv(HomingAuditCsv(audit.records()));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time_s,distance_m,valid,", 0), 0u);
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("2.0,1.000,1,", 0), 0u);
}

}  // namespace
}  // namespace meander::eval
