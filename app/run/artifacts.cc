#include "app/run/artifacts.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/run/costmap_images.h"
#include "autonomy/mapping/mesh_writer.h"
#include "render/depth_image_io.h"
#include "worlds/ground_truth_io.h"
#include "worlds/world_document.h"

namespace lander::run {
namespace {

namespace fs = std::filesystem;

void Check(const render::WriteResult& result) {
  if (!result.ok()) throw std::runtime_error(result.message);
}

// pixel of a W point on the ground truth's raster
cv::Point Pixel(const worlds::MapFrame& f, const Eigen::Vector3d& p_W) {
  return cv::Point(static_cast<int>(std::lround((p_W.x() - f.x_min) / f.cell - 0.5)),
                   static_cast<int>(std::lround((f.y_max - p_W.y()) / f.cell - 0.5)));
}

void WriteChoosingFrame(const onboard::ChoosingFrame& frame, const onboard::Onboard& onboard,
                        const render::StereoRigOptions& depth, const fs::path& dir) {
  fs::create_directories(dir);
  const perception::FrameResult& result = frame.result.frame;
  for (const perception::Layer& layer : result.layers) {
    Check(render::WriteImage((dir / (layer.name + ".png")).string(),
                             Colourise(layer.map, layer.image_aligned)));
  }
  if (!result.candidate_mask.empty()) {
    Check(render::WriteImage((dir / "candidates.png").string(), result.candidate_mask));
  }
  perception::FrameInput in;
  in.depth = frame.depth;
  in.intrinsics = frame.intrinsics;
  in.T_W_C = frame.T_W_C;
  in.footprint_radius = onboard.options().footprint_radius;
  Check(render::WriteImage((dir / "sites.png").string(), DrawSites(frame.depth, in, frame.result)));
  if (!frame.left.empty()) Check(render::WriteImage((dir / "left.png").string(), frame.left));
  Check(render::WriteDepthPreviewPng((dir / "depth.png").string(), frame.depth, depth.d_min,
                                     depth.d_max));
}

}  // namespace

std::string TelemetryCsv(const std::vector<TelemetryRow>& rows) {
  std::string csv =
      "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,est_x,est_y,est_z,est_vx,est_vy,est_vz,est_sigma_x,"
      "est_sigma_y,est_sigma_z,est_healthy,est_aligned,state,trigger,control_mode,sites,"
      "chosen_site,setpoint_mode,thrust_n,state_of_charge,link\n";
  char line[768];
  for (const TelemetryRow& row : rows) {
    const sim::VehicleTruth& g = row.truth;
    const onboard::Telemetry& m = row.telemetry;
    const msgs::StateEstimate& e = m.estimate;
    std::snprintf(
        line, sizeof(line),
        "%.3f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"
        "%.4f,%.4f,%.4f,%d,%d,%s,%s,%s,%d,%d,%d,%.3f,%.5f,%d\n",
        g.t, g.p_W.x(), g.p_W.y(), g.p_W.z(), g.q_W_B.w(), g.q_W_B.x(), g.q_W_B.y(), g.q_W_B.z(),
        g.v_W.x(), g.v_W.y(), g.v_W.z(), e.p_W.x(), e.p_W.y(), e.p_W.z(), e.v_W.x(), e.v_W.y(),
        e.v_W.z(), e.sigma_p_W.x(), e.sigma_p_W.y(), e.sigma_p_W.z(), e.healthy ? 1 : 0,
        m.estimator_aligned ? 1 : 0, mission::ToString(m.state), mission::ToString(m.trigger),
        std::string(control::ToString(m.control_mode)).c_str(), row.sites,
        m.chosen_site_id.value_or(-1), static_cast<int>(m.setpoint.mode), m.setpoint.thrust,
        row.state_of_charge, m.link_connected ? 1 : 0);
    csv += line;
  }
  return csv;
}

cv::Mat SafetyBackdrop(const worlds::GroundTruth& gt) {
  cv::Mat map = worlds::PreviewImage(gt);
  // safe cells tinted green over the shaded surface
  cv::Mat green(map.size(), CV_8UC3, cv::Scalar(60, 200, 60)), tinted;
  cv::addWeighted(map, 0.6, green, 0.4, 0.0, tinted);
  tinted.copyTo(map, gt.safety().safe);
  return map;
}

cv::Mat TopDownMap(const Episode& episode) {
  const worlds::GroundTruth& gt = episode.ground_truth();
  const worlds::MapFrame& f = gt.frame();
  cv::Mat map = SafetyBackdrop(gt);

  const double px_per_m = 1.0 / f.cell;
  const int thick = std::max(1, static_cast<int>(std::lround(0.08 * px_per_m)));
  const mission::MissionOptions& m = episode.scenario().onboard.mission;
  cv::rectangle(map, Pixel(f, {m.survey_min_W.x(), m.survey_max_W.y(), 0}),
                Pixel(f, {m.survey_max_W.x(), m.survey_min_W.y(), 0}), cv::Scalar(255, 255, 255),
                thick, cv::LINE_AA);

  std::vector<cv::Point> flown, estimated;
  for (const TelemetryRow& row : episode.telemetry()) {
    flown.push_back(Pixel(f, row.truth.p_W));
    if (row.telemetry.estimator_aligned) estimated.push_back(Pixel(f, row.telemetry.estimate.p_W));
  }
  if (estimated.size() > 1)
    cv::polylines(map, estimated, false, cv::Scalar(255, 255, 0), thick, cv::LINE_AA);
  if (flown.size() > 1)
    cv::polylines(map, flown, false, cv::Scalar(0, 255, 255), 2 * thick, cv::LINE_AA);

  const double footprint = gt.options().safety.footprint_radius;  // the vehicle's
  const int radius = std::max(3, static_cast<int>(std::lround(footprint * px_per_m)));
  for (const perception::LandingSite& s : episode.onboard().telemetry().sites) {
    const bool safe = gt.SafeAt(s.p_W.x(), s.p_W.y());
    const cv::Point p = Pixel(f, s.p_W);
    cv::circle(map, p, radius, safe ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255), thick,
               cv::LINE_AA);
    cv::putText(map, std::to_string(s.id), p + cv::Point(radius + 2, 0), cv::FONT_HERSHEY_SIMPLEX,
                0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  const LandingObservation& o = episode.observation();
  if (o.target != TargetKind::kNone) {
    cv::circle(map, Pixel(f, o.target_W), 2 * radius, cv::Scalar(255, 0, 255), 2 * thick,
               cv::LINE_AA);
  }
  cv::drawMarker(map, Pixel(f, episode.scenario().sim.start.p_W), cv::Scalar(255, 128, 0),
                 cv::MARKER_SQUARE, 2 * radius, 2 * thick);
  if (o.touched_down) {
    cv::drawMarker(map, Pixel(f, o.touchdown_p_W), cv::Scalar(255, 255, 255),
                   cv::MARKER_TILTED_CROSS, 2 * radius, 2 * thick);
  }
  const char* legend[] = {"yellow: flown (truth)   cyan: estimate   white box: survey",
                          "green/red circle: detected site, gt safe/unsafe",
                          "magenta: chosen site   white x: touchdown   blue square: launch"};
  for (int i = 0; i < 3; ++i) {
    cv::putText(map, legend[i], cv::Point(8, 18 + 18 * i), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(map, legend[i], cv::Point(8, 18 + 18 * i), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return map;
}

void WriteArtifacts(const Episode& episode, const fs::path& dir) {
  const scenario::Outputs& outputs = episode.scenario().outputs;
  const onboard::Onboard& onboard = episode.onboard();
  if (outputs.costmaps && onboard.choosing_frame()) {
    WriteChoosingFrame(*onboard.choosing_frame(), onboard, episode.scenario().depth,
                       dir / "choosing_frame");
  }
  if (outputs.map_png) Check(render::WriteImage((dir / "map.png").string(), TopDownMap(episode)));
  if (outputs.octomap) onboard.occupancy_map().Save((dir / "octomap.bt").string());
  if (outputs.mesh) {
    // no mesh when no frame was integrated (e.g. the run ended on the ground): nothing to write
    const mapping::TriangleMesh mesh = onboard.mesh().ExtractMesh();
    if (!mesh.triangles.empty()) {
      const mapping::MeshWriteResult written =
          mapping::WriteMesh(mesh, (dir / "mesh.glb").string());
      if (!written.ok()) throw std::runtime_error(written.message);
    }
  }
  if (outputs.telemetry_csv) {
    worlds::WriteFile(dir / "telemetry.csv", TelemetryCsv(episode.telemetry()));
  }
}

}  // namespace lander::run
