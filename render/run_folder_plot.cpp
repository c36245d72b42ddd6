#include "render/run_folder_plot.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "controllers/geometry/ray_cast.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/world/mesh_loader.hpp"
#include "sim/world/obstacle_footprint.hpp"

namespace protean::render {

namespace {

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path, std::vector<std::string>& header) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);
  header.clear();
  std::stringstream head(line);
  for (std::string cell; std::getline(head, cell, ',');) header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    rows.push_back(std::move(cells));
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::filesystem::path& file) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error(file.string() + ": no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

}  // namespace

TrajectoryPlotData load_run_plot(const std::filesystem::path& dir, const std::vector<std::int64_t>& laps_shown) {
  const sim::Scenario scenario = sim::scenario::load_scenario_file(dir / "scenario.yaml");
  TrajectoryPlotData data;
  const std::string& strategy = scenario.strategy.name;
  data.title = scenario.name +
               (strategy != "fto"      ? " (" + strategy + ")"
                : scenario.fto.enabled ? ""
                                       : " (no FTOs)") +
               (scenario.physics.engine == sim::EngineKind::kinematic ? " (kinematic engine)" : "");
  data.workspace_min_m = scenario.workspace.min_m;
  data.workspace_max_m = scenario.workspace.max_m;
  data.workspace_walls = scenario.workspace.walls;
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
    data.obstacles_m.push_back(sim::obstacle_footprint(scenario.obstacles[i], i));
  for (const auto& patch : scenario.ground.patches) {
    data.patches_m.push_back(
        {patch.min_m, {patch.max_m.x(), patch.min_m.y()}, patch.max_m, {patch.min_m.x(), patch.max_m.y()}});
    data.patch_friction.push_back(patch.friction);
  }
  data.waypoints_m = scenario.mission.waypoints_m;
  data.loop = scenario.mission.loop;
  data.cross_point_m = scenario.metrics.cross_section_point_m;
  data.cross_axis = scenario.metrics.cross_section_axis == sim::CrossSectionAxis::x ? 0 : 1;

  std::vector<std::string> header;
  const auto laps = read_csv(dir / "laps.csv", header);
  std::vector<std::pair<double, double>> lap_times;
  for (const auto& row : laps) lap_times.emplace_back(std::stod(row.at(1)), std::stod(row.at(2)));
  auto shown = [&](int lap) {
    return laps_shown.empty() || std::find(laps_shown.begin(), laps_shown.end(), lap) != laps_shown.end();
  };

  // trajectory.csv can hold hundreds of thousands of rows: stream it, parsing only the
  // columns drawn, in place.
  const auto trajectory_file = dir / "trajectory.csv";
  std::ifstream in(trajectory_file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + trajectory_file.string());
  std::string buffer;
  header.clear();
  {
    std::getline(in, buffer);
    std::stringstream head{buffer};
    for (std::string cell; std::getline(head, cell, ',');) header.push_back(cell);
  }
  const std::size_t t_col = column(header, "t_s", trajectory_file);
  const std::size_t x_col = column(header, "x_m", trajectory_file);
  const std::size_t y_col = column(header, "y_m", trajectory_file);
  const std::size_t left_slip = column(header, "left_slip", trajectory_file);
  const std::size_t right_slip = column(header, "right_slip", trajectory_file);
  const std::size_t last_col = std::max({t_col, x_col, y_col, left_slip, right_slip});
  std::vector<double> cells(last_col + 1);
  std::vector<bool> wanted(last_col + 1, false);
  for (const std::size_t c : {t_col, x_col, y_col, left_slip, right_slip}) wanted[c] = true;
  int current = -1;
  std::size_t lap_cursor = 0;  // rows are in time order: laps advance monotonically
  while (std::getline(in, buffer)) {
    std::string_view line(buffer);
    if (line.empty()) continue;
    std::size_t column_index = 0;
    while (column_index <= last_col) {
      const auto comma = line.find(',');
      if (wanted[column_index]) {
        const std::string_view cell = line.substr(0, comma);
        double value = std::nan("");
        std::from_chars(cell.data(), cell.data() + cell.size(), value);
        cells[column_index] = value;
      }
      ++column_index;
      if (comma == std::string_view::npos) break;
      line.remove_prefix(comma + 1);
    }
    if (column_index <= last_col) continue;  // a short row
    const double t = cells[t_col];
    while (lap_cursor < lap_times.size() && t > lap_times[lap_cursor].second) ++lap_cursor;
    const int lap =
        lap_cursor < lap_times.size() && t > lap_times[lap_cursor].first ? static_cast<int>(lap_cursor + 1) : 0;
    if (!shown(lap) || (lap == 0 && !laps_shown.empty())) {
      current = -1;
      continue;
    }
    const Eigen::Vector2d p(cells[x_col], cells[y_col]);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    if (lap != current) {
      data.laps.push_back({lap, {}, {}, {}});
      // Join the polylines: a lap starts where the previous part ended.
      if (data.laps.size() > 1 && !data.laps[data.laps.size() - 2].points_m.empty() && current != -1) {
        data.laps.back().points_m.push_back(data.laps[data.laps.size() - 2].points_m.back());
        data.laps.back().slip.push_back(data.laps[data.laps.size() - 2].slip.back());
      }
      current = lap;
    }
    data.laps.back().points_m.push_back(p);
    data.laps.back().slip.push_back(std::max(std::abs(cells[left_slip]), std::abs(cells[right_slip])));
  }

  // A run without wheels (the kinematic engine) leaves the slip columns empty: it has
  // no slip to colour.
  bool any_slip = false;
  for (const auto& lap : data.laps) {
    for (const double slip : lap.slip) any_slip = any_slip || !std::isnan(slip);
  }
  if (!any_slip) {
    for (auto& lap : data.laps) lap.slip.clear();
  }

  const auto ftos_file = dir / "ftos.csv";
  const auto ftos = read_csv(ftos_file, header);
  auto scripted = scenario.fto.scripted;
  std::stable_sort(scripted.begin(), scripted.end(),
                   [](const auto& a, const auto& b) { return a.start_s < b.start_s; });
  for (const auto& row : ftos) {
    const int index = std::stoi(row.at(0));
    const double tau = std::stod(row.at(3));
    // Only the FTOs of the laps shown.
    int lap = 0;
    for (std::size_t i = 0; i < lap_times.size(); ++i) {
      if (tau > lap_times[i].first && tau <= lap_times[i].second) lap = static_cast<int>(i + 1);
    }
    if (!laps_shown.empty() && !shown(lap)) continue;
    PlotFto fto;
    fto.index = index;
    if (std::stoi(row.at(5)) == 0 && index >= 1 && static_cast<std::size_t>(index) <= scripted.size()) {
      fto.polygon_m = scripted[static_cast<std::size_t>(index - 1)].polygon_m;
    } else {
      fto.polygon_m =
          controllers::geometry::thin_rectangle({std::stod(row.at(6)), std::stod(row.at(7))},
                                                {std::stod(row.at(8)), std::stod(row.at(9))}, scenario.fto.thickness_m);
    }
    data.ftos.push_back(std::move(fto));
  }
  return data;
}

