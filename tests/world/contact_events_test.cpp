// Issue 31, item 3: the World's events and queries as Box2D v3 has them.
// Contacts begin, end and hit (a car that leaves a wall ends its contact, in
// both save modes and across saves; a hard knock between bodies that already
// touch is a hit); triggers report cars coming in and going out, per car,
// the same after a rollback; collision filters (a ghost car passes through
// another but not through a wall; ray and area queries by filter); user data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "drive_helpers.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

using test::bundled;
using test::uniform;

// A 100 m walled square of asphalt, a trigger across its middle (x within
// ±5 m) and a prop east of the middle.
const char* kBox = R"({
  "format": "traction-level", "version": 1, "name": "Box", "default_surface": "asphalt",
  "walls": [{"points": [[-50, -50], [50, -50], [50, 50], [-50, 50]], "loop": true}],
  "obstacles": [{"circle": {"center": [20, 30], "radius": 0.5}, "mass": 20}],
  "spawns": [{"position": [-30, 0], "heading_deg": 0}, {"position": [-30, 10], "heading_deg": 0}],
  "triggers": [{"name": "middle", "rect": {"center": [0, 0], "size": [10, 100]}}]
})";

std::shared_ptr<const LevelDef> box() { return std::make_shared<const LevelDef>(loadLevelText(kBox, "box.json")); }

const BodyRef kWest{BodyKind::Wall, 0};

// What a game sees of the pairs touching: begins add, ends take away, and
// neither may come twice for one pair.
struct PairLedger {
    std::set<std::pair<std::uint64_t, std::uint64_t>> touching;
    int begins = 0, ends = 0;
    std::vector<std::string> faults;
    static std::uint64_t key(BodyRef r) { return static_cast<std::uint64_t>(r.kind) << 32 | r.id; }
    void take(const World& w) {
        for (const ContactEndEvent& e : w.contactEnds()) {
            ++ends;
            if (!touching.erase({key(e.a), key(e.b)})) faults.push_back("an end without a begin at tick " + std::to_string(e.tick));
            if (e.tick != w.tick()) faults.push_back("an end stamped " + std::to_string(e.tick));
        }
        for (const ContactEvent& e : w.contactBegins()) {
            ++begins;
            if (!touching.insert({key(e.a), key(e.b)}).second)
                faults.push_back("a second begin at tick " + std::to_string(e.tick));
        }
    }
};

// A car sent west into the wall at 8 m/s, held against it at a little
// throttle; at tick 120 it lets go and an impulse sends it back east.
struct IntoTheWallAndBack {
    std::vector<ContactEvent> begins, hits;
    std::vector<ContactEndEvent> ends;
    PairLedger ledger;
    std::uint64_t hash = 0;
    explicit IntoTheWallAndBack(bool neutral, bool save_every_tick = false) {
        WorldConfig c;
        c.neutral_saves = neutral;
        World w(box(), c);
        const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{-40.0, 0.0}, physics::kPi});
        w.resetVehicle(car, Pose{{-40.0, 0.0}, physics::kPi}, Vec2{-8.0, 0.0});
        DriverInput in;
        in.throttle = 0.3;
        w.setInput(car, in);
        for (int i = 0; i < 240; ++i) {
            if (i == 120) {
                w.setInput(car, DriverInput{});
                w.applyImpulse(car, Vec2{2200.0 * 6.0, 0.0});
            }
            w.step();
            if (save_every_tick) w.saveState();
            ledger.take(w);
            begins.insert(begins.end(), w.contactBegins().begin(), w.contactBegins().end());
            hits.insert(hits.end(), w.contactHits().begin(), w.contactHits().end());
            ends.insert(ends.end(), w.contactEnds().begin(), w.contactEnds().end());
        }
        hash = w.stateHash();
    }
};

TEST(ContactEnds, ACarThatLeavesTheWallEndsItsContact) {
    for (bool neutral : {false, true}) {
        SCOPED_TRACE(neutral ? "neutral saves" : "default");
        const IntoTheWallAndBack run(neutral);
        EXPECT_TRUE(run.ledger.faults.empty()) << run.ledger.faults.front();
        // It bounces off once (restitution 0.1) and the throttle brings it
        // back: each touch begins and ends.
        ASSERT_FALSE(run.begins.empty());
        EXPECT_EQ(run.begins.size(), run.ends.size());
        for (const ContactEvent& e : run.begins) EXPECT_EQ(e.b, kWest);
        for (const ContactEndEvent& e : run.ends) {
            EXPECT_EQ(e.a, (BodyRef{BodyKind::Vehicle, 1}));
            EXPECT_EQ(e.b, kWest);
        }
        // It reached the wall (10 m at 8 m/s) well before the push, and left
        // it for good within a few ticks of it.
        EXPECT_LT(run.begins[0].tick, 90u);
        EXPECT_LT(run.begins.back().tick, 120u);
        EXPECT_GT(run.ends.back().tick, 120u);
        EXPECT_LT(run.ends.back().tick, 126u);
        EXPECT_TRUE(run.ledger.touching.empty());
    }
}

