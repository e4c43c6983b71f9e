#pragma once
// A racing line computed from the level itself (docs/ai.md, "The line"):
// the corridor a car's centre may use comes from the checkpoint gates (in
// order), the walls and obstacles (kept clear by half the car's width plus a
// margin) and the surface under each point (a slow surface is left out of the
// corridor where the faster part beside it is wide enough for the car); the
// line through it is the one of least curvature (the sum of squared second
// differences, minimised by projected Gauss-Seidel sweeps, as TUM's
// minimum-curvature optimisation poses it). No driving line is needed; a
// level's driving_line plays no part (the problem is convex: its optimum does
// not depend on a seed). Pure geometry on a LevelDef, metres; no Box2D.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <vector>

#include "traction/level.hpp"
#include "traction/vec2.hpp"

namespace traction {

struct RacingLineConfig {
    /// Clearance kept beyond half the car's width from walls and obstacles, m
    /// (a car at its slip angle sweeps wider than its width).
    double margin_m = 0.8;
    /// Side of the grid the corridor is found on, m.
    double cell_m = 0.5;
    /// Spacing of the line's stations, m.
    double station_m = 2.0;
    /// How far either side of the corridor's centre the corridor is sought, m.
    double max_half_width_m = 40.0;
    /// A surface whose speed score (adhesion − 2·rolling resistance − 20·sink
    /// drag) is within this fraction of the best one across a station counts
    /// as fast (wet concrete beside dry asphalt does, a puddle does not).
    double surface_tolerance = 0.10;
    /// A surface within this fraction of the best one's speed score across a
    /// station is fit for a passing line (gravel beside a dirt road is, deep
    /// mud or powder is not): RacingLine::pass_left_m / pass_right_m.
    double pass_tolerance = 0.35;
    /// The corridor reaches no further from its centre than the centre's own
    /// clearance (less the car's) plus this, m: a junction's unused arms and
    /// the far side of a wide square do not count as road for this lap.
    double junction_reach_m = 3.0;
    /// The car's turning circle (its centre's radius at full lock, m; 0: not
    /// known): where the corridor's centre bends tighter, the corridor's
    /// outside reaches to the walls, beyond junction_reach_m (computeCourse
    /// sets it from the vehicle: turningCurvature).
    double min_turn_radius_m = 0.0;
    /// The fast part of a station must leave the car's centre at least this
    /// much room to count as a corridor of its own, m.
    double min_fast_width_m = 1.0;
    /// Most Gauss-Seidel sweeps of the optimisation (it stops earlier once
    /// no station moves by more than 0.1 mm in a sweep).
    int max_sweeps = 1500;
    /// Weights of the line's length against its curvature (λ in
    /// Σ|x″|² + λ·Σ|x′|², per station): 0 is the minimum-curvature line, more
    /// pulls it toward the shortest. computeRacingLine tries each and keeps
    /// the one the scorer likes best (the first without a scorer).
    std::vector<double> length_weights = {0.0, 0.01, 0.04, 0.15};
};

/// The level's free space as the racing line's grid saw it: each cell's
/// clearance from walls and obstacles, m (from an exact distance transform,
/// half a cell's diagonal less; 1e6 where the level has none). What a
/// recovery plans its way back to the line on (docs/ai.md, "Recovery").
struct FreeSpace {
    Vec2 origin;          ///< the grid's lower-left corner, m
    double cell_m = 0.5;  ///< a cell's side, m
    int w = 0, h = 0;     ///< cells across and up
    std::vector<float> clearance_m;  ///< by y·w + x

