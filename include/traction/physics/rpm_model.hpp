#pragma once
// The thesis's free-running rpm model (§4.5). Kept as the thesis wrote it, for
// reference and tests; the Box2D vehicle ties rpm to the driven wheels instead
// (docs/physics.md, decision 3).

namespace traction::physics {

/// Increment coefficient k (dimensionless): with ratio = 2·rpm/rpm_max,
/// k = 10 − 9·ratio for ratio ≤ 1, else 1.9 − 0.9·ratio.
double rpmIncrementCoefficient(double rpm, double rpm_max);

/// One step of the thesis's rpm model, rev/min: with throttle > 0 rpm rises
/// by increment_per_s·k·dt, without it falls by decay_per_s·dt; the result is
/// kept within [rpm_min, rpm_max]. Thesis values: 200 and 300 rev/min per s.
double thesisRpmStep(double rpm, double throttle, double dt_s, double rpm_min, double rpm_max,
                     double increment_per_s = 200.0, double decay_per_s = 300.0);

}  // namespace traction::physics