namespace {
/// The image's settings from the scenario's output section.
TrajectoryPlotOptions plot_options(const sim::OutputConfig& output) {
  TrajectoryPlotOptions options;
  options.width_px = static_cast<int>(output.image_size_px.at(0));
  options.height_px = static_cast<int>(output.image_size_px.at(1));
  options.fto_labels = output.fto_labels;
  options.slip_overlay = output.slip_overlay;
  return options;
}
}  // namespace

void render_run_folder(const std::filesystem::path& run_dir, const std::filesystem::path& png,
                       const sim::OutputConfig& output) {
  write_png(png, plot_trajectory(load_run_plot(run_dir, output.laps_shown), plot_options(output)));
}

TrajectoryPlotData load_team_plot(const std::filesystem::path& team_dir) {
  TrajectoryPlotData team;
  for (int k = 0;; ++k) {
    const auto robot_dir = team_dir / ("robot" + std::to_string(k));
    if (!std::filesystem::exists(robot_dir / "scenario.yaml")) break;
    TrajectoryPlotData robot = load_run_plot(robot_dir, {});
    PlotLap path{k + 1, {}, {}, "robot " + std::to_string(k)};
    for (const auto& lap : robot.laps)
      path.points_m.insert(path.points_m.end(), lap.points_m.begin(), lap.points_m.end());
    if (k == 0) {
      team = std::move(robot);
      team.laps.clear();
    } else {
      for (auto& fto : robot.ftos) team.ftos.push_back(std::move(fto));
    }
    team.laps.push_back(std::move(path));
  }
  if (team.laps.empty()) throw std::runtime_error(team_dir.string() + " holds no robot0/ run folder");
  team.title += " (a team of " + std::to_string(team.laps.size()) + ")";
  return team;
}

void render_team_folder(const std::filesystem::path& team_dir, const std::filesystem::path& png,
                        const sim::OutputConfig& output) {
  TrajectoryPlotOptions options = plot_options(output);
  options.slip_overlay = false;  // the robots' colours, not slip's
  write_png(png, plot_trajectory(load_team_plot(team_dir), options));
}

void render_run_images(const std::filesystem::path& run_dir, const sim::Scenario& scenario) {
  render_run_folder(run_dir, run_dir / "trajectory.png", scenario.output);
  if (scenario.metrics.compare_with_fto_free && std::filesystem::exists(run_dir / "baseline" / "summary.json")) {
    render_run_folder(run_dir / "baseline", run_dir / "baseline" / "trajectory.png", scenario.output);
  }
}

}  // namespace protean::render
