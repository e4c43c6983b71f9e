#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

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
    // The defaults of the plain struct are the same buggy, but for the
    // driveline's efficiency: the buggy's curve was measured at the wheel
    // hubs (1.0, issue 20), the default 0.9 is for a curve at the crank.
    EXPECT_EQ(v.transmission.efficiency, 1.0);
    VehicleDef defaults;
    defaults.transmission.efficiency = 1.0;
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

// The field tables (vehicle_def.hpp): every number a table lists is read,
// written and compared; a field the file leaves out keeps its default, so
// files written before a field existed still load and mean the same.
TEST(VehicleFields, EveryTableNumberRoundTripsAndCompares) {
    const VehicleDef base = loadVehicle("buggy");
    int fields = 0;
    const auto check = [&](auto member_of) {
        VehicleDef v = base;
        double& x = member_of(v);
        // A slightly different value, within every range and cross-check.
        x = x == 0.0 ? 0.5 : x * 0.999999;
        if (&x == &v.body.yaw_inertia_kgm2) x = 2000.0;
        EXPECT_NE(v, base);
        const VehicleDef again = loadVehicleText(saveVehicle(v), "saved.json");
        EXPECT_EQ(member_of(const_cast<VehicleDef&>(again)), member_of(v));
        ++fields;
    };
#define CHECK_FIELD(section, name) check([](VehicleDef& v) -> double& { return v.section.name; });
#define CHECK_ENGINE(name, d, r, doc) CHECK_FIELD(engine, name)
#define CHECK_BODY(name, d, r, doc) CHECK_FIELD(body, name)
#define CHECK_TRANSMISSION(name, d, r, doc) CHECK_FIELD(transmission, name)
#define CHECK_TYRES(name, d, r, doc) CHECK_FIELD(tyres, name)
#define CHECK_BRAKES(name, d, r, doc) CHECK_FIELD(brakes, name)
#define CHECK_STEERING(name, d, r, doc) CHECK_FIELD(steering, name)
#define CHECK_MAGIC_FORMULA(name, d, r, doc) CHECK_FIELD(tyres.magic_formula, name)
    TRACTION_MAGIC_FORMULA_NUMBERS(CHECK_MAGIC_FORMULA)
    TRACTION_ENGINE_NUMBERS(CHECK_ENGINE)
    TRACTION_BODY_NUMBERS(CHECK_BODY)
    TRACTION_TRANSMISSION_NUMBERS(CHECK_TRANSMISSION)
    TRACTION_TYRE_NUMBERS(CHECK_TYRES)
    TRACTION_BRAKE_NUMBERS(CHECK_BRAKES)
    TRACTION_STEERING_NUMBERS(CHECK_STEERING)
    EXPECT_GT(fields, 40);
}

TEST(VehicleFields, AFileWithoutTheNewFieldsGetsTheirDefaults) {
    const VehicleDef v = loadVehicleText(R"({"format": "traction-vehicle", "version": 1,
        "tyres": {"radius_m": 0.3}})", "old.json");
    const VehicleDef d;
    EXPECT_EQ(v.tyres.peak_slip_ratio, d.tyres.peak_slip_ratio);
    EXPECT_EQ(v.tyres.load_sensitivity, d.tyres.load_sensitivity);
    EXPECT_EQ(v.transmission.efficiency, d.transmission.efficiency);
    EXPECT_EQ(v.brakes.handbrake_decel_mps2, 0.0);
    EXPECT_EQ(v.steering.ackermann, 1.0);
    EXPECT_EQ(v.body.front_roll_share, 0.0);
}

TEST(VehicleFields, NewFieldsAreRangeChecked) {
    try {
        loadVehicleText(R"({"format": "traction-vehicle", "version": 1,
            "transmission": {"efficiency": 1.5}})", "bad.json");
        ADD_FAILURE();
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), "bad.json: /transmission/efficiency: must be within (0, 1], got 1.5");
    }
}

