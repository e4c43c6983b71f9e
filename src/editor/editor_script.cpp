// Scripts: the editor driven headless by synthetic events. Each command turns
// into the SDL events a person's mouse and keyboard would make (pushed with
// SDL_PushEvent, so they go through exactly the code real ones do), with a
// frame drawn after each event so ImGui sees hovers and clicks as it would
// live. World points are turned into window pixels through the current view.
// The commands are listed in docs/editor.md, "Scripts".
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <utility>
#include <stdexcept>

#include "editor_impl.hpp"

namespace traction::editor {

namespace {

struct ScriptError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    std::string w;
    while (in >> w) out.push_back(w);
    return out;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

double number(const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end || !std::isfinite(v)) throw ScriptError("\"" + s + "\" is not a number");
    return v;
}

// The most frames one `frame N` runs: 100,000 (28 minutes at 60 frames a
// second), so a script cannot ask for a run without end.
constexpr long long kMaxScriptFrames = 100000;
// The longest `wait` for a test run, ms.
constexpr Uint64 kMaxWaitMs = 600000;

// A whole number within [lo, hi], checked before any cast (issue 24: `frame
// 1e10` or `expect selection -1` cast out of range, undefined behaviour).
long long integer(const std::string& s, long long lo, long long hi, const char* what) {
    const double v = number(s);
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
        throw ScriptError(std::string(what) + " must be a whole number within [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + s);
    return static_cast<long long>(v);
}

Uint8 buttonNamed(const std::string& s) {
    if (s == "left") return SDL_BUTTON_LEFT;
    if (s == "middle") return SDL_BUTTON_MIDDLE;
    if (s == "right") return SDL_BUTTON_RIGHT;
    throw ScriptError("\"" + s + "\" is not a mouse button (left, middle, right)");
}

// "ctrl+shift+z" → the key and its modifiers.
void parseCombo(const std::string& combo, SDL_Keycode& key, Uint16& mod) {
    mod = 0;
    std::string rest = combo;
    for (;;) {
        const auto plus = rest.find('+');
        if (plus == std::string::npos || plus == 0 || plus + 1 == rest.size()) break;
        std::string m = rest.substr(0, plus);
        std::transform(m.begin(), m.end(), m.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (m == "ctrl") mod |= KMOD_LCTRL;
        else if (m == "shift") mod |= KMOD_LSHIFT;
        else if (m == "alt") mod |= KMOD_LALT;
        else throw ScriptError("\"" + m + "\" is not a modifier (ctrl, shift, alt)");
        rest = rest.substr(plus + 1);
    }
    key = SDL_GetKeyFromName(rest.c_str());
    if (key == SDLK_UNKNOWN) throw ScriptError("unknown key \"" + rest + "\" (SDL key names: a, Return, Delete, F5, Up …)");
}

}  // namespace

namespace {

class ScriptRunner {
public:
    explicit ScriptRunner(Editor::Impl& m) : m_(m) {}

    void run(const std::string& raw) {
        const std::string line = trim(raw);
        if (line.empty() || line[0] == '#') return;
        const std::vector<std::string> w = words(line);
        const std::string& cmd = w[0];
        const std::string rest = trim(line.substr(cmd.size()));
        if (cmd == "wait") waitRun();
        else if (cmd == "frame") frames(w.size() > 1 ? static_cast<int>(integer(w[1], 0, kMaxScriptFrames, "frame's count")) : 1);
        else if (cmd == "tool") tool(need(w, 2, "tool NAME")[1]);
        else if (cmd == "move") motion(px(w, 1));
        else if (cmd == "down" || cmd == "up") {
            const Px p = px(w, 1);
            const Uint8 b = w.size() > 3 ? buttonNamed(w[3]) : SDL_BUTTON_LEFT;
            motion(p);
            button(cmd == "down", b, p);
        } else if (cmd == "click") click(px(w, 1), modifiers(w, 3));
        else if (cmd == "drag") drag(px(w, 1), px(w, 3), modifiers(w, 5));
        else if (cmd == "wheel") {
            need(w, 2, "wheel N [X Y]");
            if (w.size() >= 4) motion(px(w, 2));
            SDL_Event e{};
            e.type = SDL_MOUSEWHEEL;
            e.wheel.windowID = windowId();
            e.wheel.y = static_cast<Sint32>(integer(w[1], -1000, 1000, "wheel's steps"));
            push(e);
        } else if (cmd == "key") key(need(w, 2, "key KEY (e.g. key ctrl+z)")[1]);
        else if (cmd == "hold" || cmd == "release") {
            SDL_Keycode k = SDLK_UNKNOWN;
            Uint16 mod = 0;
            parseCombo(need(w, 2, "hold|release KEY")[1], k, mod);
            keyEvent(cmd == "hold", k, mod);
        }
        else if (cmd == "type") type(rest);
        else if (cmd == "press") press(rest);
        else if (cmd == "field") field(rest);
        else if (cmd == "pixel-click")
            click(Px{static_cast<int>(integer(need(w, 3, "pixel-click PX PY")[1], -100000, 100000, "a pixel")),
                     static_cast<int>(integer(w[2], -100000, 100000, "a pixel"))},
                  {});
        else if (cmd == "view") {
            need(w, 4, "view CX CY PX_PER_M");
            // Checked before it is used (issue 24: a zoom of -1 was kept after
            // the error and the grid loop then never ended).
            const double zoom = number(w[3]);
            if (!(zoom > 0.0)) throw ScriptError("the zoom must be > 0 px/m");
            m_.view.pixels_per_metre = zoom;
            m_.view.top_left = {0.0, 0.0};
            m_.centreOn({number(w[1]), number(w[2])});
            m_.runFrame();
        } else if (cmd == "screenshot") {
            if (rest.empty()) throw ScriptError("screenshot needs a PATH");
            m_.frame->savePng(rest);
        } else if (cmd == "expect") expect(w, rest);
        else if (cmd == "echo") m_.say(rest);
        else throw ScriptError("unknown command \"" + cmd + "\"");
    }

private:
    struct Px {
        int x, y;
    };
    Editor::Impl& m_;

    static const std::vector<std::string>& need(const std::vector<std::string>& w, std::size_t n, const char* usage) {
        if (w.size() < n) throw ScriptError(std::string("usage: ") + usage);
        return w;
    }
    Uint32 windowId() const { return SDL_GetWindowID(m_.window); }
    void push(SDL_Event& e) {
        SDL_PushEvent(&e);
        m_.runFrame();
    }
    void frames(int n) {
        for (int i = 0; i < n; ++i) m_.runFrame();
    }
    // Frames until the test run (F6, F7) is over: its summary is then the
    // last message. Bounded, as `frame` is.
    void waitRun() {
        const Uint64 start = SDL_GetTicks64();
        while (m_.test_run) {
            if (SDL_GetTicks64() - start > kMaxWaitMs)
                throw ScriptError("the test run did not end within " + std::to_string(kMaxWaitMs / 1000) + " s");
            m_.runFrame();
            if (m_.test_run && !m_.test_run->done()) SDL_Delay(2);  // the worker has the core
        }
    }
    Px px(const std::vector<std::string>& w, std::size_t at) const {
        if (w.size() < at + 2) throw ScriptError("\"" + w[0] + "\" needs a point X Y (metres)");
        const render::PointF p = m_.view.toScreen({number(w[at]), number(w[at + 1])});
        if (!(std::fabs(p.x) < 1e6f && std::fabs(p.y) < 1e6f)) throw ScriptError("the point is far outside the window");
        return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
    }
    std::vector<std::string> modifiers(const std::vector<std::string>& w, std::size_t from) const {
        return std::vector<std::string>(w.begin() + static_cast<std::ptrdiff_t>(std::min(from, w.size())), w.end());
    }
    Uint32 buttonsHeld = 0;
    void motion(Px p) {
        SDL_Event e{};
        e.type = SDL_MOUSEMOTION;
        e.motion.windowID = windowId();
        e.motion.x = p.x;
        e.motion.y = p.y;
        e.motion.state = buttonsHeld;
        push(e);
    }
    void button(bool down, Uint8 b, Px p) {
        SDL_Event e{};
        e.type = down ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
        e.button.windowID = windowId();
        e.button.button = b;
        e.button.state = down ? SDL_PRESSED : SDL_RELEASED;
        e.button.clicks = 1;
        e.button.x = p.x;
        e.button.y = p.y;
        if (down) buttonsHeld |= SDL_BUTTON(b);
        else buttonsHeld &= ~SDL_BUTTON(b);
        push(e);
        // ImGui lets go of a pressed widget during the frame after the release;
        // a person's next key comes later than that, and so does the script's.
        if (!down) m_.runFrame();
    }
    void keyEvent(bool down, SDL_Keycode k, Uint16 mod) {
        SDL_Event e{};
        e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
        e.key.windowID = windowId();
        e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
        e.key.keysym.sym = k;
        e.key.keysym.scancode = SDL_GetScancodeFromKey(k);
        e.key.keysym.mod = mod;
        push(e);
    }
    // Modifier keys held round an action, as a hand would.
    template <typename Action>
    void withMods(const std::vector<std::string>& mods, Uint8& b, Action act) {
        Uint16 mod = 0;
        std::vector<SDL_Keycode> held;
        for (const std::string& s : mods) {
            if (s == "shift") {
                mod |= KMOD_LSHIFT;
                held.push_back(SDLK_LSHIFT);
            } else if (s == "ctrl") {
                mod |= KMOD_LCTRL;
                held.push_back(SDLK_LCTRL);
            } else if (s == "alt") {
                mod |= KMOD_LALT;
                held.push_back(SDLK_LALT);
            } else if (s == "space") {
                held.push_back(SDLK_SPACE);
            } else {
                b = buttonNamed(s);
                continue;
            }
            keyEvent(true, held.back(), mod);
        }
        act();
        for (auto it = held.rbegin(); it != held.rend(); ++it) {
            if (*it == SDLK_LSHIFT) mod &= static_cast<Uint16>(~KMOD_LSHIFT);
            if (*it == SDLK_LCTRL) mod &= static_cast<Uint16>(~KMOD_LCTRL);
            if (*it == SDLK_LALT) mod &= static_cast<Uint16>(~KMOD_LALT);
            keyEvent(false, *it, mod);
        }
    }
    void click(Px p, const std::vector<std::string>& mods) {
        Uint8 b = SDL_BUTTON_LEFT;
        withMods(mods, b, [&] {
            motion(p);
            button(true, b, p);
            button(false, b, p);
        });
    }
    void drag(Px a, Px b, const std::vector<std::string>& mods) {
        Uint8 btn = SDL_BUTTON_LEFT;
        withMods(mods, btn, [&] {
            motion(a);
            button(true, btn, a);
            constexpr int kSteps = 8;
            for (int i = 1; i <= kSteps; ++i)
                motion({a.x + (b.x - a.x) * i / kSteps, a.y + (b.y - a.y) * i / kSteps});
            button(false, btn, b);
        });
    }
    // The modifiers go down first and up last, each its own key event, as
    // they do under a hand (ImGui ignores typed text while Ctrl is held).
    void key(const std::string& combo) {
        SDL_Keycode k = SDLK_UNKNOWN;
        Uint16 mod = 0;
        parseCombo(combo, k, mod);
        const std::pair<Uint16, SDL_Keycode> keys[] = {
            {KMOD_LCTRL, SDLK_LCTRL}, {KMOD_LSHIFT, SDLK_LSHIFT}, {KMOD_LALT, SDLK_LALT}};
        Uint16 held = 0;
        for (const auto& [m, code] : keys)
            if (mod & m) {
                held = static_cast<Uint16>(held | m);
                keyEvent(true, code, held);
            }
        keyEvent(true, k, mod);
        keyEvent(false, k, mod);
        for (auto it = std::rbegin(keys); it != std::rend(keys); ++it)
            if (mod & it->first) {
                held = static_cast<Uint16>(held & ~it->first);
                keyEvent(false, it->second, held);
            }
    }
    void type(const std::string& text) {
        // SDL carries text in pieces of at most 31 bytes.
        for (std::size_t at = 0; at < text.size(); at += 24) {
            SDL_Event e{};
            e.type = SDL_TEXTINPUT;
            e.text.windowID = windowId();
            const std::string piece = text.substr(at, 24);
            std::copy(piece.begin(), piece.end(), e.text.text);
            e.text.text[piece.size()] = '\0';
            push(e);
        }
    }
    void tool(const std::string& name) {
        for (const ToolInfo& t : toolTable())
            if (name == t.name) {
                key(SDL_GetKeyName(t.key));
                return;
            }
        std::string names;
        for (const ToolInfo& t : toolTable()) names += std::string(names.empty() ? "" : ", ") + t.name;
        throw ScriptError("unknown tool \"" + name + "\" (" + names + ")");
    }
    Px widget(const std::string& label) {
        if (label.empty()) throw ScriptError("which widget? (its label)");
        m_.runFrame();  // the panels as they are now
        const auto r = m_.gui->itemRect(label);
        if (!r) throw ScriptError("no widget \"" + label + "\" on screen");
        return {r->x + r->w / 2, r->y + r->h / 2};
    }
    void press(const std::string& label) { click(widget(label), {}); }
    // Clicks into the field's first box (its label is to the right), replaces
    // what is there; values for a field of several boxes (a point: X Y) go one
    // a box, Tab between them.
    void field(const std::string& spec) {
        const auto eq = spec.find(" = ");
        if (eq == std::string::npos) throw ScriptError("usage: field LABEL = VALUE [VALUE]");
        const std::string label = trim(spec.substr(0, eq));
        std::vector<std::string> values = words(spec.substr(eq + 3));
        const bool numbers = values.size() > 1 && std::all_of(values.begin(), values.end(), [](const std::string& v) {
                                 char* end = nullptr;
                                 std::strtod(v.c_str(), &end);
                                 return !v.empty() && *end == '\0';
                             });
        if (!numbers) values = {trim(spec.substr(eq + 3))};  // one text, spaces and all
        widget(label);
        const render::RectI r = *m_.gui->itemRect(label);
        click(Px{r.x + std::min(24, r.w / 2), r.y + r.h / 2}, {});
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0) {  // the next box: clicked where the field notes it, else a Tab
                const std::string next = label + " [" + std::to_string(i) + "]";
                if (const auto box = m_.gui->itemRect(next))
                    click(Px{box->x + std::min(24, box->w / 2), box->y + box->h / 2}, {});
                else
                    key("Tab");
            }
            key("ctrl+a");
            type(values[i]);
        }
        key("Return");
    }
    void expect(const std::vector<std::string>& w, const std::string& rest) {
        need(w, 3, "expect problems|warnings|selection N, expect modified|driving yes|no, expect message|cursor TEXT");
        const std::string& what = w[1];
        auto count = [&](std::size_t have) {
            const auto want = static_cast<std::size_t>(integer(w[2], 0, 1000000000, "the count"));
            if (have != want)
                throw ScriptError("expected " + w[2] + " " + what + ", have " + std::to_string(have));
        };
        if (what == "problems") count(m_.doc.problems().size());
        else if (what == "warnings") count(m_.doc.warnings().size() + m_.checks().size());
        else if (what == "selection") count(m_.selection.size());
        else if (what == "driving") {
            const bool want = w[2] == "yes";
            if ((m_.drive != nullptr) != want) throw ScriptError(std::string("expected ") + (want ? "a test drive" : "no test drive"));
        }
        else if (what == "modified") {
            const bool want = w[2] == "yes";
            if (m_.doc.modified() != want) throw ScriptError(std::string("expected the level ") + (want ? "" : "not ") + "to be modified");
        } else if (what == "cursor") {
            const std::string text = trim(rest.substr(what.size()));
            const std::string report = m_.cursorReport();
            if (report.find(text) == std::string::npos)
                throw ScriptError("expected the status bar's cursor report to have \"" + text + "\", it is \"" + report + "\"");
        } else if (what == "message") {
            const std::string text = trim(rest.substr(what.size()));
            if (m_.status.find(text) == std::string::npos)
                throw ScriptError("expected a message with \"" + text + "\", the last is \"" + m_.status + "\"");
        } else {
            throw ScriptError("cannot expect \"" + what + "\"");
        }
    }
};

}  // namespace

bool Editor::runScript(const std::string& text, const std::string& label, std::string& error) {
    ScriptRunner runner(*impl_);
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        try {
            runner.run(line);
        } catch (const std::exception& e) {
            error = label + ":" + std::to_string(n) + ": " + e.what();
            return false;
        }
        if (impl_->quit) break;
    }
    return true;
}

}  // namespace traction::editor
