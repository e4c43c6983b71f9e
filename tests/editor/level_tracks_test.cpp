// The track tool's link kept in notes, read from whatever a file holds: a
// note that is not what the editor writes is ignored, never a crash, and the
// objects it names stay as they are.
#include <gtest/gtest.h>

#include "traction/editor/level_edits.hpp"
#include "traction/editor/level_tracks.hpp"

using namespace traction;
using namespace traction::editor;

namespace {
LevelDef tagged(const std::string& top_note, const std::string& object_note) {
    LevelDef l = newLevel("hostile");
    if (!top_note.empty()) l.notes.push_back({"_editor", top_note});
    l.walls[0].notes.push_back({"_editor", object_note});
    return l;
}
}  // namespace

TEST(LevelTracks, NotesThatAreNotTheEditorsAreIgnored) {
    const char* tops[] = {
        "", "\"a string\"", "[1, 2]", "{\"tracks\": 3}", "{\"tracks\": [3, \"x\", null]}",
        "{\"tracks\": [{\"id\": -1, \"points\": []}]}",
        "{\"tracks\": [{\"id\": 1, \"points\": [[0, 0]]}]}",
        "{\"tracks\": [{\"id\": 1, \"points\": [[0, 0, 0], [1, 1, 1], [2, 0, 1]]}]}",   // a width below 1 m
        "{\"tracks\": [{\"id\": 1, \"points\": [[1e9, 0, 10], [1, 1, 10], [2, 0, 10]]}]}",  // beyond the world
        "not json at all {",
    };
    for (const char* top : tops) {
        LevelDef l = tagged(top, "{\"track\": 1}");
        const LevelDef before = l;
        EXPECT_TRUE(levelTracks(l).empty()) << top;
        EXPECT_EQ(madeBy(l, {ObjectKind::Wall, 0}), 0) << top;
        // The wall's own handles, and a move moves just it.
        EXPECT_FALSE(handlesOf(l, {ObjectKind::Wall, 0}, 1.0).empty()) << top;
        translate(l, {{ObjectKind::Wall, 0}}, {1, 0});
        EXPECT_EQ(l.walls[0].points[0], (Vec2{1, 0})) << top;
        erase(l, {{ObjectKind::Wall, 0}});
        EXPECT_TRUE(l.walls.empty()) << top;
        EXPECT_EQ(l.spawns, before.spawns);
    }
}

TEST(LevelTracks, ATrackWhoseCentrelineCannotBeBuiltKeepsItsObjects) {
    LevelDef l = newLevel("t");
    LevelTrack t;
    t.spec.controls = {{{40, 30}, 14}, {{160, 30}, 14}, {{160, 90}, 14}, {{40, 90}, 14}};
    std::string report;
    const int id = addTrack(l, t, report);
    ASSERT_GT(id, 0) << report;
    ASSERT_EQ(l.walls.size(), 2u) << "the level's square round it goes: " << report;
    const LevelDef made = l;
    // Three points in one place: no track; the definition is kept, the parts stay.
    LevelTrack bad = *findTrack(l, id);
    bad.spec.controls = {{{5, 5}, 14}, {{5, 5}, 14}, {{5, 5}, 14}};
    std::string why;
    EXPECT_FALSE(setTrack(l, bad, &why));
    EXPECT_NE(why, "");
    EXPECT_EQ(l.walls, made.walls);
    EXPECT_EQ(l.regions, made.regions);
    // A control point is not deleted below three.
    EXPECT_FALSE(deleteTrackPoint(l, id, 0));
    // Deleting one part deletes the track, definition and all.
    erase(l, {{ObjectKind::Checkpoint, 2}});
    EXPECT_TRUE(levelTracks(l).empty());
    EXPECT_EQ(l.walls.size() + l.regions.size() + l.checkpoints.size() + l.spawns.size(), 0u)
        << l.walls.size() << " " << l.regions.size() << " " << l.checkpoints.size() << " " << l.spawns.size();
    EXPECT_TRUE(l.driving_line.points.empty());
}
