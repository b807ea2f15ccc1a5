#include "vtr/sim/world_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "vtr/core/text_file.hpp"
#include "vtr/core/yaml_text.hpp"
#include "vtr/sim/route_clearance.hpp"
#include "vtr/sim/route_generator.hpp"

namespace vtr::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Coordinates and sizes in a world file: finite and within this many metres.
constexpr double kMaxWorldCoordinateM = 1e7;

// Every value is read through a Reader, which names the file and the key (as a path:
// "terrain.hills[1].height") in each error: unknown keys, non-numbers, non-finite or
// out-of-range numbers.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(path_ + ": " + key + ": " + what);
  }
  /// Refuses a key of `n` (a map, at `where`) that is not one of `known`.
  void keys(const YAML::Node& n, const std::string& where,
            std::initializer_list<const char*> known) const {
    if (!n) return;
    if (!n.IsMap()) fail(where.empty() ? "(top level)" : where, "expected a map of keys");
    for (const auto& entry : n) {
      if (!entry.first.IsScalar()) fail(join(where, "?"), "a key must be a plain name");
      const std::string& key = entry.first.Scalar();
      if (std::find_if(known.begin(), known.end(), [&](const char* k) { return key == k; }) !=
          known.end())
        continue;
      std::string list;
      for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
      fail(join(where, quoteForError(key)), "unknown key (known here: " + list + ")");
    }
  }
  /// A finite number in [lo, hi]; `fallback` when the key is absent.
  double number(const YAML::Node& n, const std::string& where, const std::string& key,
                double fallback, double lo = -kMaxWorldCoordinateM,
                double hi = kMaxWorldCoordinateM) const {
    const YAML::Node v = n[key];
    return v ? value(v, join(where, key), lo, hi) : fallback;
  }
  /// A number > 0 (and <= hi).
  double positive(const YAML::Node& n, const std::string& where, const std::string& key,
                  double fallback, double hi = kMaxWorldCoordinateM) const {
    const double x = number(n, where, key, fallback, 0.0, hi);
    if (!(x > 0.0)) fail(join(where, key), "must be > 0, got " + std::to_string(x));
    return x;
  }
  double value(const YAML::Node& v, const std::string& key, double lo, double hi) const {
    double x = 0.0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number");
    }
    if (!std::isfinite(x))
      fail(key, "must be a finite number, got " + quoteForError(v.as<std::string>()));
    if (x < lo || x > hi)
      fail(key, "must be in [" + text(lo) + ", " + text(hi) + "], got " + text(x));
    return x;
  }
  Vec2 vec2(const YAML::Node& n, const std::string& where, const std::string& key) const {
    return point(n[key], join(where, key));
  }
  Vec2 point(const YAML::Node& v, const std::string& key) const {
    if (!v || !v.IsSequence() || v.size() != 2) fail(key, "expected [x, y]");
    const double lo = -kMaxWorldCoordinateM, hi = kMaxWorldCoordinateM;
    return Vec2(value(v[0], key + "[0]", lo, hi), value(v[1], key + "[1]", lo, hi));
  }
  bool flag(const YAML::Node& n, const std::string& where, const std::string& key,
            bool fallback) const {
    const YAML::Node v = n[key];
    if (!v) return fallback;
    try {
      return v.as<bool>();
    } catch (const YAML::Exception&) {
      fail(join(where, key), "expected true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key, const std::string& fallback) const {
    const YAML::Node v = n[key];
    return v ? v.as<std::string>() : fallback;
  }
  Material material(const YAML::Node& n, const std::string& where, const std::string& key,
                    Material fallback) const {
    const YAML::Node v = n[key];
    return v ? parseMaterial(v.as<std::string>(), path_ + ": " + join(where, key)) : fallback;
  }
  /// The items of a sequence (none when absent), each with its path "where[i]".
  std::vector<std::pair<YAML::Node, std::string>> items(const YAML::Node& n,
                                                        const std::string& where) const {
    std::vector<std::pair<YAML::Node, std::string>> out;
    if (!n) return out;
    if (!n.IsSequence()) fail(where, "expected a list");
    for (std::size_t i = 0; i < n.size(); ++i)
      out.emplace_back(n[i], where + "[" + std::to_string(i) + "]");
    return out;
  }

 private:
  static std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }
  static std::string text(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }
  std::string path_;
};

