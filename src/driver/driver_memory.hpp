#pragma once
// What a RaceDriver carries from one tick to the next: one field table, so
// the struct, its saved bytes and its checks are written once
// (TRACTION_DRIVER_MEMORY below, as MuJoCo's mjxmacro.h lists mjData's
// fields). Everything else a driver holds is its config, the course it
// shares, and what those two give (the plan, its wander, how often it looks).
#include <cstdint>
#include <limits>

#include "traction/race_driver.hpp"
#include "traction/vec2.hpp"

namespace traction::driver_detail {

// X(type, name, initial value, what it is)
#define TRACTION_DRIVER_MEMORY(X)                                                                  \
    X(std::uint64_t, ticks, 0, "ticks driven")                                                      \
    X(std::uint64_t, station, 0, "the station the car is at")                                       \
    X(bool, located, false, "whether station is from a search near the last one")                   \
    X(std::uint64_t, check_at, 0, "the station the rolling grip check reads next")                   \
    X(double, offset_m, 0.0, "beside the line, + left, m")                                           \
    X(double, offset_goal_m, 0.0, "where the offset is going, m")                                    \
    X(double, follow_speed_mps, 1e9, "a car ahead holds it to this, m/s")                            \
    X(double, rival_speed_mps, 1e9, "that car's speed along this one's heading, m/s")               \
    X(DriverMode, mode, DriverMode::Racing, "what it is doing")                                      \
    X(double, stuck_s, 0.0, "time stuck now, s")                                                     \
    X(double, stuck_total_s, 0.0, "time stuck in all, s (stuckSeconds)")                             \
    X(double, blocked_s, 0.0, "held up behind a car that does not move, s")                          \
    X(double, progress_t_s, 0.0, "s since the watchdog last looked")                                 \
    X(double, progress_s_m, 0.0, "where along the lap it was then, m")                               \
    X(double, progress_alpha_rad, 0.0, "how far its way on was off its heading then, rad")           \
    X(double, reverse_s, 0.0, "time left backing out, s")                                            \
    X(double, reverse_steer, 0.0, "the lock it backs out with, -1..1")                                \
    X(Vec2, reverse_from, Vec2{}, "where this leg of backing out began, m")                          \
    X(bool, creep_forward, false, "this recovery goes out forwards (blocked behind)")                \
    X(double, reverse_distance_m, 0.0, "how far to back out this time, m")                           \
    X(std::int32_t, recoveries, 0, "recoveries so far")                                              \
    X(std::int32_t, legs, 0, "legs of this recovery's many-point turn so far")                       \
    X(double, throttle_limit, 1.0, "the throttle the driven wheels take now, 0..1")                  \
    X(double, last_throttle, 0.0, "the throttle it gave the tick before, 0..1")                      \
    X(bool, was_slow, false, "below the pull-away speed the tick before")                            \
    X(double, last_speed_mps, 0.0, "its speed the tick before, m/s")                                  \
    X(double, speed_half_s_ago_mps, 0.0, "its speed at the last half-second mark, m/s")              \
    X(bool, gaining, false, "faster than half a second before")                                      \
    X(std::int32_t, replans, 0, "times it found the grip changed and planned again")                 \
    X(double, pace, 1.0, "rubber banding's factor, 0.85..1.05")                                      \
    X(std::int32_t, pass_side, 0, "the side it passes on, +1 left, -1 right")                        \
    X(std::uint64_t, pass_target, 0, "the car it passes (a VehicleId), 0 none")                      \
    X(double, pass_s, 0.0, "time into this pass, s")                                                  \
    X(double, pass_cool_s, 0.0, "time before it tries another pass, s")                              \
    X(std::uint64_t, defended_corner, ~std::uint64_t{0}, "the corner's station it covered the inside of") \
    X(std::int32_t, defend_side, 0, "the side it covers, +1 left, -1 right, 0 none")                 \
    X(std::uint64_t, rng, 0, "its random stream (splitmix64's state): the mistakes")                  \
    X(std::uint64_t, mistake_zone, ~std::uint64_t{0}, "the braking zone (its first station) decided last") \
    X(std::int32_t, mistake_kind, 0, "MistakeKind of the mistake in hand")                           \
    X(std::uint64_t, mistake_from, 0, "its first station")                                            \
    X(std::uint64_t, mistake_to, 0, "its last station")                                               \
    X(double, mistake_amount, 0.0, "how far it brakes late or early, runs wide (m), or reacts late (s)") \
    X(std::int32_t, mistake_side, 0, "the corner's inside then, +1 left, -1 right")                  \
    X(std::int32_t, mistakes, 0, "mistakes so far")                                                  \
    X(double, slide_s, 0.0, "how long the rear has been sliding, s")                                 \
    X(double, held_s, 0.0, "how long the car ahead has kept it under its plan, s")                   \
    X(bool, attacking, false, "closing up behind a slower car to pass it")                            \
    X(bool, conceding, false, "a car beside it on the inside of the next corner: it gives way")

// Since version 2: a recovery that drives a planned way back to the line
// (recovery_path.hpp). A version-1 driver's bytes read with these as here.
#define TRACTION_DRIVER_MEMORY_V2(X)                                                               \
    X(bool, planned, false, "this recovery drives a way planned to the line")                      \
    X(double, plan_in_s, 0.0, "s before it plans its way again")                                    \
    X(std::int32_t, plan_dir, 0, "the planned move: +1 forward, -1 in reverse")                     \
    X(double, plan_steer, 0.0, "the planned move's lock, -1..1, + turning left")                    \
    X(double, plan_leg_m, 0.0, "how far the planned move's leg goes, m")                            \
    X(double, planned_s, 0.0, "time in this planned recovery, s")                                   \
    X(double, facing_away_s, 0.0, "time slow and facing away from its way on, s")                  \
    X(std::uint64_t, recovery_tick, 0, "the tick its last recovery began")

struct DriverMemory {
#define TRACTION_MEMORY_FIELD(type, name, init, doc) type name = init;
    TRACTION_DRIVER_MEMORY(TRACTION_MEMORY_FIELD)
    TRACTION_DRIVER_MEMORY_V2(TRACTION_MEMORY_FIELD)
#undef TRACTION_MEMORY_FIELD
};

}  // namespace traction::driver_detail
