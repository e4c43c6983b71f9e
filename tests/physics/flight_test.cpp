// A car off a ramp's lip (issue 31): the formulas against numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/flight.hpp"

namespace traction::physics {
namespace {

TEST(Flight, LaunchSpeedIsTheAlongSpeedTimesTheTangent) {
    EXPECT_NEAR(launchVerticalSpeed(20.0, degToRad(45.0)), 20.0, 1e-12);
    EXPECT_NEAR(launchVerticalSpeed(20.0, degToRad(15.0)), 20.0 * 0.26794919243112270, 1e-12);
    EXPECT_EQ(launchVerticalSpeed(-5.0, degToRad(15.0)), 0.0) << "off the back: no flight";
    EXPECT_EQ(launchVerticalSpeed(std::nan(""), degToRad(15.0)), 0.0);
}

TEST(Flight, AirtimeIsTwiceTheRiseOverG) {
    EXPECT_NEAR(airtime(9.81), 2.0, 1e-12);
    EXPECT_NEAR(airtime(5.0), 1.0193679918450562, 1e-12);
    EXPECT_EQ(airtime(-1.0), 0.0);
}

TEST(Flight, TicksOfFlightLandWhenTheFormulaSays) {
    // Stepped at 60 Hz from 5 m/s up: back at the ground after 2·5/9.81 s, within a tick.
    double h = 0.0, vz = 5.0;
    int ticks = 0;
    do {
        const FlightStep s = flightStep(h, vz, 1.0 / 60);
        h = s.height_m, vz = s.vertical_speed_mps;
        ++ticks;
    } while (h > 0.0);
    EXPECT_NEAR(ticks / 60.0, airtime(5.0), 1.0 / 60);
    EXPECT_NEAR(vz, -5.0, 9.81 / 60) << "it lands as fast as it rose";
    // The peak: vz²/(2g) = 1.274 m, at half the airtime.
    const FlightStep half = flightStep(0.0, 5.0, 5.0 / 9.81);
    EXPECT_NEAR(half.height_m, 25.0 / (2 * 9.81), 1e-12);
    EXPECT_NEAR(half.vertical_speed_mps, 0.0, 1e-12);
}

TEST(Flight, ALandingLoadIsTheImpactsMomentumOverItsDuration) {
    EXPECT_NEAR(landingLoad(2200.0, 5.0, 0.1), 110000.0, 1e-9);  // 5 g on top of the weight
    EXPECT_EQ(landingLoad(2200.0, -1.0, 0.1), 0.0);
    EXPECT_EQ(landingLoad(2200.0, 5.0, 0.0), 0.0);
}

}  // namespace
}  // namespace traction::physics
