#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::perception {

// back-projects planar depth through the pinhole model and rotates it into the world frame:
// points(v, u) = R_W_C * D * ((u - cx) / fx, (v - cy) / fy, 1), CV_32FC3, NaN where D is NaN.
// the camera position is left out (points are camera-centred, world-oriented): gradients and
// normals do not depend on it, and floats keep millimetres even far from the origin.
void BackProjectToWorld(const cv::Mat& depth, const msgs::CameraIntrinsics& intrinsics,
                        const Eigen::Matrix3d& R_W_C, cv::Mat& points);

// eq. 5 per pixel: exp(-theta^2 / (2 theta_th^2)) with theta = acos(cos_tilt); 0 where cos_tilt
// is NaN. vectorised: acos by Abramowitz & Stegun 4.4.45 (|error| < 7e-5 rad, 0.004 deg), then
// cv::exp over the whole map
void SteepnessScore(const cv::Mat& cos_tilt, double theta_th_rad, cv::Mat& j_n);

// acos(c) by the same polynomial, for one value (the dense sites' slopes)
float FastAcos(float c);

// J_N (paper eq. 4-5) with normals by the average 3D gradients method (Nakagawa et al.): the
// horizontal and vertical 3D gradients of the world-frame point map, averaged over a
// window x window neighbourhood — a Sobel aperture of that size, i.e. central differences
// averaged with binomial weights, which OpenCV runs vectorised — and n = dP/dv x dP/du, which
// points back at the camera. theta = acos(n.z / |n|) in the world frame, so a rolled camera
// sees the same slopes. writes du, dv (CV_32FC3), cos_tilt (CV_32F, NaN where undefined) and j_n
// (CV_32F, 0 where undefined). window is 3, 5 or 7.
void ComputeSteepness(const cv::Mat& points, int window, double theta_th_rad, cv::Mat& du,
                      cv::Mat& dv, cv::Mat& cos_tilt, cv::Mat& j_n);

// J_N like ComputeSteepness, with the average 3D gradients taken at a larger scale (noisy depth,
// see surface_scale.h): on a point map back-projected from depth already averaged over boxes of
// side 2 half_lag - 1, du(u, v) = P(u + half_lag, v) - P(u - half_lag, v) and dv likewise: the
// difference of the two adjacent, non-overlapping boxes beside the pixel, which is the mean 3D
// gradient over the window they span (Nakagawa et al.'s average, at that window). near the image
// border the pair is shifted inwards, keeping its lag and whole boxes. NaN where either side is
// NaN. same outputs as above
void ComputeSteepnessAtScale(const cv::Mat& points, int half_lag, double theta_th_rad, cv::Mat& du,
                             cv::Mat& dv, cv::Mat& cos_tilt, cv::Mat& j_n);

// the unit normal at one pixel from the averaged gradients; NaN when undefined
Eigen::Vector3f NormalAt(const cv::Mat& du, const cv::Mat& dv, int u, int v);

}  // namespace lander::perception
