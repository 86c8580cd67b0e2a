// The C++ side of the Gymnasium oracle (classic_control_oracle_test.py): runs one classic-control
// environment from a plan read on stdin and prints what each command produced, every number with
// %.17g so that a double survives the trip exactly. Independent of the Python binding.
//
// Plan, one command per line:
//   env NAME                 CartPole-v1, MountainCar-v0, MountainCarContinuous-v0, Acrobot-v1, Pendulum-v1
//   param NAME VALUE         a parameter (before the first state/seed), e.g. param g 9.81
//   state V...               SetState: prints "obs O..."
//   seed S                   SeedLikeGymnasium(S) then StartEpisode: prints "obs O..."
//   reset                    StartEpisode (the seeded generator continues): prints "obs O..."
//   step A                   PerformAction: prints "step REWARD TERMINATED O..."
// A bad line ends the program with status 2 and a message naming the line.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "environments/classic_acrobot.h"
#include "environments/classic_cart_pole.h"
#include "environments/classic_mountain_car.h"
#include "environments/classic_mountain_car_continuous.h"
#include "environments/classic_pendulum.h"

namespace rlbridge {
namespace {

template <class S>
void PrintValues(const State<S>& state) {
  for (std::size_t i = 0; i < state.Dimensionality(); ++i) std::printf(" %.17g", static_cast<double>(state[i]));
  std::printf("\n");
}

template <class Env>
void Run(std::istream& in) {
  using A = typename Env::ActionType;
  Env env;
  bool started = false;
  Action<A> action;
  action.Resize(1);
  std::string line;
  for (int number = 2; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string command;
    if (!(words >> command)) continue;
    try {
      if (command == "param") {
        std::string name, value;
        if (started || !(words >> name >> value)) throw std::invalid_argument("param NAME VALUE, before any state or seed");
        env.Parameters().Resolve(name, "oracle").SetText(value);
        env.ParametersChanged();
      } else if (command == "state") {
        std::vector<double> values;
        for (double v; words >> v;) values.push_back(v);
        env.SetState(values);
        started = true;
        std::printf("obs");
        PrintValues(env.CurrentState());
      } else if (command == "seed" || command == "reset") {
        if (command == "seed") {
          unsigned long long seed = 0;
          if (!(words >> seed)) throw std::invalid_argument("seed S with S a non-negative integer");
          env.SeedLikeGymnasium(seed);
        }
        env.StartEpisode();
        started = true;
        std::printf("obs");
        PrintValues(env.CurrentState());
      } else if (command == "step") {
        A a{};
        if (!(words >> a)) throw std::invalid_argument("step A with A a number");
        action.SetSingleValue(a);
        const double reward = env.PerformAction(action);
        std::printf("step %.17g %d", reward, env.CurrentState().IsTerminal() ? 1 : 0);
        PrintValues(env.CurrentState());
      } else {
        throw std::invalid_argument("unknown command '" + command + "' (param, state, seed, reset, step)");
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "classic_control_oracle: plan line %d '%s': %s\n", number, line.c_str(), e.what());
      std::exit(2);
    }
  }
}

}  // namespace
}  // namespace rlbridge

int main() {
  std::string first, name;
  if (!(std::cin >> first >> name) || first != "env") {
    std::fprintf(stderr, "classic_control_oracle: the plan starts with 'env NAME'\n");
    return 2;
  }
  std::string rest;
  std::getline(std::cin, rest);
  std::setvbuf(stdout, nullptr, _IOFBF, 1 << 16);
  if (name == "CartPole-v1") rlbridge::Run<rlbridge::CartPoleV1>(std::cin);
  else if (name == "MountainCar-v0") rlbridge::Run<rlbridge::MountainCarV0>(std::cin);
  else if (name == "MountainCarContinuous-v0") rlbridge::Run<rlbridge::MountainCarContinuousV0>(std::cin);
  else if (name == "Acrobot-v1") rlbridge::Run<rlbridge::AcrobotV1>(std::cin);
  else if (name == "Pendulum-v1") rlbridge::Run<rlbridge::PendulumV1>(std::cin);
  else {
    std::fprintf(stderr, "classic_control_oracle: no classic-control environment '%s'\n", name.c_str());
    return 2;
  }
  return 0;
}
