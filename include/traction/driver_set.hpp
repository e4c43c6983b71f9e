#pragma once
// The AI drivers of some of a World's cars as one piece of state (docs/ai.md,
// "Rollback"): DriverSet drives them all each tick, and saves and restores
// them with the World, in memory (a copy of the set) and in the World's
// state bytes (its extension, docs/state-format.md), so that a race with
// bots resumes bit for bit in another process, a late joiner gets the bots
// too, and a rollback takes them back with the cars.
//
//   traction::CourseCache courses(level);
//   traction::DriverSet bots(courses);
//   bots.add(world, car, {.skill = 0.8});       // the course for its car, computed once
//   for (;;) { bots.drive(world); world.step(); }
//   auto bytes = bots.saveStateBytes(world);   // World + drivers
//   other_bots.restoreStateBytes(other_world, bytes.data(), bytes.size());
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "traction/race_driver.hpp"
#include "traction/racing_line.hpp"
#include "traction/speed_plan.hpp"
#include "traction/world.hpp"

namespace traction {

/// The courses of one level, one a vehicle definition (by its content),
/// computed on first use and shared after (computeCourse takes ~0.1 s).
/// Thread-safe.
class CourseCache {
public:
    explicit CourseCache(std::shared_ptr<const LevelDef> level, RacingLineConfig config = {});
    /// The course of this level for a car of this definition (RacingLineError
    /// when the level has no line for it).
    std::shared_ptr<const RaceCourse> course(const VehicleDef& vehicle);
    /// The course for a car of a World (of this level): its definition's.
    std::shared_ptr<const RaceCourse> course(const World& world, VehicleId car);
    /// Keeps a course computed elsewhere (for its own vehicle: course->vehicle).
    void add(std::shared_ptr<const RaceCourse> course);
    const LevelDef& level() const { return *level_; }
    const RacingLineConfig& lineConfig() const { return config_; }

private:
    std::shared_ptr<const LevelDef> level_;
    RacingLineConfig config_;
    std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const RaceCourse>> courses_;  ///< by saveVehicle's text
};

class DriverSet {
public:
    /// Courses for the cars a restore brings drivers to come from `courses`
    /// (without it, only cars that have a driver already can be restored).
    explicit DriverSet(std::shared_ptr<CourseCache> courses = nullptr);

    /// A driver for `car` (replacing one it had) on `course`; its rivals are
    /// every car the set drives and setRivals adds.
    RaceDriver& add(VehicleId car, std::shared_ptr<const RaceCourse> course, RaceDriverConfig config = {});
    /// The same with the course of the car's definition from the set's CourseCache
    /// (std::logic_error without one).
    RaceDriver& add(const World& world, VehicleId car, RaceDriverConfig config = {});
    /// Takes the car's driver away (the car stays in the World); false when it had none.
    bool remove(VehicleId car);
    RaceDriver* find(VehicleId car);
    const RaceDriver* find(VehicleId car) const;
    /// The cars it drives, in the order added.
    const std::vector<VehicleId>& cars() const { return cars_; }
    /// The driver of cars()[index].
    RaceDriver& driver(std::size_t index) { return drivers_.at(index); }
    const RaceDriver& driver(std::size_t index) const { return drivers_.at(index); }
    std::size_t size() const { return cars_.size(); }
    /// Every driver sees these cars (the World's, say) besides each other.
    void setRivals(const std::vector<VehicleId>& rivals);

    /// Each driver's controls for the coming tick, given to the World
    /// (World::setInput), in the order added. A car the World no longer has
    /// is skipped. Allocates nothing.
    void drive(World& world);

    // ---- state ----
    /// Every driver's state (RaceDriver::saveState) with its car, as bytes:
    /// what the World's state bytes carry as their extension.
    std::vector<std::uint8_t> saveBytes() const;
    void saveBytes(std::vector<std::uint8_t>& out) const;
    /// Back to such bytes: drivers for exactly the cars they name, each as it
    /// was saved. A car that has a driver keeps its course (and its plan,
    /// when the grip it had seen is the same); another gets the course of
    /// its definition in `world` from the CourseCache. Everything is checked
    /// first: bytes that are damaged, of another course, or name a car the
    /// World has not throw std::invalid_argument ("DriverSet::restoreBytes:
    /// ..." or the driver's own message), the set unchanged.
    void restoreBytes(const World& world, const std::uint8_t* data, std::size_t size);
    /// How many bytes a saved set takes at the start of `data` (checks its header).
    static std::size_t bytesSize(const std::uint8_t* data, std::size_t size);

    /// The World's state bytes with this set as their extension.
    std::vector<std::uint8_t> saveStateBytes(const World& world) const;
    /// Both back from such bytes: the drivers' part is checked first (on a
    /// copy), then the World restores (World::restoreStateBytes, which may
    /// refuse), then the drivers: a refusal of either leaves both as they were.
    /// Bytes without an extension (version 2, or saved by a World alone)
    /// leave the set with no drivers.
    void restoreStateBytes(World& world, const std::uint8_t* data, std::size_t size);
    /// The same with the drivers' bytes given apart (a layer above keeps them
    /// inside an extension of its own): `world_bytes` for the World, `drivers`
    /// for the set, checked first as restoreStateBytes checks them.
    void restoreStateBytes(World& world, const std::uint8_t* world_bytes, std::size_t world_size,
                           const std::uint8_t* drivers, std::size_t drivers_size);

private:
    std::shared_ptr<CourseCache> courses_;
    std::vector<VehicleId> cars_;
    std::vector<RaceDriver> drivers_;
    std::vector<VehicleId> extra_rivals_;
    void updateRivals();
};

}  // namespace traction
