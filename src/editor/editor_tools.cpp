// The tools in the level view: what a press, a drag, a release, the wheel and
// the keys do. Every change goes through the document (an edit, or a gesture
// for a drag), so it is undoable and checked.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "editor_impl.hpp"
#include "traction/editor/level_transform.hpp"
#include "traction/editor/level_clipboard.hpp"
#include "traction/editor/level_measure.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"

namespace traction::editor {

namespace {

// A press and release closer than this (px) is a click, not a drag.
constexpr int kClickSlop = 3;
// Clicking within this of a draft's first corner closes it, px.
constexpr double kCloseRadius = 8.0;
// Handles are grabbed within this, px.
constexpr double kHandleRadius = 7.0;

bool shift(Uint16 m) { return (m & KMOD_SHIFT) != 0; }
bool ctrl(Uint16 m) { return (m & (KMOD_CTRL | KMOD_GUI)) != 0; }

LevelShape rectBetween(Vec2 a, Vec2 b) {
    LevelShape s;
    s.kind = ShapeKind::Rect;
    s.center = (a + b) * 0.5;
    s.size = {std::fabs(b.x - a.x), std::fabs(b.y - a.y)};
    return s;
}

LevelShape circleAround(Vec2 c, Vec2 rim) {
    LevelShape s;
    s.kind = ShapeKind::Circle;
    s.center = c;
    s.radius = std::round((rim - c).length() * 100.0) / 100.0;
    return s;
}

}  // namespace

const std::vector<ToolInfo>& toolTable() {
    static const std::vector<ToolInfo> tools = {
        {Tool::Select, "select", SDLK_v, "click, shift-click or drag a box to select; drag to move; drag handles to reshape"},
        {Tool::Polygon, "polygon", SDLK_p, "click corners; click the first corner or press Enter to close; Backspace undoes a corner"},
        {Tool::Rect, "rect", SDLK_r, "drag from corner to corner"},
        {Tool::Circle, "circle", SDLK_c, "drag from the centre to the rim"},
        {Tool::Wall, "wall", SDLK_w, "click points; Enter ends an open wall, clicking the first point closes a loop"},
        {Tool::Obstacle, "obstacle", SDLK_o, "drag a circle (or a rect, in the tool options); static or dynamic"},
        {Tool::Spawn, "spawn", SDLK_s, "click to place, drag to set the heading"},
        {Tool::Checkpoint, "checkpoint", SDLK_k, "drag across the track from one wall to the other; the last one is the finish"},
        {Tool::DrivingLine, "line", SDLK_l, "click the driving line's corners in driving order; Enter or the first corner closes it"},
        {Tool::Ruler, "ruler", SDLK_m, "drag to measure a distance and its heading; the status bar gives the track's width under the mouse"},
        {Tool::Scenery, "scenery", SDLK_e, "click to place the tool options' piece (a tree, a stand, tyres, a building), drag to turn it; it never collides"},
        {Tool::Stamp, "stamp", SDLK_i, "click to place the chosen saved piece there (its middle at the click); Save piece in the Object tab makes one"},
        {Tool::Track, "track", SDLK_t, "click the centreline's points in driving order, the first at the finish; Enter or the first point makes the track"},
    };
    return tools;
}

const ToolInfo& toolInfo(Tool t) {
    for (const ToolInfo& i : toolTable())
        if (i.tool == t) return i;
    return toolTable().front();
}

void Editor::Impl::setTool(Tool t) {
    if (t != tool) {
        cancelDraft();
        ruler.reset();
    }
    tool = t;
    if (t == Tool::Stamp) listPieces();
    say(std::string(toolInfo(t).name) + ": " + toolInfo(t).hint);
}

std::string Editor::Impl::piecesDir() const {
    if (!opt.pieces_dir.empty()) return opt.pieces_dir;
    const std::filesystem::path level_file(doc.path());
    return (doc.path().empty() ? std::filesystem::path("pieces") : level_file.parent_path() / "pieces").string();
}

void Editor::Impl::listPieces() {
    piece_names.clear();
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(piecesDir(), ec)) {
        const std::filesystem::path p = e.path();
        if (p.extension() == ".json" && isPieceName(p.stem().string()) && e.is_regular_file(ec)) piece_names.push_back(p.stem().string());
        if (piece_names.size() >= 1000) break;  // a folder of everything: the first thousand
    }
    std::sort(piece_names.begin(), piece_names.end());
    if (std::find(piece_names.begin(), piece_names.end(), stamp_piece) == piece_names.end())
        stamp_piece = piece_names.empty() ? std::string() : piece_names.front();
}

