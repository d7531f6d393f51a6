#pragma once
// Online estimate of the wheels' differential scale error: a wheel-diameter mismatch, the
// paper's systematic wheel error with η_l = −η_r (eq. 8). The paper's filter predicts from the
// commanded speeds and leaves that error to the corrections (§3.2); on one meander part they come
// every 0.1 m and it works. A whole apartment has stretches with few or no corrections (transits
// through rooms not yet mapped, sweeps along walls, retraces), and η = ∓0.025 turns the estimate
// by 0.16 rad per metre there (the curved lanes of the paper's Fig. 10).
//
// The robot learns it from its own corrections, nothing else: a correction that turns the mean
// heading by δθ after a forward travel s since the previous correction says that the scale error
// c of the prediction was about δθ · b / (2 s) (b: axle), because a wheel scale of (1 − c, 1 + c)
// turns the robot by 2 c s / b. A weighted least-squares mean of these (weight (2 s / b)², so
// turns on the spot count nothing) with exponential forgetting over the travel gives c; the
// filter then predicts from left × (1 − c), right × (1 + c).

namespace meander::localization {

struct WheelCalibrationOptions {
  double forget_distance = 20.0;  // [m] evidence fades with this travel (e-folding)
  double min_distance = 3.0;      // [m] forward travel with corrections before c is applied
  double max_scale = 0.1;         // |c| is clamped to this
  double max_turn = 0.2;          // [rad] a correction turning the heading more says nothing about c

  template <class V>
  void Visit(V& v) {
    v("forget_distance", forget_distance, 0.1, 1e6, "travel over which wheel-scale evidence fades [m] (20)");
    v("min_distance", min_distance, 0.0, 1e6, "travel with corrections before the wheel scale is applied [m] (3)");
    v("max_scale", max_scale, 0.0, 0.5, "largest differential wheel scale error learned (0.1)");
    v("max_turn", max_turn, 0.0, 3.2, "corrections turning the heading more than this are not evidence [rad] (0.2)");
  }
};

class WheelCalibration {
 public:
  WheelCalibration(const WheelCalibrationOptions& options, double axle);

  // The wheel distances the prediction should use.
  void Apply(double& ds_left, double& ds_right) const;
  // The (calibrated) distances of one prediction step.
  void AddTravel(double ds_left, double ds_right);
  // A correction turned the mean heading by dtheta [rad] (after minus before).
  void ObserveCorrection(double dtheta);
  // The differential scale c now applied (0 until min_distance of evidence).
  double scale() const { return scale_; }

 private:
  WheelCalibrationOptions options_;
  double axle_;
  double since_ = 0.0;    // [m] forward travel since the last correction
  double sxx_ = 0.0, sxz_ = 0.0;
  double evidence_ = 0.0;  // [m] forward travel that ended in a correction
  double scale_ = 0.0;
};

}  // namespace meander::localization
