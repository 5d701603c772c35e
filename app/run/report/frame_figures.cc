#include "app/run/report/frame_figures.h"

#include <atomic>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "app/run/costmap_images.h"
#include "render/depth_image_io.h"

namespace lander::run {
namespace {

// fast zlib level: the page's images are a few hundred kB either way, the time is not
constexpr int kPngCompression = 1;

// the images encoded on OpenCV's threads: each is a function of its own pixels alone, so the
// bytes do not depend on the threads
void EncodeAll(const std::vector<cv::Mat>& images, std::vector<FrameImage>* out) {
  std::vector<std::string> bytes(images.size());
  std::atomic<bool> failed = false;
  cv::parallel_for_(cv::Range(0, static_cast<int>(images.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      std::vector<uchar> png;
      if (images[i].empty() ||
          !cv::imencode(".png", images[i], png, {cv::IMWRITE_PNG_COMPRESSION, kPngCompression})) {
        failed = true;
        continue;
      }
      bytes[i].assign(png.begin(), png.end());
    }
  });
  if (failed) throw std::runtime_error("encoding a frame image for the episode page");
  for (size_t i = 0; i < images.size(); ++i) (*out)[i].png = std::move(bytes[i]);
}

// the paper's names for the detector's layers (section III-B, figure 5)
std::string Caption(const std::string& layer) {
  static const std::map<std::string, std::string> kCaptions = {
      {"depth", "depth the detector saw"},
      {"smoothed_depth", "depth averaged over the surface scale"},
      {"depth_accuracy", "depth accuracy cost"},
      {"flatness", "flatness cost"},
      {"edges", "edges and steps"},
      {"steepness", "steepness cost"},
      {"energy", "energy score"},
      {"decision", "final decision map"},
      {"mean_z", "PX4 baseline: mean height per cell"},
      {"std_dev", "PX4 baseline: height deviation per cell"},
  };
  const auto it = kCaptions.find(layer);
  return it != kCaptions.end() ? it->second : layer;
}

}  // namespace

std::vector<FrameImage> FrameImages(const onboard::ChoosingFrame& frame,
                                    const onboard::Onboard& onboard,
                                    const render::StereoRigOptions& depth) {
  std::vector<FrameImage> images;
  std::vector<cv::Mat> pictures;
  auto add = [&](const std::string& name, const std::string& caption, cv::Mat picture) {
    images.push_back({name, caption, ""});
    pictures.push_back(std::move(picture));
  };
  if (!frame.left.empty()) add("left", "left camera image", frame.left);
  add("depth", "depth (red near, blue far)",
      render::ColourMapDepth(frame.depth, depth.d_min, depth.d_max));
  for (const perception::Layer& layer : frame.result.frame.layers) {
    // the raw depth is shown above in metres' colours
    if (layer.name == "depth") continue;
    add(layer.name, Caption(layer.name), Colourise(layer.map, layer.image_aligned));
  }
  perception::FrameInput in;
  in.depth = frame.depth;
  in.intrinsics = frame.intrinsics;
  in.T_W_C = frame.T_W_C;
  in.footprint_radius = onboard.options().footprint_radius;
  add("sites", "dense candidates (dots) and the frame's sites with their ids",
      DrawSites(frame.depth, in, frame.result));
  EncodeAll(pictures, &images);
  return images;
}

}  // namespace lander::run
