#include "traction/vehicle_io.hpp"

#include <filesystem>

#include "json/json_reader.hpp"
#include "traction/data_paths.hpp"
#include "traction/limits.hpp"

namespace fs = std::filesystem;

namespace traction {

using jsonio::JsonObject;
using jsonio::Range;
using nlohmann::json;

namespace {

constexpr const char* kVehicleFormat = "traction-vehicle";
constexpr const char* kEngineFormat = "traction-engine";
constexpr int kVersion = 1;

// The range of every number, shared by the file reader and validateVehicle
// so a file and a definition built in code get the same checks and messages.
// Upper bounds keep what Box2D is given (masses, inertias, sizes) and what
// the tyre model multiplies (friction, torques, ratios) finite as floats;
// docs/limits.md gives the reasons.
namespace L = limits;
constexpr Range upTo(double max) { return {0.0, max, true, false}; }      // (0, max]
constexpr Range zeroTo(double max) { return {0.0, max, false, false}; }   // [0, max]
constexpr Range kMass{L::kMinVehicleMass, L::kMaxVehicleMass, false, false};
constexpr Range kSize{L::kMinVehicleSize, L::kMaxVehicleSize, false, false};
constexpr Range kHeight = zeroTo(L::kMaxVehicleSize);
constexpr Range kYawInertia = zeroTo(L::kMaxYawInertia);
constexpr Range kArea = zeroTo(L::kMaxArea);
constexpr Range kDrag = zeroTo(L::kMaxDragCoefficient);
constexpr Range kAirDensity = zeroTo(L::kMaxAirDensity);
constexpr Range kWakeLength = zeroTo(1000.0);
constexpr Range kRpm = upTo(L::kMaxRpm);
constexpr Range kTorque = zeroTo(L::kMaxTorque);
constexpr Range kSpinInertia{L::kMinSpinInertia, L::kMaxSpinInertia, false, false};
constexpr Range kRatio = upTo(L::kMaxRatio);
constexpr Range kTyreSize{L::kMinTyreSize, L::kMaxTyreSize, false, false};
constexpr Range kTyreMass{L::kMinTyreMass, L::kMaxVehicleMass, false, false};
constexpr Range kPeakMu = upTo(L::kMaxPeakMu);
constexpr Range kPeakSlip{0.0, 45.0, true, false};
constexpr Range kRolling{0.0, 1.0, false, true};
constexpr Range kStoppingDistance = upTo(L::kMaxStoppingDistance);
constexpr Range kStoppingSpeed = upTo(L::kMaxSpeed);
constexpr Range kDeceleration = zeroTo(L::kMaxDeceleration);
constexpr Range kHandbrake = zeroTo(2.0);
constexpr Range kSteerAngle{0.0, 60.0, true, false};
constexpr Range kSteerRate = upTo(L::kMaxSteerRate);
constexpr Range kSteeringRatio{1.0, 40.0, false, false};
constexpr Range kShare = zeroTo(1.0);
constexpr Range kFriction = zeroTo(L::kMaxFriction);
constexpr Range kLanding{0.01, 2.0, false, false};
constexpr Range kEfficiency = upTo(1.0);
constexpr Range kShiftTime = zeroTo(2.0);
constexpr Range kSlipRatio = upTo(1.0);
constexpr Range kPeakSlipOrZero{0.0, 45.0, false, false};
constexpr Range kGripScale = upTo(10.0);
// Relaxation lengths: a tyre builds its force within a rolled distance of
// the order of its radius; [0.01, 5] m keeps the deflections' springs
// stiff enough to hold and soft enough for the sub-steps.
constexpr Range kRelaxation{0.01, 5.0, false, false};
constexpr Range kViscous = zeroTo(1.0e5);
constexpr Range kSpeedKmhOrZero = zeroTo(L::kMaxSpeed * 3.6);
// The Magic Formula's (vehicle_def.hpp): a nominal load within a tyre's
// reach; a peak μ as peak_mu's (0: tyres.peak_mu); shapes with a peak and a
// fall that stays positive (C in (1, 2)), curvatures below 1 (Pacejka: E ≤ 1;
// at 0.9 the peak is still found); slip stiffnesses of real tyres with room.
constexpr Range kNominalLoad{100.0, 1.0e5, false, false};
constexpr Range kPeakMuOrZero = zeroTo(L::kMaxPeakMu);
constexpr Range kMfLoad{-1.0, 1.0, false, false};
constexpr Range kMfShape{1.05, 1.95, false, false};
constexpr Range kMfCurvature{-10.0, 0.9, false, false};
constexpr Range kMfStiffness{1.0, 200.0, false, false};
constexpr Range kMfCornering{0.02, 2.0, false, false};
constexpr Range kMfPeakLoad{0.2, 20.0, false, false};

// The chassis is the body less its tyres, centred so the whole car's centre
// of mass is the body's origin; Box2D subtracts m·|c|² from its inertia in
// floats and asserts the rest is > 0 (b2_body.cpp:379). With the tyres under
// half the mass and a yaw inertia of at least a tenth of the box's, what is
// left stays above 1e-4 of what is subtracted (a float keeps 1.2e-7).
constexpr double kMaxTyreShare = 0.5;
constexpr double kMinYawInertiaShare = 0.1;

double boxYawInertia(const BodyDef& b) {
    return b.mass_kg * (b.length_m * b.length_m + b.width_m * b.width_m) / 12.0;
}

// "" when the yaw inertia is 0 (derived) or at least a tenth of the box's.
std::string yawInertiaProblem(const BodyDef& b) {
    const double least = kMinYawInertiaShare * boxYawInertia(b);
    if (b.yaw_inertia_kgm2 == 0.0 || b.yaw_inertia_kgm2 >= least) return "";
    return "must be 0 (from the body's box) or at least a tenth of the box's m·(L²+W²)/12 (" +
           jsonio::formatNumber(least) + " kg·m²), got " + jsonio::formatNumber(b.yaw_inertia_kgm2);
}

// "" when the torque curve meets the engine's running range, idle to the
// redline; else what is wrong (issue 24: a curve wholly below idle or above
// the redline was accepted, and the engine then ran off its ends).
std::string torqueCurveProblem(const EngineDef& e) {
    if (e.torque_curve.empty()) return "";
    const double first = e.torque_curve.front().rpm, last = e.torque_curve.back().rpm;
    if (last < e.idle_rpm)
        return "lies wholly below idle_rpm (" + jsonio::formatNumber(e.idle_rpm) + "): its last point is at " +
               jsonio::formatNumber(last) + " rpm";
    if (first > e.redline_rpm)
        return "lies wholly above redline_rpm (" + jsonio::formatNumber(e.redline_rpm) +
               "): its first point is at " + jsonio::formatNumber(first) + " rpm";
    return "";
}

// "" when the transmission's engine speeds lie in the engine's running
// range: the launch speed and the shift-down point between idle and the
// redline (the shift-up point is checked against the redline on its own).
std::string runningRangeProblem(const VehicleDef& v, const char*& key) {
    const auto& t = v.transmission;
    const auto& e = v.engine;
    const auto inside = [&](double rpm) { return rpm >= e.idle_rpm && rpm <= e.redline_rpm; };
    const std::string range = "within the engine's idle_rpm (" + jsonio::formatNumber(e.idle_rpm) +
                              ") and redline_rpm (" + jsonio::formatNumber(e.redline_rpm) + "), got ";
    if (!inside(t.launch_rpm)) {
        key = "launch_rpm";
        return "must be " + range + jsonio::formatNumber(t.launch_rpm);
    }
    if (!inside(t.shift_down_rpm)) {
        key = "shift_down_rpm";
        return "must be " + range + jsonio::formatNumber(t.shift_down_rpm);
    }
    return "";
}

// A section's numbers, read and range-checked from the field tables
// (vehicle_def.hpp): READ_NUMBER(def) expands to one o.number line a field.
#define READ_NUMBER(def) READ_NUMBER_OF_##def
#define READ_NUMBER_OF_e(name, d, range, doc) o.number(#name, e.name, range);
#define READ_NUMBER_OF_b(name, d, range, doc) o.number(#name, b.name, range);
#define READ_NUMBER_OF_t(name, d, range, doc) o.number(#name, t.name, range);
#define READ_NUMBER_OF_m(name, d, range, doc) o.number(#name, m.name, range);
#define READ_NUMBER_OF_s(name, d, range, doc) o.number(#name, s.name, range);
#define READ_NUMBER_OF_a(name, d, range, doc) o.number(#name, a.name, range);
#define READ_NUMBER_OF_f(name, d, range, doc) o.number(#name, f.name, range);

// ---- engine ---------------------------------------------------------------

EngineDef readEngineBody(JsonObject& o) {
    EngineDef e;
    o.string("name", e.name);
    if (o.has("torque_curve")) {
        const json& curve = o.array("torque_curve");
        const std::string at = o.pointerOf("torque_curve");
        if (curve.empty()) o.fail("torque_curve", "needs at least one [rpm, N·m] point");
        e.torque_curve.clear();
        for (std::size_t i = 0; i < curve.size(); ++i) {
            const std::string p = at + "/" + std::to_string(i);
            const jsonio::XY xy = jsonio::checkedXY(curve[i], o.file(), p);
            if (xy.x <= 0.0)
                throw LoadError(o.file(), p + "/0", "rpm must be > 0, got " + jsonio::formatNumber(xy.x));
            if (xy.y < 0.0)
                throw LoadError(o.file(), p + "/1",
                                "torque must be >= 0, got " + jsonio::formatNumber(xy.y));
            jsonio::checkedNumber(curve[i][0], kRpm, o.file(), p + "/0");
            jsonio::checkedNumber(curve[i][1], kTorque, o.file(), p + "/1");
            if (i > 0 && xy.x <= e.torque_curve.back().rpm)
                throw LoadError(o.file(), p + "/0",
                                "rpm must increase along the curve: " + jsonio::formatNumber(xy.x) +
                                    " follows " + jsonio::formatNumber(e.torque_curve.back().rpm));
            e.torque_curve.push_back({xy.x, xy.y});
        }
    }
    TRACTION_ENGINE_NUMBERS(READ_NUMBER(e))
    if (e.redline_rpm <= e.idle_rpm)
        o.fail("redline_rpm", "must be above idle_rpm (" + jsonio::formatNumber(e.idle_rpm) +
                                  "), got " + jsonio::formatNumber(e.redline_rpm));
    if (const std::string p = torqueCurveProblem(e); !p.empty()) o.fail("torque_curve", p);
    o.finish();
    return e;
}

EngineDef readEngineDocument(const json& doc, const std::string& file) {
    JsonObject o(doc, file, "");
    jsonio::requireFormat(o, kEngineFormat, kVersion);
    return readEngineBody(o);
}

// ---- vehicle sections -----------------------------------------------------

void readBody(JsonObject o, BodyDef& b) {
    TRACTION_BODY_NUMBERS(READ_NUMBER(b))
    if (b.wheelbase() >= b.length_m)
        o.fail("cg_to_rear_axle_m", "the wheelbase (" + jsonio::formatNumber(b.wheelbase()) +
                                        " m) must be shorter than length_m (" +
                                        jsonio::formatNumber(b.length_m) + " m)");
    if (const std::string p = yawInertiaProblem(b); !p.empty()) o.fail("yaw_inertia_kgm2", p);
    if (b.track_width_m > b.width_m)
        o.fail("track_width_m", "must not exceed width_m (" + jsonio::formatNumber(b.width_m) +
                                    " m), got " + jsonio::formatNumber(b.track_width_m));
    o.finish();
}

void readTransmission(JsonObject o, TransmissionDef& t) {
    if (o.has("gears")) {
        const json& gears = o.array("gears");
        const std::string at = o.pointerOf("gears");
        if (gears.empty()) o.fail("gears", "needs at least one forward gear");
        t.gears.clear();
        for (std::size_t i = 0; i < gears.size(); ++i) {
            const std::string p = at + "/" + std::to_string(i);
            const double g = jsonio::checkedNumber(gears[i], kRatio, o.file(), p);
            if (i > 0 && g >= t.gears.back())
                throw LoadError(o.file(), p,
                                "gear ratios must fall from first to top gear: " +
                                    jsonio::formatNumber(g) + " follows " +
                                    jsonio::formatNumber(t.gears.back()));
            t.gears.push_back(g);
        }
    }
    TRACTION_TRANSMISSION_NUMBERS(READ_NUMBER(t))
    const int mode = o.choice("mode", {"automatic", "manual", "automated_manual"});
    if (mode >= 0) {
        t.automatic = mode != 1;
        t.clutch_shifts = mode == 2;
    }
    if (t.shift_down_rpm >= t.shift_up_rpm)
        o.fail("shift_down_rpm", "must be below shift_up_rpm (" +
                                     jsonio::formatNumber(t.shift_up_rpm) + "), got " +
                                     jsonio::formatNumber(t.shift_down_rpm));
    o.finish();
}

void readMagicFormula(JsonObject o, MagicFormulaDef& m) {
    TRACTION_MAGIC_FORMULA_NUMBERS(READ_NUMBER(m))
    o.finish();
}

void readTyres(JsonObject o, TyreDef& t) {
    TRACTION_TYRE_NUMBERS(READ_NUMBER(t))
    const int model = o.choice("model", {"thesis", "magic_formula"});
    if (model >= 0) t.model = static_cast<TyreModel>(model);
    if (o.has("magic_formula")) readMagicFormula(o.object("magic_formula"), t.magic_formula);
    o.finish();
}

void readBrakes(JsonObject o, BrakeDef& b) {
    TRACTION_BRAKE_NUMBERS(READ_NUMBER(b))
    o.finish();
}

void readSteering(JsonObject o, SteeringDef& s) {
    TRACTION_STEERING_NUMBERS(READ_NUMBER(s))
    o.finish();
}

void readAssists(JsonObject o, AssistsDef& a) {
    o.boolean("abs", a.abs);
    o.boolean("traction_control", a.traction_control);
    o.boolean("stability_control", a.stability_control);
    TRACTION_ASSIST_NUMBERS(READ_NUMBER(a))
    o.finish();
}

void readDifferential(JsonObject o, DifferentialDef& f) {
    const int type = o.choice("type", {"open", "limited_slip", "locked", "viscous"});
    if (type >= 0) f.type = static_cast<DifferentialType>(type);
    TRACTION_DIFFERENTIAL_NUMBERS(READ_NUMBER(f))
    o.finish();
}

VehicleDef readVehicleDocument(const json& doc, const std::string& file, const std::string& base_dir) {
    JsonObject o(doc, file, "");
    jsonio::requireFormat(o, kVehicleFormat, kVersion);
    VehicleDef v;
    o.string("name", v.name);
    if (o.has("engine")) {
        const json& e = o.raw("engine");
        if (e.is_string()) {
            v.engine_ref = e.get<std::string>();
            try {
                v.engine = loadEngineFile(
                    isPathReference(v.engine_ref)
                        ? resolveRelative(base_dir, v.engine_ref)
                        : bundledPath("vehicles/engines/" + v.engine_ref + ".json", "engine"));
            } catch (const LoadError& err) {
                // Say which vehicle key pulled the engine in, and keep its own message.
                o.fail("engine", "cannot load engine " + jsonio::quote(v.engine_ref) + ": " + err.what());
            }
        } else if (e.is_object()) {
            JsonObject eo(e, file, o.pointerOf("engine"));
            v.engine = readEngineBody(eo);
        } else {
            o.fail("engine", std::string("expected an engine name, a path or an object, got ") +
                                 jsonio::typeName(e));
        }
    }
    if (o.has("body")) readBody(o.object("body"), v.body);
    if (o.has("transmission")) readTransmission(o.object("transmission"), v.transmission);
    if (o.has("tyres")) readTyres(o.object("tyres"), v.tyres);
    if (o.has("brakes")) readBrakes(o.object("brakes"), v.brakes);
    if (o.has("steering")) readSteering(o.object("steering"), v.steering);
    const int drive = o.choice("drive", {"rear", "front", "all"});
    if (drive >= 0) v.drive = static_cast<DriveLayout>(drive);
    if (o.has("differential")) readDifferential(o.object("differential"), v.differential);
    if (o.has("assists")) readAssists(o.object("assists"), v.assists);
    o.finish();

    // Checks across sections, reported where a designer would fix them.
    if (v.transmission.shift_up_rpm > v.engine.redline_rpm)
        throw LoadError(file, "/transmission/shift_up_rpm",
                        "must not exceed the engine's redline_rpm (" +
                            jsonio::formatNumber(v.engine.redline_rpm) + "), got " +
                            jsonio::formatNumber(v.transmission.shift_up_rpm));
    {
        const char* key = "";
        if (const std::string p = runningRangeProblem(v, key); !p.empty())
            throw LoadError(file, std::string("/transmission/") + key, p);
    }
    if (!(4.0 * v.tyres.mass_kg < kMaxTyreShare * v.body.mass_kg))
        throw LoadError(file, "/tyres/mass_kg",
                        "four tyres (" + jsonio::formatNumber(4.0 * v.tyres.mass_kg) +
                            " kg) must weigh less than half of body/mass_kg (" +
                            jsonio::formatNumber(v.body.mass_kg) + " kg)");
    // Whatever the sections above do not see (the brakes' deceleration
    // derived from a distance and a speed), with the same messages.
    validateVehicle(v, file);
    return v;
}

// A section's numbers into a JSON object, in the table's order.
#define WRITE_NUMBER(j, def) WRITE_NUMBER_##j##_##def
#define WRITE_NUMBER_j_e(name, d, range, doc) j[#name] = e.name;

nlohmann::ordered_json engineJson(const EngineDef& e) {
    using ojson = nlohmann::ordered_json;
    ojson curve = ojson::array();
    for (const auto& p : e.torque_curve) curve.push_back({p.rpm, p.torque_nm});
    ojson j = {{"name", e.name}, {"torque_curve", curve}};
    TRACTION_ENGINE_NUMBERS(WRITE_NUMBER(j, e))
    return j;
}

}  // namespace

void validateVehicle(const VehicleDef& v, const std::string& label) {
    auto need = [&](bool ok, const char* where, const std::string& what) {
        if (!ok) throw LoadError(label, where, what);
    };
    // The reader's own range check, so messages read exactly like a file's.
    auto in = [&](double x, Range r, const std::string& where) {
        jsonio::checkedNumber(nlohmann::json(x), r, label, where);
    };
    const auto& b = v.body;
#define CHECK_NUMBER_ONE(name, d, range, doc) in(sec.name, range, prefix + #name);
    {
        const auto& sec = v.body;
        const std::string prefix = "/body/";
        TRACTION_BODY_NUMBERS(CHECK_NUMBER_ONE)
    }
    need(b.wheelbase() < b.length_m, "/body/cg_to_rear_axle_m", "the wheelbase must be shorter than length_m");
    need(b.track_width_m <= b.width_m, "/body/track_width_m", "must not exceed width_m");
    if (const std::string p = yawInertiaProblem(b); !p.empty()) throw LoadError(label, "/body/yaw_inertia_kgm2", p);
    const auto& e = v.engine;
    need(!e.torque_curve.empty(), "/engine/torque_curve", "needs at least one point");
    for (std::size_t i = 0; i < e.torque_curve.size(); ++i) {
        const std::string p = "/engine/torque_curve/" + std::to_string(i);
        in(e.torque_curve[i].rpm, kRpm, p + "/0");
        in(e.torque_curve[i].torque_nm, kTorque, p + "/1");
        need(i == 0 || e.torque_curve[i].rpm > e.torque_curve[i - 1].rpm, "/engine/torque_curve",
             "rpm must increase along the curve");
    }
    {
        const auto& sec = v.engine;
        const std::string prefix = "/engine/";
        TRACTION_ENGINE_NUMBERS(CHECK_NUMBER_ONE)
    }
    need(e.redline_rpm > e.idle_rpm, "/engine/redline_rpm", "needs 0 < idle_rpm < redline_rpm");
    if (const std::string p = torqueCurveProblem(e); !p.empty()) throw LoadError(label, "/engine/torque_curve", p);
    const auto& t = v.transmission;
    need(!t.gears.empty(), "/transmission/gears", "needs at least one forward gear");
    for (std::size_t i = 0; i < t.gears.size(); ++i) {
        in(t.gears[i], kRatio, "/transmission/gears/" + std::to_string(i));
        need(i == 0 || t.gears[i] < t.gears[i - 1], "/transmission/gears",
             "gear ratios must be > 0 and fall from first to top gear");
    }
    {
        const auto& sec = v.transmission;
        const std::string prefix = "/transmission/";
        TRACTION_TRANSMISSION_NUMBERS(CHECK_NUMBER_ONE)
    }
    need(t.shift_down_rpm < t.shift_up_rpm, "/transmission/shift_down_rpm", "must be > 0 and below shift_up_rpm");
    need(t.shift_up_rpm <= e.redline_rpm, "/transmission/shift_up_rpm",
         "must not exceed the engine's redline_rpm");
    {
        const char* key = "";
        if (const std::string p = runningRangeProblem(v, key); !p.empty())
            throw LoadError(label, std::string("/transmission/") + key, p);
    }
    const auto& y = v.tyres;
    {
        const auto& sec = v.tyres;
        const std::string prefix = "/tyres/";
        TRACTION_TYRE_NUMBERS(CHECK_NUMBER_ONE)
    }
    {
        const auto& sec = v.tyres.magic_formula;
        const std::string prefix = "/tyres/magic_formula/";
        TRACTION_MAGIC_FORMULA_NUMBERS(CHECK_NUMBER_ONE)
    }
    need(4.0 * y.mass_kg < kMaxTyreShare * b.mass_kg, "/tyres/mass_kg",
         "four tyres must weigh less than half of body/mass_kg");
    {
        const auto& sec = v.brakes;
        const std::string prefix = "/brakes/";
        TRACTION_BRAKE_NUMBERS(CHECK_NUMBER_ONE)
    }
    const double decel = v.brakes.deceleration();
    if (!(decel > 0.0 && decel <= L::kMaxDeceleration))
        throw LoadError(label, "/brakes", "the braking deceleration (" + jsonio::formatNumber(decel) +
                                              " m/s²) must be within (0, " +
                                              jsonio::formatNumber(L::kMaxDeceleration) + "]");
    {
        const auto& sec = v.steering;
        const std::string prefix = "/steering/";
        TRACTION_STEERING_NUMBERS(CHECK_NUMBER_ONE)
    }
    {
        const auto& sec = v.differential;
        const std::string prefix = "/differential/";
        TRACTION_DIFFERENTIAL_NUMBERS(CHECK_NUMBER_ONE)
    }
    {
        const auto& sec = v.assists;
        const std::string prefix = "/assists/";
        TRACTION_ASSIST_NUMBERS(CHECK_NUMBER_ONE)
    }
#undef CHECK_NUMBER_ONE
}

EngineDef loadEngineText(const std::string& text, const std::string& file_label) {
    return jsonio::guarded(file_label, [&] { return readEngineDocument(jsonio::parse(text, file_label), file_label); });
}

EngineDef loadEngineFile(const std::string& path) {
    return loadEngineText(jsonio::readFile(path), path);
}

VehicleDef loadVehicleText(const std::string& text, const std::string& file_label) {
    return loadVehicleText(text, file_label, fs::path(file_label).parent_path().string());
}

VehicleDef loadVehicleText(const std::string& text, const std::string& file_label, const std::string& base_dir) {
    return jsonio::guarded(file_label,
                           [&] { return readVehicleDocument(jsonio::parse(text, file_label), file_label, base_dir); });
}

VehicleDef loadVehicleFile(const std::string& path) {
    return loadVehicleText(jsonio::readFile(path), path);
}

VehicleDef loadVehicle(const std::string& name_or_path, const std::string& base_dir) {
    const std::string bundled = bundledNameFor(name_or_path, "vehicles", base_dir);
    if (!bundled.empty()) return loadVehicleFile(bundledPath("vehicles/" + bundled + ".json", "vehicle"));
    return loadVehicleFile(resolveRelative(base_dir, name_or_path));
}

std::string saveEngine(const EngineDef& def) {
    using ojson = nlohmann::ordered_json;
    ojson j = {{"format", kEngineFormat}, {"version", kVersion}};
    j.update(engineJson(def));
    return j.dump(2) + "\n";
}

std::string saveVehicle(const VehicleDef& v) {
    using ojson = nlohmann::ordered_json;
#define SAVE_NUMBER(name, d, range, doc) o[#name] = sec.name;
    const auto section = [](const auto& sec, auto&& numbers, ojson o = ojson::object()) {
        numbers(o, sec);
        return o;
    };
    ojson transmission = {{"gears", v.transmission.gears}};
    transmission = section(v.transmission, [](ojson& o, const TransmissionDef& sec) {
        TRACTION_TRANSMISSION_NUMBERS(SAVE_NUMBER)
    }, transmission);
    transmission["mode"] = !v.transmission.automatic       ? "manual"
                           : v.transmission.clutch_shifts ? "automated_manual"
                                                          : "automatic";
    ojson j = {
        {"format", kVehicleFormat},
        {"version", kVersion},
        {"name", v.name},
        {"engine", engineJson(v.engine)},
        {"body", section(v.body, [](ojson& o, const BodyDef& sec) { TRACTION_BODY_NUMBERS(SAVE_NUMBER) })},
        {"transmission", transmission},
        {"tyres", section(v.tyres, [](ojson& o, const TyreDef& sec) { TRACTION_TYRE_NUMBERS(SAVE_NUMBER) })},
        {"brakes", section(v.brakes, [](ojson& o, const BrakeDef& sec) { TRACTION_BRAKE_NUMBERS(SAVE_NUMBER) })},
        {"steering",
         section(v.steering, [](ojson& o, const SteeringDef& sec) { TRACTION_STEERING_NUMBERS(SAVE_NUMBER) })},
        {"drive", toString(v.drive)},
    };
    // The tyre model and the Magic Formula's numbers only where they say
    // something (a thesis car with the default numbers is written as before
    // they existed, so its saved text, and the state bytes that hold it, do
    // not change).
    if (v.tyres.model != TyreModel::Thesis || !(v.tyres.magic_formula == MagicFormulaDef{})) {
        ojson& t = j["tyres"];
        t["model"] = toString(v.tyres.model);
        t["magic_formula"] = section(v.tyres.magic_formula, [](ojson& o, const MagicFormulaDef& sec) {
            TRACTION_MAGIC_FORMULA_NUMBERS(SAVE_NUMBER)
        });
    }
    ojson differential = {{"type", toString(v.differential.type)}};
    j["differential"] = section(v.differential, [](ojson& o, const DifferentialDef& sec) {
        TRACTION_DIFFERENTIAL_NUMBERS(SAVE_NUMBER)
    }, differential);
    ojson assists = {{"abs", v.assists.abs},
                     {"traction_control", v.assists.traction_control},
                     {"stability_control", v.assists.stability_control}};
    j["assists"] = section(v.assists, [](ojson& o, const AssistsDef& sec) { TRACTION_ASSIST_NUMBERS(SAVE_NUMBER) },
                           assists);
#undef SAVE_NUMBER
    return j.dump(2) + "\n";
}

}  // namespace traction
