// Editor scripts (docs/editor.md, "Scripts"; issue 24): a headless editor on
// the city, 320×240, runs the input as a script. It may fail, with
// "fuzz.txt:LINE: …", or succeed; never crash, hang, grow without bound (the
// run's -rss_limit_mb and -timeout), throw, or leave a level whose save does
// not read back (when it has no problems). The input is kept in bounds the
// script language leaves open, so a run stays quick and writes nothing
// outside the fuzzer's scratch folder: at most 24 lines, `frame` at most 20,
// no `screenshot`, and no '/' anywhere (file names typed into a Save dialog
// land in the working folder).
#include <SDL.h>

#include <memory>
#include <sstream>

#include "fuzz_common.hpp"
#include "traction/editor/editor.hpp"
#include "traction/level_io.hpp"

namespace {

bool inBounds(const std::string& text) {
    if (text.find('/') != std::string::npos || text.find('\0') != std::string::npos) return false;
    std::istringstream in(text);
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) {
        if (++lines > 24) return false;
        std::istringstream words(line);
        std::string cmd, arg;
        words >> cmd >> arg;
        if (cmd == "screenshot") return false;
        if (cmd == "frame" && !arg.empty() && (arg.size() > 2 || arg.find_first_not_of("0123456789") != std::string::npos ||
                                               std::stoi(arg) > 20))
            return false;
    }
    return true;
}

const traction::LevelDef& city() {
    static const traction::LevelDef level = traction::loadLevelFile(TRACTION_FUZZ_DATA_DIR "/city.json");
    return level;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    SDL_setenv("SDL_VIDEODRIVER", "dummy", 1);
    SDL_setenv("SDL_AUDIODRIVER", "dummy", 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string script = traction::fuzz::text(data, size);
    if (!inBounds(script)) return -1;  // not added to the corpus
    return traction::fuzz::run([&] {
        traction::editor::EditorOptions o;
        o.width = 320;
        o.height = 240;
        o.headless = true;
        traction::editor::Editor ed(traction::editor::EditorDocument(city(), "", "fuzz.json"), o);
        std::string error;
        traction::fuzz::require(ed.start(error));
        if (!ed.runScript(script, "fuzz.txt", error))
            traction::fuzz::require(error.rfind("fuzz.txt:", 0) == 0);
        const traction::LevelDef& level = ed.document().level();
        if (traction::levelProblems(level, "fuzz.json").empty())
            traction::fuzz::require(traction::loadLevelText(traction::saveLevelText(level), "saved.json") == level);
    });
}
