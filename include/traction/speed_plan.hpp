#pragma once
// The speed plan: a quasi-steady-state lap simulation of a car along a line
// (docs/ai.md, "The speed plan"). At each point the cornering limit from the
// curvature and the local grip (the tyre's peak μ times the surface's μ_road
// times g, times the fraction a driver dares use); a forward pass with the
// engine's full-throttle torque through the best gear (the shift time
// without drive included), drag, rolling resistance, soft-ground drag and
// slope, the driven axle's traction; a backward pass with the brakes inside
// the friction circle. Their lower envelope is the plan, its time the
// predicted lap. Pure functions of plain data (the car's own VehicleDef);
// no Box2D, no World.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <memory>
#include <vector>

#include "traction/ground.hpp"
#include "traction/level_ground.hpp"
#include "traction/racing_line.hpp"
#include "traction/vehicle_def.hpp"

namespace traction {

/// What the plan needs of the line at one point, and of the ground there.
struct PlanPoint {
    double ds_m = 1.0;                ///< distance to the next point, m (> 0)
    double curvature = 0.0;           ///< 1/m, signed (its magnitude is used)
    double mu_road = 0.85;            ///< the surface's peak adhesion
    double rolling_resistance = 0.015;  ///< the surface's μ_rr
    double sink_drag_per_mps = 0.0;   ///< the surface's soft-ground drag, per m/s
    double slope_sin = 0.0;           ///< sin of the grade along the line, + uphill
};

struct SpeedPlanConfig {
    /// Fraction of the grip budget (μ_peak·μ_road·g) used for cornering and,
    /// inside the friction circle, for braking and driving (the skill's).
    double grip_fraction = 0.92;
    /// How much less of it on slippery ground, at μ_road → 0 (linear from dry
    /// asphalt's 0.85): a sliding tyre there falls further below its peak
    /// (snow's sliding μ is 75 % of its peak, asphalt's 88 %) and a car
    /// caught sliding takes longer to catch.
    double low_grip_caution = 0.3;
    /// Fraction of the brakes' own deceleration used (they may lock first).
    double brake_fraction = 0.95;
    double max_speed_mps = 120.0;  ///< never planned faster, m/s
    double min_speed_mps = 1.0;    ///< floor for the time sums, m/s
};

/// Where the plan says the car is held back at a point.
enum class PlanPhase : unsigned char {
    Accelerate,  ///< full throttle (the forward pass)
    Brake,       ///< braking for what comes (the backward pass)
    Corner,      ///< at the cornering limit
};

struct SpeedPlan {
    std::vector<double> v_mps;           ///< the planned speed at each point, m/s
    std::vector<double> corner_limit_mps;  ///< the cornering limit alone, m/s
    std::vector<PlanPhase> phase;
    std::vector<double> t_s;             ///< time from point 0 to each point, s
    double lap_time_s = 0.0;             ///< a flying lap, s
    double top_speed_mps = 0.0;
    std::size_t top_speed_at = 0;
    double slowest_corner_mps = 0.0;     ///< the lowest planned speed, m/s
    std::size_t slowest_corner_at = 0;
};

/// The car's figures the plan uses, from its definition.
struct PlanCar {
    double mass_kg = 0.0;
    double wheel_rotating_mass_kg = 0.0;  ///< Σ I/r² of the four wheels, kg
    double drag_nspm2 = 0.0;              ///< ½ρAC_x, N·s²/m² (positive)
    double peak_mu = 1.2;
    double brake_decel_mps2 = 0.0;        ///< the brakes' own, m/s²
    /// The driven axle's static share of the weight and how it grows with
    /// forward acceleration, per m/s²: share(a) = static + gain·a.
    double driven_share = 1.0, driven_share_gain = 0.0;
    double shift_time_s = 0.0;
    const VehicleDef* def = nullptr;      ///< for the engine and gears
};
PlanCar planCar(const VehicleDef& vehicle);

/// Full-throttle drive force at the wheels at speed v, N (efficiency
/// included), in the forward gear that gives the most acceleration, and that
/// gear (1-based; 1 below its launch speed) in `gear`. The engine's inertia
/// through the gear counts as mass: the effective mass goes to `mass_kg`.
double driveForce(const PlanCar& car, double speed_mps, int* gear = nullptr, double* mass_kg = nullptr);

/// The acceleration the plan lets the tyres give on ground of μ_road, m/s²:
/// μ_peak·μ_road·g·grip_fraction, less on slippery ground (low_grip_caution).
double usableGrip(const PlanCar& car, double mu_road, const SpeedPlanConfig& config);

/// Full-throttle drive force at the wheels in forward gear `gear` (1-based)
/// at speed v, N (0 past that gear's redline), and the effective mass with
/// the engine's inertia through that gear in `mass_kg`.
double gearForce(const PlanCar& car, double speed_mps, int gear, double* mass_kg = nullptr);

/// The cornering limit, m/s: sqrt(a_lat / |κ|), max_speed on a straight.
double cornerSpeedLimit(double curvature, double lateral_accel_mps2, double max_speed_mps);

/// The plan along a closed loop of points (at least 3).
SpeedPlan planSpeeds(const std::vector<PlanPoint>& points, const PlanCar& car, const SpeedPlanConfig& config = {});
/// The same into `out`, reusing its storage (no allocation once it has held
/// a plan of this size): what a driver calls when the grip changes.
void planSpeedsInto(const std::vector<PlanPoint>& points, const PlanCar& car, const SpeedPlanConfig& config,
                    SpeedPlan& out);

/// The plan's points along a racing line, the ground under each: the
/// slipperiest of what the tyres meet there (the line's point and half the
/// car's width either side, at it and the stations next to it), so a patch
/// the line only grazes still counts.
std::vector<PlanPoint> planPoints(const RacingLine& line, const Ground& ground, double half_width_m);

/// The ground part of planPoints for any sampler (a Ground, a World's
/// surfaceAt): `sample(Vec2)` returns a GroundSample. Fills `pts` (sized to
/// the line, its ds and curvature set) in place, without allocating.
template <class Sample>
void samplePlanGround(const RacingLine& line, double half_width_m, Sample&& sample, std::vector<PlanPoint>& pts) {
    const std::size_t n = line.size();
    for (std::size_t i = 0; i < n; ++i) {
        PlanPoint& p = pts[i];
        p.mu_road = 1e9;
        p.rolling_resistance = 0.0;
        p.sink_drag_per_mps = 0.0;
        p.slope_sin = 0.0;
        for (int k = -1; k <= 1; ++k) {
            const GroundSample g = sample(line.points[i] + line.normals[i] * (k * half_width_m));
            p.mu_road = std::min(p.mu_road, g.surface->adhesion);
            p.rolling_resistance = std::max(p.rolling_resistance, g.surface->rolling_resistance);
            p.sink_drag_per_mps = std::max(p.sink_drag_per_mps, g.surface->sink_drag_per_mps);
            // Uphill along the line: against the downhill direction.
            if (k == 0 && g.grade_rad > 0.0) p.slope_sin = -std::sin(g.grade_rad) * dot(g.downhill, line.tangents[i]);
        }
    }
    // The stations either side too: a car is longer than a station.
    if (n < 3) return;
    double first = pts[0].mu_road, prev = pts[n - 1].mu_road;
    for (std::size_t i = 0; i < n; ++i) {
        const double here = pts[i].mu_road;
        const double next = i + 1 < n ? pts[i + 1].mu_road : first;
        pts[i].mu_road = std::min(here, std::min(prev, next));
        prev = here;
    }
}

/// The values of a surface the plan reads (SurfaceDef's, the rest unused).
struct PlanGrip {
    double adhesion = 0.0;
    double rolling_resistance = 0.0;
    double sink_drag_per_mps = 0.0;
    bool operator==(const PlanGrip& o) const {
        return adhesion == o.adhesion && rolling_resistance == o.rolling_resistance &&
               sink_drag_per_mps == o.sink_drag_per_mps;
    }
    bool operator!=(const PlanGrip& o) const { return !(*this == o); }
};
PlanGrip planGrip(const SurfaceDef& s);

/// What planPoints samples at one station, kept as the level's surface
/// indices (LevelGround(level).surfaces() order) of the line's point and of
/// half the car's width either side (0: right, 1: the point, 2: left), and
/// the slope along the line there: with each surface's values it gives the
/// plan's ground again without a Ground (planGroundFrom). A driver plans
/// from the values it has seen, so the same plan comes back from its saved
/// state in another process.
struct PlanSample {
    std::array<std::uint32_t, 3> surface{};
    double slope_sin = 0.0;
};
std::vector<PlanSample> planSamples(const RacingLine& line, const LevelGround& ground, double half_width_m);
/// The ground part of the plan's points from samples and the values of each
/// surface (`grip[k]`, k a level surface index): what samplePlanGround gives
/// for a Ground whose surfaces hold those values, bit for bit. `pts` sized
/// to the samples. Throws std::out_of_range for an index beyond `grip`.
void planGroundFrom(const std::vector<PlanSample>& samples, const std::vector<PlanGrip>& grip,
                    std::vector<PlanPoint>& pts);

/// A line and the plan's points for one level and car: what every driver of
/// that car on that level shares (computeCourse builds both).
struct RaceCourse {
    RacingLine line;
    std::vector<PlanPoint> points;
    PlanCar car;
    VehicleDef vehicle;  ///< a copy, for `car.def`
    /// What the plan samples at each station, and the level's own values of
    /// each of its surfaces (the grip a driver starts out knowing).
    std::vector<PlanSample> samples;
    std::vector<PlanGrip> level_grip;
    /// For each station, the next corner (the first station from it on whose
    /// |curvature| exceeds kCornerCurvature, within kCornerLookahead): the
    /// way it turns (+1 left, -1 right, 0 none that near), how far it is, m,
    /// and in stations. What a driver passes and defends by (its inside).
    std::vector<std::int8_t> next_corner_side;
    std::vector<float> next_corner_m;
    std::vector<std::uint16_t> next_corner_stations;
    /// Names this course among others (a driver's saved state carries it, so
    /// it is restored only onto the course it drove): FNV-1a over the
    /// line's points and the plan car's figures.
    std::uint64_t fingerprint = 0;
};
/// A line bends this much or more at a corner, 1/m (a radius of 150 m).
inline constexpr double kCornerCurvature = 1.0 / 150.0;
/// How far ahead the next corner is looked for, m.
inline constexpr double kCornerLookahead = 250.0;
/// The next corner at each station of a line (RaceCourse::next_corner_*).
void findCorners(const RacingLine& line, std::vector<std::int8_t>& side, std::vector<float>& distance_m,
                 std::vector<std::uint16_t>& stations);

/// The tightest bend a car's line may have, 1/m: its kinematic turning
/// circle at full lock (tan(lock) / wheelbase) with kTurnMargin to track it.
/// Lines that bend tighter are kept only where no candidate line is wider.
inline constexpr double kTurnMargin = 1.15;
/// What a line bending tighter than turningCurvature costs in the choice
/// among candidate lines, s per (1/m · m) of curvature beyond it.
inline constexpr double kTightBendCost = 1000.0;
double turningCurvature(const VehicleDef& vehicle);

/// Builds the course; throws RacingLineError when the level has no line.
/// The returned course's car points at its own vehicle: keep it where it is
/// (a shared_ptr), never copy it by value.
std::shared_ptr<const RaceCourse> computeCourse(const LevelDef& level, const VehicleDef& vehicle,
                                                const RacingLineConfig& config = {});

}  // namespace traction
