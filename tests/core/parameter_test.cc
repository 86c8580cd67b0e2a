#include "core/parameter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rlbridge {
namespace {

using ::testing::HasSubstr;

enum class Selection { kGreedy, kSoftmax };

class Policy : public Parametrized {
 public:
  Parameter<double> temperature{this, "temperature", 1.0, {0, {}}, "softmax temperature"};
};

class Learner : public Parametrized {
 public:
  Learner() { Parameters().AddChild("policy", &policy); }
  Parameter<double> alpha{this, "alpha", 0.1, {0, 1}, "learning rate"};
  Parameter<double> gamma{this, "gamma", 0.9, {0, 1}, "discount"};
  Parameter<double> epsilon{this, "epsilon", 0.1, {0, 0.5}, "exploration rate"};
  Parameter<int> table_size{this, "table_size", 10, {1, {}}, "rows"};
  Parameter<bool> trace{this, "trace", false, "eligibility traces"};
  Parameter<std::string> label{this, "label", "run", "free text"};
  Choice<Selection> selection{this, "selection", Selection::kGreedy,
                              {{"greedy", Selection::kGreedy}, {"softmax", Selection::kSoftmax}}, "policy"};
  Policy policy;
};

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ParameterTest, DeclarationsRegisterThemselvesInDeclarationOrder) {
  Learner learner;
  EXPECT_EQ(learner.Parameters().Paths(),
            (std::vector<std::string>{"alpha", "gamma", "epsilon", "table_size", "trace", "label", "selection",
                                      "policy.temperature"}));
}

TEST(ParameterTest, SetsEveryTypeFromText) {
  Learner learner;
  learner.Parameters().Resolve("alpha", "learner").SetText("0.25");
  learner.Parameters().Resolve("table_size", "learner").SetText("+42");
  learner.Parameters().Resolve("trace", "learner").SetText("true");
  learner.Parameters().Resolve("label", "learner").SetText("hello world");
  learner.Parameters().Resolve("selection", "learner").SetText("softmax");
  learner.Parameters().Resolve("policy.temperature", "learner").SetText("1e-3");
  EXPECT_EQ(learner.alpha.Get(), 0.25);
  EXPECT_EQ(learner.table_size.Get(), 42);
  EXPECT_TRUE(learner.trace.Get());
  EXPECT_EQ(learner.label.Get(), "hello world");
  EXPECT_EQ(learner.selection.Get(), Selection::kSoftmax);
  EXPECT_EQ(learner.policy.temperature.Get(), 0.001);
}

TEST(ParameterTest, UnknownNameSuggestsTheClosestAndListsAll) {
  Learner learner;
  EXPECT_EQ(ErrorOf([&] { learner.Parameters().Resolve("alpah", "q-learning"); }),
            "no parameter 'alpah' on q-learning; did you mean 'alpha'? (alpha, gamma, epsilon, table_size, trace, "
            "label, selection, policy.temperature)");
  EXPECT_THAT(ErrorOf([&] { learner.Parameters().Resolve("policy.temprature", "q-learning"); }),
              HasSubstr("did you mean 'policy.temperature'?"));
  EXPECT_THAT(ErrorOf([&] { learner.Parameters().Resolve("zzzzzzzz", "q-learning"); }),
              ::testing::Not(HasSubstr("did you mean")));
}

TEST(ParameterTest, OutOfBoundsValueIsRejectedAndLeavesTheValue) {
  Learner learner;
  EXPECT_EQ(ErrorOf([&] { learner.epsilon.SetText("0.7"); }), "0.7 is outside [0, 0.5] (exploration rate)");
  EXPECT_EQ(ErrorOf([&] { learner.table_size.SetText("0"); }), "0 is outside [1, inf) (rows)");
  EXPECT_THAT(ErrorOf([&] { learner.alpha.SetText("nan"); }), HasSubstr("outside [0, 1]"));
  EXPECT_EQ(learner.epsilon.Get(), 0.1);
}

TEST(ParameterTest, MalformedTextNamesWhatWasExpected) {
  Learner learner;
  EXPECT_EQ(ErrorOf([&] { learner.alpha.SetText("0.1x"); }), "'0.1x' is not a number");
  EXPECT_EQ(ErrorOf([&] { learner.table_size.SetText("2.5"); }), "'2.5' is not an integer");
  EXPECT_EQ(ErrorOf([&] { learner.trace.SetText("maybe"); }), "'maybe' is not true or false");
  EXPECT_EQ(ErrorOf([&] { learner.selection.SetText("random"); }), "'random' is not one of greedy|softmax");
  EXPECT_EQ(ErrorOf([&] { learner.table_size.SetText("99999999999"); }),
            "'99999999999' is out of the range of an integer");
}

TEST(ParameterTest, CheckValidatesWithoutStoring) {
  Learner learner;
  learner.alpha.Check("0.5");
  EXPECT_EQ(learner.alpha.Get(), 0.1);
  EXPECT_THROW(learner.alpha.Check("2"), ParameterError);
}

TEST(ParameterTest, DescribeListsTypeDefaultDomainAndNestedPaths) {
  Learner learner;
  learner.alpha.Set(0.5);
  auto infos = learner.Parameters().Describe("agent.");
  ASSERT_EQ(infos.size(), 8u);
  EXPECT_EQ(infos[0].path, "agent.alpha");
  EXPECT_EQ(infos[0].type, "double");
  EXPECT_EQ(infos[0].value, "0.5");
  EXPECT_EQ(infos[0].default_value, "0.1");
  EXPECT_EQ(infos[0].domain, "[0, 1]");
  EXPECT_EQ(infos[0].description, "learning rate");
  EXPECT_EQ(infos[6].domain, "greedy|softmax");
  EXPECT_EQ(infos[7].path, "agent.policy.temperature");
}

TEST(ParameterTest, DoublesRoundTripThroughText) {
  Learner learner;
  learner.alpha.Set(0.1 + 0.2);
  Learner copy;
  copy.Parameters().CopyValuesFrom(learner.Parameters());
  EXPECT_EQ(copy.alpha.Get(), 0.1 + 0.2);
}

TEST(ParameterTest, CopyValuesCoversNestedSets) {
  Learner learner;
  learner.policy.temperature.Set(3.5);
  learner.selection.Set(Selection::kSoftmax);
  Learner copy;
  copy.Parameters().CopyValuesFrom(learner.Parameters());
  EXPECT_EQ(copy.policy.temperature.Get(), 3.5);
  EXPECT_EQ(copy.selection.Get(), Selection::kSoftmax);
}

}  // namespace
}  // namespace rlbridge