bool Editor::Impl::savePiece(const std::string& name) {
    if (selection.empty()) {
        say("save piece: select what the piece holds first");
        return false;
    }
    if (!isPieceName(name)) {
        say("save piece: a piece's name is 1 to 64 letters, digits, _ and - (got \"" + name + "\")");
        return false;
    }
    const std::filesystem::path dir(piecesDir());
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        say("save piece: " + dir.string() + ": cannot make the folder: " + ec.message());
        return false;
    }
    const std::string path = (dir / (name + ".json")).string();
    std::string error;
    if (!writeFileAtomically(path, clipboardText(copyObjects(doc.level(), selection)), error)) {
        say("save piece: " + error);
        return false;
    }
    listPieces();
    stamp_piece = name;
    say("saved piece " + name + " (" + std::to_string(selection.size()) + " object(s)) to " + path +
        "; the stamp tool (I) places it");
    return true;
}

void Editor::Impl::placePiece(Vec2 at) {
    if (stamp_piece.empty()) {
        say("stamp: no piece in " + piecesDir() + " (select objects, then Save piece in the Object tab)");
        return;
    }
    const std::string path = (std::filesystem::path(piecesDir()) / (stamp_piece + ".json")).string();
    LevelDef piece;
    try {
        piece = parseLevelFile(path);
    } catch (const std::exception& e) {  // LoadError: gone, not JSON, not a level's structure
        say(std::string("stamp: ") + e.what());
        return;
    }
    std::vector<ObjectRef> added;
    std::string note;
    doc.edit("stamp " + stamp_piece, [&](LevelDef& l) { added = stampPiece(l, piece, at, &note); });
    select(added);
    char where[64];
    std::snprintf(where, sizeof where, " at (%.2f, %.2f)", at.x, at.y);
    say("placed piece " + stamp_piece + " (" + std::to_string(added.size()) + " object(s))" + where +
        (note.empty() ? "" : "; " + note));
}

void Editor::Impl::select(std::vector<ObjectRef> objects) {
    std::sort(objects.begin(), objects.end());
    objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
    if (objects != selection) selected_vertex = -1;
    selection = std::move(objects);
}

bool Editor::Impl::sameObject(ObjectRef a, ObjectRef b) const {
    if (a == b) return true;
    const int id = madeBy(doc.level(), a);
    return id != 0 && id == madeBy(doc.level(), b);
}

bool Editor::Impl::inSelection(ObjectRef ref) const {
    return std::any_of(selection.begin(), selection.end(), [&](const ObjectRef& s) { return sameObject(s, ref); });
}

void Editor::Impl::pruneSelection() {
    const LevelDef& level = doc.level();
    selection.erase(std::remove_if(selection.begin(), selection.end(), [&](const ObjectRef& r) { return !exists(level, r); }),
                    selection.end());
    if (selection.empty()) selected_vertex = -1;
}

std::optional<Handle> Editor::Impl::handleAt(int x, int y) const {
    if (selection.size() > 16) return std::nullopt;
    std::optional<Handle> best;
    double best_d = kHandleRadius;
    for (const ObjectRef& ref : selection)
        for (const Handle& h : handlesOf(doc.level(), ref, knobDistance())) {
            const render::PointF p = view.toScreen(h.position);
            const double d = std::hypot(static_cast<double>(p.x) - x, static_cast<double>(p.y) - y);
            // Corners win over edge middles at the same distance.
            const double bias = h.kind == HandleKind::EdgeMiddle || h.kind == HandleKind::TrackInsert ? 0.5 : 0.0;
            if (d + bias < best_d) {
                best_d = d + bias;
                best = h;
            }
        }
    return best;
}

void Editor::Impl::cancelDraft() { draft.clear(); }

void Editor::Impl::finishDraft() {
    const std::size_t n = draft.size();
    switch (tool) {
        case Tool::Polygon:
            if (n >= 3) {
                LevelRegion r;
                r.surface = paint_surface;
                r.shape.kind = ShapeKind::Polygon;
                r.shape.points = draft;
                doc.edit("add polygon region", [&](LevelDef& l) { l.regions.push_back(r); });
                select({{ObjectKind::Region, static_cast<int>(doc.level().regions.size()) - 1}});
            }
            break;
        case Tool::Wall:
            if (n >= 2) {
                LevelWall w;
                w.points = draft;
                doc.edit("add wall", [&](LevelDef& l) { l.walls.push_back(w); });
                select({{ObjectKind::Wall, static_cast<int>(doc.level().walls.size()) - 1}});
            }
            break;
        case Tool::DrivingLine:
            if (n >= 3) {
                doc.edit("draw driving line", [&](LevelDef& l) {
                    const double radius = l.driving_line.corner_radius > 0.0 ? l.driving_line.corner_radius : 10.0;
                    l.driving_line.points = draft;
                    l.driving_line.corner_radius = radius;
                });
                select({{ObjectKind::DrivingLine, 0}});
            }
            break;
        case Tool::Track:
            if (n >= 3) {
                LevelTrack t;
                t.spec = track_options;
                t.spec.controls.clear();
                for (Vec2 p : draft) t.spec.controls.push_back({p, track_width});
                t.surface = doc.level().surfaces[static_cast<std::size_t>(paint_surface)].name;
                std::string report;
                int id = 0;
                doc.edit("add track", [&](LevelDef& l) { id = addTrack(l, t, report); });
                say(report);
                if (id) {
                    const std::vector<ObjectRef> made = trackObjects(doc.level(), id);
                    if (!made.empty()) select({made.front()});
                }
            }
            break;
        default: break;
    }
    draft.clear();
}

