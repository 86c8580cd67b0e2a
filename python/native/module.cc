// rlbridge._native: NativeEnvironment and NativeVectorEnvironment for Python, and the presenter's
// picture as an H x W x 3 uint8 array. python/rlbridge/ turns these into Gymnasium environments;
// the checks here are the last line: whatever Python passes, a bad buffer raises, never crashes.
#include <cairo.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

#include <chrono>
#include <cstring>
#include <memory>

#include "environments/presenters/presenter.h"
#include "environments/presenters/render.h"
#include "python/native/bindings.h"
#include "python/native/native_environment.h"
#include "python/native/native_vector_environment.h"

namespace nb = nanobind;

namespace rlbridge::python {
namespace {

using AnyArray = nb::ndarray<nb::c_contig, nb::device::cpu>;

// Throws TypeError/ValueError unless `array` holds `rows` x `columns` elements of the problem
// type's dtype (int64 for int elements, float64 for double); rows 0 means one unbatched row.
void CheckArray(const AnyArray& array, bool int_elements, std::size_t rows, std::size_t columns, const char* what) {
  const bool dtype_ok = int_elements ? array.dtype() == nb::dtype<std::int64_t>() : array.dtype() == nb::dtype<double>();
  if (!dtype_ok) throw nb::type_error((std::string(what) + " must be " + (int_elements ? "int64" : "float64")).c_str());
  const std::size_t want = (rows ? rows : 1) * columns;
  if (array.size() != want)
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(array.size()) + " elements; expected " +
                                std::to_string(want));
}

}  // namespace

nb::dict ParameterValues(const Component& component) {
  nb::dict values;
  for (const ParameterInfo& info : component.Parameters().Describe()) values[info.path.c_str()] = info.value;
  return values;
}

namespace {

nb::dict SpacesDict(const NativeSpaces& spaces) {
  auto bounds = [](const std::vector<Bound>& dimensions) {
    nb::list rows;
    for (const Bound& bound : dimensions) rows.append(nb::make_tuple(bound.min, bound.max));
    return rows;
  };
  nb::dict out;
  out["observation_type"] = spaces.problem_type.state == ElementType::kInt ? "int" : "double";
  out["action_type"] = spaces.problem_type.action == ElementType::kInt ? "int" : "double";
  out["observation"] = bounds(spaces.observation);
  out["action"] = bounds(spaces.action);
  out["reward"] = nb::make_tuple(spaces.reward.min, spaces.reward.max);
  out["discount"] = spaces.discount;
  return out;
}

// The presenter's drawing on a cairo image surface, copied into RGB bytes (cairo's RGB24 is one
// native-endian 32-bit word per pixel, 0x00RRGGBB).
nb::ndarray<nb::numpy, std::uint8_t, nb::ndim<3>> Render(Presenter& presenter, int width, int height) {
  if (width < 1 || width > kMaxCanvasSide || height < 1 || height > kMaxCanvasSide)
    throw std::invalid_argument("render size " + std::to_string(width) + " x " + std::to_string(height) +
                                " is outside [1, " + std::to_string(kMaxCanvasSide) + "] pixels");
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), &cairo_destroy);
  PaintFrame(cr.get(), presenter, width, height);
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("render: cairo failed: ") + cairo_status_to_string(cairo_status(cr.get())));
  cairo_surface_flush(surface.get());
  auto* pixels = new std::uint8_t[static_cast<std::size_t>(width) * height * 3];
  nb::capsule owner(pixels, [](void* p) noexcept { delete[] static_cast<std::uint8_t*>(p); });
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    std::uint8_t* out = pixels + static_cast<std::size_t>(y) * width * 3;
    for (int x = 0; x < width; ++x) {
      out[3 * x] = static_cast<std::uint8_t>(row[x] >> 16);
      out[3 * x + 1] = static_cast<std::uint8_t>(row[x] >> 8);
      out[3 * x + 2] = static_cast<std::uint8_t>(row[x]);
    }
  }
  return nb::ndarray<nb::numpy, std::uint8_t, nb::ndim<3>>(
      pixels, {static_cast<std::size_t>(height), static_cast<std::size_t>(width), 3}, owner);
}

