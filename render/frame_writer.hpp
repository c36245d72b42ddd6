#pragma once
// Writes 3D frames of a run as frames/000000.png ... (fast PNG compression) and, on
// request, video.mp4 through an ffmpeg process fed raw frames (no PNG round trip). A
// team's frames show every robot on duty in its own colour (trajectory.png's), the
// camera on the first robot on duty.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/scene_renderer.hpp"

namespace protean::render {

/// True if an `ffmpeg` executable is on the PATH.
bool ffmpeg_available();

class FrameWriter {
 public:
  FrameWriter(const sim::Scenario& scenario, const std::filesystem::path& run_dir, CameraMode mode, bool pngs,
              bool video);
  ~FrameWriter();
  void capture(const sim::Simulation& simulation);
  /// A team's frame: robot k is robots[k].
  void capture(std::span<const sim::Simulation* const> robots);
  /// Closes the video; returns a message for people if anything went wrong.
  std::string finish();
  std::int64_t frames() const { return count_; }

 private:
  SceneRenderer renderer_;
  std::filesystem::path frames_dir_;
  bool pngs_;
  std::FILE* ffmpeg_ = nullptr;
  std::vector<std::vector<Eigen::Vector2d>> trails_;  ///< each robot's path so far
  void write(const Image& image);
  std::int64_t count_ = 0;
  std::string message_;
};

}  // namespace protean::render
