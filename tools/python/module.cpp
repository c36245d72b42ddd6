// protean._core: the C++ side of the Python module (protean/__init__.py is the API).
// Runs go through the same code as `protean run`: the scenario loader (bad input raises
// protean.ScenarioError before anything is written), the run loop, the FTO-free baseline,
// summary.json and the images. The GIL is released while a run steps; a Python avoider
// takes it back for its calls.
#include <atomic>
#include <cctype>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "controllers/plugins/plugin_registry.hpp"
#include "render/run_folder_plot.hpp"
#include "sim/run/folder_lock.hpp"
#include "sim/run/run_scenario.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/scenario_error.hpp"
#include "tools/python/csv_columns.hpp"
#include "tools/python/python_avoider.hpp"
#include "tools/python/python_types.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace protean::python {

namespace {

/// A table's columns as a dict of numpy arrays: float64, or str for text columns.
py::dict to_arrays(const sim::TrajectoryTable& table) {
  py::dict columns;
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    if (!table.text[c].empty()) {
      columns[py::str(table.names[c])] = py::module_::import("numpy").attr("array")(py::cast(table.text[c]));
    } else {
      const auto& values = table.numbers[c];
      columns[py::str(table.names[c])] = py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
    }
  }
  return columns;
}

/// An avoider name for a Python function, registered for one run's life (the run and
/// its FTO-free baseline build theirs from it), and taken out again when done.
class RegisteredAvoider {
 public:
  explicit RegisteredAvoider(const py::object& function) {
    static std::atomic<int> counter{0};
    std::string label = py::hasattr(function, "__name__") ? py::str(function.attr("__name__")).cast<std::string>()
                                                          : std::string("callable");
    for (char& c : label) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    name_ = "python_" + label + "_" + std::to_string(++counter);
    auto shared = std::shared_ptr<py::object>(new py::object(function), [](py::object* p) {
      py::gil_scoped_acquire gil;
      delete p;
    });
    controllers::plugin_registry().add_avoider(
        name_, "a Python function",
        [shared](const controllers::PluginContext&) -> std::unique_ptr<controllers::Avoider> {
          return std::make_unique<PythonAvoider>(shared);
        });
  }
  ~RegisteredAvoider() { controllers::plugin_registry().remove_avoider(name_); }
  RegisteredAvoider(const RegisteredAvoider&) = delete;
  RegisteredAvoider& operator=(const RegisteredAvoider&) = delete;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

/// The scenario with `overrides` (and the avoider's name when there is one).
sim::Scenario load(const fs::path& path, std::vector<std::string> overrides, const RegisteredAvoider* avoider) {
  if (avoider != nullptr) overrides.push_back("controller.avoider=" + avoider->name());
  return sim::scenario::load_scenario_file(path, overrides);
}

/// Creates `out_dir` and takes its lock for the writer's life (one writer per folder, as
/// for `protean run`); throws std::runtime_error naming the process that holds it.
sim::FolderLock take_folder(const fs::path& out_dir) {
  sim::prepare_run_folder(out_dir);
  long holder = 0;
  auto lock = sim::FolderLock::try_lock(out_dir, &holder);
  if (!lock) throw std::runtime_error(out_dir.string() + " is being written by process " + std::to_string(holder));
  return std::move(*lock);
}

/// A run into `out_dir`: protean.Simulation steps it by hand, protean.run steps it to its
/// end in one call. Built before anything is written (bad input raises first), then the
/// folder is created and locked and scenario.yaml written; finishing writes the rest as
/// run_scenario does (files, the FTO-free baseline, summary.json) and the images.
class SteppedRun {
 public:
  SteppedRun(const fs::path& path, const std::vector<std::string>& overrides, const fs::path& out_dir,
             const py::object& avoider_function, py::object progress)
      : progress_(std::move(progress)) {
    if (!avoider_function.is_none()) avoider_ = std::make_unique<RegisteredAvoider>(avoider_function);
    scenario_ = load(path, overrides, avoider_.get());
    simulation_ = std::make_unique<sim::Simulation>(scenario_);  // a bad URDF or mesh raises here
    options_.out_dir = out_dir;
    options_.trajectory_table = &trajectory_;
    options_.on_progress = [this](const sim::RunProgress& p) { poll(p); };
    lock_.emplace(take_folder(out_dir));
    sim::write_resolved_scenario(out_dir, scenario_);
    simulation_->start(options_);
  }
  ~SteppedRun() {
    // A simulation dropped half-way still leaves complete files behind it.
    try {
      complete();
    } catch (...) {
    }
    for (PyObject* object : pending_) Py_XDECREF(object);
  }
  SteppedRun(const SteppedRun&) = delete;
  SteppedRun& operator=(const SteppedRun&) = delete;

