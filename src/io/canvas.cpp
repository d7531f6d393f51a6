#include "meander/io/canvas.hpp"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "meander/io/atomic_file.hpp"

namespace meander::io {

struct Canvas::Impl {
  cv::Mat mat;  // CV_8UC3, BGR
  double x_min = 0, y_max = 0, scale = 1;
  cv::Point Px(const Eigen::Vector2d& w) const {
    const Eigen::Vector2d p{(w.x() - x_min) * scale, (y_max - w.y()) * scale};
    return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))};
  }
};

static cv::Scalar Bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }

Canvas::Canvas(double x_min, double y_min, double x_max, double y_max, double px_per_metre, Rgb bg)
    : impl_(std::make_unique<Impl>()) {
  const int w = std::max(1, static_cast<int>(std::ceil((x_max - x_min) * px_per_metre)));
  const int h = std::max(1, static_cast<int>(std::ceil((y_max - y_min) * px_per_metre)));
  impl_->mat = cv::Mat(h, w, CV_8UC3, Bgr(bg));
  impl_->x_min = x_min;
  impl_->y_max = y_min + h / px_per_metre;
  impl_->scale = px_per_metre;
}

Canvas::Canvas(int width_px, int height_px, Rgb bg) : impl_(std::make_unique<Impl>()) {
  impl_->mat = cv::Mat(height_px, width_px, CV_8UC3, Bgr(bg));
  impl_->x_min = 0;
  impl_->y_max = height_px;
  impl_->scale = 1;
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

int Canvas::width() const { return impl_->mat.cols; }
int Canvas::height() const { return impl_->mat.rows; }

Eigen::Vector2d Canvas::ToPixel(const Eigen::Vector2d& w) const {
  return {(w.x() - impl_->x_min) * impl_->scale, (impl_->y_max - w.y()) * impl_->scale};
}

void Canvas::SetPixel(int col, int row, Rgb c) {
  if (col < 0 || row < 0 || col >= width() || row >= height()) return;
  impl_->mat.at<cv::Vec3b>(row, col) = cv::Vec3b(c.b, c.g, c.r);
}

Rgb Canvas::GetPixel(int col, int row) const {
  const cv::Vec3b v = impl_->mat.at<cv::Vec3b>(row, col);
  return {v[2], v[1], v[0]};
}

void Canvas::FillRect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Rgb c) {
  const Eigen::Vector2d a = ToPixel({lo.x(), hi.y()}), b = ToPixel({hi.x(), lo.y()});
  const int c0 = static_cast<int>(std::floor(a.x())), r0 = static_cast<int>(std::floor(a.y()));
  const int c1 = static_cast<int>(std::ceil(b.x())), r1 = static_cast<int>(std::ceil(b.y()));
  cv::Rect rect(cv::Point(c0, r0), cv::Point(std::max(c1, c0 + 1), std::max(r1, r0 + 1)));
  rect &= cv::Rect(0, 0, width(), height());
  if (rect.area() > 0) impl_->mat(rect).setTo(Bgr(c));
}

void Canvas::FillPolygon(const std::vector<Eigen::Vector2d>& polygon, Rgb c) {
  std::vector<cv::Point> pts;
  for (const auto& p : polygon) pts.push_back(impl_->Px(p));
  if (pts.size() >= 3) cv::fillPoly(impl_->mat, std::vector<std::vector<cv::Point>>{pts}, Bgr(c), cv::LINE_AA);
}

void Canvas::Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb c, int thickness) {
  cv::line(impl_->mat, impl_->Px(a), impl_->Px(b), Bgr(c), thickness, cv::LINE_AA);
}

void Canvas::DashedLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb c, int thickness, double dash_px) {
  const double len_px = (b - a).norm() * impl_->scale;
  const int n = std::max(1, static_cast<int>(len_px / dash_px));
  for (int i = 0; i < n; i += 2) {
    const Eigen::Vector2d p = a + (b - a) * (double(i) / n);
    const Eigen::Vector2d q = a + (b - a) * (std::min(double(i + 1), double(n)) / n);
    Line(p, q, c, thickness);
  }
}

void Canvas::Polyline(const std::vector<Eigen::Vector2d>& pts, Rgb c, int thickness, bool dashed) {
  if (pts.size() < 2) return;
  if (!dashed) {
    std::vector<cv::Point> p;
    for (const auto& w : pts) p.push_back(impl_->Px(w));
    cv::polylines(impl_->mat, std::vector<std::vector<cv::Point>>{p}, false, Bgr(c), thickness, cv::LINE_AA);
    return;
  }
  // Dashes follow the arc length so that a densely sampled path still looks dashed.
  const double dash_m = 6.0 / impl_->scale;
  double acc = 0.0;
  bool on = true;
  for (size_t i = 1; i < pts.size(); ++i) {
    Eigen::Vector2d a = pts[i - 1];
    const Eigen::Vector2d b = pts[i];
    double seg = (b - a).norm();
    while (seg > 1e-12) {
      const double step = std::min(seg, dash_m - acc);
      const Eigen::Vector2d q = a + (b - a).normalized() * step;
      if (on) Line(a, q, c, thickness);
      acc += step;
      seg -= step;
      a = q;
      if (acc >= dash_m - 1e-12) {
        acc = 0.0;
        on = !on;
      }
    }
  }
}

void Canvas::Circle(const Eigen::Vector2d& centre, double radius_m, Rgb c, int thickness, bool filled) {
  const int r = std::max(1, static_cast<int>(std::lround(radius_m * impl_->scale)));
  cv::circle(impl_->mat, impl_->Px(centre), r, Bgr(c), filled ? cv::FILLED : thickness, cv::LINE_AA);
}

void Canvas::Arrow(const Eigen::Vector2d& from, double heading, double length_m, Rgb c, int thickness) {
  const Eigen::Vector2d to = from + length_m * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  cv::arrowedLine(impl_->mat, impl_->Px(from), impl_->Px(to), Bgr(c), thickness, cv::LINE_AA, 0, 0.3);
}

void Canvas::TextPx(int col, int row, const std::string& text, Rgb c, double scale, int thickness) {
  cv::putText(impl_->mat, text, cv::Point(col, row), cv::FONT_HERSHEY_SIMPLEX, scale, Bgr(c), thickness, cv::LINE_AA);
}

std::string Canvas::EncodePng() const {
  std::vector<uchar> buf;
  cv::imencode(".png", impl_->mat, buf, {cv::IMWRITE_PNG_COMPRESSION, 6});
  return std::string(buf.begin(), buf.end());
}

void Canvas::SavePng(const std::string& path) const { WriteFileAtomic(path, EncodePng()); }

double RoundAxisLimit(double v) {
  const double mag = std::pow(10.0, std::floor(std::log10(v > 0 ? v : 1.0)));
  for (double f : {1.0, 2.0, 2.5, 5.0})
    if (f * mag >= v) return f * mag;
  return 10.0 * mag;
}

}  // namespace meander::io
