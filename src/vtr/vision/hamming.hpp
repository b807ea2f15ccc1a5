#pragma once
// Hamming distance between binary descriptors (rows of a CV_8U matrix).
#include <cstdint>
#include <cstring>

namespace vtr::vision {

/// Bits set in x. Portable SWAR count: without -mpopcnt (we do not build for
/// a particular CPU) std::popcount becomes a library call per word.
inline int popcount64(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
  return static_cast<int>((x * 0x0101010101010101ULL) >> 56);
}

/// Distance between two binary descriptors of `bytes` bytes (a multiple of 8).
inline int hammingDistance(const std::uint8_t* a, const std::uint8_t* b, int bytes) {
  int distance = 0;
  for (int i = 0; i < bytes; i += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, b + i, 8);
    distance += popcount64(x ^ y);
  }
  return distance;
}

}  // namespace vtr::vision
