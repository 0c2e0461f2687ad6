// The options' field lists (core/option_fields.hpp): every field visited once, in a fixed order,
// and validation naming the field it refuses.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "visualservo/simulation/simulation_options.hpp"

namespace vs = visualservo;

namespace {

std::vector<std::string> field_names(const vs::SimulationOptions& o) {
  std::vector<std::string> names;
  vs::visit_fields(o, [&](const vs::FieldInfo& f, const auto&) { names.emplace_back(f.name); });
  return names;
}

}  // namespace

TEST(OptionFields, TheSimulationListIsTheServoListThenItsOwnEachNameOnce) {
  const vs::SimulationOptions o;
  std::vector<std::string> servo;
  vs::visit_fields(o.servo,
                   [&](const vs::FieldInfo& f, const auto&) { servo.emplace_back(f.name); });
  const std::vector<std::string> all = field_names(o);
  ASSERT_GT(all.size(), servo.size());
  EXPECT_TRUE(std::equal(servo.begin(), servo.end(), all.begin()));
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size());
  vs::visit_fields(
      o, [&](const vs::FieldInfo& f, const auto&) { EXPECT_NE(std::string(f.doc), "") << f.name; });
}

TEST(OptionFields, TheVisitorReachesTheMembersThemselves) {
  vs::SimulationOptions o;
  vs::visit_fields(o, [](const vs::FieldInfo& f, auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
      if (std::string(f.name) == "dt") value = 0.125;
      if (std::string(f.name) == "max_linear_speed") value = 0.25;
    }
  });
  EXPECT_EQ(o.dt, 0.125);
  EXPECT_EQ(o.servo.max_linear_speed, 0.25);
}

TEST(OptionFields, EveryCheckedNumberRefusesNanNamingItself) {
  const vs::SimulationOptions defaults;
  vs::validate_options(defaults);  // the defaults are valid
  int checked = 0;
  for (const std::string& name : field_names(defaults)) {
    vs::SimulationOptions o;
    bool is_number = false;
    vs::visit_fields(o, [&](const vs::FieldInfo& f, auto& value) {
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
        if (name == f.name && f.check != vs::FieldCheck::kNone) {
          value = std::numeric_limits<double>::quiet_NaN();
          is_number = true;
        }
      }
    });
    if (!is_number) continue;
    ++checked;
    try {
      vs::validate_options(o);
      ADD_FAILURE() << name << ": NaN accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << e.what();
    }
  }
  EXPECT_GE(checked, 20);
}
