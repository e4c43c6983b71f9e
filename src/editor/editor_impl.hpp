#pragma once
// The editor's state and the pieces that share it (private to src/editor/):
// editor_app.cpp runs frames and events, editor_tools.cpp turns mouse and keys
// in the level view into edits, editor_view.cpp draws what is over the level
// (grid, selection, handles, drafts) and moves the camera, editor_panels.cpp
// builds the Dear ImGui panels, editor_script.cpp feeds scripted events,
// test_drive.cpp drives the level.
#include <SDL.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "imgui_frame.hpp"
#include "lap_trace.hpp"
#include "level_raster.hpp"
#include "test_drive.hpp"
#include "test_run.hpp"
#include "traction/editor/editor.hpp"
#include "traction/editor/level_checks.hpp"
#include "traction/editor/level_edits.hpp"
#include "traction/editor/level_objects.hpp"
#include "traction/editor/level_snap.hpp"
#include "traction/editor/level_tracks.hpp"
#include "traction/editor/level_transform.hpp"
#include "traction/speed_plan.hpp"
#include "traction/world.hpp"

namespace traction::editor {

// The panels round the level view, px (the menu bar is ImGui's own height).
constexpr int kMenuHeight = 19;
constexpr int kToolPanelWidth = 196;
constexpr int kSidePanelWidth = 340;
constexpr int kStatusHeight = 24;
/// How near another object's corner or edge a dragged point snaps to it, px.
constexpr double kObjectSnapPx = 8.0;

enum class Tool { Select, Polygon, Rect, Circle, Wall, Obstacle, Spawn, Checkpoint, DrivingLine, Track, Ruler, Scenery, Stamp };

struct ToolInfo {
    Tool tool;
    const char* name;   ///< script name and label
    SDL_Keycode key;    ///< shortcut
    const char* hint;   ///< status-line help
};
const std::vector<ToolInfo>& toolTable();
const ToolInfo& toolInfo(Tool tool);

enum class DragKind { None, Pan, Move, Handle, Box, Shape, Spawn, Checkpoint, Ruler, Scenery };

struct Drag {
    DragKind kind = DragKind::None;
    Uint8 button = SDL_BUTTON_LEFT;
    int start_x = 0, start_y = 0;  ///< px
    Vec2 start_world;              ///< m (snapped where the tool snaps)
    Vec2 world;                    ///< m, the mouse now (unsnapped)
    render::View start_view;       ///< pan: the view when it began
    Handle handle;                 ///< Handle: the one being dragged
    bool additive = false;         ///< Box: shift held, add to the selection
    bool inserting = false;        ///< Handle: a corner inserted on an edge by this drag
    bool pick_next = false;        ///< Move: a click again on the selection, where the last was
    /// Move: pressed on the selection under another object; let go without a
    /// drag, the click picks that one (the top object there).
    std::optional<ObjectRef> click_picks;
};

/// Questions that stop the editor until answered.
enum class Modal { None, Open, SaveAs, SaveReplay, Unsaved, Message };
/// What to do once unsaved changes are dealt with.
enum class AfterUnsaved { None, Quit, New, Open };

struct Editor::Impl {
    Impl(EditorDocument d, EditorOptions o);
    ~Impl();

    EditorDocument doc;
    EditorOptions opt;

    // ---- SDL, ImGui, pictures ----------------------------------------------
    SDL_Window* window = nullptr;
    bool sdl_started = false;
    std::unique_ptr<render::Canvas> frame;  ///< the whole window's picture
    std::unique_ptr<ImguiFrame> gui;
    std::unique_ptr<LevelRaster> raster;
    /// The background picture as loaded (editor_view.cpp): the file it came
    /// from (resolved), its texture in the frame's renderer, its size, px;
    /// or why it could not be read.
    struct BackgroundPicture {
        std::string path;
        SDL_Texture* texture = nullptr;
        int width = 0, height = 0;
        std::string error;
    } background;
    render::View view;
    bool view_set = false;
    LevelDef display;  ///< the level minus hidden regions: what the raster draws
    std::uint64_t display_revision = ~std::uint64_t{0};
    std::uint64_t frames = 0;
    Uint64 last_counter = 0;  ///< SDL performance counter at the last frame
    double frame_ms = 0.0;    ///< what the last frame took, events to present, ms
    bool show_frame_time = false;  ///< the status bar shows frame_ms (View menu)

