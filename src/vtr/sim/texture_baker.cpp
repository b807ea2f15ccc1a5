#include "vtr/sim/texture_baker.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace vtr::sim {
namespace {

// One octave: a random grid of `cells` x `cells` values upsampled bicubically
// with wrap-around, so the result tiles seamlessly.
cv::Mat periodicOctave(int size, int cells, cv::RNG& rng) {
  constexpr int kTexelsPerCell = 8;
  if (cells * kTexelsPerCell < size) {
    // Smooth at this scale: make it small, then upsample linearly with wrap.
    const int small_size = cells * kTexelsPerCell;
    cv::Mat small = periodicOctave(small_size, cells, rng);
    cv::Mat padded;
    cv::copyMakeBorder(small, padded, 1, 1, 1, 1, cv::BORDER_WRAP);
    const int k = size / small_size;
    cv::Mat big;
    cv::resize(padded, big, cv::Size(padded.cols * k, padded.rows * k), 0, 0, cv::INTER_LINEAR);
    return big(cv::Rect(k, k, size, size)).clone();
  }
  cv::Mat grid(cells, cells, CV_32F);
  rng.fill(grid, cv::RNG::UNIFORM, -1.0, 1.0);
  if (cells >= size) return grid;
  constexpr int kPad = 2;
  cv::Mat padded;
  cv::copyMakeBorder(grid, padded, kPad, kPad, kPad, kPad, cv::BORDER_WRAP);
  const int k = size / cells;
  cv::Mat big;
  cv::resize(padded, big, cv::Size(padded.cols * k, padded.rows * k), 0, 0, cv::INTER_CUBIC);
  return big(cv::Rect(kPad * k, kPad * k, size, size)).clone();
}

// Draws `draw` at (x, y) and at its wrapped copies when it crosses a border.
template <typename Draw>
void drawWrapped(int size, cv::Point2f p, float reach, Draw draw) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const cv::Point2f q(p.x + dx * size, p.y + dy * size);
      if (q.x < -reach || q.y < -reach || q.x > size + reach || q.y > size + reach) continue;
      draw(q);
    }
  }
}

struct StoneStyle {
  int count;
  float min_radius;
  float max_radius;
  float min_gray;
  float max_gray;
};

// Scattered lit stones: a dark shadow offset, the stone body, a highlight.
void scatterStones(cv::Mat& img, const StoneStyle& style, cv::RNG& rng) {
  const int size = img.cols;
  for (int i = 0; i < style.count; ++i) {
    const cv::Point2f p(rng.uniform(0.f, float(size)), rng.uniform(0.f, float(size)));
    const float r = rng.uniform(style.min_radius, style.max_radius);
    const float aspect = rng.uniform(0.5f, 1.0f);
    const float angle = rng.uniform(0.f, 180.f);
    const float gray = rng.uniform(style.min_gray, style.max_gray);
    drawWrapped(size, p, 2 * r, [&](cv::Point2f q) {
      const cv::Size2f body(2 * r, 2 * r * aspect);
      cv::ellipse(img, cv::RotatedRect(q + cv::Point2f(0.3f * r, 0.35f * r), body, angle),
                  cv::Scalar(0.08), -1, cv::LINE_AA);
      cv::ellipse(img, cv::RotatedRect(q, body, angle), cv::Scalar(gray), -1, cv::LINE_AA);
      cv::ellipse(img, cv::RotatedRect(q - cv::Point2f(0.3f * r, 0.3f * r), body * 0.4f, angle),
                  cv::Scalar(std::min(1.f, gray + 0.18f)), -1, cv::LINE_AA);
    });
  }
}

