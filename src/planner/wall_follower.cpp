#include "meander/planner/wall_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meander/control/front_clearance.hpp"
#include "meander/core/angles.hpp"

namespace meander::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

WallFollower::WallFollower(const WallFollowerOptions& options, double radius, double half_axle, double dt, WallSide side)
    : o_(options), radius_(radius), half_axle_(half_axle), dt_(dt), sign_(side == WallSide::kLeft ? 1.0 : -1.0) {}

void WallFollower::Bypass(double offset, double distance) {
  mode_ = WallFollowMode::kFollow;
  tracking_ = false;
  lost_ = rejected_ = 0;
  turned_ = left_ = pivot_ = since_lost_ = 0.0;
  last_v_ = last_omega_ = 0.0;
  offset_ = std::max(offset_, offset);
  detour_ = std::max(detour_, distance);
}

double WallFollower::Beam(const RangeScan& scan, double bearing_deg, bool* hit) const {
  *hit = false;
  for (const RangeReading& r : scan.readings)
    if (std::abs(AngleDiff(sign_ * r.bearing, DegToRad(bearing_deg))) < 0.05) {
      *hit = r.hit;
      return r.hit ? r.range : kInf;
    }
  return kInf;
}

WallFollower::Line WallFollower::SideLine(const RangeScan& scan) const {
  // The hits of the beams at 90° and 60° toward the wall, and the line through them.
  Line line;
  bool h1 = false, h2 = false;
  const double r1 = Beam(scan, 90.0, &h1), r2 = Beam(scan, 60.0, &h2);
  if (!h1 || !h2) return line;
  const double p1x = 0.0, p1y = r1;
  const double p2x = r2 * std::cos(kPi / 3), p2y = r2 * std::sin(kPi / 3);
  const double ux = p2x - p1x, uy = p2y - p1y, n = std::hypot(ux, uy);
  if (n < 1e-6 || ux <= 0.0) return line;
  line.alpha = std::atan2(uy, ux);
  line.d = r1 * ux / n;  // distance of the centre from the line: r1 cos(alpha)
  line.valid = std::abs(line.alpha) < 0.8;
  return line;
}

double WallFollower::FrontClearance(const RangeScan& scan) const {
  return control::FrontClearance(scan, radius_, 0.01);
}

double WallFollower::ArcClearance(const RangeScan& scan, double turn_radius, double look_ahead) const {
  // Canonical frame: x ahead, y toward the wall; the arc's centre at (0, R). The body centre after
  // arc length s is at (R sin(s/R), R (1 - cos(s/R))), its rim's distance from each hit checked
  // in 5 mm steps. The look-ahead ends where the corner is rounded: further on the arc would lead
  // into the face being rounded, which the beams see too. What the arc passes it must clear by
  // kMargin: the wheel noise moves the body about 7 mm over a quarter turn, and with 5 mm to
  // spare (between a chair's legs, 0.34 m apart) the body got in and circled there, bumping
  // (family apartment, min-warping, seed 4); the wardrobe-bed gap leaves 2.5 cm.
  constexpr double kStep = 0.005, kMargin = 0.012, kCorner = 0.03;
  const double reach = radius_ + kMargin;
  double clearance = kInf;
  for (const RangeReading& r : scan.readings) {
    if (!r.hit) continue;
    const double b = sign_ * WrapAngle(r.bearing);
    const double hx = r.range * std::cos(b), hy = r.range * std::sin(b);
    // The corner being rounded: at the arc's centre, the arc radius from the body all the way
    // round (the wheel noise puts it a few millimetres nearer at times; a bump handles a touch).
    if (std::hypot(hx, hy - turn_radius) < kCorner) continue;
    for (double s = 0.0; s < std::min(clearance, look_ahead); s += kStep) {
      const double a = s / turn_radius;
      const double cx = turn_radius * std::sin(a), cy = turn_radius * (1.0 - std::cos(a));
      if (std::hypot(hx - cx, hy - cy) < reach) {
        clearance = s;
        break;
      }
    }
  }
  return clearance;
}

control::WheelCommand WallFollower::OuterCornerStep(double arc) {
  // Around the corner at the wall distance (after the pivot onto the tangent); after a whole turn
  // without a wall, straight on until something ahead starts an inner corner.
  const double turn_rate = o_.turn_speed / half_axle_;
  if (pivot_ > 0.0) {
    pivot_ -= turn_rate * dt_;
    turned_ += turn_rate * dt_;
    return Command(0.0, turn_rate);
  }
  const double v = 0.5 * o_.speed;
  if (turned_ > 2 * kPi) return Command(o_.speed, 0.0);
  turned_ += v / arc * dt_;
  return Command(v, v / arc);
}

