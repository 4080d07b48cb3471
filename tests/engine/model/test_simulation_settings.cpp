// SPDX-License-Identifier: GPL-3.0-or-later
// The scene's run choices (engine/model/simulation_settings.hpp): every enumerator's file name
// parses back to it, the names are the scene file's and the CLI's (DESIGN.md section 4), an
// unknown or differently-cased name is refused, display names are distinct, and the
// compared controllers are the other three in the workbench's order.
#include <QTest>

#include <cctype>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "posturelab/model/simulation_settings.hpp"

using namespace posturelab;

namespace {

/// Each value's name parses back to it, the names and display names are distinct, and the
/// file names are `expected`.
template <class Enum, class Parse>
void roundTrip(const std::vector<Enum>& values, Parse parse, const std::vector<std::string>& expected) {
  std::set<std::string> names, shown;
  std::vector<std::string> got;
  for (const Enum value : values) {
    const std::string name(toString(value));
    got.push_back(name);
    const std::optional<Enum> back = parse(name);
    QVERIFY2(back.has_value() && *back == value, name.c_str());
    names.insert(name);
    shown.insert(std::string(displayName(value)));
    std::string upper = name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    QVERIFY2(!parse(upper).has_value(), upper.c_str());  // the file's names are lower case
  }
  QCOMPARE(got, expected);
  QCOMPARE(names.size(), values.size());
  QCOMPARE(shown.size(), values.size());
  QVERIFY(!parse("").has_value());
  QVERIFY(!parse("no-such-name").has_value());
}

}  // namespace

class TestSimulationSettings : public QObject {
  Q_OBJECT

 private slots:
  void everyNameParsesBack() {
    roundTrip<ControllerType>({kAllControllers.begin(), kAllControllers.end()}, controllerTypeFromString,
                              {"feedforward", "pd", "open-loop", "computed-torque"});
    roundTrip<IntegratorType>({IntegratorType::Euler, IntegratorType::SemiImplicitEuler, IntegratorType::Rk4},
                              integratorTypeFromString, {"euler", "semi-implicit-euler", "rk4"});
    roundTrip<PlantType>({kAllPlants.begin(), kAllPlants.end()}, plantTypeFromString, {"rigid", "box2d"});
    roundTrip<TimingProfile>({TimingProfile::BangBang, TimingProfile::Trapezoidal, TimingProfile::Quintic},
                             timingProfileFromString, {"bang-bang", "trapezoidal", "quintic"});
    roundTrip<PathInterpolation>({PathInterpolation::CubicSpline, PathInterpolation::Linear},
                                 pathInterpolationFromString, {"cubic-spline", "linear"});
  }

  void comparedControllersAreTheOtherThreeInOrder() {
    for (const ControllerType own : kAllControllers) {
      std::vector<ControllerType> expected;
      for (const ControllerType other : kAllControllers)
        if (other != own) expected.push_back(other);
      QVERIFY(comparedControllers(own) == expected);
    }
  }

  void displayNamesAreThePeoplesWords() {
    QCOMPARE(displayName(ControllerType::Pd), std::string_view("PD"));
    QCOMPARE(displayName(ControllerType::OpenLoop), std::string_view("Open loop"));
    QCOMPARE(displayName(PlantType::Box2d), std::string_view("Box2D"));
  }
};

QTEST_APPLESS_MAIN(TestSimulationSettings)
#include "test_simulation_settings.moc"
