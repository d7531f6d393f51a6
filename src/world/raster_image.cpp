#include "raster_image.hpp"

#include <cctype>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "meander/core/error.hpp"
#include "meander/io/atomic_file.hpp"

namespace meander::world::internal {
namespace {

// A cursor over PGM header/ASCII tokens that skips whitespace and '#' comments to the end of line.
class PgmTokens {
 public:
  PgmTokens(const std::string& b, const std::string& path) : b_(b), path_(path) {}
  void SkipSpaceAndComments() {
    while (pos_ < b_.size()) {
      if (b_[pos_] == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n' && b_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(b_[pos_]))) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  // A non-negative decimal integer; InputError naming `what` when absent or malformed.
  long Number(const char* what) {
    SkipSpaceAndComments();
    if (pos_ >= b_.size()) throw InputError(path_, "", std::string("truncated PGM: missing ") + what);
    if (!std::isdigit(static_cast<unsigned char>(b_[pos_])))
      throw InputError(path_, "", std::string("malformed PGM: expected a number for ") + what);
    long v = 0;
    while (pos_ < b_.size() && std::isdigit(static_cast<unsigned char>(b_[pos_]))) {
      v = v * 10 + (b_[pos_] - '0');
      if (v > 100000000L) throw InputError(path_, "", std::string("malformed PGM: ") + what + " too large");
      ++pos_;
    }
    return v;
  }
  size_t pos() const { return pos_; }
  void Advance(size_t n) { pos_ += n; }

 private:
  const std::string& b_;
  const std::string& path_;
  size_t pos_ = 2;  // after the magic
};

}  // namespace

bool LooksLikePgm(const std::string& bytes) {
  return bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5');
}

RasterImage ParsePgm(const std::string& bytes, const std::string& path) {
  if (!LooksLikePgm(bytes)) throw InputError(path, "", "not a PGM (expected magic P2 or P5)");
  const bool ascii = bytes[1] == '2';
  PgmTokens t(bytes, path);
  const long w = t.Number("width"), h = t.Number("height"), maxval = t.Number("maxval");
  if (w <= 0 || h <= 0) throw InputError(path, "", "malformed PGM: width and height must be at least 1");
  if (maxval < 1 || maxval > 65535) throw InputError(path, "", "malformed PGM: maxval must be in [1, 65535]");
  if (w * h > 400000000L) throw InputError(path, "", "PGM too large (more than 4e8 pixels)");
  RasterImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.data.resize(size_t(w) * size_t(h));
  const size_t n = img.data.size();
  const float scale = 1.0f / static_cast<float>(maxval);
  if (ascii) {
    for (size_t i = 0; i < n; ++i) {
      const long v = t.Number("pixel values");
      if (v > maxval) throw InputError(path, "", "malformed PGM: a pixel value exceeds maxval");
      img.data[i] = static_cast<float>(v) * scale;
    }
    return img;
  }
  // P5: exactly one whitespace byte separates maxval from the raster (comments are not allowed there).
  size_t p = t.pos();
  if (p >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[p])))
    throw InputError(path, "", "truncated PGM: no raster after the header");
  ++p;
  const size_t bpp = maxval > 255 ? 2 : 1;
  if (bytes.size() - p < n * bpp)
    throw InputError(path, "", "truncated PGM: expected " + std::to_string(n * bpp) + " raster bytes, found " +
                                   std::to_string(bytes.size() - p));
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data() + p);
  for (size_t i = 0; i < n; ++i) {
    const long v = bpp == 2 ? (long(u[2 * i]) << 8 | u[2 * i + 1]) : long(u[i]);
    img.data[i] = static_cast<float>(std::min(v, maxval)) * scale;
  }
  return img;
}

RasterImage ReadRasterImage(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "file not found");
  const std::string bytes = io::ReadFile(path);
  if (bytes.empty()) throw InputError(path, "", "the file is empty, not an image");
  if (LooksLikePgm(bytes)) return ParsePgm(bytes, path);
  cv::Mat m;
  try {
    m = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
                     cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    m = cv::Mat();
  }
  if (m.empty()) throw InputError(path, "", "not a readable image (PNG, PGM, BMP, JPEG ...)");
  if (m.depth() != CV_8U && m.depth() != CV_16U)
    throw InputError(path, "", "unsupported pixel depth; allowed 8 or 16 bit per channel");
  const int ch = m.channels();
  if (ch != 1 && ch != 3 && ch != 4) throw InputError(path, "", "unsupported channel count; allowed grey, RGB, RGBA");
  RasterImage img;
  img.width = m.cols;
  img.height = m.rows;
  img.colour_channels = ch == 1 ? 1 : 3;
  img.has_alpha = ch == 4;
  img.data.resize(size_t(m.cols) * m.rows * img.stride());
  const float scale = m.depth() == CV_8U ? 1.0f / 255.0f : 1.0f / 65535.0f;
  // OpenCV orders colour as BGR(A); we store R, G, B, A.
  static const int kOrder1[] = {0}, kOrder3[] = {2, 1, 0}, kOrder4[] = {2, 1, 0, 3};
  const int* order = ch == 1 ? kOrder1 : ch == 3 ? kOrder3 : kOrder4;
  size_t k = 0;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      for (int j = 0; j < ch; ++j) {
        const int src = order[j];
        const float v = m.depth() == CV_8U ? m.ptr<uint8_t>(r)[c * ch + src] : m.ptr<uint16_t>(r)[c * ch + src];
        img.data[k++] = v * scale;
      }
    }
  }
  return img;
}

}  // namespace meander::world::internal