void Editor::Impl::mouseDown(Uint8 button, int x, int y, int /*clicks*/) {
    const Vec2 w = toWorld(x, y);
    drag = Drag{};
    drag.button = button;
    drag.start_x = x;
    drag.start_y = y;
    drag.world = w;
    drag.start_view = view;
    if (button == SDL_BUTTON_MIDDLE || (button == SDL_BUTTON_LEFT && space_held)) {
        drag.kind = DragKind::Pan;
        return;
    }
    if (button == SDL_BUTTON_RIGHT) {
        // A right click on a corner deletes it; anywhere else ends a draft.
        if (auto h = handleAt(x, y); h && h->kind == HandleKind::TrackPoint) {
            const Handle hv = *h;
            bool ok = true;
            doc.edit("delete track point", [&](LevelDef& l) { ok = deleteTrackPoint(l, madeBy(l, hv.object), hv.index); });
            if (!ok) say("a track needs at least 3 points");
        } else if (h && h->kind == HandleKind::Vertex) {
            const Handle hv = *h;
            bool ok = true;
            doc.edit("delete corner", [&](LevelDef& l) { ok = deleteVertex(l, hv.object, hv.index); });
            if (!ok) say("a " + std::string(kindLabel(hv.object.kind)) + " needs the corners it has");
            selected_vertex = -1;
        } else if (!draft.empty()) {
            finishDraft();
        }
        return;
    }
    if (button != SDL_BUTTON_LEFT) return;
    const Vec2 s = tool == Tool::Select ? snapped(w) : snappedToObjects(w);
    drag.start_world = s;

    switch (tool) {
        case Tool::Select: {
            if (auto h = handleAt(x, y)) {
                drag.kind = DragKind::Handle;
                drag.handle = *h;
                if (h->kind == HandleKind::TrackInsert) {
                    // Dragging a stretch's middle adds a control point there.
                    drag.handle.kind = HandleKind::TrackPoint;
                    drag.handle.index = h->index + 1;
                    drag.inserting = true;
                    doc.beginGesture("add track point");
                    const Handle edge = *h;
                    doc.updateGesture([&](LevelDef& l) { insertTrackPoint(l, madeBy(l, edge.object), edge.index, snapped(edge.position)); });
                } else if (h->kind == HandleKind::EdgeMiddle) {
                    // Dragging an edge's middle makes a new corner there.
                    drag.handle.kind = HandleKind::Vertex;
                    drag.handle.index = h->index + 1;
                    drag.inserting = true;
                    doc.beginGesture("insert corner");
                    const Handle edge = *h;
                    doc.updateGesture([&](LevelDef& l) { insertVertex(l, edge.object, edge.index, snapped(edge.position)); });
                } else {
                    doc.beginGesture(h->kind == HandleKind::Vertex       ? "move corner"
                                     : h->kind == HandleKind::TrackPoint ? "move track point"
                                     : h->kind == HandleKind::TrackWidth ? "set track width"
                                                                         : "reshape");
                }
                if (drag.handle.kind == HandleKind::Vertex) {
                    select({drag.handle.object});
                    selected_vertex = drag.handle.index;
                }
                return;
            }
            // The top object here. Pressed again where the last press was,
            // on the one it picked: that one still (a drag from there moves
            // it, whatever lies over it), and the next object down when the
            // button comes up without a drag (issue 23: the driving line lay
            // over a mud patch, which no click reached).
            const std::vector<ObjectRef> under = objectsAt(doc.level(), w, pickTolerance());
            if ((mods & KMOD_ALT) != 0) {  // Alt+click: the next object down here, wherever the last click was
                pickNextAt(x, y);
                return;
            }
            std::optional<ObjectRef> hit;
            if (!under.empty()) hit = under.front();
            const bool same_place = std::abs(x - last_pick_x) <= kPickAgainPx && std::abs(y - last_pick_y) <= kPickAgainPx;
            bool again = false;
            if (same_place && selection.size() == 1 && !shift(mods) &&
                std::find(under.begin(), under.end(), selection.front()) != under.end()) {
                hit = selection.front();
                again = under.size() > 1;
            }
            last_pick_x = x;
            last_pick_y = y;
            // A press on anything of the selection (a track's parts count as
            // one) moves the selection, whatever lies over it there: a drag
            // from a wall inside a selected rect moves the rect, not the
            // wall's track (issue 35). Let go without a drag, it picks the top
            // object as any click does.
            if (hit && !again && !shift(mods) && !inSelection(*hit))
                for (const ObjectRef& u : under)
                    if (inSelection(u)) {
                        drag.click_picks = *hit;
                        hit = u;
                        break;
                    }
            if (hit && !again && !drag.click_picks && under.size() > 1 && !shift(mods)) sayPicked(*hit, under);
            if (!hit) {
                drag.kind = DragKind::Box;
                drag.additive = shift(mods);
                if (!drag.additive) select({});
                return;
            }
            const bool selected = inSelection(*hit);
            if (shift(mods)) {
                std::vector<ObjectRef> s2 = selection;
                if (selected) s2.erase(std::remove_if(s2.begin(), s2.end(), [&](const ObjectRef& r) { return sameObject(r, *hit); }), s2.end());
                else s2.push_back(*hit);
                select(s2);
                return;
            }
            if (!selected) select({*hit});
            drag.kind = DragKind::Move;
            drag.pick_next = again;
            doc.beginGesture(selection.size() == 1 ? std::string("move ") + kindLabel(hit->kind) : "move");
            return;
        }
        case Tool::Polygon:
        case Tool::Wall:
        case Tool::DrivingLine:
        case Tool::Track: {
            const std::size_t need = tool == Tool::Wall ? 2 : 3;
            if (draft.size() >= need) {
                const render::PointF f = view.toScreen(draft.front());
                if (std::hypot(static_cast<double>(f.x) - x, static_cast<double>(f.y) - y) <= kCloseRadius) {
                    if (tool == Tool::Wall) {
                        LevelWall wall;
                        wall.points = draft;
                        wall.loop = true;
                        doc.edit("add wall loop", [&](LevelDef& l) { l.walls.push_back(wall); });
                        select({{ObjectKind::Wall, static_cast<int>(doc.level().walls.size()) - 1}});
                        draft.clear();
                    } else {
                        finishDraft();
                    }
                    return;
                }
            }
            if (draft.empty() || !(draft.back() == s)) draft.push_back(s);
            return;
        }
        case Tool::Rect:
        case Tool::Circle:
        case Tool::Obstacle:
            drag.kind = DragKind::Shape;
            doc.beginGesture(tool == Tool::Obstacle ? "add obstacle" : tool == Tool::Rect ? "add rect region" : "add circle region");
            return;
        case Tool::Spawn:
            drag.kind = DragKind::Spawn;
            doc.beginGesture("add spawn");
            mouseMove(x, y);
            return;
        case Tool::Checkpoint:
            drag.kind = DragKind::Checkpoint;
            doc.beginGesture("add checkpoint");
            return;
        case Tool::Stamp:
            placePiece(s);
            return;
        case Tool::Scenery:
            drag.kind = DragKind::Scenery;
            doc.beginGesture(std::string("add ") + sceneryKindDef(scenery_kind).name);
            mouseMove(x, y);
            return;
        case Tool::Ruler:  // measures only: no edit
            drag.kind = DragKind::Ruler;
            ruler = std::make_pair(s, s);
            return;
    }
}

