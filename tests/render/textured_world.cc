#include "tests/render/textured_world.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/random_stream.h"

namespace lander::render {
namespace {

constexpr int kTextureSize = 512;       // texels
constexpr double kTextureMetres = 4.0;  // one repetition covers this many metres

// value noise: random grids of 8..128 cells per side, upsampled smoothly and summed with equal
// weight, so features from ~3 cm to ~50 cm are all present; stretched to the full grey range
cv::Mat NoiseTexture(RandomStream& stream, const cv::Vec3d& tint) {
  cv::Mat sum = cv::Mat::zeros(kTextureSize, kTextureSize, CV_64F);
  for (int cells = 8; cells <= 128; cells *= 2) {
    cv::Mat grid(cells, cells, CV_64F);
    for (int r = 0; r < cells; ++r) {
      for (int c = 0; c < cells; ++c) grid.at<double>(r, c) = stream.Uniform();
    }
    cv::Mat up;
    cv::resize(grid, up, sum.size(), 0, 0, cv::INTER_CUBIC);
    sum += up;
  }
  cv::Mat grey;
  cv::normalize(sum, grey, 0, 255, cv::NORM_MINMAX, CV_8U);
  cv::equalizeHist(grey, grey);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  bgr.convertTo(bgr, CV_8UC3);
  std::vector<cv::Mat> channels;
  cv::split(bgr, channels);
  for (int i = 0; i < 3; ++i) channels[i].convertTo(channels[i], CV_8U, tint[i]);
  cv::merge(channels, bgr);
  return bgr;
}

std::string Png(const cv::Mat& image) {
  std::vector<uchar> bytes;
  cv::imencode(".png", image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

// three noise materials relief0..relief2 (grey, bluish, sandy) into the world's assets
std::string NoiseMaterials(RandomStream& stream, sim::WorldMjcf* world) {
  std::ostringstream assets;
  assets.precision(9);
  const cv::Vec3d tints[] = {{1.0, 1.0, 1.0}, {0.8, 0.9, 1.0}, {1.0, 0.85, 0.7}};
  for (int i = 0; i < 3; ++i) {
    const std::string file = "relief_noise" + std::to_string(i) + ".png";
    world->files[file] = Png(NoiseTexture(stream, tints[i]));
    assets << "\n    <texture name=\"relief" << i << "\" type=\"2d\" file=\"" << file << "\"/>"
           << "\n    <material name=\"relief" << i << "\" texture=\"relief" << i
           << "\" texuniform=\"true\" texrepeat=\"" << 1.0 / kTextureMetres << ' '
           << 1.0 / kTextureMetres << "\" specular=\"0\" shininess=\"0\" reflectance=\"0\"/>";
  }
  return assets.str();
}

constexpr char kSun[] =
    "\n    <light name=\"sun\" directional=\"true\" pos=\"0 0 50\" dir=\"0.3 0.2 -1\""
    " castshadow=\"false\"/>";

}  // namespace

sim::WorldMjcf TexturedReliefWorld(uint64_t seed) {
  RandomStream stream(seed, "render_test.texture");
  sim::WorldMjcf world;
  world.assets = NoiseMaterials(stream, &world);
  std::ostringstream body;
  body.precision(9);
  body << kSun
       << "\n    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" material=\"relief0\"/>";
  // boxes and ramps within the view from 10 m (about 11.5 m x 15.4 m of ground)
  for (int i = 0; i < 14; ++i) {
    const double x = -4.5 + 9.0 * stream.Uniform(), y = -6.0 + 12.0 * stream.Uniform();
    const double sx = 0.4 + 1.0 * stream.Uniform(), sy = 0.4 + 1.0 * stream.Uniform();
    const double height = 0.3 + 2.2 * stream.Uniform();
    const double yaw = M_PI * stream.Uniform();
    // every third piece is a ramp: tilted 10..30 deg about its own x axis
    const double tilt = i % 3 == 0 ? (10.0 + 20.0 * stream.Uniform()) * M_PI / 180.0 : 0.0;
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX());
    body << "\n    <geom name=\"relief" << i << "\" type=\"box\" pos=\"" << x << ' ' << y << ' '
         << 0.5 * height << "\" size=\"" << sx << ' ' << sy << ' ' << 0.5 * height << "\" quat=\""
         << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << "\" material=\"relief"
         << 1 + i % 2 << "\"/>";
  }
  world.worldbody = body.str();
  return world;
}

sim::WorldMjcf TexturedSlopeWorld(uint64_t seed, double slope) {
  RandomStream stream(seed, "render_test.texture");
  sim::WorldMjcf world;
  world.assets = NoiseMaterials(stream, &world);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(slope, Eigen::Vector3d::UnitY()));
  std::ostringstream body;
  body.precision(17);
  body << kSun << "\n    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" quat=\"" << q.w()
       << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << "\" material=\"relief0\"/>";
  world.worldbody = body.str();
  return world;
}

}  // namespace lander::render
