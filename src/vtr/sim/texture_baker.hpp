#pragma once
// Procedural ground and wall textures, baked once into large periodic images
// (one per Material) that the renderer samples in world coordinates at two
// incommensurate scales and orientations, so no short tile ever repeats.
// Each texture is multi-scale: fractal value noise (several octaves) plus
// scattered high-contrast detail (stones, pebbles, blades, cracks, stains)
// that gives FAST corners at 640x480 from 1 to 15 m away.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vtr/sim/mesh.hpp"

namespace vtr::sim {

struct TextureBakerConfig {
  int size = 2048;         ///< texels per side, a power of two
  std::uint64_t seed = 7;  ///< same seed, same textures
};

/// Reflectance image (CV_8UC1, size x size, periodic at the borders).
cv::Mat bakeMaterialTexture(Material material, const TextureBakerConfig& config);

/// All materials' textures indexed by Material, baked in parallel and kept
/// for the life of the process (several renderers share them).
std::vector<cv::Mat> bakeAllMaterialTextures(const TextureBakerConfig& config);

/// Periodic fractal value noise in about [-1, 1] (CV_32FC1): octaves from
/// `coarsest_cells` cells per side doubling up to `finest_cells`, amplitude
/// multiplied by `persistence` per octave.
cv::Mat fractalNoise(int size, int coarsest_cells, int finest_cells, double persistence,
                     cv::RNG& rng);

}  // namespace vtr::sim