TEST(ContactEnds, SavingEveryTickGivesTheSameEndsAsARunThatSavesThemToo) {
    // A default-mode save rebuilds Box2D's world (its contacts begin again,
    // not news): the ends come from the pairs that were touching then.
    const IntoTheWallAndBack a(false, true), b(false, true);
    EXPECT_TRUE(a.ledger.faults.empty()) << a.ledger.faults.front();
    ASSERT_FALSE(a.ends.empty());
    ASSERT_EQ(a.ends.size(), b.ends.size());
    for (std::size_t i = 0; i < a.ends.size(); ++i) EXPECT_EQ(a.ends[i].tick, b.ends[i].tick);
    EXPECT_EQ(a.hash, b.hash);
    EXPECT_EQ(a.begins.size(), a.ends.size());
    EXPECT_GT(a.ends.back().tick, 120u);
}

TEST(ContactEnds, GrindingAlongAWallBeginsAndEndsInPairs) {
    // The issue's grind: 5 s along a many-point wall, then away from it.
    for (bool neutral : {false, true}) {
        SCOPED_TRACE(neutral ? "neutral saves" : "default");
        WorldConfig c;
        c.neutral_saves = neutral;
        World w(uniform("asphalt"), c);
        std::vector<Vec2> wall;
        for (int i = 0; i <= 120; ++i) wall.push_back({-20.0 + i, -2.0});
        w.addWall(wall, false);
        const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{-15.0, 0.0}, -0.05});
        DriverInput in;
        in.throttle = 0.6;
        in.steer = 0.15;  // right, into the wall
        w.setInput(car, in);
        PairLedger ledger;
        int touching_ticks = 0;
        for (int i = 0; i < 300; ++i) {
            w.step();
            ledger.take(w);
            touching_ticks += ledger.touching.empty() ? 0 : 1;
        }
        in.steer = -1.0;  // away, to the left
        w.setInput(car, in);
        for (int i = 0; i < 180; ++i) {
            w.step();
            ledger.take(w);
        }
        EXPECT_TRUE(ledger.faults.empty()) << ledger.faults.front();
        EXPECT_GT(touching_ticks, 150) << "it ground along the wall";
        std::printf("grind (%s): %d ticks touching, %d begins, %d ends, at x %.1f\n", neutral ? "neutral" : "default",
                    touching_ticks, ledger.begins, ledger.ends, w.state(car).position.x);
        EXPECT_GE(ledger.ends, 1);
        EXPECT_EQ(ledger.begins, ledger.ends);
        EXPECT_TRUE(ledger.touching.empty()) << "it left the wall: every begin has its end";
    }
}

TEST(ContactHits, AnImpactIsAHitWithItsClosingSpeedAndImpulse) {
    const IntoTheWallAndBack run(false);
    ASSERT_FALSE(run.hits.empty());
    EXPECT_LE(run.hits.size(), run.begins.size()) << "the first impact and the bounce's return, if it is fast";
    const ContactEvent& h = run.hits[0];
    EXPECT_EQ(h.tick, run.begins[0].tick);
    EXPECT_EQ(h.b, kWest);
    // Head on, at the 8 m/s it was sent at and a little the throttle added:
    // the begin's closing speed, seen the same way.
    EXPECT_GT(h.approach_speed_mps, 8.0);
    EXPECT_LT(h.approach_speed_mps, 9.0);
    EXPECT_NEAR(h.approach_speed_mps, run.begins[0].approach_speed_mps, 0.05);
    EXPECT_NEAR(h.normal.x, -1.0, 1e-3);
    EXPECT_GT(h.impulse_ns, 2200.0 * 6.0) << "it stopped a 2.2 t car from 8 m/s";
}

