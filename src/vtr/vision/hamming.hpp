#pragma once
// Hamming distance between binary descriptors (rows of a CV_8U matrix).
#include <bit>
#include <cstdint>
#include <cstring>

namespace vtr::vision {

/// Distance between two binary descriptors of `bytes` bytes (a multiple of 8).
inline int hammingDistance(const std::uint8_t* a, const std::uint8_t* b, int bytes) {
  int distance = 0;
  for (int i = 0; i < bytes; i += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, b + i, 8);
    distance += std::popcount(x ^ y);
  }
  return distance;
}

}  // namespace vtr::vision
