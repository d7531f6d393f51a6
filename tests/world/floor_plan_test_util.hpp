#pragma once
// Helpers for the floor-plan tests: scratch folders, text files, and tiny PNG/PGM encoders written
// here (uncompressed PNG: stored deflate blocks) so the tests can build images of every colour type
// without depending on the code under test.

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "meander/core/error.hpp"

namespace meander::world::testing {

inline std::filesystem::path ScratchRoot() {
  return std::filesystem::temp_directory_path() / ("meander_plan_tests_" + std::to_string(::getpid()));
}

// Removes this process's scratch folders when the test program ends.
struct ScratchRootCleaner {
  ~ScratchRootCleaner() {
    std::error_code ec;
    std::filesystem::remove_all(ScratchRoot(), ec);
  }
};
inline ScratchRootCleaner scratch_root_cleaner;

// A fresh, empty folder under the system temp dir, named after the running test and the process
// (two builds may run the same test at once).
inline std::filesystem::path ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path p = ScratchRoot() / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return path.string();
}

inline std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// Binary PGM (P5, maxval 255), row 0 at the top.
inline std::string Pgm5(int w, int h, const std::vector<uint8_t>& px) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(px.begin(), px.end());
  return s;
}

namespace detail {
inline uint32_t Crc32(const std::string& data) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}
inline void Be32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
inline void Chunk(std::string& png, const char* type, const std::string& data) {
  Be32(png, static_cast<uint32_t>(data.size()));
  std::string td = std::string(type, 4) + data;
  png += td;
  Be32(png, Crc32(td));
}
}  // namespace detail

// PNG of 8-bit samples; colour_type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA; `samples` row-major,
// channels interleaved, row 0 at the top.
inline std::string Png(int w, int h, int colour_type, const std::vector<uint8_t>& samples) {
  const int ch = colour_type == 0 ? 1 : colour_type == 2 ? 3 : colour_type == 4 ? 2 : 4;
  std::string raw;
  for (int r = 0; r < h; ++r) {
    raw.push_back(0);  // filter: none
    raw.append(samples.begin() + size_t(r) * w * ch, samples.begin() + size_t(r + 1) * w * ch);
  }
  std::string z = "\x78\x01";  // zlib header, no compression
  size_t pos = 0;
  do {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    z.push_back(pos + n == raw.size() ? 1 : 0);
    z.push_back(static_cast<char>(n & 0xff));
    z.push_back(static_cast<char>(n >> 8));
    z.push_back(static_cast<char>(~n & 0xff));
    z.push_back(static_cast<char>((~n >> 8) & 0xff));
    z.append(raw, pos, n);
    pos += n;
  } while (pos < raw.size());
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  detail::Be32(z, (b << 16) | a);
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  detail::Be32(ihdr, w);
  detail::Be32(ihdr, h);
  ihdr += std::string{8, static_cast<char>(colour_type), 0, 0, 0};
  detail::Chunk(png, "IHDR", ihdr);
  detail::Chunk(png, "IDAT", z);
  detail::Chunk(png, "IEND", "");
  return png;
}

// A ROS map YAML for an image beside it, with extra lines appended.
inline std::string RosYaml(const std::string& image, const std::string& extra = "",
                           const std::string& thresholds = "occupied_thresh: 0.65\nfree_thresh: 0.196\n") {
  return "image: " + image + "\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n" + thresholds + extra;
}

// Runs f, expects an InputError whose message names the file and the field, returns the message.
template <class F>
::testing::AssertionResult ThrowsInputError(F&& f, const std::string& file_part, const std::string& field,
                                            const std::string& problem_part = "") {
  try {
    f();
  } catch (const InputError& e) {
    const std::string m = e.what();
    if (m.find(file_part) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name the file '" << file_part << "': " << m;
    if (m.find(field) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name the field '" << field << "': " << m;
    if (!problem_part.empty() && m.find(problem_part) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not say '" << problem_part << "': " << m;
    return ::testing::AssertionSuccess() << m;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace meander::world::testing
