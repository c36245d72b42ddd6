#include "render/frame_writer.hpp"

#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "render/trajectory_plot.hpp"

namespace protean::render {

bool ffmpeg_available() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (!dir.empty() && access((dir + "/ffmpeg").c_str(), X_OK) == 0) return true;
  }
  return false;
}

FrameWriter::FrameWriter(const sim::Scenario& scenario, const std::filesystem::path& run_dir, CameraMode mode,
                         bool pngs, bool video)
    : renderer_(scenario, static_cast<int>(scenario.output.frame_size_px.at(0)),
                static_cast<int>(scenario.output.frame_size_px.at(1)), mode),
      frames_dir_(run_dir / "frames"),
      pngs_(pngs) {
  if (pngs_) std::filesystem::create_directories(frames_dir_);
  if (video) {
    if (!ffmpeg_available()) {
      message_ = "video.mp4 not made: ffmpeg is not installed (apt-get install ffmpeg)";
    } else {
      const std::string command = "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s " +
                                  std::to_string(scenario.output.frame_size_px[0]) + "x" +
                                  std::to_string(scenario.output.frame_size_px[1]) + " -r " +
                                  std::to_string(scenario.output.frame_rate_hz) + " -i - -pix_fmt yuv420p '" +
                                  (run_dir / "video.mp4").string() + "'";
      ffmpeg_ = popen(command.c_str(), "w");
      if (ffmpeg_ == nullptr) message_ = "video.mp4 not made: cannot start ffmpeg";
    }
  }
}

FrameWriter::~FrameWriter() {
  if (ffmpeg_ != nullptr) pclose(ffmpeg_);
}

void FrameWriter::capture(const sim::Simulation& simulation) {
  trails_.resize(1);
  trails_[0].push_back(simulation.engine().pose().position_m());
  write(renderer_.draw(simulation, trails_[0]));
}

void FrameWriter::capture(std::span<const sim::Simulation* const> robots) {
  trails_.resize(robots.size());
  std::vector<SceneRobot> shown;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    // A robot whose run has ended is off duty and out of the world; its trail is not drawn.
    if (robots[k]->finished()) continue;
    trails_[k].push_back(robots[k]->engine().pose().position_m());
    const Rgba colour = palette::lap(static_cast<int>(k) + 1);
    shown.push_back({robots[k], &trails_[k], colour, colour, colour});
  }
  if (shown.empty()) return;
  write(renderer_.draw(shown));
}

void FrameWriter::write(const Image& image) {
  if (pngs_) {
    char name[32];
    std::snprintf(name, sizeof name, "%06lld.png", static_cast<long long>(count_));
    write_png(frames_dir_ / name, image, 1, true);  // frames are opaque
  }
  if (ffmpeg_ != nullptr && std::fwrite(image.rgba.data(), 1, image.rgba.size(), ffmpeg_) != image.rgba.size()) {
    pclose(ffmpeg_);
    ffmpeg_ = nullptr;
    message_ = "video.mp4 incomplete: ffmpeg stopped reading frames";
  }
  ++count_;
}

std::string FrameWriter::finish() {
  if (ffmpeg_ != nullptr) {
    const int status = pclose(ffmpeg_);
    ffmpeg_ = nullptr;
    if (status != 0) message_ = "video.mp4 may be incomplete: ffmpeg exited with status " + std::to_string(status);
  }
  return message_;
}

}  // namespace protean::render
