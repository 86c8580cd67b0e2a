#include "tests/presenters/fixed_states.h"

#include <numbers>
#include <vector>

#include "core/rng.h"
#include "environments/acrobot.h"
#include "environments/cart_pole_swing_up.h"
#include "environments/classic_acrobot.h"
#include "environments/classic_cart_pole.h"
#include "environments/classic_mountain_car.h"
#include "environments/classic_mountain_car_continuous.h"
#include "environments/classic_pendulum.h"
#include "environments/coffee.h"
#include "environments/continuous_labyrinth.h"
#include "environments/double_inverted_pendulum.h"
#include "environments/grid.h"
#include "environments/kimura_robot.h"
#include "environments/mountain_car.h"
#include "environments/robot_weightlifting.h"
#include "environments/triple_inverted_pendulum.h"

namespace rlbridge::testing {

namespace {

constexpr double kPi = std::numbers::pi;

// Steps the environment with a fresh stream of a fixed seed (the same state on every call), then
// leaves it bound to a stream that outlives it; presenters draw nothing.
template <class E>
void StepSeeded(E& environment, const auto& steps) {
  SeededRng rng(1, "environment");
  environment.BindRng(rng);
  steps();
  static SeededRng outliving(1, "unused");
  environment.BindRng(outliving);
}

}  // namespace

std::vector<FixedState> FixedStates() {
  return {
      {"grid-simple", "grid",
       [] {
         auto grid = std::make_unique<Grid>();
         grid->PlaceAt(0, 10);  // bottom-left corner: start and walker in one cell
         return grid;
       }},
      {"grid-cichosz-phd", "grid",
       [] {
         auto grid = std::make_unique<Grid>();
         grid->Parameters().Resolve("grid_type", "grid").SetText("cichosz-phd");
         grid->ParametersChanged();
         grid->StartEpisode();                 // the fixed start (2, 6)
         grid->PerformAction(Action<int>{3});  // one step up the map, to (2, 5)
         return grid;
       }},
      {"cart-pole-swing-up-hanging", "cart-pole-swing-up",
       [] {
         auto cart_pole = std::make_unique<CartPoleSwingUp>();
         cart_pole->StartEpisodeAt(0, 0, kPi, 0);
         return cart_pole;
       }},
      {"cart-pole-swing-up-leaning", "cart-pole-swing-up",
       [] {
         auto cart_pole = std::make_unique<CartPoleSwingUp>();
         cart_pole->StartEpisodeAt(1, 0, 0.4, 0);  // right of centre, pole 23° right of upright
         return cart_pole;
       }},
      {"acrobot-hanging", "acrobot",
       [] {
         auto acrobot = std::make_unique<Acrobot>();
         acrobot->PlaceAt(3 * kPi / 2, 0, 0, 0);
         return acrobot;
       }},
      {"acrobot-bent", "acrobot",
       [] {
         auto acrobot = std::make_unique<Acrobot>();
         acrobot->PlaceAt(kPi / 4, 0, kPi / 2, 0);  // link 1 up-right at 45°, link 2 up-left
         return acrobot;
       }},
      {"mountain-car-valley", "mountain-car",
       [] {
         auto car = std::make_unique<MountainCar>();
         car->PlaceAt(-kPi / 6, 0);  // the valley floor: sin(3p) = -1
         return car;
       }},
      {"mountain-car-slope", "mountain-car",
       [] {
         auto car = std::make_unique<MountainCar>();
         car->PlaceAt(0.2, 0.03);
         return car;
       }},
      // The Gymnasium classic-control five, placed with their test-only SetState.
      {"CartPole-v1-upright", "CartPole-v1",
       [] {
         auto env = std::make_unique<CartPoleV1>();
         env->SetState(std::vector<double>{0, 0, 0, 0});
         return env;
       }},
      {"CartPole-v1-leaning", "CartPole-v1",
       [] {
         auto env = std::make_unique<CartPoleV1>();
         env->SetState(std::vector<double>{1.2, 0, 0.15, 0});  // right of centre, 8.6° right of upright
         return env;
       }},
      {"MountainCar-v0-valley", "MountainCar-v0",
       [] {
         auto env = std::make_unique<MountainCarV0>();
         env->SetState(std::vector<double>{-kPi / 6, 0});
         return env;
       }},
      {"MountainCar-v0-near-goal", "MountainCar-v0",
       [] {
         auto env = std::make_unique<MountainCarV0>();
         env->SetState(std::vector<double>{0.4, 0.03});
         return env;
       }},
      {"MountainCarContinuous-v0-start", "MountainCarContinuous-v0",
       [] {
         auto env = std::make_unique<MountainCarContinuousV0>();
         env->SetState(std::vector<double>{-0.5, 0});
         return env;
       }},
      {"MountainCarContinuous-v0-left-slope", "MountainCarContinuous-v0",
       [] {
         auto env = std::make_unique<MountainCarContinuousV0>();
         env->SetState(std::vector<double>{-1.0, -0.02});
         return env;
       }},
      {"Acrobot-v1-hanging", "Acrobot-v1",
       [] {
         auto env = std::make_unique<AcrobotV1>();
         env->SetState(std::vector<double>{0, 0, 0, 0});
         return env;
       }},
      {"Acrobot-v1-bent", "Acrobot-v1",
       [] {
         auto env = std::make_unique<AcrobotV1>();
         env->SetState(std::vector<double>{kPi / 2, kPi / 4, 0, 0});  // link 1 level to the right, link 2 up 45°
         return env;
       }},
      {"Pendulum-v1-upright", "Pendulum-v1",
       [] {
         auto env = std::make_unique<PendulumV1>();
         env->SetState(std::vector<double>{0, 0});
         return env;
       }},
      {"Pendulum-v1-pushed", "Pendulum-v1",
       [] {
         auto env = std::make_unique<PendulumV1>();
         env->SetState(std::vector<double>{2.5, 1});
         env->PerformAction(Action<double>{1.5});  // the last torque shows as an arc
         return env;
       }},
      {"kimura-robot-start", "kimura-robot",
       [] {
         auto robot = std::make_unique<KimurasRobot>();
         robot->StartEpisode();  // arm raised, tip in the air
         return robot;
       }},
      {"kimura-robot-tip-down", "kimura-robot",
       [] {
         auto robot = std::make_unique<KimurasRobot>();
         robot->StartEpisode();
         // Both joints down to their limits, then the elbow opens until the tip digs in and tilts
         // the box (the tip gets at most ~2 units below the ground, so the tilt is small).
         StepSeeded(*robot, [&] {
           for (int step = 0; step < 4; ++step) robot->PerformAction(Action<int>{0});
           for (int step = 0; step < 20 && !robot->TipOnGround(); ++step) robot->PerformAction(Action<int>{1});
         });
         return robot;
       }},
      {"robot-weightlifting-hanging", "robot-weightlifting",
       [] {
         auto arm = std::make_unique<RobotWeightlifting>();
         arm->StartEpisodeWithLoad(3);  // joints at (1, 0), (1, -1), (0, -1)
         return arm;
       }},
      {"robot-weightlifting-lifting", "robot-weightlifting",
       [] {
         auto arm = std::make_unique<RobotWeightlifting>();
         arm->StartEpisodeWithLoad(0);
         Action<double> torques;
         torques.Resize(3);
         torques[0] = 50, torques[1] = 20, torques[2] = 10;
         for (int step = 0; step < 4; ++step) arm->PerformAction(torques);
         return arm;
       }},
      {"double-inverted-pendulum-tilted", "double-inverted-pendulum",
       [] {
         auto pendulum = std::make_unique<DoubleInvertedPendulum>();
         DoubleInvertedPendulum::Vector6 state;
         state << 0.8, 0.3, -0.5, 0, 0, 0;  // cart right of centre, lower link right, upper link left
         pendulum->PlaceAt(state);
         return pendulum;
       }},
      {"double-inverted-pendulum-hanging", "double-inverted-pendulum",
       [] {
         auto pendulum = std::make_unique<DoubleInvertedPendulum>();
         DoubleInvertedPendulum::Vector6 state;
         state << -1.5, kPi, kPi, 0, 0, 0;
         pendulum->PlaceAt(state);
         return pendulum;
       }},
      {"coffee-start", "coffee",
       [] {
         auto coffee = std::make_unique<Coffee>();
         coffee->PlaceAt(1 << Coffee::kOffice | 1 << Coffee::kRaining);
         return coffee;
       }},
      {"coffee-everything", "coffee",
       [] {
         auto coffee = std::make_unique<Coffee>();  // in the café, every other variable true
         coffee->PlaceAt(Coffee::kStateCount - 1 - (1 << Coffee::kOffice));
         return coffee;
       }},
      {"continuous-labyrinth-lower", "continuous-labyrinth",
       [] {
         auto labyrinth = std::make_unique<ContinuousLabyrinth>();
         labyrinth->PlaceAt(5, 2, 0.5, 0.3);
         return labyrinth;
       }},
      {"continuous-labyrinth-upper-left", "continuous-labyrinth",
       [] {
         auto labyrinth = std::make_unique<ContinuousLabyrinth>();
         labyrinth->PlaceAt(2, 9, 0, -0.5);  // above the horizontal wall, moving into it
         return labyrinth;
       }},
      {"triple-inverted-pendulum-upright", "triple-inverted-pendulum",
       [] {
         auto pendulum = std::make_unique<TripleInvertedPendulum>();
         pendulum->StartEpisode();
         return pendulum;
       }},
      {"triple-inverted-pendulum-tilted", "triple-inverted-pendulum",
       [] {
         auto pendulum = std::make_unique<TripleInvertedPendulum>();
         pendulum->PlaceAt({0.4, 0.2, -0.15, 0.3}, TripleInvertedPendulum::Vector4::Zero());
         return pendulum;
       }},
  };
}

}  // namespace rlbridge::testing
