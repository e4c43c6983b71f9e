#include "traction/driver_set.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "defs/byte_codec.hpp"
#include "traction/vehicle_io.hpp"

namespace traction {

namespace {

constexpr const char* kWho = "DriverSet::restoreBytes";
constexpr char kTag[4] = {'T', 'R', 'D', 'S'};
/// 1: the first.
constexpr std::uint32_t kSetVersion = 1;
/// tag, version, the record's length (these 16 bytes included), count.
constexpr std::size_t kSetHeader = 4 + 4 + 8 + 8;

}  // namespace

// ---- CourseCache ----

CourseCache::CourseCache(std::shared_ptr<const LevelDef> level, RacingLineConfig config)
    : level_(std::move(level)), config_(std::move(config)) {
    if (!level_) throw std::invalid_argument("CourseCache: no level");
}

std::shared_ptr<const RaceCourse> CourseCache::course(const VehicleDef& vehicle) {
    std::string key = saveVehicle(vehicle);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = courses_.find(key);
        if (it != courses_.end()) return it->second;
    }
    // (Computed outside the lock: two threads asking at once both compute,
    // and the first kept wins; a course takes ~0.1 s.)
    auto c = computeCourse(*level_, vehicle, config_);
    std::lock_guard<std::mutex> lock(mutex_);
    return courses_.emplace(std::move(key), std::move(c)).first->second;
}

void CourseCache::add(std::shared_ptr<const RaceCourse> course) {
    if (!course) throw std::invalid_argument("CourseCache::add: no course");
    std::string key = saveVehicle(course->vehicle);
    std::lock_guard<std::mutex> lock(mutex_);
    courses_.emplace(std::move(key), std::move(course));
}

std::shared_ptr<const RaceCourse> CourseCache::course(const World& world, VehicleId car) {
    return course(world.definition(car));
}

// ---- DriverSet ----

DriverSet::DriverSet(std::shared_ptr<CourseCache> courses) : courses_(std::move(courses)) {}

RaceDriver& DriverSet::add(VehicleId car, std::shared_ptr<const RaceCourse> course, RaceDriverConfig config) {
    const auto it = std::find(cars_.begin(), cars_.end(), car);
    if (it != cars_.end()) {
        RaceDriver& d = drivers_[static_cast<std::size_t>(it - cars_.begin())];
        d = RaceDriver(std::move(course), config);
        updateRivals();
        return d;
    }
    cars_.push_back(car);
    drivers_.emplace_back(std::move(course), config);
    updateRivals();
    return drivers_.back();
}

RaceDriver& DriverSet::add(const World& world, VehicleId car, RaceDriverConfig config) {
    if (!courses_) throw std::logic_error("DriverSet::add: no CourseCache to find the car's course in");
    return add(car, courses_->course(world, car), config);
}

bool DriverSet::remove(VehicleId car) {
    const auto it = std::find(cars_.begin(), cars_.end(), car);
    if (it == cars_.end()) return false;
    drivers_.erase(drivers_.begin() + (it - cars_.begin()));
    cars_.erase(it);
    updateRivals();
    return true;
}

RaceDriver* DriverSet::find(VehicleId car) {
    const auto it = std::find(cars_.begin(), cars_.end(), car);
    return it == cars_.end() ? nullptr : &drivers_[static_cast<std::size_t>(it - cars_.begin())];
}
const RaceDriver* DriverSet::find(VehicleId car) const { return const_cast<DriverSet*>(this)->find(car); }

void DriverSet::setRivals(const std::vector<VehicleId>& rivals) {
    extra_rivals_ = rivals;
    updateRivals();
}

void DriverSet::updateRivals() {
    std::vector<VehicleId> all = cars_;
    for (VehicleId id : extra_rivals_)
        if (std::find(all.begin(), all.end(), id) == all.end()) all.push_back(id);
    for (RaceDriver& d : drivers_) d.setRivals(all);
}

void DriverSet::drive(World& world) {
    for (std::size_t i = 0; i < cars_.size(); ++i) {
        if (!world.hasVehicle(cars_[i])) continue;
        world.setInput(cars_[i], drivers_[i].drive(world, cars_[i]));
    }
}

std::vector<std::uint8_t> DriverSet::saveBytes() const {
    std::vector<std::uint8_t> out;
    saveBytes(out);
    return out;
}

