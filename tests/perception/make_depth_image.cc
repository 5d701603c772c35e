// writes the depth images the `lander detect` test feeds it: make_depth_image KIND FILE
//   plane16  16-bit PNG (mm): a level plane 10 m below a 320x240 camera, with a 0.5 m box
//   planef   the same in 32-bit float metres (TIFF or EXR, by FILE's extension)
//   nan      32-bit float, all NaN
//   gray8    8-bit single channel (not depth)
//   rgb      8-bit three channels (not depth)
//   rubble   32-bit float metres, 640x480 (fx = fy = 415.69): the benchmark's scene from 10 m
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "tests/support/camera_poses.h"
#include "tests/support/ray_caster.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_depth_image plane16|planef|nan|gray8|rgb FILE\n");
    return 2;
  }
  setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0);
  namespace t = lander::test_support;
  const std::string kind = argv[1];
  const auto k = lander::msgs::CameraIntrinsics::FromFovy(
      320, 240, 60.0);  // fx = fy = 207.85, cx = 159.5, cy = 119.5
  t::Scene scene{{t::Plane{}}, {t::Box{{1.0, 0.5, 0.0}, {1.5, 1.0, 0.5}}}, {}};
  const cv::Mat metres = t::RenderDepth(scene, k, t::LookingDown({0, 0, 10}));
  cv::Mat image;
  if (kind == "plane16") {
    metres.convertTo(image, CV_16U, 1000.0);
  } else if (kind == "planef") {
    image = metres;
  } else if (kind == "nan") {
    image = cv::Mat(240, 320, CV_32F, cv::Scalar(std::nan("")));
  } else if (kind == "gray8") {
    image = cv::Mat(240, 320, CV_8U, cv::Scalar(100));
  } else if (kind == "rubble") {
    t::Scene world{{t::Plane{}}, {}, t::RandomColumns({-7.5, -5.5}, 30, 55, 0.2, 0.6, 11)};
    world.boxes = {{{1.0, -4.0, 0.0}, {5.0, 0.0, 2.0}},
                   {{2.0, 2.0, 0.0}, {2.5, 2.5, 0.5}},
                   {{-1.0, 3.0, 0.0}, {-0.2, 3.6, 0.8}}};
    image = t::RenderDepth(world, lander::msgs::CameraIntrinsics::FromFovy(640, 480, 60.0),
                           t::LookingDown({0, 0, 10}, 3.0));
  } else if (kind == "rgb") {
    image = cv::Mat(240, 320, CV_8UC3, cv::Scalar(100, 50, 20));
  } else {
    std::fprintf(stderr, "make_depth_image: unknown kind %s\n", kind.c_str());
    return 2;
  }
  if (!cv::imwrite(argv[2], image)) {
    std::fprintf(stderr, "make_depth_image: cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
