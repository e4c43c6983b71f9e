#include "b2_convert.hpp"
#include "body_tags.hpp"
#include "vehicle_runtime.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/assists.hpp"
#include "traction/physics/braking.hpp"
#include "traction/physics/differential.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/aligning_moment.hpp"
#include "traction/physics/resistance.hpp"
#include "traction/physics/turning.hpp"
#include "traction/physics/tyre_curve.hpp"
#include "traction/physics/vehicle_dynamics.hpp"
#include "traction/physics/weight_transfer.hpp"
#include "traction/surface.hpp"

namespace traction::detail {

using namespace physics;

namespace {

Vec2 rotate(Vec2 v, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}
// Body frame ↔ world with the cosine and sine Box2D already keeps.
Vec2 toWorld(const b2Rot& q, Vec2 v) { return {q.c * v.x - q.s * v.y, q.s * v.x + q.c * v.y}; }
Vec2 toLocal(const b2Rot& q, Vec2 v) { return {q.c * v.x + q.s * v.y, -q.s * v.x + q.c * v.y}; }

// Time constant of the acceleration filter behind the weight transfer
// (decision 7), s: long enough to ignore a tick's noise, short next to a
// braking or cornering manoeuvre.
constexpr double kAccelFilterTau = 0.05;

}  // namespace

VehicleModel::VehicleModel(const VehicleDef& d) {
    const auto& b = d.body;
    drivetrain = drivetrainParams(d);
    differential.type = d.differential.type;
    differential.locking_ratio = d.differential.locking_ratio;
    differential.preload_nm = d.differential.preload_nm;
    differential.viscous_nm_s = d.differential.viscous_nm_per_rad_s;

    drag_constant = {dragConstant(b.frontal_area_m2, b.drag_coefficient_front, b.air_density_kg_m3),
                     dragConstant(b.side_area_m2, b.drag_coefficient_side, b.air_density_kg_m3)};
    mass_kg = b.mass_kg;
    // The brakes: calibrated so the whole car (drag, rolling resistance on a
    // hard road and the wheels' inertia included, the clutch open) stops
    // within the definition's distance from its speed (issue 10, defect 9).
    wheel_rotating_mass = d.tyres.inertia_kgm2 / (d.tyres.radius_m * d.tyres.radius_m);
    {
        const double v0 = d.brakes.stopping_speed_mps;
        const double x = physics::stoppingDistance(v0, d.brakes.deceleration());
        brake_decel = calibratedBrakeDeceleration(v0, x, b.mass_kg, -drag_constant.x,
                                                  d.tyres.rolling_resistance, 4.0 * wheel_rotating_mass);
    }
    // The handbrake: a lever torque, sized on the rear wheels' static mass,
    // by default 1.5·μ_max·g: enough to lock them on any ground (defect 4).
    const double hb_decel = d.brakes.handbrake_decel_mps2 > 0.0 ? d.brakes.handbrake_decel_mps2
                                                                 : 1.5 * d.tyres.peak_mu * kGravity;
    handbrake_decel = hb_decel * d.brakes.handbrake_scale;
    handbrake_force_n = handbrake_decel * 0.5 * b.mass_kg * b.cg_to_front_axle_m / b.wheelbase();
    max_steer_rad = degToRad(d.steering.max_angle_deg);
    for (const TorquePoint& p : d.engine.torque_curve) max_engine_torque_nm = std::max(max_engine_torque_nm, p.torque_nm);
    steer_rate_rad_s = degToRad(d.steering.rate_deg_per_s);
    peak_slip_rad = degToRad(d.tyres.peak_slip_deg);
    axle_peak_slip_rad = {degToRad(d.tyres.front_peak_slip_deg > 0.0 ? d.tyres.front_peak_slip_deg
                                                                      : d.tyres.peak_slip_deg),
                          degToRad(d.tyres.rear_peak_slip_deg > 0.0 ? d.tyres.rear_peak_slip_deg
                                                                     : d.tyres.peak_slip_deg)};
    axle_tan_peak_slip = {std::tan(axle_peak_slip_rad[0]), std::tan(axle_peak_slip_rad[1])};
    {
        const double front = 0.5 * b.mass_kg * kGravity * b.cg_to_rear_axle_m / b.wheelbase();
        const double rear = 0.5 * b.mass_kg * kGravity * b.cg_to_front_axle_m / b.wheelbase();
        static_load_n = {front, front, rear, rear};
    }

    const double half_track = 0.5 * b.track_width_m;
    tyre_offset = {Vec2{b.cg_to_front_axle_m, half_track}, Vec2{b.cg_to_front_axle_m, -half_track},
                   Vec2{-b.cg_to_rear_axle_m, half_track}, Vec2{-b.cg_to_rear_axle_m, -half_track}};
    for (int i = 0; i < 4; ++i) {
        const bool front = i < 2;
        driven[static_cast<std::size_t>(i)] = d.drive == DriveLayout::All ||
                                              (front ? d.drive == DriveLayout::Front
                                                     : d.drive == DriveLayout::Rear);
        driven_count += driven[static_cast<std::size_t>(i)] ? 1 : 0;
    }

    // Mass: the tyres are bodies of their own; the chassis carries the rest,
    // its centre placed so the whole car's centre of mass is the body origin.
    const double m_t = d.tyres.mass_kg;
    chassis_mass_kg = b.mass_kg - 4.0 * m_t;
    Vec2 tyre_moment;
    double tyre_inertia_sum = 0.0;
    tyre_yaw_inertia = m_t * (4.0 * d.tyres.radius_m * d.tyres.radius_m +
                              d.tyres.width_m * d.tyres.width_m) / 12.0;
    for (const Vec2& o : tyre_offset) {
        tyre_moment = tyre_moment + o * m_t;
        tyre_inertia_sum += m_t * dot(o, o) + tyre_yaw_inertia;
    }
    chassis_center = tyre_moment * (-1.0 / chassis_mass_kg);
    const double total_inertia = b.yaw_inertia_kgm2 > 0.0
                                     ? b.yaw_inertia_kgm2
                                     : b.mass_kg * (b.length_m * b.length_m + b.width_m * b.width_m) / 12.0;
    yaw_inertia = total_inertia;
    const double about_own_center = std::max(
        total_inertia - tyre_inertia_sum - chassis_mass_kg * dot(chassis_center, chassis_center),
        0.05 * total_inertia);
    chassis_inertia = about_own_center + chassis_mass_kg * dot(chassis_center, chassis_center);
    // What Box2D's five bodies add up to about the car's centre of mass: the
    // sub-steps' rigid car (vehicle_dynamics.hpp) must turn as they do.
    rigid_yaw_inertia = chassis_inertia + tyre_inertia_sum;
    box_center = chassisBoxCenter(d);

    if (d.tyres.model == TyreModel::MagicFormula) {
        const MagicFormulaDef& m = d.tyres.magic_formula;
        mf_tables = std::make_shared<const MagicFormulaTables>(
            magicFormulaTables(m.shape_x, m.curvature_x, m.shape_y, m.curvature_y));
        mf_axle = magicFormulaAxles(d);
    }

    setup.mass_kg = mass_kg;
    setup.yaw_inertia_kgm2 = rigid_yaw_inertia;
    setup.drag_constant = drag_constant;
    setup.differential = differential;
    setup.front_share = d.differential.front_share;
    setup.engine.traction_control = d.assists.traction_control;
    for (std::size_t i = 0; i < 4; ++i) {
        physics::WheelSetup& w = setup.wheels[i];
        w.offset_m = tyre_offset[i];
        w.peak_slip_ratio = d.tyres.peak_slip_ratio;
        w.tan_peak_slip = axle_tan_peak_slip[i < 2 ? 0 : 1];
        w.relax_long_m = d.tyres.longitudinal_relaxation_m;
        w.relax_lat_m = d.tyres.relaxation_length_m;
        w.radius_m = d.tyres.radius_m;
        w.inertia_kgm2 = d.tyres.inertia_kgm2;
        w.driven = driven[i];
    }
}

VehicleRuntime::VehicleRuntime(VehicleId id_, b2World& world, std::shared_ptr<const VehicleDef> d,
                               Pose pose)
    : id(id_), def(std::move(d)), model(*def), world_(&world) {
    createBodies(nullptr, pose);
    drivetrain.rpm = def->engine.idle_rpm;
    readState();
    state.engine_rpm = drivetrain.rpm;  // idling, before the first tick too
    last_velocity_ = state.velocity;
}

VehicleRuntime::VehicleRuntime(b2World& world, const VehicleSnapshot& s, const VehicleModel* model_of_def)
    : held(s.held), id(s.id), game_load(s.game_load), filter(s.filter), user_data(s.user_data), flight(s.flight), def(s.def), model(model_of_def ? *model_of_def : VehicleModel(*def)),
      input(s.input), state(s.state),
      drivetrain(s.drivetrain), world_(&world), last_velocity_(s.last_velocity), forces_finite_(s.forces_finite) {
    createBodies(&s, Pose{});
    state.steering_wheel_rad = steeringWheelAngle();  // (not in the state bytes: derived)
}

void VehicleRuntime::createBodies(const VehicleSnapshot* from, Pose pose) {
    const auto& b = def->body;
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = from ? from->chassis.position : toB2(pose.position);
    bd.angle = from ? from->chassis.angle : static_cast<float>(pose.heading_rad);
    // A bullet: Box2D sweeps a bullet's motion against other dynamic bodies
    // too (time of impact), not only against static ones. Without it two
    // cars closing faster than their overlap per tick (1.85 m a tick at
    // 2 × 200 km/h and 60 Hz) were pushed apart sideways and passed through
    // each other (issue 20). The tyres have no fixtures and need none.
    bd.bullet = true;
    chassis = world_->CreateBody(&bd);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * b.length_m), static_cast<float>(0.5 * b.width_m),
                 toB2(model.box_center), 0.0f);
    b2FixtureDef fd;
    fd.shape = &box;
    // No density: SetMassData below sets the mass, and Box2D would work out
    // the box's own for nothing (the body is at rest then, so either way
    // ends with the same bits).
    fd.density = 0.0f;
    fd.friction = static_cast<float>(def->body.friction);        // 0.4 unless the file says
    fd.restitution = static_cast<float>(def->body.restitution);  // 0.1 unless the file says
    fd.filter.categoryBits = filter.category;
    fd.filter.maskBits = filter.mask;
    chassis->CreateFixture(&fd);
    b2MassData md;
    md.mass = static_cast<float>(model.chassis_mass_kg);
    md.center = toB2(model.chassis_center);
    md.I = static_cast<float>(model.chassis_inertia);
    chassis->SetMassData(&md);
    if (from) applyMotion(chassis, from->chassis);

    // Tyres: bodies without fixtures, so they never collide (and cost the
    // broad-phase nothing); joined to the chassis by revolute joints whose
    // limits hold the steering angle (front) or 0 (rear).
    for (std::size_t i = 0; i < 4; ++i) {
        b2BodyDef td;
        td.type = b2_dynamicBody;
        td.position = from ? from->tyres[i].position
                           : toB2(pose.position + rotate(model.tyre_offset[i], pose.heading_rad));
        td.angle = from ? from->tyres[i].angle : bd.angle;
        tyres[i] = world_->CreateBody(&td);
        b2MassData tm;
        tm.mass = static_cast<float>(def->tyres.mass_kg);
        tm.center = {0.0f, 0.0f};
        tm.I = static_cast<float>(model.tyre_yaw_inertia);
        tyres[i]->SetMassData(&tm);
        if (from) applyMotion(tyres[i], from->tyres[i]);
        b2RevoluteJointDef jd;
        if (from) {
            jd.bodyA = chassis;
            jd.bodyB = tyres[i];
            jd.localAnchorA = from->anchor_chassis[i];
            jd.localAnchorB = from->anchor_tyre[i];
            jd.referenceAngle = from->reference_angle[i];
        } else {
            jd.Initialize(chassis, tyres[i], tyres[i]->GetPosition());
        }
        jd.enableLimit = true;
        jd.lowerAngle = from ? from->lower[i] : 0.0f;
        jd.upperAngle = from ? from->upper[i] : 0.0f;
        joints[i] = static_cast<b2RevoluteJoint*>(world_->CreateJoint(&jd));
    }
    // What contacts and ray casts report it as (body_tags.hpp).
    for (b2Fixture* f = chassis->GetFixtureList(); f; f = f->GetNext())
        f->GetUserData().pointer = tagOf(BodyKind::Vehicle, id);
}

