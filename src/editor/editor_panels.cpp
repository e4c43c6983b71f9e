// The Dear ImGui panels round the level view: the menu bar, the tools (left),
// the selected object, the layers, the surface palette and the level's own
// settings (right, in tabs), the live check (right, below), the status bar,
// and the dialogs. Each widget is noted by its label for scripts.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "editor_impl.hpp"
#include "traction/editor/level_background.hpp"
#include "traction/level_io.hpp"
#include "traction/limits.hpp"

namespace traction::editor {

namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;
const ImVec4 kProblemText{1.0f, 0.45f, 0.4f, 1.0f};
const ImVec4 kWarningText{1.0f, 0.85f, 0.3f, 1.0f};
const ImVec4 kDimText{0.65f, 0.65f, 0.65f, 1.0f};

ImVec4 imColor(Rgb c) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f}; }

std::string surfaceLabel(const SurfaceDef& s) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s  (mu %.2f)", s.name.c_str(), s.adhesion);
    return buf;
}

// What a file dialog lists for the path typed so far: the folder it names
// (up to its last '/', "." without one), its subfolders (ending '/') and its
// .json files, folders first, each in name order; at most 500 of them.
struct FolderListing {
    std::string folder;               ///< as it is prefixed to a picked name ("" for ".")
    std::vector<std::string> entries; ///< names; folders end in '/'
};

