#pragma once
// Appearance changes between passes (paper section V: lighting, gravel that
// changes, blur, low light), each switchable and seeded so a pass is
// reproducible: "lighting" moves the sun (time of day) and changes its
// strength, "gravel" disturbs the gravel where the rover drove (paper: "gravel
// that moved as the rover drove over them"): inside the world's gravel regions,
// a band of +-track_half_width around the route is re-laid in patches, each
// patch's texture shifted by its own random offset; "gravel-all" re-lays the
// whole of every gravel region (harsher than the paper), "objects" moves the
// movable objects, "blur" turns on motion blur, "lowlight" darkens the image
// and adds noise; "obstacle", "obstacle-side" and "obstacle-clears" put a new object on the
// route (obstacles.hpp).
//
// A pass can also be given in explicit numbers (a step of a drift series,
// appearance_series.hpp): the sun's place and strength, the gravel patches
// re-laid with their offsets, and how far each object moved. These are applied
// after the named changes and replace what those would do to the same thing.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtr/sim/obstacles.hpp"
#include "vtr/sim/renderer.hpp"
#include "vtr/sim/stereo_camera.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

/// The light of a pass in explicit numbers (indoor lamps and exposure stay the world's).
struct SunSetting {
  double azimuth_deg = 35.0;    ///< from world +x towards +y
  double elevation_deg = 55.0;  ///< above the horizon
  double sun = 0.55;            ///< direct sunlight (Lighting::sun)
  double ambient = 0.45;        ///< sky light (Lighting::ambient)
  bool operator==(const SunSetting&) const = default;
};

/// A moved object: spec.objects[index] shifted by (dx, dy) metres and turned by dyaw.
struct ObjectMove {
  std::size_t index = 0;
  double dx = 0.0, dy = 0.0, dyaw = 0.0;
  bool operator==(const ObjectMove&) const = default;
};

struct AppearanceConfig {
  bool lighting = false;
  bool gravel = false;      ///< the band the rover drove over
  bool gravel_all = false;  ///< every gravel region, wholly
  bool objects = false;
  bool blur = false;
  bool low_light = false;
  bool obstacle = false;         ///< "obstacle": a new object on the route (obstacles.hpp)
  bool obstacle_side = false;    ///< "obstacle-side": one that leaves room beside it
  bool obstacle_clears = false;  ///< "obstacle-clears": one that is removed after a while
  std::uint64_t seed = 1;
  // Explicit numbers (empty: none).
  std::optional<SunSetting> sun;          ///< this pass's sun, instead of the world's
  std::vector<TextureShift> gravel_laid;  ///< re-laid gravel; replaces gravel / gravel_all
  std::vector<ObjectMove> object_moves;   ///< applied after `objects`
  std::vector<Obstacle> obstacles;        ///< put on the route besides the seeded one
};

/// The obstacles of a pass: the seeded one of the obstacle changes, then the explicit ones.
std::vector<Obstacle> passObstacles(const World& world, const AppearanceConfig& changes);

/// Where "gravel" disturbs the ground: patches of patch_length along the route,
/// +-track_half_width across it (the rover's wheels are 0.7 m apart).
struct GravelDisturbance {
  double track_half_width = 1.0;
  double patch_length = 2.0;
  double min_shift = 0.5, max_shift = 3.0;  ///< metres, per patch
};

/// Parses "lighting,gravel,gravel-all,objects,blur,lowlight,obstacle,obstacle-side,
/// obstacle-clears" (or "none"); throws
/// std::invalid_argument naming an unknown change.
AppearanceConfig parseChanges(const std::string& list, std::uint64_t seed);

/// The world as seen in this pass (objects moved, lighting changed). Throws
/// std::invalid_argument naming the world when an object move names no object.
WorldSpec applyAppearance(WorldSpec spec, const AppearanceConfig& changes);
/// The camera as used in this pass (blur, low-light noise).
StereoCameraConfig applyAppearance(StereoCameraConfig camera, const AppearanceConfig& changes);
/// Texture shifts of the disturbed gravel (`gravel_laid` if given, else those of `gravel`
/// or `gravel_all`, else none), at most kMaxTextureShifts. Throws std::invalid_argument
/// if the world's gravel would need more patches than that.
std::vector<TextureShift> gravelShifts(const WorldSpec& spec, const AppearanceConfig& changes,
                                       const GravelDisturbance& disturbance = {});
/// The patches `gravel` re-lays, offsets zero: axis-aligned boxes around the route pieces
/// of patch_length whose middle is on gravel, +-track_half_width around the route.
std::vector<TextureShift> gravelTrackPatches(const WorldSpec& spec,
                                             const GravelDisturbance& disturbance);
/// The sun direction of a setting (towards the sun, unit length).
geometry::Vec3 sunDirection(const SunSetting& sun);

}  // namespace vtr::sim
