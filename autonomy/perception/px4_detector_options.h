#pragma once

#include <string>

namespace lander::perception {

// PX4-Avoidance's safe_landing_planner (the baseline). defaults are PX4's (n_points_threshold
// excepted: it counts pixels, so it is scaled to this testbed's camera), from
// safe_landing_planner/cfg/safe_landing_planner_node.cfg (grid, cells, thresholds, smoothing) and
// safe_landing_planner/cfg/waypoint_generator_node.cfg (can-land hysteresis).
struct Px4DetectorOptions {
  // safe_landing_planner_node.cfg
  double grid_size = 10.0;  // m, side of the square grid centred on the vehicle ("grid_size")
  double cell_size = 0.25;  // m ("cell_size")
  // points a cell needs this frame ("n_points_threshold"). PX4 ships 100, for its depth camera
  // at its loiter height. a 0.25 m cell holds (0.25 fy / range)^2 points; with this testbed's
  // 640x480, 60 deg camera (fy 416 px) that is 100 only nearer than 10.4 m, so at the hard
  // suite's 12 m survey PX4's value judged no cell of the street and the baseline's site list
  // held the launch point alone. 25 is what a cell holds at 20.8 m, just past max_depth: every
  // cell in range is judged, as PX4's cells are at its height
  double n_points_threshold = 25.0;
  double std_dev_threshold =
      0.2;                 // m, largest std dev of z in a landable cell ("std_dev_threshold")
  int smoothing_size = 5;  // cells: 2 s + 1 neighbourhood ("smoothing_size")
  double mean_diff_threshold = 0.1;  // m, neighbour mean difference that counts ("mean_diff_thr")
  int max_n_mean_diff_cells =
      70;  // more such neighbours make a cell unlandable ("max_n_mean_diff_cells")
  int min_n_land_cells = 70;  // landable neighbours needed, strictly more ("min_n_land_cells")
  double alpha = 0.9;         // history weight of mean/variance smoothing ("alpha")

  // waypoint_generator_node.cfg
  double can_land_threshold =
      0.4;                      // hysteresis value above which a cell is landable ("can_land_thr")
  int smoothing_land_cell = 6;  // cells, radius of the patch that must all be landable
  double beta = 0.9;            // history weight of the per-cell land decision ("beta")

  // ours, not PX4's
  double min_depth = 0.05;  // m, valid depth range of the camera, as the paper detector
  double max_depth = 20.0;  // m
  // PX4 starts both low-pass filters from zero and decides after ~20 frames of loiter; with
  // warm_start a cell's filters start from its first observation, so one frame already decides.
  // set false for PX4's exact start-up
  bool warm_start = true;
  bool keep_layers = false;  // copy the grid maps into FrameResult::layers

  std::string Validate() const;
};

}  // namespace lander::perception
