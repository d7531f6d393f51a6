#include "meander/eval/homing_audit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "meander/core/angles.hpp"
#include "meander/sim/noise_model_homing.hpp"

namespace meander::eval {

double HomingAuditRecord::CompassError() const { return AngleDiff(compass, true_compass); }
double HomingAuditRecord::HomeError() const { return AngleDiff(home_angle, true_home_angle); }

AuditedHoming::AuditedHoming(std::unique_ptr<homing::HomingMethod> inner, const sim::CaptureLog& captures)
    : inner_(std::move(inner)), captures_(captures) {}

homing::HomingMeasurement AuditedHoming::Home(const homing::View& snapshot, const homing::View& current,
                                              const std::optional<homing::HomingPrediction>& prediction) {
  const homing::HomingMeasurement m = inner_->Home(snapshot, current, prediction);
  const Pose2 s = captures_.Get(snapshot.capture_id).true_pose;
  const Pose2 c = captures_.Get(current.capture_id).true_pose;
  HomingAuditRecord r;
  r.time_s = current.stamp;
  r.distance_m = c.DistanceTo(s);
  r.valid = m.valid;
  r.home_angle = m.home_angle;
  r.compass = m.compass;
  const homing::HomingMeasurement truth = sim::TrueHoming(s, c);
  r.true_home_angle = truth.home_angle;
  r.true_compass = truth.compass;
  r.predicted = prediction.has_value();
  if (prediction) r.predicted_compass = prediction->compass;
  r.match_value = m.match_value;
  r.match_ratio = m.match_ratio;
  records_.push_back(r);
  return m;
}

std::string HomingAuditCsv(const std::vector<HomingAuditRecord>& records) {
  std::string out =
      "time_s,distance_m,valid,home_angle,compass,true_home_angle,true_compass,compass_error,home_error,"
      "predicted_compass,match_value,match_ratio\n";
  char line[256], predicted[32];
  for (const HomingAuditRecord& r : records) {
    predicted[0] = '\0';
    if (r.predicted) std::snprintf(predicted, sizeof predicted, "%.4f", r.predicted_compass);
    std::snprintf(line, sizeof line, "%.1f,%.3f,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%s,%.6g,%.4f\n", r.time_s, r.distance_m,
                  int(r.valid), r.home_angle, r.compass, r.true_home_angle, r.true_compass, r.CompassError(),
                  r.HomeError(), predicted, r.match_value, r.match_ratio);
    out += line;
  }
  return out;
}

HomingAuditSummary SummarizeHomingAudit(const std::vector<HomingAuditRecord>& records) {
  HomingAuditSummary s;
  std::vector<double> err;
  for (const HomingAuditRecord& r : records) {
    if (!r.predicted) {
      ++s.full_searches;
      s.full_search_valid += r.valid;
      continue;
    }
    if (r.valid) err.push_back(std::abs(r.CompassError()));
  }
  s.valid = int(err.size());
  if (err.empty()) return s;
  const auto mid = err.begin() + std::ptrdiff_t(err.size() / 2);
  std::nth_element(err.begin(), mid, err.end());
  s.median_abs_compass_error_rad = *mid;
  s.false_compass_share =
      double(std::count_if(err.begin(), err.end(), [](double e) { return e > kFalseCompassError; })) / double(err.size());
  return s;
}

}  // namespace meander::eval
