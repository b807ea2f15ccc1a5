#include "vtr/io/rig_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <ostream>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/rig_reader.hpp"
#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

YAML::Node parse(const fs::path& file) { return loadYamlFile(file, "rig"); }

cv::Size imageSize(const RigReader& r, const std::string& group) {
  const cv::Size size(r.get<int>(group + ".width", "an integer"),
                      r.get<int>(group + ".height", "an integer"));
  if (size.width <= 0) r.fail(group + ".width", "must be > 0");
  if (size.height <= 0) r.fail(group + ".height", "must be > 0");
  return size;
}

camera::StereoRig rectifiedRig(const RigReader& r, const fs::path& file) {
  camera::StereoRig rig;
  const cv::Size size = imageSize(r, "image");
  rig.width = size.width;
  rig.height = size.height;
  rig.fx = r.positive("intrinsics.fx");
  rig.fy = r.positive("intrinsics.fy");
  rig.cx = r.get<double>("intrinsics.cx", "a number");
  rig.cy = r.get<double>("intrinsics.cy", "a number");
  rig.baseline = r.positive("baseline");
  checkRig(rig, file.string());
  return rig;
}

camera::RawCamera rawCamera(const RigReader& r, const std::string& side, geometry::Mat3* C) {
  const std::string g = "raw." + side;
  r.onlyKeys(g, {"intrinsics", "distortion", "C_rect_raw"});
  camera::RawCamera cam;
  cam.K = {r.positive(g + ".intrinsics.fx"),
           0.0,
           r.number(g + ".intrinsics.cx"),
           0.0,
           r.positive(g + ".intrinsics.fy"),
           r.number(g + ".intrinsics.cy"),
           0.0,
           0.0,
           1.0};
  cam.distortion = r.numbers(g + ".distortion", {0, 4, 5, 8, 12, 14});
  *C = r.rotation(g + ".C_rect_raw");
  return cam;
}

camera::RawStereo rawStereo(const RigReader& r, const camera::StereoRig& rig) {
  r.onlyKeys("raw", {"image", "left", "right", "T_r_l"});
  camera::RawStereo raw;
  raw.size = imageSize(r, "raw.image");
  raw.left = rawCamera(r, "left", &raw.C_lr_l);
  raw.right = rawCamera(r, "right", &raw.C_rr_r);
  raw.T_r_l = r.rigid("raw.T_r_l");
  if (auto err = camera::rectificationError(raw, rig)) r.fail("raw", *err);
  return raw;
}

FrameLayout frameLayout(const RigReader& r) {
  if (!r.has("frames")) return FrameLayout::kSeparate;
  const auto name = r.get<std::string>("frames", "a string");
  if (name == "separate") return FrameLayout::kSeparate;
  if (name == "side-by-side") return FrameLayout::kSideBySide;
  r.fail("frames", "must be 'separate' or 'side-by-side', got '" + name + "'");
}

/// The shortest text that reads back as exactly `v` (0.24, not 0.23999999999999999).
std::string num(double v) {
  if (v == 0.0) v = 0.0;  // -0 as 0
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), v).ptr;
  return std::string(text, end);
}

void writeMatrix(std::ostream& out, const double* values, int count) {
  out << "[";
  for (int i = 0; i < count; ++i) out << (i ? ", " : "") << num(values[i]);
  out << "]";
}

void writeRawCamera(std::ostream& out, const char* side, const camera::RawCamera& cam,
                    const geometry::Mat3& C) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> C_rows = C;
  out << "  " << side << ":\n"
      << "    intrinsics: {fx: " << num(cam.K(0, 0)) << ", fy: " << num(cam.K(1, 1))
      << ", cx: " << num(cam.K(0, 2)) << ", cy: " << num(cam.K(1, 2)) << "}\n    distortion: ";
  writeMatrix(out, cam.distortion.data(), static_cast<int>(cam.distortion.size()));
  out << "\n    C_rect_raw: ";
  writeMatrix(out, C_rows.data(), 9);
  out << "\n";
}

void writeRaw(std::ostream& out, const camera::RawStereo& raw) {
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> T = raw.T_r_l.matrix();
  out << "# The cameras as calibrated: the images on disk are raw, readers rectify them.\n"
      << "raw:\n  image: {width: " << raw.size.width << ", height: " << raw.size.height << "}\n";
  writeRawCamera(out, "left", raw.left, raw.C_lr_l);
  writeRawCamera(out, "right", raw.right, raw.C_rr_r);
  out << "  T_r_l: ";
  writeMatrix(out, T.data(), 16);
  out << "\n";
}

}  // namespace

cv::Size RigFile::storedImageSize() const {
  return raw ? raw->size : cv::Size(rig.width, rig.height);
}

RigFile readRigFile(const fs::path& file) {
  const YAML::Node root = parse(file);
  const RigReader r(file, root);
  if (!root.IsMap()) r.fail("vtr_stereo_rig", "missing (file is not a YAML map)");
  const int version = r.get<int>("vtr_stereo_rig", "an integer format version");
  if (version != 1) r.fail("vtr_stereo_rig", "unsupported version " + std::to_string(version));
  RigFile out;
  out.rig = rectifiedRig(r, file);
  if (r.has("T_v_c")) out.T_v_c = r.rigid("T_v_c");
  if (r.has("raw")) out.raw = rawStereo(r, out.rig);
  out.frames = frameLayout(r);
  return out;
}

camera::StereoRig loadRigFile(const fs::path& file, std::optional<geometry::Transform>* T_v_c_out) {
  RigFile rig_file = readRigFile(file);
  if (T_v_c_out) *T_v_c_out = rig_file.T_v_c;
  return rig_file.rig;
}

void writeRigFile(const fs::path& file, const RigFile& f) {
  checkRig(f.rig, file.string());
  if (f.raw) {
    if (auto err = camera::rectificationError(*f.raw, f.rig)) {
      throw DatasetError(file.string() + ": raw calibration does not fit the rig: " + *err);
    }
  }
  std::ofstream out(file);
  if (!out) throw DatasetError(file.string() + ": cannot open for writing");
  const camera::StereoRig& rig = f.rig;
  out << "vtr_stereo_rig: 1\n"
      << "image: {width: " << rig.width << ", height: " << rig.height << "}\n"
      << "intrinsics: {fx: " << num(rig.fx) << ", fy: " << num(rig.fy) << ", cx: " << num(rig.cx)
      << ", cy: " << num(rig.cy) << "}\n"
      << "baseline: " << num(rig.baseline) << "\n";
  if (f.T_v_c) {
    const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> T = f.T_v_c->matrix();
    out << "T_v_c: ";
    writeMatrix(out, T.data(), 16);
    out << "\n";
  }
  if (f.raw) writeRaw(out, *f.raw);
  if (f.frames == FrameLayout::kSideBySide) out << "frames: side-by-side\n";
  if (!out) throw DatasetError(file.string() + ": write failed");
}

void saveRigFile(const fs::path& file, const camera::StereoRig& rig,
                 const std::optional<geometry::Transform>& T_v_c) {
  writeRigFile(file, RigFile(rig, T_v_c));
}

}  // namespace vtr::io
