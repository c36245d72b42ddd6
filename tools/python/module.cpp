// protean._core: the C++ side of the Python module (protean/__init__.py is the API).
// Runs go through the same code as `protean run`: the scenario loader (bad input raises
// protean.ScenarioError before anything is written), the run loop, the FTO-free baseline,
// summary.json and the images. The GIL is released while a run steps; a Python avoider
// takes it back for its calls.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <cctype>
#include <memory>
#include <string>
#include <vector>

#include "controllers/core/plugin_registry.hpp"
#include "render/run_folder_plot.hpp"
#include "sim/run/folder_lock.hpp"
#include "sim/run/run_scenario.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_error.hpp"
#include "sim/scenario/scenario_loader.hpp"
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
      columns[py::str(table.names[c])] =
          py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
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
        name_, "a Python function", [shared](const controllers::PluginContext&) -> std::unique_ptr<controllers::Avoider> {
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

py::dict outcome(const sim::RunResult& result, const fs::path& out_dir) {
  py::dict d;
  d["status"] = std::string(sim::to_string(result.status));
  d["message"] = result.message;
  d["out"] = out_dir;
  return d;
}

/// protean.run: the run as `protean run` makes it, into `out_dir` (created; it must not
/// hold a run: the Python side checks), and its trajectory columns.
py::dict run(const fs::path& path, const std::vector<std::string>& overrides, const fs::path& out_dir,
             const py::object& avoider_function, const py::object& progress) {
  std::unique_ptr<RegisteredAvoider> avoider;
  if (!avoider_function.is_none()) avoider = std::make_unique<RegisteredAvoider>(avoider_function);
  const sim::Scenario scenario = load(path, overrides, avoider.get());
  auto simulation = std::make_unique<sim::Simulation>(scenario);  // a bad URDF or mesh raises here
  sim::TrajectoryTable trajectory;
  sim::RunOptions options;
  options.out_dir = out_dir;
  options.trajectory_table = &trajectory;
  // Now and then while the run steps (every 2400 physics steps): the progress callback,
  // and Ctrl-C. Either raising stops the run there (its files are written, status
  // interrupted) and the exception is raised after.
  PyObject* pending[3] = {nullptr, nullptr, nullptr};
  sim::Simulation* running = simulation.get();
  options.on_progress = [&pending, running, &progress](const sim::RunProgress& p) {
    py::gil_scoped_acquire gil;
    if (pending[0] != nullptr) return;
    bool raised = PyErr_CheckSignals() != 0;
    if (!raised && !progress.is_none()) {
      try {
        progress(p.fraction, p.sim_time_s, p.laps_completed);
      } catch (py::error_already_set& e) {
        e.restore();
        raised = true;
      }
    }
    if (raised) {
      PyErr_Fetch(&pending[0], &pending[1], &pending[2]);
      running->request_stop();
    }
  };
  sim::RunResult result;
  {
    py::gil_scoped_release release;
    const sim::FolderLock lock = take_folder(out_dir);
    result = sim::run_scenario(scenario, *simulation, options);
    simulation.reset();
    if (scenario.output.render && pending[0] == nullptr) render::render_run_images(out_dir, scenario);
  }
  if (pending[0] != nullptr) {
    PyErr_Restore(pending[0], pending[1], pending[2]);
    throw py::error_already_set();
  }
  py::dict d = outcome(result, out_dir);
  d["trajectory"] = to_arrays(trajectory);
  return d;
}

/// protean.Simulation: a run stepped by hand.
class SteppedRun {
 public:
  SteppedRun(const fs::path& path, const std::vector<std::string>& overrides, const fs::path& out_dir,
             const py::object& avoider_function) {
    if (!avoider_function.is_none()) avoider_ = std::make_unique<RegisteredAvoider>(avoider_function);
    scenario_ = load(path, overrides, avoider_.get());
    simulation_ = std::make_unique<sim::Simulation>(scenario_);
    options_.out_dir = out_dir;
    options_.trajectory_table = &trajectory_;
    lock_.emplace(take_folder(out_dir));
    sim::write_resolved_scenario(out_dir, scenario_);
    simulation_->start(options_);
  }
  ~SteppedRun() {
    // A simulation dropped half-way still leaves complete files behind it.
    if (simulation_ && !result_) {
      try {
        finish();
      } catch (...) {
      }
    }
  }

  bool step(double seconds) {
    if (result_) return false;
    py::gil_scoped_release release;
    return simulation_->advance(simulation_->time_s() + seconds);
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
  /// Ends the run (where it is, if it has not ended) and writes its files.
  py::dict finish() {
    if (!result_) {
      py::gil_scoped_release release;
      result_ = simulation_->finish();
      sim::complete_run_folder(scenario_, *simulation_, options_, *result_);
      if (scenario_.output.render) render::render_run_images(options_.out_dir, scenario_);
      lock_.reset();
    }
    py::dict d = outcome(*result_, options_.out_dir);
    d["trajectory"] = to_arrays(trajectory_);
    return d;
  }

 private:
  std::unique_ptr<RegisteredAvoider> avoider_;
  sim::Scenario scenario_;
  std::unique_ptr<sim::Simulation> simulation_;
  sim::TrajectoryTable trajectory_;
  sim::RunOptions options_;
  std::optional<sim::RunResult> result_;
  std::optional<sim::FolderLock> lock_;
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
    } catch (const sim::scenario::ScenarioError& e) {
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

  m.def("run", &run, py::arg("scenario"), py::arg("overrides"), py::arg("out"), py::arg("avoider"),
        py::arg("progress") = py::none());
  m.def("folder_writer", &sim::folder_writer, py::arg("folder"),
        "the process id of whoever is writing a run into `folder`, or None");
  m.def("read_csv", [](const fs::path& file) { return to_arrays(read_csv_columns(file)); }, py::arg("file"),
        "a CSV file of protean's as a dict of numpy arrays");

  py::class_<SteppedRun>(m, "SteppedRun")
      .def(py::init<const fs::path&, const std::vector<std::string>&, const fs::path&, const py::object&>(),
           py::arg("scenario"), py::arg("overrides"), py::arg("out"), py::arg("avoider"))
      .def("step", &SteppedRun::step, py::arg("seconds"))
      .def_property_readonly("finished", &SteppedRun::finished)
      .def_property_readonly("t_s", &SteppedRun::t_s)
      .def_property_readonly("pose", &SteppedRun::pose)
      .def_property_readonly("scan", &SteppedRun::scan)
      .def("finish", &SteppedRun::finish);
}
