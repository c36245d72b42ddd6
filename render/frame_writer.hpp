#pragma once
// Writes 3D frames of a run as frames/000000.png ... (fast PNG compression) and, on
// request, video.mp4 through an ffmpeg process fed raw frames (no PNG round trip).

#include <cstdio>
#include <filesystem>
#include <memory>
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
  /// Closes the video; returns a message for people if anything went wrong.
  std::string finish();
  std::int64_t frames() const { return count_; }

 private:
  SceneRenderer renderer_;
  std::filesystem::path frames_dir_;
  bool pngs_;
  std::FILE* ffmpeg_ = nullptr;
  std::vector<Eigen::Vector2d> trail_;
  std::int64_t count_ = 0;
  std::string message_;
};

}  // namespace protean::render