// Random-walk polylines: cracks, blades of grass, scuffs.
void scatterStrokes(cv::Mat& img, int count, float length, int segments, float gray_lo,
                    float gray_hi, int thickness, cv::RNG& rng) {
  const int size = img.cols;
  for (int i = 0; i < count; ++i) {
    cv::Point2f p(rng.uniform(0.f, float(size)), rng.uniform(0.f, float(size)));
    float heading = rng.uniform(0.f, float(2 * CV_PI));
    const float gray = rng.uniform(gray_lo, gray_hi);
    for (int s = 0; s < segments; ++s) {
      heading += rng.gaussian(0.5);
      const cv::Point2f next = p + cv::Point2f(std::cos(heading), std::sin(heading)) * length;
      const cv::Point2f step = next - p;
      drawWrapped(size, p, length * 2, [&](cv::Point2f q) {
        cv::line(img, q, q + step, cv::Scalar(gray), thickness, cv::LINE_AA);
      });
      p = next;
    }
  }
}

// Large soft blobs (stains, patches of damp or dry ground), drawn and blurred
// at 1/8 resolution (they are smooth) and upsampled.
void scatterBlobs(cv::Mat& img, int count, float min_r, float max_r, float delta, cv::RNG& rng) {
  constexpr int kDown = 8;
  const int size = img.cols / kDown;
  cv::Mat layer = cv::Mat::zeros(size, size, CV_32F);
  for (int i = 0; i < count; ++i) {
    const cv::Point2f p(rng.uniform(0.f, float(size)), rng.uniform(0.f, float(size)));
    const float r = rng.uniform(min_r, max_r) / kDown;
    const float d = rng.uniform(-delta, delta);
    drawWrapped(size, p, r, [&](cv::Point2f q) {
      cv::circle(layer, q, std::max(1, static_cast<int>(r)), cv::Scalar(d), -1, cv::LINE_AA);
    });
  }
  const double sigma = std::max(1.0f, max_r * 0.3f / kDown);
  const int pad = std::min(size, static_cast<int>(std::ceil(3 * sigma)) + 1);
  cv::Mat padded;
  cv::copyMakeBorder(layer, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
  cv::GaussianBlur(padded, padded, cv::Size(0, 0), sigma);
  cv::Mat big;
  cv::resize(padded(cv::Rect(pad, pad, size, size)), big, img.size(), 0, 0, cv::INTER_LINEAR);
  img += big;
}

cv::Mat base(int size, float mean, float amplitude, int coarse, int fine, double persistence,
             cv::RNG& rng) {
  cv::Mat noise = fractalNoise(size, coarse, fine, persistence, rng);
  return mean + amplitude * noise;
}

cv::Mat bakeFloat(Material m, int n, cv::RNG& rng) {
  const float s = n / 2048.0f;  // detail sizes are tuned for 2048 texels over 8 m
  switch (m) {
    case Material::kFlat:
      return cv::Mat(n, n, CV_32F, cv::Scalar(1.0));
    case Material::kGravel: {
      cv::Mat img = base(n, 0.45f, 0.18f, 4, n / 2, 0.7, rng);
      scatterStones(img, {static_cast<int>(60000 * s * s), 1.5f * s, 6.f * s, 0.3f, 0.85f}, rng);
      scatterStones(img, {static_cast<int>(600 * s * s), 8.f * s, 20.f * s, 0.35f, 0.8f}, rng);
      return img;
    }
    case Material::kSoil: {
      cv::Mat img = base(n, 0.42f, 0.22f, 4, n / 2, 0.75, rng);
      scatterBlobs(img, 300, 20.f * s, 90.f * s, 0.15f, rng);
      scatterStones(img, {static_cast<int>(9000 * s * s), 2.f * s, 7.f * s, 0.2f, 0.75f}, rng);
      scatterStrokes(img, static_cast<int>(800 * s * s), 8.f * s, 6, 0.1f, 0.25f, 1, rng);
      return img;
    }
    case Material::kGrass: {
      cv::Mat img = base(n, 0.4f, 0.2f, 4, n / 2, 0.7, rng);
      scatterStrokes(img, static_cast<int>(50000 * s * s), 5.f * s, 3, 0.15f, 0.85f, 1, rng);
      scatterBlobs(img, 200, 30.f * s, 120.f * s, 0.15f, rng);
      scatterStones(img, {static_cast<int>(1500 * s * s), 2.f * s, 6.f * s, 0.5f, 0.9f}, rng);
      return img;
    }
    case Material::kConcrete: {
      cv::Mat img = base(n, 0.6f, 0.1f, 4, n / 2, 0.8, rng);
      scatterBlobs(img, 250, 20.f * s, 120.f * s, 0.2f, rng);
      scatterStones(img, {static_cast<int>(20000 * s * s), 1.f * s, 3.5f * s, 0.25f, 0.95f}, rng);
      scatterStrokes(img, static_cast<int>(300 * s * s), 14.f * s, 12, 0.15f, 0.3f, 2, rng);
      return img;
    }
    case Material::kWall: {
      cv::Mat img = base(n, 0.62f, 0.08f, 4, n / 4, 0.7, rng);
      scatterBlobs(img, 200, 30.f * s, 150.f * s, 0.25f, rng);
      scatterStrokes(img, static_cast<int>(2500 * s * s), 10.f * s, 6, 0.1f, 0.95f, 2, rng);
      scatterStones(img, {static_cast<int>(6000 * s * s), 2.f * s, 9.f * s, 0.1f, 0.95f}, rng);
      return img;
    }
    case Material::kAsphalt: {
      cv::Mat img = base(n, 0.3f, 0.1f, 4, n / 2, 0.8, rng);
      scatterStones(img, {static_cast<int>(40000 * s * s), 1.f * s, 3.f * s, 0.4f, 0.9f}, rng);
      scatterBlobs(img, 200, 25.f * s, 110.f * s, 0.12f, rng);
      scatterStrokes(img, static_cast<int>(300 * s * s), 16.f * s, 10, 0.05f, 0.12f, 3, rng);
      return img;
    }
    case Material::kRock:
    case Material::kCount:
      break;
  }
  cv::Mat img = base(n, 0.5f, 0.3f, 8, n / 2, 0.8, rng);
  scatterStrokes(img, static_cast<int>(1500 * s * s), 12.f * s, 8, 0.05f, 0.2f, 2, rng);
  scatterStones(img, {static_cast<int>(6000 * s * s), 2.f * s, 8.f * s, 0.3f, 0.95f}, rng);
  return img;
}

}  // namespace

