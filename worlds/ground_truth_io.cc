#include "worlds/ground_truth_io.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "worlds/world_document.h"

namespace lander::worlds {
namespace {

void WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": cannot write the image: " + e.what());
  }
  if (!ok) throw std::runtime_error(path.string() + ": cannot write the image");
}

// bgr outline colour of a kind on the preview
cv::Scalar KindColour(StructureKind kind) {
  switch (kind) {
    case StructureKind::kBuilding:
      return {255, 255, 255};
    case StructureKind::kPile:
      return {255, 0, 255};
    case StructureKind::kCar:
      return {255, 255, 0};
    case StructureKind::kWall:
      return {0, 255, 255};
    case StructureKind::kTree:
      return {0, 200, 0};
    case StructureKind::kPole:
      return {160, 160, 160};
  }
  return {255, 255, 255};
}

// each structure's footprint outlined in its kind's colour, its id at its centre
void DrawStructures(const GroundTruth& gt, cv::Mat& image) {
  const MapFrame& f = gt.frame();
  auto pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround((p.x() - f.x_min) / f.cell)),
                     static_cast<int>(std::lround((f.y_max - p.y()) / f.cell)));
  };
  for (const Structure& s : gt.structures()) {
    std::vector<cv::Point> outline;
    for (const Eigen::Vector2d& p : s.footprint) outline.push_back(pixel(p));
    if (outline.empty()) continue;
    cv::polylines(image, outline, true, KindColour(s.kind), 2, cv::LINE_AA);
  }
  for (const Structure& s : gt.structures()) {
    const std::string id = std::to_string(s.id);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(id, cv::FONT_HERSHEY_SIMPLEX, 0.6, 2, &baseline);
    const cv::Point at = pixel(s.centre) + cv::Point(-size.width / 2, size.height / 2);
    cv::putText(image, id, at, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 4, cv::LINE_AA);
    cv::putText(image, id, at, cv::FONT_HERSHEY_SIMPLEX, 0.6, KindColour(s.kind), 2, cv::LINE_AA);
  }
}

nlohmann::ordered_json Point(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

}  // namespace

nlohmann::ordered_json StructuresJson(const std::vector<Structure>& structures) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Structure& s : structures) {
    nlohmann::ordered_json footprint = nlohmann::ordered_json::array();
    for (const Eigen::Vector2d& p : s.footprint) footprint.push_back(Point(p));
    list.push_back({{"id", s.id},
                    {"kind", ToString(s.kind)},
                    {"name", s.name},
                    {"footprint", footprint},
                    {"top_height", s.top_height},
                    {"ground_height", s.ground_height},
                    {"height_above_ground", s.top_height - s.ground_height},
                    {"centre", Point(s.centre)},
                    {"radius", s.radius}});
  }
  return {{"frame", "W (ENU, metres)"},
          {"footprint_is", "convex hull of the structure seen from above, counter-clockwise [x, y]"},
          {"top_height_is", "z of its highest point"},
          {"ground_height_is", "z of the street round it (median of the bare ground 0.5 m to 2 m outside)"},
          {"centre_radius_is", "the smallest circle enclosing the footprint"},
          {"structures", list}};
}

