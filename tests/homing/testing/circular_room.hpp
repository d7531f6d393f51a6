#pragma once
// A test world rendered analytically: a circular room with tall walls carrying a smooth random
// texture with a roughly 1/f amplitude spectrum (paper §5.5, Fig. 7), seen by a panoramic camera
// in the project's conventions (DESIGN.md §3). Independent of the world module, so the homing
// tests need no floor plan and no renderer; with it the true home vector and compass of any
// pose pair are known exactly.

#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/panorama.hpp"
#include "meander/core/pose2.hpp"
#include "meander/core/random.hpp"

namespace meander::homing::testing {

class CircularRoom {
 public:
  CircularRoom(double radius, uint64_t seed, double camera_height = 0.1) : radius_(radius), cam_(camera_height) {
    Rng rng = Rng::ForPurpose(seed, "circular-room-texture");
    const double circumference = kTwoPi * radius;
    for (int k = 0; k < 48; ++k) {
      Wave w;
      w.n = 1 + static_cast<int>(rng.UniformInt(90));            // cycles around the room
      w.v = rng.Uniform(0.0, 6.0) * (rng.Uniform() < 0.5 ? -1 : 1);  // cycles per metre of height
      w.phase = rng.Uniform(0.0, kTwoPi);
      const double f = std::hypot(w.n / circumference, w.v);  // spatial frequency [1/m]
      w.amp = 1.0 / (f + 0.3);
      waves_.push_back(w);
    }
    double sum2 = 0.0;
    for (const auto& w : waves_) sum2 += 0.5 * w.amp * w.amp;
    const double gain = 45.0 / std::sqrt(sum2);  // standard deviation of about 45 grey levels
    for (auto& w : waves_) w.amp *= gain;
  }

  double radius() const { return radius_; }

  // Texture at wall angle phi [rad] and height z [m].
  double Texture(double phi, double z) const {
    double v = 128.0;
    for (const auto& w : waves_) v += w.amp * std::sin(w.n * phi + kTwoPi * w.v * z + w.phase);
    return std::clamp(v, 0.0, 255.0);
  }

  // Panorama at pose (x, y, θ), width x height pixels of 360/width degrees by 1 degree, each the
  // mean of sub x sub samples over the pixel's field of view.
  Panorama Render(const Pose2& pose, int width, int height, int sub = 2) const {
    Panorama p(width, height);
    const double col_step = kTwoPi / width;
    for (int c = 0; c < width; ++c) {
      for (int sa = 0; sa < sub; ++sa) {
        const double az = pose.theta + (c + (sa + 0.5) / sub - 0.5) * col_step;
        const double dx = std::cos(az), dy = std::sin(az);
        const double b = pose.x * dx + pose.y * dy;
        const double t = -b + std::sqrt(b * b - (pose.x * pose.x + pose.y * pose.y) + radius_ * radius_);
        const double phi = std::atan2(pose.y + t * dy, pose.x + t * dx);
        for (int r = 0; r < height; ++r) {
          double acc = 0.0;
          for (int se = 0; se < sub; ++se) {
            const double elev = DegToRad((height - 1 - r) + (se + 0.5) / sub);
            acc += Texture(phi, cam_ + t * std::tan(elev));
          }
          p.at(r, c) += static_cast<float>(acc / (sub * sub));
        }
      }
    }
    return p;
  }

  // The truth in DESIGN.md §3's conventions for snapshot pose s and current pose c.
  static double TrueHomeAngle(const Pose2& s, const Pose2& c) {
    return WrapAngle(std::atan2(s.y - c.y, s.x - c.x) - c.theta);
  }
  static double TrueCompass(const Pose2& s, const Pose2& c) { return WrapAngle(s.theta - c.theta); }

 private:
  struct Wave {
    int n = 1;
    double v = 0.0, phase = 0.0, amp = 0.0;
  };
  double radius_, cam_;
  std::vector<Wave> waves_;
};

}  // namespace meander::homing::testing
