#include "vtr/sim/world_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "vtr/sim/route_generator.hpp"

namespace vtr::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(path_ + ": " + key + ": " + what);
  }
  double number(const YAML::Node& n, const std::string& key, double fallback) const {
    const YAML::Node v = n[key];
    if (!v) return fallback;
    try {
      return v.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number");
    }
  }
  Vec2 vec2(const YAML::Node& n, const std::string& key) const {
    const YAML::Node v = n[key];
    if (!v || !v.IsSequence() || v.size() != 2) fail(key, "expected [x, y]");
    try {
      return Vec2(v[0].as<double>(), v[1].as<double>());
    } catch (const YAML::Exception&) {
      fail(key, "expected two numbers");
    }
  }
  bool flag(const YAML::Node& n, const std::string& key, bool fallback) const {
    const YAML::Node v = n[key];
    if (!v) return fallback;
    try {
      return v.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key, const std::string& fallback) const {
    const YAML::Node v = n[key];
    return v ? v.as<std::string>() : fallback;
  }
  Material material(const YAML::Node& n, const std::string& key, Material fallback) const {
    const YAML::Node v = n[key];
    return v ? parseMaterial(v.as<std::string>(), path_ + ": " + key) : fallback;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void readTerrain(const Reader& r, const YAML::Node& n, TerrainConfig& t) {
  if (!n) return;
  t.base_height = r.number(n, "base_height", t.base_height);
  t.roughness = r.number(n, "roughness", t.roughness);
  t.roughness_wavelength = r.number(n, "roughness_wavelength", t.roughness_wavelength);
  t.default_material = r.material(n, "default_material", t.default_material);
  for (const YAML::Node& h : n["hills"]) {
    t.hills.push_back({r.vec2(h, "centre"), r.number(h, "height", 1.0), r.number(h, "sigma", 3.0)});
    if (t.hills.back().sigma <= 0) r.fail("terrain.hills.sigma", "must be > 0");
  }
  for (const YAML::Node& m : n["mesas"]) {
    Mesa mesa;
    mesa.centre = r.vec2(m, "centre");
    mesa.yaw = r.number(m, "yaw_deg", 0.0) * kDeg;
    mesa.length = r.number(m, "length", mesa.length);
    mesa.width = r.number(m, "width", mesa.width);
    mesa.height = r.number(m, "height", mesa.height);
    const double ramp = r.number(m, "ramp", 2.0);
    mesa.ramp_front = r.number(m, "ramp_front", ramp);
    mesa.ramp_back = r.number(m, "ramp_back", ramp);
    mesa.ramp_left = r.number(m, "ramp_left", ramp);
    mesa.ramp_right = r.number(m, "ramp_right", ramp);
    t.mesas.push_back(mesa);
  }
  for (const YAML::Node& d : n["ditches"]) {
    t.ditches.push_back(
        {r.vec2(d, "from"), r.vec2(d, "to"), r.number(d, "depth", 0.3), r.number(d, "width", 1.0)});
  }
  for (const YAML::Node& m : n["materials"]) {
    t.materials.push_back(
        {r.material(m, "material", Material::kSoil), r.vec2(m, "min"), r.vec2(m, "max")});
  }
}

Door::Side parseSide(const Reader& r, const std::string& s) {
  if (s == "x_min") return Door::Side::kXMin;
  if (s == "x_max") return Door::Side::kXMax;
  if (s == "y_min") return Door::Side::kYMin;
  if (s == "y_max") return Door::Side::kYMax;
  r.fail("zones.doors.side", "'" + s + "' is not one of x_min, x_max, y_min, y_max");
}

void readZones(const Reader& r, const YAML::Node& n, std::vector<Zone>& zones) {
  for (const YAML::Node& z : n) {
    Zone zone;
    zone.name = r.text(z, "name", "zone");
    zone.indoor = z["indoor"] ? z["indoor"].as<bool>() : false;
    zone.min = r.vec2(z, "min");
    zone.max = r.vec2(z, "max");
    if (zone.max.x() <= zone.min.x() || zone.max.y() <= zone.min.y())
      r.fail("zones." + zone.name, "max must exceed min");
    zone.roof_height = r.number(z, "roof", zone.roof_height);
    zone.floor_height = r.number(z, "floor", zone.floor_height);
    zone.walls = z["walls"] ? z["walls"].as<bool>() : true;
    for (const YAML::Node& d : z["doors"]) {
      zone.doors.push_back({parseSide(r, r.text(d, "side", "x_max")), r.number(d, "at", 0.0),
                            r.number(d, "width", 2.0), r.number(d, "height", 2.5)});
    }
    zones.push_back(zone);
  }
}

void readObjects(const Reader& r, const YAML::Node& n, std::vector<Object>& objects) {
  for (const YAML::Node& o : n) {
    Object obj;
    const std::string type = r.text(o, "type", "box");
    if (type != "box" && type != "rock")
      r.fail("objects.type", "'" + type + "' is not box or rock");
    obj.kind = type == "rock" ? Object::Kind::kRock : Object::Kind::kBox;
    obj.centre = r.vec2(o, "centre");
    obj.yaw = r.number(o, "yaw_deg", 0.0) * kDeg;
    if (obj.kind == Object::Kind::kRock) {
      obj.size.x() = r.number(o, "radius", 0.4);
      obj.surface.material = r.material(o, "material", Material::kRock);
    } else {
      const YAML::Node s = o["size"];
      if (!s || !s.IsSequence() || s.size() != 3) r.fail("objects.size", "expected [sx, sy, sz]");
      obj.size = geometry::Vec3(s[0].as<double>(), s[1].as<double>(), s[2].as<double>());
      obj.surface.material = r.material(o, "material", Material::kConcrete);
    }
    obj.surface.albedo = r.number(o, "albedo", 1.0);
    obj.movable = o["movable"] ? o["movable"].as<bool>() : false;
    if (o["base_z"]) {
      obj.on_ground = false;
      obj.base_z = r.number(o, "base_z", 0.0);
    }
    objects.push_back(obj);
  }
}

void readLighting(const Reader& r, const YAML::Node& n, Lighting& l) {
  if (!n) return;
  const double az = r.number(n, "sun_azimuth_deg", 35.0) * kDeg;
  const double el = r.number(n, "sun_elevation_deg", 60.0) * kDeg;
  l.sun_direction_w =
      geometry::Vec3(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  l.sun = r.number(n, "sun", l.sun);
  l.ambient = r.number(n, "ambient", l.ambient);
  l.indoor = r.number(n, "indoor", l.indoor);
  l.exposure = r.number(n, "exposure", l.exposure);
  l.sky = r.number(n, "sky", l.sky);
  l.shadows = r.flag(n, "shadows", l.shadows);
}

}  // namespace

Material parseMaterial(const std::string& name, const std::string& where) {
  for (int i = 0; i < static_cast<int>(Material::kCount); ++i) {
    if (name == materialName(static_cast<Material>(i))) return static_cast<Material>(i);
  }
  throw std::invalid_argument(where + ": unknown material '" + name +
                              "' (flat, gravel, soil, grass, concrete, wall, asphalt, rock)");
}

const char* materialName(Material m) {
  static const char* names[] = {"flat",     "gravel", "soil",    "grass",
                                "concrete", "wall",   "asphalt", "rock"};
  const int i = static_cast<int>(m);
  return i >= 0 && i < static_cast<int>(Material::kCount) ? names[i] : "unknown";
}

WorldSpec loadWorldFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::invalid_argument(path + ": world file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": not valid YAML: " + e.what());
  }
  const Reader r(path);
  if (!root["vtr_world"]) r.fail("vtr_world", "missing (is this a vtr world file?)");
  WorldSpec spec;
  spec.source = path;
  spec.name = r.text(root, "name", std::filesystem::path(path).stem().string());
  spec.seed = static_cast<std::uint64_t>(r.number(root, "seed", 1));
  spec.terrain.seed = spec.seed;
  try {
    readTerrain(r, root["terrain"], spec.terrain);
    readZones(r, root["zones"], spec.zones);
    readObjects(r, root["objects"], spec.objects);
    readLighting(r, root["lighting"], spec.lighting);
    for (const YAML::Node& g : root["gravel_regions"]) {
      spec.gravel_regions.push_back({Material::kGravel, r.vec2(g, "min"), r.vec2(g, "max")});
    }
    const YAML::Node wps = root["route"]["waypoints"];
    if (!wps || !wps.IsSequence() || wps.size() < 2)
      r.fail("route.waypoints", "need 2 or more [x, y]");
    for (const YAML::Node& w : wps)
      spec.route_waypoints.emplace_back(w[0].as<double>(), w[1].as<double>());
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
  if (name.rfind("generated:", 0) == 0) return generateWorld(parseGeneratedName(name));
  if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") return loadWorldFile(name);
  const std::string path = builtInWorldsDir() + "/" + name + ".yaml";
  if (!std::filesystem::exists(path))
    throw std::invalid_argument("unknown world '" + name + "': no file " + path +
                                " (use a built-in name, a .yaml path, or generated:<metres>)");
  return loadWorldFile(path);
}

}  // namespace vtr::sim