BodyMotion motionOf(const b2Body* body) {
    return {body->GetPosition(), body->GetAngle(), body->GetLinearVelocity(), body->GetAngularVelocity(),
            body->IsAwake(), body->IsEnabled()};
}

void applyMotion(b2Body* body, const BodyMotion& m) {
    body->SetLinearVelocity(m.velocity);
    body->SetAngularVelocity(m.angular_velocity);
    if (!m.awake) body->SetAwake(false);
    if (!m.enabled) body->SetEnabled(false);
}

bool VehicleRuntime::takeControl(const StageControl& c) {
    auto scale = [](double v) { return v >= 0.0 && v <= kMaxStageScale; };  // false for NaN
    if (!std::isfinite(c.drive_torque_nm)) return false;
    for (std::size_t i = 0; i < 4; ++i)
        if (!scale(c.brake_scale[i]) || !scale(c.grip_scale[i])) return false;
    wheel_torque_nm_ = c.drive_torque_nm;
    brake_scale_ = c.brake_scale;
    grip_scale_ = c.grip_scale;
    controlled_ = true;
    return true;
}

void VehicleRuntime::rebuildBodies(b2World& world, const VehicleSnapshot& s, bool destroy_old) {
    if (destroy_old) destroyBodies();
    world_ = &world;
    createBodies(&s, Pose{});
}

