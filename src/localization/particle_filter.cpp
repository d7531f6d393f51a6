#include "meander/localization/particle_filter.hpp"

#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>
#include <span>
#include <string>
#include <variant>

#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"
#include "meander/core/options.hpp"
#include "meander/localization/odometry_model.hpp"
#include "meander/localization/resampling.hpp"
#include "meander/localization/wheel_calibration.hpp"

namespace meander::localization {
namespace {

// A correction as stored in the history, so that a replay after a later-arriving (delayed)
// correction at an earlier step applies it again identically, including its resampling draw.
struct StoredLandmark {
  homing::HomingMeasurement measurement;
  ParticleCloud landmark;
  HomingCue cue;
};
struct HomingCorrection {
  std::vector<StoredLandmark> landmarks;
};
struct RangeCorrection {
  RangeScan scan;
  WallLine wall;
};
struct MapRangeCorrection {
  RangeScan scan;
  std::shared_ptr<const LikelihoodField> field;
};
// Widening the cloud (ParticleFilterOptions::homing_unexplained_release): every particle moved by
// its own stored standard normal draws (3 M of them), so that a replay widens it the same way.
struct DiffusionCorrection {
  double sd_xy = 0.0, sd_theta = 0.0;
  std::vector<double> z;
};
struct Correction {
  std::variant<HomingCorrection, RangeCorrection, MapRangeCorrection, DiffusionCorrection> data;
  double u = 0.0;  // the low-variance resampling draw
};

struct StepRecord {
  StepId id = 0;
  double ds_left = 0.0, ds_right = 0.0, k_odo = 0.0;
  std::vector<double> z;  // 2 M standard normal draws of this prediction (empty for step 0's base)
  ParticleCloud predicted;  // after this step's prediction (for the base record: the start cloud)
  std::vector<Correction> corrections;  // in the order they were applied
  ParticleCloud corrected;  // predicted with all corrections applied
};

void ValidateOptions(const ParticleFilterOptions& options) {
  ParticleFilterOptions copy = options;
  for (const OptionField& f : CollectOptionFields(copy)) {
    double v = 0.0;
    if (auto* pi = std::get_if<int*>(&f.target)) v = **pi;
    else if (auto* pd = std::get_if<double*>(&f.target)) v = **pd;
    else continue;
    if (!(v >= f.min && v <= f.max))
      throw InputError("", "filter." + f.key,
                       "value " + std::to_string(v) + " outside [" + std::to_string(f.min) + ", " +
                           std::to_string(f.max) + "]");
  }
}

}  // namespace

struct ParticleFilter::Impl {
  ParticleFilterOptions options;
  double axle = 0.0;
  Rng rng;
  std::deque<StepRecord> history;  // consecutive ids; back() is the current step
  std::optional<WheelCalibration> calibration;  // off unless enabled (the paper's filter has none)
  int64_t gated = 0;         // homing measurements the compass gate kept out
  int gated_in_a_row = 0;    // ... since the last one it let through
  int unexplained_in_a_row = 0;  // homing results no particle explained, since the last one some did
  int64_t released = 0;          // times the cloud was widened after homing_unexplained_release of them

  Impl(const ParticleFilterOptions& o, double a, Rng r) : options(o), axle(a), rng(r) {}

  void StartFrom(ParticleCloud cloud, StepId id) {
    history.clear();
    StepRecord base;
    base.id = id;
    base.predicted = std::move(cloud);
    base.corrected = base.predicted;
    history.push_back(std::move(base));
  }

  MapRangeParameters MapParameters() const {
    MapRangeParameters p;
    p.sigma = options.sigma_map;
    p.outlier = options.map_outlier;
    p.gate = options.map_gate;
    p.ray_cast = options.map_ray_cast;
    p.range_max = options.range_max;
    return p;
  }

  StepRecord* Find(StepId s) {
    if (history.empty() || s < history.front().id || s > history.back().id) return nullptr;
    return &history[static_cast<size_t>(s - history.front().id)];
  }

  void Apply(const Correction& c, ParticleCloud& cloud) const {
    if (const auto* d = std::get_if<DiffusionCorrection>(&c.data)) {
      const std::span<Particle> ps = cloud.mutable_particles();
      for (size_t i = 0; i < ps.size(); ++i) {
        Particle& p = ps[i];
        const size_t k = 3 * i;
        p.x += d->sd_xy * d->z[k];
        p.y += d->sd_xy * d->z[k + 1];
        p.theta = WrapAngle(p.theta + d->sd_theta * d->z[k + 2]);
      }
      return;
    }
    std::vector<double> lw(static_cast<size_t>(cloud.size()));
    for (int i = 0; i < cloud.size(); ++i) lw[static_cast<size_t>(i)] = std::log(cloud[i].w);
    if (const auto* h = std::get_if<HomingCorrection>(&c.data)) {
      for (const StoredLandmark& l : h->landmarks) {
        LandmarkMeasurement m{l.measurement, &l.landmark, l.cue};
        AddHomingLogWeights(cloud, m, options.kappa_home(), options.kappa_compass(), lw, options.homing_outlier);
      }
    } else if (const auto* r = std::get_if<RangeCorrection>(&c.data)) {
      AddRangeLogWeights(cloud, r->scan, r->wall, options.sigma_range, options.range_max, options.range_gate, lw);
    } else {
      const auto& mr = std::get<MapRangeCorrection>(c.data);
      AddMapRangeLogWeights(cloud, mr.scan, *mr.field, MapParameters(), lw);
    }
    const std::vector<double> w = NormalizeLogWeights(lw);
    cloud = LowVarianceResample(cloud, w, c.u);
  }

