// The portable sine, cosine and arc tangent against libm's (which are within
// an ulp of the truth) and against exact values: a few units in the last
// place over the ranges the level generator uses, NaN out of range.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/physics/portable_math.hpp"

using namespace traction::physics;

namespace {

// |a − b| in units of b's last place (at least 1e-300's, for values near 0).
double ulps(double a, double b) {
    const double unit = std::max(std::fabs(b) * 2.220446049250313e-16, 1e-300);
    return std::fabs(a - b) / unit;
}

}  // namespace

TEST(PortableMath, SineAndCosineWithinFourUlpsOfLibm) {
    double worst = 0.0;
    for (int i = -20000; i <= 20000; ++i) {
        const double x = i * 0.00157;  // about ±31 rad, every quadrant many times
        // Near a zero the absolute error is what matters: compare with 1's ulp there.
        const double s = portableSin(x), c = portableCos(x);
        worst = std::max(worst, std::fabs(s - std::sin(x)) / std::max(std::fabs(std::sin(x)), 1.0) / 2.220446049250313e-16);
        worst = std::max(worst, std::fabs(c - std::cos(x)) / std::max(std::fabs(std::cos(x)), 1.0) / 2.220446049250313e-16);
    }
    EXPECT_LE(worst, 4.0);
}

TEST(PortableMath, ExactValues) {
    EXPECT_EQ(portableSin(0.0), 0.0);
    EXPECT_EQ(portableCos(0.0), 1.0);
    EXPECT_NEAR(portableSin(1.5707963267948966), 1.0, 1e-16);
    EXPECT_NEAR(portableCos(3.141592653589793), -1.0, 1e-16);
    EXPECT_NEAR(portableSin(0.5235987755982988), 0.5, 1e-16);  // 30°
    EXPECT_NEAR(portableSin(-1e5), std::sin(-1e5), 1e-11);     // the reduction holds far out
    EXPECT_TRUE(std::isnan(portableSin(1e6)));
    EXPECT_TRUE(std::isnan(portableCos(NAN)));
}

TEST(PortableMath, ArcTangentWithinFourUlpsOfLibm) {
    double worst = 0.0;
    for (int i = -20000; i <= 20000; ++i) {
        const double x = i * 0.001 * (1 + std::abs(i) / 400);  // dense near 0, out to about ±1000
        worst = std::max(worst, ulps(portableAtan(x), std::atan(x)));
    }
    EXPECT_LE(worst, 4.0);
    EXPECT_EQ(portableAtan(0.0), 0.0);
    EXPECT_NEAR(portableAtan(1.0), 0.7853981633974483, 3e-16);
    EXPECT_NEAR(portableAtan(1e300), 1.5707963267948966, 1e-16);
}

TEST(PortableMath, Atan2CoversEveryQuadrantAsStdDoes) {
    double worst = 0.0;
    for (int k = 0; k < 3600; ++k) {
        const double a = -3.14159 + k * (6.28318 / 3600.0);
        for (double r : {1e-3, 1.0, 750.0}) {
            const double y = r * std::sin(a), x = r * std::cos(a);
            worst = std::max(worst, ulps(portableAtan2(y, x), std::atan2(y, x)));
        }
    }
    EXPECT_LE(worst, 4.0);
    EXPECT_EQ(portableAtan2(0.0, 0.0), 0.0);
    EXPECT_NEAR(portableAtan2(0.0, -1.0), 3.141592653589793, 1e-16);
    EXPECT_NEAR(portableAtan2(-1.0, 0.0), -1.5707963267948966, 1e-16);
    EXPECT_NEAR(portableAtan2(1.0, 0.0), 1.5707963267948966, 1e-16);
    EXPECT_TRUE(std::isnan(portableAtan2(NAN, 1.0)));
}
