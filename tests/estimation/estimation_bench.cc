#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "autonomy/estimation/eskf.h"
#include "autonomy/estimation/stereo_vo.h"
#include "core/random_stream.h"

namespace lander::estimation {
namespace {

// one IMU propagation of the 22-state filter (16 states and the 6 of the keyframe clone)
void BM_EkfImu(benchmark::State& state) {
  Eskf eskf{EskfOptions{}};
  eskf.Initialize(0.0, Eigen::Vector3d(0, 0, 10), Eigen::Vector3d::Zero(),
                  Eigen::Quaterniond::Identity());
  msgs::ImuSample imu;
  imu.specific_force_B = Eigen::Vector3d(0.1, -0.2, 9.81);
  imu.angular_rate_B = Eigen::Vector3d(0.01, 0.02, -0.01);
  for (auto _ : state) {
    imu.t += 0.005;
    eskf.Propagate(imu);
    benchmark::DoNotOptimize(eskf.covariance());
  }
}
BENCHMARK(BM_EkfImu)->Name("Estimation/EkfImu");

// one VO frame over textured ground 10 m below: ORB on the left view, guided matching to the
// keyframe, PnP; every frame tracks (keyframe points from the depth image, arg 0, or by the row
// search of the right view, arg 1, only when a frame becomes the keyframe)
void BM_StereoVo(benchmark::State& state) {
  msgs::StereoFrame a, b;
  a.intrinsics.width = 640;
  a.intrinsics.height = 480;
  a.intrinsics.fx = a.intrinsics.fy = 415.7;
  a.intrinsics.cx = 319.5;
  a.intrinsics.cy = 239.5;
  a.baseline = 0.12;
  // a random texture; the right view and the next frame are shifted copies (5 px disparity)
  cv::Mat noise(480, 700, CV_32F);
  RandomStream random(1, "bench");
  for (int r = 0; r < noise.rows; ++r) {
    for (int c = 0; c < noise.cols; ++c)
      noise.at<float>(r, c) = static_cast<float>(random.Gaussian());
  }
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  cv::Mat texture;
  noise.convertTo(texture, CV_8UC1);
  a.left = texture(cv::Rect(20, 0, 640, 480)).clone();
  a.right = texture(cv::Rect(25, 0, 640, 480)).clone();
  b = a;
  b.left = texture(cv::Rect(21, 0, 640, 480)).clone();
  b.right = texture(cv::Rect(26, 0, 640, 480)).clone();
  // the depth of a 5 px disparity
  a.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(a.intrinsics.fx * a.baseline / 5.0));
  b.depth = a.depth;
  StereoVoOptions options;
  options.point_source =
      state.range(0) == 0 ? VoPointSource::kDepthImage : VoPointSource::kRowSearch;
  StereoVo vo(options);
  vo.Track(a);
  int inliers = 0;
  for (auto _ : state) {
    const VoResult r = vo.Track(b);
    inliers = r.inliers;
  }
  state.counters["inliers"] = inliers;
}
BENCHMARK(BM_StereoVo)
    ->Name("Estimation/StereoVo/640x480")
    ->ArgName("row_search")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lander::estimation
