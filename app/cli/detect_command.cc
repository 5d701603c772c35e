#include "app/cli/detect_command.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/run/costmap_images.h"
#include "autonomy/perception/presets.h"
#include "autonomy/perception/site_pipeline.h"

namespace lander::cli {
namespace {

namespace perception = lander::perception;

struct DetectArguments {
  std::string depth;
  std::string intrinsics;
  std::string pose;
  std::string preset = "sim";
  std::string detector = "paper";
  double footprint = 0.5;
  std::string out;
};

// exactly n comma-separated finite numbers, nothing else
std::optional<std::vector<double>> ParseNumbers(const std::string& text, int n) {
  std::vector<double> values(static_cast<size_t>(n));
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      if (p == end || *p != ',') return std::nullopt;
      ++p;
    }
    const auto [next, error] = std::from_chars(p, end, values[i]);
    if (error != std::errc() || !std::isfinite(values[i])) return std::nullopt;
    p = next;
  }
  if (p != end) return std::nullopt;
  return values;
}

const CLI::Validator kIntrinsics(
    [](std::string& text) -> std::string {
      const auto k = ParseNumbers(text, 4);
      if (!k) return "expected fx,fy,cx,cy (four finite numbers), got '" + text + "'";
      if (!((*k)[0] > 0.0 && (*k)[1] > 0.0)) return "fx and fy must be > 0, got '" + text + "'";
      return "";
    },
    "FX,FY,CX,CY");

const CLI::Validator kPose(
    [](std::string& text) -> std::string {
      const auto p = ParseNumbers(text, 7);
      if (!p) return "expected x,y,z,qw,qx,qy,qz (seven finite numbers), got '" + text + "'";
      if (std::hypot(std::hypot((*p)[3], (*p)[4]), std::hypot((*p)[5], (*p)[6])) < 1e-9)
        return "the quaternion qw,qx,qy,qz must not be zero, got '" + text + "'";
      return "";
    },
    "X,Y,Z,QW,QX,QY,QZ");

const CLI::Validator kFinitePositive(
    [](std::string& text) -> std::string {
      const auto x = ParseNumbers(text, 1);
      return x && (*x)[0] > 0.0 ? "" : "expected a finite number > 0, got '" + text + "'";
    },
    "NUMBER > 0");

nlohmann::json SitesJson(const DetectArguments& args, const perception::FrameInput& in,
                         const perception::PipelineResult& result) {
  nlohmann::json out;
  out["detector"] = args.detector;
  out["preset"] = args.preset;
  out["status"] = perception::ToString(result.frame.status);
  out["message"] = result.frame.message;
  out["image"] = {in.depth.cols, in.depth.rows};
  out["footprint"] = in.footprint_radius;
  out["valid_pixels"] = result.frame.valid_pixels;
  out["candidate_pixels"] = result.frame.candidate_pixels;
  const Eigen::Isometry3d T_C_W = in.T_W_C.inverse();
  out["sites"] = nlohmann::json::array();
  for (const perception::LandingSite& s : result.clusters.sites) {
    // the pixel of the site itself in this frame (the snapped member or the centroid)
    const Eigen::Vector3d p_C = T_C_W * s.p_W;
    const double u = in.intrinsics.fx * p_C.x() / p_C.z() + in.intrinsics.cx;
    const double v = in.intrinsics.fy * p_C.y() / p_C.z() + in.intrinsics.cy;
    out["sites"].push_back({{"id", s.id},
                            {"world", {s.p_W.x(), s.p_W.y(), s.p_W.z()}},
                            {"pixel", {u, v}},
                            {"score", s.mean_score},
                            {"members", s.members},
                            {"slope_deg", s.slope_deg},
                            {"centroid", {s.centroid_W.x(), s.centroid_W.y(), s.centroid_W.z()}},
                            {"snapped", s.snapped}});
  }
  out["dense"] = nlohmann::json::array();
  for (const perception::DenseSite& d : result.frame.dense)
    out["dense"].push_back({{"world", {d.p_W.x(), d.p_W.y(), d.p_W.z()}},
                            {"pixel", {d.pixel.x, d.pixel.y}},
                            {"score", d.score},
                            {"slope_deg", d.slope_deg},
                            {"clearance", d.clearance}});
  out["timing_ms"] = nlohmann::json::object();
  out["cpu_ms"] = nlohmann::json::object();
  out["memory_mb"] = nlohmann::json::object();
  for (const perception::StageTime& s : result.timing.stages) {
    out["timing_ms"][s.name] = s.ms;
    out["cpu_ms"][s.name] = s.cpu_ms;
    out["memory_mb"][s.name] = static_cast<double>(s.bytes) / (1024.0 * 1024.0);
  }
  out["timing_ms"]["total"] = result.timing.TotalMs();
  return out;
}

// reads the depth image in metres, or says why not
std::optional<cv::Mat> ReadDepth(const std::string& path, std::string& error) {
  // OpenCV decodes EXR only when this is set before the first imread; respect a user's "0"
  setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0);
  cv::Mat raw;
  try {
    raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    error = "--depth " + path + ": cannot read the image: " + e.what();
    return std::nullopt;
  }
  if (raw.empty()) {
    error = "--depth " + path + ": cannot read the image (expected a PNG, TIFF or EXR)";
    return std::nullopt;
  }
  cv::Mat depth;
  if (raw.type() == CV_16UC1) {  // millimetres; 0 is the usual "no depth"
    raw.convertTo(depth, CV_32F, 1e-3);
    depth.setTo(std::numeric_limits<float>::quiet_NaN(), raw == 0);
  } else if (raw.type() == CV_32FC1) {  // metres
    depth = raw;
  } else {
    error = "--depth " + path + ": pixel type " + cv::typeToString(raw.type()) +
            " is not depth: expected a single-channel 16-bit PNG in mm or a 32-bit float TIFF/EXR "
            "in m";
    return std::nullopt;
  }
  return depth;
}