    bool empty() const { return clearance_m.empty(); }
    /// The clearance of the cell under `p`, m (0 outside the grid).
    double clearanceAt(Vec2 p) const;
};

/// A closed line of stations about RacingLineConfig::station_m apart,
/// starting at checkpoint 0; index i + 1 follows i, the last joins the first.
struct RacingLine {
    std::vector<Vec2> points;        ///< the line, m
    std::vector<Vec2> tangents;      ///< unit, along the driving direction
    std::vector<Vec2> normals;       ///< unit, to the left of the tangent
    std::vector<double> s_m;         ///< distance along the line from point 0, m
    std::vector<double> curvature;   ///< signed, 1/m, + turning left
    /// How far the car's centre may move off the line to its left (along the
    /// normal) and to its right before it comes within the wall clearance, m.
    std::vector<double> room_left_m, room_right_m;
    /// The same on ground fit to race on (a surface whose speed score is
    /// within RacingLineConfig::pass_tolerance of the best across the
    /// station, the wheels half a width further): how far a passing line may
    /// go without a wheel in the powder or the mud, m. At most
    /// room_left_m/room_right_m.
    std::vector<double> pass_left_m, pass_right_m;
    /// The corridor's centre (the line's reference before optimising), m.
    std::vector<Vec2> centre;
    /// For each checkpoint, the station whose segment to the next crosses it
    /// (−1 when the line misses that checkpoint: gate_misses counts them).
    std::vector<int> gate_station;
    int gate_misses = 0;
    double length_m = 0.0;
    int sweeps = 0;                  ///< Gauss-Seidel sweeps the optimisation took
    double length_weight = 0.0;      ///< the λ of the line kept
    /// Whether the line kept is the one of the corridor narrowed to the fast
    /// surfaces (true) or of the whole road between the walls.
    bool surface_corridor = true;
    /// The grid the line was found on (walls' and obstacles' clearance).
    FreeSpace free_space;

    std::size_t size() const { return points.size(); }
};

/// Why a level has no racing line: fewer than 2 checkpoints, a gate with no
/// free point (walls too close for the car), or no way from one gate to the
/// next. The message names the checkpoint.
struct RacingLineError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Scores a candidate line, lower is better (computeCourse: its predicted lap, s).
using RacingLineScorer = std::function<double(const RacingLine&)>;

/// A line's curvature at each station, 1/m (+ left): through the points ±2
/// stations apart, then averaged with its neighbours (¼, ½, ¼). The points
/// are centre[i] + normals[i]·alpha[i], closed.
std::vector<double> smoothedCurvature(const std::vector<Vec2>& centre, const std::vector<Vec2>& normals,
                                      const std::vector<double>& alpha);

/// The racing line of a level for a car `car_width_m` wide. Throws
/// RacingLineError when the level gives none.
RacingLine computeRacingLine(const LevelDef& level, double car_width_m, const RacingLineConfig& config = {},
                             const RacingLineScorer& scorer = {});

/// Signed curvature of the circle through three points, 1/m (+ turning left;
/// 0 when they are collinear or two coincide).
double curvatureThrough(Vec2 a, Vec2 b, Vec2 c);

/// The speed score of a surface that the corridor compares: adhesion −
/// 2·rolling resistance − 20·sink drag (dimensionless; higher is faster).
double surfaceSpeedScore(double adhesion, double rolling_resistance, double sink_drag_per_mps);

/// Minimum-curvature offsets within bounds, the optimiser on its own: given a
/// closed reference polyline `centre` with unit `normals` and, per point,
/// bounds lo[i] <= alpha[i] <= hi[i] (lo <= 0 <= hi not required, lo <= hi),
/// returns the alpha minimising the sum of |x[i-1] − 2x[i] + x[i+1]|² +
/// length_weight·|x[i+1] − x[i]|² with x = centre + alpha·normal, by
/// projected Gauss-Seidel with over-relaxation, coarse stations first.
/// `sweeps`, when given, gets the sweeps it took. `initial`, when given (one
/// offset a point), is where it starts instead (the coarse levels skipped):
/// a warm start from a nearby problem's answer.
std::vector<double> minimumCurvatureOffsets(const std::vector<Vec2>& centre, const std::vector<Vec2>& normals,
                                            const std::vector<double>& lo, const std::vector<double>& hi,
                                            int max_sweeps, int* sweeps = nullptr, double length_weight = 0.0,
                                            const std::vector<double>* initial = nullptr);

}  // namespace traction
