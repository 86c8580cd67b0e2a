// Kimura's crawling robot (dotRL KimurasRobot, COMPONENTS.md §4.3; H. Kimura and S. Kobayashi,
// "An analysis of actor/critic algorithms using eligibility traces", ICML 1998): a box with a
// two-link arm on its front edge. The arm's tip, when it is below the ground, tilts the box about its
// rear corner; dragging the grounded tip backwards pulls the box forward.
//
// Geometry in the robot's own units (the box is 32 x 18); arm angles in degrees, a time unit per step.
//   observation  [arc0, arc1], the shoulder and elbow angles, arc0 in [-4, 35], arc1 in [-120, 10]
//   actions      0: (-12, -12), 1: (-12, +12), 2: (+12, -12), 3: (+12, +12) target joint speeds
//                (degrees per time unit); each gets U[-4, 4) noise and is clipped to +-12
//   step         one time unit in substeps of internal_time_discretization: the arcs move and are
//                clipped to their limits, then the tip position is refreshed
//   reward       forward distance of the box this step (see below)
//                - unary_action_penalty * (|noisy command - clipped command| summed over the joints)
//                - no_move_penalty if neither joint moved (both pushing into their limits)
//   episode      never terminal; starts at arc0 = 20, arc1 = -110 (arm raised, tip in the air)
//
// §8 quirks, decided (the `compatibility` parameter restores dotRL's behaviour for its traces):
// * #6 dotRL's locomotion term is always 0: it compared the tip's x with a copy taken right after
//   the previous refresh, before the next one. Here the tip is refreshed first and the term is the
//   shrinking of the rear-corner-to-tip distance while the tip is on the ground at both ends of a
//   substep (the tip holds, the box slides forward by that much), so the robot can learn to crawl.
//   The distance is reported as `distance` in both modes; "dotrl" leaves it out of the reward.
// * #2 dotRL's StartEpisode did not refresh the observation (the first one of an episode was the
//   last one of the previous episode, [0, 0] at first); here it shows the start arcs.
// * #7 dotRL described actions 0..4 and crashed on 4; only 0..3 are described and accepted, others
//   are refused with an error.
// dotRL gives no state bounds (only averages and deviations); the joint limits are the bounds, and
// the reward bounds follow from the arm's fastest tip speed (kMaxTipSpeed).
#pragma once

#include "core/component.h"

namespace rlbridge {

class KimurasRobot final : public Environment<double, int> {
 public:
  static constexpr double kBodyLength = 32, kBodyHeight = 18;   // robot units; rear corner at (0, 0)
  static constexpr double kUpperArm = 32, kForearm = 18;        // l0 and l1, robot units
  static constexpr double kMinArc0 = -4, kMaxArc0 = 35;         // degrees
  static constexpr double kMinArc1 = -120, kMaxArc1 = 10;       // degrees
  static constexpr double kStartArc0 = 20, kStartArc1 = -110;   // degrees
  static constexpr double kMaxJointSpeed = 12;                  // degrees per time unit
  static constexpr double kNoise = 4;                           // commands get U[-kNoise, kNoise)
  static constexpr int kActionCount = 4;
  // No movement: (d arc0)^2 + (d arc1)^2 below this (degrees^2) earns no_move_penalty (dotRL's test).
  static constexpr double kNoMoveThreshold = 1e-10;
  // Fastest tip: both joints at full speed, the tip at most l0 + l1 from the shoulder and l1 from
  // the elbow, so |d tip / dt| <= (l0 + 2 l1) * maxV (in radians per time unit): robot units per step.
  static constexpr double kMaxTipSpeed = (kUpperArm + 2 * kForearm) * kMaxJointSpeed * 3.14159265358979323846 / 180;

  enum class Compatibility { kFixed, kDotRL };

  KimurasRobot();
  EnvironmentDescription<double, int> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<int>& action) override;

  double Arc0() const { return arc0_; }
  double Arc1() const { return arc1_; }
  // Forward distance of the box this episode, in robot units (counted in both modes).
  double Distance() const { return distance_; }
  bool TipOnGround() const { return tip_on_ground_; }

 private:
  // Recomputes the tip from the arcs: whether it is below the ground and its distance from the rear
  // corner (the ground contact about which the box tilts).
  void RefreshTip();
  void Observe();

  Parameter<double> discount_{this, "discount", 0.9, {0, 1}, "discount factor", Changeable::kBeforeStart};
  Parameter<double> unary_action_penalty_{this, "unary_action_penalty", 0.1, {0, 1},
                                          "penalty per degree/time unit of a command clipped to +-12",
                                          Changeable::kBeforeStart};
  Parameter<double> no_move_penalty_{this, "no_move_penalty", 1, {0, 1},
                                     "penalty for a step in which neither joint moves", Changeable::kBeforeStart};
  Parameter<double> internal_time_discretization_{this, "internal_time_discretization", 0.05, {0.001, 0.1},
                                                  "substep length in time units (a step is one time unit)"};
  Choice<Compatibility> compatibility_{this,
                                       "compatibility",
                                       Compatibility::kFixed,
                                       {{"fixed", Compatibility::kFixed}, {"dotrl", Compatibility::kDotRL}},
                                       "fixed: crawling is rewarded and episodes start observed; dotrl: dotRL's "
                                       "zero locomotion reward and stale first observation (§8 #2, #6)",
                                       Changeable::kBeforeStart};

  double arc0_ = kStartArc0, arc1_ = kStartArc1;
  bool tip_on_ground_ = false;
  double tip_reach_ = 0;  // |tip - rear corner|, robot units
  double distance_ = 0;
};

}  // namespace rlbridge