cv::Mat fractalNoise(int size, int coarsest_cells, int finest_cells, double persistence,
                     cv::RNG& rng) {
  cv::Mat sum = cv::Mat::zeros(size, size, CV_32F);
  double amplitude = 1.0;
  double total = 0.0;
  for (int cells = coarsest_cells; cells <= finest_cells; cells *= 2) {
    sum += amplitude * periodicOctave(size, cells, rng);
    total += amplitude;
    amplitude *= persistence;
  }
  return sum / total;
}

cv::Mat bakeMaterialTexture(Material material, const TextureBakerConfig& config) {
  cv::RNG rng(config.seed * 1000003ULL + static_cast<std::uint64_t>(material));
  cv::Mat img = bakeFloat(material, config.size, rng);
  cv::Mat out;
  img.convertTo(out, CV_8U, 255.0);
  return out;
}

std::vector<cv::Mat> bakeAllMaterialTextures(const TextureBakerConfig& config) {
  static std::mutex mutex;
  static std::map<std::pair<int, std::uint64_t>, std::vector<cv::Mat>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& baked = cache[{config.size, config.seed}];
  if (baked.empty()) {
    baked.resize(static_cast<std::size_t>(Material::kCount));
    cv::parallel_for_(cv::Range(0, static_cast<int>(baked.size())), [&](const cv::Range& r) {
      for (int i = r.start; i < r.end; ++i)
        baked[i] = bakeMaterialTexture(static_cast<Material>(i), config);
    });
  }
  return baked;
}

}  // namespace vtr::sim
