#include "meander/io/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "meander/core/error.hpp"
#include "meander/io/atomic_file.hpp"

namespace meander::io {

std::string EncodePng(const GrayImage& image) {
  cv::Mat m(image.height, image.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
  std::vector<uchar> buf;
  cv::imencode(".png", m, buf, {cv::IMWRITE_PNG_COMPRESSION, 6});
  return std::string(buf.begin(), buf.end());
}

void WriteGrayPng(const GrayImage& image, const std::string& path) { WriteFileAtomic(path, EncodePng(image)); }

void WritePanoramaPng(const Panorama& pano, const std::string& path) {
  GrayImage g{pano.width, pano.height, std::vector<uint8_t>(pano.pixels.size())};
  for (size_t i = 0; i < pano.pixels.size(); ++i)
    g.pixels[i] = static_cast<uint8_t>(std::clamp(std::lround(pano.pixels[i]), 0L, 255L));
  WriteGrayPng(g, path);
}

GrayImage ReadGrayImage(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "file not found");
  const std::string bytes = ReadFile(path);
  if (bytes.empty()) throw InputError(path, "", "the file is empty, not an image");
  cv::Mat m = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
                           cv::IMREAD_GRAYSCALE);
  if (m.empty()) throw InputError(path, "", "not a readable image (PNG, PGM, JPEG ...)");
  GrayImage g{m.cols, m.rows, std::vector<uint8_t>(size_t(m.cols) * m.rows)};
  for (int r = 0; r < m.rows; ++r) std::copy(m.ptr<uint8_t>(r), m.ptr<uint8_t>(r) + m.cols, &g.pixels[size_t(r) * m.cols]);
  return g;
}

Panorama ReadPanorama(const std::string& path) {
  const GrayImage g = ReadGrayImage(path);
  Panorama p(g.width, g.height);
  for (size_t i = 0; i < g.pixels.size(); ++i) p.pixels[i] = g.pixels[i];
  return p;
}

}  // namespace meander::io
