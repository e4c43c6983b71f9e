// The core, Pythonic: levels, vehicles, the World, replays; LoadError as
// traction.LoadError. Units are SI throughout (m, s, rad, m/s, N), as the
// C++ API has them (docs/python.md).
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/load_error.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"
#include "race_env.hpp"
#include "vec2_caster.hpp"

namespace py = pybind11;

namespace traction::python {

namespace {

const char* bodyKindName(BodyKind k) {
    switch (k) {
        case BodyKind::Vehicle: return "vehicle";
        case BodyKind::Wall: return "wall";
        case BodyKind::Obstacle: return "obstacle";
        case BodyKind::Prop: return "prop";
    }
    return "?";
}

const char* eventKindName(WorldEvent::Kind k) {
    switch (k) {
        case WorldEvent::Kind::Checkpoint: return "checkpoint";
        case WorldEvent::Kind::Lap: return "lap";
        case WorldEvent::Kind::Held: return "held";
        case WorldEvent::Kind::PropHeld: return "prop_held";
    }
    return "?";
}

py::tuple bodyRef(const BodyRef& r) { return py::make_tuple(bodyKindName(r.kind), r.id); }

std::string surfaceName(const SurfaceDef* s) { return s ? s->name : std::string(); }

// A World and the level that made it (kept for Python's sake: the World
// shares it too).
struct PyWorld {
    Level level;
    std::unique_ptr<World> world;
    std::shared_ptr<ThreadGuard> guard = std::make_shared<ThreadGuard>();  ///< one Python thread at a time
};

Vehicle vehicleOf(const py::object& v) {
    if (py::isinstance<Vehicle>(v)) return v.cast<Vehicle>();
    if (py::isinstance<py::str>(v)) {
        const std::string name = v.cast<std::string>();
        return Vehicle{std::make_shared<const VehicleDef>(loadVehicle(name)), name};
    }
    throw py::type_error("a traction.Vehicle or a vehicle's name or path");
}

std::vector<OwnedSurfaceChange> ownedChanges(const std::vector<SurfaceEvent>& events) {
    std::vector<OwnedSurfaceChange> out;
    out.reserve(events.size());
    for (const SurfaceEvent& e : events) {
        OwnedSurfaceChange o{e, surfaceName(e.from), surfaceName(e.to)};
        o.e.from = o.e.to = nullptr;
        out.push_back(std::move(o));
    }
    return out;
}

}  // namespace

OwnedVehicleState ownedState(const VehicleState& s) {
    OwnedVehicleState o{s, {}};
    for (std::size_t k = 0; k < 4; ++k) {
        o.tyres[k] = OwnedTyre{s.tyres[k], surfaceName(s.tyres[k].surface), s.tyres[k].surface ? s.tyres[k].surface->adhesion : 0.0};
        o.tyres[k].t.surface = nullptr;
        o.s.tyres[k].surface = nullptr;
    }
    return o;
}

void bindCore(py::module_& m) {
    // ---- errors -------------------------------------------------------------
    // traction.LoadError(ValueError): file, where (a JSON pointer such as
    // "/body/mass_kg", or "line:column"), detail; str() is the whole message.
    static py::handle load_error_type =
        PyErr_NewExceptionWithDoc("traction._traction.LoadError",
                                  "Bad input in a level, vehicle or replay file: .file names the file, .where "
                                  "the place in it (a JSON pointer such as '/body/mass_kg', or 'line:column'), "
                                  ".detail what is wrong.",
                                  PyExc_ValueError, nullptr);
    m.add_object("LoadError", load_error_type);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const LoadError& e) {
            py::object err = py::reinterpret_borrow<py::object>(load_error_type)(e.what());
            err.attr("file") = e.file();
            err.attr("where") = e.where();
            err.attr("detail") = e.detail();
            PyErr_SetObject(load_error_type.ptr(), err.ptr());
        }
    });

    m.def("_add_data_dir", [](const std::string& dir) { detail::addPackageDataDir(dir.c_str()); },
          "Adds a folder searched for bundled data (the package's own, at import).");
    m.def("data_dirs", &dataDirs, "The folders searched for bundled levels and vehicles, first match wins.");
    m.def("bundled_levels", &bundledLevelNames, "The bundled levels' names: city, offroad, snow.");
    m.def("hash_to_hex", &hashToHex, py::arg("hash"), "A 64-bit state hash as the CLI writes it: 16 hex digits.");

    // ---- definitions -------------------------------------------------------
    py::class_<Level>(m, "Level", "A loaded, validated level (traction-level, docs/level-format.md). Immutable.")
        .def_property_readonly("name", [](const Level& l) { return l.def->name; })
        .def_property_readonly("source", [](const Level& l) { return l.source; }, "The name or path it was loaded from.")
        .def_property_readonly("spawns",
             [](const Level& l) {
                 py::list out;
                 for (const LevelSpawn& s : l.def->spawns)
                     out.append(py::make_tuple(s.position.x, s.position.y, s.heading_deg * 3.14159265358979323846 / 180.0));
                 return out;
             },
             "The spawns as (x m, y m, heading rad), player 1 first.")
        .def_property_readonly("checkpoints",
             [](const Level& l) {
                 py::list out;
                 for (const LevelCheckpoint& c : l.def->checkpoints) out.append(py::make_tuple(c.a, c.b));
                 return out;
             },
             "The checkpoints as ((ax, ay), (bx, by)) in metres, in crossing order.")
        .def_property_readonly("surfaces",
             [](const Level& l) {
                 py::dict out;
                 for (const SurfaceDef& s : l.def->surfaces) out[py::str(s.name)] = s.adhesion;
                 return out;
             },
             "Each surface's name and peak adhesion μ_road.")
        .def("to_json", [](const Level& l) { return saveLevelText(*l.def); }, "The level as traction-level JSON text.")
        .def("__repr__", [](const Level& l) { return "<traction.Level " + l.def->name + ">"; });
    m.def("load_level",
          [](const std::string& name_or_path) {
              return Level{std::make_shared<const LevelDef>(loadLevel(name_or_path)), name_or_path};
          },
          py::arg("name_or_path"),
          "A bundled level by name ('city', 'offroad', 'snow') or a level file's path. Raises LoadError.");
    m.def("level_from_json",
          [](const std::string& text, const std::string& label) {
              return Level{std::make_shared<const LevelDef>(loadLevelText(text, label)), label};
          },
          py::arg("text"), py::arg("label") = "<text>", "A level from traction-level JSON text. Raises LoadError.");

    py::class_<Vehicle>(m, "Vehicle", "A loaded, validated vehicle definition (docs/vehicle-format.md). Immutable.")
        .def_property_readonly("name", [](const Vehicle& v) { return v.def->name; })
        .def_property_readonly("source", [](const Vehicle& v) { return v.source; })
        .def_property_readonly("mass_kg", [](const Vehicle& v) { return v.def->body.mass_kg; }, "Whole car, kg.")
        .def_property_readonly("length_m", [](const Vehicle& v) { return v.def->body.length_m; })
        .def_property_readonly("width_m", [](const Vehicle& v) { return v.def->body.width_m; })
        .def_property_readonly("peak_mu", [](const Vehicle& v) { return v.def->tyres.peak_mu; },
                               "The tyres' μ_max (thesis §4.8).")
        .def_property_readonly("tyre_radius_m", [](const Vehicle& v) { return v.def->tyres.radius_m; })
        .def("to_json", [](const Vehicle& v) { return saveVehicle(*v.def); },
             "The definition as traction-vehicle JSON text (engine inline): edit it and vehicle_from_json it back.")
        .def("__repr__", [](const Vehicle& v) { return "<traction.Vehicle " + v.def->name + ">"; });
    m.def("load_vehicle",
          [](const std::string& name_or_path) {
              return Vehicle{std::make_shared<const VehicleDef>(loadVehicle(name_or_path)), name_or_path};
          },
          py::arg("name_or_path"),
          "A bundled vehicle by name ('buggy', 'boxster_s', ...) or a vehicle file's path. Raises LoadError.");
    m.def("vehicle_from_json",
          [](const std::string& text, const std::string& label) {
              return Vehicle{std::make_shared<const VehicleDef>(loadVehicleText(text, label)), label};
          },
          py::arg("text"), py::arg("label") = "<text>",
          "A vehicle from traction-vehicle JSON text (a relative engine path resolves against label). Raises LoadError.");

    // ---- states and events -------------------------------------------------
    py::class_<OwnedTyre>(m, "TyreState", "One tyre after a tick (a copy that owns what it reads). SI units.")
        .def_property_readonly("surface", [](const OwnedTyre& t) { return t.surface; },
                               "The surface under it.")
        .def_property_readonly("mu", [](const OwnedTyre& t) { return t.mu; },
                               "The surface's peak adhesion μ_road under it.")
        .def_property_readonly("region", [](const OwnedTyre& t) { return t.t.region; })
        .def_property_readonly("position", [](const OwnedTyre& t) { return t.t.position; }, "Tyre centre, world, m.")
        .def_property_readonly("angle_rad", [](const OwnedTyre& t) { return t.t.angle_rad; }, "Heading, world, rad.")
        .def_property_readonly("steer_rad", [](const OwnedTyre& t) { return t.t.steer_rad; }, "Relative to the chassis, rad (+ left).")
        .def_property_readonly("load_n", [](const OwnedTyre& t) { return t.t.load_n; }, "Normal load, N.")
        .def_property_readonly("slip_angle_rad", [](const OwnedTyre& t) { return t.t.slip_angle_rad; })
        .def_property_readonly("slip_ratio", [](const OwnedTyre& t) { return t.t.slip_ratio; })
        .def_property_readonly("spin_rad_s", [](const OwnedTyre& t) { return t.t.spin_rad_s; }, "Wheel spin ω, rad/s.")
        .def_property_readonly("force_n", [](const OwnedTyre& t) { return t.t.force_n; }, "Tyre frame (x along, y left), N.")
        .def_property_readonly("budget_n", [](const OwnedTyre& t) { return t.t.budget_n; }, "Friction-circle radius, N.")
        .def_property_readonly("saturated", [](const OwnedTyre& t) { return t.t.saturated; })
        .def_property_readonly("sliding", [](const OwnedTyre& t) { return t.t.sliding; })
        .def_property_readonly("slip_speed_mps", [](const OwnedTyre& t) { return t.t.slip_speed_mps; }, "Contact patch sliding speed, m/s.")
        .def_property_readonly("drive_torque_nm", [](const OwnedTyre& t) { return t.t.drive_torque_nm; }, "Through its half-shaft this tick, N·m (+ forward).")
        .def_property_readonly("brake_torque_nm", [](const OwnedTyre& t) { return t.t.brake_torque_nm; }, "Brakes applied this tick, N·m (≥ 0).")
        .def_property_readonly("aligning_moment_nm", [](const OwnedTyre& t) { return t.t.aligning_moment_nm; }, "Self-aligning moment, N·m (+ counter-clockwise).");

    py::class_<OwnedVehicleState>(m, "VehicleState", "A vehicle after a tick (a copy that owns what it reads: it outlives its World). SI units.")
        .def_property_readonly("position", [](const OwnedVehicleState& v) { return v.s.position; }, "Centre of mass, world, m.")
        .def_property_readonly("heading_rad", [](const OwnedVehicleState& v) { return v.s.heading_rad; }, "0 faces +x, counter-clockwise.")
        .def_property_readonly("velocity", [](const OwnedVehicleState& v) { return v.s.velocity; }, "World frame, m/s.")
        .def_property_readonly("local_velocity", [](const OwnedVehicleState& v) { return v.s.local_velocity; }, "Vehicle frame (x forward, y left), m/s.")
        .def_property_readonly("yaw_rate", [](const OwnedVehicleState& v) { return v.s.yaw_rate; }, "rad/s, + counter-clockwise.")
        .def_property_readonly("speed_mps", [](const OwnedVehicleState& v) { return v.s.speed_mps; }, "|velocity|, m/s.")
        .def_property_readonly("local_accel", [](const OwnedVehicleState& v) { return v.s.local_accel; }, "From the tyres, vehicle frame, m/s².")
        .def_property_readonly("engine_rpm", [](const OwnedVehicleState& v) { return v.s.engine_rpm; })
        .def_property_readonly("gear", [](const OwnedVehicleState& v) { return v.s.gear; }, "-1 reverse, 0 neutral, 1..n.")
        .def_property_readonly("shifts", [](const OwnedVehicleState& v) { return v.s.shifts; })
        .def_property_readonly("clutch_slipping", [](const OwnedVehicleState& v) { return v.s.clutch_slipping; })
        .def_property_readonly("steer_rad", [](const OwnedVehicleState& v) { return v.s.steer_rad; }, "Front wheels' angle, rad (+ left).")
        .def_property_readonly("tyres",
             [](const OwnedVehicleState& v) { return std::vector<OwnedTyre>(v.tyres.begin(), v.tyres.end()); },
             "Front left, front right, rear left, rear right.")
        .def("__repr__", [](const OwnedVehicleState& v) {
            const VehicleState& s = v.s;
            return "<traction.VehicleState x=" + std::to_string(s.position.x) + " y=" + std::to_string(s.position.y) +
                   " speed_mps=" + std::to_string(s.speed_mps) + ">";
        });

    py::class_<WorldEvent>(m, "Event", "A checkpoint crossed, a lap completed, or a car or prop held.")
        .def_property_readonly("kind", [](const WorldEvent& e) { return eventKindName(e.kind); },
                               "'checkpoint', 'lap', 'held' or 'prop_held'.")
        .def_readonly("tick", &WorldEvent::tick)
        .def_readonly("vehicle", &WorldEvent::vehicle)
        .def_readonly("checkpoint", &WorldEvent::checkpoint)
        .def_readonly("laps", &WorldEvent::laps)
        .def_readonly("prop", &WorldEvent::prop)
        .def("__repr__", [](const WorldEvent& e) {
            return std::string("<traction.Event ") + eventKindName(e.kind) + " tick=" + std::to_string(e.tick) +
                   " vehicle=" + std::to_string(e.vehicle) + ">";
        });

    py::class_<ContactEvent>(m, "Contact", "An impact that began in a tick; a and b are (kind, id).")
        .def_readonly("tick", &ContactEvent::tick)
        .def_property_readonly("a", [](const ContactEvent& c) { return bodyRef(c.a); })
        .def_property_readonly("b", [](const ContactEvent& c) { return bodyRef(c.b); })
        .def_readonly("point", &ContactEvent::point, "m.")
        .def_readonly("normal", &ContactEvent::normal, "Unit, from a towards b.")
        .def_readonly("approach_speed_mps", &ContactEvent::approach_speed_mps, "m/s.")
        .def_readonly("impulse_ns", &ContactEvent::impulse_ns, "N·s.");

    py::class_<OwnedSurfaceChange>(m, "SurfaceChange", "A tyre that came onto another surface in a tick (a copy that owns its names).")
        .def_property_readonly("tick", [](const OwnedSurfaceChange& c) { return c.e.tick; })
        .def_property_readonly("vehicle", [](const OwnedSurfaceChange& c) { return c.e.vehicle; })
        .def_property_readonly("tyre", [](const OwnedSurfaceChange& c) { return c.e.tyre; },
                               "0 front left, 1 front right, 2 rear left, 3 rear right.")
        .def_property_readonly("from_surface", [](const OwnedSurfaceChange& c) { return c.from; })
        .def_property_readonly("to_surface", [](const OwnedSurfaceChange& c) { return c.to; })
        .def("__repr__", [](const OwnedSurfaceChange& c) {
            return "<traction.SurfaceChange vehicle=" + std::to_string(c.e.vehicle) + " tyre=" + std::to_string(c.e.tyre) +
                   " " + c.from + " -> " + c.to + ">";
        });

    py::class_<RayHit>(m, "RayHit", "The first thing a ray met.")
        .def_property_readonly("body", [](const RayHit& h) { return bodyRef(h.body); }, "(kind, id).")
        .def_readonly("point", &RayHit::point, "m.")
        .def_readonly("normal", &RayHit::normal, "Unit, facing the ray.")
        .def_readonly("fraction", &RayHit::fraction, "Along the ray: 0 at its start, 1 at its end.");

    // ---- the World ---------------------------------------------------------
    py::class_<PyWorld>(m, "World",
                        "A level's simulation stepped at a fixed tick (traction::World). Not thread-safe: one "
                        "Python thread at a time per World.")
        .def(py::init([](const Level& level, double tick_hz, bool neutral_saves) {
                 WorldConfig c;
                 c.tick_hz = tick_hz;
                 c.neutral_saves = neutral_saves;
                 return PyWorld{level, std::make_unique<World>(level.def, c)};
             }),
             py::arg("level"), py::arg("tick_hz") = 60.0, py::arg("neutral_saves") = false,
             "A world built from a level (its ground, walls, obstacles, props, checkpoints); tick_hz in Hz (30..2000).")
        .def_property_readonly("level", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return w.level; })
        .def("add_vehicle",
             [](PyWorld& w, const py::object& vehicle, int spawn, const py::object& pose, const std::string& place) { ThreadGuard::Hold hold(*w.guard, "World");
                 const Vehicle v = vehicleOf(vehicle);
                 World::Placement placement = World::Placement::Exact;
                 if (place == "nearest") placement = World::Placement::Nearest;
                 else if (place == "overlap") placement = World::Placement::Overlap;
                 else if (place != "exact")
                     throw py::value_error("place: \"exact\", \"nearest\" or \"overlap\", got " + py::repr(py::str(place)).cast<std::string>());
                 Pose p;
                 if (pose.is_none()) {
                     p = w.world->spawnPose(spawn);
                 } else {
                     const auto t = pose.cast<std::vector<double>>();
                     if (t.size() != 3) throw py::value_error("pose: (x m, y m, heading rad)");
                     p = Pose{{t[0], t[1]}, t[2]};
                 }
                 return w.world->addVehicle(v.def, p, placement);
             },
             py::arg("vehicle"), py::arg("spawn") = 0, py::arg("pose") = py::none(), py::arg("place") = "exact",
             "Adds a vehicle (a Vehicle, or a name or path) at rest at the level's spawn `spawn`, or at pose "
             "(x m, y m, heading rad); returns its id. Where the car does not fit (it overlaps a wall, an obstacle, "
             "a prop or another car), place=\"exact\" raises ValueError naming what is in the way, \"nearest\" "
             "moves it to the nearest free place this side of the walls (ValueError when there is none within 50 m), "
             "\"overlap\" puts it down anyway.")
        .def("overlaps_at",
             [](const PyWorld& w, const py::object& vehicle, const std::vector<double>& pose) { ThreadGuard::Hold hold(*w.guard, "World");
                 if (pose.size() != 3) throw py::value_error("pose: (x m, y m, heading rad)");
                 const Vehicle v = vehicleOf(vehicle);
                 py::list out;
                 for (const BodyRef& b : w.world->overlapsAt(*v.def, Pose{{pose[0], pose[1]}, pose[2]})) out.append(bodyRef(b));
                 return out;
             },
             py::arg("vehicle"), py::arg("pose"),
             "What a car of `vehicle` at pose (x m, y m, heading rad) would overlap or touch now, as (kind, id) "
             "pairs: empty where it fits.")
        .def("remove_vehicle", [](PyWorld& w, VehicleId id) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->removeVehicle(id); }, py::arg("id"))
        .def("vehicles", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->vehicles(); }, "Ids, in the order added.")
        .def("spawn_pose",
             [](const PyWorld& w, int i) { ThreadGuard::Hold hold(*w.guard, "World");
                 const Pose p = w.world->spawnPose(i);
                 return py::make_tuple(p.position.x, p.position.y, p.heading_rad);
             },
             py::arg("index"), "(x m, y m, heading rad) of the level's spawn.")
        .def("set_input",
             [](PyWorld& w, VehicleId id, double throttle, double brake, double steer, double handbrake, bool reverse,
                int shift) { ThreadGuard::Hold hold(*w.guard, "World");
                 DriverInput in;
                 in.throttle = throttle;
                 in.brake = brake;
                 in.steer = steer;
                 in.handbrake = handbrake;
                 in.reverse = reverse;
                 in.shift = shift;
                 w.world->setInput(id, in);
             },
             py::arg("id"), py::arg("throttle") = 0.0, py::arg("brake") = 0.0, py::arg("steer") = 0.0,
             py::arg("handbrake") = 0.0, py::arg("reverse") = false, py::arg("shift") = 0,
             "The input from the next tick on: throttle, brake, handbrake 0..1, steer -1 (full left) .. +1 "
             "(full right), clamped; reverse selects reverse (automatic); shift +1/-1 (manual).")
        .def("step",
             [](PyWorld& w, long long n) { ThreadGuard::Hold hold(*w.guard, "World");
                 if (n < 0) throw py::value_error("step: n >= 0");
                 py::gil_scoped_release release;
                 for (long long i = 0; i < n; ++i) w.world->step();
             },
             py::arg("n") = 1, "Advances n fixed ticks (the GIL released meanwhile).")
        .def("state", [](const PyWorld& w, VehicleId id) { ThreadGuard::Hold hold(*w.guard, "World"); return ownedState(w.world->state(id)); }, py::arg("id"),
             "The vehicle's state after the last tick (a copy). Raises IndexError for a bad id.")
        .def("held", [](const PyWorld& w, VehicleId id) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->held(id); }, py::arg("id"))
        .def("progress",
             [](const PyWorld& w, VehicleId id) { ThreadGuard::Hold hold(*w.guard, "World");
                 const RaceProgress& p = w.world->progress(id);
                 py::dict d;
                 d["next_checkpoint"] = p.next_checkpoint;
                 d["laps"] = p.laps;
                 d["lap_start_tick"] = p.lap_start_tick;
                 return d;
             },
             py::arg("id"), "{'next_checkpoint', 'laps', 'lap_start_tick'}.")
        .def("state_hash", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return hashToHex(w.world->stateHash()); },
             "The state hash as the CLI prints it: 16 hex digits.")
        .def("state_hash_int", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->stateHash(); })
        .def_property_readonly("tick", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->tick(); }, "Ticks done so far.")
        .def_property_readonly("dt", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->dt(); }, "One tick, s.")
        .def_property_readonly("time_s", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return static_cast<double>(w.world->tick()) * w.world->dt(); })
        .def("events", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->events(); }, "The last step's events.")
        .def("contacts", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->contacts(); }, "Impacts that began in the last step.")
        .def("surface_changes", [](const PyWorld& w) { ThreadGuard::Hold hold(*w.guard, "World"); return ownedChanges(w.world->surfaceChanges()); },
             "Tyres that came onto another surface in the last step.")
        .def("ray_cast", [](const PyWorld& w, Vec2 from, Vec2 to) { ThreadGuard::Hold hold(*w.guard, "World"); return w.world->rayCast(from, to); },
             py::arg("start"), py::arg("end"),
             "The first wall, obstacle, prop or vehicle on the segment start -> end (m), or None.")
        .def("surface_at",
             [](const PyWorld& w, Vec2 p) { ThreadGuard::Hold hold(*w.guard, "World");
                 const GroundSample g = w.world->surfaceAt(p);
                 py::dict d;
                 d["surface"] = surfaceName(g.surface);
                 d["mu"] = g.surface ? g.surface->adhesion : 0.0;
                 d["grade_rad"] = g.grade_rad;
                 d["region"] = g.region;
                 return d;
             },
             py::arg("point"), "{'surface', 'mu', 'grade_rad', 'region'} at a point (m).")
        .def("apply_impulse", [](PyWorld& w, VehicleId id, Vec2 j) { ThreadGuard::Hold hold(*w.guard, "World"); w.world->applyImpulse(id, j); },
             py::arg("id"), py::arg("impulse_ns"), "An impulse on the body now, N·s, at its centre of mass.")
        .def("reset_vehicle",
             [](PyWorld& w, VehicleId id, Vec2 position, double heading, Vec2 velocity, double yaw_rate) { ThreadGuard::Hold hold(*w.guard, "World");
                 w.world->resetVehicle(id, Pose{position, heading}, velocity, yaw_rate);
             },
             py::arg("id"), py::arg("position"), py::arg("heading_rad"), py::arg("velocity") = Vec2{},
             py::arg("yaw_rate") = 0.0, "Teleports a vehicle (its race starts again); velocity m/s, yaw_rate rad/s.")
        .def("save_state_bytes",
             [](PyWorld& w, bool rebuild) { ThreadGuard::Hold hold(*w.guard, "World");
                 if (rebuild && !w.world->config().neutral_saves) (void)w.world->saveState();
                 const std::vector<std::uint8_t> b = w.world->saveStateBytes();
                 return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
             },
             py::arg("rebuild") = true,
             "The whole state as bytes (docs/state-format.md), for restore_state_bytes in any World of the "
             "same level, tick rate and neutral_saves, in any process. With rebuild (the default) this World "
             "first rebuilds its Box2D world as a C++ saveState() does, so that it and the restored one go on "
             "bit for bit alike (a run that saves then differs in the last bits from one that does not; with "
             "neutral_saves=True saving changes nothing either way).")
        .def("set_recording", [](PyWorld& w, bool on) { ThreadGuard::Hold hold(*w.guard, "World"); w.world->setRecording(on); }, py::arg("on"),
             "Record each car's inputs and every call that changes the run (cars added and removed, impulses, "
             "resets, surfaces...) from now on; recorded_replay() turns them into a replay. Turn it on before "
             "the first step.")
        .def("recorded_replay",
             [](const PyWorld& w, const std::string& level_ref, const py::object& names) { ThreadGuard::Hold hold(*w.guard, "World");
                 std::map<VehicleId, std::string> by_id;
                 if (!names.is_none())
                     for (auto item : names.cast<py::dict>())
                         by_id[item.first.cast<VehicleId>()] = item.second.cast<std::string>();
                 const ReplayDef r = recordReplay(
                     *w.world, w.level.def, level_ref.empty() ? w.level.source : level_ref,
                     [&](VehicleId id, const VehicleDef& d) {
                         const auto it = by_id.find(id);
                         return it != by_id.end() ? it->second : d.name;
                     });
                 return saveReplay(r);
             },
             py::arg("level_ref") = "", py::arg("vehicle_names") = py::none(),
             "The recorded run as replay JSON text (format version 2 when it needs it): run_replay of it gives "
             "this World's state hash bit for bit. level_ref names the level in the file (default: how it was "
             "loaded); vehicle_names maps ids to bundled names or paths (default: each definition's name; a car "
             "changed in code carries its definition inline).")
        .def("restore_state_bytes",
             [](PyWorld& w, const py::bytes& data) { ThreadGuard::Hold hold(*w.guard, "World");
                 const std::string_view s = data;
                 w.world->restoreStateBytes(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
             },
             py::arg("data"), "Back to saved bytes. Raises ValueError (or LoadError) for bad bytes, the World unchanged.");

    // ---- replays -----------------------------------------------------------
    py::class_<ReplayPlayback>(m, "Playback",
                               "A replay being played tick by tick (traction::ReplayPlayback): step, seek to any "
                               "tick, read the World's hash. With neutral saves (the replay's or neutral=True) a "
                               "seek starts from a keyframe at most keyframe_interval ticks back.")
        .def(py::init([](const std::string& path, bool neutral) {
                 WorldConfig c;
                 c.neutral_saves = neutral;
                 return std::make_unique<ReplayPlayback>(loadReplayFile(path), c);
             }),
             py::arg("path"), py::arg("neutral") = false, "Loads the replay (LoadError for a bad file).")
        .def("step", [](ReplayPlayback& p) {
                 py::gil_scoped_release release;
                 if (!p.done()) p.step();
             },
             "One tick (nothing once done).")
        .def("seek", [](ReplayPlayback& p, std::uint64_t tick) {
                 py::gil_scoped_release release;
                 p.seek(tick);
             },
             py::arg("tick"), "To tick 0..ticks: the World as playing from the start gives it there.")
        .def_property_readonly("tick", &ReplayPlayback::tick, "Ticks played.")
        .def_property_readonly("ticks", &ReplayPlayback::ticks, "The replay's length.")
        .def_property_readonly("done", &ReplayPlayback::done)
        .def_property("keyframe_interval", &ReplayPlayback::keyframeInterval, &ReplayPlayback::setKeyframeInterval,
                      "Ticks between keyframes (300); 0: none.")
        .def("state_hash", [](const ReplayPlayback& p) { return hashToHex(p.world().stateHash()); },
             "The World's hash now, 16 hex digits.")
        .def("vehicles", [](const ReplayPlayback& p) { return p.vehicles(); },
             "The World's id of each replay car (0 while it is not in the race).");


    m.def("run_replay",
          [](const std::string& path, bool neutral, std::size_t max_cars, double max_seconds) {
              ReplayLimits limits;
              limits.max_cars = max_cars;
              limits.max_seconds = max_seconds;
              std::string json;
              {
                  py::gil_scoped_release release;
                  const ReplayDef r = loadReplayFile(path, limits);
                  WorldConfig c;
                  c.neutral_saves = neutral;
                  json = summaryJson(runReplay(r, nullptr, c));
              }
              return py::module_::import("json").attr("loads")(json);
          },
          py::arg("path"), py::arg("neutral") = false, py::arg("max_cars") = limits::kDefaultMaxCars,
          py::arg("max_seconds") = limits::kDefaultMaxReplaySeconds,
          "Plays a replay headless (the GIL released) and returns what `traction run --summary` writes, as a "
          "dict (incl. 'state_hash', 16 hex digits; 'passed'). Raises LoadError for a bad file.");
}

}  // namespace traction::python