void VehicleRuntime::setFilter(const CollisionFilter& f) {
    filter = f;
    b2Filter bf;
    bf.categoryBits = f.category;
    bf.maskBits = f.mask;
    for (b2Fixture* x = chassis->GetFixtureList(); x; x = x->GetNext()) x->SetFilterData(bf);
}

void VehicleRuntime::refilter() {
    for (b2Fixture* x = chassis->GetFixtureList(); x; x = x->GetNext()) x->Refilter();
}

VehicleSnapshot VehicleRuntime::save() const {
    VehicleSnapshot s;
    s.id = id;
    s.def = def;
    s.input = input;
    s.state = state;
    s.drivetrain = drivetrain;
    s.held = held;
    s.forces_finite = forces_finite_;
    s.game_load = game_load;
    s.last_velocity = last_velocity_;
    s.filter = filter;
    s.user_data = user_data;
    s.flight = flight;
    s.chassis = motionOf(chassis);
    for (std::size_t i = 0; i < 4; ++i) {
        s.tyres[i] = motionOf(tyres[i]);
        s.anchor_chassis[i] = joints[i]->GetLocalAnchorA();
        s.anchor_tyre[i] = joints[i]->GetLocalAnchorB();
        s.reference_angle[i] = joints[i]->GetReferenceAngle();
        s.lower[i] = joints[i]->GetLowerLimit();
        s.upper[i] = joints[i]->GetUpperLimit();
    }
    return s;
}

VehicleRuntime::~VehicleRuntime() {
    if (detached_) return;
    destroyBodies();
}

void VehicleRuntime::destroyBodies() {
    for (b2RevoluteJoint* j : joints) world_->DestroyJoint(j);
    for (b2Body* t : tyres) world_->DestroyBody(t);
    world_->DestroyBody(chassis);
}

void VehicleRuntime::reset(Pose pose) {
    if (held) {
        chassis->SetEnabled(true);
        for (b2Body* t : tyres) t->SetEnabled(true);
        held = false;
    }
    forces_finite_ = true;
    game_load = {};
    chassis->SetTransform(toB2(pose.position), static_cast<float>(pose.heading_rad));
    chassis->SetLinearVelocity({0, 0});
    chassis->SetAngularVelocity(0);
    for (std::size_t i = 0; i < 4; ++i) {
        tyres[i]->SetTransform(toB2(pose.position + rotate(model.tyre_offset[i], pose.heading_rad)),
                               static_cast<float>(pose.heading_rad));
        tyres[i]->SetLinearVelocity({0, 0});
        tyres[i]->SetAngularVelocity(0);
        joints[i]->SetLimits(0.0f, 0.0f);
    }
    drivetrain = {};
    drivetrain.rpm = def->engine.idle_rpm;
    // Put down: on the ground, whatever it was doing.
    flight = {};
    state.airborne = false;
    state.height_m = state.vertical_speed_mps = 0.0;
    front_angle_ = {};
    front_cos_ = {1.0, 1.0};
    front_sin_ = {};
    force_accel_ = {};
    state = {};
    readState();
    state.engine_rpm = drivetrain.rpm;
    last_velocity_ = state.velocity;
}

