#pragma once
// A window on a race it does not own: a network match (`traction play
// --host / --join`, docs/netplay.md), whose World another object steps. The
// window gives it the player's controls (keyboard or game controller, as
// play_window.hpp), draws its World with the follow camera on the local car,
// and shows its lines: the lobby (who is connected, ping, ready) before the
// race, the match's figures during it. Enter (or a controller's A) is the
// race's "confirm": ready, or start for a host. Esc or Back quits.
//
// The renderer does not know netplay: the tools layer hands it a LiveRace
// over a netplay peer.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "traction/driver_input.hpp"
#include "traction/render/play_window.hpp"
#include "traction/world.hpp"

namespace traction::render {

class LiveRace {
public:
    virtual ~LiveRace() = default;
    /// One turn of the race (its own clock decides the ticks); false once it is over.
    virtual bool update() = 0;
    /// The World to draw (null before the race starts here) and its level.
    virtual const World* world() const = 0;
    virtual std::shared_ptr<const LevelDef> level() const = 0;
    /// The car to follow (0: none of its own; the first is followed).
    virtual VehicleId focus() const = 0;
    /// The player's controls for the coming ticks.
    virtual void setInput(const DriverInput& in) = 0;
    /// Enter or a controller's A.
    virtual void confirm() = 0;
    /// Lines to show at the top (the lobby, the match's figures).
    virtual std::vector<std::string> lines() const = 0;
};

struct RaceWindowOptions {
    int width = 1280, height = 720;
    double view_height_m = 50.0;
    std::string title = "traction";
    /// Written as a PNG when the window closes ("" for none).
    std::string screenshot;
    /// Also written when the World reaches this tick (0: not).
    std::uint64_t screenshot_tick = 0;
    std::string screenshot_at_tick;
    /// Keys pushed at window frames (their `tick` counts the window's frames).
    std::vector<ScriptedKey> script;
    /// Close this many wall seconds after the race is over (its last frame stays up).
    double linger_s = 1.0;
};

/// Opens the window and runs the race until it is over (and lingers), Esc,
/// or the window closes. 0, or 2 with `error` set when there is no display.
int runRaceWindow(LiveRace& race, const RaceWindowOptions& options, std::string& error);

}  // namespace traction::render
