# environments/: one component per file pair, knowing only core/.
# An OBJECT library, so every object file (and the registration at its bottom) reaches the program
# that links it; a static archive would let the linker drop components nothing references by name.
add_library(rlbridge_environments OBJECT
  acrobot.cc
  cart_pole_swing_up.cc
  classic_acrobot.cc
  classic_cart_pole.cc
  classic_mountain_car.cc
  classic_mountain_car_continuous.cc
  classic_pendulum.cc
  coffee.cc
  continuous_labyrinth.cc
  double_inverted_pendulum.cc
  grid.cc
  half_cheetah.cc
  half_cheetah/chain.cc
  half_cheetah/walker.cc
  kimura_robot.cc
  mountain_car.cc
  octopus.cc
  octopus/arm.cc
  octopus/configuration.cc
  octopus/tasks.cc
  robot_weightlifting.cc
  triple_inverted_pendulum.cc
)
# Each source is one component with its own file-private constants (kTwoPi, kJointColour, ...), so
# a unity build (tools/setup/build.sh) would make them collide: this target compiles file by file.
set_target_properties(rlbridge_environments PROPERTIES UNITY_BUILD OFF)
# Eigen: fixed-size state vectors and the small dense solves of environments/numerics/.
target_link_libraries(rlbridge_environments PUBLIC rlbridge_core Eigen3::Eigen)
# tinyxml2: the octopus arm's configuration is the benchmark's XML (environments/octopus/configuration.cc).
find_package(tinyxml2 REQUIRED)
target_link_libraries(rlbridge_environments PRIVATE tinyxml2::tinyxml2)
# The Gymnasium classic-control five reproduce NumPy's arithmetic bit for bit: no a*b+c may become an FMA.
set_source_files_properties(classic_acrobot.cc classic_cart_pole.cc classic_mountain_car.cc
  classic_mountain_car_continuous.cc classic_pendulum.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