namespace {
// x·0 is 0 for every finite x and NaN for an infinity or a NaN, so one sum
// of them tests a body's seven floats with no branch (a few adds a body).
float zeroIfFinite(const b2Body* b) {
    const b2Transform& t = b->GetTransform();
    const b2Vec2 v = b->GetLinearVelocity();
    return t.p.x * 0.0f + t.p.y * 0.0f + t.q.s * 0.0f + t.q.c * 0.0f + v.x * 0.0f + v.y * 0.0f +
           b->GetAngularVelocity() * 0.0f;
}
}  // namespace

bool VehicleRuntime::bodiesFinite() const {
    float sum = zeroIfFinite(chassis);
    for (const b2Body* t : tyres) sum += zeroIfFinite(t);
    return sum == 0.0f && std::isfinite(drivetrain.rpm);
}

void VehicleRuntime::hold() {
    held = true;
    game_load = {};
    // Pose and velocities in `state` are the last finite tick's (readState
    // has not run since); what this tick's stages computed may not be.
    const auto clean = [](double& v) {
        if (!std::isfinite(v)) v = 0.0;
    };
    for (TyreState& t : state.tyres) {
        clean(t.load_n), clean(t.force_n.x), clean(t.force_n.y), clean(t.budget_n);
        clean(t.slip_angle_rad), clean(t.slip_ratio), clean(t.spin_rad_s), clean(t.slip_speed_mps);
    }
    clean(state.steer_rad), clean(state.local_accel.x), clean(state.local_accel.y);
    clean(force_accel_.x), clean(force_accel_.y), clean(front_angle_[0]), clean(front_angle_[1]);
    for (TyreState& t : state.tyres) clean(t.deflection_m.x), clean(t.deflection_m.y);
    clean(front_cos_[0]), clean(front_cos_[1]), clean(front_sin_[0]), clean(front_sin_[1]);
    if (!std::isfinite(drivetrain.rpm)) drivetrain.rpm = def->engine.idle_rpm;
    clean(drivetrain.lockout_s);
    state.engine_rpm = drivetrain.rpm;
    state.velocity = {};
    state.local_velocity = {};
    state.speed_mps = 0.0;
    state.yaw_rate = 0.0;
    last_velocity_ = {};
    // Disabled first: a disabled body has no broad-phase proxy, so moving it
    // back touches nothing.
    chassis->SetEnabled(false);
    chassis->SetTransform(toB2(state.position), static_cast<float>(state.heading_rad));
    chassis->SetLinearVelocity({0, 0});
    chassis->SetAngularVelocity(0);
    for (std::size_t i = 0; i < 4; ++i) {
        tyres[i]->SetEnabled(false);
        tyres[i]->SetTransform(toB2(state.tyres[i].position), static_cast<float>(state.tyres[i].angle_rad));
        tyres[i]->SetLinearVelocity({0, 0});
        tyres[i]->SetAngularVelocity(0);
    }
}

void VehicleRuntime::setMotion(Vec2 velocity, double yaw_rate) {
    const b2Vec2 c = chassis->GetPosition();
    auto at = [&](const b2Body* b) {
        const b2Vec2 r = b->GetPosition() - c;  // ω × r, ω about z
        return toB2(velocity + Vec2{-yaw_rate * r.y, yaw_rate * r.x});
    };
    chassis->SetLinearVelocity(toB2(velocity));
    chassis->SetAngularVelocity(static_cast<float>(yaw_rate));
    for (b2Body* t : tyres) {
        t->SetLinearVelocity(at(t));
        t->SetAngularVelocity(static_cast<float>(yaw_rate));
    }
    readState();
    last_velocity_ = state.velocity;
    // Rolling with the car, not skidding: each wheel spins at its speed along itself.
    for (std::size_t i = 0; i < 4; ++i) {
        const b2Rot& q = tyres[i]->GetTransform().q;
        const b2Vec2 v = tyres[i]->GetLinearVelocity();
        state.tyres[i].spin_rad_s = (q.c * v.x + q.s * v.y) / def->tyres.radius_m;
    }
}

