#pragma once
// Left and right images of a stereo camera recorded as two topics: which left goes with which
// right. A left image and a right image pair when each is the other's nearest in time and
// they are at most `tolerance` seconds apart (mutual nearest neighbours: every image is used
// at most once, and a stray image cannot steal its neighbour's partner). Pairs come out in
// stamp order with strictly increasing left stamps (a repeated stamp pairs once).
//
//   left   |----L0--------L1--------L2---------L3---|
//   right  |-----R0--------R1------------------R2---|    L2 has no right within tolerance
//   pairs      (L0,R0)    (L1,R1)              (L3,R2)
#include <cstddef>
#include <vector>

namespace vtr::rosbag_io {

struct StampPair {
  std::size_t left = 0, right = 0;  ///< indices into the stamp lists given
  double stamp = 0.0;               ///< of the pair: the left stamp
};

/// `left` and `right` are stamps in seconds, each sorted ascending.
std::vector<StampPair> pairByStamp(const std::vector<double>& left,
                                   const std::vector<double>& right, double tolerance);

/// The smallest |left - right| over all images (infinity when a list is empty): how far
/// from pairing two streams that gave no pair are.
double closestGap(const std::vector<double>& left, const std::vector<double>& right);

}  // namespace vtr::rosbag_io
