// Parameters: typed values with defaults; every bad value is an error naming component and parameter.
#include <sonoservo/runtime/parameters.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace sonoservo::runtime {
namespace {

Parameters fromYaml(const std::string& yaml) { return Parameters("servo", YAML::Load(yaml)); }

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "";
}

TEST(Parameters, GivenValuesWinOverDefaults) {
  auto p = fromYaml("{gain: 0.7, mode: model_free, rate: 1000, normalise: true, s_star: [1, 2.5]}");
  EXPECT_DOUBLE_EQ(p.declare<double>("gain", 0.5), 0.7);
  EXPECT_EQ(p.declare<std::string>("mode", "model_based"), "model_free");
  EXPECT_EQ(p.declare<int>("rate", 500), 1000);
  EXPECT_TRUE(p.declare<bool>("normalise", false));
  EXPECT_EQ(p.declare<std::vector<double>>("s_star", {}), (std::vector<double>{1, 2.5}));
  EXPECT_DOUBLE_EQ(p.declare<double>("absent", -3.0), -3.0);
  EXPECT_NO_THROW(p.rejectUndeclared());
}

TEST(Parameters, WrongTypeNamesTheParameter) {
  auto p = fromYaml("{gain: fast}");
  const auto message = errorOf([&] { p.declare<double>("gain", 0.5); });
  EXPECT_NE(message.find("servo"), std::string::npos) << message;
  EXPECT_NE(message.find("'gain'"), std::string::npos) << message;
}

TEST(Parameters, FailedCheckNamesTheParameterAndTheRule) {
  auto p = fromYaml("{gain: -1, mode: sideways}");
  const auto gain = errorOf([&] { p.declare<double>("gain", 0.5, check::positive<double>()); });
  EXPECT_NE(gain.find("'gain' must be > 0"), std::string::npos) << gain;
  const auto mode = errorOf([&] { p.declare<std::string>("mode", "a", check::oneOf({"model_based", "model_free"})); });
  EXPECT_NE(mode.find("'mode' must be one of model_based, model_free"), std::string::npos) << mode;
}

TEST(Parameters, NonFiniteNumbersAreRejected) {
  auto p = fromYaml("{gain: .nan}");
  EXPECT_NE(errorOf([&] { p.declare<double>("gain", 0.5); }).find("finite"), std::string::npos);
  auto q = fromYaml("{}");
  EXPECT_THROW(q.declare<double>("gain", std::numeric_limits<double>::infinity()), ParameterError);
}

// A parameter whose default comes from a file read later: given -> checked value, absent -> nothing.
TEST(Parameters, OptionalParametersAreCheckedWhenGivenAndEmptyOtherwise) {
  auto p = fromYaml("{timeout: 0.3, bad: -2}");
  EXPECT_EQ(p.declareOptional<double>("timeout", check::positive<double>()), std::optional<double>(0.3));
  EXPECT_EQ(p.declareOptional<double>("absent", check::positive<double>()), std::nullopt);
  EXPECT_NE(errorOf([&] { p.declareOptional<double>("bad", check::positive<double>()); }).find("'bad' must be > 0"),
            std::string::npos);
  EXPECT_NO_THROW(p.rejectUndeclared()) << "optional parameters count as declared";
}

TEST(Parameters, UndeclaredParametersAreListed) {
  auto p = fromYaml("{gain: 1, gian: 2, lamda: 3}");
  p.declare<double>("gain", 0.5);
  const auto message = errorOf([&] { p.rejectUndeclared(); });
  EXPECT_NE(message.find("'gian'"), std::string::npos) << message;
  EXPECT_NE(message.find("'lamda'"), std::string::npos) << message;
}

TEST(Parameters, NonMapParametersAreRejected) {
  EXPECT_THROW(Parameters("servo", YAML::Load("[1, 2]")), ParameterError);
  EXPECT_NO_THROW(Parameters("servo", YAML::Node()));
}

}  // namespace
}  // namespace sonoservo::runtime