// ---- stage: inputs ---------------------------------------------------------
void VehicleRuntime::stageInputs(double dt) {
    // Steering ramps toward the input at the definition's rate (thesis §4.8);
    // steer +1 is full right, i.e. a negative (clockwise) angle.
    // Speed-sensitive steering: the lock falls with speed (arcade, off by
    // default), max/(1 + v/v_half).
    const double half = def->steering.lock_halved_at_kmh;
    const double lock = half > 0.0 ? model.max_steer_rad / (1.0 + mpsToKmh(state.speed_mps) / half)
                                   : model.max_steer_rad;
    double target = -input.steer * lock;
    // Counter-steer assist (arcade): the front wheels turn toward the car's
    // motion by a share of the body slip, as a driver catches a slide.
    if (def->assists.counter_steer > 0.0 && state.local_velocity.x > 2.0)
        target = std::clamp(target + def->assists.counter_steer *
                                         std::atan2(state.local_velocity.y, state.local_velocity.x),
                            -model.max_steer_rad, model.max_steer_rad);
    const double step = model.steer_rate_rad_s * dt;
    state.steer_rad += std::clamp(target - state.steer_rad, -step, step);
    // Ackermann: the inner wheel turns more (issue 10, defect 10).
    // (A tan and two atans: worked out again only when the steering angle or
    // the geometry changed, which leaves the same values.)
    const AckermannKey key{state.steer_rad, def->body.wheelbase(), def->body.track_width_m, def->steering.ackermann};
    if (!(key == ackermann_key_)) {
        const FrontAngles fa = ackermannAngles(key.steer, key.wheelbase, key.track, key.factor);
        ackermann_angle_ = {fa.left_rad, fa.right_rad};
        ackermann_key_ = key;
        ackermann_cos_ = {std::cos(fa.left_rad), std::cos(fa.right_rad)};
        ackermann_sin_ = {std::sin(fa.left_rad), std::sin(fa.right_rad)};
    }
    front_angle_ = ackermann_angle_;
    front_cos_ = ackermann_cos_;
    front_sin_ = ackermann_sin_;
    const float l = static_cast<float>(front_angle_[0]), r = static_cast<float>(front_angle_[1]);
    joints[kFrontLeft]->SetLimits(l, l);
    joints[kFrontRight]->SetLimits(r, r);
}

// ---- stage: surfaces -------------------------------------------------------
void VehicleRuntime::stageSurfaces(const Ground& ground) {
    for (std::size_t i = 0; i < 4; ++i) {
        ground_[i] = ground.sample(fromB2(tyres[i]->GetPosition()));
        state.tyres[i].surface = ground_[i].surface;
        state.tyres[i].region = ground_[i].region;
    }
    // The slope the body sits on: the mean of the four tyres' grades.
    grade_rad_ = 0.25 * (ground_[0].grade_rad + ground_[1].grade_rad + ground_[2].grade_rad +
                         ground_[3].grade_rad);
}

// ---- stage: loads ----------------------------------------------------------
void VehicleRuntime::stageLoads() {
    // In the air no tyre carries anything (so none has grip, or rolls).
    if (state.airborne) {
        for (TyreState& t : state.tyres) t.load_n = 0.0;
        return;
    }
    const auto& b = def->body;
    const WheelLoads w = wheelLoads(b.mass_kg, b.cg_to_front_axle_m, b.cg_to_rear_axle_m,
                                    b.cg_height_m, b.track_width_m, state.local_accel.x,
                                    state.local_accel.y, grade_rad_, b.front_roll_share);
    state.tyres[kFrontLeft].load_n = w.front_left_n;
    state.tyres[kFrontRight].load_n = w.front_right_n;
    state.tyres[kRearLeft].load_n = w.rear_left_n;
    state.tyres[kRearRight].load_n = w.rear_right_n;
    // A landing's spike, shared as the car's weight is at rest.
    if (flight.landing_left_s > 0.0) {
        double static_sum = 0.0;
        for (double l : model.static_load_n) static_sum += l;
        for (std::size_t i = 0; i < 4; ++i)
            state.tyres[i].load_n += flight.landing_load_n * model.static_load_n[i] / static_sum;
    }
}

// ---- stage: drivetrain -----------------------------------------------------
void VehicleRuntime::stageDrivetrain(double dt) {
    double spin = 0.0;
    for (std::size_t i = 0; i < 4; ++i)
        if (model.driven[i]) spin += state.tyres[i].spin_rad_s;
    DrivetrainInput in;
    in.throttle = input.throttle;
    in.reverse = input.reverse;
    in.shift_request = input.shift;
    in.driven_spin_rad_s = spin / model.driven_count;
    in.forward_speed_mps = state.local_velocity.x;
    // The clutch opens for the brakes and for the handbrake (a driver
    // declutches for a handbrake turn; the rear wheels then lock at once).
    in.brake = std::max(input.brake, input.handbrake);
    in.dt_s = dt;
    drive_out_ = stepDrivetrain(model.drivetrain, drivetrain, in);
    input.shift = 0;  // a request is acted on once
    wheel_torque_nm_ = drive_out_.wheel_torque_nm;
}