TEST(ContactHits, AKnockIntoAWallItTouchesIsAHitButNoBegin) {
    World w(box());
    auto def = bundled("buggy");
    const double front = 0.5 * (def->body.cg_to_front_axle_m - def->body.cg_to_rear_axle_m) + 0.5 * def->body.length_m;
    // 3 mm into the wall's skin, on purpose: a contact from the first step.
    const VehicleId car = w.addVehicle(def, Pose{{-50.0 + front - 0.003, 0.0}, physics::kPi}, World::Placement::Overlap);
    for (int i = 0; i < 30; ++i) w.step();
    w.applyImpulse(car, Vec2{-2200.0 * 3.0, 0.0});  // 3 m/s into the wall it rests on
    w.step();
    EXPECT_TRUE(w.contactBegins().empty());
    ASSERT_EQ(w.contactHits().size(), 1u);
    EXPECT_NEAR(w.contactHits()[0].approach_speed_mps, 3.0, 0.2);
    // Resting against it is not a hit.
    for (int i = 0; i < 30; ++i) {
        w.step();
        EXPECT_TRUE(w.contactHits().empty()) << "tick " << w.tick();
    }
}

TEST(ContactHits, TheThresholdIsTheConfigs) {
    WorldConfig c;
    c.hit_speed_mps = 9.0;
    World w(box(), c);
    const VehicleId car = w.addVehicle(test::manualBuggy(), Pose{{-40.0, 0.0}, physics::kPi});
    w.resetVehicle(car, Pose{{-40.0, 0.0}, physics::kPi}, Vec2{-8.0, 0.0});
    w.setInput(car, test::coast());  // in neutral: the engine does not push it back (drive_helpers.hpp)
    int hits = 0, begins = 0;
    for (int i = 0; i < 120; ++i) {
        w.step();
        hits += static_cast<int>(w.contactHits().size());
        begins += static_cast<int>(w.contactBegins().size());
    }
    EXPECT_EQ(begins, 1);
    EXPECT_EQ(hits, 0) << "8 m/s is under 9";
    c.hit_speed_mps = -1.0;
    EXPECT_THROW(World(box(), c), std::invalid_argument);
}

// ---- triggers ----

struct TriggerLog {
    std::vector<TriggerEvent> events;
    void take(const World& w) { events.insert(events.end(), w.triggerEvents().begin(), w.triggerEvents().end()); }
};

TEST(Triggers, EachCarEntersAndLeavesTheLevelsTrigger) {
    World w(box());
    ASSERT_EQ(w.triggers().size(), 1u);
    EXPECT_EQ(w.findTrigger("middle"), 0);
    EXPECT_EQ(w.findTrigger("pit"), -1);
    const VehicleId a = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    const VehicleId b = w.addVehicle(bundled("buggy"), w.spawnPose(1));
    w.resetVehicle(a, w.spawnPose(0), Vec2{10.0, 0.0});  // a rolls east through it at 10 m/s
    TriggerLog log;
    bool was_in = false;
    std::uint64_t entered = 0, left = 0;
    for (int i = 0; i < 360; ++i) {
        w.step();
        log.take(w);
        const bool in = w.inTrigger(a, 0);
        const double x = w.state(a).position.x;
        EXPECT_EQ(in, x >= -5.0 && x <= 5.0) << "x " << x;
        if (in && !was_in) entered = w.tick();
        if (!in && was_in) left = w.tick();
        was_in = in;
        EXPECT_FALSE(w.inTrigger(b, 0));
    }
    ASSERT_EQ(log.events.size(), 2u);
    EXPECT_EQ(log.events[0].kind, TriggerEvent::Kind::Enter);
    EXPECT_EQ(log.events[0].vehicle, a);
    EXPECT_EQ(log.events[0].trigger, 0);
    EXPECT_EQ(log.events[0].tick, entered);
    EXPECT_EQ(log.events[1].kind, TriggerEvent::Kind::Leave);
    EXPECT_EQ(log.events[1].tick, left);
    EXPECT_GT(left, entered);
}