void Editor::Impl::mouseMove(int x, int y) {
    if (drag.kind == DragKind::None) return;
    const Vec2 w = toWorld(x, y);
    drag.world = w;
    // A handle snaps to other objects (not its own), a drawn shape's point to
    // any (the level as the drag began holds no part of the new shape).
    // Knobs that turn, size or point (a rect's turn, a spawn's heading, a
    // slope, a track's width, a piece of scenery's) do not snap to objects.
    const HandleKind hk = drag.handle.kind;
    const bool point_handle = hk == HandleKind::Vertex || hk == HandleKind::RectCorner || hk == HandleKind::CheckpointEnd ||
                              hk == HandleKind::TrackPoint || hk == HandleKind::CircleRim;
    const bool point_drag = (drag.kind == DragKind::Handle && point_handle) || drag.kind == DragKind::Shape ||
                            drag.kind == DragKind::Checkpoint || drag.kind == DragKind::Ruler;
    const Vec2 s = point_drag ? snappedToObjects(w, drag.kind == DragKind::Handle ? withTracks({drag.handle.object})
                                                                                  : std::vector<ObjectRef>{})
                              : snapped(w);
    const double angle_step = snap ? 5.0 : 0.1;
    switch (drag.kind) {
        case DragKind::Pan: {
            // From the view the pan began with: whole pixels, no drift.
            const render::View v0 = drag.start_view;
            view = v0;
            panBy(x - drag.start_x, y - drag.start_y);
            break;
        }
        case DragKind::Move: {
            Vec2 d = snapped(w - drag.start_view.toWorld(drag.start_x, drag.start_y));
            const std::vector<ObjectRef> objs = selection;
            last_snap.reset();
            if (object_snap) {
                // One of the selection's corners onto another object's corner
                // or edge, when one comes within a few pixels of it.
                const Vec2 raw = w - drag.start_view.toWorld(drag.start_x, drag.start_y);
                ObjectSnap hit;
                if (auto pulled = snapMove(doc.gestureBase(), withTracks(objs), raw, kObjectSnapPx / view.pixels_per_metre, &hit)) {
                    d = {std::round(pulled->x * 100.0) / 100.0, std::round(pulled->y * 100.0) / 100.0};
                    last_snap = hit;
                }
            }
            doc.updateGesture([&](LevelDef& l) { translate(l, objs, d); });
            break;
        }
        case DragKind::Handle: {
            const Handle h = drag.handle;
            // A new corner: the gesture re-applies the insert at the new place.
            if (drag.inserting && h.kind == HandleKind::TrackPoint)
                doc.updateGesture([&](LevelDef& l) { insertTrackPoint(l, madeBy(l, h.object), h.index - 1, s); });
            else if (drag.inserting)
                doc.updateGesture([&](LevelDef& l) { insertVertex(l, h.object, h.index - 1, s); });
            else
                doc.updateGesture([&](LevelDef& l) { dragHandle(l, h, s, angle_step); });
            break;
        }
        case DragKind::Shape: {
            const Vec2 a = drag.start_world;
            if ((s - a).length() == 0.0) break;
            LevelShape shape = tool == Tool::Circle || (tool == Tool::Obstacle && !obstacle_rect) ? circleAround(a, s)
                                                                                                   : rectBetween(a, s);
            if (tool == Tool::Obstacle) {
                LevelObstacle o;
                o.shape = shape;
                o.mass_kg = obstacle_dynamic ? obstacle_mass : 0.0;
                doc.updateGesture([&](LevelDef& l) { l.obstacles.push_back(o); });
            } else {
                LevelRegion r;
                r.surface = paint_surface;
                r.shape = shape;
                doc.updateGesture([&](LevelDef& l) { l.regions.push_back(r); });
            }
            break;
        }
        case DragKind::Spawn: {
            const Vec2 a = drag.start_world;
            const bool turned = std::hypot(x - drag.start_x, y - drag.start_y) > kClickSlop;
            const LevelDef& l0 = doc.level();
            double heading = !l0.spawns.empty() ? l0.spawns.front().heading_deg : 0.0;
            if (turned) {
                const Vec2 d = w - a;
                heading = physics::radToDeg(std::atan2(d.y, d.x));
                heading = std::round(heading / angle_step) * angle_step;
                heading = std::round(heading * 10.0) / 10.0 + 0.0;  // tenths, as shown: no float noise in the file
            }
            doc.updateGesture([&](LevelDef& l) {
                LevelSpawn sp;
                sp.position = a;
                sp.heading_deg = heading;
                l.spawns.push_back(sp);
            });
            break;
        }
        case DragKind::Ruler:
            ruler = std::make_pair(drag.start_world, s);
            break;
        case DragKind::Scenery: {
            // A click places it unturned; a drag points its length the way dragged.
            LevelScenery piece;
            piece.kind = scenery_kind;
            piece.position = drag.start_world;
            piece.scale = scenery_scale;
            if (std::hypot(x - drag.start_x, y - drag.start_y) > kClickSlop) {
                const Vec2 d = w - piece.position;
                const double a = std::round(physics::radToDeg(std::atan2(d.y, d.x)) / angle_step) * angle_step;
                piece.rotation_deg = std::round(a * 10.0) / 10.0 + 0.0;
            }
            doc.updateGesture([&](LevelDef& l) { l.scenery.push_back(piece); });
            break;
        }
        case DragKind::Checkpoint: {
            const Vec2 a = drag.start_world;
            if ((s - a).length() == 0.0) break;
            doc.updateGesture([&](LevelDef& l) {
                LevelCheckpoint cp;
                cp.a = a;
                cp.b = s;
                l.checkpoints.push_back(cp);
            });
            break;
        }
        default: break;
    }
}