FolderListing listFolder(const std::string& typed) {
    namespace fs = std::filesystem;
    FolderListing out;
    const auto slash = typed.rfind('/');
    out.folder = slash == std::string::npos ? "" : typed.substr(0, slash + 1);
    std::error_code ec;
    std::vector<std::string> folders, files;
    for (fs::directory_iterator it(out.folder.empty() ? "." : out.folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code kind_ec;
        if (it->is_directory(kind_ec)) folders.push_back(name + "/");
        else if (it->path().extension() == ".json") files.push_back(name);
        if (folders.size() + files.size() >= 500) break;
    }
    std::sort(folders.begin(), folders.end());
    std::sort(files.begin(), files.end());
    if (!out.folder.empty() || slash != std::string::npos) out.entries.push_back("../");
    out.entries.insert(out.entries.end(), folders.begin(), folders.end());
    out.entries.insert(out.entries.end(), files.begin(), files.end());
    return out;
}

std::string fmtNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

// Widgets noted by their label, so a script can press them.
bool Editor::Impl::button(const char* label) {
    const bool pressed = ImGui::Button(label);
    gui->noteItem(label);
    return pressed;
}

bool Editor::Impl::smallButton(const char* label) {
    const bool pressed = ImGui::SmallButton(label);
    gui->noteItem(label);
    return pressed;
}

bool Editor::Impl::checkbox(const char* label, bool* value) {
    const bool changed = ImGui::Checkbox(label, value);
    gui->noteItem(label);
    return changed;
}

void Editor::Impl::textField(const char* label, const std::string& value,
                             const std::function<void(LevelDef&, const std::string&)>& apply) {
    std::string text = value;
    ImGui::SetNextItemWidth(200.0f);
    const bool changed = ImGui::InputText(label, &text);
    gui->noteItem(label);
    if (ImGui::IsItemActivated()) doc.beginGesture(std::string("set ") + label);
    if (changed) doc.updateGesture([&](LevelDef& l) { apply(l, text); });
    if (ImGui::IsItemDeactivated()) doc.endGesture();
}

// ---- widgets bound to the document ---------------------------------------------

void Editor::Impl::numberField(const char* label, double value, const std::function<void(LevelDef&, double)>& apply,
                               const char* format) {
    double v = value;
    ImGui::SetNextItemWidth(150.0f);
    const bool changed = ImGui::InputDouble(label, &v, 0.0, 0.0, format);
    gui->noteItem(label);
    std::string what = label;
    what = "set " + what.substr(0, what.find("##"));
    if (ImGui::IsItemActivated()) doc.beginGesture(what);
    if (changed && std::isfinite(v)) doc.updateGesture([&](LevelDef& l) { apply(l, v); });
    if (ImGui::IsItemDeactivated()) doc.endGesture();
}

void Editor::Impl::pointField(const char* label, Vec2 value, const std::function<void(LevelDef&, Vec2)>& apply) {
    double xy[2] = {value.x, value.y};
    ImGui::SetNextItemWidth(200.0f);
    const bool changed = ImGui::InputScalarN(label, ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.2f");
    gui->noteItem(label);
    {
        // Its y box on its own, "LABEL [1]", for a script to click into (a
        // Tab from the x box did not reach it: y was never set by `field`).
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        const float gap = ImGui::GetStyle().ItemInnerSpacing.x, box = (200.0f - gap) * 0.5f;
        const render::RectI y_box{static_cast<int>(a.x + box + gap), static_cast<int>(a.y), static_cast<int>(box),
                                  static_cast<int>(b.y - a.y)};
        std::string name = label;
        gui->noteRect(name + " [1]", y_box);
        if (const auto hashes = name.find("##"); hashes != std::string::npos && hashes > 0)
            gui->noteRect(name.substr(0, hashes) + " [1]", y_box);
    }
    std::string what = label;
    what = "set " + what.substr(0, what.find("##"));
    // From the x box to the y box the group reads as deactivated and
    // activated in one frame: the same step goes on (ending it there lost
    // the y typed next: the update came with no gesture to go in).
    const bool activated = ImGui::IsItemActivated(), deactivated = ImGui::IsItemDeactivated();
    if (activated && !deactivated) doc.beginGesture(what);
    if (changed && std::isfinite(xy[0]) && std::isfinite(xy[1]))
        doc.updateGesture([&](LevelDef& l) { apply(l, {xy[0], xy[1]}); });
    if (deactivated && !activated) doc.endGesture();
}

// ---- the frame's panels ---------------------------------------------------------

void Editor::Impl::buildUi() {
    if (paint_surface >= static_cast<int>(doc.level().surfaces.size())) paint_surface = 0;
    menuBar();
    toolPanel();
    sidePanel();
    checkPanel();
    statusBar();
    modals();
}

void Editor::Impl::menuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("New", "Ctrl+N")) askUnsaved(AfterUnsaved::New);
        if (ImGui::MenuItem("Open...", "Ctrl+O")) askUnsaved(AfterUnsaved::Open);
        if (ImGui::BeginMenu("Open recent", !recent.empty())) {
            for (const std::string& r : recent)
                if (ImGui::MenuItem(r.c_str())) {
                    open_next = r;
                    askUnsaved(AfterUnsaved::Open);
                }
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem("Save", "Ctrl+S")) saveDocument();
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) requestSaveAs();
        if (ImGui::MenuItem("Save test drive as replay...", nullptr, false, last_drive != nullptr)) {
            modal = Modal::SaveReplay;
            path_input = "test_drive.json";
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) askUnsaved(AfterUnsaved::Quit);
        ImGui::EndMenu();
    }
    gui->noteItem("File");
    if (ImGui::BeginMenu("Edit")) {
        const std::string u = "Undo " + doc.undoName(), r = "Redo " + doc.redoName();
        if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, doc.canUndo())) undo();
        if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, doc.canRedo())) redo();
        ImGui::Separator();
        if (ImGui::MenuItem("Cut", "Ctrl+X", false, !selection.empty())) copySelection(true);
        if (ImGui::MenuItem("Copy", "Ctrl+C", false, !selection.empty())) copySelection(false);
        if (ImGui::MenuItem("Paste", "Ctrl+V")) paste();
        if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, !selection.empty())) duplicateSelection();
        if (ImGui::MenuItem("Delete", "Del", false, !selection.empty())) deleteSelection();
        ImGui::EndMenu();
    }
    const bool view_menu = ImGui::BeginMenu("View");
    gui->noteItem("View");  // so a script can open it (press View)
    if (view_menu) {
        if (ImGui::MenuItem("Fit level", "F")) fitLevel();
        ImGui::MenuItem("Snap to grid", "G", &snap);
        ImGui::MenuItem("Snap to objects", "Shift+G", &object_snap);
        ImGui::MenuItem("Show grid", "H", &show_grid);
        ImGui::MenuItem("Frame time", nullptr, &show_frame_time);
        gui->noteItem("Frame time");
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Test")) {
        if (ImGui::MenuItem("Test drive", "F5")) startDrive();
        if (ImGui::MenuItem("AI lap", "F6")) runAutopilot();
        if (ImGui::MenuItem("AI race", "F7")) runAIRace();
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void Editor::Impl::toolPanel() {
    const int h = frame->height();
    ImGui::SetNextWindowPos(ImVec2(0.0f, static_cast<float>(kMenuHeight)));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kToolPanelWidth), static_cast<float>(h - kMenuHeight - kStatusHeight)));
    ImGui::Begin("Tools", nullptr, kPanelFlags);
    for (const ToolInfo& t : toolTable()) {
        char label[64];
        std::snprintf(label, sizeof label, "%s (%s)", t.name, SDL_GetKeyName(t.key));
        if (ImGui::Selectable(label, tool == t.tool)) setTool(t.tool);
        gui->noteItem(label);
        gui->noteItem((std::string("tool ") + t.name).c_str());
    }
    ImGui::Separator();
    // The level as the frame began, kept alive: a field's edit replaces the
    // document's level while this panel still reads it.
    const std::shared_ptr<const LevelDef> frame_level = doc.shared();
    const LevelDef& level = *frame_level;
    ImGui::TextUnformatted("Paint");
    ImGui::SameLine();
    ImGui::ColorButton("##paint", imColor(level.surfaces[static_cast<std::size_t>(paint_surface)].color),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    ImGui::TextUnformatted(level.surfaces[static_cast<std::size_t>(paint_surface)].name.c_str());
    if (tool == Tool::Obstacle) {
        ImGui::Separator();
        ImGui::TextUnformatted("Obstacle");
        if (ImGui::RadioButton("circle##obstacle", !obstacle_rect)) obstacle_rect = false;
        gui->noteItem("circle##obstacle");
        ImGui::SameLine();
        if (ImGui::RadioButton("rect##obstacle", obstacle_rect)) obstacle_rect = true;
        gui->noteItem("rect##obstacle");
        ImGui::Checkbox("dynamic##obstacle", &obstacle_dynamic);
        gui->noteItem("dynamic##obstacle");
        if (obstacle_dynamic) {
            ImGui::SetNextItemWidth(90.0f);
            ImGui::InputDouble("kg##obstacle", &obstacle_mass, 0.0, 0.0, "%.1f");
            gui->noteItem("kg##obstacle");
            obstacle_mass = std::max(obstacle_mass, 0.1);
        }
    }
    if (tool == Tool::Scenery) {
        ImGui::Separator();
        ImGui::TextUnformatted("Scenery (drawn, never collides)");
        for (const SceneryKindDef& d : sceneryKinds()) {
            const std::string label = std::string(d.name) + "##scenerykind";
            if (ImGui::RadioButton(label.c_str(), scenery_kind == d.kind)) scenery_kind = d.kind;
            gui->noteItem(label.c_str());
        }
        ImGui::SetNextItemWidth(80.0f);
        ImGui::InputDouble("scale##scenery", &scenery_scale, 0.0, 0.0, "%.2f");
        gui->noteItem("scale##scenery");
        scenery_scale = std::isfinite(scenery_scale) ? std::clamp(scenery_scale, 0.01, 100.0) : 1.0;
    }
    if (tool == Tool::Stamp) {
        ImGui::Separator();
        ImGui::TextUnformatted("Pieces");
        ImGui::TextColored(kDimText, "%s", piecesDir().c_str());
        if (piece_names.empty()) ImGui::TextWrapped("none yet: select objects, then Save piece in the Object tab");
        for (const std::string& n : piece_names) {
            const std::string label = n + "##piece";
            if (ImGui::RadioButton(label.c_str(), stamp_piece == n)) stamp_piece = n;
            gui->noteItem(("piece " + n).c_str());
        }
        if (smallButton("Refresh##pieces")) listPieces();
    }
    if (tool == Tool::Track) {
        // The next track's; a track made already changes in the Object tab.
        ImGui::Separator();
        ImGui::TextUnformatted("Track (paint: its surface)");
        auto number = [&](const char* label, double* v, double lo, double hi) {
            ImGui::SetNextItemWidth(80.0f);
            ImGui::InputDouble(label, v, 0.0, 0.0, "%.1f");
            gui->noteItem(label);
            *v = std::isfinite(*v) ? std::clamp(*v, lo, hi) : lo;
        };
        auto count = [&](const char* label, int* v, int lo, int hi) {
            ImGui::SetNextItemWidth(80.0f);
            ImGui::InputInt(label, v, 0, 0);
            gui->noteItem(label);
            *v = std::clamp(*v, lo, hi);
        };
        number("width m##track", &track_width, 1.0, 200.0);
        number("wall margin m##track", &track_options.margin_m, 0.0, 100.0);
        count("checkpoints##track", &track_options.checkpoints, 2, 100);
        count("spawns##track", &track_options.spawns, 1, 32);
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Grid");
    static const double sizes[] = {0.25, 0.5, 1.0, 2.0, 5.0, 10.0};
    ImGui::SetNextItemWidth(80.0f);
    if (ImGui::BeginCombo("m##grid", fmtNumber(grid).c_str())) {
        for (double s : sizes) {
            const std::string l = fmtNumber(s) + "##gridsize";
            if (ImGui::Selectable(l.c_str(), s == grid)) grid = s;
            gui->noteItem(("grid " + fmtNumber(s)).c_str());
        }
        ImGui::EndCombo();
    }
    gui->noteItem("grid size");
    ImGui::Checkbox("snap (G)", &snap);
    gui->noteItem("snap (G)");
    ImGui::Checkbox("show (H)", &show_grid);
    gui->noteItem("show (H)");
    if (button("Fit level (F)")) fitLevel();
    ImGui::Separator();
    ImGui::TextUnformatted("Test");
    ImGui::SetNextItemWidth(120.0f);
    if (ImGui::BeginCombo("##vehicle", opt.vehicle.c_str())) {
        for (const std::string& v : vehicle_choices)
            if (ImGui::Selectable(v.c_str(), v == opt.vehicle)) opt.vehicle = v;
        ImGui::EndCombo();
    }
    gui->noteItem("vehicle");
    if (button("Test drive (F5)")) startDrive();
    if (button("AI lap (F6)")) runAutopilot();
    ImGui::SetNextItemWidth(90.0f);
    if (ImGui::InputInt("cars##race", &opt.race_cars)) opt.race_cars = std::clamp(opt.race_cars, 1, static_cast<int>(limits::kDefaultMaxCars));
    gui->noteItem("cars##race");
    ImGui::SetNextItemWidth(90.0f);
    if (ImGui::InputInt("laps##race", &opt.race_laps)) opt.race_laps = std::clamp(opt.race_laps, 1, 100);
    gui->noteItem("laps##race");
    if (button("AI race (F7)")) runAIRace();
    if (test_run) {
        // The run on its worker: how far, and how to stop it.
        const TestRunRequest& req = test_run->request();
        const TestRunProgress p = test_run->progress();
        const std::string text = runProgressText(p, req.lap, req.config.cars, req.config.laps);
        char percent[16];
        std::snprintf(percent, sizeof percent, "%.0f %%", p.fraction * 100.0);
        ImGui::ProgressBar(static_cast<float>(p.fraction), ImVec2(-1.0f, 0.0f), percent);
        ImGui::TextWrapped("%s", text.c_str());
        if (button(test_run->cancelling() ? "Cancelling..." : "Cancel (Esc)")) cancelRun();
    }
    if (!test_run && race_frames.frames() >= 2) {
        // The last run's cars, played on the map.
        if (button(watching ? "Stop (F8)" : "Watch the run (F8)")) toggleWatch();
        for (int speed : {1, 2, 4, 8}) {
            if (speed > 1) ImGui::SameLine();
            const std::string l = "x" + std::to_string(speed);
            if (ImGui::RadioButton(l.c_str(), watch_speed == speed)) watch_speed = speed;
            gui->noteItem(("speed " + l).c_str());
        }
        if (watching) ImGui::Text("%.1f of %.1f s", watch_s, race_frames.seconds());
    }
    if (last_drive) {
        if (ImGui::Button("Save test drive...")) {
            modal = Modal::SaveReplay;
            path_input = "test_drive.json";
        }
        gui->noteItem("Save test drive...");
    }
    ImGui::Separator();
    ImGui::BeginDisabled(!doc.canUndo());
    if (button("Undo")) undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!doc.canRedo());
    if (button("Redo")) redo();
    ImGui::EndDisabled();
    if (doc.canUndo()) ImGui::TextColored(kDimText, "undo: %s", doc.undoName().c_str());
    ImGui::End();
}