// ---- stage: tyre forces ----------------------------------------------------
// The tick's wheels, tyres and chassis in sub-steps (physics/vehicle_dynamics.hpp):
// what the tick fixes (loads, surfaces, steering, brakes, the engine's gear
// and clutch) goes into a CarSetup; the sub-steps' mean motion is what Box2D
// moves the bodies with, their end motion what the bodies have after it.
void VehicleRuntime::stageTyreForces(double dt) {
    const auto& d = *def;
    const double r = d.tyres.radius_m;
    double load_sum = 0.0;
    for (const auto& t : state.tyres) load_sum += t.load_n;
    const double inv_load = load_sum > 0.0 ? 1.0 / load_sum : 0.0;
    const b2Rot& cq = chassis->GetTransform().q;

    // Stability control (issue 20; off for the thesis's cars): single-wheel
    // brakes against a yaw rate the steering and the grip do not ask for,
    // and less throttle meanwhile.
    StabilityAction esc;
    if (d.assists.stability_control) {
        double mu = 0.0;
        for (const GroundSample& g : ground_) mu += 0.25 * g.surface->adhesion;
        const double grip = 0.85 * d.tyres.peak_mu * mu * d.tyres.grip_scale * kGravity;
        const double steer = 0.5 * (front_angle_[0] + front_angle_[1]);
        const double ref = referenceYawRate(state.local_velocity.x, steer, d.body.wheelbase(), grip);
        const double weight = d.body.mass_kg * kGravity;
        esc = stabilityControl(state.local_velocity.x, state.yaw_rate, ref, weight, 0.25 * weight);
    }

    CarSetup car = model.setup;
    car.dt_s = dt;
    car.magic_formula = model.mf_tables.get();
    car.drag_constant.x *= drag_scale;  // in another car's wake (the slipstream stage)
    for (std::size_t i = 0; i < 4; ++i) {
        WheelSetup& w = car.wheels[i];
        const GroundSample& g = ground_[i];
        const SurfaceDef& sf = *g.surface;
        const double load = state.tyres[i].load_n;
        if (i < 2) w.cos_steer = front_cos_[i], w.sin_steer = front_sin_[i];
        w.load_n = load;
        w.mass_share_kg = d.body.mass_kg * load * inv_load;
        // Gravity along the slope under this tyre (decision 8), into the
        // vehicle frame.
        if (g.grade_rad != 0.0) w.slope_accel = toLocal(cq, g.downhill * (kGravity * std::sin(g.grade_rad)));
        w.mu_road = sf.adhesion * grip_scale_[i] * d.tyres.grip_scale;
        w.slide_fraction = sf.slideFraction();
        if (model.mf_tables) {
            // The Magic Formula: each direction's peak μ and peak slip at this load.
            const MagicFormulaAtLoad m = magicFormulaAtLoad(model.mf_axle[i < 2 ? 0 : 1], load);
            w.peak_mu = m.mu_y, w.peak_mu_long = m.mu_x;
            w.peak_slip_ratio = m.peak_slip_ratio, w.tan_peak_slip = m.tan_peak_slip;
        } else {
            // Load sensitivity: μ_max falls as the load rises past the static one.
            w.peak_mu = loadSensitiveMu(d.tyres.peak_mu, load, model.static_load_n[i], d.tyres.load_sensitivity);
        }
        const double pos_load = std::max(load, 0.0);
        w.sink_drag_n_per_mps = sf.sink_drag_per_mps * pos_load;
        w.rolling_nm = sf.rolling_resistance * pos_load * r;
        // The thesis's braking force a·m_wheel (§2.1.5), calibrated, as a
        // torque; a fixed bias gives each axle its share of the whole car's
        // brake force instead. The handbrake on the rear only, a torque that
        // locks them, which ABS does not release.
        const double bias = d.brakes.front_bias;
        const double m_wheel = bias > 0.0 ? 0.5 * d.body.mass_kg * (i < 2 ? bias : 1.0 - bias) : load / kGravity;
        w.pedal_brake_nm = std::max(0.0, input.brake) * model.brake_decel * m_wheel * brake_scale_[i] * r;
        const double handbrake =
            i >= 2 ? std::clamp(input.handbrake, 0.0, 1.0) * model.handbrake_force_n * brake_scale_[i] : 0.0;
        w.fixed_brake_nm = (handbrake + esc.brake_n[i]) * r;
        w.abs = d.assists.abs && handbrake == 0.0;
    }
    // ABS select-low on the rear axle when its wheels stand on split μ (their
    // μ_road more than 10 % apart): both get the brake the one with less grip
    // takes, so the rear stays in line instead of yawing the car toward the
    // grip. On one surface each rear wheel is regulated on its own (with
    // select-low everywhere a Boxster S trail-braking at half lock from
    // 100 km/h rotated to 21° of body slip; 6° without).
    {
        const double a = car.wheels[kRearLeft].mu_road, b = car.wheels[kRearRight].mu_road;
        car.rear_select_low = d.assists.abs && std::fabs(a - b) > 0.1 * std::max(a, b);
    }
    // The engine's link to the driven wheels this tick.
    EngineLink& e = car.engine;
    e.params = &model.drivetrain;  // (not in model.setup: a copied model would point into the old one)
    e.gear = drivetrain.gear;
    e.throttle = std::clamp(input.throttle, 0.0, 1.0);
    // A clutch carries this much more than the engine's peak torque before
    // it slips (a clutch's safety factor, 1.2-1.5: Naunheimer et al.,
    // Automotive Transmissions, ch. 8).
    constexpr double kClutchReserve = 1.5;
    e.clutch_capacity_nm = kClutchReserve * model.max_engine_torque_nm *
                           std::fabs(overallRatio(model.drivetrain, drivetrain.gear));
    if (drive_out_.reflected_inertia_kgm2 > 0.0) {
        e.mode = EngineLink::Mode::Coupled;
        e.inertia_kgm2 = drive_out_.reflected_inertia_kgm2;
    } else if (drive_out_.wheel_torque_nm != 0.0) {
        e.mode = EngineLink::Mode::Slipping;
        e.slip_torque_nm = drive_out_.wheel_torque_nm;
        e.close_spin_rad_s = drive_out_.clutch_spin_rad_s;
        e.inertia_kgm2 = drive_out_.coupled_inertia_kgm2;
    }
    if (controlled_ && wheel_torque_nm_ != drive_out_.wheel_torque_nm) {
        // A stage hook changed the drive: its torque in the engine's place
        // (as a scale of the engine's, so that the limiter still cuts).
        if (drive_out_.wheel_torque_nm != 0.0 && wheel_torque_nm_ * drive_out_.wheel_torque_nm > 0.0) {
            e.drive_scale = wheel_torque_nm_ / drive_out_.wheel_torque_nm;
        } else {
            e.mode = EngineLink::Mode::Slipping;
            e.slip_torque_nm = wheel_torque_nm_;
            e.close_spin_rad_s = 1.0 / 0.0;
            e.inertia_kgm2 = 0.0;
        }
    }
    e.drive_scale *= esc.throttle_scale;
    if (controlled_) {
        brake_scale_.fill(1.0);
        grip_scale_.fill(1.0);
        controlled_ = false;
    }

    // The game's push for this tick (World::applyForce) and the arcade drift
    // assist (off for the thesis's cars): a yaw torque that holds the body
    // slip near the drift the driver's steer asks for; both act on the
    // chassis within the sub-steps.
    car.external_force_n = toLocal(cq, game_load.force_n);
    car.external_torque_nm = game_load.torque_nm;
    const bool pushed = game_load.force_n != Vec2{} || game_load.torque_nm != 0.0;
    game_load = {};
    if (d.assists.drift_assist > 0.0) {
        const Vec2 v = state.local_velocity;
        const double v2 = dot(v, v);
        if (v2 > 1.0) {
            const Vec2 a = state.local_accel;
            const double slip = std::atan2(v.y, v.x);
            const double slip_rate = (v.x * a.y - v.y * a.x) / v2 - state.yaw_rate;
            const double max_torque = d.tyres.peak_mu * d.body.mass_kg * kGravity * 0.5 * d.body.wheelbase();
            const double m = driftAssistTorque(d.assists.drift_assist, model.yaw_inertia, slip, slip_rate, input.steer,
                                               input.throttle, v.x, max_torque);
            if (std::isfinite(m)) car.external_torque_nm += m;
        }
    }

    // The chassis's motion now, in the vehicle frame.
    const Vec2 v_world = fromB2(chassis->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f)));
    ChassisMotion motion{toLocal(cq, v_world), chassis->GetAngularVelocity()};
    std::array<WheelMotion, 4> wheels{};
    for (std::size_t i = 0; i < 4; ++i) wheels[i] = {state.tyres[i].spin_rad_s, state.tyres[i].deflection_m};
    // A car Box2D put to sleep with nothing asked of it stays asleep: its
    // tyres hold it (their deflections do not change at rest).
    const bool idle = input.throttle <= 0.0 && !(drive_out_.wheel_torque_nm != 0.0);
    if (!chassis->IsAwake() && idle && !pushed && motion.velocity == Vec2{} && motion.yaw_rate == 0.0) {
        moved_ = false;
        forces_finite_ = std::isfinite(drivetrain.rpm);
        return;
    }
    const TickResult res = integrateTick(car, motion, wheels);

    for (std::size_t i = 0; i < 4; ++i) {
        TyreState& ts = state.tyres[i];
        const WheelTick& o = res.wheels[i];
        ts.force_n = o.force_n;
        ts.budget_n = std::max(0.0, car.wheels[i].peak_mu * car.wheels[i].mu_road * ts.load_n);
        ts.slip_angle_rad = o.slip_angle_rad;
        ts.slip_ratio = o.slip_ratio;
        ts.spin_rad_s = wheels[i].spin_rad_s;
        ts.deflection_m = wheels[i].deflection_m;
        ts.saturated = o.normalised_slip >= 1.0;
        ts.sliding = o.long_past_peak;
        ts.slip_speed_mps = o.slip_speed_mps;
        ts.drive_torque_nm = o.drive_nm;
        ts.brake_torque_nm = o.brake_nm;
        ts.aligning_moment_nm = aligningMoment(o.force_n.y, o.normalised_slip);
    }
    // The weight transfer works from the tyres' forces alone (issue 20): slope
    // gravity acts at the centre of mass and drag near its height.
    force_accel_ = res.ground_accel;
    mean_velocity_ = toWorld(cq, res.mean.velocity);
    end_velocity_ = toWorld(cq, res.end.velocity);
    mean_yaw_rate_ = res.mean.yaw_rate;
    end_yaw_rate_ = res.end.yaw_rate;

    forces_finite_ = std::isfinite(drivetrain.rpm) && floatable(mean_velocity_) && floatable(end_velocity_) &&
                     std::isfinite(mean_yaw_rate_) && std::isfinite(end_yaw_rate_) &&
                     std::fabs(end_yaw_rate_) < 1e6 && std::fabs(mean_yaw_rate_) < 1e6;
    for (const TyreState& t : state.tyres)
        forces_finite_ = forces_finite_ && std::isfinite(t.spin_rad_s) && std::isfinite(t.deflection_m.x) &&
                         std::isfinite(t.deflection_m.y) && floatable(t.force_n);
    if (!forces_finite_) {
        moved_ = false;
        return;
    }
    setRigidVelocity(mean_velocity_, mean_yaw_rate_, false);
    moved_ = true;
}

