// Portable sine, cosine and arc tangent (traction/physics/portable_math.hpp).
// Only +, −, ×, ÷ and √, which IEEE 754 rounds exactly, so that every machine
// gives the same bits (the build turns off fused multiply-add contraction).
#include "traction/physics/portable_math.hpp"

#include <cmath>
#include <limits>

namespace traction::physics {

namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kTwoOverPi = 0.6366197723675814;
// π/2 in three parts: the first two have 33 significant bits, so k·part is
// exact for |k| < 2²⁰ and x − k·π/2 loses nothing to cancellation.
constexpr double kHalfPi1 = 1.5707963267341256;
constexpr double kHalfPi2 = 6.077100506303966e-11;
constexpr double kHalfPi3 = 2.0222662487959506e-21;
constexpr double kMaxArgument = 1e5;

// sin r and cos r for |r| ≤ π/4: Taylor series to r²¹ and r²² (the next
// terms are below 3e-25), by Horner's rule in r². The coefficients are
// (−1)ⁿ/(2n+1)! and (−1)ⁿ/(2n)!, highest first, worked out in double at
// compile time (IEEE arithmetic there too).
constexpr double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
constexpr int kTerms = 11;

double sinReduced(double r) {
    const double r2 = r * r;
    double s = 0.0;
    for (int n = kTerms - 1; n >= 0; --n) s = s * r2 + ((n % 2 == 0) ? 1.0 : -1.0) / factorial(2 * n + 1);
    return s * r;
}

double cosReduced(double r) {
    const double r2 = r * r;
    double c = 0.0;
    for (int n = kTerms; n >= 0; --n) c = c * r2 + ((n % 2 == 0) ? 1.0 : -1.0) / factorial(2 * n);
    return c;
}

// x = k·π/2 + r with |r| ≤ π/4 (a little more at rounding edges); k mod 4 in quadrant.
double reduce(double x, int& quadrant) {
    const double k = std::nearbyint(x * kTwoOverPi);
    const double r = ((x - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3;
    const long long q = static_cast<long long>(k);
    quadrant = static_cast<int>(((q % 4) + 4) % 4);
    return r;
}

// atan x for |x| ≤ 0.2: Σ (−1)ⁿ x²ⁿ⁺¹/(2n+1) to x³¹ (the next term < 1e-23).
double atanSmall(double x) {
    const double x2 = x * x;
    double s = 0.0;
    for (int n = 15; n >= 0; --n) s = s * x2 + ((n % 2 == 0) ? 1.0 : -1.0) / (2.0 * n + 1.0);
    return s * x;
}

}  // namespace

double portableSin(double x) {
    if (!(std::fabs(x) <= kMaxArgument)) return std::numeric_limits<double>::quiet_NaN();
    int q = 0;
    const double r = reduce(x, q);
    switch (q) {
        case 0: return sinReduced(r);
        case 1: return cosReduced(r);
        case 2: return -sinReduced(r);
        default: return -cosReduced(r);
    }
}

double portableCos(double x) {
    if (!(std::fabs(x) <= kMaxArgument)) return std::numeric_limits<double>::quiet_NaN();
    int q = 0;
    const double r = reduce(x, q);
    switch (q) {
        case 0: return cosReduced(r);
        case 1: return -sinReduced(r);
        case 2: return -cosReduced(r);
        default: return sinReduced(r);
    }
}

double portableAtan(double x) {
    if (std::isnan(x)) return x;
    const bool negative = x < 0.0;
    double a = std::fabs(x);
    const bool inverted = a > 1.0;
    if (inverted) a = 1.0 / a;  // atan a = π/2 − atan(1/a)
    // Halve the angle twice: atan a = 2·atan(a / (1 + √(1 + a²))), to |a| ≤ tan(π/16) ≈ 0.199.
    for (int i = 0; i < 2; ++i) a = a / (1.0 + std::sqrt(1.0 + a * a));
    double r = 4.0 * atanSmall(a);
    if (inverted) r = kHalfPi - r;
    return negative ? -r : r;
}

double portableAtan2(double y, double x) {
    constexpr double kPiValue = 3.141592653589793;
    if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
    if (x == 0.0 && y == 0.0) return std::signbit(x) ? (std::signbit(y) ? -kPiValue : kPiValue) : y;
    if (std::fabs(x) >= std::fabs(y)) {
        const double a = portableAtan(y / x);
        if (x > 0.0) return a;
        return std::signbit(y) ? a - kPiValue : a + kPiValue;
    }
    // |y| > |x|: from the y axis, so the quotient stays within ±1.
    const double a = portableAtan(x / y);
    return (y > 0.0 ? kHalfPi : -kHalfPi) - a;
}

}  // namespace traction::physics
