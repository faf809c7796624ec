// The slam module's one options surface (slam/options.hpp): the defaults are
// the working settings, the JSON file round-trips exactly, and bad files or
// values are refused with the key named.
#include "horopter/slam/options.hpp"
#include "horopter/slam/stereo_slam.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "error_of.hpp"

using namespace horopter::slam;

namespace {

using test_util::error_of;

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}

}  // namespace

TEST(SlamOptions, DefaultsAreTheSettingsTheResultsWereMeasuredWith) {
  // What the slam program and the integration test used to set by hand.
  const SlamOptions o;
  EXPECT_EQ(o.filter.variant, Variant::ErrorState);
  EXPECT_EQ(o.filter.image_border, 6.0);
  EXPECT_EQ(o.filter.max_failures, 6);      // the front end's former delete_after_failures
  EXPECT_EQ(o.filter.keep_if_matched, 15);  // the front end's former keep_if_matched
  EXPECT_EQ(o.filter.max_features, 400);
  EXPECT_EQ(o.front_end.evict_unseen_after, 0);  // off: the established features stay (the loop's)
  EXPECT_EQ(o.front_end.matcher.d_min, -110);
  EXPECT_EQ(o.front_end.matcher.d_max, 150);
  EXPECT_EQ(o.front_end.matcher.min_score, 0.9);
  EXPECT_EQ(o.front_end.matcher.uniqueness, 0.2);
  EXPECT_EQ(o.front_end.matcher.subpixel_iterations, 0);  // match_epipolar: parabola only
  const Eigen::Matrix<double, 12, 12> P = o.initial.covariance();
  EXPECT_DOUBLE_EQ(P(0, 0), 1e-8);
  EXPECT_DOUBLE_EQ(P(3, 3), 1e-8);
  EXPECT_DOUBLE_EQ(P(6, 6), 0.05 * 0.05);
  EXPECT_DOUBLE_EQ(P(11, 11), 0.05 * 0.05);
  EXPECT_EQ((P - Eigen::Matrix<double, 12, 12>(P.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NO_THROW(validate(o));
}

TEST(SlamOptions, JsonRoundTripIsExact) {
  SlamOptions o;
  o.filter.variant = Variant::Motor;
  o.filter.sigma_accel = 0.1 + 0.2;  // not a short decimal: must come back bit for bit
  o.filter.inverse_depth_beyond = 7.5;
  o.front_end.matcher.min_score = 1.0 / 3.0;
  o.front_end.max_depth = 11.25;
  o.initial.sigma_velocity = 0.07;
  const std::string text = to_json(o);
  const SlamOptions back = slam_options_from_json(text);
  EXPECT_EQ(to_json(back), text);
  EXPECT_EQ(back.filter.variant, Variant::Motor);
  EXPECT_EQ(back.filter.sigma_accel, 0.1 + 0.2);
  EXPECT_EQ(back.front_end.matcher.min_score, 1.0 / 3.0);
  // Infinity (never inverse depth, the default) is written as "inf".
  const std::string def = to_json(SlamOptions{});
  EXPECT_NE(def.find("\"inverse_depth_beyond\": \"inf\""), std::string::npos) << def;
  EXPECT_TRUE(std::isinf(slam_options_from_json(def).filter.inverse_depth_beyond));
  EXPECT_EQ(to_json(slam_options_from_json(def)), def);
  // A file with some fields keeps the defaults of the others.
  const SlamOptions part = slam_options_from_json(R"({"filter": {"max_features": 120}})");
  EXPECT_EQ(part.filter.max_features, 120);
  EXPECT_EQ(part.filter.max_failures, 6);
  EXPECT_EQ(to_json(part), replace(def, "\"max_features\": 400", "\"max_features\": 120"));
  // Through a file.
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / ("horopter_slam_options_" + std::to_string(::getpid()) + ".json");
  write_slam_options(f, o);
  EXPECT_EQ(to_json(read_slam_options(f)), text);
  std::filesystem::remove(f);
}

TEST(SlamOptions, BadFilesNameTheKey) {
  const std::string def = to_json(SlamOptions{});
  struct Case {
    std::string from, to, key, what;
  };
  const Case cases[] = {
      {"\"max_failures\": 6", "\"max_failurs\": 6", "filter.max_failurs", "not a known key"},
      {"\"min_score\": 0.9", "\"min_scor\": 0.9", "front_end.matcher.min_scor", "not a known key"},
      {"\"max_failures\": 6", "\"max_failures\": 6.5", "filter.max_failures", "must be an integer"},
      {"\"max_failures\": 6", "\"max_failures\": \"6\"", "filter.max_failures", "must be an integer"},
      {"\"variant\": \"error_state\"", "\"variant\": \"error-state\"", "filter.variant", "must be one of error_state"},
      {"\"left_right_check\": true", "\"left_right_check\": 1", "front_end.matcher.left_right_check", "true or false"},
      {"\"sigma_accel\": 2.0", "\"sigma_accel\": \"fast\"", "filter.sigma_accel", "must be a number"},
  };
  for (const Case& c : cases) {
    const auto [what, value] = error_of<horopter::InvalidArgument>([&] { (void)slam_options_from_json(replace(def, c.from, c.to)); });
    EXPECT_EQ(value, c.key) << what;
    EXPECT_NE(what.find("slam options: key '" + c.key + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(c.what), std::string::npos) << what;
  }
  // A top-level key that is not an options group.
  EXPECT_EQ(error_of<horopter::InvalidArgument>([] { (void)slam_options_from_json(R"({"filtre": {}})"); }).value, "filtre");
  // Syntax error: line and column.
  const auto [what, value] = error_of<horopter::IoError>([] { (void)slam_options_from_json("{\n  \"filter\": {,}\n}", "x.json"); });
  EXPECT_EQ(value.rfind("line 2", 0), 0u) << what;
  EXPECT_NE(what.find("x.json"), std::string::npos) << what;
  EXPECT_THROW((void)read_slam_options("/nonexistent/options.json"), horopter::IoError);
}

TEST(SlamOptions, ValuesOutOfRangeAreRefusedWithTheFieldNamed) {
  auto message = [](const std::string& json) {
    return error_of<horopter::InvalidArgument>([&] { (void)slam_options_from_json(json); }).what;
  };
  EXPECT_NE(message(R"({"filter": {"max_failures": 0}})").find("FilterOptions: max_failures must be >= 1 (0)"),
            std::string::npos)
      << message(R"({"filter": {"max_failures": 0}})");
  EXPECT_NE(message(R"({"filter": {"gate_probability": 1.5}})").find("gate_probability"), std::string::npos);
  EXPECT_NE(message(R"({"front_end": {"evict_unseen_after": -1}})").find("evict_unseen_after must be >= 0 (-1)"),
            std::string::npos)
      << message(R"({"front_end": {"evict_unseen_after": -1}})");
  EXPECT_NE(message(R"({"front_end": {"max_depth": 0.1}})").find("max_depth must be > min_depth"), std::string::npos);
  // The front end's matcher is an epipolar one: the rectified-only fields are refused.
  const std::string m = message(R"({"front_end": {"matcher": {"shiftable_windows": 1}}})");
  EXPECT_NE(m.find("FrontEndOptions: matcher: "), std::string::npos) << m;
  EXPECT_NE(m.find("shiftable_windows"), std::string::npos) << m;
  const std::string g = message(R"({"front_end": {"matcher": {"subpixel_iterations": 5}}})");
  EXPECT_NE(g.find("subpixel_iterations"), std::string::npos) << g;
  EXPECT_EQ(variant_from_string("motor"), Variant::Motor);
  EXPECT_THROW((void)variant_from_string("ekf"), horopter::InvalidArgument);
}
