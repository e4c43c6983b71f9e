#pragma once
// How the editor's window loop paces its frames (issue 23: an idle redraw
// every 30 ms took a fifth of a core; issue 35: a drag held still ran a busy
// loop, 44 % of a core). Pure: the loop asks before each frame.
namespace traction::editor {

/// Idle windows wait this long for an event before drawing again, ms.
inline constexpr int kIdleWaitMs = 500;
/// Frames drawn after any input before the loop waits again (Dear ImGui takes
/// a frame or two to settle a click).
inline constexpr int kSettleFrames = 3;
/// Between frames while a test run goes (its progress drawn ~30 times a
/// second, at once on input), ms.
inline constexpr int kRunFrameMs = 30;

/// What the loop does before its next frame: draw at once, wait up to
/// `wait_ms` for an event and then draw (a test run: whether one came or
/// not), or wait up to `wait_ms` for an event (idle: an event starts
/// kSettleFrames frames again).
struct FramePace {
    enum class Wait { None, Run, Idle } wait = Wait::None;
    int wait_ms = 0;
    int settle = 0;  ///< the settle count after this frame
};

/// The pace for the next frame: a test drive draws every frame (it runs a
/// tick a frame); a test run or its watch every kRunFrameMs; otherwise the
/// frames left of `settle` at once, then idle. A drag (a gesture held) is
/// input like any other: it changes only with the mouse, so held still it
/// idles as the window does.
inline FramePace framePace(bool driving, bool test_running, int settle) {
    if (driving) return {FramePace::Wait::None, 0, kSettleFrames};
    if (test_running) return {FramePace::Wait::Run, kRunFrameMs, kSettleFrames};
    if (settle > 0) return {FramePace::Wait::None, 0, settle - 1};
    return {FramePace::Wait::Idle, kIdleWaitMs, 0};
}

}  // namespace traction::editor
