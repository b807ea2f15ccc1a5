#pragma once
// The teach's global reconstruction as the map holds it: the submaps in route order, chained
// through their edges from the first one (the paper's Fig. 6; eval/reconstruction.hpp
// compares it with ground truth). The repeat never does this: it uses one submap at a time.
//
//   T_v0_v(k) = T_m0_v(0)^-1  T_m0_m1 T_m1_m2 ... T_m(k-1)_mk  T_mk_v(0)
//
// with T_m_v(0) the vehicle at a submap's first reference pose (Submap::T_m_v) and v0 that
// of the first submap.
#include <cstdint>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/map/map_store.hpp"

namespace vtr::map {

/// The vehicle at one submap's first reference pose, in the chain's frame v0.
struct ChainedSubmapPose {
  SubmapId id;
  double timestamp = 0.0;        ///< teach timestamp of that reference pose
  std::int64_t frame_index = 0;  ///< teach frame of that reference pose
  geometry::Transform T_v0_v = geometry::Transform::Identity();
};

/// Every submap of the store in route order (routeChain), chained through its edges. Loads
/// each submap once. Throws MapStoreError as routeChain() does, or naming the edge missing.
std::vector<ChainedSubmapPose> chainedSubmapPoses(const MapStore& store);

}  // namespace vtr::map