TEST(Triggers, OneAddedInCodeReportsACarAlreadyInIt) {
    World w(box());
    const VehicleId a = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    LevelTrigger pit;
    pit.name = "pit";
    pit.shape.kind = ShapeKind::Circle;
    pit.shape.center = {-30.0, 0.0};
    pit.shape.radius = 4.0;
    EXPECT_EQ(w.addTrigger(pit), 1);
    w.step();
    ASSERT_EQ(w.triggerEvents().size(), 1u);
    EXPECT_EQ(w.triggerEvents()[0].trigger, 1);
    EXPECT_EQ(w.triggerEvents()[0].kind, TriggerEvent::Kind::Enter);
    EXPECT_TRUE(w.inTrigger(a, 1));
    EXPECT_THROW(w.addTrigger(pit), std::invalid_argument);  // the name is taken
    LevelTrigger bad = pit;
    bad.name = "flat";
    bad.shape.radius = 0.0;
    try {
        w.addTrigger(bad);
        ADD_FAILURE() << "a trigger of radius 0";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("/triggers/0/circle/radius"), std::string::npos) << e.what();
    }
    bad.name = "";
    bad.shape.radius = 1.0;
    EXPECT_THROW(w.addTrigger(bad), std::invalid_argument);
}

TEST(Triggers, ARollbackGivesTheSameEventsAsTheRunThatSaved) {
    World w(box());
    const VehicleId a = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    w.resetVehicle(a, w.spawnPose(0), Vec2{10.0, 0.0});
    for (int i = 0; i < 150; ++i) w.step();  // at x ≈ -5: about to enter
    const WorldSnapshot snap = w.saveState();
    LevelTrigger late;
    late.name = "late";
    late.shape.kind = ShapeKind::Rect;
    late.shape.center = {20.0, 0.0};
    late.shape.size = {4.0, 10.0};
    TriggerLog first, again;
    w.addTrigger(late);
    for (int i = 0; i < 200; ++i) {
        w.step();
        first.take(w);
    }
    w.restoreState(snap);
    EXPECT_EQ(w.triggers().size(), 1u) << "the trigger added after the save is gone";
    w.addTrigger(late);
    for (int i = 0; i < 200; ++i) {
        w.step();
        again.take(w);
    }
    ASSERT_EQ(first.events.size(), 4u) << "into and out of both";
    ASSERT_EQ(again.events.size(), first.events.size());
    for (std::size_t i = 0; i < first.events.size(); ++i) {
        EXPECT_EQ(again.events[i].tick, first.events[i].tick);
        EXPECT_EQ(again.events[i].trigger, first.events[i].trigger);
        EXPECT_EQ(again.events[i].kind, first.events[i].kind);
    }
}

TEST(Triggers, ALevelRefusesAnUnnamedOrTwiceNamedTrigger) {
    const std::string base = R"({"format": "traction-level", "version": 1, "name": "T",
      "spawns": [{"position": [0, 0]}], "triggers": [)";
    try {
        loadLevelText(base + R"({"name": "a", "rect": {"center": [0, 0], "size": [1, 1]}},
                                 {"name": "a", "circle": {"center": [5, 0], "radius": 1}}]})", "t.json");
        ADD_FAILURE() << "two triggers named a";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("/triggers/1/name"), std::string::npos) << e.what();
    }
    EXPECT_THROW(loadLevelText(base + R"({"rect": {"center": [0, 0], "size": [1, 1]}}]})", "t.json"), LoadError);
}

TEST(Triggers, ALevelsTriggersGoRoundItsWriter) {
    const LevelDef level = loadLevelText(kBox, "box.json");
    const LevelDef again = loadLevelText(saveLevelText(level), "again.json");
    EXPECT_EQ(again, level);
    ASSERT_EQ(again.triggers.size(), 1u);
    EXPECT_EQ(again.triggers[0].name, "middle");
}

// ---- collision filters ----

const CollisionFilter kGhost{kCategoryVehicle, static_cast<std::uint16_t>(kMaskAll & ~kCategoryVehicle)};

TEST(CollisionFilters, AGhostCarPassesThroughAnotherButNotThroughTheWall) {
    for (bool neutral : {false, true}) {
        SCOPED_TRACE(neutral ? "neutral saves" : "default");
        WorldConfig c;
        c.neutral_saves = neutral;
        World w(box(), c);
        const VehicleId parked = w.addVehicle(bundled("buggy"), Pose{{0.0, 0.0}, 0.0});
        const VehicleId ghost = w.addVehicle(bundled("buggy"), Pose{{-20.0, 0.0}, 0.0});
        w.setCollisionFilter(ghost, kGhost);
        EXPECT_EQ(w.collisionFilter({BodyKind::Vehicle, ghost}), kGhost);
        w.resetVehicle(ghost, Pose{{-20.0, 0.0}, 0.0}, Vec2{15.0, 0.0});
        std::vector<ContactEvent> seen;
        for (int i = 0; i < 360; ++i) {
            w.step();
            seen.insert(seen.end(), w.contactBegins().begin(), w.contactBegins().end());
        }
        EXPECT_NEAR(w.state(parked).position.x, 0.0, 1e-3) << "the parked car was not pushed";
        EXPECT_GT(w.state(ghost).position.x, 40.0) << "the ghost went on through";
        ASSERT_FALSE(seen.empty()) << "it met the east wall";
        for (const ContactEvent& e : seen) EXPECT_NE(e.b.kind, BodyKind::Vehicle);
        EXPECT_EQ(seen.front().b.kind, BodyKind::Wall);
        EXPECT_LT(w.state(ghost).position.x, 50.0) << "the wall held it";
    }
}