void Editor::Impl::sidePanel() {
    const int w = frame->width(), h = frame->height();
    const float top_h = std::floor(static_cast<float>(h - kMenuHeight - kStatusHeight) * 0.64f);
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(w - kSidePanelWidth), static_cast<float>(kMenuHeight)));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kSidePanelWidth), top_h));
    ImGui::Begin("Level##side", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
    if (ImGui::BeginTabBar("tabs")) {
        const char* names[] = {"Object", "Layers", "Surfaces", "Level", "Log"};
        for (int i = 0; i < 5; ++i) {
            const ImGuiTabItemFlags f = panel_tab_request == i ? ImGuiTabItemFlags_SetSelected : 0;
            const bool open = ImGui::BeginTabItem(names[i], nullptr, f);
            gui->noteItem(names[i]);
            if (!open) continue;
            switch (i) {
                case 0: objectPanel(); break;
                case 1: layersPanel(); break;
                case 2: surfacesPanel(); break;
                case 3: levelPanel(); break;
                default: logPanel(); break;
            }
            ImGui::EndTabItem();
        }
        panel_tab_request = -1;
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void Editor::Impl::objectPanel() {
    // The level as the frame began, kept alive: a field's edit replaces the
    // document's level while this panel still reads it.
    const std::shared_ptr<const LevelDef> frame_level = doc.shared();
    const LevelDef& level = *frame_level;
    pruneSelection();
    if (selection.empty()) {
        ImGui::TextWrapped("Nothing selected. Click an object in the level (V selects), or pick a tool on the left.");
        ImGui::PushStyleColor(ImGuiCol_Text, kDimText);
        ImGui::TextWrapped("%zu regions, %zu walls, %zu obstacles, %zu spawns, %zu checkpoints, %zu scenery",
                           level.regions.size(), level.walls.size(), level.obstacles.size(), level.spawns.size(),
                           level.checkpoints.size(), level.scenery.size());
        ImGui::PopStyleColor();
        return;
    }
    if (selection.size() > 1) {
        ImGui::Text("%zu objects selected", selection.size());
        bool any_region = false;
        for (const ObjectRef& r : selection) any_region = any_region || r.kind == ObjectKind::Region;
        if (any_region)
            ImGui::TextWrapped("Click a surface in the Surfaces tab to paint every selected region with it (a track's "
                               "whole ring).");
        if (button("Duplicate")) duplicateSelection();
        ImGui::SameLine();
        if (button("Delete")) deleteSelection();
        pieceFields();
        // Line them up on the selection's bounds, a track as one (issue 35, point 4).
        ImGui::TextUnformatted("Align");
        const struct {
            const char* label;
            AlignTo to;
        } aligns[] = {{"Left", AlignTo::Left},     {"Centre", AlignTo::CentreX}, {"Right", AlignTo::Right},
                      {"Bottom", AlignTo::Bottom}, {"Middle", AlignTo::CentreY}, {"Top", AlignTo::Top}};
        for (std::size_t k = 0; k < 6; ++k) {
            if (k % 3) ImGui::SameLine();
            const std::string label = std::string(aligns[k].label) + "##align";
            if (button(label.c_str())) alignSelection(aligns[k].to, std::string("align ") + aligns[k].label);
        }
        ImGui::TextUnformatted("Distribute");
        if (button("Across##distribute")) distributeSelection(false);
        ImGui::SameLine();
        if (button("Up##distribute")) distributeSelection(true);
        return;
    }
    const ObjectRef ref = selection[0];
    const auto i = static_cast<std::size_t>(ref.index);
    ImGui::Text("%s   %s", objectShortName(ref).c_str(), objectPointer(ref).c_str());
    ImGui::Separator();

    auto shapeFields = [&](const LevelShape& s, auto shapeOf) {
        switch (s.kind) {
            case ShapeKind::Circle:
                pointField("Center##shape", s.center, [=](LevelDef& l, Vec2 v) { shapeOf(l).center = v; });
                numberField("Radius", s.radius, [=](LevelDef& l, double v) { shapeOf(l).radius = v; });
                break;
            case ShapeKind::Rect:
                pointField("Center##shape", s.center, [=](LevelDef& l, Vec2 v) { shapeOf(l).center = v; });
                pointField("Size", s.size, [=](LevelDef& l, Vec2 v) { shapeOf(l).size = v; });
                numberField("Angle", s.angle_deg, [=](LevelDef& l, double v) { shapeOf(l).angle_deg = v; }, "%.1f");
                break;
            case ShapeKind::Polygon: {
                ImGui::Text("polygon, %zu corners", s.points.size());
                ImGui::BeginChild("corners", ImVec2(0, std::min(150.0f, 24.0f * static_cast<float>(s.points.size()) + 4.0f)), true);
                ImGuiListClipper clip;
                clip.Begin(static_cast<int>(s.points.size()));
                while (clip.Step())
                    for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
                        const std::string label = "corner " + std::to_string(k) + "##c" + std::to_string(k);
                        pointField(label.c_str(), s.points[static_cast<std::size_t>(k)],
                                   [=](LevelDef& l, Vec2 v) { shapeOf(l).points[static_cast<std::size_t>(k)] = v; });
                    }
                ImGui::EndChild();
                break;
            }
        }
    };
    auto pointsList = [&](const std::vector<Vec2>& pts, auto pointsOfLevel) {
        ImGui::BeginChild("points", ImVec2(0, std::min(150.0f, 24.0f * static_cast<float>(pts.size()) + 4.0f)), true);
        ImGuiListClipper clip;
        clip.Begin(static_cast<int>(pts.size()));
        while (clip.Step())
            for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
                const std::string label = "point " + std::to_string(k) + "##p" + std::to_string(k);
                pointField(label.c_str(), pts[static_cast<std::size_t>(k)],
                           [=](LevelDef& l, Vec2 v) { pointsOfLevel(l)[static_cast<std::size_t>(k)] = v; });
            }
        ImGui::EndChild();
    };
    auto orderButtons = [&](const char* what) {
        ImGui::Text("%s %d of %d", what, ref.index + 1, countOf(level, ref.kind));
        ImGui::SameLine();
        if (smallButton("earlier")) moveLayer(-1, false);
        ImGui::SameLine();
        if (smallButton("later")) moveLayer(+1, false);
    };

    if (const int id = madeBy(level, ref)) {
        trackFields(id);
        ImGui::Separator();
    }
    switch (ref.kind) {
        case ObjectKind::Region: {
            const LevelRegion& r = level.regions[i];
            textField("Name", r.name, [i](LevelDef& l, const std::string& t) { l.regions[i].name = t; });
            ImGui::SetNextItemWidth(200.0f);
            if (ImGui::BeginCombo("Surface", level.surfaces[static_cast<std::size_t>(r.surface)].name.c_str())) {
                for (std::size_t k = 0; k < level.surfaces.size(); ++k) {
                    const std::string l = surfaceLabel(level.surfaces[k]) + "##surf" + std::to_string(k);
                    if (ImGui::Selectable(l.c_str(), static_cast<int>(k) == r.surface)) {
                        // A track's region: the whole track's ring (repaint).
                        const std::string what = repaintText(repaintTargets(level, {ref}));
                        doc.edit("paint " + what + " " + level.surfaces[k].name,
                                 [&](LevelDef& lv) { repaint(lv, {ref}, static_cast<int>(k)); });
                        say("painted " + what + " " + level.surfaces[k].name + " (Ctrl+Z undoes it)");
                    }
                    gui->noteItem(("surface " + level.surfaces[k].name).c_str());
                }
                ImGui::EndCombo();
            }
            gui->noteItem("Surface");
            shapeFields(r.shape, [i](LevelDef& l) -> LevelShape& { return l.regions[i].shape; });
            bool sloped = r.has_slope;
            if (ImGui::Checkbox("Sloped", &sloped))
                doc.edit(sloped ? "add slope" : "remove slope", [&](LevelDef& l) {
                    l.regions[i].has_slope = sloped;
                    if (sloped && l.regions[i].slope.grade_deg == 0.0) l.regions[i].slope = {5.0, -90.0};
                });
            gui->noteItem("Sloped");
            if (r.has_slope) {
                numberField("Grade (deg)", r.slope.grade_deg, [i](LevelDef& l, double v) { l.regions[i].slope.grade_deg = v; }, "%.1f");
                numberField("Downhill (deg)", r.slope.downhill_deg,
                            [i](LevelDef& l, double v) { l.regions[i].slope.downhill_deg = v; }, "%.1f");
                ImGui::TextColored(kDimText, "drag the blue knob to point it downhill");
            }
            orderButtons("paint layer");
            bool hidden = regionHidden(r), locked = regionLocked(r);
            if (checkbox("Hidden", &hidden)) doc.edit(hidden ? "hide layer" : "show layer", [&](LevelDef& l) { setRegionHidden(l.regions[i], hidden); });
            ImGui::SameLine();
            if (checkbox("Locked", &locked)) doc.edit(locked ? "lock layer" : "unlock layer", [&](LevelDef& l) { setRegionLocked(l.regions[i], locked); });
            if (button("Outline to wall")) {
                int made = -1;
                doc.edit("outline to wall", [&](LevelDef& l) { made = regionToWall(l, static_cast<int>(i)); });
                if (made >= 0) select({{ObjectKind::Wall, made}});
            }
            break;
        }
        case ObjectKind::Wall: {
            const LevelWall& w = level.walls[i];
            bool loop = w.loop;
            if (checkbox("Loop (closed)", &loop)) doc.edit(loop ? "close wall" : "open wall", [&](LevelDef& l) { l.walls[i].loop = loop; });
            ImGui::Text("%zu points", w.points.size());
            pointsList(w.points, [i](LevelDef& l) -> std::vector<Vec2>& { return l.walls[i].points; });
            if (w.points.size() >= 3 && button("Wall to region")) {  // in the paint surface
                int made = -1;
                doc.edit("wall to region", [&](LevelDef& l) { made = wallToRegion(l, static_cast<int>(i), paint_surface); });
                if (made >= 0) select({{ObjectKind::Region, made}});
            }
            break;
        }
        case ObjectKind::Obstacle: {
            const LevelObstacle& o = level.obstacles[i];
            bool dynamic = o.mass_kg > 0.0;
            if (ImGui::Checkbox("Dynamic (moves when hit)", &dynamic))
                doc.edit(dynamic ? "make dynamic" : "make static", [&](LevelDef& l) { l.obstacles[i].mass_kg = dynamic ? obstacle_mass : 0.0; });
            gui->noteItem("Dynamic (moves when hit)");
            if (dynamic) numberField("Mass (kg)", o.mass_kg, [i](LevelDef& l, double v) { l.obstacles[i].mass_kg = v; }, "%.2f");
            numberField("Friction", o.friction, [i](LevelDef& l, double v) { l.obstacles[i].friction = v; });
            if (dynamic)
                numberField("Ground friction", o.ground_friction, [i](LevelDef& l, double v) { l.obstacles[i].ground_friction = v; });
            numberField("Restitution", o.restitution, [i](LevelDef& l, double v) { l.obstacles[i].restitution = v; });
            shapeFields(o.shape, [i](LevelDef& l) -> LevelShape& { return l.obstacles[i].shape; });
            break;
        }
        case ObjectKind::Spawn: {
            const LevelSpawn& s = level.spawns[i];
            pointField("Position", s.position, [i](LevelDef& l, Vec2 v) { l.spawns[i].position = v; });
            numberField("Heading (deg)", s.heading_deg, [i](LevelDef& l, double v) { l.spawns[i].heading_deg = v; }, "%.1f");
            orderButtons("start place");
            break;
        }
        case ObjectKind::Checkpoint: {
            const LevelCheckpoint& c = level.checkpoints[i];
            pointField("A", c.a, [i](LevelDef& l, Vec2 v) { l.checkpoints[i].a = v; });
            pointField("B", c.b, [i](LevelDef& l, Vec2 v) { l.checkpoints[i].b = v; });
            orderButtons(ref.index + 1 == countOf(level, ObjectKind::Checkpoint) ? "the finish: checkpoint" : "checkpoint");
            break;
        }
        case ObjectKind::DrivingLine: {
            const LevelDrivingLine& d = level.driving_line;
            numberField("Corner radius (m)", d.corner_radius, [](LevelDef& l, double v) { l.driving_line.corner_radius = v; }, "%.1f");
            ImGui::Text("%zu corners, in driving order", d.points.size());
            pointsList(d.points, [](LevelDef& l) -> std::vector<Vec2>& { return l.driving_line.points; });
            break;
        }
        case ObjectKind::Scenery: {
            const LevelScenery& s = level.scenery[i];
            ImGui::SetNextItemWidth(200.0f);
            if (ImGui::BeginCombo("Kind", sceneryKindDef(s.kind).name)) {
                for (const SceneryKindDef& d : sceneryKinds()) {
                    if (ImGui::Selectable(d.name, d.kind == s.kind))
                        doc.edit(std::string("make ") + d.name, [&](LevelDef& l) { l.scenery[i].kind = d.kind; });
                    gui->noteItem((std::string("kind ") + d.name).c_str());
                }
                ImGui::EndCombo();
            }
            gui->noteItem("Kind");
            pointField("Position", s.position, [i](LevelDef& l, Vec2 v) { l.scenery[i].position = v; });
            numberField("Rotation (deg)", s.rotation_deg, [i](LevelDef& l, double v) { l.scenery[i].rotation_deg = v; }, "%.1f");
            numberField("Scale", s.scale, [i](LevelDef& l, double v) { l.scenery[i].scale = v; }, "%.2f");
            const SceneryKindDef& d = sceneryKindDef(s.kind);
            if (d.round) ImGui::TextColored(kDimText, "%.1f m across; drawn only, never collides", d.length_m * s.scale);
            else ImGui::TextColored(kDimText, "%.1f x %.1f m; drawn only, never collides", d.length_m * s.scale, d.width_m * s.scale);
            orderButtons("drawing order: piece");
            break;
        }
    }
    // Notes ("_comment" …) travel with the object; shown, not edited here.
    const LevelNotes* notes = nullptr;
    switch (ref.kind) {
        case ObjectKind::Region: notes = &level.regions[i].notes; break;
        case ObjectKind::Wall: notes = &level.walls[i].notes; break;
        case ObjectKind::Obstacle: notes = &level.obstacles[i].notes; break;
        case ObjectKind::Spawn: notes = &level.spawns[i].notes; break;
        case ObjectKind::Checkpoint: notes = &level.checkpoints[i].notes; break;
        case ObjectKind::DrivingLine: notes = &level.driving_line.notes; break;
        case ObjectKind::Scenery: notes = &level.scenery[i].notes; break;
    }
    if (notes)
        for (const LevelNote& n : *notes)
            if (n.key != "_editor") ImGui::TextColored(kDimText, "%s: %s", n.key.c_str(), n.json.c_str());
    ImGui::Separator();
    if (button("Duplicate")) duplicateSelection();
    ImGui::SameLine();
    if (button("Delete")) deleteSelection();
    pieceFields();
}

