#include "meander/eval/lane_measures.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "meander/core/angles.hpp"

namespace meander::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void CheckSizes(size_t a, size_t b) {
  if (a != b) throw std::invalid_argument("lane measures: inputs of different length");
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::vector<LineFit> LaneFits(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids) {
  std::vector<LineFit> fits;
  for (const auto& lane : GroupByLane(truth, lane_ids))
    if (lane.size() >= 2) fits.push_back(FitLine(lane));
  return fits;
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> GroupByLane(std::span<const Eigen::Vector2d> points,
                                                      std::span<const int> lane_ids,
                                                      std::vector<int>* ids_out) {
  CheckSizes(points.size(), lane_ids.size());
  std::map<int, std::vector<Eigen::Vector2d>> by_lane;
  for (size_t i = 0; i < points.size(); ++i) by_lane[lane_ids[i]].push_back(points[i]);
  std::vector<std::vector<Eigen::Vector2d>> out;
  if (ids_out) ids_out->clear();
  for (auto& [id, pts] : by_lane) {
    out.push_back(std::move(pts));
    if (ids_out) ids_out->push_back(id);
  }
  return out;
}

LineFit FitLine(std::span<const Eigen::Vector2d> points) {
  LineFit fit;
  fit.count = static_cast<int>(points.size());
  if (points.size() < 2) {
    if (!points.empty()) fit.centroid = points[0];
    return fit;
  }
  for (const auto& p : points) fit.centroid += p;
  fit.centroid /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) cov += (p - fit.centroid) * (p - fit.centroid).transpose();
  cov /= static_cast<double>(points.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);  // eigenvalues ascending
  fit.perpendicular_rms = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  const Eigen::Vector2d dir = eig.eigenvectors().col(1);
  double a = std::atan2(dir.y(), dir.x());
  // The eigenvector's sign is arbitrary: fold the direction into [-pi/2, pi/2).
  if (a >= kPi / 2) a -= kPi;
  if (a < -kPi / 2) a += kPi;
  fit.angle = a;
  return fit;
}

double PosDiff(std::span<const Eigen::Vector2d> truth, std::span<const Eigen::Vector2d> estimate) {
  CheckSizes(truth.size(), estimate.size());
  std::vector<double> d;
  for (size_t i = 0; i < truth.size(); ++i) d.push_back((estimate[i] - truth[i]).norm());
  return Mean(d);
}

double LaneDev(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids,
               double lane_distance) {
  std::vector<int> ids;
  const auto lanes = GroupByLane(truth, lane_ids, &ids);
  std::vector<double> d;
  for (size_t k = 1; k < lanes.size(); ++k) {
    if (ids[k - 1] != ids[k] - 1) continue;  // no previous lane to compare with
    for (const auto& p : lanes[k]) {
      double closest = std::numeric_limits<double>::infinity();
      for (const auto& q : lanes[k - 1]) closest = std::min(closest, (p - q).norm());
      d.push_back(std::abs(closest - lane_distance));
    }
  }
  return Mean(d);
}

double FitDev(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids) {
  std::vector<double> d;
  for (const auto& f : LaneFits(truth, lane_ids)) d.push_back(f.perpendicular_rms);
  return Mean(d);
}

double FitAngDev(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids,
                 double desired_angle) {
  std::vector<double> d;
  for (const auto& f : LaneFits(truth, lane_ids))
    d.push_back(std::acos(std::min(1.0, std::abs(std::cos(f.angle - desired_angle)))));
  return Mean(d);
}

double AngDiff(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids) {
  const auto fits = LaneFits(truth, lane_ids);
  std::vector<double> d;
  for (size_t k = 1; k < fits.size(); ++k) {
    const double a = fits[k].angle - fits[0].angle;
    d.push_back((std::cos(a) >= 0 ? 1.0 : -1.0) * std::asin(std::sin(a)));
  }
  return Mean(d);
}

LaneMeasures ComputeLaneMeasures(std::span<const Eigen::Vector2d> truth,
                                 std::span<const Eigen::Vector2d> estimate,
                                 std::span<const int> lane_ids, double lane_distance,
                                 double desired_angle) {
  LaneMeasures m;
  m.posdiff = PosDiff(truth, estimate);
  m.lanedev = LaneDev(truth, lane_ids, lane_distance);
  m.fitdev = FitDev(truth, lane_ids);
  m.fitangdev = FitAngDev(truth, lane_ids, desired_angle);
  m.angdiff = AngDiff(truth, lane_ids);
  m.nodes = static_cast<int>(truth.size());
  m.lanes = static_cast<int>(GroupByLane(truth, lane_ids).size());
  return m;
}

}  // namespace meander::eval
