// A Python environment (rlbridge.run's gymnasium.Env) as a native Environment<S, A>, so that the
// core's Experiment loop and reports run it unchanged. Python hands two callables:
//   reset(seed: int | None) -> flat observation (int64 or float64 ndarray)
//   step(action: flat int64/float64 ndarray) -> (flat observation, reward, terminated, truncated)
// (python/rlbridge/run.py makes them from the env's spaces). The GIL is held only around those
// calls; the agent's C++ runs without it. A Python exception (KeyboardInterrupt from Ctrl-C too)
// is kept in PythonErrors and ends the run; rlbridge.run raises it again once the reports are closed.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/component.h"
#include "python/native/native_agent.h"

namespace rlbridge::python {

namespace nb = nanobind;

// The first Python exception of an rlbridge.run call, and whether Ctrl-C asked the runs to stop.
// Written with the GIL held, so the run thread and the caller never race on it.
struct PythonErrors {
  std::unique_ptr<nb::python_error> first;
  bool interrupted = false;  // KeyboardInterrupt, or another signal handler's exception between steps

  // Keeps the current Python error (the first only) and returns a message for the experiment's log.
  std::string Keep(nb::python_error& error) {
    // "ZeroDivisionError: env broke": the traceback stays with the exception rlbridge.run raises.
    std::string message = nb::cast<std::string>(nb::str(error.type().attr("__name__")));
    if (const std::string text = nb::cast<std::string>(nb::str(error.value())); !text.empty()) message += ": " + text;
    if (error.matches(PyExc_KeyboardInterrupt)) interrupted = true;  // Ctrl-C while Python ran
    if (!first) first = std::make_unique<nb::python_error>(std::move(error));
    return message;
  }
};

template <class S, class A>
class PythonEnvironment final : public Environment<S, A> {
  template <class T>
  using Wide = std::conditional_t<std::is_same_v<T, int>, std::int64_t, double>;

 public:
  // Called with the GIL held. `seed` goes to the first reset only, as Gymnasium's convention is.
  PythonEnvironment(nb::object reset, nb::object step, DescriptionOfSpaces spaces, std::uint64_t seed,
                    PythonErrors& errors)
      : reset_(std::move(reset)), step_(std::move(step)), spaces_(std::move(spaces)), seed_(seed), errors_(errors) {
    this->current_state_.Resize(spaces_.observation.size());
    // One action array for the whole run, rewritten each step (the Python side copies what it keeps).
    auto* data = new Wide<A>[spaces_.action.size()]();
    nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<Wide<A>*>(p); });
    action_data_ = data;
    action_array_ = nb::cast(nb::ndarray<nb::numpy, Wide<A>, nb::ndim<1>>(data, {spaces_.action.size()}, owner));
  }

  ~PythonEnvironment() override {
    nb::gil_scoped_acquire gil;  // runs end on the series' thread, where the GIL is released
    reset_ = nb::object();
    step_ = nb::object();
    action_array_ = nb::object();
  }

  EnvironmentDescription<S, A> Description() const override { return DescriptionFrom<S, A>(spaces_); }

  void StartEpisode() override {
    nb::gil_scoped_acquire gil;
    truncated_ = false;
    try {
      nb::object observation = first_reset_ ? reset_(seed_) : reset_(nb::none());
      first_reset_ = false;
      Read(observation, "reset()");
    } catch (nb::python_error& error) {
      throw std::runtime_error("the Python environment's reset() raised " + errors_.Keep(error));
    }
  }

  double PerformAction(const Action<A>& action) override {
    nb::gil_scoped_acquire gil;
    for (std::size_t i = 0; i < action.Dimensionality(); ++i) action_data_[i] = static_cast<Wide<A>>(action[i]);
    double reward = 0;
    try {
      nb::tuple result = nb::cast<nb::tuple>(step_(action_array_));
      if (result.size() != 4) throw std::runtime_error("step() must return 4 values");
      Read(result[0], "step()");
      reward = nb::cast<double>(result[1]);
      this->current_state_.SetTerminal(nb::cast<bool>(result[2]));
      truncated_ = nb::cast<bool>(result[3]);
    } catch (nb::python_error& error) {
      throw std::runtime_error("the Python environment's step() raised " + errors_.Keep(error));
    }
    if (std::isnan(reward)) throw std::runtime_error("the Python environment's step() returned a NaN reward");
    // Ctrl-C: Python's handler runs here (the run is on the main thread, rlbridge.run makes sure);
    // the run then stops after this step, reports complete, and rlbridge.run raises it.
    if (!errors_.interrupted && PyErr_CheckSignals() != 0) {
      nb::python_error error;
      errors_.Keep(error);
      errors_.interrupted = true;
    }
    return reward;
  }

  bool EpisodeTruncated() const override { return truncated_; }

 private:
  void Read(nb::handle observation, const char* call) {
    using Array = nb::ndarray<const Wide<S>, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
    Array array;
    if (!nb::try_cast(observation, array) || array.shape(0) != spaces_.observation.size())
      throw std::runtime_error(std::string("the Python environment's ") + call + " gave an observation that is not " +
                               std::to_string(spaces_.observation.size()) + " flat " +
                               (std::is_same_v<S, int> ? "int64" : "float64") + " elements");
    for (std::size_t i = 0; i < spaces_.observation.size(); ++i) {
      const Wide<S> value = array(i);
      if constexpr (std::is_same_v<S, double>) {
        if (std::isnan(value))
          throw std::runtime_error(std::string("the Python environment's ") + call + " gave NaN in observation element " +
                                   std::to_string(i));
      }
      // Ints index an agent's tables: one outside the space must not reach it.
      if constexpr (std::is_same_v<S, int>) {
        const Bound& bound = spaces_.observation[i];
        if ((bound.min && value < *bound.min) || (bound.max && value > *bound.max))
          throw std::runtime_error(std::string("the Python environment's ") + call + " gave observation element " +
                                   std::to_string(i) + " = " + std::to_string(value) +
                                   ", outside its observation space");
      }
      this->current_state_[i] = static_cast<S>(value);
    }
  }

  nb::object reset_, step_, action_array_;
  Wide<A>* action_data_ = nullptr;
  DescriptionOfSpaces spaces_;
  std::uint64_t seed_;
  PythonErrors& errors_;
  bool first_reset_ = true;
  bool truncated_ = false;
};

}  // namespace rlbridge::python