void Editor::Impl::sayPicked(ObjectRef picked, const std::vector<ObjectRef>& under) {
    const auto k = std::find(under.begin(), under.end(), picked) - under.begin();
    say(objectName(picked) + ", " + std::to_string(k + 1) + " of " + std::to_string(under.size()) +
        " here: click again for the next");
}

void Editor::Impl::pickNextAt(int x, int y) {
    const std::vector<ObjectRef> under = objectsAt(doc.level(), toWorld(x, y), pickTolerance());
    if (under.empty()) {
        say("nothing here to pick");
        return;
    }
    std::size_t next = 0;
    if (selection.size() == 1)
        if (auto at = std::find(under.begin(), under.end(), selection.front()); at != under.end())
            next = static_cast<std::size_t>(at - under.begin() + 1) % under.size();
    select({under[next]});
    last_pick_x = x;
    last_pick_y = y;
    sayPicked(under[next], under);
}

void Editor::Impl::mouseUp(Uint8 button, int x, int y) {
    if (drag.kind == DragKind::None || button != drag.button) return;
    mouseMove(x, y);
    const Drag d = drag;
    drag = Drag{};
    const bool was_click = std::abs(x - d.start_x) <= kClickSlop && std::abs(y - d.start_y) <= kClickSlop;
    switch (d.kind) {
        case DragKind::Box: {
            if (was_click) break;
            Aabb box;
            box.add(toWorld(d.start_x, d.start_y));
            box.add(toWorld(x, y));
            std::vector<ObjectRef> found = objectsInBox(doc.level(), box);
            if (d.additive) found.insert(found.end(), selection.begin(), selection.end());
            select(found);
            break;
        }
        case DragKind::Move:
            doc.endGesture();
            if (was_click && d.click_picks) {  // a click on something over the selection picks it
                const std::vector<ObjectRef> under = objectsAt(doc.level(), d.world, pickTolerance());
                select({*d.click_picks});
                if (under.size() > 1) sayPicked(*d.click_picks, under);
            }
            if (was_click && d.pick_next && selection.size() == 1) {  // the next object down
                const std::vector<ObjectRef> under = objectsAt(doc.level(), d.world, pickTolerance());
                const auto at = std::find(under.begin(), under.end(), selection.front());
                if (at != under.end() && under.size() > 1) {
                    const ObjectRef next = under[static_cast<std::size_t>(at - under.begin() + 1) % under.size()];
                    select({next});
                    sayPicked(next, under);
                }
            }
            break;
        case DragKind::Handle: doc.endGesture(); break;
        case DragKind::Ruler:
            if (ruler) say("ruler: " + rulerText(ruler->first, ruler->second));
            break;
        case DragKind::Shape:
        case DragKind::Checkpoint:
        case DragKind::Scenery:
        case DragKind::Spawn: {
            // What the gesture added is the last of its kind (a click that drew
            // nothing leaves no undo step and selects nothing new).
            const ObjectKind k = d.kind == DragKind::Checkpoint ? ObjectKind::Checkpoint
                                 : d.kind == DragKind::Spawn    ? ObjectKind::Spawn
                                 : d.kind == DragKind::Scenery  ? ObjectKind::Scenery
                                 : tool == Tool::Obstacle       ? ObjectKind::Obstacle
                                                                : ObjectKind::Region;
            const std::size_t undo_before = doc.undoDepth();
            doc.endGesture();
            if (doc.undoDepth() > undo_before) select({{k, countOf(doc.level(), k) - 1}});
            break;
        }
        default: break;
    }
    // What the drag's last point snapped to, where object snap pulled it.
    if (last_snap && (d.kind == DragKind::Move || d.kind == DragKind::Handle || d.kind == DragKind::Shape ||
                      d.kind == DragKind::Checkpoint)) {
        char at[64];
        std::snprintf(at, sizeof at, " at (%.2f, %.2f)", last_snap->point.x, last_snap->point.y);
        say("snapped to the " + snapText(*last_snap) + at);
    }
    last_snap.reset();
}

