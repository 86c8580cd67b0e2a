// Mountain car (dotRL MountainCar, COMPONENTS.md §4.4): an underpowered car in a valley must rock
// back and forth to reach the goal on the right hilltop. Sutton & Barto (1998), "Reinforcement
// Learning: An Introduction", example 8.2; the hill is y = sin(3p), so gravity pulls with cos(3p).
//
// Decisions (COMPONENTS.md §8):
// * #3, observation: dotRL observed [p, v²], losing the velocity's sign. observation=velocity
//   (default) observes [p, v] inside the described [min, max]; observation=squared-velocity is
//   dotRL's, described as [0, max(min_velocity², max_velocity²)].
// * #2, start_observation: dotRL's StartEpisode did not refresh the observation, so an episode's
//   first observation was the previous episode's last (or [0, 0]). fresh (default) observes the
//   new start; stale is dotRL's (the golden traces begin from it), except that the stale
//   observation's terminal flag is cleared, so the new episode can run.
// * dotRL drew one unused number per step for a noise term of amplitude 0; that draw is not made.
// * An action outside 0..2 is refused (std::invalid_argument); dotRL accelerated by (a - 1) for
//   any a.
// * The discount is a parameter (dotRL fixed it at 0.9).
#pragma once

#include "core/component.h"

namespace rlbridge {

class MountainCar final : public Environment<double, int> {
 public:
  static constexpr double kStartPositionSpread = 0.25;  // the start position is initial ± 0.125
  static constexpr double kStartVelocitySpread = 0.025;  // the start velocity is initial ± 0.0125
  enum class Observation { kVelocity, kSquaredVelocity };
  enum class StartObservation { kFresh, kStale };

  MountainCar();
  EnvironmentDescription<double, int> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;
  // Refuses (ParameterError) bounds that are the wrong way round.
  void ParametersChanged() override;

  // Puts the car at (position, velocity); the observation follows unless start_observation=stale.
  void PlaceAt(double position, double velocity);
  double Position() const { return position_; }
  double Velocity() const { return velocity_; }

 private:
  void Observe();

  Parameter<double> min_position_{this, "min_position", -1.2, {}, "left wall (position units)"};
  Parameter<double> max_position_{this, "max_position", 0.6, {}, "right end of the track"};
  Parameter<double> min_velocity_{this, "min_velocity", -0.07, {}, "velocity floor (position units per step)"};
  Parameter<double> max_velocity_{this, "max_velocity", 0.07, {}, "velocity ceiling (position units per step)"};
  Parameter<double> goal_position_{this, "goal_position", 0.5, {}, "reaching it ends the episode"};
  Parameter<double> acceleration_factor_{this, "acceleration_factor", 0.001, {},
                                         "velocity change per step of full throttle"};
  Parameter<double> gravity_factor_{this, "gravity_factor", -0.0025, {}, "velocity change per step from the slope"};
  Parameter<double> hill_peak_frequency_{this, "hill_peak_frequency", 3, {}, "the hill is sin(frequency * position)"};
  Parameter<double> reward_per_step_{this, "reward_per_step", -1, {}, "reward of a step that does not reach the goal"};
  Parameter<double> reward_at_goal_{this, "reward_at_goal", 0, {}, "reward of the step that reaches the goal"};
  Parameter<double> initial_position_{this, "initial_position", -0.5, {}, "centre of the start positions"};
  Parameter<double> initial_velocity_{this, "initial_velocity", 0, {}, "centre of the start velocities"};
  Parameter<double> discount_factor_{this, "discount_factor", 0.9, {0, 1}, "discount factor (dotRL: fixed 0.9)",
                                     Changeable::kBeforeStart};
  Choice<Observation> observation_{this,
                                   "observation",
                                   Observation::kVelocity,
                                   {{"velocity", Observation::kVelocity},
                                    {"squared-velocity", Observation::kSquaredVelocity}},
                                   "observe [p, v], or dotRL's [p, v²] (§8 #3)",
                                   Changeable::kBeforeStart};
  Choice<StartObservation> start_observation_{this,
                                              "start_observation",
                                              StartObservation::kFresh,
                                              {{"fresh", StartObservation::kFresh}, {"stale", StartObservation::kStale}},
                                              "observe the start of an episode, or keep dotRL's stale one (§8 #2)"};

  double position_ = 0, velocity_ = 0;
  double max_position_reached_ = 0;
};

}  // namespace rlbridge
