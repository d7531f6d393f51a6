#pragma once
// Correction by visual homing against landmark particle clouds (paper §3.3, eqs. 3–7).
// For current particle i and landmark particle j:
//   Δ_C = (θ_i + θ_C) − θ_j^L,   Δ_H = (θ_i + θ_H) − atan2(y_j^L − y_i, x_j^L − x_i),
//   p_ij = exp(κ_H cos Δ_H) · exp(κ_C cos Δ_C)        (either factor alone for one cue),
//   w_i^L = Σ_j p_ij (eq. 6),   w_i = Π_L w_i^L over the landmarks of one step (eq. 7).
// All of this is computed in log space: with κ = 100 a single factor is e^100 and a product over
// three landmarks e^600, beyond double range. cos Δ_H is evaluated as a dot product with the
// unit vector toward the landmark particle (the paper's footnote 3: a square root instead of
// atan2 in the inner loop).

#include <span>
#include <vector>

#include "meander/homing/homing_method.hpp"
#include "meander/localization/particle_cloud.hpp"

namespace meander::localization {

// Which parts of a homing result a correction uses (§3.3.1–3.3.3). During turns and lane
// switches only the compass is used (§4.1).
enum class HomingCue { kCompass, kHomeVector, kBoth };

// One homing measurement: the current view compared with one landmark's view. `landmark` is the
// particle cloud stored in the landmark's map node; it must outlive the call it is passed to.
struct LandmarkMeasurement {
  homing::HomingMeasurement measurement;  // home_angle = θ_H, compass = θ_C (DESIGN.md §3)
  const ParticleCloud* landmark = nullptr;
  HomingCue cue = HomingCue::kBoth;
};

// Adds log w_i^L (eq. 6, unnormalised; the constant 1/M of eq. 5 dropped) for one landmark to
// log_weights[i], i over the current cloud. Invalid measurements (measurement.valid == false, or
// a non-finite angle) add nothing. kappa_* = 1/σ².
//
// outlier = ε > 0 makes the likelihood a mixture (not in the paper): with probability ε the
// homing result is unrelated to the pose (uniform over its angles), else von Mises as above:
//   w_i^L = (1 − ε) · (1/M) Σ_j p_ij / Z + ε / (2π)^k,   Z = Π_cues 2π I0(κ),  k = cues used.
// Min-warping fails now and then (a repeated texture, furniture seen from a new side: 16 % of
// its compass values along apartment walls are off by more than 0.3 rad, docs/RESULTS.md
// session 5); with κ = 100 one such result outweighs everything and drags the cloud to its
// edge. With ε = 0.05 a result more than about 0.35 rad from every particle's prediction
// leaves the weights almost even. ε = 0: the paper's eq. 6, bit for bit.
void AddHomingLogWeights(const ParticleCloud& current, const LandmarkMeasurement& m,
                         double kappa_home, double kappa_compass, std::span<double> log_weights,
                         double outlier = 0.0);

// Whether some particle of `current` explains the result better than the outlier component of
// the mixture above: (1 − ε) L_i ≥ ε U for at least one i. Always true for ε <= 0 and for
// invalid measurements (they carry nothing either way).
bool HomingResultExplained(const ParticleCloud& current, const LandmarkMeasurement& m, double kappa_home,
                           double kappa_compass, double outlier);

// log w_i = Σ_L log w_i^L over all landmarks of one correction step (eq. 7, superposition §3.3.4).
std::vector<double> HomingLogWeights(const ParticleCloud& current,
                                     std::span<const LandmarkMeasurement> measurements,
                                     double kappa_home, double kappa_compass, double outlier = 0.0);

}  // namespace meander::localization
