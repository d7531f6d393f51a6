#pragma once
// The robot's particle filter (paper §3): prediction from wheel odometry (§3.2), corrections by
// visual homing against landmark clouds (§3.3) and by range readings against the followed wall
// (§3.4), low-variance resampling after every correction (§3.5), and the delayed correction
// scheme (§3.6): a homing result that arrives k steps after its capture is applied to the cloud
// stored at the capture step, and the stored predictions since then are replayed with the same
// random draws. Hence a correction at delay 0 is exactly the immediate correction.
//
// Usage per control cycle (the meander part):
//   filter.Predict(v_l_cmd * dt, v_r_cmd * dt, k_odo_of_the_phase);
//   capture = filter.step();                     // tag a view captured now
//   ... k steps later: filter.CorrectHoming(measurements, capture);
//   Pose2 estimate = filter.Estimate();

#include <cstdint>
#include <memory>
#include <span>

#include "meander/core/pose2.hpp"
#include "meander/core/random.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/core/sensor_data.hpp"
#include "meander/localization/homing_correction.hpp"
#include "meander/localization/map_range_correction.hpp"
#include "meander/localization/particle_cloud.hpp"
#include "meander/localization/particle_filter_options.hpp"
#include "meander/localization/range_correction.hpp"
#include "meander/localization/wheel_calibration.hpp"

namespace meander::localization {

// Index of a prediction step: 0 is the initial cloud, each Predict() adds one.
using StepId = int64_t;

class ParticleFilter {
 public:
  // All particles at `start` (§3.1: the dock pose is known). `rng` is the filter's own stream,
  // e.g. Rng::ForPurpose(seed, "particle_filter"). Throws InputError for options out of range.
  ParticleFilter(const ParticleFilterOptions& options, const RobotGeometry& geometry,
                 const Pose2& start, Rng rng);
  ~ParticleFilter();
  ParticleFilter(ParticleFilter&&) noexcept;
  ParticleFilter& operator=(ParticleFilter&&) noexcept;
  ParticleFilter(const ParticleFilter&) = delete;
  ParticleFilter& operator=(const ParticleFilter&) = delete;

  // One prediction step from the wheel distances of one control cycle [m] (the commanded speeds
  // times Δt: the filter never sees the real ones). k_odo [m] is the phase's noise gain
  // (options().k_odo_first_lane on the first lane, options().k_odo elsewhere). Returns step().
  StepId Predict(double ds_left, double ds_right, double k_odo);
  StepId Predict(const WheelOdometry& odometry, double k_odo) {
    return Predict(odometry.ds_left, odometry.ds_right, k_odo);
  }

  // The latest step; a view captured now is tagged with it.
  StepId step() const;
  // True when a correction for `capture` can still be applied (within history_steps).
  bool InHistory(StepId capture) const;

  // Homing correction (eqs. 3–7, superposition over all measurements) for the view captured at
  // step `capture` (= step() for an immediate correction), then resampling and replay (§3.6).
  // The landmark clouds are copied, so they need only live during the call. Returns false and
  // changes nothing when no measurement is valid. Throws std::out_of_range if `capture` is not
  // in the history.
  bool CorrectHoming(std::span<const LandmarkMeasurement> measurements, StepId capture);

  // Range correction (§3.4) for the scan taken at step `capture`, likewise delayed-capable.
  // Returns false and changes nothing when the scan has no hit reading with a finite range.
  bool CorrectRange(const RangeScan& scan, const WallLine& wall, StepId capture);

  // Range correction against the robot's own map (map_range_correction.hpp) for the scan taken
  // at step `capture`; the field is shared, not copied, and kept for replays. Returns false and
  // changes nothing when no reading is used (none hit, or all end far from the map).
  bool CorrectMapRange(const RangeScan& scan, std::shared_ptr<const LikelihoodField> field, StepId capture);

  const ParticleCloud& cloud() const;
  // Mean x, mean y, circular mean θ (§4.2).
  Pose2 Estimate() const { return cloud().Estimate(); }
  // The cloud of step `s` with every correction applied so far, e.g. to store in the map node of
  // a view captured at s once its own (delayed) correction is in. Throws std::out_of_range.
  const ParticleCloud& CloudAt(StepId s) const;

  // Starts again from one known pose (clears the history; step() continues counting).
  void Reset(const Pose2& pose);
  // Replaces the belief by a given cloud (e.g. the start of a part planned from a map node;
  // clears the history). The cloud's size must be num_particles.
  void SetCloud(ParticleCloud cloud);

  // From now on the filter learns the wheels' differential scale error from its own corrections
  // and predicts with it (WheelCalibration; kept across Reset and SetCloud: it is the robot's
  // knowledge of its wheels, not of its pose).
  void EnableWheelCalibration(const WheelCalibrationOptions& options);
  // Homing measurements not applied because of the compass gate (options().homing_compass_gate).
  int64_t homing_gated() const;
  // Times the cloud was widened after ParticleFilterOptions::homing_unexplained_release homing
  // results in a row that no particle explained.
  int64_t homing_releases() const;
  double wheel_scale() const;  // the differential scale now applied (0 when not enabled)

  const ParticleFilterOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace meander::localization
