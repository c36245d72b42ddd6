#pragma once
// What a run writes besides its always-written files.

#include <cstdint>
#include <string>
#include <vector>

namespace protean::sim {

struct OutputConfig {
  std::int64_t trajectory_rate_hz = 20;                 ///< trajectory.csv rows per second; divides physics_hz
  bool render = true;                                   ///< write trajectory.png
  std::vector<std::int64_t> image_size_px{1200, 1200};  ///< trajectory.png width, height
  std::vector<std::int64_t> laps_shown;                 ///< laps drawn (1-based); empty: all
  bool fto_labels = false;                              ///< print each FTO's index next to it
  bool slip_overlay = false;                            ///< colour the path by slip ratio
  bool frames = false;                                  ///< write frames/*.png
  std::string frame_camera = "chase";                   ///< chase (behind the robot) or overview (fixed)
  std::int64_t frame_rate_hz = 10;                      ///< simulated-time rate of frames (Hz)
  std::vector<std::int64_t> frame_size_px{640, 480};
  bool video = false;  ///< assemble video.mp4 with ffmpeg
};

}  // namespace protean::sim
