// The head camera's RGB-D sensor as the scenario describes it (camera.sensor, docs/scenario.md):
// plain numbers, no library, so that the scenario reader (app/'s pilsim_input) needs nothing
// else. The model that applies it is sensor_model.h.
#pragma once

namespace perception {

struct SensorSpec {
  // the knob: 0 = ideal, 1 = this sensor, 2 = twice its noise, ...
  double noise_scale = 1.0;
  // depth
  double min_range_m = 0.3;  // nearer than this: no depth (the projector's blind zone)
  double max_range_m = 4.0;  // farther: no depth
  // axial noise, sigma_z = axial_a_mm + axial_b_mm * (z - axial_z0_m)^2 (millimetres)
  double axial_a_mm = 1.2;
  double axial_b_mm = 1.9;
  double axial_z0_m = 0.4;
  double edge_step_m = 0.03;   // a depth step this large within 3x3 pixels is an edge
  double lateral_px = 0.8;     // an edge pixel's depth comes from a neighbour this far (std dev)
  double edge_dropout = 0.3;   // share of edge pixels with no depth
  double dropout = 0.002;      // share of all pixels with no depth
  double quantization_mm = 1.0;
  // colour (8-bit levels)
  double read_noise = 2.0;         // std dev of the read noise
  double shot_noise = 0.05;        // photon noise: variance per level of signal
  // auto exposure: the gain brings the frame's mean level towards this share of full scale,
  // up to max_gain (a dim scene comes out brighter and noisier: the noise is amplified too)
  double exposure_target = 0.42;
  double max_gain = 4.0;
  double exposure_sd = 0.12;       // std dev of the log exposure error per frame
  double white_balance_sd = 0.04;  // std dev of each channel's gain per frame
  double exposure_time_s = 0.02;   // motion during this long blurs
};

}  // namespace perception