cv::Mat PreviewImage(const GroundTruth& gt) {
  const cv::Mat& z = gt.height();
  const cv::Mat finite = (z == z);
  double lo = 0, hi = 1;
  cv::minMaxLoc(z, &lo, &hi, nullptr, nullptr, finite);
  cv::Mat grey;
  z.convertTo(grey, CV_8U, 255.0 / std::max(1e-6, hi - lo), -lo * 255.0 / std::max(1e-6, hi - lo));
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);

  // lambertian shading of the surface normal under a light from the north-west, 45 deg up
  cv::Mat filled = z.clone();
  filled.setTo(static_cast<float>(lo), ~finite);
  cv::Mat gx, gy;
  const double scale = 1.0 / (8.0 * gt.frame().cell);  // sobel sums 8 cells' worth of difference
  cv::Sobel(filled, gx, CV_32F, 1, 0, 3, scale);
  cv::Sobel(filled, gy, CV_32F, 0, 1, 3, -scale);  // rows run south: flip to d/dy
  const cv::Vec3f light = cv::normalize(cv::Vec3f(-1, 1, 1.41f));
  cv::Mat shade(z.size(), CV_32F);
  for (int r = 0; r < z.rows; ++r) {
    for (int c = 0; c < z.cols; ++c) {
      const cv::Vec3f n = cv::normalize(cv::Vec3f(-gx.at<float>(r, c), -gy.at<float>(r, c), 1));
      shade.at<float>(r, c) = 0.35f + 0.65f * std::max(0.0f, n.dot(light));
    }
  }
  const cv::Mat& safe = gt.safety().safe;
  cv::Mat out(z.size(), CV_8UC3);
  for (int r = 0; r < z.rows; ++r) {
    for (int c = 0; c < z.cols; ++c) {
      const float k = shade.at<float>(r, c) * (safe.at<uint8_t>(r, c) ? 1.0f : 0.6f);
      const cv::Vec3b p = colour.at<cv::Vec3b>(r, c);
      out.at<cv::Vec3b>(r, c) = finite.at<uint8_t>(r, c)
                                    ? cv::Vec3b(cv::saturate_cast<uint8_t>(p[0] * k),
                                                cv::saturate_cast<uint8_t>(p[1] * k),
                                                cv::saturate_cast<uint8_t>(p[2] * k))
                                    : cv::Vec3b(0, 0, 0);
    }
  }
  DrawStructures(gt, out);
  return out;
}

void SaveGroundTruth(const GroundTruth& gt, const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw std::runtime_error(dir.string() + ": cannot create the directory: " + error.message());
  WriteImage(dir / "gt_height.tiff", gt.height());
  WriteImage(dir / "gt_slope.tiff", gt.safety().slope);
  WriteImage(dir / "gt_safety.png", gt.safety().safe);
  WriteImage(dir / "preview.png", PreviewImage(gt));

  const MapFrame& f = gt.frame();
  const SafetyOptions& s = gt.options().safety;
  nlohmann::ordered_json meta = {
      {"frame", "W (ENU, metres)"},
      {"origin", {{"x", f.x_min}, {"y", f.y_max}}},
      {"origin_is", "north-west corner of cell (0, 0)"},
      {"cell_size", f.cell},
      {"rows", f.rows},
      {"cols", f.cols},
      {"row_axis", "-y (row 0 is the northern edge)"},
      {"col_axis", "+x"},
      {"height", {{"file", "gt_height.tiff"}, {"units", "m"}, {"invalid", "NaN (no surface)"}}},
      {"slope",
       {{"file", "gt_slope.tiff"},
        {"units", "deg"},
        {"invalid", "NaN (footprint off the surface)"}}},
      {"safety",
       {{"file", "gt_safety.png"},
        {"safe_value", 255},
        {"footprint_radius", s.footprint_radius},
        {"max_slope_deg", s.max_slope_deg},
        {"max_roughness", s.max_roughness},
        {"max_protrusion", s.max_protrusion},
        {"safe_fraction", gt.SafeFraction()}}},
  };
  WriteFile(dir / "gt_height.json", meta.dump(2) + "\n");
  WriteFile(dir / "gt_structures.json", StructuresJson(gt.structures()).dump(2) + "\n");
}

GroundTruth WriteWorldDirectory(const World& world, const GroundTruthOptions& options,
                                const std::filesystem::path& dir) {
  WriteWorldDocument(world.mjcf, dir);
  GroundTruth gt = GroundTruth::FromWorld(world.mjcf, world.area, options);
  gt.SetStructures(world.structures);
  SaveGroundTruth(gt, dir);
  return gt;
}

}  // namespace lander::worlds