void Editor::Impl::wheel(int dy, int x, int y) {
    if (dy == 0) return;
    zoomAt(std::pow(1.25, dy), x, y);
}

void Editor::Impl::deleteSelection() {
    if (selection.empty()) return;
    if (selection.size() == 1 && selected_vertex >= 0) {
        const ObjectRef ref = selection[0];
        const int v = selected_vertex;
        bool ok = true;
        doc.edit("delete corner", [&](LevelDef& l) { ok = deleteVertex(l, ref, v); });
        if (!ok) say(std::string("a ") + kindLabel(ref.kind) + " needs the corners it has");
        selected_vertex = -1;
        return;
    }
    const std::vector<ObjectRef> objs = selection;
    doc.edit(objs.size() == 1 ? std::string("delete ") + kindLabel(objs[0].kind) : "delete",
             [&](LevelDef& l) { erase(l, objs); });
    select({});
}

void Editor::Impl::duplicateSelection() {
    if (selection.empty()) return;
    const std::vector<ObjectRef> objs = selection;
    const double step = std::max(grid, 1.0) * 2.0;
    std::vector<ObjectRef> copies;
    doc.edit("duplicate", [&](LevelDef& l) { copies = duplicate(l, objs, {step, -step}); });
    select(copies);
}

void Editor::Impl::copySelection(bool cut) {
    if (selection.empty()) {
        say("nothing selected to copy");
        return;
    }
    const std::string text = clipboardText(copyObjects(doc.level(), selection));
    if (SDL_SetClipboardText(text.c_str()) != 0) {
        say(std::string("cannot use the clipboard: ") + SDL_GetError());
        return;
    }
    const std::size_t n = selection.size();
    if (cut) deleteSelection();
    say((cut ? "cut " : "copied ") + std::to_string(n) + " object(s) to the clipboard, as level JSON");
}