TEST(CollisionFilters, ASolidCarDoesNotPassThrough) {
    World w(box());
    const VehicleId parked = w.addVehicle(bundled("buggy"), Pose{{0.0, 0.0}, 0.0});
    const VehicleId other = w.addVehicle(bundled("buggy"), Pose{{-20.0, 0.0}, 0.0});
    w.resetVehicle(other, Pose{{-20.0, 0.0}, 0.0}, Vec2{15.0, 0.0});
    for (int i = 0; i < 120; ++i) w.step();
    EXPECT_GT(w.state(parked).position.x, 1.0) << "pushed";
    EXPECT_LT(w.state(other).position.x, w.state(parked).position.x);
}

TEST(CollisionFilters, AFilterIsStateAndAFilterOfNothingChangesNoHash) {
    World a(box()), b(box());
    const VehicleId ca = a.addVehicle(bundled("buggy"), a.spawnPose(0));
    const VehicleId cb = b.addVehicle(bundled("buggy"), b.spawnPose(0));
    b.setCollisionFilter(cb, {kCategoryVehicle, kMaskAll});  // the default: no call at all
    for (int i = 0; i < 30; ++i) a.step(), b.step();
    EXPECT_EQ(a.stateHash(), b.stateHash());
    const WorldSnapshot snap = a.saveState();
    a.setCollisionFilter(ca, kGhost);
    EXPECT_NE(a.stateHash(), b.stateHash()) << "a filter that differs is in the hash";
    a.restoreState(snap);
    EXPECT_EQ(a.collisionFilter({BodyKind::Vehicle, ca}), (CollisionFilter{kCategoryVehicle, kMaskAll}));
    EXPECT_THROW(a.setCollisionFilter(ca, {0, kMaskAll}), std::invalid_argument);
    EXPECT_THROW(a.setCollisionFilter(99, kGhost), std::out_of_range);
}

TEST(CollisionFilters, StaticsTakeTheirFiltersFromTheLevelAndTheAddingCall) {
    const std::string text = R"({"format": "traction-level", "version": 1, "name": "F",
      "walls": [{"points": [[10, -10], [10, 10]], "category": 8, "mask": 1}],
      "obstacles": [{"circle": {"center": [-10, 0], "radius": 1}},
                    {"circle": {"center": [-10, 5], "radius": 1}, "mass": 20, "mask": 4}],
      "spawns": [{"position": [0, 0]}]})";
    auto level = std::make_shared<const LevelDef>(loadLevelText(text, "f.json"));
    EXPECT_EQ(loadLevelText(saveLevelText(*level), "again.json"), *level);
    World w(level);
    EXPECT_EQ(w.collisionFilter({BodyKind::Wall, 0}), (CollisionFilter{8, 1}));
    EXPECT_EQ(w.collisionFilter({BodyKind::Obstacle, 0}), (CollisionFilter{kCategoryStatic, kMaskAll}));
    EXPECT_EQ(w.collisionFilter({BodyKind::Prop, 0}), (CollisionFilter{kCategoryProp, 4}));
    w.addStaticBox({0.0, 20.0}, {2.0, 2.0}, 0.0, {16, 2});
    EXPECT_EQ(w.collisionFilter({BodyKind::Obstacle, 2}), (CollisionFilter{16, 2}));
    EXPECT_EQ(w.addedStatics().back().filter, (CollisionFilter{16, 2}));
    EXPECT_THROW(w.collisionFilter({BodyKind::Wall, 1}), std::out_of_range);
    EXPECT_THROW(w.addWall({{0, 0}, {5, 0}}, false, {0, 1}), std::invalid_argument);
    // The wall touches only what is in category 1 and a car is not: a car
    // passes through it.
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{0.0, 0.0}, 0.0});
    w.resetVehicle(car, Pose{{0.0, 0.0}, 0.0}, Vec2{12.0, 0.0});
    for (int i = 0; i < 120; ++i) w.step();
    EXPECT_GT(w.state(car).position.x, 15.0);
}

