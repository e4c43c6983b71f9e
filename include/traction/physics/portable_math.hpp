#pragma once
// Sine, cosine and arc tangent from +, −, ×, ÷ and √ alone, so that they give
// the same bits on every machine and compiler (IEEE 754 rounds those five
// exactly; libm's transcendental functions differ in the last bit between
// libraries and versions). For what must be bit-identical everywhere, such
// as a level generated from a seed (traction/level_generate.hpp); the
// simulation keeps libm. Accurate to a few units in the last place for
// |x| ≤ 10⁵ rad (Taylor series on reduced arguments, see the source).
namespace traction::physics {

/// sin x, x in rad (|x| ≤ 1e5; NaN beyond or for NaN).
double portableSin(double x);
/// cos x, x in rad (|x| ≤ 1e5; NaN beyond or for NaN).
double portableCos(double x);
/// atan x, in (−π/2, π/2).
double portableAtan(double x);
/// The angle of (x, y) from +x, in (−π, π]; 0 for (0, 0), as std::atan2.
double portableAtan2(double y, double x);

}  // namespace traction::physics
