#pragma once
// The simulated panoramic camera (paper §5.5; DESIGN.md §3, §4): ray casting through the
// floor plan's 2.5-D grid, one degree per pixel, the bottom row the horizon (the floor is never
// visible), a uniform middle-grey ceiling, the solid 1/f texture sampled at the 3-D hit point,
// anti-aliasing by averaging sub-samples over each pixel's field of view, and optionally the
// paper's Gaussian low-pass (relative cut-off 0.3).
//
// Geometry. Column c of the image is centred at azimuth c*360/W deg counter-clockwise from the
// heading; row `height-1-b` covers elevations [b, b+1) deg. Each pixel is sampled by
// samples_azimuth x samples_elevation rays spread evenly over its angular rectangle. A column's
// sub-ray is cast front to back through the grid (exact cell traversal); in every cell with solid
// spans [z_min, z_max] it fills those still-empty elevation samples whose 3-D ray passes through
// a span within the cell (between entering and leaving it). Samples left over see the ceiling.
// The column stops when all of its samples are filled, or when the lowest empty sample has
// risen above the highest span in the plan.
//
// Rotation is exact: the sub-ray azimuths are laid out on a world-fixed lattice of W columns
// shifted by the heading's fractional part (quantised to 2^-24 of a column), and the image is
// that lattice rolled by the heading's whole number of columns. Turning the camera by k columns
// (k degrees at W = 360) therefore rolls the image by exactly k columns, bit for bit.
//
// Speed: elevation tangents are precomputed, and most cells are jumped over with two Chebyshev
// distance fields. A ray in a free cell d cells (L-infinity) from any solid cell can jump d-1
// cells without missing anything. A ray in a solid cell d cells from any cell with a different
// span list stays among identical cells for d-1 cells: that stretch is handled as one cell
// (entered at its near face, left d-1 cells later), which is exact — a sample that passes
// above a span at the near face stays above it, and the underside of a table top is seen over
// the whole stretch. Texture runs up a wall face share one horizontal interpolation.

#include <cstddef>  // before panorama.hpp, which uses size_t without including it
#include <cstdint>
#include <optional>
#include <vector>

#include "meander/core/panorama.hpp"
#include "meander/core/pose2.hpp"
#include "meander/world/floor_plan.hpp"
#include "meander/world/panorama_low_pass.hpp"
#include "meander/world/solid_texture.hpp"

namespace meander::world {

struct RendererOptions {
  int width = 360;              // columns over 360° (§5.5: 1° per pixel)
  int height = 30;              // rows of 1° above the horizon (§8.4: 360x30; §8.3: 360x60)
  int samples_azimuth = 2;      // sub-rays per column (§5.5: "averaging over this field of view")
  int samples_elevation = 2;    // sub-samples per row
  double ceiling_grey = 128.0;  // uniform middle grey ceiling (§5.5)
  bool low_pass = false;        // Gaussian low-pass in the frequency domain (§5.5, §8.4; off in §8.3)
  double low_pass_cutoff = 0.3; // relative cut-off: kernel sigma / maximal frequency (§5.5, Fig. 9)
  int texture_grid = 64;        // solid texture grid N (N^3 floats); see solid_texture.hpp
  // Camera height above the floor [m]. Not a renderer setting: the app copies it from
  // RobotGeometry::camera_height (config section "robot", §5.3: 0.1 m).
  double camera_height = 0.10;

  template <class V>
  void Visit(V& v) {
    v("width", width, 8, 3600, "image columns over 360 deg (paper §5.5: 360, 1 deg per pixel)");
    v("height", height, 1, 89, "image rows of 1 deg above the horizon (paper: 30, 48 or 60)");
    v("samples_azimuth", samples_azimuth, 1, 16, "anti-aliasing sub-rays per column (§5.5)");
    v("samples_elevation", samples_elevation, 1, 16, "anti-aliasing sub-samples per row (§5.5)");
    v("ceiling_grey", ceiling_grey, 0.0, 255.0, "grey value of the uniform ceiling (§5.5: middle grey)");
    v("low_pass", low_pass, "Gaussian low-pass in the frequency domain (§5.5; used in §8.4, not §8.3)");
    v("low_pass_cutoff", low_pass_cutoff, 0.01, 10.0, "relative cut-off of the low-pass (§5.5: 0.3)");
    v("texture_grid", texture_grid, 8, 256, "solid texture grid size, a power of two (memory 4 N^3 bytes)");
  }
};

// Renders many views of one plan: holds the precomputed tables, the texture and the distance
// field (building it costs tens of milliseconds, a view well under one). Keeps a reference to
// the plan, which must outlive it. Render is const and thread-safe.
class PanoramicRenderer {
 public:
  // Throws InputError for options out of range (names the renderer.* key) or a bad texture spec.
  PanoramicRenderer(const FloorPlan& plan, const RendererOptions& options);

  Panorama Render(const Pose2& camera_pose) const;
  // Same, into an existing image (resized if needed) to avoid allocating per view.
  void Render(const Pose2& camera_pose, Panorama* out) const;

  const RendererOptions& options() const { return options_; }
  const SolidTexture& texture() const { return texture_; }

 private:
  const FloorPlan& plan_;
  RendererOptions options_;
  SolidTexture texture_;
  std::vector<uint8_t> skip_;       // per cell: how far a ray may jump (see SkipField in the .cpp)
  std::vector<float> tangents_;     // elevation sample tangents, ascending (index 0 lowest)
  std::vector<int> tangent_bucket_; // lookup from a tangent to a nearby sample index
  double bucket_scale_ = 1.0;
  double z_top_ = 0.0;              // highest span top in the plan [m]
  std::optional<PanoramaLowPass> low_pass_;
};

// Convenience for a single view: builds a PanoramicRenderer (texture included) and renders.
// Prefer the class when rendering more than one view of a plan.
Panorama RenderPanorama(const FloorPlan& plan, const Pose2& camera_pose, const RendererOptions& options);

}  // namespace meander::world
