// The Python module `needlesteer` (pybind11): a scenario loaded with overrides, an insertion run
// with a controller (inverse, rigid, replay), a sweep over one key; a run's trace as numpy arrays
// (SI units) and its summary as a dict (the keys of DIR/summary.json, docs/simulation.md). The
// runs and sweeps are `needlesteer run`'s and `needlesteer sweep`'s own (the offline layer,
// offline/), files included; docs/PYTHON.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "config/config_error.hpp"
#include "offline/insertion_run.hpp"
#include "offline/run_spec.hpp"
#include "offline/sweep.hpp"
#include "python/trace_columns.hpp"

namespace py = pybind11;

namespace needlesteer::python {

namespace {

// A scenario as loaded, with the file (none: the built-in default) and overrides it came from, so
// that a sweep loads it again with one more and a plant's scenario is read over them.
struct Scenario {
  offline::ScenarioSource source;
  config::Scenario loaded;
};

Scenario load(const std::optional<std::filesystem::path>& file,
              const std::vector<std::string>& overrides) {
  offline::ScenarioSource source{file, overrides};
  config::Scenario loaded = source.load();
  return {std::move(source), std::move(loaded)};
}

template <class T>
py::array_t<T> column(const std::vector<T>& values, int rows, int width = 1) {
  if (width == 1) {
    return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
  }
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(width)},
                        values.data());
}

py::array_t<bool> flags(const std::vector<bool>& values) {
  py::array_t<bool> array(static_cast<py::ssize_t>(values.size()));
  auto view = array.mutable_unchecked<1>();
  for (std::size_t k = 0; k < values.size(); ++k) {
    view(static_cast<py::ssize_t>(k)) = values[k];
  }
  return array;
}

py::dict trace_dict(const TraceColumns& c) {
  py::dict trace;
  trace["t_s"] = column(c.t_s, c.rows);
  trace["q_rad"] = column(c.q_rad, c.rows, 6);
  trace["tip_w_m"] = column(c.tip_w_m, c.rows, 3);
  trace["target_w_m"] = column(c.target_w_m, c.rows, 3);
  trace["progress"] = column(c.progress, c.rows);
  trace["target_error_m"] = column(c.target_error_m, c.rows);
  trace["path_error_m"] = column(c.path_error_m, c.rows);
  trace["tip_depth_m"] = column(c.tip_depth_m, c.rows);
  trace["inserted_length_m"] = column(c.inserted_length_m, c.rows);
  trace["contact_force_N"] = column(c.contact_force_N, c.rows);
  trace["gel_max_displacement_m"] = column(c.gel_max_displacement_m, c.rows);
  trace["needle_max_deflection_m"] = column(c.needle_max_deflection_m, c.rows);
  trace["step_time_s"] = column(c.step_time_s, c.rows);
  trace["anchors"] = column(c.anchors, c.rows);
  trace["phase"] = c.phase;
  trace["counted"] = flags(c.counted);
  trace["held"] = flags(c.held);
  if (!c.plant_target_error_m.empty()) {
    trace["plant_tip_w_m"] = column(c.plant_tip_w_m, c.rows, 3);
    trace["plant_target_error_m"] = column(c.plant_target_error_m, c.rows);
  }
  return trace;
}

// A folder of its own under the system's temporary one, for a run whose files are not wanted.
struct TemporaryFolder {
  TemporaryFolder()
      : path(std::filesystem::temp_directory_path() /
             ("needlesteer-python-" + std::to_string(std::random_device{}()))) {}
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  std::filesystem::path path;
};

struct RunArguments {
  std::string controller = "inverse";
  std::string joints_file;
  std::optional<std::vector<std::string>> plant_overrides;
  int max_steps = 0;
  std::optional<std::filesystem::path> out_dir;
};

// The run the arguments name on scenario; a plant's overrides go over the scenario's own.
offline::RunSpec run_spec(const Scenario& scenario, const RunArguments& arguments) {
  offline::RunSpec spec{scenario.source, offline::controller_named(arguments.controller),
                        arguments.joints_file, std::nullopt};
  if (arguments.plant_overrides) {
    spec.plant = offline::PlantSource{std::nullopt, *arguments.plant_overrides};
  }
  return spec;
}

// A run's dict: its summary (as Python's json reads summary.json), its trace and its fault.
py::dict run_dict(const offline::RunResult& result, const TraceColumns& columns) {
  py::dict run;
  run["summary"] = py::module_::import("json").attr("loads")(result.summary.dump());
  run["trace"] = trace_dict(columns);
  run["fault"] = result.fault;
  return run;
}

// One run: `needlesteer run`'s, the GIL released while it steps.
py::dict run(const Scenario& scenario, const RunArguments& arguments) {
  offline::RunRequest request =
      offline::request_for(run_spec(scenario, arguments), scenario.loaded);
  request.max_steps = arguments.max_steps;
  const TemporaryFolder scratch;
  request.out_dir = arguments.out_dir.value_or(scratch.path);
  TraceColumns columns;
  request.on_step = [&columns](const offline::StepRecord& record) { columns.add(record); };
  offline::RunResult result;
  {
    const py::gil_scoped_release unlocked;
    result = offline::run_insertion(request);
  }
  return run_dict(result, columns);
}