void Editor::Impl::paste() {
    char* raw = SDL_GetClipboardText();
    const std::string text = raw ? raw : "";
    SDL_free(raw);
    if (text.empty()) {
        say("the clipboard is empty");
        return;
    }
    LevelDef pasted;
    try {
        pasted = parseLevelText(text, "the clipboard");
    } catch (const std::exception& e) {  // LoadError: not JSON, or not a level's structure
        say(std::string("nothing pasted: ") + e.what());
        return;
    }
    std::vector<ObjectRef> added;
    std::string note;
    doc.edit("paste", [&](LevelDef& l) { added = pasteObjects(l, pasted, &note); });
    select(added);
    say("pasted " + std::to_string(added.size()) + " object(s)" + (note.empty() ? "" : "; " + note));
}

void Editor::Impl::nudge(Vec2 d) {
    const std::vector<ObjectRef> objs = selection;
    doc.edit("nudge", [&](LevelDef& l) { translate(l, objs, d); });
}

void Editor::Impl::rotateSelection(double deg) {
    // Every shape and a selection of several, about its middle (issue 35:
    // `]` on a track or a polygon did nothing, silently).
    transformSelection("rotate", [&](Vec2 pivot) { return rotation(pivot, deg); });
}

void Editor::Impl::scaleSelection(double factor) {
    transformSelection("scale", [&](Vec2 pivot) { return scaling(pivot, factor); });
}

void Editor::Impl::mirrorSelection(bool up_down) {
    transformSelection(up_down ? "mirror up-down" : "mirror left-right",
                       [&](Vec2 pivot) { return mirroring(pivot, up_down); });
}

void Editor::Impl::transformSelection(const std::string& what, const std::function<PlaneMap(Vec2)>& map) {
    if (selection.empty()) {
        say(what + ": nothing selected");
        return;
    }
    const std::vector<ObjectRef> objs = selection;
    const PlaneMap m = map(selectionPivot(doc.level(), objs));
    doc.edit(what, [&](LevelDef& l) { transform(l, objs, m); });
}

void Editor::Impl::alignSelection(AlignTo to, const std::string& what) {
    if (selection.size() < 2) {
        say(what + ": select two objects or more");
        return;
    }
    const std::vector<ObjectRef> objs = selection;
    doc.edit(what, [&](LevelDef& l) { align(l, objs, to); });
}

void Editor::Impl::distributeSelection(bool up) {
    const std::string what = up ? "distribute up" : "distribute across";
    if (selection.size() < 3) {
        say(what + ": select three objects or more");
        return;
    }
    const std::vector<ObjectRef> objs = selection;
    doc.edit(what, [&](LevelDef& l) { distribute(l, objs, up); });
}

void Editor::Impl::moveLayer(int delta, bool to_end) {
    if (selection.size() != 1) return;
    const ObjectRef ref = selection[0];
    if (ref.kind != ObjectKind::Region && ref.kind != ObjectKind::Checkpoint && ref.kind != ObjectKind::Spawn &&
        ref.kind != ObjectKind::Scenery)
        return;
    const int n = countOf(doc.level(), ref.kind);
    const int to = to_end ? (delta > 0 ? n - 1 : 0) : ref.index + delta;
    ObjectRef moved = ref;
    doc.edit(ref.kind == ObjectKind::Region ? "reorder layer" : std::string("reorder ") + kindLabel(ref.kind),
             [&](LevelDef& l) { moved = reorder(l, ref, to); });
    select({moved});
}

void Editor::Impl::undo() {
    if (!doc.canUndo()) {
        say("nothing to undo");
        return;
    }
    const std::string what = doc.undoName();
    doc.undo();
    pruneSelection();
    say("undid " + what);
}

void Editor::Impl::redo() {
    if (!doc.canRedo()) {
        say("nothing to redo");
        return;
    }
    const std::string what = doc.redoName();
    doc.redo();
    pruneSelection();
    say("redid " + what);
}