control::WheelCommand WallFollower::Command(double v, double omega) {
  last_v_ = v;
  last_omega_ = omega;
  const double w = sign_ * omega;
  return {v - w * half_axle_, v + w * half_axle_};
}

control::WheelCommand WallFollower::Step(const RangeScan& scan, bool bumped) {
  if (detour_ > 0.0) {
    detour_ -= std::abs(last_v_) * dt_;
    if (detour_ <= 0.0) offset_ = 0.0;
  }
  if (bumped) {
    offset_ = std::min(offset_ + o_.bump_offset, o_.max_offset);
    detour_ = o_.bump_detour;
  }
  const double front = FrontClearance(scan);
  // The corner zone counts only what stands in the body's path, not within FrontClearance's 1 cm
  // beyond its rim: the followed wall itself, seen by the 30° beam whenever the rim came within
  // that centimetre, put the body in the zone (corner_margin further off) and out again, and it
  // held 1.5-1.7 cm off the wall instead of clearance (WallFollower.HoldsTheBody... test; with the
  // 5 mm, 1.1-1.3 cm), missing the first 2 cm of cleanable floor along walls.
  const double zone_front = control::FrontClearance(scan, radius_, -0.005);
  const double target = radius_ + o_.clearance + offset_ + (zone_front < o_.corner_zone ? o_.corner_margin : 0.0);
  // Round an outer corner at the plain wall distance: the corner margin is for the turn on the
  // spot in an inner corner, and a wider arc swings the body toward whatever stands beyond the
  // corner (a bed 0.36 m from a wardrobe's end: 2.5 cm to spare at 0.17 m, 5 mm at 0.19 m).
  const double arc = radius_ + o_.clearance + offset_;
  const double turn_rate = o_.turn_speed / half_axle_;
  // The tracked wall moves with the body's own motion (canonical frame: wall on the left).
  if (tracking_) {
    alpha_ -= last_omega_ * dt_;
    d_ += last_v_ * dt_ * std::sin(alpha_);
  }
  if (bumped) {
    if (mode_ == WallFollowMode::kBackOff) {
      // Reversing into something (the bump came from behind): turn away on the spot instead.
      mode_ = WallFollowMode::kBumpTurn;
      left_ = o_.bump_turn;
    } else if (mode_ == WallFollowMode::kBumpTurn) {
      // Grazing what it turns beside: ahead on the turned-away heading (see the header).
      mode_ = WallFollowMode::kBumpAhead;
      left_ = o_.backoff;
    } else {
      mode_ = WallFollowMode::kBackOff;
      left_ = o_.backoff;
    }
    tracking_ = false;
    pivot_ = 0.0;
  }
  const Line line = SideLine(scan);
  auto start_tracking = [&](const Line& l) {
    tracking_ = true;
    d_ = l.d;
    alpha_ = l.alpha;
    lost_ = rejected_ = 0;
    since_lost_ = pivot_ = 0.0;
    mode_ = WallFollowMode::kFollow;
  };

  switch (mode_) {
    case WallFollowMode::kBackOff:
      if (left_ > 0.0) {
        left_ -= 0.5 * o_.speed * dt_;
        return Command(-0.5 * o_.speed, 0.0);
      }
      mode_ = WallFollowMode::kBumpTurn;
      left_ = o_.bump_turn;
      [[fallthrough]];
    case WallFollowMode::kBumpTurn:
      if (left_ > 0.0) {
        left_ -= turn_rate * dt_;
        return Command(0.0, -turn_rate);
      }
      mode_ = WallFollowMode::kFollow;
      tracking_ = false;
      break;
    case WallFollowMode::kBumpAhead:
      if (left_ > 0.0) {
        left_ -= 0.5 * o_.speed * dt_;
        return Command(0.5 * o_.speed, 0.0);
      }
      mode_ = WallFollowMode::kFollow;
      tracking_ = false;
      break;
    case WallFollowMode::kInnerCorner:
      // Turning away from the wall on the spot until the corner's other wall lies beside.
      if (front > o_.front_stop + 0.03 && line.valid && std::abs(line.alpha) < 0.2) {
        start_tracking(line);
        break;
      }
      if (front > o_.front_stop + 0.03 && turned_ > kPi / 2 + 0.3) {
        // Nothing wall-like beside after a quarter turn and more (a leg, a post): around it.
        mode_ = WallFollowMode::kOuterCorner;
        turned_ = 0.0;
        tracking_ = false;
        break;
      }
      turned_ += turn_rate * dt_;
      return Command(0.0, -turn_rate);
    case WallFollowMode::kOuterCorner:
      break;
    case WallFollowMode::kFollow:
      break;
  }

  // Rounding an outer corner the body turns toward the wall side: what lies ahead on that arc
  // counts, not what lies straight on (see the header).
  const bool rounding = mode_ == WallFollowMode::kOuterCorner && turned_ <= 2 * kPi;
  const double ahead =
      rounding ? ArcClearance(scan, arc, std::max(0.05, (0.5 * kPi - turned_) * arc)) : front;
  bool side_hit = false;
  const double r1 = Beam(scan, 90.0, &side_hit);
  const bool side_lost = tracking_ && (!side_hit || r1 > d_ + o_.lost_margin);
  // The wall beside ends where something stands ahead (a wardrobe's end, a bed's corner beyond
  // it): round the end when the arc is free, rather than turn away from it.
  auto round_corner = [&] {
    mode_ = WallFollowMode::kOuterCorner;
    turned_ = 0.0;
    tracking_ = false;
    // The wall ended where the 90° beam first missed it, a scan's delay before that: the body
    // is that far past the corner. Facing the tangent of the circle round the corner first
    // keeps the arc's centre on the corner, not that far beyond it (toward what stands there).
    const double lag = since_lost_ + last_v_ * dt_;
    pivot_ = std::atan2(std::max(0.0, lag), std::max(d_, radius_));
    since_lost_ = 0.0;
    return OuterCornerStep(arc);
  };
  if (!rounding && mode_ == WallFollowMode::kFollow && side_lost && front < o_.front_stop &&
      ArcClearance(scan, arc, 0.5 * kPi * arc) >= o_.front_stop)
    return round_corner();
  // The arc blocked but straight on free: the corner being rounded is the end of a thin wall (a
  // door frame) whose other corner is just ahead beside the body; straight on to round that one.
  const bool arc_blocked_only = rounding && ahead < o_.front_stop && front >= o_.front_stop;
  if (ahead < o_.front_stop && !arc_blocked_only) {
    mode_ = WallFollowMode::kInnerCorner;
    turned_ = turn_rate * dt_;
    tracking_ = false;
    return Command(0.0, -turn_rate);
  }

  if (mode_ == WallFollowMode::kOuterCorner) {
    if (line.valid && line.d < target + o_.outlier && std::abs(line.alpha) < 0.5) {
      start_tracking(line);
    } else if (arc_blocked_only) {
      return Command(0.5 * o_.speed, 0.0);
    } else {
      return OuterCornerStep(arc);
    }
  }

  // Following.
  if (!tracking_) {
    if (line.valid) {
      start_tracking(line);
    } else if (side_hit && r1 < target + o_.lost_margin) {
      start_tracking(Line{true, r1, 0.0});
    } else {
      mode_ = WallFollowMode::kOuterCorner;
      turned_ = pivot_ = 0.0;
      return OuterCornerStep(arc);
    }
  } else if (side_lost) {
    // The wall beside is gone (twice in a row: one lost reading is noise or a gap).
    if (++lost_ >= 2) return round_corner();
    since_lost_ += last_v_ * dt_;
  } else {
    since_lost_ = 0.0;
    lost_ = 0;
    if (line.valid && std::abs(line.d - d_) < o_.outlier) {
      rejected_ = 0;
      d_ += o_.filter_gain * (line.d - d_);
      alpha_ += o_.filter_gain * (line.alpha - alpha_);
    } else if (std::abs(r1 * std::cos(alpha_) - d_) < o_.outlier) {
      // Only the 90° beam on the wall (the 60° one sees past its end, or a leg): distance only.
      rejected_ = 0;
      d_ += o_.filter_gain * (r1 * std::cos(alpha_) - d_);
    } else if (++rejected_ > 8) {
      // Not an outlier any more: the wall beside changed (a cupboard front, a step in the wall).
      if (line.valid) start_tracking(line);
      else start_tracking(Line{true, r1, 0.0});
    }
  }
  const double omega =
      std::clamp(o_.distance_gain * (d_ - target) + o_.angle_gain * alpha_, -o_.max_turn_rate, o_.max_turn_rate);
  const double v = o_.speed * std::clamp(1.0 - std::abs(alpha_), 0.3, 1.0);
  return Command(v, omega);
}

}  // namespace meander::planner
