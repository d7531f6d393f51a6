#pragma once
// A rotation-invariant signature of a panoramic view, to shortlist the map nodes a whole-map place
// search compares with min-warping (planner/relocalization.hpp). Not in the paper: the Fourier
// signature of omnidirectional images (Menegatti, Maeda and Ishiguro 2004): a turn of the robot
// shifts the image cyclically along the azimuth, which changes the phases of the image rows'
// Fourier coefficients but not their magnitudes; nearby places give nearby magnitudes.
//
// Here: the image is cut into `bands` horizontal bands of rows from the horizon up; per band the
// mean intensity of each column, and of that row the magnitudes of harmonics 0 .. harmonics-1
// divided by the number of columns (the mean grey, then the strength of the structures of
// 360°/k). Cheap: 77 µs for a 360 x 30 image (BM_PlaceSignature), against 16 ms for one full
// min-warping search.

#include <vector>

#include "meander/core/panorama.hpp"

namespace meander::homing {

struct PlaceSignatureOptions {
  int bands = 3;       // horizontal bands of rows, bottom (the horizon) to top
  int harmonics = 16;  // Fourier magnitudes per band, from the mean (k = 0) up
};

// bands x harmonics values. An empty image gives an empty signature.
std::vector<float> PlaceSignature(const Panorama& image, const PlaceSignatureOptions& options = {});

// L1 distance of two signatures of one shape (infinite when the shapes differ).
double SignatureDistance(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace meander::homing
