#pragma once
// An RGB picture in world coordinates (metres, y up) for plans, paths and coverage maps.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace meander::io {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

// A round axis limit >= v for plots: 1, 2, 2.5 or 5 times a power of ten (v <= 0: 1).
double RoundAxisLimit(double v);

class Canvas {
 public:
  // The world window [x_min, x_max] x [y_min, y_max] drawn at px_per_metre, white background.
  Canvas(double x_min, double y_min, double x_max, double y_max, double px_per_metre,
         Rgb background = {255, 255, 255});
  // A plain pixel canvas (for plots); world coordinates equal pixel coordinates with y up.
  Canvas(int width_px, int height_px, Rgb background = {255, 255, 255});
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;

  int width() const;
  int height() const;
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& world) const;  // (column, row), row 0 at the top

  void SetPixel(int col, int row, Rgb c);
  Rgb GetPixel(int col, int row) const;
  // Fills the world-axis-aligned rectangle.
  void FillRect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Rgb c);
  void FillPolygon(const std::vector<Eigen::Vector2d>& polygon, Rgb c);
  void Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb c, int thickness = 1);
  void DashedLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb c, int thickness = 1,
                  double dash_px = 6.0);
  void Polyline(const std::vector<Eigen::Vector2d>& pts, Rgb c, int thickness = 1, bool dashed = false);
  void Circle(const Eigen::Vector2d& centre, double radius_m, Rgb c, int thickness = 1,
              bool filled = false);
  // An arrow from a pose: position and heading, length in metres.
  void Arrow(const Eigen::Vector2d& from, double heading, double length_m, Rgb c, int thickness = 1);
  // Text at a pixel position (top-left of the baseline), scale 1 = about 10 px high.
  void TextPx(int col, int row, const std::string& text, Rgb c, double scale = 0.4, int thickness = 1);

  std::string EncodePng() const;
  void SavePng(const std::string& path) const;  // atomic

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace meander::io
