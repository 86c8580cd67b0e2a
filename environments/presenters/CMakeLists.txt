# environments/presenters/: one presenter per environment, drawing its state with cairo.
# An OBJECT library, like environments/, so every registration reaches the program that links it.
add_library(rlbridge_presenters OBJECT
  acrobot_presenter.cc
  cart_pole_swing_up_presenter.cc
  cart_with_links.cc
  classic_control_presenters.cc
  coffee_presenter.cc
  continuous_labyrinth_presenter.cc
  double_inverted_pendulum_presenter.cc
  grid_presenter.cc
  half_cheetah_presenter.cc
  kimura_robot_presenter.cc
  mountain_car_presenter.cc
  octopus_presenter.cc
  presenter.cc
  render.cc
  robot_weightlifting_presenter.cc
  triple_inverted_pendulum_presenter.cc
  world_view.cc
)
# Each source is one component with its own file-private constants (kTwoPi, kJointColour, ...), so
# a unity build (tools/setup/build.sh) would make them collide: this target compiles file by file.
set_target_properties(rlbridge_presenters PROPERTIES UNITY_BUILD OFF)
# Programs link rlbridge_environments themselves (the objects of an OBJECT library reach only
# targets that link it directly).
target_link_libraries(rlbridge_presenters PUBLIC rlbridge_core Eigen3::Eigen PkgConfig::Cairo PkgConfig::Png)
