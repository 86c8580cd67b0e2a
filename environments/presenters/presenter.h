// Presenters draw the current state of one environment on a cairo context (COMPONENTS.md §2.10):
//
//   auto presenter = MakePresenter("cart-pole-swing-up", experiment->EnvironmentComponent());
//   if (presenter) WritePng(*presenter, 400, 400, "frame.png");   // environments/presenters/render.h
//
// A presenter keeps a reference to the environment it was made for and reads its state on every
// Draw, so one presenter follows an environment through a whole run. It knows nothing of agents,
// loops or files; render.h turns its drawing into PNG or SVG. Each presenter is one header + one
// source, registered at the bottom of the source with
//
//   RLBRIDGE_REGISTER_PRESENTER(rlbridge::GridPresenter, "grid");
//
// which makes `rlbridge list` say that the environment has one. Like agents/ and environments/, the
// presenters are an OBJECT library so every registration reaches the program.
#pragma once

#include <cairo.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/component.h"

namespace rlbridge {

class Presenter {  // draws the current state of the environment it was made for
 public:
  virtual ~Presenter() = default;
  // Draws on cr, whose device covers [0, width] x [0, height] (device units, y down), over a canvas
  // the caller has already cleared. Leaves cr's state (transformation, source, line width) as found.
  virtual void Draw(cairo_t* cr, double width, double height) = 0;
  // Also draw what this agent knows where the presenter can (the grid: a tabular agent's state
  // values as colours and greedy actions as arrows, core/tabular_values.h); nullptr: stop. The
  // agent must outlive the presenter or the next call. Presenters without an overlay ignore it.
  virtual void ShowAgentValues(const Component* /*agent*/) {}
};

// A presenter for the named environment drawing `environment`, or nullptr if that name has none.
// Throws std::invalid_argument if `environment` is not of the class the presenter draws.
std::unique_ptr<Presenter> MakePresenter(std::string_view environment_name, const Component& environment);
bool HasPresenter(std::string_view environment_name);
// The environment names that have a presenter, sorted.
std::vector<std::string> PresentedEnvironments();

namespace presenters_detail {
using PresenterFactory = std::unique_ptr<Presenter> (*)(const Component& environment);
bool AddPresenter(std::string environment_name, PresenterFactory make);
}  // namespace presenters_detail

// Casts the environment a presenter was made for to the class it draws, or throws
// std::invalid_argument naming both (a presenter registered under the wrong name, or a caller
// passing the agent).
template <class Concrete>
const Concrete& PresentedAs(const Component& environment, std::string_view presenter_name) {
  if (const auto* concrete = dynamic_cast<const Concrete*>(&environment)) return *concrete;
  throw std::invalid_argument(std::string(presenter_name) + " presenter: the component given is not the environment it draws");
}

// A double parameter of the environment, found once by name: presenters read geometry (track ends,
// link lengths) through it, so a change made during a run shows in the next frame. Throws
// std::logic_error if the environment has no such double parameter (a presenter out of date).
const Parameter<double>& DoubleParameterOf(const Component& environment, std::string_view name);

}  // namespace rlbridge

#define RLBRIDGE_PRESENTER_CONCAT2(a, b) a##b
#define RLBRIDGE_PRESENTER_CONCAT(a, b) RLBRIDGE_PRESENTER_CONCAT2(a, b)
// PresenterClass needs a constructor taking `const Component&` (the environment to draw).
#define RLBRIDGE_REGISTER_PRESENTER(PresenterClass, environment_name)                                       \
  static const bool RLBRIDGE_PRESENTER_CONCAT(rlbridge_registered_presenter_, __COUNTER__) =                \
      ::rlbridge::presenters_detail::AddPresenter(                                                        \
          environment_name, [](const ::rlbridge::Component& environment) -> std::unique_ptr<::rlbridge::Presenter> { \
            return std::make_unique<PresenterClass>(environment);                                          \
          })