// The tyre model (issue 34): "thesis" by default, "magic_formula" with its
// own numbers; a thesis car is saved as before (no model key, no numbers),
// so its saved text and the state bytes holding it do not move.
TEST(VehicleFields, TheTyreModelIsReadCheckedAndSaved) {
    const VehicleDef buggy = loadVehicle("buggy");
    EXPECT_EQ(buggy.tyres.model, TyreModel::Thesis);
    const std::string saved = saveVehicle(buggy);
    EXPECT_EQ(saved.find("magic_formula"), std::string::npos);
    EXPECT_EQ(saved.find("\"model\""), std::string::npos);

    const VehicleDef mf = loadVehicleText(R"({"format": "traction-vehicle", "version": 1,
        "tyres": {"model": "magic_formula", "magic_formula": {"shape_y": 1.4, "front_cornering_stiffness_per_deg": 0.18,
        "_source": "a note"}}})", "mf.json");
    EXPECT_EQ(mf.tyres.model, TyreModel::MagicFormula);
    EXPECT_EQ(mf.tyres.magic_formula.shape_y, 1.4);
    EXPECT_EQ(mf.tyres.magic_formula.front_cornering_stiffness_per_deg, 0.18);
    EXPECT_EQ(mf.tyres.magic_formula.shape_x, MagicFormulaDef{}.shape_x);  // the default
    const VehicleDef again = loadVehicleText(saveVehicle(mf), "again.json");
    EXPECT_EQ(again, mf);
    EXPECT_NE(again, buggy);

    const auto error = [](const std::string& tyres) {
        try {
            loadVehicleText(R"({"format": "traction-vehicle", "version": 1, "tyres": )" + tyres + "}", "bad.json");
        } catch (const LoadError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    EXPECT_EQ(error(R"({"model": "pacejka"})"),
              "bad.json: /tyres/model: must be one of \"thesis\", \"magic_formula\", got \"pacejka\"");
    EXPECT_EQ(error(R"({"magic_formula": {"shape_x": 2.5}})"),
              "bad.json: /tyres/magic_formula/shape_x: must be within [1.05, 1.95], got 2.5");
    EXPECT_EQ(error(R"({"magic_formula": {"curvature_y": 1}})"),
              "bad.json: /tyres/magic_formula/curvature_y: must be within [-10, 0.9], got 1");
    EXPECT_EQ(error(R"({"magic_formula": {"peak_load": 1}})").rfind("bad.json: /tyres/magic_formula/peak_load: ", 0), 0u);
    // A definition built in code gets the same check.
    VehicleDef v = buggy;
    v.tyres.magic_formula.nominal_load_n = 1e9;
    try {
        validateVehicle(v, "code");
        ADD_FAILURE();
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), "code: /tyres/magic_formula/nominal_load_n: must be within [100, 100000], got 1000000000");
    }
}

// docs/vehicle-format.md's table of the Magic Formula's numbers is the field
// table's: one row a field, in its order, with its default and doc string.
// On a mismatch the test prints the rows to paste between the markers.
TEST(VehicleFields, TheMagicFormulaTableIsDocumented) {
    std::ostringstream rows;
    const auto number = [](double v) {
        std::ostringstream o;
        o << v;
        return o.str();
    };
#define DOC_ROW(name, d, range, doc) rows << "| `" #name "` | " << number(d) << " | " << doc << " |\n";
    TRACTION_MAGIC_FORMULA_NUMBERS(DOC_ROW)
#undef DOC_ROW
    std::ifstream in(std::string(TRACTION_TEST_DATA_DIR) + "/../../docs/vehicle-format.md");
    ASSERT_TRUE(in) << "docs/vehicle-format.md";
    const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string begin = "<!-- magic_formula fields: begin -->\n| key | default | meaning |\n| --- | --- | --- |\n";
    const auto b = doc.find(begin), e = doc.find("<!-- magic_formula fields: end -->");
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(e, std::string::npos);
    EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), rows.str()) << "the rows:\n" << rows.str();
}