// One environment with its presenter (made on first render).
struct EnvironmentHandle {
  std::unique_ptr<NativeEnvironment> environment;
  std::unique_ptr<Presenter> presenter;
};

template <class T>
nb::object NewArray(std::size_t size) {
  auto* data = new T[size]();
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return nb::cast(nb::ndarray<nb::numpy, T, nb::ndim<1>>(data, {size}, owner));
}

}  // namespace

void BindEnvironments(nb::module_& module) {
  nb::class_<EnvironmentHandle>(module, "Environment",
                                "One rlbridge environment: reset/step on flat int64 or float64 arrays.")
      .def("__init__",
           [](EnvironmentHandle* self, const std::string& name, const std::map<std::string, std::string>& parameters) {
             new (self) EnvironmentHandle{NativeEnvironment::Make(name, parameters), nullptr};
           },
           nb::arg("name"), nb::arg("parameters") = std::map<std::string, std::string>{})
      .def_prop_ro("name", [](EnvironmentHandle& self) { return self.environment->Name(); })
      .def_prop_ro("spaces", [](EnvironmentHandle& self) { return SpacesDict(self.environment->Spaces()); })
      .def_prop_ro("has_presenter", [](EnvironmentHandle& self) { return HasPresenter(self.environment->Name()); })
      .def("parameters", [](EnvironmentHandle& self) { return ParameterValues(self.environment->Environment()); })
      .def("seed", [](EnvironmentHandle& self, std::uint64_t seed) { self.environment->Seed(seed); })
      .def("reset",
           [](EnvironmentHandle& self) {
             const NativeSpaces& spaces = self.environment->Spaces();
             const bool int_state = spaces.problem_type.state == ElementType::kInt;
             nb::object array = int_state ? NewArray<std::int64_t>(spaces.observation.size())
                                          : NewArray<double>(spaces.observation.size());
             auto view = nb::cast<AnyArray>(array);
             self.environment->Reset(view.data());
             return array;
           })
      .def("step",
           [](EnvironmentHandle& self, AnyArray action) {
             const NativeSpaces& spaces = self.environment->Spaces();
             CheckArray(action, spaces.problem_type.action == ElementType::kInt, 0, spaces.action.size(), "action");
             self.environment->CheckAction(action.data());
             const bool int_state = spaces.problem_type.state == ElementType::kInt;
             nb::object array = int_state ? NewArray<std::int64_t>(spaces.observation.size())
                                          : NewArray<double>(spaces.observation.size());
             auto view = nb::cast<AnyArray>(array);
             bool terminal = false;
             const double reward = self.environment->Step(action.data(), view.data(), terminal);
             return nb::make_tuple(array, reward, terminal);
           },
           nb::arg("action"))
      // The Discrete fast path of RlbridgeEnv.step: a Python int straight into the one int action
      // element, without building an array (the bounds are checked here as for step()).
      .def("step_int",
           [](EnvironmentHandle& self, std::int64_t action) {
             const NativeSpaces& spaces = self.environment->Spaces();
             if (spaces.problem_type.action != ElementType::kInt || spaces.action.size() != 1)
               throw std::invalid_argument(self.environment->Name() + " does not take a single int action");
             self.environment->CheckAction(&action);
             const bool int_state = spaces.problem_type.state == ElementType::kInt;
             nb::object array = int_state ? NewArray<std::int64_t>(spaces.observation.size())
                                          : NewArray<double>(spaces.observation.size());
             auto view = nb::cast<AnyArray>(array);
             bool terminal = false;
             const double reward = self.environment->Step(&action, view.data(), terminal);
             return nb::make_tuple(array, reward, terminal);
           },
           nb::arg("action"))
      .def("reported", [](EnvironmentHandle& self) { return self.environment->Reported(); })
      .def("render",
           [](EnvironmentHandle& self, int width, int height) {
             if (!self.presenter) {
               self.presenter = MakePresenter(self.environment->Name(), self.environment->Environment());
               if (!self.presenter)
                 throw std::invalid_argument(self.environment->Name() + " has no presenter to render with");
             }
             return Render(*self.presenter, width, height);
           },
           nb::arg("width") = 400, nb::arg("height") = 400)
      // The C++ step's own time, without Python: what `env.step` from Python is measured against
      // (tests/bench/python/env_step_speed.py). Steps `steps` times cycling through the rows of
      // `actions` (checked, as a Python step checks them), starting a new episode after a terminal
      // state or `max_episode_steps` steps (0: no limit); returns seconds per step. Seed it first.
      .def("time_steps",
           [](EnvironmentHandle& self, AnyArray actions, std::int64_t steps, std::int64_t max_episode_steps) {
             NativeEnvironment& environment = *self.environment;
             const NativeSpaces& spaces = environment.Spaces();
             const bool int_actions = spaces.problem_type.action == ElementType::kInt;
             const std::size_t columns = spaces.action.size();
             if (columns == 0 || actions.size() == 0 || actions.size() % columns)
               throw std::invalid_argument("actions has " + std::to_string(actions.size()) +
                                           " elements; expected rows of " + std::to_string(columns));
             CheckArray(actions, int_actions, actions.size() / columns, columns, "actions");
             if (steps < 1) throw std::invalid_argument("steps " + std::to_string(steps) + " is below 1");
             const std::size_t rows = actions.size() / columns, row_bytes = columns * 8;  // int64 or double
             const auto* data = static_cast<const char*>(actions.data());
             std::vector<double> observation(spaces.observation.size());  // int64 and double are both 8 bytes
             nb::gil_scoped_release release;
             environment.Reset(observation.data());
             std::int64_t episode_steps = 0;
             const auto start = std::chrono::steady_clock::now();
             for (std::int64_t step = 0; step < steps; ++step) {
               const void* action = data + static_cast<std::size_t>(step) % rows * row_bytes;
               environment.CheckAction(action);
               bool terminal = false;
               environment.Step(action, observation.data(), terminal);
               if (terminal || (max_episode_steps > 0 && ++episode_steps >= max_episode_steps)) {
                 environment.Reset(observation.data());
                 episode_steps = 0;
               }
             }
             return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                    static_cast<double>(steps);
           },
           nb::arg("actions"), nb::arg("steps"), nb::arg("max_episode_steps") = 0);

  nb::class_<NativeVectorEnvironment>(module, "VectorEnvironment",
                                      "N environments of one name stepped in C++ into preallocated arrays.")
      .def(nb::init<const std::string&, const std::map<std::string, std::string>&, int, std::int64_t, int>(),
           nb::arg("name"), nb::arg("parameters"), nb::arg("num_envs"), nb::arg("max_episode_steps") = 0,
           nb::arg("threads") = 1)
      .def_prop_ro("num_envs", &NativeVectorEnvironment::NumEnvs)
      .def_prop_ro("threads", &NativeVectorEnvironment::Threads)
      .def_prop_ro("spaces", [](NativeVectorEnvironment& self) { return SpacesDict(self.Spaces()); })
      .def("reset",
           [](NativeVectorEnvironment& self, const std::vector<std::optional<std::uint64_t>>& seeds,
              std::uint64_t fallback) {
             nb::gil_scoped_release release;
             self.Reset(seeds, fallback);
           },
           nb::arg("seeds"), nb::arg("fallback_seed"))
      .def("step",
           [](NativeVectorEnvironment& self, AnyArray actions) {
             CheckArray(actions, self.IntActions(), static_cast<std::size_t>(self.NumEnvs()),
                        self.Spaces().action.size(), "actions");
             const void* data = actions.data();
             nb::gil_scoped_release release;  // the actions array is kept alive by the caller's reference
             return self.Step(data);
           },
           nb::arg("actions"))
      .def("reported",
           [](NativeVectorEnvironment& self, int i) { return self.At(i).Reported(); }, nb::arg("index"))
      .def_prop_ro("reported_names", &NativeVectorEnvironment::ReportedNames)
      .def_prop_ro("has_presenter", [](NativeVectorEnvironment& self) { return HasPresenter(self.At(0).Name()); })
      // A presenter per call: it draws the environment's current state and holds nothing worth
      // keeping, and render() of N frames costs far more than making N presenters.
      .def("render",
           [](NativeVectorEnvironment& self, int i, int width, int height) {
             NativeEnvironment& environment = self.At(i);
             std::unique_ptr<Presenter> presenter = MakePresenter(environment.Name(), environment.Environment());
             if (!presenter) throw std::invalid_argument(environment.Name() + " has no presenter to render with");
             return Render(*presenter, width, height);
           },
           nb::arg("index"), nb::arg("width") = 400, nb::arg("height") = 400)
      .def_prop_ro("reported_values",
                   [](NativeVectorEnvironment& self) {
                     return nb::ndarray<nb::numpy, double, nb::ndim<2>>(
                         self.ReportedValues(), {self.ReportedNames().size(), static_cast<std::size_t>(self.NumEnvs())},
                         nb::find(&self));
                   })
      .def_prop_ro("reported_present",
                   [](NativeVectorEnvironment& self) {
                     return nb::ndarray<nb::numpy, bool, nb::ndim<2>>(
                         self.ReportedPresent(), {self.ReportedNames().size(), static_cast<std::size_t>(self.NumEnvs())},
                         nb::find(&self));
                   })
      // The output buffers, as views that keep this object alive (no copy, valid until the next call).
      .def_prop_ro("observations",
                   [](NativeVectorEnvironment& self) -> nb::object {
                     const std::size_t n = static_cast<std::size_t>(self.NumEnvs()), d = self.Spaces().observation.size();
                     nb::handle owner = nb::find(&self);
                     if (self.IntObservations())
                       return nb::cast(nb::ndarray<nb::numpy, std::int64_t, nb::ndim<2>>(
                           static_cast<std::int64_t*>(self.Observations()), {n, d}, owner));
                     return nb::cast(nb::ndarray<nb::numpy, double, nb::ndim<2>>(static_cast<double*>(self.Observations()),
                                                                                 {n, d}, owner));
                   })
      .def_prop_ro("rewards",
                   [](NativeVectorEnvironment& self) {
                     return nb::ndarray<nb::numpy, double, nb::ndim<1>>(
                         self.Rewards(), {static_cast<std::size_t>(self.NumEnvs())}, nb::find(&self));
                   })
      .def_prop_ro("terminated",
                   [](NativeVectorEnvironment& self) {
                     return nb::ndarray<nb::numpy, bool, nb::ndim<1>>(
                         self.Terminated(), {static_cast<std::size_t>(self.NumEnvs())}, nb::find(&self));
                   })
      .def_prop_ro("truncated", [](NativeVectorEnvironment& self) {
        return nb::ndarray<nb::numpy, bool, nb::ndim<1>>(self.Truncated(), {static_cast<std::size_t>(self.NumEnvs())},
                                                         nb::find(&self));
      });
}

}  // namespace rlbridge::python

NB_MODULE(_native, module) {
  module.doc() = "rlbridge's registry and environments, native (the Python package rlbridge wraps them for Gymnasium)";
  rlbridge::python::BindRegistry(module);
  rlbridge::python::BindEnvironments(module);
  rlbridge::python::BindAgents(module);
}