void readHills(const Reader& r, const YAML::Node& n, TerrainConfig& t) {
  for (const auto& [h, at] : r.items(n, "terrain.hills")) {
    r.keys(h, at, {"centre", "height", "sigma"});
    t.hills.push_back({r.vec2(h, at, "centre"), r.number(h, at, "height", 1.0, -1e4, 1e4),
                       r.positive(h, at, "sigma", 3.0)});
  }
}

void readMesas(const Reader& r, const YAML::Node& n, TerrainConfig& t) {
  for (const auto& [m, at] : r.items(n, "terrain.mesas")) {
    r.keys(m, at,
           {"centre", "yaw_deg", "length", "width", "height", "ramp", "ramp_front", "ramp_back",
            "ramp_left", "ramp_right"});
    Mesa mesa;
    mesa.centre = r.vec2(m, at, "centre");
    mesa.yaw = r.number(m, at, "yaw_deg", 0.0, -360.0, 360.0) * kDeg;
    mesa.length = r.positive(m, at, "length", mesa.length);
    mesa.width = r.positive(m, at, "width", mesa.width);
    mesa.height = r.number(m, at, "height", mesa.height, -1e4, 1e4);
    const double ramp = r.positive(m, at, "ramp", 2.0);
    mesa.ramp_front = r.positive(m, at, "ramp_front", ramp);
    mesa.ramp_back = r.positive(m, at, "ramp_back", ramp);
    mesa.ramp_left = r.positive(m, at, "ramp_left", ramp);
    mesa.ramp_right = r.positive(m, at, "ramp_right", ramp);
    t.mesas.push_back(mesa);
  }
}

void readTerrain(const Reader& r, const YAML::Node& n, TerrainConfig& t) {
  if (!n) return;
  r.keys(n, "terrain",
         {"base_height", "roughness", "roughness_wavelength", "default_material", "hills", "mesas",
          "ditches", "materials"});
  t.base_height = r.number(n, "terrain", "base_height", t.base_height, -1e4, 1e4);
  t.roughness = r.number(n, "terrain", "roughness", t.roughness, 0.0, 100.0);
  t.roughness_wavelength = r.positive(n, "terrain", "roughness_wavelength", t.roughness_wavelength);
  t.default_material = r.material(n, "terrain", "default_material", t.default_material);
  readHills(r, n["hills"], t);
  readMesas(r, n["mesas"], t);
  for (const auto& [d, at] : r.items(n["ditches"], "terrain.ditches")) {
    r.keys(d, at, {"from", "to", "depth", "width"});
    t.ditches.push_back({r.vec2(d, at, "from"), r.vec2(d, at, "to"),
                         r.number(d, at, "depth", 0.3, -1e4, 1e4),
                         r.positive(d, at, "width", 1.0)});
  }
  for (const auto& [m, at] : r.items(n["materials"], "terrain.materials")) {
    r.keys(m, at, {"material", "min", "max"});
    t.materials.push_back({r.material(m, at, "material", Material::kSoil), r.vec2(m, at, "min"),
                           r.vec2(m, at, "max")});
  }
}

Door::Side parseSide(const Reader& r, const std::string& at, const std::string& s) {
  if (s == "x_min") return Door::Side::kXMin;
  if (s == "x_max") return Door::Side::kXMax;
  if (s == "y_min") return Door::Side::kYMin;
  if (s == "y_max") return Door::Side::kYMax;
  r.fail(at + ".side", "'" + s + "' is not one of x_min, x_max, y_min, y_max");
}

