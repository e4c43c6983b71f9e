// Where bundled data is found (include/traction/data_paths.hpp), and that a
// name found nowhere says every folder it looked in (issue 11).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "traction/data_paths.hpp"
#include "traction/load_error.hpp"
#include "traction/vehicle_io.hpp"

using namespace traction;

namespace {

// Sets $TRACTION_DATA_DIR for one test (ctest runs each test in its own process).
struct DataDirEnv {
    explicit DataDirEnv(const char* dir) { ::setenv("TRACTION_DATA_DIR", dir, 1); }
    ~DataDirEnv() { ::unsetenv("TRACTION_DATA_DIR"); }
};

std::string messageOf(const std::string& vehicle) {
    try {
        loadVehicle(vehicle);
    } catch (const LoadError& e) {
        return e.what();
    }
    return "";
}

// Each of `dirs` appears in `text`, in that order.
void expectListedInOrder(const std::string& text, const std::vector<std::string>& dirs) {
    std::size_t at = 0;
    for (const auto& d : dirs) {
        const std::size_t found = text.find(d, at);
        ASSERT_NE(found, std::string::npos) << "missing " << d << " in: " << text;
        at = found + d.size();
    }
}

}  // namespace

TEST(DataPaths, TheBuildTreesProgramsFindTheSourceLevels) {
    // The build tree's targets give their programs the source levels/ (never
    // compiled into the library itself: the installed package does not see it).
    const auto dirs = dataDirs();
    EXPECT_NE(std::find(dirs.begin(), dirs.end(), std::string(TRACTION_PACKAGE_DATA_DIR)), dirs.end());
    EXPECT_EQ(bundledPath("vehicles/buggy.json", "vehicle"),
              std::string(TRACTION_PACKAGE_DATA_DIR) + "/vehicles/buggy.json");
}

TEST(DataPaths, TheEnvironmentComesFirst) {
    const DataDirEnv env(TRACTION_TEST_DATA_DIR);
    const auto dirs = dataDirs();
    ASSERT_FALSE(dirs.empty());
    EXPECT_EQ(dirs.front(), TRACTION_TEST_DATA_DIR);
    // Still falls through to the package's folder for what it does not hold.
    EXPECT_NO_THROW(bundledPath("vehicles/buggy.json", "vehicle"));
}

TEST(DataPaths, AFolderIsListedOnce) {
    detail::addPackageDataDir(TRACTION_PACKAGE_DATA_DIR);  // again
    const auto dirs = dataDirs();
    EXPECT_EQ(std::count(dirs.begin(), dirs.end(), std::string(TRACTION_PACKAGE_DATA_DIR)), 1);
}

TEST(DataPaths, AnUnknownVehicleListsEveryFolderSearched) {
    const DataDirEnv env("/nonexistent/traction-data");
    const auto dirs = dataDirs();
    ASSERT_GE(dirs.size(), 3u);  // the environment, the program's prefix, the package, the configured prefix
    const std::string e = messageOf("tank");
    EXPECT_EQ(e.rfind("vehicles/tank.json: no bundled vehicle of that name (bundled: boxster_s, buggy, buggy_v8, drift; "
                      "searched /nonexistent/traction-data, ",
                      0),
              0u)
        << e;
    expectListedInOrder(e, dirs);
    EXPECT_NE(e.find("TRACTION_DATA_DIR"), std::string::npos) << e;
}

TEST(DataPaths, AnUnknownEngineListsEveryFolderSearched) {
    const std::string e = [] {
        try {
            loadVehicleText(R"({"format":"traction-vehicle","version":1,"engine":"warp_drive"})", "bad.json");
        } catch (const LoadError& err) {
            return std::string(err.what());
        }
        return std::string();
    }();
    EXPECT_NE(e.find("vehicles/engines/warp_drive.json: no bundled engine of that name (bundled: "), std::string::npos)
        << e;
    expectListedInOrder(e, dataDirs());
}

TEST(DataPaths, ANameNearABundledOneSaysWhichWasMeant) {
    EXPECT_EQ(messageOf("bugy").rfind("vehicles/bugy.json: no bundled vehicle of that name; did you mean \"buggy\"? "
                                      "(bundled: boxster_s, buggy, buggy_v8, drift; searched ",
                                      0),
              0u)
        << messageOf("bugy");
    EXPECT_EQ(messageOf("tank").find("did you mean"), std::string::npos) << "nothing is near tank";
}

TEST(DataPaths, TheBundledNamesOfEachKind) {
    EXPECT_EQ(bundledNames(""), (std::vector<std::string>{"city", "offroad", "snow"}));
    EXPECT_EQ(bundledNames("vehicles"), (std::vector<std::string>{"boxster_s", "buggy", "buggy_v8", "drift"}));
    EXPECT_EQ(bundledNames("replays"), (std::vector<std::string>{"city_lap", "offroad_lap", "snow_lap"}));
    EXPECT_TRUE(bundledNames("no_such_folder").empty());
}

TEST(DataPaths, ABareJsonNameThatIsNoFileHereIsTheBundledOne) {
    EXPECT_EQ(bundledNameFor("buggy", "vehicles"), "buggy");
    EXPECT_EQ(bundledNameFor("buggy.json", "vehicles"), "buggy") << "no buggy.json here: the bundled one";
    EXPECT_EQ(bundledNameFor("./buggy.json", "vehicles"), "") << "a path with a folder is a path";
    EXPECT_EQ(bundledNameFor("tank.json", "vehicles"), "") << "not bundled either: a file, whose error says so";
    // A file of that name beside base_dir wins over the bundled one.
    EXPECT_EQ(bundledNameFor("buggy.json", "vehicles", std::string(TRACTION_PACKAGE_DATA_DIR) + "/vehicles"), "");
    EXPECT_EQ(loadVehicle("drift.json").name, "drift");
}

TEST(DataPaths, TheNearestNameIsASlipAwayOrNone) {
    const std::vector<std::string> levels = {"city", "offroad", "snow"};
    EXPECT_EQ(nearestName("ctiy", levels), "city") << "a swap counts one";
    EXPECT_EQ(nearestName("offroda", levels), "offroad");
    EXPECT_EQ(nearestName("snwo", levels), "snow");
    EXPECT_EQ(nearestName("desert", levels), "");
    EXPECT_EQ(nearestName("off", levels), "offroad") << "the one name it begins";
    const std::vector<std::string> options = {"--video", "--view-height", "--vehicle"};
    EXPECT_EQ(nearestName("--vidoe", options), "--video");
    EXPECT_EQ(nearestName("--v", options), "") << "too short to choose";
    EXPECT_EQ(nearestName("--vi", options), "") << "two names begin with it";
    EXPECT_EQ(nearestName("x", {}), "");
}