  /// Advances by `seconds` (to the end at most) with the GIL released; true while the
  /// run goes on. Ctrl-C or an exception in the progress callback stops the run there:
  /// its files are written (status interrupted) and the exception is raised.
  bool step(double seconds) {
    if (result_) return false;
    bool going = false;
    {
      py::gil_scoped_release release;
      going = simulation_->advance(simulation_->time_s() + seconds);
    }
    if (pending_[0] != nullptr) {
      complete();
      PyErr_Restore(pending_[0], pending_[1], pending_[2]);
      pending_[0] = pending_[1] = pending_[2] = nullptr;
      throw py::error_already_set();
    }
    return going;
  }
  bool finished() const { return result_.has_value() || simulation_->finished(); }
  double t_s() const { return simulation_->time_s(); }
  Pose pose() const {
    const auto p = simulation_->engine().pose();
    return {p.x_m, p.y_m, p.yaw_rad};
  }
  Scan scan() const {
    const auto& s = simulation_->sensed_scan();
    return {read_only_array(s.angle_rad), read_only_array(s.range_m), s.max_range_m, s.min_range_m, s.t_s};
  }
  /// Ends the run (where it is, if it has not ended), writes its files and returns the
  /// trajectory's columns (status and message are in summary.json).
  py::dict finish() {
    complete();
    return to_arrays(trajectory_);
  }

 private:
  /// Every 10 s simulated while the run steps (GIL released): Ctrl-C and the
  /// progress callback; either raising stops the run at the next step.
  void poll(const sim::RunProgress& p) {
    py::gil_scoped_acquire gil;
    if (pending_[0] != nullptr) return;
    bool raised = PyErr_CheckSignals() != 0;
    if (!raised && !progress_.is_none()) {
      try {
        progress_(p.fraction, p.sim_time_s, p.laps_completed);
      } catch (py::error_already_set& e) {
        e.restore();
        raised = true;
      }
    }
    if (raised) {
      PyErr_Fetch(&pending_[0], &pending_[1], &pending_[2]);
      stopped_by_python_ = true;
      simulation_->request_stop();
    }
  }

  void complete() {
    if (result_) return;
    py::gil_scoped_release release;
    result_ = simulation_->finish();
    sim::complete_run_folder(scenario_, *simulation_, options_, *result_);
    // Stopped from Python (Ctrl-C), the run returns at once: no images.
    if (scenario_.output.render && !stopped_by_python_) render::render_run_images(options_.out_dir, scenario_);
    lock_.reset();
  }

  py::object progress_;
  std::unique_ptr<RegisteredAvoider> avoider_;
  sim::Scenario scenario_;
  std::unique_ptr<sim::Simulation> simulation_;
  sim::TrajectoryTable trajectory_;
  sim::RunOptions options_;
  std::optional<sim::RunResult> result_;
  std::optional<sim::FolderLock> lock_;
  PyObject* pending_[3] = {nullptr, nullptr, nullptr};  ///< the exception poll() caught, raised by step()
  bool stopped_by_python_ = false;
};

}  // namespace

}  // namespace protean::python