void readZones(const Reader& r, const YAML::Node& n, std::vector<Zone>& zones) {
  for (const auto& [z, at] : r.items(n, "zones")) {
    r.keys(z, at, {"name", "indoor", "min", "max", "roof", "floor", "walls", "doors"});
    Zone zone;
    zone.name = r.text(z, "name", "zone");
    zone.indoor = r.flag(z, at, "indoor", false);
    zone.min = r.vec2(z, at, "min");
    zone.max = r.vec2(z, at, "max");
    if (zone.max.x() <= zone.min.x() || zone.max.y() <= zone.min.y())
      r.fail("zones." + zone.name, "max must exceed min");
    zone.roof_height = r.number(z, at, "roof", zone.roof_height, -1e4, 1e4);
    zone.floor_height = r.number(z, at, "floor", zone.floor_height, -1e4, 1e4);
    zone.walls = r.flag(z, at, "walls", true);
    for (const auto& [d, door] : r.items(z["doors"], at + ".doors")) {
      r.keys(d, door, {"side", "at", "width", "height"});
      zone.doors.push_back({parseSide(r, door, r.text(d, "side", "x_max")),
                            r.number(d, door, "at", 0.0), r.positive(d, door, "width", 2.0),
                            r.positive(d, door, "height", 2.5)});
    }
    zones.push_back(zone);
  }
}

void readObjects(const Reader& r, const YAML::Node& n, std::vector<Object>& objects) {
  for (const auto& [o, at] : r.items(n, "objects")) {
    r.keys(
        o, at,
        {"type", "centre", "yaw_deg", "radius", "material", "size", "albedo", "movable", "base_z"});
    Object obj;
    const std::string type = r.text(o, "type", "box");
    if (type != "box" && type != "rock") r.fail(at + ".type", "'" + type + "' is not box or rock");
    obj.kind = type == "rock" ? Object::Kind::kRock : Object::Kind::kBox;
    obj.centre = r.vec2(o, at, "centre");
    obj.yaw = r.number(o, at, "yaw_deg", 0.0, -360.0, 360.0) * kDeg;
    if (obj.kind == Object::Kind::kRock) {
      obj.size.x() = r.positive(o, at, "radius", 0.4, 1e4);
      obj.surface.material = r.material(o, at, "material", Material::kRock);
    } else {
      const YAML::Node s = o["size"];
      if (!s || !s.IsSequence() || s.size() != 3) r.fail(at + ".size", "expected [sx, sy, sz]");
      for (int i = 0; i < 3; ++i) {
        obj.size(i) = r.value(s[i], at + ".size[" + std::to_string(i) + "]", 0.0, 1e4);
        if (!(obj.size(i) > 0.0)) r.fail(at + ".size", "every side must be > 0");
      }
      obj.surface.material = r.material(o, at, "material", Material::kConcrete);
    }
    obj.surface.albedo = r.number(o, at, "albedo", 1.0, 0.0, 10.0);
    obj.movable = r.flag(o, at, "movable", false);
    if (o["base_z"]) {
      obj.on_ground = false;
      obj.base_z = r.number(o, at, "base_z", 0.0, -1e4, 1e4);
    }
    objects.push_back(obj);
  }
}