void Editor::Impl::pieceFields() {
    // The selection as a reusable piece (the stamp tool places it again).
    ImGui::SetNextItemWidth(140.0f);
    ImGui::InputText("##piecename", &piece_name);
    gui->noteItem("piece name");
    ImGui::SameLine();
    if (button("Save piece")) savePiece(piece_name);
}

void Editor::Impl::logPanel() {
    // The status line keeps one message and cuts it at the window's edge;
    // here are all of them (the last 500), wrapped, the newest at the foot.
    ImGui::BeginChild("log", ImVec2(0, 0), false);
    const std::size_t from = messages.size() > 500 ? messages.size() - 500 : 0;
    for (std::size_t k = from; k < messages.size(); ++k) ImGui::TextWrapped("%s", messages[k].c_str());
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
    ImGui::EndChild();
}

void Editor::Impl::trackFields(int id) {
    const auto t = findTrack(doc.level(), id);
    if (!t) return;
    ImGui::PushStyleColor(ImGuiCol_Text, kDimText);
    ImGui::TextWrapped("made by track %d: drag its points (squares), width knobs (orange) and middles (dots); "
                       "Detach to edit its parts one by one", id);
    ImGui::PopStyleColor();
    auto apply = [this, id](const std::function<void(LevelTrack&)>& change) {
        return [id, change](LevelDef& l, double) {
            if (auto tr = findTrack(l, id)) {
                change(*tr);
                setTrack(l, *tr);
            }
        };
    };
    numberField("Wall margin (m)##track", t->spec.margin_m, [=](LevelDef& l, double v) {
        apply([v](LevelTrack& tr) { tr.spec.margin_m = std::clamp(v, 0.0, 100.0); })(l, v);
    }, "%.1f");
    numberField("Checkpoints##trackcount", t->spec.checkpoints, [=](LevelDef& l, double v) {
        apply([v](LevelTrack& tr) { tr.spec.checkpoints = static_cast<int>(std::clamp(std::round(v), 2.0, 100.0)); })(l, v);
    }, "%.0f");
    numberField("Spawns##trackcount", t->spec.spawns, [=](LevelDef& l, double v) {
        apply([v](LevelTrack& tr) { tr.spec.spawns = static_cast<int>(std::clamp(std::round(v), 1.0, 32.0)); })(l, v);
    }, "%.0f");
    ImGui::Text("%zu control points, %s", t->spec.controls.size(), t->surface.c_str());
    if (button("Detach track")) {
        doc.edit("detach track", [&](LevelDef& l) { detachTrack(l, id); });
        say("track " + std::to_string(id) + " detached: its objects are plain now");
    }
    ImGui::SameLine();
    if (button("Delete track")) {
        doc.edit("delete track", [&](LevelDef& l) { deleteTrack(l, id); });
        select({});
    }
}

