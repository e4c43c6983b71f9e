#pragma once
// The options `traction render` and `traction race` share for frames and
// video (--video, --fps, --quality, --preset, --camera, --car, --size,
// --view-height, --jobs): parsed once, worded once.
#include <string>

#include "cli_args.hpp"
#include "traction/render/render_job.hpp"

namespace traction::cli {

/// When `a` (the current argument) is one of the shared options, reads its
/// value into `opt` and returns true; false for any other argument. Throws
/// UsageError for a bad value.
bool parseFrameOption(const std::string& a, ArgCursor& arg, render::RenderJobOptions& opt);

/// "wrote FILE.mp4: N frames of WxH at F frames/s, T s" for a video written.
void printVideoWritten(const render::RenderJobResult& r, const render::RenderJobOptions& opt, double tick_hz);

}  // namespace traction::cli
