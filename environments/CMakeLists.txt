# environments/: one component per file pair, knowing only core/.
# An OBJECT library, so every object file (and the registration at its bottom) reaches the program
# that links it; a static archive would let the linker drop components nothing references by name.
add_library(rlbridge_environments OBJECT
  grid.cc
)
target_link_libraries(rlbridge_environments PUBLIC rlbridge_core)

# Kimura's robot, the continuous labyrinth and the triple inverted pendulum (Eigen for its solve).
target_sources(rlbridge_environments PRIVATE
  kimura_robot.cc
  continuous_labyrinth.cc
  triple_inverted_pendulum.cc
)
target_link_libraries(rlbridge_environments PUBLIC Eigen3::Eigen)