bool Editor::Impl::shortcut(const SDL_Keysym& k) {
    const Uint16 m = k.mod;
    const double step = (shift(m) ? 10.0 : 1.0) * (snap ? grid : 0.1);
    if (ctrl(m)) {
        switch (k.sym) {
            case SDLK_z: shift(m) ? redo() : undo(); return true;
            case SDLK_y: redo(); return true;
            case SDLK_s: shift(m) ? requestSaveAs() : saveDocument(); return true;
            case SDLK_o: askUnsaved(AfterUnsaved::Open); return true;
            case SDLK_n: askUnsaved(AfterUnsaved::New); return true;
            case SDLK_q: askUnsaved(AfterUnsaved::Quit); return true;
            case SDLK_d: duplicateSelection(); return true;
            case SDLK_c: copySelection(false); return true;
            case SDLK_x: copySelection(true); return true;
            case SDLK_v: paste(); return true;
            case SDLK_a: {
                std::vector<ObjectRef> all;
                for (ObjectKind kind : {ObjectKind::Region, ObjectKind::Wall, ObjectKind::Obstacle, ObjectKind::Spawn,
                                        ObjectKind::Checkpoint, ObjectKind::DrivingLine, ObjectKind::Scenery})
                    for (int i = 0; i < countOf(doc.level(), kind); ++i)
                        if (kind != ObjectKind::Region || (!regionHidden(doc.level().regions[static_cast<std::size_t>(i)]) &&
                                                           !regionLocked(doc.level().regions[static_cast<std::size_t>(i)])))
                            all.push_back({kind, i});
                select(all);
                return true;
            }
            case SDLK_LEFT: panBy(64, 0); return true;
            case SDLK_RIGHT: panBy(-64, 0); return true;
            case SDLK_UP: panBy(0, 64); return true;
            case SDLK_DOWN: panBy(0, -64); return true;
            case SDLK_PAGEUP: moveLayer(+1, true); return true;
            case SDLK_PAGEDOWN: moveLayer(-1, true); return true;
            case SDLK_m: mirrorSelection(shift(m)); return true;
            default: return false;
        }
    }
    switch (k.sym) {
        case SDLK_ESCAPE:
            if (!draft.empty()) cancelDraft();
            else if (drag.kind != DragKind::None) {
                doc.cancelGesture();
                drag = Drag{};
            } else select({});
            return true;
        case SDLK_RETURN:
        case SDLK_KP_ENTER: finishDraft(); return true;
        case SDLK_BACKSPACE:
            if (!draft.empty()) {
                draft.pop_back();
                return true;
            }
            deleteSelection();
            return true;
        case SDLK_DELETE: deleteSelection(); return true;
        case SDLK_LEFT:
        case SDLK_RIGHT:
        case SDLK_UP:
        case SDLK_DOWN: {
            const Vec2 d = k.sym == SDLK_LEFT ? Vec2{-step, 0} : k.sym == SDLK_RIGHT ? Vec2{step, 0}
                           : k.sym == SDLK_UP ? Vec2{0, step} : Vec2{0, -step};
            if (selection.empty()) panBy(static_cast<int>(-d.x / step * 64), static_cast<int>(d.y / step * 64));
            else nudge(d);
            return true;
        }
        case SDLK_LEFTBRACKET: rotateSelection(shift(m) ? 1.0 : 15.0); return true;
        case SDLK_RIGHTBRACKET: rotateSelection(shift(m) ? -1.0 : -15.0); return true;
        case SDLK_PERIOD: scaleSelection(shift(m) ? 1.01 : 1.1); return true;
        case SDLK_COMMA: scaleSelection(shift(m) ? 1.0 / 1.01 : 1.0 / 1.1); return true;
        case SDLK_PAGEUP: moveLayer(+1, false); return true;
        case SDLK_PAGEDOWN: moveLayer(-1, false); return true;
        case SDLK_f:
        case SDLK_HOME: fitLevel(); return true;
        case SDLK_g:
            if (shift(m)) {
                object_snap = !object_snap;
                say(object_snap ? "snap to objects: on (corners, edges, the track's edge; Shift+G turns it off)"
                                : "snap to objects: off");
            } else {
                snap = !snap;
                say(snap ? "snap to the grid: on" : "snap to the grid: off (centimetres)");
            }
            return true;
        case SDLK_h: show_grid = !show_grid; return true;
        case SDLK_n:  // as Alt+click: the next object under the mouse
            if (const render::RectI vp = viewport();
                mouse_x >= vp.x && mouse_x < vp.x + vp.w && mouse_y >= vp.y && mouse_y < vp.y + vp.h)
                pickNextAt(mouse_x, mouse_y);
            return true;
        case SDLK_x:
            if (lap) say("the lap cleared from the map");
            lap.reset();
            return true;
        case SDLK_EQUALS:
        case SDLK_PLUS:
        case SDLK_KP_PLUS: {
            const render::RectI vp = viewport();
            zoomAt(1.25, vp.x + vp.w / 2, vp.y + vp.h / 2);
            return true;
        }
        case SDLK_MINUS:
        case SDLK_KP_MINUS: {
            const render::RectI vp = viewport();
            zoomAt(0.8, vp.x + vp.w / 2, vp.y + vp.h / 2);
            return true;
        }
        case SDLK_F5: startDrive(); return true;
        case SDLK_F6: runAutopilot(); return true;
        case SDLK_F7: runAIRace(); return true;
        case SDLK_F8: toggleWatch(); return true;
        default: break;
    }
    for (const ToolInfo& t : toolTable())
        if (k.sym == t.key) {
            setTool(t.tool);
            return true;
        }
    return false;
}

}  // namespace traction::editor
