#include "meander/occupancy/port_coverage.hpp"

#include <algorithm>
#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::occupancy {
namespace {

// Even-odd test over the closed polygon a1 b1 b2 a2. A rotation on the spot makes the quad a
// bow-tie whose two triangles are exactly the area the half-segments swept, which even-odd gets
// right.
bool InQuad(const Eigen::Vector2d* q, const Eigen::Vector2d& p) {
  bool in = false;
  for (int i = 0, j = 3; i < 4; j = i++) {
    if ((q[i].y() > p.y()) != (q[j].y() > p.y())) {
      const double x = q[j].x() + (p.y() - q[j].y()) * (q[i].x() - q[j].x()) / (q[i].y() - q[j].y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

// Distance from p to the segment ab.
double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Cell centres lying exactly on the port segment shared by two consecutive quads could slip
// through both by rounding; a point this close to the segment counts as swept.
constexpr double kOnSegment = 1e-7;  // [m]

}  // namespace

PortCoverage::PortCoverage(const GridGeometry& geometry, double port_width)
    : geometry_(geometry), port_width_(port_width), passes_(geometry.size(), 0),
      last_step_(geometry.size(), -2) {}

void PortCoverage::Touch(size_t cell) {
  int64_t& last = last_step_[cell];
  if (last == step_) return;
  if (last != step_ - 1 && passes_[cell] < 65535) {
    ++passes_[cell];
    cleaned_cells_ += passes_[cell] == 1;
    repeated_cells_ += passes_[cell] == 2;
  }
  last = step_;
}

void PortCoverage::SweepQuad(const Eigen::Vector2d& a1, const Eigen::Vector2d& b1, const Eigen::Vector2d& b2,
                             const Eigen::Vector2d& a2) {
  const Eigen::Vector2d q[4] = {a1, b1, b2, a2};
  const Eigen::Vector2d lo = a1.cwiseMin(b1).cwiseMin(b2).cwiseMin(a2).array() - kOnSegment;
  const Eigen::Vector2d hi = a1.cwiseMax(b1).cwiseMax(b2).cwiseMax(a2).array() + kOnSegment;
  const GridGeometry& g = geometry_;
  // Cells whose centres can lie in [lo, hi].
  const int c0 = std::max(0, int(std::ceil((lo.x() - g.origin_x) / g.resolution - 0.5)));
  const int r0 = std::max(0, int(std::ceil((lo.y() - g.origin_y) / g.resolution - 0.5)));
  const int c1 = std::min(g.width - 1, int(std::floor((hi.x() - g.origin_x) / g.resolution - 0.5)));
  const int r1 = std::min(g.height - 1, int(std::floor((hi.y() - g.origin_y) / g.resolution - 0.5)));
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      if (const Eigen::Vector2d p = g.CellCenter(c, r);
          InQuad(q, p) || SegmentDistance(a1, b1, p) < kOnSegment || SegmentDistance(a2, b2, p) < kOnSegment)
        Touch(g.Index(c, r));
}

void PortCoverage::AddPose(const Pose2& pose) {
  if (!has_last_) {
    last_ = pose;
    has_last_ = true;
    return;
  }
  ++step_;
  const double h = 0.5 * port_width_;
  const double dtheta = AngleDiff(pose.theta, last_.theta);
  // Sub-steps so that no port end moves more than half a cell: the swept area between two
  // sub-step segments is then close to a quadrilateral.
  const double move = std::hypot(pose.x - last_.x, pose.y - last_.y) + h * std::abs(dtheta);
  const int n = std::max(1, int(std::ceil(move / (0.5 * geometry_.resolution))));
  auto ends = [&](double t, Eigen::Vector2d* a, Eigen::Vector2d* b) {
    const double x = last_.x + t * (pose.x - last_.x), y = last_.y + t * (pose.y - last_.y);
    const double th = last_.theta + t * dtheta;
    const Eigen::Vector2d left(-std::sin(th) * h, std::cos(th) * h);
    *a = Eigen::Vector2d(x, y) + left;
    *b = Eigen::Vector2d(x, y) - left;
  };
  Eigen::Vector2d a1, b1, a2, b2;
  ends(0.0, &a1, &b1);
  for (int i = 1; i <= n; ++i) {
    ends(double(i) / n, &a2, &b2);
    SweepQuad(a1, b1, b2, a2);
    a1 = a2;
    b1 = b2;
  }
  last_ = pose;
}

uint16_t PortCoverage::PassesAt(const Eigen::Vector2d& p) const {
  int c = 0, r = 0;
  geometry_.CellOf(p.x(), p.y(), &c, &r);
  return geometry_.Contains(c, r) ? passes_[geometry_.Index(c, r)] : 0;
}

double PortCoverage::CleanedShare(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width) const {
  const double len = (b - a).norm();
  if (len <= 0.0) return PassesAt(a) > 0 ? 1.0 : 0.0;
  const Eigen::Vector2d along = (b - a) / len, across(-along.y(), along.x());
  // Samples at half the cell size: every cell of the strip is seen at least once.
  const double step = 0.5 * geometry_.resolution;
  const int ns = std::max(1, int(std::ceil(len / step))), nw = std::max(1, int(std::ceil(width / step)));
  int cleaned = 0, total = 0;
  for (int i = 0; i <= ns; ++i)
    for (int j = 0; j <= nw; ++j) {
      const Eigen::Vector2d p = a + (len * i / ns) * along + width * (double(j) / nw - 0.5) * across;
      ++total;
      cleaned += PassesAt(p) > 0;
    }
  return double(cleaned) / double(total);
}

double PortCoverage::RepeatedShare() const {
  const size_t c = CleanedCells();
  return c == 0 ? 0.0 : double(RepeatedCells()) / double(c);
}

}  // namespace meander::occupancy