void VehicleRuntime::setRigidVelocity(Vec2 velocity, double yaw_rate, bool add) {
    const b2Vec2 c = chassis->GetPosition();  // the car's centre of mass
    std::array<b2Body*, 5> bodies{chassis, tyres[0], tyres[1], tyres[2], tyres[3]};
    for (b2Body* b : bodies) {
        const b2Vec2 p = b->GetWorldCenter() - c;  // ω × r, ω about z
        const b2Vec2 v = toB2(velocity + Vec2{-yaw_rate * p.y, yaw_rate * p.x});
        const float w = static_cast<float>(yaw_rate);
        if (add) {
            if (v.x == 0.0f && v.y == 0.0f && w == 0.0f) continue;
            b->SetLinearVelocity(b->GetLinearVelocity() + v);
            b->SetAngularVelocity(b->GetAngularVelocity() + w);
        } else {
            b->SetLinearVelocity(v);
            b->SetAngularVelocity(w);
        }
    }
}

// ---- stage: after the Box2D step ------------------------------------------
void VehicleRuntime::stageAfterStep(double dt) {
    // From the mean motion Box2D moved the bodies with to the sub-steps' end
    // motion, on top of whatever Box2D's contacts changed.
    if (moved_) setRigidVelocity(end_velocity_ - mean_velocity_, end_yaw_rate_ - mean_yaw_rate_, true);
    moved_ = false;
    makeRigid();
    readState();
    // Measured acceleration of the centre of mass, into the vehicle frame,
    // low-pass filtered (decision 7).
    // From the forces at the ground (defect 10: a wall's impulse would put
    // the whole weight on one wheel), not from the measured velocity change.
    last_velocity_ = state.velocity;
    const Vec2 a_local = force_accel_;
    const double k = -std::expm1(-dt / kAccelFilterTau);  // exact for a step: the same at every tick rate
    state.local_accel = state.local_accel + (a_local - state.local_accel) * k;
    state.engine_rpm = drivetrain.rpm;
    state.gear = drivetrain.gear;
    state.shifts = drivetrain.shifts;
    state.clutch_slipping = drivetrain.clutch_slipping;
}

