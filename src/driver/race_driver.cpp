#include "traction/race_driver.hpp"

#include "race_driver_impl.hpp"
#include "recovery_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "traction/physics/constants.hpp"
#include "traction/surface.hpp"

namespace traction {

namespace {

using physics::kGravity;
using physics::kPi;

// splitmix64: the seed's stream (the only randomness, and it is the seed's).
std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
double unitFrom(std::uint64_t& x) { return static_cast<double>(splitmix(x) >> 11) * (1.0 / 9007199254740992.0); }

// Tunings of the driver, each with its unit and why.
constexpr double kGripAtSkill1 = 0.92;      // grip fraction of a skill-1 driver (the plan's margin: a lap ~2 % over `laptime`'s)
constexpr double kGripLackAtSkill0 = 0.28;  // less at skill 0: a novice, 12-15 % slower a lap (0.64 of the grip)
constexpr double kWanderAtSkill0 = 1.5;     // line wander of a skill-0 driver, m
constexpr double kReactTime = 0.2;          // s ahead it reads the plan (a driver looks ahead)
constexpr double kLostDistance = 15.0;      // m off its station: search the whole line again
constexpr double kOffsetRate = 2.5;         // m/s it moves beside its line (a lane change in ~1.5 s)
constexpr double kMergeRate = 1.0;          // m/s it moves back onto its line
constexpr double kStuckSpeed = 0.8;         // m/s: slower than this while driving on counts as stuck
constexpr double kStuckBeforeReverse = 0.7; // s stuck before it backs out
constexpr double kReverseTime = 3.0;        // s of backing out at most (more on each retry)
constexpr double kReverseDistance = 3.5;    // m backed out: room to turn
constexpr double kGapTime = 0.35;           // s of gap kept to a car ahead, plus kGapMin
constexpr double kGapTimeBold = 0.15;       // s less of it at aggression 1
constexpr double kGapMin = 3.0;             // m, bumper to bumper
constexpr double kSideRoom = 1.0;           // m kept between cars side by side
constexpr double kYawDamping = 0.12;        // rad of steering per rad/s of yaw-rate error (s)
constexpr double kPassLookTime = 1.0;       // s of road ahead a pass needs room beside the line for
constexpr double kPassSqueeze = 0.4;        // m less room between cars beside each other at aggression 1
constexpr double kPassStartGap = 4.0;
constexpr double kDiveReach = 40.0;         // m before its braking point a corner counts as the next place to pass
constexpr double kDiveRoomMin = 8.0;        // m of road ahead a dive for a corner's inside needs room beside the line for, at least
constexpr double kSlingGap = 1.5;           // m beyond the attack gap behind a car on a straight before it pulls out
constexpr double kAttackTime = 0.12;        // s of gap (plus kGapMin) a faster car closes to behind one it will pass
constexpr double kHeldBeforePass = 2.0;     // s held back behind a car before it counts as faster than it
constexpr double kPassCoolDown = 1.5;       // s after a pass given up before it tries another
constexpr double kPassMinMu = 0.3;         // μ_road ahead at or below which it does not pass (snow, ice: at 0.15 a car passing on the snow level ran into the powder and was stuck 106 s)
constexpr double kMinBrakeInTurn = 0.15;    // pedal it may always use, however hard it turns
constexpr double kBrakeLookahead = 0.15;    // s ahead of the front wheels whose grip the pedal keeps within
constexpr double kResistanceMargin = 1.3;   // the throttle's floor: this times what the ground's resistance takes
constexpr double kLockedSlip = 0.3;         // slip ratio (−) of a wheel it takes for locked, and lets roll
constexpr double kPassPush = 0.06;          // of the plan's speed more beside a car it passes, at aggression 1
constexpr double kMaxWiden = 1.05;          // the most a wider path than the line raises a corner's speed by
constexpr double kPassClear = 1.5;          // m its tail must be ahead of the car it passed to be done
constexpr double kPassGiveUp = 10.0;        // s of a pass that gains nothing on the car before it is given up
constexpr double kLetByGap = 15.0;          // m behind: a car a lap up that close is let by
constexpr double kConcedeReach = 60.0;      // m to a corner within which a car beside on its inside has it
constexpr double kConcedeLift = 0.95;       // of the plan's speed the car on the outside lifts to
constexpr double kLetByLift = 0.92;         // of the plan's speed while letting a car a lap up by
constexpr double kDefendGap = 10.0;         // m behind: a faster car that close is covered before a corner
constexpr double kDefendReach = 120.0;      // m to the next corner, at most, for covering its inside
constexpr double kDefendCover = 2.0;        // m toward the inside it covers, at aggression 1
constexpr double kMistakeRate = 0.25;       // chance of a mistake at a corner, at skill 0 (none at 1)
constexpr double kLateBrakeAtSkill0 = 14.0; // m it brakes late (or early) by, at skill 0
constexpr double kWideAtSkill0 = 1.6;       // m it runs wide by at a corner, at skill 0
constexpr double kSlideLate = 0.35;         // s a slide is caught late by
constexpr double kBlockedBeforeStuck = 2.0;  // s held up by a car that does not move before it counts as stuck
constexpr double kSoftGround = 0.12;        // rolling resistance of ground a car creeps out of (mud 0.2; grass 0.1 is not)
constexpr double kProgressWindow = 2.5;     // s over which it must get somewhere along the lap
constexpr double kProgressMin = 3.0;        // m it must get in that time, meaning to go
constexpr double kStartHold = 6.0;          // s from the start each keeps its line (the grid pulls away)
constexpr double kRoomAheadTime = 1.5;      // s ahead it keeps its offset within the road's room
constexpr double kRoomAheadMin = 12.0;      // m, at least
constexpr double kSlideRear = 2.0;          // rear axle's slip, in peak slips, past which it catches a slide
constexpr double kSlideMinSpeed = 2.0;      // m/s forward, at least, to catch a slide
constexpr double kTurnedRound = 1.0;        // rad off its way on, past which a recovery turns in legs
constexpr int kMaxLegs = 6;                 // legs of a many-point turn before it tries the race again
constexpr double kLegClearance = 0.6;       // m free beyond the end it moves toward, or the leg ends
constexpr double kPullAwaySpeed = 2.0;      // m/s: slower, it feels for the grip with the throttle
constexpr double kSpinSlipSpeed = 0.5;      // m/s a driven tyre slips at, at least, to count as spinning
constexpr double kFeelRate = 0.3;           // throttle per s it creeps up past the cap, feeling for grip
constexpr double kTurnProgress = 0.35;      // rad its heading must come round in a watchdog window to count as progress
constexpr double kFacingAway = 1.8;         // rad off the line's way, slow, past which it plans its way round
constexpr double kFacingAwayFor = 0.5;      // s slow and facing away before it does
constexpr double kPlanEvery = 0.3;          // s between plans of its way back (it drives the first move of each)
constexpr double kPlannedHandOff = 2.0;     // m off the line, at most, where a planned way hands over to pursuit
constexpr double kPlannedHandOffHeading = 0.5;  // rad off its way on, at most, there (a buggy turning 50° at full lock runs 4 m wide)
constexpr double kPlannedHandOffYaw = 0.3;  // rad/s of yaw, at most, there (a car still sliding round is not handed over)
constexpr double kSingleFileReach = 30.0;   // m ahead a place too narrow for two abreast makes it single file
constexpr double kNoPassBefore = 80.0;      // m before such a place it neither pulls out to pass nor goes round a stopped car
constexpr double kSingleFileSide = 2.5;     // m beyond its width across, within which a car there is met
constexpr double kRecoveryAgain = 20.0;     // s: a recovery this soon after the last plans its way
constexpr double kPlannedGiveUp = 45.0;     // s of a planned recovery before it tries the race again
constexpr double kPlannedStall = 3.0;       // s not moving on a planned way (a car in it) before it backs out instead
constexpr double kManoeuvreSpeedMax = 4.0;  // m/s at most on a planned way
constexpr double kReverseSpeedMax = 3.0;    // m/s at most backing along one
constexpr double kManoeuvreSpeedMin = 1.0;
constexpr double kSwitchCost = 6.0;         // m of driving a change of direction costs a planned way, at least (fewer legs)
constexpr double kSlideTurnMu = 0.3;        // adhesion under it below which it plans on sliding round
constexpr double kSlideTurnThrottle = 0.3;  // the throttle it slides round on
constexpr double kSlideTurnGain = 3.0;      // how much tighter than full lock it then turns going forward
constexpr double kManoeuvreGrip = 0.5;      // of the grip a planned way's turns and stops use  // m/s at least (on ice too)

// The way back to the line: one search's storage for every driver of a
// thread (sized at the first planned recovery, reused after).
driver_detail::PathScratch& pathScratch() {
    static thread_local driver_detail::PathScratch scratch;
    return scratch;
}

}  // namespace

RaceDriver::Impl::Impl(std::shared_ptr<const RaceCourse> c, RaceDriverConfig cfg) : course(std::move(c)), config(cfg) {
    if (!course) throw std::invalid_argument("RaceDriver: no course");
    configure();
    auto p = std::make_shared<Plan>();
    p->points = course->points;
    p->seen = course->level_grip;
    planSpeedsInto(p->points, course->car, plan_config, p->plan);
    plan = std::move(p);
    rivals.reserve(16);
    m.rng = mistake_seed;
    // Round the closed line twice from the end: each station's distance to
    // the next narrow one, no further than kNoPassBefore is looked for.
    const RacingLine& line = course->line;
    const std::size_t n = line.size();
    const double two_abreast = course->vehicle.body.width_m + kSideRoom;
    const float beyond = static_cast<float>(kNoPassBefore + 1.0);
    auto narrow = std::make_shared<std::vector<float>>(n, beyond);
    for (int round = 0; round < 2 && n > 0; ++round)
        for (std::size_t k = n; k-- > 0;) {
            (*narrow)[k] = line.room_left_m[k] + line.room_right_m[k] < two_abreast
                               ? 0.0f
                               : std::min(beyond, static_cast<float>(course->points[k].ds_m) + (*narrow)[(k + 1) % n]);
        }
    narrow_ahead_m = std::move(narrow);
}

void RaceDriver::Impl::configure() {
    config.skill = std::clamp(std::isfinite(config.skill) ? config.skill : 1.0, 0.0, 1.0);
    plan_config = SpeedPlanConfig{};
    plan_config.grip_fraction = kGripAtSkill1 - kGripLackAtSkill0 * (1.0 - config.skill);
    std::uint64_t x = config.seed;
    wander_amp_m = kWanderAtSkill0 * (1.0 - config.skill);
    wander_phase[0] = 2.0 * kPi * unitFrom(x);
    wander_phase[1] = 2.0 * kPi * unitFrom(x);
    wander_wave_m[0] = 120.0 + 100.0 * unitFrom(x);
    wander_wave_m[1] = 45.0 + 30.0 * unitFrom(x);
    sense_every = 1 + static_cast<int>(std::lround((1.0 - config.skill) * 5.0));
    config.aggression = std::clamp(std::isfinite(config.aggression) ? config.aggression : 0.5, 0.0, 1.0);
    mistake_seed = config.seed ^ 0x6d697374616b6573ull;  // ("mistakes": its own stream of the seed)
}

RaceDriver::RaceDriver(std::shared_ptr<const RaceCourse> course, RaceDriverConfig config)
    : impl_(std::make_unique<Impl>(std::move(course), config)) {}
RaceDriver::~RaceDriver() = default;
RaceDriver::RaceDriver(const RaceDriver& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
RaceDriver& RaceDriver::operator=(const RaceDriver& o) {
    if (this != &o) *impl_ = *o.impl_;
    return *this;
}
RaceDriver::RaceDriver(RaceDriver&& o) noexcept = default;
RaceDriver& RaceDriver::operator=(RaceDriver&& o) noexcept = default;

void RaceDriver::setRivals(const std::vector<VehicleId>& rivals) { impl_->rivals = rivals; }
const std::vector<VehicleId>& RaceDriver::rivals() const { return impl_->rivals; }
DriverInput RaceDriver::drive(const World& world, VehicleId self) { return impl_->drive(world, self); }
void RaceDriver::setPace(double factor) {
    impl_->m.pace = std::isfinite(factor) ? std::clamp(factor, 0.85, 1.05) : 1.0;
}
DriverMode RaceDriver::mode() const { return impl_->m.mode; }
std::size_t RaceDriver::station() const { return static_cast<std::size_t>(impl_->m.station); }
double RaceDriver::stuckSeconds() const { return impl_->m.stuck_total_s; }
const SpeedPlan& RaceDriver::plan() const { return impl_->plan->plan; }
int RaceDriver::replans() const { return impl_->m.replans; }
int RaceDriver::mistakes() const { return impl_->m.mistakes; }
const DriverTrace& RaceDriver::trace() const { return impl_->trace; }
const RaceCourse& RaceDriver::course() const { return *impl_->course; }
const std::shared_ptr<const RaceCourse>& RaceDriver::sharedCourse() const { return impl_->course; }
const RaceDriverConfig& RaceDriver::config() const { return impl_->config; }

void RaceDriver::Impl::locate(Vec2 p) {
    const RacingLine& line = course->line;
    const std::size_t n = line.size();
    auto dist2 = [&](std::size_t i) {
        const Vec2 d = line.points[i] - p;
        return dot(d, d);
    };
    if (m.located) {
        std::size_t best = m.station;
        double bd = dist2(best);
        for (std::size_t k = 1; k <= 30; ++k) {
            const std::size_t i = (m.station + k) % n;
            const double d = dist2(i);
            if (d < bd) {
                bd = d;
                best = i;
            }
        }
        for (std::size_t k = 1; k <= 4; ++k) {
            const std::size_t i = (m.station + n - k) % n;
            const double d = dist2(i);
            if (d < bd) {
                bd = d;
                best = i;
            }
        }
        m.station = best;
        if (bd < kLostDistance * kLostDistance) return;
    }
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (dist2(i) < dist2(best)) best = i;
    m.station = best;
    m.located = true;
}

void RaceDriver::Impl::replan(const World& world) {
    read_grip.resize(plan->seen.size());  // (sized at the first replan: none after allocates)
    for (std::size_t k = 0; k < read_grip.size(); ++k) read_grip[k] = planGrip(world.surfaceNow(k));
    planFor(read_grip);
    ++m.replans;
}

void RaceDriver::Impl::planFor(const std::vector<PlanGrip>& seen) {
    // Copy on write: a copy of this driver may share the plan.
    if (plan.use_count() > 1) plan = std::make_shared<Plan>(*plan);
    Plan& p = *plan;
    p.seen = seen;
    planGroundFrom(course->samples, p.seen, p.points);
    planSpeedsInto(p.points, course->car, plan_config, p.plan);
}

double RaceDriver::Impl::planSpeedAt(double ahead_m) const {
    const RacingLine& line = course->line;
    const std::vector<PlanPoint>& points = plan->points;
    const std::vector<double>& v = plan->plan.v_mps;
    const std::size_t n = line.size();
    std::size_t i = m.station;
    double d = ahead_m;
    for (std::size_t k = 0; k < n && d < 0.0; ++k) {  // (behind the station: a late braker's misreading)
        i = (i + n - 1) % n;
        d += points[i].ds_m;
    }
    for (std::size_t k = 0; k < n && d > points[i].ds_m; ++k) {
        d -= points[i].ds_m;
        i = (i + 1) % n;
    }
    const double t = std::clamp(d / points[i].ds_m, 0.0, 1.0);
    return v[i] + (v[(i + 1) % n] - v[i]) * t;
}

double RaceDriver::Impl::offsetSpeedLimit(double offset_m, double along_m, double v_now) const {
    // Each corner ahead as it is `offset_m` beside the line (+ left): its
    // curvature κ' = κ / (1 − κ·offset), the cornering speed there
    // sqrt(a_lat / |κ'|), and the speed it may have here to brake to it in
    // the distance left at the grip the plan uses. Far enough that a corner
    // beyond cannot hold it below its speed now.
    const std::vector<PlanPoint>& pts = plan->points;
    const std::size_t n = pts.size();
    const PlanCar& car = course->car;
    double limit = 1e9, d = -along_m;
    for (std::size_t k = 0, i = m.station; k < n; ++k, i = (i + 1) % n) {
        const double kappa = pts[i].curvature;
        const double a = usableGrip(car, pts[i].mu_road, plan_config);
        const double a_brake = std::min(a, course->car.brake_decel_mps2 * plan_config.brake_fraction);
        const double reach2 = 2.0 * a_brake * std::max(0.0, d);
        if (reach2 > (v_now + 5.0) * (v_now + 5.0) && reach2 > limit * limit) break;
        const double squeeze = std::max(0.2, 1.0 - kappa * offset_m);
        const double k_off = std::fabs(kappa) / squeeze;
        if (k_off > 1e-6) {
            const double corner = std::sqrt(a / k_off);
            limit = std::min(limit, std::sqrt(corner * corner + reach2));
        }
        d += pts[i].ds_m;
    }
    return limit;
}

void RaceDriver::Impl::chooseMistake() {
    // At the start of each braking zone (the plan's phase turning to Brake)
    // a driver below skill 1 may get that corner wrong: brake late, brake
    // early, run wide or catch a slide late, for the zone and its corner.
    // Its own random stream, part of its state: the same every run.
    const std::vector<PlanPhase>& phase = plan->plan.phase;
    const std::size_t n = phase.size();
    const std::size_t i = static_cast<std::size_t>(m.station);
    const bool zone_starts = phase[i] == PlanPhase::Brake && phase[(i + n - 1) % n] != PlanPhase::Brake;
    if (!zone_starts || m.mistake_zone == i || config.skill >= 1.0) return;
    m.mistake_zone = i;
    const double u = unitFrom(m.rng);
    if (u >= kMistakeRate * (1.0 - config.skill)) return;
    const double pick = unitFrom(m.rng);
    const double size = 0.5 + 0.5 * unitFrom(m.rng);  // how badly, of the most
    m.mistake_kind = static_cast<std::int32_t>(pick < 0.35 ? MistakeKind::LateBrake
                                               : pick < 0.55 ? MistakeKind::EarlyBrake
                                               : pick < 0.85 ? MistakeKind::RunWide
                                                             : MistakeKind::SlideLate);
    m.mistake_from = i;
    // To the corner's end: where the plan accelerates again, and a little on.
    std::size_t e = i;
    for (std::size_t k = 0; k < n && phase[e] != PlanPhase::Accelerate; ++k) e = (e + 1) % n;
    m.mistake_to = (e + 10) % n;
    m.mistake_side = course->next_corner_side.empty() ? 0 : course->next_corner_side[i];
    const double lack = 1.0 - config.skill;
    switch (static_cast<MistakeKind>(m.mistake_kind)) {
        case MistakeKind::LateBrake:
        case MistakeKind::EarlyBrake: m.mistake_amount = size * kLateBrakeAtSkill0 * lack; break;
        case MistakeKind::RunWide: m.mistake_amount = size * kWideAtSkill0 * lack; break;
        case MistakeKind::SlideLate: m.mistake_amount = size * kSlideLate; break;
        default: m.mistake_amount = 0.0;
    }
    ++m.mistakes;
}

MistakeKind RaceDriver::Impl::activeMistake() const {
    if (m.mistake_kind == 0) return MistakeKind::None;
    const std::size_t n = plan->plan.phase.size();
    // Within [from, to] round the lap.
    const std::uint64_t len = (m.mistake_to + n - m.mistake_from) % n;
    const std::uint64_t at = (m.station + n - m.mistake_from) % n;
    return at <= len ? static_cast<MistakeKind>(m.mistake_kind) : MistakeKind::None;
}

DriverInput RaceDriver::Impl::drive(const World& world, VehicleId self) {
    const VehicleState& s = world.state(self);
    const VehicleDef& def = course->vehicle;
    const RacingLine& line = course->line;
    const std::size_t n = line.size();
    const double dt = world.dt();
    ++m.ticks;
    locate(s.position);
    const Vec2 fwd{std::cos(s.heading_rad), std::sin(s.heading_rad)};
    const Vec2 left{-fwd.y, fwd.x};
    const double v = s.speed_mps, v_fwd = s.local_velocity.x;
    const double length = def.body.length_m, width = def.body.width_m;

    // Where along its station the car is, m past it (between −ds and ds).
    const double along = std::clamp(dot(s.position - line.points[m.station], line.tangents[m.station]),
                                    -plan->points[(m.station + n - 1) % n].ds_m, plan->points[m.station].ds_m);

    // ---- the grip as it is now: under the car, where it will brake, and one
    //      more station each tick round the lap ----
    // The slipperiest μ_road from here to its braking distance ahead (30 m
    // at least): what the gap to a car ahead is kept for.
    double mu_ahead = 1.0;
    {
        // (A station's grip changed when the surface under its point grips
        // otherwise than when it last planned.)
        auto changed = [&](std::size_t i) {
            const std::uint32_t k = course->samples[i].surface[1];
            return planGrip(world.surfaceNow(k)) != plan->seen[k];
        };
        if (m.ticks == 1) {  // the first look: the World's ground as it is, not the level's
            replan(world);
            m.replans = 0;
        }
        const double brake_dist = v * v / (2.0 * 0.5 * kGravity * def.tyres.peak_mu * plan->points[m.station].mu_road);
        std::size_t ahead = m.station;
        mu_ahead = plan->points[m.station].mu_road;  // (after a first replan: the World's ground)
        for (double d = 0.0; d < std::min(std::max(brake_dist, 30.0), 200.0);) {
            d += plan->points[ahead].ds_m;
            ahead = (ahead + 1) % n;
            mu_ahead = std::min(mu_ahead, plan->points[ahead].mu_road);
        }
        if (changed(m.station) || changed(ahead) || changed(m.check_at)) replan(world);
        m.check_at = (m.check_at + 1) % n;
    }

    // ---- the other cars: ahead in its lane, beside it, closing from behind ----
    const double line_lateral = dot(s.position - line.points[m.station], line.normals[m.station]);
    if (m.ticks == 1) {  // from the grid: its own lane first, merging once nobody is beside it
        m.offset_m = m.offset_goal_m =
            std::clamp(line_lateral, -line.room_right_m[m.station], line.room_left_m[m.station]);
    }
    const bool started = static_cast<double>(m.ticks) * dt > kStartHold;
    const double aggression = config.aggression;
    if ((m.ticks + self) % static_cast<std::uint64_t>(sense_every) == 0) {
        const double seen_dt = dt * sense_every;  // time since it last looked, s
        m.pass_cool_s = std::max(0.0, m.pass_cool_s - seen_dt);
        double gap = 1e9, closing = 0.0, rival_speed = 0.0, rival_line_lat = 0.0, rival_lat = 0.0;
        VehicleId ahead_id = 0;
        double push = 0.0;
        bool alongside = false;
        bool target_seen = false;
        double target_ahead = 0.0, target_line_lat = 0.0, target_gain = 0.0;
        double behind_gap = 1e9, behind_closing = 0.0;
        bool lapper_behind = false;
        const int my_laps = world.progress(self).laps;
        const int inside = course->next_corner_side.empty() ? 0 : course->next_corner_side[m.station];
        const bool corner_near = inside != 0 && course->next_corner_m[m.station] < kConcedeReach;
        bool concede = false;
        const double sight2 = config.sight_m * config.sight_m;
        // Single file ahead: the road beside the line narrows, within
        // kSingleFileReach, to less than two cars side by side need (a
        // narrow passage). Two cars meeting at its mouth would each wait for
        // the other: the one behind along the line gives way, level the one
        // with the higher number.
        // (And no pulling out to pass or to go round a stopped car within
        // kNoPassBefore of it: in a queue for a passage, a car that went
        // round the one ahead arrived beside it at the mouth, nosed into the
        // wall there, and the queue behind it locked.)
        const double narrow_at = (*narrow_ahead_m)[m.station];  // m along the line to the first place too narrow for two
        const bool single_file = narrow_at <= kSingleFileReach;
        bool giving_way = false;
        for (VehicleId id : rivals) {
            if (id == self || !world.hasVehicle(id)) continue;
            const VehicleState& o = world.state(id);
            const Vec2 d = o.position - s.position;
            if (dot(d, d) > sight2) continue;
            const double ahead = dot(d, fwd), lat = dot(d, left);
            const double ov = dot(o.velocity, fwd);
            const double r_line_lat = dot(o.position - line.points[m.station], line.normals[m.station]);
            if (id == m.pass_target) {
                target_seen = true;
                target_ahead = ahead;
                target_line_lat = r_line_lat;
                target_gain = v_fwd - dot(o.velocity, fwd);
            }
            // Side by side: each keeps its own lane (no merging onto the line
            // into a car beside it), and kSideRoom between them.
            if (std::fabs(ahead) < length + 2.0 && std::fabs(lat) < width + 2.5) alongside = true;
            // A car beside it on the inside of the corner coming up has the
            // corner: the car on the outside gives it room and lifts.
            if (corner_near && std::fabs(ahead) < length && std::fabs(lat) < width + 2.5 && lat * inside > 0.0)
                concede = true;
            if (std::fabs(ahead) < length + 0.5 && std::fabs(lat) < width + kSideRoom) {
                const double want = width + kSideRoom - std::fabs(lat);
                push += lat > 0.0 ? -want : want;
            }
            // In its path ahead (its lane: the width of both cars and a margin).
            const bool in_lane = std::fabs(lat) < width + 0.8 ||
                                 (ahead < 25.0 && std::fabs(r_line_lat - m.offset_goal_m) < width + 0.8);
            // (Beside it at a single-file place's mouth, ahead of it along
            // the line or level with a lower number: that car goes first.)
            const double along_line = dot(d, line.tangents[m.station]);
            const bool has_way = single_file && std::fabs(lat) < width + kSingleFileSide && ahead > -length &&
                                 ahead < length + kGapMin && (along_line > 0.5 || (along_line > -0.5 && id < self));
            if ((ahead > 0.5 * length && in_lane) || has_way) {
                const double bumper = ahead - length;
                if (bumper < gap) {
                    giving_way = has_way && !(ahead > 0.5 * length && in_lane);
                    gap = bumper;
                    closing = v_fwd - ov;
                    rival_speed = ov;
                    rival_line_lat = r_line_lat;
                    rival_lat = lat;
                    ahead_id = id;
                }
            }
            // Closing from behind, in its wake.
            if (ahead < -0.5 * length && ahead > -30.0 && std::fabs(lat) < width + 3.0) {
                const double bumper = -ahead - length;
                if (bumper < behind_gap) {
                    behind_gap = bumper;
                    behind_closing = ov - v_fwd;
                    lapper_behind = world.progress(id).laps > my_laps;
                }
            }
        }
        const bool ahead_found = ahead_id != 0;
        m.rival_speed_mps = ahead_found ? rival_speed : 1e9;
        m.follow_speed_mps = 1e9;
        // More room on slippery ground: a car ahead that slides is harder to miss.
        // (The ground it will brake on: ice ahead means a longer gap now.)
        const double slippery = std::clamp(0.85 / std::max(0.05, mu_ahead), 1.0, 3.0);
        // (A bolder driver follows closer: 0.35 s at aggression 0, 0.2 s at 1.)
        const double safe = kGapMin + (kGapTime - kGapTimeBold * aggression) * v * slippery;
        // Near: within 2.5 s of closing, or within the distance it needs to
        // brake to the rival's speed (ice).
        const double a_near = 0.6 * def.tyres.peak_mu * mu_ahead * kGravity;
        const double stop_gap = closing > 0.0 ? (v_fwd * v_fwd - std::max(0.0, v_fwd - closing) * std::max(0.0, v_fwd - closing)) /
                                                    (2.0 * a_near)
                                              : 0.0;
        const double near = std::max(safe + std::max(0.0, closing) * 2.5 + 4.0, safe + stop_gap + 4.0);
        // The gap a faster car closes to behind one it means to pass (on
        // grippy ground: on ice it keeps the safe gap).
        const double attack = std::min(safe, kGapMin + kAttackTime * v);
        // (Backing out is not interrupted: the traffic only sets its speed.)
        const bool recovering = m.mode == DriverMode::Reversing;
        // Room beside the line over the stretch it pulls out on (a second,
        // 15 m at least: where the line runs to a corner's apex the inside
        // closes, and the car it dives inside of has to leave it room).
        double pass_l = 1e9, pass_r = 1e9;
        // (A dive for the inside needs the room only to the corner: it
        // arrives there alongside, and the car on the outside gives way.)
        double dive_l = 1e9, dive_r = 1e9;
        {
            const double reach = std::max(15.0, kPassLookTime * v);
            const double dive_reach = inside != 0 ? std::min(reach, std::max(kDiveRoomMin, static_cast<double>(course->next_corner_m[m.station]))) : reach;
            double d = 0.0;
            // (On ground fit to race on: a pass is no pass through the powder.)
            for (std::size_t k = 0, i = m.station; k < n && d <= reach; ++k, i = (i + 1) % n) {
                pass_l = std::min(pass_l, line.pass_left_m[i]);
                pass_r = std::min(pass_r, line.pass_right_m[i]);
                if (d <= dive_reach) dive_l = pass_l, dive_r = pass_r;
                d += plan->points[i].ds_m;
            }
        }
        // Centre to centre beside a car it passes: its width and the room
        // between (a bolder driver leaves less).
        const double need = width + kSideRoom + 0.2 - kPassSqueeze * aggression;
        auto fits = [&](double goal) { return goal <= pass_l && -goal <= pass_r; };

        // An overtake under way: beside the car it passes, until it is ahead
        // of it (or the room runs out, or the pass takes too long).
        if (m.mode == DriverMode::Overtaking && !recovering) {
            // (The clock runs while it gains nothing: a pass that closes in
            // a little at each corner goes on.)
            m.pass_s = target_gain > 0.3 ? std::max(0.0, m.pass_s - seen_dt) : m.pass_s + seen_dt;
            const bool done = !target_seen || target_ahead < -(length + kPassClear);
            // (Fallen back from it: a pass from that far is only a worse line.)
            const bool dropped = target_seen && target_ahead - length > safe + kPassStartGap + 8.0;
            const double goal = target_line_lat + m.pass_side * need;
            if (done || dropped || m.pass_s > kPassGiveUp) {
                m.mode = DriverMode::Racing;
                m.pass_target = 0;
                m.pass_cool_s = done ? 0.0 : kPassCoolDown;
            } else if (!fits(goal) && target_ahead > length && std::fabs(m.offset_m - target_line_lat) < 0.5 * width) {
                m.mode = DriverMode::Following;  // the gap closed before it got alongside
                m.pass_target = 0;
                m.pass_cool_s = kPassCoolDown;
            } else {
                m.offset_goal_m = std::clamp(goal, -pass_r, pass_l);
            }
        }
        if (!recovering && m.mode != DriverMode::Overtaking && ahead_found && gap < near) {
            // Faster: closing on it, or its own plan a moment ahead quicker
            // than the rival goes now (it loses time behind it).
            // (Or held back behind it a while: a car a percent slower never
            // opens a gap, but it costs time lap after lap.)
            const bool faster = closing > 0.3 || planSpeedAt(20.0) > rival_speed + 0.5 - 0.5 * aggression ||
                                m.held_s > kHeldBeforePass;
            // A car stopped ahead (not the grid's pulling away): go round it, slowly.
            const bool parked = started && rival_speed < 1.0;
            // (No passing on snow or ice: there is no grip to spare.)
            const bool grippy = mu_ahead > kPassMinMu;
            m.mode = DriverMode::Following;
            m.attacking = started && faster && grippy;
            // (Out of the line only once it is close: within a few metres of
            // the gap it keeps, it pulls out and goes by.)
            // It closes up behind on the line (in the wake: a line beside it
            // through the corners is slower than the racing line), and pulls
            // out only once it is right behind; toward a corner from a
            // little further (it dives for the inside and brakes later).
            const double brake_reach = v * v / (2.0 * std::max(1.0, course->car.brake_decel_mps2)) + kDiveReach;
            const bool to_corner = inside != 0 && course->next_corner_m[m.station] < brake_reach;
            const bool close = gap < attack + (to_corner ? kPassStartGap : kSlingGap);
            if (((started && faster && grippy && close && m.pass_cool_s <= 0.0) || parked) && narrow_at > kNoPassBefore) {
                // The side: the inside of the next corner when it fits there
                // (it arrives on the inside, brakes later and has the line),
                // else the other.
                const double to_l = rival_line_lat + need, to_r = rival_line_lat - need;
                int side = 0;
                // (Else the side of a pass given up: no weaving from side to side.)
                const int first = inside != 0 ? inside
                                  : m.pass_side != 0 ? m.pass_side
                                                     : (pass_l - rival_line_lat >= pass_r + rival_line_lat ? 1 : -1);
                const bool dive = to_corner && first == inside;
                auto fits_first = [&](double goal) { return dive ? goal <= dive_l && -goal <= dive_r : fits(goal); };
                if (fits_first(first > 0 ? to_l : to_r)) side = first;
                else if (fits(first > 0 ? to_r : to_l)) side = -first;
                if (side != 0) {
                    m.mode = DriverMode::Overtaking;
                    m.pass_side = side;
                    m.pass_target = ahead_id;
                    m.pass_s = 0.0;
                    m.offset_goal_m = side > 0 ? to_l : to_r;
                    target_seen = true;
                    target_ahead = gap + length;
                    target_line_lat = rival_line_lat;
                } else if (parked) {  // squeeze past on the roomier side
                    m.offset_goal_m = pass_l - rival_line_lat > pass_r + rival_line_lat ? pass_l : -pass_r;
                }
            }
        } else if (!recovering && m.mode != DriverMode::Overtaking) {
            m.mode = DriverMode::Racing;
            m.attacking = false;
            if (!alongside) m.offset_goal_m = 0.0;
            if (!ahead_found || gap > near) m.pass_side = 0;  // (free again: the next pass picks its side anew)
        }
        // Never into the car ahead in its lane: close only as fast as it
        // could still brake to its speed by the safe gap, on the ground under
        // it (on ice that is a long way); round a parked car at a crawl. The
        // car it passes holds it back only until it is beside it.
        if (ahead_found && gap < near) {
            // (How far beside it this car is, across its own heading.)
            const double apart = std::fabs(rival_lat);
            // Half out of its lane already, it may close to a car's length
            // (a touch now is a glance, not a rear-ending); beside it, not held at all.
            const double keep = apart >= 0.5 * width ? kGapMin : m.attacking ? attack : safe;
            if (apart < width + 0.3 || giving_way) {
                const double a_stop = 0.6 * def.tyres.peak_mu * mu_ahead * kGravity;
                const double rv = std::max(0.0, rival_speed);
                const double braking = std::sqrt(rv * rv + 2.0 * a_stop * std::max(0.0, gap - keep));
                const bool parked = started && rival_speed < 1.0;
                m.follow_speed_mps =
                    std::max(parked ? 2.5 : 0.0, std::min(braking, rival_speed + 0.8 * (gap - keep) + 1e9 * (gap > keep)));
            }
        }
        // Defending: a faster car close behind before a corner, not yet
        // alongside: it covers the inside once for that corner (no weaving:
        // one move, held to the corner).
        const std::uint64_t corner = inside != 0 ? (m.station + static_cast<std::uint64_t>(
                                                                    course->next_corner_stations[m.station])) % n
                                                 : n;
        if (!recovering && m.mode != DriverMode::Overtaking) {
            if (m.mode == DriverMode::Defending || m.mode == DriverMode::LettingBy) m.mode = DriverMode::Racing;
            if (lapper_behind && behind_gap < kLetByGap) {
                // A car a lap up close behind: off the line to the outside, and lift.
                m.mode = DriverMode::LettingBy;
                const int away = inside != 0 ? -inside : 1;
                m.offset_goal_m = std::clamp(away * need, -pass_r, pass_l);
            } else if (!lapper_behind && inside != 0 && behind_gap < kDefendGap && behind_gap > 0.5 &&
                       behind_closing > -0.5 && aggression > 0.0 && started && corner != m.defended_corner &&
                       course->next_corner_m[m.station] < kDefendReach) {
                m.mode = DriverMode::Defending;
                m.defended_corner = corner;
                m.defend_side = inside;
            }
            if (m.defended_corner < n && m.defend_side != 0 && corner == m.defended_corner && !lapper_behind) {
                // (Held until the corner: where the next corner is another one.)
                m.mode = DriverMode::Defending;
                const double cover = kDefendCover * aggression * (0.5 + 0.5 * config.skill);
                m.offset_goal_m = std::clamp(m.defend_side * cover, -pass_r, pass_l);
            } else {
                m.defend_side = 0;
            }
        }
        if (push != 0.0) m.offset_goal_m = m.offset_m + push;
        m.conceding = concede;
        // Held back: the car ahead keeps it under its own plan.
        const bool held = m.follow_speed_mps < planSpeedAt(along + std::max(1.0, v * kReactTime)) - 0.3;
        m.held_s = held ? m.held_s + seen_dt : std::max(0.0, m.held_s - seen_dt);
    }
    // ---- mistakes: a driver below skill 1 gets a corner wrong now and then ----
    chooseMistake();
    // Within the room the road leaves beside its line from here to where it
    // will be in a moment and a half (a bollard ahead narrows it before the
    // car gets there: a car in its grid lane must be off that lane by then).
    double room_l = line.room_left_m[m.station], room_r = line.room_right_m[m.station];
    const double room_ahead = std::max(kRoomAheadMin, kRoomAheadTime * v);
    for (std::size_t k = 0, i = m.station; k < n; ++k, i = (i + 1) % n) {
        room_l = std::min(room_l, line.room_left_m[i]);
        room_r = std::min(room_r, line.room_right_m[i]);
        if (line.s_m[i] - line.s_m[m.station] + (i < m.station ? line.length_m : 0.0) > room_ahead) break;
    }
    m.offset_goal_m = std::clamp(m.offset_goal_m, -room_r, room_l);
    // Back onto its line slowly, aside quickly (and quickly when the road
    // ahead narrows: that is not a merge).
    const bool squeezed = m.offset_m > room_l || m.offset_m < -room_r;
    double rate = std::fabs(m.offset_goal_m) < std::fabs(m.offset_m) && !squeezed ? kMergeRate : kOffsetRate;
    // In a corner at the limit there is no grip to spare for a lane change:
    // as slowly as the grip the turn leaves allows (0.3 of it at the limit).
    if (!squeezed) {
        const double a_grip = usableGrip(course->car, plan->points[m.station].mu_road, plan_config);
        const double a_turn = v * v * std::fabs(line.curvature[m.station]);
        rate *= std::clamp(1.0 - a_turn / std::max(0.1, a_grip), 0.3, 1.0);
    }
    m.offset_m += std::clamp(m.offset_goal_m - m.offset_m, -rate * dt, rate * dt);

    double mu_here_est = 1e9;  // the slipperiest ground under its tyres
    for (const TyreState& t : s.tyres)
        if (t.surface) mu_here_est = std::min(mu_here_est, t.surface->adhesion);
    if (mu_here_est > 1e8) mu_here_est = plan->points[m.station].mu_road;

    // ---- steering: pure pursuit of a point ahead on its line ----
    const double s_here = line.s_m[m.station] + along;
    // Further ahead when off its line (from a spawn, after a spin): a merge, not a swerve.
    const double off_now = std::fabs(line_lateral - m.offset_m);
    const double look = std::clamp(std::max(4.0 + 0.4 * v, 2.5 * off_now), 5.0, 35.0);
    std::size_t ti = m.station;
    double d = look + along;
    for (std::size_t k = 0; k < n && d > plan->points[ti].ds_m; ++k) {
        d -= plan->points[ti].ds_m;
        ti = (ti + 1) % n;
    }
    const std::size_t tj = (ti + 1) % n;
    const double tf = std::clamp(d / plan->points[ti].ds_m, 0.0, 1.0);
    const double s_target = s_here + look;
    double wander = 0.0;
    if (wander_amp_m > 0.0)
        wander = wander_amp_m * (std::sin(2.0 * kPi * s_target / wander_wave_m[0] + wander_phase[0]) +
                                  0.5 * std::sin(2.0 * kPi * s_target / wander_wave_m[1] + wander_phase[1])) /
                 1.5;
    // Running wide (a mistake): toward the corner's outside.
    if (activeMistake() == MistakeKind::RunWide) wander -= m.mistake_side * m.mistake_amount;
    // (The wander too stays within the room ahead: a bollard is not wandered into.)
    const double lateral = std::clamp(m.offset_m + wander, -std::min(room_r, line.room_right_m[ti]),
                                      std::min(room_l, line.room_left_m[ti]));
    const Vec2 target = line.points[ti] + (line.points[tj] - line.points[ti]) * tf + line.normals[ti] * lateral;
    const Vec2 dv = target - s.position;
    const Vec2 local{dot(dv, fwd), dot(dv, left)};
    const double alpha = std::atan2(local.y, local.x);
    const double wheelbase = def.body.wheelbase();
    const double delta = std::atan(2.0 * wheelbase * std::sin(alpha) / std::max(local.length(), 1.0));
    const double max_steer = physics::degToRad(def.steering.max_angle_deg);
    // Yaw damping: turning faster than the line asks (the rear stepping out)
    // steers against it, slower (the front washing wide) steers into it.
    const double yaw_wanted = v_fwd * line.curvature[m.station];
    const double delta_damped = delta - kYawDamping * (s.yaw_rate - yaw_wanted);
    double steer_fwd = std::clamp(-delta_damped / max_steer, -1.0, 1.0);
    // No more lock than the grip can use: the turn the road allows at this
    // speed (L·a/v²) plus the front tyres' peak slip. Beyond it they slide
    // and the car runs wide (on snow and ice above all).
    if (v > 3.0) {
        const double mu_grip = def.tyres.peak_mu * plan->points[m.station].mu_road * kGravity;
        const double useful = wheelbase * mu_grip / (v * v) + 1.2 * physics::degToRad(def.tyres.peak_slip_deg);
        const double cap = std::min(1.0, useful / max_steer);
        steer_fwd = std::clamp(steer_fwd, -cap, cap);
    }
    // Pulling away on slippery ground with the wheels at full lock, the
    // front tyres hold the car back more than the rear can push: less lock.
    // The same getting going on soft ground, or when it has not moved for a moment.
    double soft = 0.0;
    for (const TyreState& t : s.tyres)
        if (t.surface) soft = std::max(soft, t.surface->rolling_resistance);
    // What the ground lets it gain from rest, m/s² (the driven tyres' share
    // of the grip): on ice a car takes seconds to reach a walking pace, and
    // that is not being stuck. The recovery's times and distances scale with it.
    const double a_avail = std::max(0.2, def.tyres.peak_mu * mu_here_est * course->car.driven_share * kGravity);
    const double stuck_after = kStuckBeforeReverse + kStuckSpeed / a_avail;
    const double progress_min = std::min(kProgressMin, 0.25 * a_avail * kProgressWindow * kProgressWindow);
    if (v < 3.0 && (mu_here_est < 0.35 || soft > kSoftGround || m.stuck_s > 0.2)) {
        const double cap = (soft > kSoftGround ? 0.1 : 0.35) + 0.2 * v;  // in mud: straight out first
        steer_fwd = std::clamp(steer_fwd, -cap, cap);
    }

    // ---- speed: the plan a moment ahead, the traffic, the line's distance ----
    const MistakeKind mistake = activeMistake();
    // (Braking late: it reads the plan where it was a moment ago; early: further on.)
    const double misread = mistake == MistakeKind::LateBrake ? -m.mistake_amount
                           : mistake == MistakeKind::EarlyBrake ? m.mistake_amount : 0.0;
    double v_target = planSpeedAt(along + std::max(1.0, v * kReactTime) + misread);
    if (config.rubber_banding) v_target *= std::sqrt(m.pace);
    // Beside its line: the corners as they are on that path (an inside line
    // is tighter, an outside one wider), braking for them in time.
    if (std::fabs(lateral) > 0.3) {
        // Where the plan is held by the corner, a path outside the line is
        // wider (and faster) and one inside tighter; the braking for what
        // comes as it is on that path.
        const double kappa = plan->points[m.station].curvature;
        if (plan->plan.phase[m.station] == PlanPhase::Corner && std::fabs(kappa) > 1e-6) {
            const double widen = std::sqrt(std::max(0.2, 1.0 - kappa * lateral));
            v_target *= std::min(widen, kMaxWiden);
        }
        v_target = std::min(v_target, offsetSpeedLimit(lateral, along, v));
    }
    // Beside a car it passes, it pushes a little harder (the grip it keeps in hand, less).
    if (m.mode == DriverMode::Overtaking && m.follow_speed_mps > 1e8) v_target *= 1.0 + kPassPush * aggression;
    if (m.mode == DriverMode::LettingBy) v_target *= kLetByLift;
    if (m.conceding) v_target *= kConcedeLift;
    const double off_line = std::fabs(line_lateral - lateral);
    if (off_line > 4.0) v_target = std::min(v_target, std::max(8.0, 25.0 - 2.0 * off_line));
    if (std::fabs(alpha) > 1.2) v_target = std::min(v_target, 6.0);  // facing away: turn round slowly
    const double v_plan_here = v_target;  // before the car ahead holds it back
    v_target = std::min(v_target, m.follow_speed_mps);
    trace = {line_lateral, m.offset_m, m.offset_goal_m, v_target, planSpeedAt(along), m.follow_speed_mps};

    // The grip under the car now (its tyres'), for the pedals' limits.
    const double mu_here = mu_here_est;

    DriverInput in;
    const double err = v_target - v;
    // Braking the plan asks for over the next stretch, as a pedal.
    const double ahead_d = std::max(5.0, v * 0.5);
    const double v_next = planSpeedAt(along + ahead_d);
    const double need_decel = (v_fwd * v_fwd - std::min(v_next, v_target) * std::min(v_next, v_target)) / (2.0 * ahead_d);
    const double pedal_ff = std::max(0.0, need_decel) / std::max(1.0, course->car.brake_decel_mps2);
    // Without ABS no more pedal than the grip it brakes on holds: the
    // slipperiest of the ground under it and the plan's μ where its front
    // wheels will be in a moment (braking onto ice with asphalt's pedal
    // locked the wheels, and a locked wheel does not steer).
    double mu_brake = mu_here;
    {
        const double reach = def.body.cg_to_front_axle_m + std::max(1.0, v * kBrakeLookahead);
        std::size_t k = m.station;
        for (double gone = -along; gone < reach && k != (m.station + n - 1) % n; k = (k + 1) % n) {
            mu_brake = std::min(mu_brake, plan->points[k].mu_road);
            gone += plan->points[k].ds_m;
        }
    }
    double max_brake = def.assists.abs ? 1.0
                                       : std::min(1.0, def.tyres.peak_mu * mu_brake * kGravity * 0.95 /
                                                           std::max(1.0, course->car.brake_decel_mps2));
    // Braking for a car ahead (not for the plan's corners, whose braking the
    // plan already keeps inside the friction circle): in a corner the turn
    // takes its share of the grip first; braking hard mid-corner behind a
    // car on snow spun it. What is left, as a pedal, and a little always.
    // (The grip the turn leaves of the friction circle, m/s².)
    const double a_grip = def.tyres.peak_mu * mu_here * kGravity;
    const double a_lat = std::min(a_grip, v * std::fabs(s.yaw_rate));
    const double left_over = std::sqrt(std::max(0.0, a_grip * a_grip - a_lat * a_lat));
    if (m.follow_speed_mps < v_plan_here)
        max_brake = std::min(max_brake, std::max(kMinBrakeInTurn, left_over / std::max(1.0, course->car.brake_decel_mps2)));
    // Without ABS, in a turn the turn's share of the grip first, the
    // pedal what is left (braking on ice into the hairpin at the straight's
    // limit locked all four wheels, and a locked wheel does not steer).
    if (!def.assists.abs) {
        max_brake = std::min(max_brake, std::max(0.25 * max_brake, 0.95 * left_over / std::max(1.0, course->car.brake_decel_mps2)));
    }
    if (err < -0.2) {
        in.brake = std::clamp(pedal_ff + 0.4 * (-err - 0.2), 0.0, max_brake);
        // A wheel locked all the same (it slides, so it grips less than the
        // pedal that locked it): off the brake until it turns again, as a
        // driver without ABS pumps the pedal.
        if (!def.assists.abs)
            for (const TyreState& ty : s.tyres)
                if (ty.slip_ratio < -kLockedSlip && ty.slip_speed_mps > kSpinSlipSpeed) in.brake = 0.0;
    } else {
        // Where the plan accelerates, full throttle; near a steady speed, enough to hold it.
        const double accelerating = v_next > v_target + 0.2 ? 0.2 : 0.0;
        in.throttle = std::clamp(0.3 + 0.6 * err + accelerating, 0.0, 1.0);
    }
    // Wheelspin: a driven tyre past its budget halves the throttle allowed,
    // which comes back once the tyres grip (as a driver without traction control).
    // (By the slip ratio: a tyre's sliding flag also stays set while it
    // slides sideways, which is not wheelspin.)
    const double spin_at = 2.5 * def.tyres.peak_slip_ratio;
    // (And by the speed it slips at: crawling, a few cm/s of slip is a large
    // ratio but no spin; taking it for one halved the throttle in powder
    // until the car could not move.)
    auto spins = [&](int t) {
        const TyreState& ty = s.tyres[static_cast<std::size_t>(t)];
        return std::fabs(ty.slip_ratio) > spin_at && ty.slip_speed_mps > kSpinSlipSpeed;
    };
    const bool spinning = def.drive == DriveLayout::Front ? (spins(kFrontLeft) || spins(kFrontRight))
                          : def.drive == DriveLayout::Rear
                              ? (spins(kRearLeft) || spins(kRearRight))
                              : (spins(kFrontLeft) || spins(kFrontRight) || spins(kRearLeft) || spins(kRearRight));
    // The throttle the driven tyres can take: their share of the grip over
    // the engine's pull in the gear it would use (as a driver feels for it).
    double traction_cap = 1.0;
    if (!def.assists.traction_control) {
        const PlanCar& car = course->car;
        const double pull = driveForce(car, std::max(0.0, v_fwd));
        // The ground's resistance under it, per unit weight (its rolling
        // resistance is `soft`, the most under any tyre).
        double sinking = 0.0;
        for (const TyreState& t : s.tyres)
            if (t.surface) sinking = std::max(sinking, t.surface->sink_drag_per_mps * std::fabs(v_fwd));
        const double weight = car.mass_kg * kGravity;
        // Past its share of the grip a driven wheel spins (soft ground's
        // resistance does not hold it back: it only holds the car).
        const double grip = def.tyres.peak_mu * mu_here * car.driven_share * weight;
        if (pull > 0.0) traction_cap = std::clamp(1.1 * grip / pull, 0.1, 1.0);
        // A wheel that spins regrips only well below its grip: back off
        // hard, then feed the throttle in again. Slow (pulling away, stuck
        // in powder) a driver feels for the grip: each pull-away starts
        // under the model's cap, then the throttle creeps up past it until
        // a wheel spins (the cap's model can be short of what the ground
        // holds against its resistance: powder's rolling drag is most of it).
        const bool slow = v < kPullAwaySpeed;
        const double ceiling = slow ? 1.0 : traction_cap;
        if (spinning && m.last_throttle > 0.0)
            m.throttle_limit *= 0.5;
        else
            m.throttle_limit = std::min(ceiling, m.throttle_limit + (m.throttle_limit < 0.8 * traction_cap ? 0.6 : kFeelRate) * dt);
        if (slow && !m.was_slow) m.throttle_limit = std::min(m.throttle_limit, 0.8 * traction_cap);
        m.was_slow = slow;
        // Never less than what the ground under it holds the whole car
        // back with (rolling resistance is a torque on the wheels since
        // physics v4: a cap below it left a car standing in powder for 351 s).
        const double floor = pull > 0.0 ? std::min(1.0, kResistanceMargin * (soft + sinking) * weight / pull) : 0.0;
        m.throttle_limit = std::max(m.throttle_limit, floor);
        in.throttle = std::min(in.throttle, m.throttle_limit);
    }
    in.steer = steer_fwd;

    // ---- catching a slide: the rear stepping out further than the front ----
    // (On ice a rear-driven car that the throttle or a bump turns slides
    // round slowly; yaw damping alone is too little, too late.) Off the
    // pedals and the front wheels along the way the front axle travels,
    // as a driver counter-steers, until the rear grips again.
    if (v_fwd > kSlideMinSpeed) {
        const double vy = s.local_velocity.y, r = s.yaw_rate;
        const double rear_travel = std::atan2(vy - def.body.cg_to_rear_axle_m * r, v_fwd);
        const double front_travel = std::atan2(vy + def.body.cg_to_front_axle_m * r, v_fwd);
        const double front_slip = s.steer_rad - front_travel;
        const double slide_at = kSlideRear * physics::degToRad(def.tyres.peak_slip_deg);
        const bool sliding = std::fabs(rear_travel) > slide_at && std::fabs(rear_travel) > std::fabs(front_slip);
        // (A slide caught late, a mistake: it reacts only once it has slid a while.)
        m.slide_s = sliding ? m.slide_s + dt : 0.0;
        const double react = activeMistake() == MistakeKind::SlideLate ? m.mistake_amount : 0.0;
        if (sliding && m.slide_s > react) {
            in.steer = std::clamp(-front_travel / max_steer, -1.0, 1.0);
            if (def.drive != DriveLayout::Front) in.throttle = 0.0;
            in.brake = 0.0;
        }
    }

    // ---- recovery: backing out when it cannot go on ----
    // The watchdog: whatever the reason (crawling against a car, the
    // wrong way round, wheels spinning), no progress along the lap for
    // kProgressWindow while it means to go is stuck too.
    // A watchdog window begins here: where along the lap, and how far its
    // heading was off its way on.
    // How far its heading is off the line's way at its station, rad.
    // (Only when it is needed: slow, or recovering.)
    auto headingOff = [&] {
        return std::fabs(std::atan2(cross(line.tangents[m.station], fwd), dot(line.tangents[m.station], fwd)));
    };
    // Whether the straight way from its nose to the point it pursues is
    // clear of walls and obstacles for its width (the level's free space):
    // a bollard between it and its line is not driven into.
    auto directWayClear = [&]() {
        const FreeSpace& fs = line.free_space;
        if (fs.empty()) return true;
        const Vec2 from = s.position + fwd * (0.5 * length);
        const Vec2 way = target - from;
        const int steps = static_cast<int>(std::ceil(way.length() / 0.5));
        for (int k = 0; k <= steps; ++k)
            if (fs.clearanceAt(from + way * (steps > 0 ? static_cast<double>(k) / steps : 0.0)) < 0.5 * width + 0.1)
                return false;
        return true;
    };
    // Plans its way back to the line from here: 1 a move to drive, 2 on the
    // line already and facing along it (the recovery ends), 0 no way found.
    auto planMove = [&]() -> int {
        // (A change of direction costs the time to stop and start again:
        // on ice seconds, a way with fewer legs is worth a longer one.)
        const double a_go = std::max(0.2, def.tyres.peak_mu * mu_here_est * course->car.driven_share * kGravity);
        const double switch_m = std::min(15.0, kSwitchCost + 4.0 * kManoeuvreSpeedMin * kManoeuvreSpeedMin / a_go);
        // (On ice a car driven at the rear, at full lock on the throttle,
        // slides round on a circle a third of full lock's: facing back up
        // ice_hairpin's hairpin it came round in 8 s within 6 m.)
        const double turn_gain = mu_here_est < kSlideTurnMu && def.drive != DriveLayout::Front ? kSlideTurnGain : 1.0;
        const driver_detail::PathCar car{length, width, wheelbase, max_steer, switch_m, turn_gain};
        const int moving = v_fwd > 0.3 ? 1 : v_fwd < -0.3 ? -1 : 0;
        const driver_detail::PathMove pm =
            driver_detail::planRecoveryPath(line, car, s.position, s.heading_rad, moving, pathScratch());
        m.plan_in_s = kPlanEvery;
        if (!pm.found || pm.at_line) {
            m.plan_dir = 0;
            m.plan_steer = 0.0;
            return pm.at_line ? 2 : 0;
        }
        // On the road near the line, facing nearly along its way on and
        // toward the point it pursues, and the way going forward (or a last
        // leg in reverse onto the line): pure pursuit merges from here.
        // (Near the line: from further off, pursuit merges slowly, and a
        // bollard between was driven into.)
        const bool on_road = std::fabs(line_lateral) < kPlannedHandOff && line_lateral < line.room_left_m[m.station] &&
                             -line_lateral < line.room_right_m[m.station];
        const double heading_off = headingOff();
        if (on_road && heading_off < kPlannedHandOffHeading && std::fabs(alpha) < kPlannedHandOffHeading &&
            std::fabs(s.yaw_rate) < kPlannedHandOffYaw &&
            (pm.direction > 0 || pm.legs == 1) && directWayClear())
            return 2;
        m.plan_dir = pm.direction;
        m.plan_steer = pm.steer;
        m.plan_leg_m = pm.first_leg_m;
        return 1;
    };
    auto restartWatchdog = [&] {
        m.progress_s_m = s_here;
        m.progress_alpha_rad = alpha;
    };
    if (m.ticks == 1) restartWatchdog();
    m.progress_t_s += dt;
    bool no_progress = false;
    if (m.progress_t_s >= kProgressWindow) {
        double ahead = s_here - m.progress_s_m;
        if (ahead < -0.5 * line.length_m) ahead += line.length_m;
        if (ahead > 0.5 * line.length_m) ahead -= line.length_m;
        // (Not in the first seconds: a staggered grid waits, then pulls away.)
        const bool meant_to_go = static_cast<double>(m.ticks) * dt > kStartHold && planSpeedAt(along) > 1.5 &&
                                 (m.follow_speed_mps > 1e8 || m.rival_speed_mps < 1.5 || m.blocked_s > 0.0 ||
                                  std::fabs(alpha) > 1.6);  // (behind a car that moves: it waits)
        // (Out of mud a car creeps: a metre is progress there.)
        // Turning round toward its way on is progress too (on ice it is slow).
        const bool turning_round = std::fabs(m.progress_alpha_rad) - std::fabs(alpha) > kTurnProgress;
        no_progress = meant_to_go && !turning_round && ahead < (soft > kSoftGround ? std::min(1.0, progress_min) : progress_min);
        if (no_progress) m.stuck_total_s += kProgressWindow;  // with the time backing out: stuckSeconds()
        m.progress_t_s = 0.0;
        restartWatchdog();
    }
    if (m.mode == DriverMode::Reversing && m.planned) {
        // ---- a planned way back to the line: plan again every kPlanEvery
        //      from where it is, drive the first move at a walking pace ----
        m.planned_s += dt;
        // (Time lost, as backing out is: in reverse or at a crawl; driving
        // forward on its way at a pace is not stuck.)
        if (m.plan_dir < 0 || v < kStuckSpeed) m.stuck_total_s += dt;
        m.plan_in_s -= dt;
        m.stuck_s = v < 0.3 ? m.stuck_s + dt : std::max(0.0, m.stuck_s - dt);
        bool done = m.planned_s > kPlannedGiveUp;
        const int planned_now = !done && m.plan_in_s <= 0.0 ? planMove() : 1;
        if (planned_now == 2) done = true;
        if (!done && (planned_now == 0 || m.stuck_s > kPlannedStall)) {
            // Something the level's grid does not hold is in its way (a
            // car): it backs out from it instead.
            m.planned = false;
            m.creep_forward = m.plan_dir < 0;
            m.reverse_s = kReverseTime;
            m.reverse_from = s.position;
            m.reverse_steer = m.plan_steer > 0.0 ? 1.0 : -1.0;
            m.stuck_s = 0.0;
        }
        if (done) {
            m.mode = DriverMode::Racing;
            m.planned = false;
            m.stuck_s = 0.0;
            m.facing_away_s = 0.0;
            m.offset_m = m.offset_goal_m = 0.0;  // (onto the line: it is near it, facing along it)
            m.progress_t_s = -kProgressWindow;
            restartWatchdog();
        } else if (m.planned) {
            in = DriverInput{};
            const int dir = m.plan_dir;
            // As fast as the full-lock circle holds on this ground (on
            // kManoeuvreGrip of the grip), a walking pace at most.
            const double kappa_full = std::tan(max_steer) / std::max(0.5, wheelbase);
            // (And no faster than it can stop in what is left of this leg.)
            const double a_stop = kManoeuvreGrip * def.tyres.peak_mu * mu_here * kGravity;
            // (In reverse slower: a car backing tracks its way less well.)
            const double v_move = std::clamp(std::min(std::sqrt(a_stop / kappa_full), std::sqrt(2.0 * a_stop * std::max(0.0, m.plan_leg_m - 0.5))),
                                             kManoeuvreSpeedMin, dir > 0 ? kManoeuvreSpeedMax : kReverseSpeedMax);
            const double going = dir * v_fwd;  // m/s the way it means to go
            in.reverse = dir < 0;
            in.steer = -m.plan_steer;  // (the input steers right for +1)
            if (going < -0.3) {
                in.brake = 1.0;  // still rolling the other way: stop first
            } else {
                const double e = v_move - going;
                if (e < -0.3) in.brake = std::min(0.5, -0.3 * e);
                else in.throttle = std::clamp(0.2 + 0.4 * e, 0.0, std::min(0.8, m.throttle_limit));
                // Sliding round on ice (what the plan counts on there): on
                // the throttle at full lock, the rear wheels spinning.
                // (Off it while the heading still to come is less than the
                // rotation's own second's worth: the slide runs on.)
                const bool slide_turn = dir > 0 && std::fabs(m.plan_steer) > 0.5 && mu_here < kSlideTurnMu &&
                                        def.drive != DriveLayout::Front && headingOff() > std::fabs(s.yaw_rate) * 1.0 + 0.3;
                if (slide_turn && e > -0.5) {
                    in.brake = 0.0;
                    in.throttle = kSlideTurnThrottle;
                }
            }
        }
    }
    if (m.mode == DriverMode::Reversing && !m.planned) {
        m.reverse_s -= dt;
        m.stuck_total_s += dt;  // backing out is time lost stuck too
        in = DriverInput{};
        if (m.creep_forward) {  // blocked behind: out forwards, turning hard
            in.steer = -m.reverse_steer * (mu_here < 0.3 ? 0.5 : 1.0);
            if (s.gear < 0 && v_fwd < -0.3) in.brake = 1.0;
            else in.throttle = std::min(0.6, m.throttle_limit);
        } else {
            in.reverse = true;
            in.steer = m.reverse_steer * (mu_here < 0.3 ? 0.5 : 1.0);
            if (s.gear > 0 && v_fwd > 0.3) in.brake = 1.0;
            else in.throttle = std::min(0.8, m.throttle_limit);  // gently: a spinning wheel digs in
        }
        // This leg ends once it has gone far enough to turn, when the end it
        // moves toward comes up against something, or when it gets it
        // nowhere (slowly is still going: out of powder a car creeps back).
        const double moved = (s.position - m.reverse_from).length();
        const double leg_for = kReverseTime * (1.0 + 0.5 * ((m.recoveries - 1) % 3)) - m.reverse_s;
        const Vec2 end = m.creep_forward ? s.position + fwd * (0.5 * length + 0.1) : s.position - fwd * (0.5 * length + 0.1);
        const bool end_blocked = leg_for > 0.3 && world.rayCast(end, end + (m.creep_forward ? fwd : fwd * -1.0) * kLegClearance).has_value();
        if (moved > m.reverse_distance_m || m.reverse_s <= 0.0 || end_blocked ||
            (v < kStuckSpeed && leg_for > 2.0 && moved < 0.3 * leg_for)) {
            // Still facing away from its way on (across a narrow road, nosed
            // into a wall): the next leg the other way, with the other lock, a
            // three-point turn; else back to the race.
            if (std::fabs(alpha) > kTurnedRound && m.legs < kMaxLegs) {
                ++m.legs;
                m.creep_forward = !m.creep_forward;
                m.reverse_s = kReverseTime;
                m.reverse_from = s.position;
            } else {
                m.mode = DriverMode::Racing;
                m.stuck_s = 0.0;
                // A fresh window from here, twice as long: backing out lost ground
                // on purpose, and pulling away again takes a moment.
                m.progress_t_s = -kProgressWindow;
                restartWatchdog();
            }
        }
    } else if (m.mode != DriverMode::Reversing) {
        // Held up behind a car that does not move either (a pile-up, two
        // cars each waiting for the other) counts too, after a while.
        // (Behind a car that moves, however slowly, it waits: that is a queue.)
        const bool held = v_target <= 2.0 && m.follow_speed_mps < 2.0 && v < kStuckSpeed && m.rival_speed_mps < kStuckSpeed;
        m.blocked_s = held ? m.blocked_s + dt : 0.0;
        const bool trying = v_target > 2.0 || m.blocked_s > kBlockedBeforeStuck;
        if (s.gear < 0 && v_fwd < -0.3) {  // still rolling back from a recovery: stop first
            in.throttle = 0.0;
            in.brake = 1.0;
        }
        // Creeping out (of mud, from a wall) is progress, not stuck.
        // (Over half a second: out of powder a car gains 0.1 m/s in that.)
        if (m.ticks % static_cast<std::uint64_t>(std::max(1.0, 0.5 / dt)) == 0) {
            m.gaining = v > m.speed_half_s_ago_mps + 0.05;
            m.speed_half_s_ago_mps = v;
        }
        const bool gaining = m.gaining;
        if (trying && v < kStuckSpeed) {
            if (!gaining) m.stuck_s += dt;  // creeping faster and faster: give it time
        } else {
            m.stuck_s = std::max(0.0, m.stuck_s - 2.0 * dt);
        }
        // Slow and facing away from its way on (turned round, started the
        // wrong way): pure pursuit would follow the road backwards; it plans
        // its way round instead.
        const bool facing_away = v < 3.0 && headingOff() > kFacingAway;
        m.facing_away_s = facing_away ? m.facing_away_s + dt : std::min(0.0, m.facing_away_s + dt);
        const bool stuck_now = no_progress || m.stuck_s > stuck_after * (soft > kSoftGround ? 2.5 : 1.0);  // mud: longer
        if (stuck_now || m.facing_away_s > kFacingAwayFor) {
            m.mode = DriverMode::Reversing;
            m.reverse_s = kReverseTime * (1.0 + 0.5 * (m.recoveries % 3));
            m.reverse_from = s.position;
            // Facing away from its way on: back out further, to turn round.
            m.reverse_distance_m = kReverseDistance + (std::fabs(alpha) > 1.5 ? 3.0 : 0.0);
            // Backing out with the wheels the other way turns the nose toward the line.
            m.reverse_steer = steer_fwd >= 0.0 ? -1.0 : 1.0;
            if (m.recoveries % 4 == 3) m.reverse_steer = -m.reverse_steer;  // a retry the other way
            // Which way is open: a ray out of each end (walls, props, cars).
            // Blocked behind but open ahead (a car nosed into its tail in a
            // pile-up): out forwards instead, turning away.
            const Vec2 tail = s.position - fwd * (0.5 * length + 0.2);
            const Vec2 nose = s.position + fwd * (0.5 * length + 0.2);
            const bool back_blocked = world.rayCast(tail, tail - fwd * 3.0).has_value();
            const bool front_blocked = world.rayCast(nose, nose + fwd * 3.0).has_value();
            m.creep_forward = back_blocked && !front_blocked;
            m.legs = 0;
            ++m.recoveries;
            m.blocked_s = 0.0;
            m.progress_t_s = 0.0;
            restartWatchdog();
            // The way round: the other side of its line for a while.
            m.offset_goal_m = (m.recoveries % 2 ? 1.0 : -1.0) * (width + kSideRoom);
            m.stuck_s = 0.0;
            // Its way on out of reach as it faces (facing away from it, nosed
            // into a wall across the road, in a dead end): a planned way back
            // to the line, if the search finds one; else the backing out above.
            // (Backing out first when it is only nosed into something: the
            // backing and filling above gets a car across a narrow road out
            // in 3 s, its way planned in 7. A second recovery soon after the
            // first, facing back the way it came, or off the road, plans.)
            const bool again = m.recoveries > 1 && static_cast<double>(m.ticks - m.recovery_tick) * dt < kRecoveryAgain;
            m.recovery_tick = m.ticks;
            // (Off the road the line runs on, a dead end's street, the far
            // side of a wall: backing and filling does not get it back.)
            const bool off_road = line_lateral > line.room_left_m[m.station] + 1.0 ||
                                  -line_lateral > line.room_right_m[m.station] + 1.0;
            if (headingOff() > kFacingAway || again || off_road) {
                m.planned = true;
                m.planned_s = 0.0;
                if (planMove() != 1) {
                    m.planned = false;
                    if (!stuck_now) {  // (only facing away: it drives on, and looks again in a while)
                        m.mode = DriverMode::Racing;
                        --m.recoveries;
                        m.facing_away_s = -5.0;
                    }
                }
            }
            m.facing_away_s = std::min(0.0, m.facing_away_s);
        }
    }
    // Small quantisation keeps recorded tapes short.
    in.steer = std::round(in.steer * 100.0) / 100.0;
    // (On ice a twentieth of the throttle already spins the wheels: finer there.)
    const double pedal_steps = mu_here < 0.3 ? 100.0 : 20.0;
    in.throttle = std::round(in.throttle * pedal_steps) / pedal_steps;
    in.brake = std::round(in.brake * pedal_steps) / pedal_steps;
    m.last_throttle = in.throttle;
    m.last_speed_mps = v;
    return in;
}

}  // namespace traction
