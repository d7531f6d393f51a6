#include "meander/world/panoramic_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "meander/core/error.hpp"
#include "meander/world/grid_ray_caster.hpp"
#include "meander/world/panorama_low_pass.hpp"

namespace meander::world {
namespace {

constexpr uint8_t kSolidBit = 0x80;

void CheckRange(const char* key, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw InputError("", std::string("renderer.") + key,
                     "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(value));
}

void Validate(const RendererOptions& o) {
  CheckRange("width", o.width, 8, 3600);
  CheckRange("height", o.height, 1, 89);
  CheckRange("samples_azimuth", o.samples_azimuth, 1, 16);
  CheckRange("samples_elevation", o.samples_elevation, 1, 16);
  CheckRange("ceiling_grey", o.ceiling_grey, 0.0, 255.0);
  CheckRange("low_pass_cutoff", o.low_pass_cutoff, 0.01, 10.0);
  CheckRange("camera_height", o.camera_height, 0.0, 100.0);
}

// Two-pass chamfer sweep with unit weights on all 8 neighbours: the exact Chebyshev
// (L-infinity) distance in cells from every cell to the nearest seed (d == 0), capped at 127.
void ChebyshevDistance(int w, int h, std::vector<uint8_t>& d) {
  auto relax = [&](int c, int r, int nc, int nr) {
    if (nc < 0 || nr < 0 || nc >= w || nr >= h) return;
    uint8_t& here = d[size_t(r) * w + c];
    const uint8_t there = d[size_t(nr) * w + nc];
    if (there + 1 < here) here = static_cast<uint8_t>(there + 1);
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      relax(c, r, c - 1, r);
      relax(c, r, c - 1, r - 1);
      relax(c, r, c, r - 1);
      relax(c, r, c + 1, r - 1);
    }
  for (int r = h - 1; r >= 0; --r)
    for (int c = w - 1; c >= 0; --c) {
      relax(c, r, c + 1, r);
      relax(c, r, c + 1, r + 1);
      relax(c, r, c, r + 1);
      relax(c, r, c - 1, r + 1);
    }
}

// The skip field (see the header): for a free cell, its Chebyshev distance to the nearest cell
// with spans; for a cell with spans, kSolidBit | its Chebyshev distance to the nearest cell
// whose span list differs (out-of-grid counts as different). Both capped at 127.
std::vector<uint8_t> SkipField(const FloorPlan& plan) {
  const int w = plan.grid.width, h = plan.grid.height;
  const size_t n = plan.grid.size();
  auto has_spans = [&](size_t i) { return plan.span_begin[i] != plan.span_begin[i + 1]; };
  auto same_spans = [&](size_t a, size_t b) {
    const auto sa = plan.Spans(a), sb = plan.Spans(b);
    if (sa.size() != sb.size()) return false;
    for (size_t k = 0; k < sa.size(); ++k)
      if (sa[k].z_min != sb[k].z_min || sa[k].z_max != sb[k].z_max) return false;
    return true;
  };
  std::vector<uint8_t> empty(n), run(n);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t i = size_t(r) * w + c;
      empty[i] = has_spans(i) ? 0 : 127;
      bool boundary = false;
      for (int dr = -1; dr <= 1 && !boundary; ++dr)
        for (int dc = -1; dc <= 1 && !boundary; ++dc) {
          const int nr = r + dr, nc = c + dc;
          boundary = nr < 0 || nc < 0 || nr >= h || nc >= w || !same_spans(i, size_t(nr) * w + nc);
        }
      run[i] = boundary ? 0 : 127;
    }
  ChebyshevDistance(w, h, empty);
  ChebyshevDistance(w, h, run);
  std::vector<uint8_t> field(n);
  for (size_t i = 0; i < n; ++i) field[i] = has_spans(i) ? static_cast<uint8_t>(kSolidBit | run[i]) : empty[i];
  return field;
}

}  // namespace

PanoramicRenderer::PanoramicRenderer(const FloorPlan& plan, const RendererOptions& options)
    : plan_(plan), options_((Validate(options), options)), texture_(plan.texture, options.texture_grid) {
  skip_ = SkipField(plan);
  if (options_.low_pass) low_pass_.emplace(options_.width, options_.height, options_.low_pass_cutoff);
  const int m = options_.height * options_.samples_elevation;
  tangents_.resize(m);
  for (int i = 0; i < m; ++i) {
    const double elevation_deg = (i + 0.5) / options_.samples_elevation;
    tangents_[i] = static_cast<float>(std::tan(elevation_deg * std::numbers::pi / 180.0));
  }
  for (const Span& s : plan.span_data) z_top_ = std::max(z_top_, double(s.z_max));
  // tangent_bucket_[b] = first sample whose tangent is >= b / bucket_scale_; buckets are much
  // narrower than the sample spacing, so a lookup is followed by at most a step or two.
  const size_t buckets = 8 * size_t(m) + 1;
  bucket_scale_ = double(buckets - 1) / double(tangents_.back());
  tangent_bucket_.resize(buckets + 1);
  for (size_t b = 0, i = 0; b <= buckets; ++b) {
    while (i + 1 < size_t(m) && double(tangents_[i]) < double(b) / bucket_scale_) ++i;
    tangent_bucket_[b] = static_cast<int>(i);
  }
}

Panorama PanoramicRenderer::Render(const Pose2& camera_pose) const {
  Panorama out;
  Render(camera_pose, &out);
  return out;
}

void PanoramicRenderer::Render(const Pose2& pose, Panorama* out) const {
  const int w = options_.width, h = options_.height;
  const int sa = options_.samples_azimuth, se = options_.samples_elevation;
  const int m = h * se;
  if (out->width != w || out->height != h) *out = Panorama(w, h);

  // Heading as a whole number of columns plus a quantised fraction (see the header: exact roll).
  const double col_step = 2.0 * std::numbers::pi / w;
  const double heading_cols = pose.theta / col_step;
  double whole = std::floor(heading_cols);
  double frac = std::round((heading_cols - whole) * 16777216.0) / 16777216.0;
  if (frac >= 1.0) {
    frac -= 1.0;
    whole += 1.0;
  }
  const int shift = static_cast<int>(std::fmod(std::fmod(whole, double(w)) + w, double(w)));

  const GridGeometry& grid = plan_.grid;
  const double ox = pose.x, oy = pose.y, hc = options_.camera_height;
  const double res = grid.resolution;
  const double t_far = std::hypot(grid.x_max() - grid.origin_x, grid.y_max() - grid.origin_y) +
                       std::hypot(ox - grid.origin_x, oy - grid.origin_y);
  const float ceiling = static_cast<float>(options_.ceiling_grey);
  // First sample index with tangent >= t (LowerIndex) or > t (UpperIndex), by a bucket table
  // and a short scan instead of a binary search (this runs for every solid cell a ray crosses).
  const float* tan = tangents_.data();
  auto LowerIndex = [&](double t) {
    if (t <= 0.0) return 0;
    if (t > tan[m - 1]) return m;
    int i = tangent_bucket_[static_cast<size_t>(t * bucket_scale_)];
    while (tan[i] < t) ++i;
    return i;
  };
  auto UpperIndex = [&](double t) {
    if (t < 0.0) return 0;
    if (t >= tan[m - 1]) return m;
    int i = tangent_bucket_[static_cast<size_t>(t * bucket_scale_)];
    while (tan[i] <= t) ++i;
    return i;
  };
  const uint32_t* span_begin = plan_.span_begin.data();
  const Span* spans = plan_.span_data.data();
  const double inv_samples = 1.0 / (double(sa) * se);

  std::vector<float> value(m);
  // next_open[i]: a sample index >= i that may still be empty (i itself when it is empty); with
  // path halving, runs of filled samples are jumped over instead of tested one by one.
  std::vector<int> next_open(m + 1);
  auto open_from = [&](int i) {
    while (next_open[i] != i) {
      next_open[i] = next_open[next_open[i]];
      i = next_open[i];
    }
    return i;
  };
  std::vector<float> row_sum(h);

  for (int j = 0; j < w; ++j) {
    std::fill(row_sum.begin(), row_sum.end(), 0.0f);
    for (int s = 0; s < sa; ++s) {
      const double azimuth = (j + frac + (s + 0.5) / sa - 0.5) * col_step;
      const double dx = std::cos(azimuth), dy = std::sin(azimuth);
      std::fill(value.begin(), value.end(), ceiling);  // what an unfilled sample sees
      for (int i = 0; i <= m; ++i) next_open[i] = i;
      int remaining = m, lowest = 0;
      GridRayTraversal ray(grid, ox, oy, dx, dy, t_far);
      while (ray.valid()) {
        const size_t cell = ray.index();
        const uint8_t skip = skip_[cell];
        if (skip >= 3 && skip < kSolidBit) {  // free, at least 3 cells from anything solid
          ray.SkipTo(ray.t_enter() + (skip - 1) * res, dx, dy);
          continue;
        }
        if (skip & kSolidBit) {
          // Deep inside a run of cells with this same span list, the ray stays in the run for
          // (run - 1) cells: treat that whole stretch as one cell (see the header).
          const int run = skip & ~kSolidBit;
          // Near face of the cell; a camera inside a solid cell sees it at (almost) zero range.
          const double te = std::max(ray.t_enter(), 1e-9);
          const double tx = run >= 3 ? ray.t_enter() + (run - 1) * res : ray.t_exit();
          if (hc + tangents_[lowest] * te > z_top_) break;  // every empty sample passes above everything
          for (uint32_t k = span_begin[cell]; k < span_begin[cell + 1]; ++k) {
            const double z0 = spans[k].z_min, z1 = spans[k].z_max;
            if (z1 <= hc) continue;  // below the horizon: the floor side is never visible
            // Sample with tangent T meets the span inside the cell iff hc + T*te <= z1 and
            // hc + T*tx >= z0 (the ray rises monotonically through the cell). Those with
            // hc + T*te >= z0 enter through the near face, the others rise in through the bottom.
            // Cheapest rejection first: the first still-empty sample at or above the span's lowest
            // possible tangent must lie below its highest one, or the span adds nothing (the usual
            // case inside a table top or a thick wall once its front cell has been drawn).
            const double z0_rel = z0 - hc, z1_rel = z1 - hc;
            const int first = open_from(z0_rel > 0.0 ? std::max(lowest, LowerIndex(z0_rel / tx)) : lowest);
            if (first >= m || tangents_[first] * te > z1_rel) continue;
            const int i_hi = UpperIndex(z1_rel / te);
            const int i_lo = first;
            const int i_face = z0_rel > 0.0 ? std::max(i_lo, LowerIndex(z0_rel / te)) : i_lo;
            const int under_end = std::min(i_face, i_hi);
            for (int i = open_from(i_lo); i < under_end; i = open_from(i + 1)) {
              const double tan_el = tangents_[i];
              const double t_hit = (z0 - hc) / tan_el;
              value[i] = texture_.Sample(ox + t_hit * dx, oy + t_hit * dy, z0);
              next_open[i] = i + 1;
              --remaining;
            }
            int i = i_face < i_hi ? open_from(i_face) : i_hi;
            if (i < i_hi) {
              // Face hits share (x, y): one horizontal interpolation for the whole run.
              const SolidTexture::VerticalLine line = texture_.LineAt(ox + te * dx, oy + te * dy);
              SolidTexture::LineCursor cursor(texture_, line);
              for (; i < i_hi; i = open_from(i + 1)) {
                value[i] = cursor.AtUnclamped(hc + tangents_[i] * te);
                next_open[i] = i + 1;
                --remaining;
              }
            }
          }
          if (remaining == 0) break;
          lowest = open_from(lowest);
          if (run >= 3) {
            ray.SkipTo(tx, dx, dy);
            continue;
          }
        }
        ray.Next();
      }
      const float* v = value.data();
      for (int b = 0; b < h; ++b)
        for (int e = 0; e < se; ++e) row_sum[b] += *v++;
    }
    const int c = (j - shift + w) % w;
    // Texture samples are averaged unclamped; the pixel is clamped once (a saturating sensor).
    for (int b = 0; b < h; ++b) out->at(h - 1 - b, c) = std::clamp(static_cast<float>(row_sum[b] * inv_samples), 0.0f, 255.0f);
  }
  if (low_pass_) low_pass_->Apply(*out);
}

Panorama RenderPanorama(const FloorPlan& plan, const Pose2& camera_pose, const RendererOptions& options) {
  return PanoramicRenderer(plan, options).Render(camera_pose);
}

}  // namespace meander::world
