// The name tables of the enumerations (core/enum_names.hpp): every value has one name, the names
// are unique, the C++ name functions read the same table, unknown names are refused.

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "visualservo/camera/camera.hpp"
#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/estimation/pose_estimate.hpp"
#include "visualservo/estimation/posit.hpp"
#include "visualservo/features/feature_base.hpp"
#include "visualservo/servo/scheme.hpp"
#include "visualservo/servo/servo_options.hpp"
#include "visualservo/servo/servo_status.hpp"
#include "visualservo/simulation/simulation_status.hpp"

namespace vs = visualservo;

template <typename E>
void expect_round_trip(int count) {
  std::set<std::string> names;
  int n = 0;
  for (const auto& entry : vs::EnumNames<E>::table) {
    EXPECT_EQ(vs::enum_from_name<E>(entry.name), entry.value);
    EXPECT_STREQ(vs::enum_name(entry.value), entry.name);
    names.insert(entry.name);
    ++n;
  }
  EXPECT_EQ(n, count);
  EXPECT_EQ(static_cast<int>(names.size()), count);  // unique names
  for (int v = 0; v < count; ++v) {                  // every value of the enum is in the table
    EXPECT_STRNE(vs::enum_name(static_cast<E>(v)), "unknown");
  }
  try {
    vs::enum_from_name<E>("no such name");
    ADD_FAILURE() << "an unknown name was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(std::string(vs::EnumNames<E>::argument) + ": unknown ", 0), 0u) << what;
    EXPECT_NE(what.find(vs::enum_name_list<E>()), std::string::npos) << what;
  }
}

TEST(EnumNames, EveryTableIsABijectionOnItsEnum) {
  expect_round_trip<vs::Scheme>(15);
  expect_round_trip<vs::InteractionChoice>(3);
  expect_round_trip<vs::ControlStatus>(4);
  expect_round_trip<vs::PoseStatus>(6);
  expect_round_trip<vs::PositMethod>(3);
  expect_round_trip<vs::ModelKind>(3);
  expect_round_trip<vs::NoiseKind>(3);
  expect_round_trip<vs::SimulationStatus>(10);
  expect_round_trip<vs::ServoStatus>(5);
  expect_round_trip<vs::ThreeDSource>(2);
  expect_round_trip<vs::Configuration>(2);
  expect_round_trip<vs::Projector>(2);
  expect_round_trip<vs::LensModel>(2);
  expect_round_trip<vs::RobustKind>(3);
}

TEST(EnumNames, TheNameFunctionsReadTheTables) {
  EXPECT_EQ(vs::scheme_from_name("pose_fp"), vs::Scheme::kPoseFp);
  EXPECT_STREQ(vs::scheme_name(vs::Scheme::kPbvsObject), "pbvs_object");
  EXPECT_EQ(std::string(vs::scheme_names()), vs::enum_name_list<vs::Scheme>());
  EXPECT_EQ(vs::interaction_choice_from_name("mean"), vs::InteractionChoice::kMean);
  EXPECT_STREQ(vs::control_status_name(vs::ControlStatus::kIllConditioned), "ill_conditioned");
  EXPECT_STREQ(vs::to_string(vs::PoseStatus::kBehindCamera), "behind_camera");
  EXPECT_STREQ(vs::to_string(vs::ModelKind::kCoplanar), "coplanar");
  EXPECT_STREQ(vs::status_name(vs::SimulationStatus::kLeftFieldOfView), "left_field_of_view");
  EXPECT_STREQ(vs::servo_status_name(vs::ServoStatus::kNonFinite), "non_finite");
  EXPECT_EQ(vs::three_d_source_from_name("estimated"), vs::ThreeDSource::kEstimated);
  EXPECT_THROW(vs::scheme_from_name("IBVS"), std::invalid_argument);
}
