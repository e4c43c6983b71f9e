// `traction demo`: what a vehicle's data predicts, straight from the model
// library's pure functions (no simulation): the gear table with each gear's
// top speed at redline, the top speed where drag meets traction, and the
// stopping distance from 100 km/h on every built-in surface.
#include <cstdio>

#include "commands.hpp"
#include "traction/load_error.hpp"
#include "traction/physics/braking.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/gearbox.hpp"
#include "traction/physics/resistance.hpp"
#include "traction/physics/straight_line.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::cli {

namespace {

void printVehicle(const VehicleDef& v) {
    using namespace physics;
    const auto& t = v.transmission;
    std::printf("== %s (engine %s, %s-wheel drive, %.0f kg)\n", v.name.c_str(),
                v.engine.name.c_str(), toString(v.drive), v.body.mass_kg);
    std::printf("  gear  ratio  overall  top speed at %.0f rpm  rpm after upshift at %.0f\n",
                v.engine.redline_rpm, t.shift_up_rpm);
    const auto tops =
        topSpeedPerGear(t.gears, t.final_drive, v.tyres.radius_m, v.engine.redline_rpm);
    for (std::size_t i = 0; i < t.gears.size(); ++i) {
        std::printf("  %4zu  %5.2f  %7.2f  %14.1f km/h", i + 1, t.gears[i],
                    t.gears[i] * t.final_drive, mpsToKmh(tops[i]));
        if (i + 1 < t.gears.size())
            std::printf("  %8.0f\n", rpmAfterShift(t.shift_up_rpm, t.gears[i], t.gears[i + 1]));
        else
            std::printf("         -\n");
    }
    const double drag_x =
        dragConstant(v.body.frontal_area_m2, v.body.drag_coefficient_front, v.body.air_density_kg_m3);
    const PowertrainData pt{&v.engine.torque_curve, v.engine.redline_rpm, &t.gears,
                            t.final_drive, v.tyres.radius_m, t.efficiency};
    const double top = resistanceLimitedTopSpeed(pt, drag_x, v.tyres.rolling_resistance,
                                                 v.body.mass_kg);
    // dragConstant is the model's −½·ρ·A·C_d (the force's sign in it); the
    // vehicle file and validate give the size, so that is what is printed.
    std::printf("  drag constant %.3f N·s²/m² forward; top speed against drag and rolling "
                "resistance: %.1f km/h\n",
                -drag_x, mpsToKmh(top));
    const double v0 = kmhToMps(100.0);
    std::printf("  braking: %.2f m/s² from the brake data; stopping from 100 km/h:\n",
                v.brakes.deceleration());
    for (const auto& s : builtinSurfaces()) {
        const double a = stoppingDeceleration(v.brakes.deceleration(), v.tyres.peak_mu, s.adhesion);
        std::printf("    %-13s mu_road %.2f  decel %5.2f m/s²  %6.1f m\n", s.name.c_str(),
                    s.adhesion, a, stoppingDistance(v0, a));
    }
}

}  // namespace

const char* const kDemoUsage =
    "usage: traction demo [VEHICLE...]\n"
    "  each vehicle's gear table, top speed per gear and against drag, and stopping\n"
    "  distance from 100 km/h on every built-in surface (default: the bundled buggy,\n"
    "  buggy_v8 and boxster_s; a VEHICLE is a bundled name or a vehicle file)\n";

int demoCommand(const Args& args) {
    for (const std::string& a : args)
        if (!a.empty() && a[0] == '-') throw UsageError("unknown option \"" + a + "\"");
    const Args names = args.empty() ? Args{"buggy", "buggy_v8", "boxster_s"} : args;
    for (const auto& n : names) {
        printVehicle(loadVehicle(n));
        std::printf("\n");
    }
    return 0;
}

}  // namespace traction::cli
