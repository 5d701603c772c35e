#include "worlds/textures.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/random_stream.h"
#include "worlds/materials.h"

namespace lander::worlds {
namespace {

// one tileable octave: cells x cells random values, cubic-interpolated to size x size with
// wrap-around borders so the texture repeats without seams. cells_y may differ (streaks)
cv::Mat Octave(RandomStream& rng, int size, int cells_x, int cells_y) {
  cv::Mat grid(cells_y, cells_x, CV_32F);
  for (int r = 0; r < cells_y; ++r) {
    for (int c = 0; c < cells_x; ++c) grid.at<float>(r, c) = static_cast<float>(rng.Uniform());
  }
  if (cells_x == size && cells_y == size) return grid;
  const int pad = 3;
  cv::Mat padded;
  cv::copyMakeBorder(grid, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
  const int width = static_cast<int>(std::ceil((cells_x + 2.0 * pad) * size / cells_x));
  const int height = static_cast<int>(std::ceil((cells_y + 2.0 * pad) * size / cells_y));
  cv::Mat big;
  cv::resize(padded, big, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
  return big(cv::Rect(pad * size / cells_x, pad * size / cells_y, size, size)).clone();
}

cv::Mat Noise(RandomStream& rng, int size, std::initializer_list<std::pair<int, float>> bands) {
  cv::Mat sum = cv::Mat::zeros(size, size, CV_32F);
  for (const auto& [texels, weight] : bands) {
    const int cells = std::max(1, size / texels);
    sum += weight * Octave(rng, size, cells, cells);
  }
  return sum;
}

// stretches to [low, 1]: dark enough for contrast, never black (the material tints it)
cv::Mat Stretch(const cv::Mat& m, float low) {
  double lo, hi;
  cv::minMaxLoc(m, &lo, &hi);
  cv::Mat out;
  m.convertTo(out, CV_32F, (1.0 - low) / std::max(1e-9, hi - lo),
              low - lo * (1.0 - low) / std::max(1e-9, hi - lo));
  return out;
}

}  // namespace

std::string NoiseTexturePng(uint64_t seed, const std::string& name, TextureStyle style, int size) {
  RandomStream rng(seed, "worlds/texture/" + name);
  cv::Mat v;
  switch (style) {
    case TextureStyle::kGrain:
      v = Noise(rng, size,
                {{1, 0.10f}, {3, 0.35f}, {6, 0.30f}, {12, 0.2f}, {32, 0.12f}, {64, 0.08f}});
      break;
    case TextureStyle::kSpeckle: {
      v = Noise(rng, size, {{1, 0.10f}, {3, 0.25f}, {6, 0.25f}, {16, 0.15f}, {64, 0.08f}});
      // pebbles: bright and dark blobs where a fine band crosses a threshold
      cv::Mat pebbles = Noise(rng, size, {{4, 1.0f}});
      cv::Mat bright, dark;
      cv::threshold(pebbles, bright, 0.72, 0.35, cv::THRESH_BINARY);
      cv::threshold(pebbles, dark, 0.28, 0.35, cv::THRESH_BINARY_INV);
      v += bright - dark;
      break;
    }
    case TextureStyle::kBlotch: {
      v = Noise(rng, size, {{2, 0.15f}, {5, 0.35f}, {10, 0.35f}, {24, 0.15f}});
      cv::Mat leaves;
      cv::threshold(v, leaves, 0.5, 0.3, cv::THRESH_BINARY);
      v += leaves;
      break;
    }
  }
  cv::Mat grey;
  Stretch(v, 0.22f).convertTo(grey, CV_8U, 255.0);
  std::vector<uchar> png;
  if (!cv::imencode(".png", grey, png)) throw std::runtime_error("cannot encode texture " + name);
  return std::string(png.begin(), png.end());
}

void AddStandardMaterials(Scene& scene, uint64_t seed, int texture_size, double texture_period) {
  namespace m = materials;
  scene.texture_period = texture_period;
  const std::pair<const char*, TextureStyle> textures[] = {{"grain", TextureStyle::kGrain},
                                                           {"speckle", TextureStyle::kSpeckle},
                                                           {"blotch", TextureStyle::kBlotch}};
  for (const auto& [name, style] : textures) {
    const std::string file = std::string("tex_") + name + ".png";
    scene.files[file] = NoiseTexturePng(seed, name, style, texture_size);
    scene.textures.push_back({std::string("tex_") + name, file});
  }
  const struct {
    const char* name;
    const char* texture;
    Eigen::Vector4d rgba;
  } table[] = {
      {m::kGround, "tex_speckle", {0.56, 0.51, 0.44, 1}},
      {m::kConcrete, "tex_grain", {0.74, 0.73, 0.70, 1}},
      {m::kSlab, "tex_grain", {0.68, 0.68, 0.66, 1}},
      {m::kBrick, "tex_grain", {0.66, 0.40, 0.31, 1}},
      {m::kRubble, "tex_speckle", {0.66, 0.63, 0.59, 1}},
      {m::kAsphalt, "tex_speckle", {0.36, 0.36, 0.37, 1}},
      {m::kRubber, "tex_grain", {0.22, 0.22, 0.23, 1}},
      {m::kBark, "tex_grain", {0.45, 0.34, 0.25, 1}},
      {m::kFoliage, "tex_blotch", {0.34, 0.50, 0.24, 1}},
      {m::kPole, "tex_grain", {0.60, 0.60, 0.62, 1}},
      {m::kImported, "tex_grain", {0.70, 0.66, 0.60, 1}},
      {m::kCarPaints[0], "tex_speckle", {0.70, 0.22, 0.18, 1}},
      {m::kCarPaints[1], "tex_speckle", {0.22, 0.34, 0.62, 1}},
      {m::kCarPaints[2], "tex_speckle", {0.86, 0.86, 0.84, 1}},
      {m::kCarPaints[3], "tex_speckle", {0.50, 0.51, 0.53, 1}},
      {m::kCarPaints[4], "tex_speckle", {0.28, 0.50, 0.33, 1}},
  };
  for (const auto& row : table) scene.materials.push_back({row.name, row.texture, row.rgba});
}

}  // namespace lander::worlds