void readLighting(const Reader& r, const YAML::Node& n, Lighting& l) {
  if (!n) return;
  const std::string at = "lighting";
  r.keys(n, at,
         {"sun_azimuth_deg", "sun_elevation_deg", "sun", "ambient", "indoor", "exposure", "sky",
          "shadows"});
  const double az = r.number(n, at, "sun_azimuth_deg", 35.0, -360.0, 360.0) * kDeg;
  const double el = r.number(n, at, "sun_elevation_deg", 60.0, -90.0, 90.0) * kDeg;
  l.sun_direction_w =
      geometry::Vec3(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  l.sun = r.number(n, at, "sun", l.sun, 0.0, 100.0);
  l.ambient = r.number(n, at, "ambient", l.ambient, 0.0, 100.0);
  l.indoor = r.number(n, at, "indoor", l.indoor, 0.0, 100.0);
  l.exposure = r.positive(n, at, "exposure", l.exposure, 100.0);
  l.sky = r.number(n, at, "sky", l.sky, 0.0, 100.0);
  l.shadows = r.flag(n, at, "shadows", l.shadows);
}

void readRoute(const Reader& r, const YAML::Node& n, WorldSpec& spec) {
  r.keys(n, "route", {"waypoints"});
  const YAML::Node wps = n["waypoints"];
  if (!wps || !wps.IsSequence() || wps.size() < 2)
    r.fail("route.waypoints", "need 2 or more [x, y]");
  for (const auto& [w, at] : r.items(wps, "route.waypoints"))
    spec.route_waypoints.push_back(r.point(w, at));
  try {  // checked on loading, before any terrain or route sample is made
    Route(spec.route_waypoints, 1e9);
  } catch (const std::invalid_argument& e) {
    r.fail("route.waypoints", e.what());
  }
}

WorldSpec readWorld(const std::string& name) {
  if (name.rfind("generated:", 0) == 0) return generateWorld(parseGeneratedName(name));
  if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") return loadWorldFile(name);
  const std::string path = builtInWorldsDir() + "/" + name + ".yaml";
  if (!std::filesystem::exists(path))
    throw std::invalid_argument("unknown world '" + name + "': no file " + path +
                                " (use a built-in name, a .yaml path, or generated:<metres>)");
  return loadWorldFile(path);
}

}  // namespace

Material parseMaterial(const std::string& name, const std::string& where) {
  for (int i = 0; i < static_cast<int>(Material::kCount); ++i) {
    if (name == materialName(static_cast<Material>(i))) return static_cast<Material>(i);
  }
  throw std::invalid_argument(where + ": unknown material '" + quoteForError(name) +
                              "' (flat, gravel, soil, grass, concrete, wall, asphalt, rock)");
}

const char* materialName(Material m) {
  static const char* names[] = {"flat",     "gravel", "soil",    "grass",
                                "concrete", "wall",   "asphalt", "rock"};
  const int i = static_cast<int>(m);
  return i >= 0 && i < static_cast<int>(Material::kCount) ? names[i] : "unknown";
}

WorldSpec loadWorldFile(const std::string& path) {
  YAML::Node root;
  try {
    root = loadOneYamlDocument(readTextFile(path, "world", kMaxSettingsFileBytes));
  } catch (const TextFileError& e) {
    throw std::invalid_argument(e.what());
  } catch (const ExtraYamlDocument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": not valid YAML: " + e.what());
  }
  const Reader r(path);
  if (!root.IsMap() || !root["vtr_world"])
    r.fail("vtr_world", "missing (is this a vtr world file?)");
  WorldSpec spec;
  spec.source = path;
  try {
    r.keys(root, "",
           {"vtr_world", "name", "seed", "terrain", "zones", "objects", "lighting",
            "gravel_regions", "route"});
    spec.name = r.text(root, "name", std::filesystem::path(path).stem().string());
    spec.seed = static_cast<std::uint64_t>(r.number(root, "", "seed", 1, 0.0, 9e15));
    spec.terrain.seed = spec.seed;
    readTerrain(r, root["terrain"], spec.terrain);
    readZones(r, root["zones"], spec.zones);
    readObjects(r, root["objects"], spec.objects);
    readLighting(r, root["lighting"], spec.lighting);
    for (const auto& [g, at] : r.items(root["gravel_regions"], "gravel_regions")) {
      r.keys(g, at, {"min", "max"});
      spec.gravel_regions.push_back(
          {Material::kGravel, r.vec2(g, at, "min"), r.vec2(g, at, "max")});
    }
    readRoute(r, root["route"], spec);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return spec;
}

std::string builtInWorldsDir() {
  if (const char* dir = std::getenv("VTR_WORLDS_DIR")) return dir;
  return VTR_WORLDS_DIR;
}

WorldSpec loadWorld(const std::string& name) {
  WorldSpec spec = readWorld(name);
  requireClearRoute(World(spec));
  return spec;
}

}  // namespace vtr::sim
