#include <gtest/gtest.h>

#include "traction/data_paths.hpp"
#include "traction/vehicle_io.hpp"

using namespace traction;

class BundledVehicle : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledVehicle, LoadsAndRoundTripsEqual) {
    const VehicleDef v = loadVehicle(GetParam());
    EXPECT_EQ(v.name, GetParam());
    const std::string saved = saveVehicle(v);
    const VehicleDef again = loadVehicleText(saved, "saved.json");
    EXPECT_EQ(again, v);
    EXPECT_EQ(saveVehicle(again), saved);  // stable text too
}

INSTANTIATE_TEST_SUITE_P(All, BundledVehicle,
                         ::testing::Values("buggy", "buggy_v8", "boxster_s"));

TEST(BundledVehicle, BuggyHasTheThesisValues) {
    const VehicleDef v = loadVehicle("buggy");
    EXPECT_EQ(v.body.mass_kg, 2200.0);
    EXPECT_NEAR(v.body.wheelbase(), 2.857, 1e-12);
    EXPECT_EQ(v.transmission.gears, (std::vector<double>{4.15, 2.37, 1.56, 1.16, 0.86, 0.67}));
    EXPECT_EQ(v.transmission.final_drive, 4.06);
    EXPECT_EQ(v.transmission.shift_up_rpm, 6000.0);
    EXPECT_EQ(v.transmission.shift_down_rpm, 1650.0);
    ASSERT_EQ(v.engine.torque_curve.size(), 3u);
    EXPECT_EQ(v.engine.torque_curve[1].rpm, 3200.0);
    EXPECT_EQ(v.engine.torque_curve[1].torque_nm, 268.0);
    EXPECT_NEAR(v.brakes.deceleration(), 9.13, 0.005);
    EXPECT_EQ(v.steering.max_angle_deg, 15.0);
    EXPECT_EQ(v.tyres.peak_mu, 1.2);
    EXPECT_EQ(v.tyres.peak_slip_deg, 5.0);
    EXPECT_EQ(v.drive, DriveLayout::Rear);
    EXPECT_FALSE(v.assists.abs);
    EXPECT_FALSE(v.assists.traction_control);
    EXPECT_EQ(v.engine_ref, "xc90_b6324s");
    // The defaults of the plain struct are the same buggy.
    VehicleDef defaults;
    EXPECT_EQ(v, defaults);
}

TEST(BundledVehicle, EngineUpgradeIsADataChange) {
    const VehicleDef stock = loadVehicle("buggy");
    const VehicleDef v8 = loadVehicle("buggy_v8");
    EXPECT_NE(stock.engine, v8.engine);
    EXPECT_EQ(stock.body.mass_kg, v8.body.mass_kg);
    EXPECT_EQ(stock.transmission.gears, v8.transmission.gears);
    EXPECT_GT(v8.engine.torque_curve[1].torque_nm, stock.engine.torque_curve[1].torque_nm);
}

TEST(BundledVehicle, BoxsterHasPalmersFigures) {
    const VehicleDef v = loadVehicle("boxster_s");
    EXPECT_EQ(v.transmission.gears, (std::vector<double>{3.82, 2.20, 1.52, 1.22, 1.02, 0.84}));
    EXPECT_EQ(v.transmission.final_drive, 3.44);
    EXPECT_EQ(v.tyres.radius_m, 0.3186);
    EXPECT_EQ(v.engine.redline_rpm, 7200.0);
    EXPECT_NEAR(v.brakes.deceleration(), 10.56, 0.005);
}

TEST(VehicleFile, EngineByRelativePathAndInline) {
    const VehicleDef v = loadVehicleFile(std::string(TRACTION_TEST_DATA_DIR) + "/vehicle_relative_engine.json");
    EXPECT_EQ(v.engine.name, "test_engine");
    EXPECT_EQ(v.engine.redline_rpm, 5000.0);
    const VehicleDef inl = loadVehicleText(
        R"({"format":"traction-vehicle","version":1,"engine":{"name":"e","torque_curve":[[1000,100]],
            "idle_rpm":700,"redline_rpm":6000},"transmission":{"shift_up_rpm":5500}})",
        "inline.json");
    EXPECT_EQ(inl.engine.name, "e");
    EXPECT_EQ(inl.engine.torque_curve.size(), 1u);
}

TEST(VehicleFile, BrakeDecelerationInsteadOfDistance) {
    const VehicleDef v = loadVehicleText(
        R"({"format":"traction-vehicle","version":1,"brakes":{"deceleration_mps2":8.0}})", "d.json");
    EXPECT_EQ(v.brakes.deceleration(), 8.0);
}

TEST(VehicleFile, CommentKeysAreAllowed) {
    EXPECT_NO_THROW(loadVehicleText(
        R"({"format":"traction-vehicle","version":1,"_comment":"why","body":{"_source":"x"}})", "c.json"));
}