TEST(Queries, RaysAndAreasReportWhatTheFilterAsksFor) {
    for (bool neutral : {false, true}) {
        SCOPED_TRACE(neutral ? "neutral saves" : "default");
        WorldConfig c;
        c.neutral_saves = neutral;
        World w(box(), c);
        const VehicleId a = w.addVehicle(bundled("buggy"), Pose{{0.0, 0.0}, 0.0});
        const VehicleId b = w.addVehicle(bundled("buggy"), Pose{{20.0, 0.0}, 0.0});
        w.step();
        // From inside car a, east: a itself, then b, then the east wall.
        const auto all = w.rayCast({0.0, 0.0}, {60.0, 0.0});
        ASSERT_TRUE(all);
        EXPECT_EQ(all->body, (BodyRef{BodyKind::Vehicle, b})) << "a ray from inside a box does not hit it";
        QueryFilter not_cars;
        not_cars.mask = kMaskAll & ~kCategoryVehicle;
        const auto wall = w.rayCast({0.0, 0.0}, {60.0, 0.0}, not_cars);
        ASSERT_TRUE(wall);
        EXPECT_EQ(wall->body.kind, BodyKind::Wall);
        EXPECT_NEAR(wall->point.x, 50.0, 1e-3);
        QueryFilter skip_b;
        skip_b.ignore = b;
        const auto past_b = w.rayCast({-10.0, 0.0}, {60.0, 0.0}, skip_b);
        ASSERT_TRUE(past_b);
        EXPECT_EQ(past_b->body, (BodyRef{BodyKind::Vehicle, a}));
        QueryFilter statics_only;
        statics_only.mask = kCategoryStatic;
        EXPECT_FALSE(w.rayCast({-10.0, 0.0}, {30.0, 0.0}, statics_only)) << "cars in the way, no wall";
        EXPECT_EQ(w.bodiesNear({10.0, 0.0}, 15.0).size(), 2u);
        EXPECT_TRUE(w.bodiesNear({10.0, 0.0}, 15.0, not_cars).empty());
        QueryFilter props;
        props.mask = kCategoryProp;
        const auto near_prop = w.bodiesIn(Aabb{{-50.0, -50.0}, {50.0, 50.0}}, props);
        ASSERT_EQ(near_prop.size(), 1u);
        EXPECT_EQ(near_prop[0], (BodyRef{BodyKind::Prop, 0}));
        // A ghost is still seen by a ray: its mask holds the query's category.
        w.setCollisionFilter(b, kGhost);
        EXPECT_EQ(w.rayCast({0.0, 0.0}, {60.0, 0.0})->body, (BodyRef{BodyKind::Vehicle, b}));
    }
}

// ---- user data ----

TEST(UserData, ACarsGoesWithItAndAWallsStaysWithTheWorld) {
    World w(box());
    const VehicleId car = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    const BodyRef me{BodyKind::Vehicle, car};
    EXPECT_EQ(w.userData(me), 0u);
    w.setUserData(me, 0xfeedu);
    w.setUserData(kWest, 7);
    w.setUserData({BodyKind::Prop, 0}, 9);
    const WorldSnapshot snap = w.saveState();
    EXPECT_EQ(w.userData(me), 0xfeedu);
    w.setUserData(me, 1);
    w.removeVehicle(car);
    EXPECT_THROW(w.userData(me), std::out_of_range);
    w.restoreState(snap);
    EXPECT_EQ(w.userData(me), 0xfeedu) << "the car came back with its number";
    EXPECT_EQ(w.userData(kWest), 7u);
    EXPECT_EQ(w.userData({BodyKind::Prop, 0}), 9u);
    w.addWall({{0.0, 0.0}, {5.0, 0.0}}, false);
    const BodyRef added{BodyKind::Wall, 1};
    w.setUserData(added, 3);
    w.restoreState(snap);
    EXPECT_THROW(w.userData(added), std::out_of_range) << "the wall went with the restore";
    w.addWall({{0.0, 0.0}, {5.0, 0.0}}, false);
    EXPECT_EQ(w.userData(added), 0u) << "and its number with it";
    EXPECT_THROW(w.setUserData({BodyKind::Obstacle, 0}, 1), std::out_of_range) << "the level's obstacle 0 is a prop";
}

}  // namespace
}  // namespace traction