    // ---- tools ---------------------------------------------------------------
    Tool tool = Tool::Select;
    int paint_surface = 0;           ///< index into the level's surfaces
    bool obstacle_rect = false;      ///< the obstacle tool draws rects (else circles)
    SceneryKind scenery_kind = SceneryKind::Tree;  ///< what the scenery tool places
    double scenery_scale = 1.0;      ///< × the kind's footprint, for new pieces
    std::string piece_name;          ///< the Object tab's name for Save piece
    std::string stamp_piece;         ///< the piece the stamp tool places
    std::vector<std::string> piece_names;  ///< the pieces folder's, as last listed
    bool obstacle_dynamic = false;   ///< … of this mass (else static)
    double obstacle_mass = 30.0;     ///< kg
    double track_width = 14.0;       ///< m: the track tool's width at each new point
    TrackSpec track_options;         ///< the track tool's margin and counts (its controls unused)
    double grid = 1.0;               ///< m
    bool snap = true;
    bool object_snap = false;        ///< Shift+G: points and moves snap to other objects' corners and edges
    std::optional<ObjectSnap> last_snap;  ///< what the drag snapped to this frame, for the status line and the view
    bool show_grid = true;
    std::vector<ObjectRef> selection;
    int last_pick_x = -1000000, last_pick_y = -1000000;  ///< where the select tool last picked, px
    static constexpr int kPickAgainPx = 3;  ///< a click this near the last picks the next object down
    int selected_vertex = -1;        ///< a corner of selection[0], for Delete
    std::vector<Vec2> draft;         ///< corners of a polygon, wall or line being drawn
    std::optional<std::pair<Vec2, Vec2>> ruler;  ///< the ruler's last measure, m (until another tool)
    Drag drag;
    int mouse_x = -1, mouse_y = -1;  ///< px, −1 outside
    bool space_held = false;
    Uint16 mods = 0;                 ///< the keyboard modifiers of the last key event

    // ---- dialogs and messages ----------------------------------------------
    Modal modal = Modal::None;
    bool modal_opened = false;
    AfterUnsaved after_unsaved = AfterUnsaved::None;
    std::string path_input;
    std::string open_next;  ///< the Open dialog's path when a recent file was picked
    std::vector<std::string> recent;  ///< files opened or saved in this session, the latest first (8 at most)
    std::string modal_text;
    std::vector<std::string> messages;
    std::string status;              ///< the latest message, shown in the status bar
    bool quit = false;               ///< the loop ends
    std::string new_surface_name;
    int panel_tab_request = -1;      ///< a tab to bring forward next frame

    // ---- test drive ---------------------------------------------------------
    std::unique_ptr<TestDrive> drive;
    std::shared_ptr<const ReplayDef> last_drive;  ///< the last test drive, to save as a replay
    std::shared_ptr<const LevelDef> last_drive_level;
    std::string last_drive_vehicle;
    std::vector<std::string> vehicle_choices;
    std::unique_ptr<LapTrace> lap;  ///< the last F6 lap or F7 winner, drawn on the map until X
    std::unique_ptr<TestRun> test_run;  ///< the F6 or F7 run going on its worker, or null
    std::string test_run_what;          ///< "AI race of 64 buggy, 5 lap(s)"
    RaceFrames race_frames;             ///< the run's cars so far (drawn where they are now), kept to watch
    bool watching = false;              ///< F8: the last run played on the map
    double watch_s = 0.0;               ///< race time shown, s
    int watch_speed = 4;                ///< ×1, ×2, ×4 or ×8
    std::uint64_t test_run_revision = 0;  ///< the document's revision the run was started on

    // ---- the designer's checks (level_checks.hpp) ------------------------------
    std::vector<DesignWarning> design_warnings;  ///< the live ones, of design_revision
    std::uint64_t design_revision = ~std::uint64_t{0};
    std::vector<DesignWarning> run_warnings;     ///< the last run's (racing line, race grid), of run_revision
    std::uint64_t run_revision = ~std::uint64_t{0};
    /// The live checks and the last run's, for the level as it is now (the
    /// live ones wait for a drag to end).
    std::vector<DesignWarning> checks();

    // ---- editor_app.cpp -----------------------------------------------------
    bool start(std::string& error);
    void runFrame();
    void handleEvent(const SDL_Event& e);
    void say(const std::string& message);
    void updateTitle();
    void present();
    const LevelDef& displayLevel();

    // ---- editor_view.cpp ----------------------------------------------------
    /// The part of the window the level shows in, between the panels, px.
    render::RectI viewport() const;
    void fitLevel();
    void zoomAt(double factor, int px, int py);
    void panBy(int dx, int dy);
    void centreOn(Vec2 world);
    Vec2 toWorld(int px, int py) const;
    Vec2 snapped(Vec2 p) const;
    /// `p` snapped to another object's corner or edge when object snap is on
    /// and one is within a few pixels (not to `exclude`), else to the grid.
    Vec2 snappedToObjects(Vec2 p, const std::vector<ObjectRef>& exclude = {});
    /// The objects a move or handle drag of `objects` must not snap to:
    /// them and, for a track's part, the whole track's.
    std::vector<ObjectRef> withTracks(const std::vector<ObjectRef>& objects) const;
    double pickTolerance() const;  ///< m: a few pixels at this zoom
    double knobDistance() const;   ///< m
    void drawLevelView();
    void drawBackground();  ///< the level's background picture over the level, at its opacity
    void dropBackground();  ///< frees its texture
    void drawOverlays();
    /// Arrows along the driving line and across each checkpoint, the way round.
    void drawDirections();
    std::string cursorReport() const;