void Editor::Impl::layersPanel() {
    // The level as the frame began, kept alive: a field's edit replaces the
    // document's level while this panel still reads it.
    const std::shared_ptr<const LevelDef> frame_level = doc.shared();
    const LevelDef& level = *frame_level;
    const bool region_selected = selection.size() == 1 && selection[0].kind == ObjectKind::Region;
    ImGui::BeginDisabled(!region_selected);
    if (button("Up")) moveLayer(+1, false);
    ImGui::SameLine();
    if (button("Down")) moveLayer(-1, false);
    ImGui::SameLine();
    if (button("To top")) moveLayer(+1, true);
    ImGui::SameLine();
    if (button("To bottom")) moveLayer(-1, true);
    ImGui::EndDisabled();
    ImGui::PushStyleColor(ImGuiCol_Text, kDimText);
    ImGui::TextWrapped("Top of the paint order first. Ticks: shown, locked (not picked in the view).");
    ImGui::PopStyleColor();
    ImGui::BeginChild("layers", ImVec2(0, 0), true);
    // The tracks first, each a row that selects it whole (issue 35: the
    // layers listed a track's parts as "(unnamed) asphalt").
    for (const LevelTrack& t : levelTracks(level)) {
        const std::vector<ObjectRef> parts = trackObjects(level, t.id);
        const std::vector<TrackSample> centre = sampleCentreline(t.spec.controls, 2.0);
        char label[160];
        std::snprintf(label, sizeof label, "track %d  %s  %zu points, %.0f m%s##track%d", t.id, t.surface.c_str(),
                      t.spec.controls.size(), centre.empty() ? 0.0 : centre.back().s_m, t.lap ? ", the lap" : "", t.id);
        const bool selected = !parts.empty() && inSelection(parts.front());
        if (ImGui::Selectable(label, selected) && !parts.empty()) {
            select({parts.front()});
            say("track " + std::to_string(t.id) + " selected: " + std::to_string(parts.size()) + " parts");
        }
        gui->noteItem(("track " + std::to_string(t.id)).c_str());
    }
    const int n = static_cast<int>(level.regions.size());
    ImGuiListClipper clip;
    clip.Begin(n);
    while (clip.Step())
        for (int row = clip.DisplayStart; row < clip.DisplayEnd; ++row) {
            const int k = n - 1 - row;  // top first
            const auto ku = static_cast<std::size_t>(k);
            const LevelRegion& r = level.regions[ku];
            ImGui::PushID(k);
            bool visible = !regionHidden(r), locked = regionLocked(r);
            if (ImGui::Checkbox("##visible", &visible))
                doc.edit(visible ? "show layer" : "hide layer", [&](LevelDef& l) { setRegionHidden(l.regions[ku], !visible); });
            gui->noteItem(("visible " + std::to_string(k)).c_str());
            ImGui::SameLine();
            if (ImGui::Checkbox("##locked", &locked))
                doc.edit(locked ? "lock layer" : "unlock layer", [&](LevelDef& l) { setRegionLocked(l.regions[ku], locked); });
            gui->noteItem(("locked " + std::to_string(k)).c_str());
            ImGui::SameLine();
            ImGui::ColorButton("##c", imColor(level.surfaces[static_cast<std::size_t>(r.surface)].color),
                               ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
            ImGui::SameLine();
            const bool selected = inSelection({ObjectKind::Region, k});
            // Shown 1-based, as everywhere a designer reads a number; the
            // script's label ("layer K") keeps the JSON index.
            std::string name = r.name;
            if (name.empty())
                if (const int id = madeBy(level, {ObjectKind::Region, k})) {
                    // Which half of the track's ring: its place among the track's regions.
                    int half = 0, halves = 0;
                    for (const ObjectRef& p : trackObjects(level, id))
                        if (p.kind == ObjectKind::Region) {
                            ++halves;
                            if (p.index == k) half = halves;
                        }
                    name = "track " + std::to_string(id) + " surface, part " + std::to_string(half) + " of " +
                           std::to_string(halves);
                }
            const std::string label = std::to_string(k + 1) + "  " + (name.empty() ? std::string("(unnamed)") : name) +
                                      "  " + level.surfaces[static_cast<std::size_t>(r.surface)].name;
            if (ImGui::Selectable(label.c_str(), selected)) {
                if (ImGui::GetIO().KeyShift) {
                    std::vector<ObjectRef> s = selection;
                    s.push_back({ObjectKind::Region, k});
                    select(s);
                } else {
                    select({{ObjectKind::Region, k}});
                }
            }
            gui->noteItem(("layer " + std::to_string(k)).c_str());
            ImGui::PopID();
        }
    ImGui::EndChild();
}

void Editor::Impl::surfacesPanel() {
    // The level as the frame began, kept alive: a field's edit replaces the
    // document's level while this panel still reads it.
    const std::shared_ptr<const LevelDef> frame_level = doc.shared();
    const LevelDef& level = *frame_level;
    ImGui::TextWrapped("The paint for new regions; with the select tool, a click also paints the selected regions.");
    const std::size_t builtins = builtinSurfaces().size();
    for (std::size_t k = 0; k < level.surfaces.size(); ++k) {
        const SurfaceDef& s = level.surfaces[k];
        ImGui::PushID(static_cast<int>(k));
        ImGui::ColorButton("##c", imColor(s.color), ImGuiColorEditFlags_NoTooltip, ImVec2(18, 18));
        ImGui::SameLine();
        const bool own = k >= builtins || !(s == builtinSurfaces()[k]);
        char label[128];
        std::snprintf(label, sizeof label, "%-14s mu %.2f  rr %.3f%s%s", s.name.c_str(), s.adhesion, s.rolling_resistance,
                      s.sink_drag_per_mps > 0.0 ? "  sinks" : "", own ? (k >= builtins ? "  (level's own)" : "  (changed)") : "");
        if (ImGui::Selectable(label, static_cast<int>(k) == paint_surface)) {
            paint_surface = static_cast<int>(k);
            // With the select tool the selected regions take the paint too, a
            // track's whole ring at once (issue 35: one half of a selected
            // track's ring took it, silently); with a drawing tool, or with
            // no region selected, it is only the paint for the next shape.
            // The status line says which it was.
            const std::vector<ObjectRef> objs = tool == Tool::Select ? selection : std::vector<ObjectRef>{};
            const RepaintResult painted = repaintTargets(doc.level(), objs);
            if (painted.any()) {
                const std::string what = repaintText(painted);
                doc.edit("paint " + what + " " + s.name, [&](LevelDef& l) { repaint(l, objs, static_cast<int>(k)); });
                say("painted " + what + " " + s.name + " (Ctrl+Z undoes it); " + s.name + " is the paint for new shapes too");
            } else {
                say(s.name + " is the paint for new shapes" +
                    (selection.empty() ? std::string() : std::string(" (no region selected to repaint)")));
            }
        }
        gui->noteItem(("paint " + s.name).c_str());
        ImGui::PopID();
    }
}

void Editor::Impl::backgroundFields() {
    // A picture to trace from, kept as the level's editor note.
    // The level as the frame began, kept alive: a field's edit replaces the
    // document's level while this panel still reads it.
    const std::shared_ptr<const LevelDef> frame_level = doc.shared();
    const LevelDef& level = *frame_level;
    ImGui::TextUnformatted("Background image (PNG, to trace from)");
    const std::optional<LevelBackground> bg = levelBackground(level);
    const LevelBackground b = bg.value_or(LevelBackground{});
    auto setBg = [](const std::function<void(LevelBackground&)>& change) {
        return [change](LevelDef& l) {
            LevelBackground now = levelBackground(l).value_or(LevelBackground{});
            change(now);
            setLevelBackground(l, now);
        };
    };
    textField("File##background", b.file, [=](LevelDef& l, const std::string& t) { setBg([&](LevelBackground& x) { x.file = t; })(l); });
    if (bg) {
        pointField("Top left (m)##background", b.origin,
                   [=](LevelDef& l, Vec2 v) { setBg([&](LevelBackground& x) { x.origin = v; })(l); });
        numberField("m per pixel##background", b.metres_per_pixel,
                    [=](LevelDef& l, double v) { setBg([&](LevelBackground& x) { x.metres_per_pixel = std::clamp(v, 0.001, 100.0); })(l); });
        numberField("Opacity##background", b.opacity,
                    [=](LevelDef& l, double v) { setBg([&](LevelBackground& x) { x.opacity = std::clamp(v, 0.0, 1.0); })(l); }, "%.2f");
        if (!background.error.empty()) ImGui::TextColored(kProblemText, "%s", background.error.c_str());
        else if (background.texture)
            ImGui::TextColored(kDimText, "%d x %d px, %.0f x %.0f m", background.width, background.height,
                               background.width * b.metres_per_pixel, background.height * b.metres_per_pixel);
        if (button("Remove background")) doc.edit("remove background", [](LevelDef& l) { setLevelBackground(l, std::nullopt); });
    }
    ImGui::Separator();
}

void Editor::Impl::targetTimeFields() {
    // The medals `traction play` shows and judges a lap by (the level's
    // "target_times"): set from the predicted lap, or typed.
    const std::shared_ptr<const LevelDef> frame_level = doc.shared();
    const LevelDef& level = *frame_level;
    ImGui::TextUnformatted("Target times (medals in traction play)");
    if (button("Set target times")) setTargetTimes();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("From the lap traction laptime predicts for the test-drive vehicle:\n"
                          "gold 1.06x, silver 1.2x, bronze 1.5x, each up to the next 0.1 s");
    if (level.target_times) {
        const LevelTargetTimes& t = *level.target_times;
        auto setTime = [](double LevelTargetTimes::*field) {
            return [field](LevelDef& l, double v) {
                if (l.target_times) (*l.target_times).*field = v;
            };
        };
        numberField("Gold (s)", t.gold_s, setTime(&LevelTargetTimes::gold_s));
        numberField("Silver (s)", t.silver_s, setTime(&LevelTargetTimes::silver_s));
        numberField("Bronze (s)", t.bronze_s, setTime(&LevelTargetTimes::bronze_s));
        if (t.predicted_lap_s > 0.0)
            ImGui::TextColored(kDimText, "from a predicted lap of %.2f s%s%s", t.predicted_lap_s,
                               t.vehicle.empty() ? "" : " with ", t.vehicle.c_str());
        if (button("Remove target times")) doc.edit("remove target times", [](LevelDef& l) { l.target_times.reset(); });
    } else {
        ImGui::TextColored(kDimText, "none: play shows no medals");
    }
    ImGui::Separator();
}

void Editor::Impl::levelPanel() {
    // The level as the frame began, kept alive: a field's edit replaces the
    // document's level while this panel still reads it.
    const std::shared_ptr<const LevelDef> frame_level = doc.shared();
    const LevelDef& level = *frame_level;
    textField("Level name", level.name, [](LevelDef& l, const std::string& t) { l.name = t; });
    ImGui::SetNextItemWidth(200.0f);
    if (ImGui::BeginCombo("Default surface", level.surfaces[static_cast<std::size_t>(level.default_surface)].name.c_str())) {
        for (std::size_t k = 0; k < level.surfaces.size(); ++k) {
            const std::string l = level.surfaces[k].name + "##def" + std::to_string(k);
            if (ImGui::Selectable(l.c_str(), static_cast<int>(k) == level.default_surface))
                doc.edit("set default surface", [&](LevelDef& lv) { lv.default_surface = static_cast<int>(k); });
            gui->noteItem(("default " + level.surfaces[k].name).c_str());
        }
        ImGui::EndCombo();
    }
    gui->noteItem("Default surface");
    ImGui::Separator();
    targetTimeFields();
    backgroundFields();
    ImGui::TextWrapped("Surfaces (a built-in's values can be changed for this level)");
    const std::size_t builtins = builtinSurfaces().size();
    for (std::size_t k = 0; k < level.surfaces.size(); ++k) {
        const SurfaceDef& s = level.surfaces[k];
        const bool added = k >= builtins;
        const bool changed_builtin = !added && !(s == builtinSurfaces()[k]);
        ImGui::PushID(static_cast<int>(k));
        const std::string node = s.name + (added ? "  (level's own)" : changed_builtin ? "  (changed)" : "");
        const bool open = ImGui::TreeNode("surface", "%s", node.c_str());
        gui->noteItem(("surface node " + s.name).c_str());
        if (open) {
            numberField("Adhesion", s.adhesion, [k](LevelDef& l, double v) { l.surfaces[k].adhesion = v; });
            numberField("Rolling resistance", s.rolling_resistance, [k](LevelDef& l, double v) { l.surfaces[k].rolling_resistance = v; }, "%.4f");
            numberField("Sink drag (1/(m/s))", s.sink_drag_per_mps, [k](LevelDef& l, double v) { l.surfaces[k].sink_drag_per_mps = v; }, "%.4f");
            // Issue 10: μ_road of a locked or spinning tyre; 0 gives 0.88 × adhesion.
            numberField("Sliding adhesion (0: 0.88 x)", s.sliding_adhesion, [k](LevelDef& l, double v) { l.surfaces[k].sliding_adhesion = v; });
            float rgb[3] = {s.color.r / 255.0f, s.color.g / 255.0f, s.color.b / 255.0f};
            const bool edited = ImGui::ColorEdit3("Colour", rgb, ImGuiColorEditFlags_Uint8);
            gui->noteItem("Colour");
            if (ImGui::IsItemActivated()) doc.beginGesture("set colour");
            if (edited)
                doc.updateGesture([&](LevelDef& l) {
                    auto c8 = [](float f) { return static_cast<std::uint8_t>(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f)); };
                    l.surfaces[k].color = {c8(rgb[0]), c8(rgb[1]), c8(rgb[2])};
                });
            if (ImGui::IsItemDeactivated()) doc.endGesture();
            if (changed_builtin && ImGui::SmallButton("reset to built-in"))
                doc.edit("reset surface", [&](LevelDef& l) { l.surfaces[k] = builtinSurfaces()[k]; });
            if (added && ImGui::SmallButton("remove")) {
                bool ok = false;
                doc.edit("remove surface", [&](LevelDef& l) { ok = removeSurface(l, static_cast<int>(k)); });
                if (!ok) say("surface " + s.name + " is in use (by a region or as the default)");
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    ImGui::Separator();
    ImGui::SetNextItemWidth(140.0f);
    ImGui::InputText("##newsurface", &new_surface_name);
    gui->noteItem("new surface name");
    ImGui::SameLine();
    if (ImGui::Button("Add surface")) {
        std::string n = new_surface_name;
        bool ok = !n.empty();
        for (char ch : n) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
        if (!ok) {
            say("a surface name uses letters, digits and _");
        } else if (level.findSurface(n) >= 0) {
            say("the level has a surface \"" + n + "\" already");
        } else {
            SurfaceDef s = level.surfaces[static_cast<std::size_t>(paint_surface)];  // start from the paint
            s.name = n;
            int at = 0;
            doc.edit("add surface " + n, [&](LevelDef& l) { at = addSurface(l, s); });
            paint_surface = at;
            new_surface_name.clear();
            say("added surface " + n + " (a copy of the paint surface; set its values above)");
        }
    }
    gui->noteItem("Add surface");
}

void Editor::Impl::checkPanel() {
    const int w = frame->width(), h = frame->height();
    const float top = static_cast<float>(kMenuHeight) + std::floor(static_cast<float>(h - kMenuHeight - kStatusHeight) * 0.64f);
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(w - kSidePanelWidth), top));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kSidePanelWidth), static_cast<float>(h - kStatusHeight) - top));
    const auto& problems = doc.problems();
    const auto& warnings = doc.warnings();
    const std::vector<DesignWarning> designer = checks();
    const std::size_t n_warnings = warnings.size() + designer.size();
    char title[96];
    std::snprintf(title, sizeof title, "Check: %zu problem%s, %zu warning%s###check", problems.size(),
                  problems.size() == 1 ? "" : "s", n_warnings, n_warnings == 1 ? "" : "s");
    ImGui::Begin(title, nullptr, kPanelFlags);
    if (problems.empty() && n_warnings == 0) ImGui::TextColored(kDimText, "traction check finds nothing wrong.");
    auto entry = [&](const std::string& where, const std::string& text, const ImVec4& color, int k, const char* kind,
                     const Vec2* look = nullptr) {
        // A selectable row as tall as the wrapped message, the message over it.
        const float wrap = ImGui::GetContentRegionAvail().x;
        const ImVec2 size = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
        const ImVec2 at = ImGui::GetCursorPos();
        const std::string id = std::string("##") + kind + std::to_string(k);
        const bool clicked = ImGui::Selectable(id.c_str(), false, ImGuiSelectableFlags_AllowItemOverlap, ImVec2(0.0f, size.y));
        gui->noteItem((std::string(kind) + " " + std::to_string(k)).c_str());
        ImGui::SetCursorPos(at);
        ImGui::PushStyleColor(ImGuiCol_Text, color);
        ImGui::PushTextWrapPos(at.x + wrap);
        ImGui::TextUnformatted(text.c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopStyleColor();
        if (clicked) {
            if (auto ref = objectAtPointer(where); ref && exists(doc.level(), *ref)) {
                select({*ref});
                centreOn(objectCenter(doc.level(), *ref));
                panel_tab_request = 0;
            }
            if (look) centreOn(*look);  // the place itself (a crossing, a stretch of the racing line)
        }
    };
    for (std::size_t k = 0; k < problems.size(); ++k)
        entry(problems[k].where(), problems[k].where() + ": " + problems[k].detail(), kProblemText, static_cast<int>(k), "problem");
    for (std::size_t k = 0; k < warnings.size(); ++k)
        entry(warnings[k].where, warnings[k].where + ": " + warnings[k].detail, kWarningText, static_cast<int>(k), "warning");
    // The designer's checks (level_checks.hpp): "check K" in scripts.
    for (std::size_t k = 0; k < designer.size(); ++k)
        entry(designer[k].where, (designer[k].where.empty() ? "" : designer[k].where + ": ") + designer[k].detail,
              kWarningText, static_cast<int>(k), "check", &designer[k].at);
    ImGui::End();
}