  // Adds `c` to the record of step `capture` and recomputes that step and all later ones.
  void AddCorrection(Correction c, StepId capture) {
    StepRecord* rec = Find(capture);
    if (rec == nullptr)
      throw std::out_of_range("ParticleFilter: capture step " + std::to_string(capture) +
                              " not in history [" + std::to_string(history.front().id) + ", " +
                              std::to_string(history.back().id) + "]");
    c.u = rng.Uniform();
    const bool diffusion = std::holds_alternative<DiffusionCorrection>(c.data);
    const double heading_before = calibration ? history.back().corrected.Estimate().theta : 0.0;
    Apply(c, rec->corrected);
    rec->corrections.push_back(std::move(c));
    // Replay (§3.6): the later steps' predictions with their stored draws, and their own
    // corrections, on top of the corrected cloud.
    for (size_t k = static_cast<size_t>(capture - history.front().id) + 1; k < history.size(); ++k) {
      StepRecord& prev = history[k - 1];
      StepRecord& cur = history[k];
      cur.predicted = prev.corrected;
      PredictCloud(cur.predicted, cur.ds_left, cur.ds_right, cur.k_odo, axle, cur.z);
      cur.corrected = cur.predicted;
      for (const Correction& later : cur.corrections) Apply(later, cur.corrected);
    }
    // A widening moves the mean only by chance: nothing for the wheel calibration to learn.
    if (calibration && !diffusion)
      calibration->ObserveCorrection(AngleDiff(history.back().corrected.Estimate().theta, heading_before));
  }
};

ParticleFilter::ParticleFilter(const ParticleFilterOptions& options, const RobotGeometry& geometry,
                               const Pose2& start, Rng rng) {
  ValidateOptions(options);
  if (!(geometry.axle() > 0.0))
    throw InputError("", "robot.half_axle", "must be > 0 for the odometry model");
  impl_ = std::make_unique<Impl>(options, geometry.axle(), rng);
  impl_->StartFrom(ParticleCloud::AtPose(start, options.num_particles), 0);
}

ParticleFilter::~ParticleFilter() = default;
ParticleFilter::ParticleFilter(ParticleFilter&&) noexcept = default;
ParticleFilter& ParticleFilter::operator=(ParticleFilter&&) noexcept = default;

StepId ParticleFilter::Predict(double ds_left, double ds_right, double k_odo) {
  Impl& im = *impl_;
  if (!(k_odo >= 0.0) || !std::isfinite(ds_left) || !std::isfinite(ds_right))
    throw std::invalid_argument("ParticleFilter::Predict: k_odo must be >= 0, distances finite");
  if (im.calibration) {
    im.calibration->Apply(ds_left, ds_right);
    im.calibration->AddTravel(ds_left, ds_right);
  }
  StepRecord rec;
  rec.id = im.history.back().id + 1;
  rec.ds_left = ds_left;
  rec.ds_right = ds_right;
  rec.k_odo = k_odo;
  const size_t m = static_cast<size_t>(im.history.back().corrected.size());
  rec.z.resize(2 * m);
  for (double& z : rec.z) z = im.rng.Normal();
  rec.predicted = im.history.back().corrected;
  PredictCloud(rec.predicted, ds_left, ds_right, k_odo, im.axle, rec.z);
  rec.corrected = rec.predicted;
  im.history.push_back(std::move(rec));
  while (im.history.size() > static_cast<size_t>(im.options.history_steps) + 1)
    im.history.pop_front();
  return im.history.back().id;
}

StepId ParticleFilter::step() const { return impl_->history.back().id; }

bool ParticleFilter::InHistory(StepId capture) const { return impl_->Find(capture) != nullptr; }

bool ParticleFilter::CorrectHoming(std::span<const LandmarkMeasurement> measurements,
                                   StepId capture) {
  Impl& im = *impl_;
  const StepRecord* rec = im.Find(capture);
  if (rec == nullptr)
    throw std::out_of_range("ParticleFilter::CorrectHoming: capture step " + std::to_string(capture) + " not in history");
  const double gate = im.options.homing_compass_gate;
  const double near = im.options.home_vector_min_distance;
  const Pose2 at_capture = gate > 0.0 || near > 0.0 ? rec->corrected.Estimate() : Pose2();
  const double theta_capture = at_capture.theta;
  HomingCorrection h;
  for (const LandmarkMeasurement& m : measurements) {
    if (!m.measurement.valid || m.landmark == nullptr || m.landmark->empty()) continue;
    if (!std::isfinite(m.measurement.home_angle) || !std::isfinite(m.measurement.compass)) continue;
    HomingCue cue = m.cue;
    if (near > 0.0 && cue == HomingCue::kBoth && m.landmark->Estimate().DistanceTo(at_capture) < near)
      cue = HomingCue::kCompass;
    if (gate > 0.0 && m.cue != HomingCue::kHomeVector) {
      // compass = θ_landmark − θ_current (DESIGN.md §3), predicted at the two clouds' means.
      const double predicted = AngleDiff(m.landmark->Estimate().theta, theta_capture);
      if (std::abs(AngleDiff(m.measurement.compass, predicted)) > gate &&
          im.gated_in_a_row < im.options.homing_gate_release) {
        ++im.gated;
        ++im.gated_in_a_row;
        continue;
      }
      im.gated_in_a_row = 0;
    }
    h.landmarks.push_back({m.measurement, *m.landmark, cue});
  }
  if (h.landmarks.empty()) return false;
  const int release = im.options.homing_unexplained_release;
  if (release > 0 && im.options.homing_outlier > 0.0) {
    bool widen = false;
    for (const StoredLandmark& l : h.landmarks) {
      const LandmarkMeasurement m{l.measurement, &l.landmark, l.cue};
      if (HomingResultExplained(rec->corrected, m, im.options.kappa_home(), im.options.kappa_compass(),
                                im.options.homing_outlier)) {
        im.unexplained_in_a_row = 0;
      } else if (++im.unexplained_in_a_row >= release) {
        widen = true;
      }
    }
    if (widen) {
      // Every recent result disagrees with every particle: the cloud, not the map, is wrong more
      // likely than not. Widen it, so that this correction can pick the particles that agree.
      DiffusionCorrection d;
      d.sd_xy = im.options.release_spread_xy;
      d.sd_theta = im.options.release_spread_theta;
      d.z.resize(3 * static_cast<size_t>(rec->corrected.size()));
      for (double& z : d.z) z = im.rng.Normal();
      im.AddCorrection(Correction{std::move(d), 0.0}, capture);
      im.unexplained_in_a_row = 0;
      ++im.released;
    }
  }
  impl_->AddCorrection(Correction{std::move(h), 0.0}, capture);
  return true;
}

bool ParticleFilter::CorrectRange(const RangeScan& scan, const WallLine& wall, StepId capture) {
  bool any = false;
  for (const RangeReading& r : scan.readings) any = any || (r.hit && std::isfinite(r.range));
  if (!any) return false;
  if (!(wall.direction.norm() > 0.0))
    throw std::invalid_argument("ParticleFilter::CorrectRange: wall direction must be non-zero");
  impl_->AddCorrection(Correction{RangeCorrection{scan, wall}, 0.0}, capture);
  return true;
}

bool ParticleFilter::CorrectMapRange(const RangeScan& scan, std::shared_ptr<const LikelihoodField> field,
                                     StepId capture) {
  if (field == nullptr) return false;
  // Whether any reading would be used, at the cloud of the capture step (as Apply will see it).
  const StepRecord* rec = impl_->Find(capture);
  if (rec == nullptr)
    throw std::out_of_range("ParticleFilter::CorrectMapRange: capture step " + std::to_string(capture) + " not in history");
  if (CountUsableMapReadings(rec->corrected, scan, *field, impl_->MapParameters()) == 0) return false;
  impl_->AddCorrection(Correction{MapRangeCorrection{scan, std::move(field)}, 0.0}, capture);
  return true;
}

const ParticleCloud& ParticleFilter::cloud() const { return impl_->history.back().corrected; }

const ParticleCloud& ParticleFilter::CloudAt(StepId s) const {
  const StepRecord* rec = impl_->Find(s);
  if (rec == nullptr)
    throw std::out_of_range("ParticleFilter::CloudAt: step " + std::to_string(s) + " not in history");
  return rec->corrected;
}

void ParticleFilter::Reset(const Pose2& pose) {
  impl_->StartFrom(ParticleCloud::AtPose(pose, impl_->options.num_particles), step());
}

void ParticleFilter::SetCloud(ParticleCloud cloud) {
  if (cloud.size() != impl_->options.num_particles)
    throw std::invalid_argument("ParticleFilter::SetCloud: cloud size " +
                                std::to_string(cloud.size()) + " != num_particles " +
                                std::to_string(impl_->options.num_particles));
  cloud.NormalizeWeights();
  impl_->StartFrom(std::move(cloud), step());
}

void ParticleFilter::EnableWheelCalibration(const WheelCalibrationOptions& options) {
  impl_->calibration.emplace(options, impl_->axle);
}

int64_t ParticleFilter::homing_gated() const { return impl_->gated; }

int64_t ParticleFilter::homing_releases() const { return impl_->released; }

double ParticleFilter::wheel_scale() const { return impl_->calibration ? impl_->calibration->scale() : 0.0; }

const ParticleFilterOptions& ParticleFilter::options() const { return impl_->options; }

}  // namespace meander::localization
