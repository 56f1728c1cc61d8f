// The head camera's sensor: what a real RGB-D camera does to the ideal image the renderer
// draws (docs/vision.md, "The sensor"). Depth: axial noise that grows with the square of the
// distance (sigma_z = a + b (z - z0)^2, Nguyen, Izadi and Lovell 2012, a Kinect-class
// camera), lateral noise and missing pixels at depth edges, a few missing pixels anywhere,
// a minimum and a maximum range, millimetre quantization. Colour: exposure and white-balance
// error per frame, shot and read noise, motion blur of what moves during the exposure.
// One knob scales every noise magnitude: 0 is the ideal camera (the frame is left as drawn),
// 1 the sensor the scenario describes (camera.sensor, docs/scenario.md).
//
// Every draw comes from the pil::Rng handed in (the episode's or the sample's stream): the
// same stream gives the same frame. The per-pixel normals come from OpenCV's cv::RNG seeded
// from that stream (one draw), which is deterministic for a seed.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/sensor_spec.h"
#include "pil/rng.h"
#include "render/renderer.h"

namespace perception {

// throws std::invalid_argument naming the first field out of its range
void check_sensor(const SensorSpec& s);

// what moves during the exposure: its pixels (CV_8UC1, non-zero where it is) and how far
// it moves across the image in the exposure time (pixels, at noise scale 1)
struct SensorMotion {
  cv::Mat mask;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
};

// applies the sensor to a frame in place: rgb (CV_8UC3) and depth (CV_32FC1, metres, 0 =
// none); ids are left as drawn (the simulator's truth). Nothing is drawn from rng at noise
// scale 0; otherwise always the same number of draws.
void apply_sensor(render::Frame& frame, const SensorSpec& spec, const SensorMotion& motion,
                  pil::Rng& rng);

// sigma_z at depth z (metres) for the spec at its noise scale (metres)
double axial_sigma_m(const SensorSpec& spec, double z);

}  // namespace perception
