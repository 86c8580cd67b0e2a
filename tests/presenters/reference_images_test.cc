// Every presenter against its stored reference PNGs, one test per fixed state (fixed_states.cc).
#include <gtest/gtest.h>

#include "environments/presenters/presenter.h"
#include "tests/presenters/fixed_states.h"
#include "tests/presenters/rendered_image.h"

namespace rlbridge::testing {
namespace {

class ReferenceImage : public ::testing::TestWithParam<FixedState> {};

TEST_P(ReferenceImage, MatchesTheStoredReference) {
  const auto environment = GetParam().make();
  const auto presenter = MakePresenter(GetParam().environment, *environment);
  ASSERT_NE(presenter, nullptr) << GetParam().environment << " has no presenter";
  ExpectMatchesReference(*presenter, GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(Presenters, ReferenceImage, ::testing::ValuesIn(FixedStates()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(Presenters, EveryEnvironmentOfTheLibraryHasOne) {
  for (const char* name : {"grid", "cart-pole-swing-up", "acrobot", "mountain-car", "kimura-robot",
                           "robot-weightlifting", "continuous-labyrinth", "triple-inverted-pendulum", "half-cheetah",
                           "octopus", "double-inverted-pendulum", "coffee", "CartPole-v1", "MountainCar-v0",
                           "MountainCarContinuous-v0", "Acrobot-v1", "Pendulum-v1"})
    EXPECT_TRUE(HasPresenter(name)) << name;
}

}  // namespace
}  // namespace rlbridge::testing