void Editor::Impl::statusBar() {
    const int w = frame->width(), h = frame->height();
    ImGui::SetNextWindowPos(ImVec2(0.0f, static_cast<float>(h - kStatusHeight)));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(w), static_cast<float>(kStatusHeight)));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 4));
    ImGui::Begin("##status", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    const std::string where = cursorReport();
    ImGui::Text("%-64s", where.c_str());
    ImGui::SameLine();
    ImGui::TextColored(kDimText, "%.2f px/m  grid %s m%s", view.pixels_per_metre, fmtNumber(grid).c_str(), snap ? " snap" : "");
    if (show_frame_time) {
        ImGui::SameLine();
        ImGui::TextColored(kDimText, "frame %.1f ms", frame_ms);
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(status.c_str());
    ImGui::End();
    ImGui::PopStyleVar();
}

// ---- files and dialogs ------------------------------------------------------------

void Editor::Impl::saveDocument() {
    if (doc.path().empty()) {
        requestSaveAs();
        return;
    }
    std::string error;
    if (!doc.save(error)) {
        say(error);
        modal = Modal::Message;
        modal_text = error;
        return;
    }
    const std::size_t n = doc.problems().size();
    say("saved " + doc.path() + (n ? " (with " + std::to_string(n) + " problem(s): traction check will refuse it)" : ""));
}

void Editor::Impl::requestSaveAs() {
    modal = Modal::SaveAs;
    path_input = doc.path().empty() ? "level.json" : doc.path();
}

void Editor::Impl::askUnsaved(AfterUnsaved then) {
    after_unsaved = then;
    if (doc.modified()) {
        modal = Modal::Unsaved;
        return;
    }
    doAfterUnsaved();
}

void Editor::Impl::doAfterUnsaved() {
    const AfterUnsaved then = after_unsaved;
    after_unsaved = AfterUnsaved::None;
    switch (then) {
        case AfterUnsaved::Quit: quit = true; break;
        case AfterUnsaved::New: newDocument(); break;
        case AfterUnsaved::Open:
            modal = Modal::Open;
            path_input = open_next.empty() ? doc.path() : open_next;
            open_next.clear();
            break;
        case AfterUnsaved::None: break;
    }
}

void Editor::Impl::newDocument() {
    doc = EditorDocument(newLevel("new level"), "", "new level");
    select({});
    draft.clear();
    fitLevel();
    say("a new level: paint it, then Save As");
}

void Editor::Impl::remember(const std::string& path) {
    recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
    recent.insert(recent.begin(), path);
    if (recent.size() > 8) recent.resize(8);
}

void Editor::Impl::openFile(const std::string& path) {
    try {
        doc = EditorDocument::open(path);
    } catch (const std::exception& e) {
        modal = Modal::Message;
        modal_text = e.what();
        say(e.what());
        return;
    }
    select({});
    draft.clear();
    fitLevel();
    if (!doc.path().empty()) remember(doc.path());
    say("opened " + doc.label() + (doc.problems().empty() ? "" : " with " + std::to_string(doc.problems().size()) + " problem(s)"));
}

void Editor::Impl::modals() {
    if (modal == Modal::None) {
        modal_opened = false;
        return;
    }
    const char* titles[] = {"", "Open level", "Save level as", "Save test drive as replay", "Unsaved changes", "Message"};
    const char* title = titles[static_cast<int>(modal)];
    if (!modal_opened) {
        ImGui::OpenPopup(title);
        modal_opened = true;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    auto close = [&] {
        modal = Modal::None;
        modal_opened = false;
        ImGui::CloseCurrentPopup();
    };
    switch (modal) {
        case Modal::Open:
        case Modal::SaveAs:
        case Modal::SaveReplay: {
            ImGui::TextUnformatted(modal == Modal::Open ? "Level file (or a bundled name such as city):" : "File:");
            if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
            ImGui::SetNextItemWidth(420.0f);
            const bool enter = ImGui::InputText("##path", &path_input, ImGuiInputTextFlags_EnterReturnsTrue);
            gui->noteItem("path");
            // The folder's files (a click takes one, a folder goes into it)
            // and, to open, the files opened or saved lately.
            const FolderListing listing = listFolder(path_input);
            ImGui::BeginChild("files", ImVec2(420.0f, 160.0f), true);
            for (const std::string& name : listing.entries) {
                if (ImGui::Selectable(name.c_str(), false, ImGuiSelectableFlags_DontClosePopups)) {
                    if (name == "../") path_input = listing.folder + "../";
                    else path_input = listing.folder + name;
                }
                gui->noteItem(("file " + name).c_str());
            }
            ImGui::EndChild();
            if (modal == Modal::Open && !recent.empty()) {
                ImGui::TextColored(kDimText, "Recent:");
                for (const std::string& r : recent) {
                    // (A selectable closes its popup unless told not to.)
                    if (ImGui::Selectable(r.c_str(), false, ImGuiSelectableFlags_DontClosePopups)) path_input = r;
                    gui->noteItem(("recent " + r).c_str());
                }
            }
            const bool ok = ImGui::Button("OK") || enter;
            gui->noteItem("OK");
            ImGui::SameLine();
            const bool cancel = ImGui::Button("Cancel");
            gui->noteItem("Cancel");
            if (ok && !path_input.empty()) {
                const Modal which = modal;
                close();
                if (which == Modal::Open) openFile(path_input);
                else if (which == Modal::SaveReplay) saveDriveReplay(path_input);
                else {
                    std::string error;
                    if (doc.saveAs(path_input, error)) {
                        say("saved " + doc.path());
                        remember(doc.path());
                        if (after_unsaved != AfterUnsaved::None) doAfterUnsaved();
                    } else {
                        say(error);
                        modal = Modal::Message;
                        modal_text = error;
                    }
                }
            } else if (cancel) {
                after_unsaved = AfterUnsaved::None;
                close();
            }
            break;
        }
        case Modal::Unsaved: {
            ImGui::Text("%s has unsaved changes.", doc.level().name.empty() ? "The level" : doc.level().name.c_str());
            const bool save = ImGui::Button("Save");
            gui->noteItem("Save");
            ImGui::SameLine();
            const bool discard = ImGui::Button("Discard");
            gui->noteItem("Discard");
            ImGui::SameLine();
            const bool cancel = ImGui::Button("Cancel");
            gui->noteItem("Cancel");
            if (save) {
                close();
                if (doc.path().empty()) {
                    requestSaveAs();  // then carries on with after_unsaved
                } else {
                    std::string error;
                    if (doc.save(error)) {
                        say("saved " + doc.path());
                        doAfterUnsaved();
                    } else {
                        say(error);
                        modal = Modal::Message;
                        modal_text = error;
                        after_unsaved = AfterUnsaved::None;
                    }
                }
            } else if (discard) {
                close();
                doAfterUnsaved();
            } else if (cancel) {
                after_unsaved = AfterUnsaved::None;
                close();
            }
            break;
        }
        case Modal::Message: {
            ImGui::PushTextWrapPos(480.0f);
            ImGui::TextUnformatted(modal_text.c_str());
            ImGui::PopTextWrapPos();
            if (button("OK")) close();
            break;
        }
        case Modal::None: break;
    }
    ImGui::EndPopup();
}

}  // namespace traction::editor
