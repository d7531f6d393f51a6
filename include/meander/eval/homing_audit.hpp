#pragma once
// Every homing result of a run against the true geometry (world side: it reads the true capture
// poses). The robot side calls the wrapped method as before and never sees the audit; the
// evaluation writes it as homing.csv, to see where and how a homing method errs in a real run
// (min-warping's false compass matches, DESIGN.md §3) rather than only in the §5.4 experiments.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meander/homing/homing_method.hpp"
#include "meander/sim/capture_log.hpp"

namespace meander::eval {

struct HomingAuditRecord {
  double time_s = 0.0;          // capture time of the current view
  double distance_m = 0.0;      // true distance between the two capture positions
  bool valid = false;           // the method returned a result
  double home_angle = 0.0;      // measured [rad]
  double compass = 0.0;         // measured [rad]
  double true_home_angle = 0.0; // from the true capture poses (sim::TrueHoming) [rad]
  double true_compass = 0.0;    // [rad]
  bool predicted = false;       // the robot passed a prediction (its own estimates)
  double predicted_compass = 0.0;
  double match_value = 0.0;
  double match_ratio = 0.0;

  double CompassError() const;  // measured − true, wrapped [rad]
  double HomeError() const;     // measured − true, wrapped [rad]
};

// Decorator: forwards every call to `inner` and records the result with the truth.
class AuditedHoming final : public homing::HomingMethod {
 public:
  AuditedHoming(std::unique_ptr<homing::HomingMethod> inner, const sim::CaptureLog& captures);

  homing::HomingMeasurement Home(const homing::View& snapshot, const homing::View& current,
                                 const std::optional<homing::HomingPrediction>& prediction) override;
  bool NeedsImages() const override { return inner_->NeedsImages(); }
  bool HasMatchRatio() const override { return inner_->HasMatchRatio(); }
  double OutlierRate() const override { return inner_->OutlierRate(); }

  const std::vector<HomingAuditRecord>& records() const { return records_; }

 private:
  std::unique_ptr<homing::HomingMethod> inner_;
  const sim::CaptureLog& captures_;
  std::vector<HomingAuditRecord> records_;
};

// One row per record, with a header.
std::string HomingAuditCsv(const std::vector<HomingAuditRecord>& records);

// Valid results with a prediction (the landmark measurements the filter corrects with): share
// with |compass error| > threshold, and the median |compass error|. Calls without a prediction
// (full searches: whole-map place searches, homing on the dock view) are counted apart, for they
// compare views metres apart on purpose.
struct HomingAuditSummary {
  int valid = 0;
  double median_abs_compass_error_rad = 0.0;
  double false_compass_share = 0.0;  // |compass error| > kFalseCompassError
  int full_searches = 0;             // calls without a prediction
  int full_search_valid = 0;         // ... that gave a result
};
constexpr double kFalseCompassError = 0.3;  // [rad]
HomingAuditSummary SummarizeHomingAudit(const std::vector<HomingAuditRecord>& records);

}  // namespace meander::eval