void VehicleRuntime::refreshState() {
    readState();
    state.engine_rpm = drivetrain.rpm;
    state.gear = drivetrain.gear;
    state.shifts = drivetrain.shifts;
    state.clutch_slipping = drivetrain.clutch_slipping;
}

// The tyres are joined to the chassis by joints, which Box2D solves
// iteratively: in a wall hit the chassis stops, the fixture-less tyres run on
// past it for a tick and the joints then push it (defect 10). After the step
// the five bodies are put back into one rigid car with the same momentum and
// angular momentum; that motion has the least kinetic energy of all with
// those momenta, so this never adds energy.
void VehicleRuntime::makeRigid() {
    if (!chassis->IsAwake() || !chassis->IsEnabled()) return;
    bool touching = false;
    for (const b2ContactEdge* e = chassis->GetContactList(); e && !touching; e = e->next)
        touching = e->contact->IsTouching();
    if (!touching) return;
    std::array<b2Body*, 5> bodies{chassis, tyres[0], tyres[1], tyres[2], tyres[3]};
    double m_sum = 0.0;
    Vec2 cm, momentum;
    for (const b2Body* b : bodies) {
        const double m = b->GetMass();
        m_sum += m;
        cm = cm + fromB2(b->GetWorldCenter()) * m;
        momentum = momentum + fromB2(b->GetLinearVelocity()) * m;
    }
    if (!(m_sum > 0.0)) return;
    cm = cm * (1.0 / m_sum);
    const Vec2 v_cm = momentum * (1.0 / m_sum);
    double spin = 0.0, inertia = 0.0;  // about cm
    for (const b2Body* b : bodies) {
        const double m = b->GetMass();
        const b2Vec2 lc = b->GetLocalCenter();
        const double own = b->GetInertia() - m * (lc.x * lc.x + lc.y * lc.y);
        const Vec2 r = fromB2(b->GetWorldCenter()) - cm;
        const Vec2 dv = fromB2(b->GetLinearVelocity()) - v_cm;
        spin += own * b->GetAngularVelocity() + m * (r.x * dv.y - r.y * dv.x);
        inertia += own + m * dot(r, r);
    }
    if (!(inertia > 0.0)) return;
    const double w = spin / inertia;
    const auto at = [&](Vec2 point) { return toB2(v_cm + Vec2{-w * (point.y - cm.y), w * (point.x - cm.x)}); };
    const b2Transform& xf = chassis->GetTransform();
    chassis->SetLinearVelocity(at(fromB2(chassis->GetWorldCenter())));
    chassis->SetAngularVelocity(static_cast<float>(w));
    const double heading = chassis->GetAngle();
    for (std::size_t i = 0; i < 4; ++i) {
        const b2Vec2 pos = b2Mul(xf, toB2(model.tyre_offset[i]));
        const double angle = heading + (i < 2 ? front_angle_[i] : 0.0);
        tyres[i]->SetTransform(pos, static_cast<float>(angle));
        tyres[i]->SetLinearVelocity(at(fromB2(pos)));
        tyres[i]->SetAngularVelocity(static_cast<float>(w));
    }
}

void VehicleRuntime::readState() {
    // The car's centre of mass is the chassis body's origin by construction
    // (VehicleModel places the chassis's own centre so): read it there.
    state.position = fromB2(chassis->GetPosition());
    state.velocity = fromB2(chassis->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f)));
    state.heading_rad = chassis->GetAngle();
    state.yaw_rate = chassis->GetAngularVelocity();
    state.local_velocity = toLocal(chassis->GetTransform().q, state.velocity);
    state.speed_mps = state.velocity.length();
    for (std::size_t i = 0; i < 4; ++i) {
        state.tyres[i].position = fromB2(tyres[i]->GetPosition());
        state.tyres[i].angle_rad = tyres[i]->GetAngle();
        state.tyres[i].steer_rad = i < 2 ? front_angle_[i] : 0.0;
    }
    state.steering_wheel_rad = steeringWheelAngle();
}

}  // namespace traction::detail