int RunDetect(const DetectArguments& args) {
  std::string error;
  const std::optional<cv::Mat> depth = ReadDepth(args.depth, error);
  if (!depth) {
    std::fprintf(stderr, "lander: %s\n", error.c_str());
    return 2;
  }
  perception::FrameInput in;
  in.depth = *depth;
  const std::vector<double> k = *ParseNumbers(args.intrinsics, 4);
  in.intrinsics.width = depth->cols;
  in.intrinsics.height = depth->rows;
  in.intrinsics.fx = k[0];
  in.intrinsics.fy = k[1];
  in.intrinsics.cx = k[2];
  in.intrinsics.cy = k[3];
  // default T_W_C: at the origin looking straight down, 180 deg about x
  in.T_W_C = Eigen::Isometry3d::Identity();
  in.T_W_C.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  if (!args.pose.empty()) {
    const std::vector<double> p = *ParseNumbers(args.pose, 7);
    in.T_W_C.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    in.T_W_C.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  }
  in.vehicle_p_W = in.T_W_C.translation();  // the vehicle is taken to be at the camera
  in.footprint_radius = args.footprint;

  perception::PerceptionOptions options = *perception::Preset(args.preset);
  options.detector = *perception::ParseDetectorKind(args.detector);
  options.paper.keep_layers = true;
  options.px4.keep_layers = true;
  // one image: the paper's single-frame list (the evidence over frames needs min_views views)
  options.sites.min_views = 1;
  options.sites.withdraw_unsafe = false;
  perception::SitePipeline pipeline(options);
  const perception::PipelineResult result = pipeline.Process(in);
  if (result.frame.status == perception::FrameStatus::kInvalidInput ||
      result.frame.status == perception::FrameStatus::kImageTooSmall) {
    std::fprintf(stderr, "lander: --depth %s: %s\n", args.depth.c_str(),
                 result.frame.message.c_str());
    return 2;
  }

  namespace fs = std::filesystem;
  const fs::path out(args.out);
  fs::create_directories(out);
  std::vector<std::string> written;
  auto write_png = [&](const std::string& name, const cv::Mat& image) {
    const fs::path file = out / (name + ".png");
    if (!cv::imwrite(file.string(), image))
      throw std::runtime_error("cannot write " + file.string());
    written.push_back(file.filename().string());
  };
  if (result.frame.status == perception::FrameStatus::kOk) {
    for (const perception::Layer& layer : result.frame.layers)
      write_png(layer.name, run::Colourise(layer.map, layer.image_aligned));
    if (!result.frame.candidate_mask.empty()) write_png("candidates", result.frame.candidate_mask);
    write_png("sites", run::DrawSites(in.depth, in, result));
  }
  // sites.json last, through a temporary name: a reader never sees half of it
  const fs::path json = out / "sites.json", partial = out / "sites.json.partial";
  {
    std::ofstream file(partial);
    file << SitesJson(args, in, result).dump(2) << "\n";
    if (!file) throw std::runtime_error("cannot write " + partial.string());
  }
  fs::rename(partial, json);
  written.push_back("sites.json");

  std::printf("%s", perception::FormatTimingTable(result.timing).c_str());
  if (result.frame.status == perception::FrameStatus::kNoValidDepth) {
    std::printf("lander detect: no valid depth in %s: no sites; wrote %s/sites.json\n",
                args.depth.c_str(), args.out.c_str());
    return 0;
  }
  std::printf(
      "lander detect (%s, %s): %zu landing sites from %zu dense sites (%d candidate pixels); "
      "wrote %zu files to %s\n",
      args.detector.c_str(), args.preset.c_str(), result.clusters.sites.size(),
      result.frame.dense.size(), result.frame.candidate_pixels, written.size(), args.out.c_str());
  return 0;
}

}  // namespace

Command AddDetectCommand(CLI::App& app) {
  auto args = std::make_shared<DetectArguments>();
  CLI::App* detect = app.add_subcommand(
      "detect",
      "run the landing-site detector on one depth image (16-bit PNG in mm, 32-bit float TIFF or "
      "EXR in m); writes the costmaps and decision map as colour PNGs, DIR/sites.png and "
      "DIR/sites.json (the single-frame list: one image cannot give detector.min_views views), "
      "and prints the per-stage timing");
  detect
      ->add_option("--depth", args->depth,
                   "depth image: 16-bit PNG (mm) or 32-bit float TIFF/EXR (m)")
      ->required()
      ->check(CLI::ExistingFile);
  detect->add_option("--intrinsics", args->intrinsics, "pinhole intrinsics fx,fy,cx,cy in pixels")
      ->required()
      ->check(kIntrinsics);
  detect
      ->add_option("--pose", args->pose,
                   "camera pose T_W_C x,y,z,qw,qx,qy,qz (OpenCV optical frame in the ENU world; "
                   "default: at the origin looking straight down)")
      ->check(kPose);
  detect->add_option("--preset", args->preset, "the paper's parameters: sim or real")
      ->check(CLI::IsMember({"sim", "real"}))
      ->capture_default_str();
  detect
      ->add_option("--detector", args->detector,
                   "paper (the paper's) or px4 (PX4 safe landing planner)")
      ->check(CLI::IsMember({"paper", "px4"}))
      ->capture_default_str();
  detect->add_option("--footprint", args->footprint, "the vehicle's radius in metres")
      ->check(kFinitePositive)
      ->capture_default_str();
  detect->add_option("--out", args->out, "output directory (created if missing)")->required();

  return {detect, [args]() -> int { return RunDetect(*args); }};
}

}  // namespace lander::cli