    // ---- editor_tools.cpp ---------------------------------------------------
    void setTool(Tool t);
    void mouseDown(Uint8 button, int x, int y, int clicks);
    void mouseMove(int x, int y);
    void mouseUp(Uint8 button, int x, int y);
    void wheel(int dy, int x, int y);
    bool shortcut(const SDL_Keysym& key);
    void finishDraft();
    void cancelDraft();
    void select(std::vector<ObjectRef> objects);
    /// Alt+click and N: selects the object under (x, y) after the selected one (top first, round again).
    void pickNextAt(int x, int y);
    void pruneSelection();
    /// Whether two refs are one object to select and move: the same, or parts of one track.
    bool sameObject(ObjectRef a, ObjectRef b) const;
    /// Whether the object is selected (a track's part: when any part of its track is).
    bool inSelection(ObjectRef ref) const;
    std::optional<Handle> handleAt(int x, int y) const;
    void deleteSelection();
    void duplicateSelection();
    /// Ctrl+C, Ctrl+X, Ctrl+V: the selection through the system clipboard, as level JSON.
    void copySelection(bool cut);
    void paste();
    void nudge(Vec2 d);
    void rotateSelection(double deg);
    void scaleSelection(double factor);
    void mirrorSelection(bool up_down);
    /// One undo step `what`: the selection mapped by map(its pivot).
    void transformSelection(const std::string& what, const std::function<PlaneMap(Vec2)>& map);
    void alignSelection(AlignTo to, const std::string& what);
    void distributeSelection(bool up);
    void moveLayer(int delta, bool to_end);
    void undo();
    void redo();

    // ---- editor_panels.cpp ----------------------------------------------------
    void buildUi();
    void menuBar();
    void toolPanel();
    void sidePanel();
    void objectPanel();
    void logPanel();  ///< every message, oldest first, wrapped
    void trackFields(int id);  ///< the Object tab's part for an object a track made
    void layersPanel();
    void surfacesPanel();
    void levelPanel();
    void backgroundFields();  ///< the Level tab's background image
    void targetTimeFields();  ///< the Level tab's target (medal) times
    void pieceFields();       ///< the Object tab's Save piece
    void checkPanel();
    void statusBar();
    void modals();
    void requestSaveAs();
    void saveDocument();
    void askUnsaved(AfterUnsaved then);
    void doAfterUnsaved();
    void openFile(const std::string& path);
    void remember(const std::string& path);  ///< puts a file at the head of `recent`
    void newDocument();
    bool button(const char* label);
    bool smallButton(const char* label);
    bool checkbox(const char* label, bool* value);
    /// A text field bound to the level: live while typed, one undo step.
    void textField(const char* label, const std::string& value,
                   const std::function<void(LevelDef&, const std::string&)>& apply);
    /// A number field bound to the level: live while typed, one undo step.
    void numberField(const char* label, double value, const std::function<void(LevelDef&, double)>& apply,
                     const char* format = "%.3f");
    void pointField(const char* label, Vec2 value, const std::function<void(LevelDef&, Vec2)>& apply);

    // ---- test_drive.cpp -------------------------------------------------------
    void startDrive();
    void stopDrive();
    void runAutopilot();
    void runAIRace();
    /// Says which of the objects under the cursor a click picked.
    void sayPicked(ObjectRef picked, const std::vector<ObjectRef>& under);
    /// F6 (`lap_only`) and F7: starts the run on its worker (test_run.hpp),
    /// or says why not (a run going, problems, a vehicle that does not load).
    bool startRun(bool lap_only);
    /// Esc while a run goes: asks its worker to stop.
    void cancelRun();
    /// Each frame: takes the run's new frames; once done, its summary and its lap on the map.
    void pollRun();
    /// editor_view.cpp: the run's cars at race time `t` (s; past the frames: where the run has them now).
    void drawRun(double t);
    /// F8: plays the last run's cars on the map from the start, or stops.
    void toggleWatch();
    /// The level's target times from the lap `traction laptime` predicts for
    /// the test-drive vehicle (one undo step), or says why not.
    bool setTargetTimes();
    /// The pieces folder (EditorOptions::pieces_dir, else "pieces" beside the level).
    std::string piecesDir() const;
    /// Lists the pieces folder's NAME.json files into piece_names, sorted.
    void listPieces();
    /// Writes the selection as pieces/NAME.json (atomically), or says why not.
    bool savePiece(const std::string& name);
    /// Places stamp_piece with its middle at `at`, one undo step, selecting it.
    void placePiece(Vec2 at);
    void saveDriveReplay(const std::string& path);
    void showLap(LapTrace trace, const RaceCourse& course, const std::string& what);
    void drawLap();  ///< editor_view.cpp: the lap over the level
};

/// Snapping: to the grid, or else to the centimetre (files stay readable).
Vec2 snapPoint(Vec2 p, double grid, bool snap);

}  // namespace traction::editor