void DriverSet::saveBytes(std::vector<std::uint8_t>& out) const {
    const std::size_t start = out.size();
    {
        bytes::Writer w(std::move(out));
        w.put(kTag, 4);
        w.u32(kSetVersion);
        w.u64(0);  // the length, below
        w.u64(cars_.size());
        out = w.finish();
    }
    for (std::size_t i = 0; i < cars_.size(); ++i) {
        bytes::Writer w(std::move(out));
        w.u32(cars_[i]);
        out = w.finish();
        drivers_[i].saveState(out);
    }
    const std::uint64_t length = out.size() - start;
    for (int i = 0; i < 8; ++i) out[start + 8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(length >> (8 * i));
}

std::size_t DriverSet::bytesSize(const std::uint8_t* data, std::size_t size) {
    bytes::Reader head(data, size, kWho);
    if (!data || size < kSetHeader)
        head.refuse("truncated: " + std::to_string(size) + " bytes, the header alone is " + std::to_string(kSetHeader));
    if (std::memcmp(data, kTag, 4) != 0) head.refuse("not AI drivers' state (the tag \"TRDS\" is missing)");
    head.u32("tag");
    const std::uint32_t version = head.u32("version");
    if (version != kSetVersion)
        head.refuse("version " + std::to_string(version) + ", this build reads version " + std::to_string(kSetVersion));
    const std::uint64_t length = head.u64("length");
    if (length < kSetHeader || length > size)
        head.refuse("truncated: the header says " + std::to_string(length) + " bytes, " + std::to_string(size) + " are there");
    return static_cast<std::size_t>(length);
}

namespace {

/// The drivers the bytes hold, each restored onto the course `course_for`
/// gives its car (an existing driver's, else a new one's): all checked,
/// nothing of the set changed.
template <class CourseFor>
void readDrivers(const std::uint8_t* data, std::size_t size, CourseFor&& course_for, std::vector<VehicleId>& cars,
                 std::vector<RaceDriver>& drivers) {
    const std::size_t length = DriverSet::bytesSize(data, size);
    if (length != size) {
        bytes::Reader r(data, size, kWho);
        r.refuse(std::to_string(size - length) + " bytes after the drivers (corrupted)");
    }
    bytes::Reader r(data + 16, length - 16, kWho);
    const std::size_t n = r.count(0, 4 + 16, "drivers");
    std::size_t at = kSetHeader;
    for (std::size_t i = 0; i < n; ++i) {
        bytes::Reader id_reader(data + at, length - at, kWho);
        const VehicleId car = id_reader.u32("car id");
        at += 4;
        if (std::find(cars.begin(), cars.end(), car) != cars.end())
            id_reader.refuse("two drivers for car id " + std::to_string(car));
        const std::size_t one = RaceDriver::stateSize(data + at, length - at);
        // The course it drove (its fingerprint follows the driver's 16-byte header).
        if (one < 24) id_reader.refuse("a driver's state of " + std::to_string(one) + " bytes");
        RaceDriver d = course_for(car, bytes::le64(data + at + 16));
        d.restoreState(data + at, one);
        at += one;
        cars.push_back(car);
        drivers.push_back(std::move(d));
    }
    if (at != length) {
        bytes::Reader end(data, size, kWho);
        end.refuse(std::to_string(length - at) + " bytes after the last driver (corrupted)");
    }
}

}  // namespace

void DriverSet::restoreBytes(const World& world, const std::uint8_t* data, std::size_t size) {
    std::vector<VehicleId> cars;
    std::vector<RaceDriver> drivers;
    readDrivers(
        data, size,
        [&](VehicleId car, std::uint64_t course) {
            const RaceDriver* d = find(car);
            if (d && d->course().fingerprint == course) return RaceDriver(*d);
            if (!world.hasVehicle(car))
                throw std::invalid_argument(std::string(kWho) + ": a driver for car id " + std::to_string(car) +
                                            ", which the World has not");
            if (!courses_)
                throw std::invalid_argument(std::string(kWho) + ": a driver for car id " + std::to_string(car) +
                                            " and no CourseCache to find its course in");
            return RaceDriver(courses_->course(world, car));
        },
        cars, drivers);
    cars_ = std::move(cars);
    drivers_ = std::move(drivers);
}

std::vector<std::uint8_t> DriverSet::saveStateBytes(const World& world) const { return world.saveStateBytes(saveBytes()); }

void DriverSet::restoreStateBytes(World& world, const std::uint8_t* data, std::size_t size) {
    const std::vector<std::uint8_t> ext = World::stateBytesExtension(data, size);
    restoreStateBytes(world, data, size, ext.data(), ext.size());
}

void DriverSet::restoreStateBytes(World& world, const std::uint8_t* data, std::size_t size, const std::uint8_t* ext,
                                  std::size_t ext_size) {
    std::vector<VehicleId> cars;
    std::vector<RaceDriver> drivers;
    if (ext_size > 0) {
        // The cars the bytes hold, read only when a driver's car is new here.
        std::vector<World::StateBytesCar> in_bytes;
        bool read_cars = false;
        readDrivers(
            ext, ext_size,
            [&](VehicleId car, std::uint64_t course) {
                const RaceDriver* d = find(car);
                if (d && d->course().fingerprint == course) return RaceDriver(*d);
                if (!read_cars) {
                    in_bytes = world.stateBytesCars(data, size);
                    read_cars = true;
                }
                const auto it = std::find_if(in_bytes.begin(), in_bytes.end(),
                                             [&](const World::StateBytesCar& c) { return c.id == car; });
                if (it == in_bytes.end())
                    throw std::invalid_argument(std::string(kWho) + ": a driver for car id " + std::to_string(car) +
                                                ", which the state has not");
                if (!courses_)
                    throw std::invalid_argument(std::string(kWho) + ": a driver for car id " + std::to_string(car) +
                                                " and no CourseCache to find its course in");
                return RaceDriver(courses_->course(*it->def));
            },
            cars, drivers);
    }
    world.restoreStateBytes(data, size);
    cars_ = std::move(cars);
    drivers_ = std::move(drivers);
}

}  // namespace traction
