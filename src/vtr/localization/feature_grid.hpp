#pragma once
// A uniform grid over the image holding a frame's features, so that a search
// around a predicted pixel touches only the nearby cells. Cells are stored
// contiguously (compressed rows: one offset per cell into one array of packed
// (u, v, d, index) entries), which keeps the scan in cache.
#include <cstdint>
#include <vector>

#include "vtr/vision/stereo_frame.hpp"

namespace vtr::localization {

class FeatureGrid {
 public:
  struct Entry {
    float u, v, d;
    int index;  ///< feature index in the frame
  };

  /// Bins the features of `frame` in square cells of `cell_px` over a
  /// width x height image (features outside are clamped to the border cells).
  FeatureGrid(const vision::StereoFrame& frame, int width, int height, double cell_px);

  /// Calls f(entry) for every feature within radius_px of (u, v).
  template <typename F>
  void forEachWithin(double u, double v, double radius_px, F&& f) const {
    const int c0 = col(u - radius_px), c1 = col(u + radius_px);
    const int r0 = row(v - radius_px), r1 = row(v + radius_px);
    const float uf = static_cast<float>(u), vf = static_cast<float>(v);
    const float r2 = static_cast<float>(radius_px * radius_px);
    for (int r = r0; r <= r1; ++r) {
      const Entry* begin = entries_.data() + start_[static_cast<std::size_t>(r * cols_ + c0)];
      const Entry* end = entries_.data() + start_[static_cast<std::size_t>(r * cols_ + c1 + 1)];
      for (const Entry* e = begin; e != end; ++e) {
        const float du = e->u - uf, dv = e->v - vf;
        if (du * du + dv * dv <= r2) f(*e);
      }
    }
  }

 private:
  int col(double u) const;
  int row(double v) const;

  double cell_;
  int cols_;
  int rows_;
  std::vector<std::uint32_t> start_;  ///< cols * rows + 1 offsets, row-major cells
  std::vector<Entry> entries_;
};

}  // namespace vtr::localization