// A Python value as the TOML of an override: true/false, a quoted string, a number.
std::string toml_value(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) {
    return value.cast<bool>() ? "true" : "false";
  }
  if (py::isinstance<py::str>(value)) {
    return nlohmann::json(value.cast<std::string>()).dump();
  }
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return py::repr(value).cast<std::string>();
  }
  throw py::type_error("sweep values are numbers, booleans or strings, not " +
                       py::repr(value).cast<std::string>());
}

// `needlesteer sweep`'s runs, one after another, the GIL released while they step: a list of
// run() dicts, each with its value.
py::list sweep(const Scenario& scenario, const std::string& key, const py::sequence& values,
               const RunArguments& arguments) {
  offline::SweepRequest request;
  request.run = run_spec(scenario, arguments);
  request.key = key;
  for (const py::handle value : values) {
    request.values.push_back(toml_value(value));
  }
  const TemporaryFolder scratch;
  request.out_dir = arguments.out_dir.value_or(scratch.path);
  request.max_steps = arguments.max_steps;
  TraceColumns columns;
  request.on_step = [&columns](const offline::StepRecord& record) { columns.add(record); };
  py::list runs;
  request.on_run = [&columns, &runs, &values](const std::string& /*toml*/,
                                              const offline::RunResult& result) {
    const py::gil_scoped_acquire locked;
    py::dict one = run_dict(result, columns);
    one["value"] = values[runs.size()];
    runs.append(one);
    columns = TraceColumns{};
  };
  {
    const py::gil_scoped_release unlocked;
    offline::run_sweep(request);
  }
  return runs;
}

py::array_t<double> points(const std::vector<Eigen::Vector3d>& p_G_m) {
  py::array_t<double> array({static_cast<py::ssize_t>(p_G_m.size()), py::ssize_t{3}});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t k = 0; k < p_G_m.size(); ++k) {
    for (py::ssize_t i = 0; i < 3; ++i) {
      view(static_cast<py::ssize_t>(k), i) = p_G_m[k](i);
    }
  }
  return array;
}

void define_scenario(py::module_& module) {
  py::class_<Scenario>(module, "Scenario",
                       "A scenario as loaded: the built-in default or a file, with overrides")
      .def_property_readonly("source", [](const Scenario& s) { return s.loaded.source; })
      .def_property_readonly("overrides", [](const Scenario& s) { return s.source.overrides; })
      .def_property_readonly("gel_target_nodes",
                             [](const Scenario& s) { return s.loaded.gel.target_nodes; })
      .def_property_readonly("rate_Hz", [](const Scenario& s) { return s.loaded.run.rate_Hz; })
      .def_property_readonly(
          "waypoints_g_m", [](const Scenario& s) { return points(s.loaded.trajectory.points_G_m); },
          "the path's waypoints in the gel rest frame G (m), one row each")
      .def_property_readonly(
          "path_g_m", [](const Scenario& s) { return points(s.loaded.trajectory.path_G_m); },
          "the path followed: the spline through the waypoints, sampled (G, m)")
      .def("__repr__", [](const Scenario& s) {
        return "<needlesteer.Scenario " + s.loaded.source + " with " +
               std::to_string(s.source.overrides.size()) + " override(s)>";
      });
}

}  // namespace

}  // namespace needlesteer::python

PYBIND11_MODULE(needlesteer, module) {
  using namespace needlesteer::python;
  using py::arg;
  module.doc() =
      "needlesteer: the inverse-FE needle-insertion controller's simulation, from Python "
      "(docs/PYTHON.md)";
  spdlog::set_level(spdlog::level::warn);  // a library's quiet: the runs' info lines are not shown
  py::register_exception<needlesteer::config::ConfigError>(module, "ConfigError", PyExc_ValueError);
  define_scenario(module);
  module.def("load_scenario", &load, arg("file") = py::none(),
             arg("overrides") = std::vector<std::string>{},
             "The built-in default scenario (file None) or a file, with overrides "
             "\"section.key=value\" (TOML values) over it; ConfigError names a bad key or value.");
  const auto run_with = [](const Scenario& scenario, const std::string& controller,
                           const std::string& joints_file,
                           const std::optional<std::vector<std::string>>& plant, int max_steps,
                           const std::optional<std::filesystem::path>& out_dir) {
    return run(scenario, RunArguments{controller, joints_file, plant, max_steps, out_dir});
  };
  module.def("run", run_with, arg("scenario"), arg("controller") = "inverse",
             arg("joints_file") = "", arg("plant") = py::none(), arg("max_steps") = 0,
             arg("out_dir") = py::none(),
             "One insertion (needlesteer run): a dict with 'summary' (summary.json's keys), "
             "'trace' (numpy arrays, one row per step, SI units) and 'fault' ('' when it "
             "completed). plant: overrides of a plant that is not the model (a list, [] for the "
             "model itself). out_dir: where the run's files go (none: not kept).");
  module.def(
      "sweep",
      [](const Scenario& scenario, const std::string& key, const py::sequence& values,
         const std::string& controller, int max_steps,
         const std::optional<std::filesystem::path>& out_dir) {
        return sweep(scenario, key, values,
                     RunArguments{controller, "", std::nullopt, max_steps, out_dir});
      },
      arg("scenario"), arg("key"), arg("values"), arg("controller") = "inverse",
      arg("max_steps") = 0, arg("out_dir") = py::none(),
      "One run per value of a scenario key (needlesteer sweep): a list of run() dicts, each "
      "with its 'value'. out_dir: where the sweep's files go (DIR/KEY=VALUE/ per run, "
      "sweep.csv, sweep.md; none: not kept).");
}