PYBIND11_MODULE(_core, m) {
  using namespace protean;
  using namespace protean::python;
  m.doc() = "protean's C++ core; use the protean package";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sim::ScenarioError& e) {
      const py::object error = py::module_::import("protean").attr("ScenarioError");
      const auto& where = e.where();
      const py::object value = error(e.what(), where.origin, where.line, where.column, e.key_path());
      PyErr_SetObject(error.ptr(), value.ptr());
    }
  });

  py::class_<Pose>(m, "Pose", "the robot's pose in the plane")
      .def_readonly("x_m", &Pose::x_m)
      .def_readonly("y_m", &Pose::y_m)
      .def_readonly("yaw_rad", &Pose::yaw_rad)
      .def("__repr__", [](const Pose& p) {
        return "Pose(x_m=" + std::to_string(p.x_m) + ", y_m=" + std::to_string(p.y_m) +
               ", yaw_rad=" + std::to_string(p.yaw_rad) + ")";
      });
  py::class_<Scan>(m, "Scan", "a range scan after FTO injection: what an avoider sees (robot frame)")
      .def_readonly("angle_rad", &Scan::angle_rad)
      .def_readonly("range_m", &Scan::range_m)
      .def_readonly("max_range_m", &Scan::max_range_m)
      .def_readonly("min_range_m", &Scan::min_range_m)
      .def_readonly("t_s", &Scan::t_s);

  m.def("folder_writer", &sim::folder_writer, py::arg("folder"),
        "the process id of whoever is writing a run into `folder`, or None");
  m.def(
      "read_csv", [](const fs::path& file) { return to_arrays(read_csv_columns(file)); }, py::arg("file"),
      "a CSV file of protean's as a dict of numpy arrays");

  m.def(
      "plot_data",
      [](const fs::path& run_dir) {
        // What protean render draws trajectory.png from: the same data, for matplotlib.
        const render::TrajectoryPlotData data = render::load_run_plot(run_dir, {});
        auto points = [](const std::vector<Eigen::Vector2d>& p) {
          py::array_t<double> a({static_cast<py::ssize_t>(p.size()), py::ssize_t{2}});
          auto view = a.mutable_unchecked<2>();
          for (std::size_t i = 0; i < p.size(); ++i) {
            view(static_cast<py::ssize_t>(i), 0) = p[i].x();
            view(static_cast<py::ssize_t>(i), 1) = p[i].y();
          }
          return a;
        };
        py::dict d;
        d["title"] = data.title;
        d["workspace_min_m"] = py::make_tuple(data.workspace_min_m.x(), data.workspace_min_m.y());
        d["workspace_max_m"] = py::make_tuple(data.workspace_max_m.x(), data.workspace_max_m.y());
        d["workspace_walls"] = data.workspace_walls;
        py::list obstacles, patches, ftos, laps;
        for (const auto& o : data.obstacles_m) obstacles.append(points(o));
        for (const auto& o : data.patches_m) patches.append(points(o));
        for (const auto& f : data.ftos) ftos.append(py::make_tuple(f.index, points(f.polygon_m)));
        for (const auto& l : data.laps) laps.append(py::make_tuple(l.index, points(l.points_m)));
        d["obstacles_m"] = obstacles;
        d["patches_m"] = patches;
        d["patch_friction"] = data.patch_friction;
        d["waypoints_m"] = points(data.waypoints_m);
        d["loop"] = data.loop;
        d["cross_point_m"] = py::make_tuple(data.cross_point_m.x(), data.cross_point_m.y());
        d["cross_axis"] = data.cross_axis == 0 ? "x" : "y";
        d["ftos"] = ftos;
        d["laps"] = laps;
        return d;
      },
      py::arg("run_dir"),
      "what trajectory.png is drawn from, for a run folder: outlines and paths as (n, 2) arrays (m)");

  py::class_<SteppedRun>(m, "SteppedRun")
      .def(py::init<const fs::path&, const std::vector<std::string>&, const fs::path&, const py::object&, py::object>(),
           py::arg("scenario"), py::arg("overrides"), py::arg("out"), py::arg("avoider"),
           py::arg("progress") = py::none())
      .def("step", &SteppedRun::step, py::arg("seconds"))
      .def_property_readonly("finished", &SteppedRun::finished)
      .def_property_readonly("t_s", &SteppedRun::t_s)
      .def_property_readonly("pose", &SteppedRun::pose)
      .def_property_readonly("scan", &SteppedRun::scan)
      .def("finish", &SteppedRun::finish);
}
