"""The C API from Python's ctypes (issue 31, item 5): proof that another
language binds libtraction_c.so with nothing but its header's types. A car
on the city drives a second at full throttle; the world is saved, restored
into a second world, and both step on to the same hash; an AI driver laps;
a car driven off a ramp reads as airborne, its height rising then falling,
and lands; a missing level and a bad car id give their status and a message
naming them; the library exports nothing but traction_* symbols.

    python3 ctypes_smoke.py path/to/libtraction_c.so
"""
import ctypes
import os
import subprocess
import sys
import tempfile

# A concrete kicker 15 degrees up to the east (x 0..10), the car 60 m before it.
JUMP_LEVEL = """{"format": "traction-level", "version": 1, "name": "Jump", "default_surface": "asphalt",
  "regions": [{"name": "kicker", "surface": "concrete", "rect": {"center": [5, 0], "size": [10, 8]},
               "ramp": {"angle_deg": 15}}],
  "walls": [{"points": [[-80, -40], [120, -40]]}], "spawns": [{"position": [-60, 0]}]}"""

OK, INVALID_ARGUMENT, NOT_FOUND, BUFFER_TOO_SMALL = 0, 1, 2, 4


class Input(ctypes.Structure):
    _fields_ = [("throttle", ctypes.c_double), ("brake", ctypes.c_double), ("steer", ctypes.c_double),
                ("handbrake", ctypes.c_double), ("reverse", ctypes.c_int), ("shift", ctypes.c_int)]


class CarState(ctypes.Structure):
    _fields_ = [("x", ctypes.c_double), ("y", ctypes.c_double), ("heading_rad", ctypes.c_double),
                ("vx", ctypes.c_double), ("vy", ctypes.c_double), ("speed_mps", ctypes.c_double),
                ("yaw_rate", ctypes.c_double), ("steer_rad", ctypes.c_double), ("engine_rpm", ctypes.c_double),
                ("gear", ctypes.c_int), ("laps", ctypes.c_int), ("next_checkpoint", ctypes.c_int),
                ("position", ctypes.c_int), ("progress_m", ctypes.c_double), ("gap_to_leader_s", ctypes.c_double),
                ("finished", ctypes.c_int), ("wrong_way", ctypes.c_int), ("off_track", ctypes.c_int),
                ("held", ctypes.c_int), ("airborne", ctypes.c_int), ("height_m", ctypes.c_double),
                ("vertical_speed_mps", ctypes.c_double)]


class Event(ctypes.Structure):
    _fields_ = [("kind", ctypes.c_int), ("tick", ctypes.c_uint64), ("car", ctypes.c_int),
                ("checkpoint", ctypes.c_int), ("laps", ctypes.c_int), ("trigger", ctypes.c_int),
                ("a_kind", ctypes.c_int), ("b_kind", ctypes.c_int), ("a_id", ctypes.c_uint32),
                ("b_id", ctypes.c_uint32), ("x", ctypes.c_double), ("y", ctypes.c_double),
                ("nx", ctypes.c_double), ("ny", ctypes.c_double), ("approach_speed_mps", ctypes.c_double),
                ("impulse_ns", ctypes.c_double)]


def main(path):
    lib = ctypes.CDLL(path)
    lib.traction_last_error.restype = ctypes.c_char_p
    lib.traction_version.restype = ctypes.c_char_p
    world_p = ctypes.c_void_p
    lib.traction_world_create.argtypes = [ctypes.c_char_p, ctypes.c_double, ctypes.POINTER(world_p)]
    lib.traction_world_destroy.argtypes = [world_p]
    lib.traction_world_add_car.argtypes = [world_p, ctypes.c_char_p, ctypes.c_int, ctypes.POINTER(ctypes.c_int)]
    lib.traction_world_set_input.argtypes = [world_p, ctypes.c_int, ctypes.POINTER(Input)]
    lib.traction_world_step.argtypes = [world_p, ctypes.c_int]
    lib.traction_world_car_state.argtypes = [world_p, ctypes.c_int, ctypes.POINTER(CarState)]
    lib.traction_world_state_hash.argtypes = [world_p, ctypes.POINTER(ctypes.c_uint64)]
    lib.traction_world_save.argtypes = [world_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.POINTER(ctypes.c_size_t)]
    lib.traction_world_restore.argtypes = [world_p, ctypes.c_void_p, ctypes.c_size_t]
    lib.traction_world_events.argtypes = [world_p, ctypes.POINTER(Event), ctypes.c_size_t,
                                          ctypes.POINTER(ctypes.c_size_t)]
    lib.traction_driver_create.argtypes = [world_p, ctypes.c_int, ctypes.c_double, ctypes.POINTER(ctypes.c_void_p)]
    lib.traction_driver_drive.argtypes = [ctypes.c_void_p]
    for f in ("traction_world_create", "traction_world_add_car", "traction_world_step", "traction_world_save"):
        getattr(lib, f).restype = ctypes.c_int

    def check(status, what):
        if status != OK:
            raise SystemExit("%s: status %d: %s" % (what, status, lib.traction_last_error().decode()))

    print("libtraction_c", lib.traction_version().decode())
    a = world_p()
    check(lib.traction_world_create(b"city", 60.0, ctypes.byref(a)), "create")
    car = ctypes.c_int()
    check(lib.traction_world_add_car(a, b"buggy", 0, ctypes.byref(car)), "add car")
    full = Input(throttle=1.0)
    check(lib.traction_world_set_input(a, car, ctypes.byref(full)), "input")
    check(lib.traction_world_step(a, 60), "step")
    s = CarState()
    check(lib.traction_world_car_state(a, car, ctypes.byref(s)), "state")
    print("after 1 s at full throttle: %.2f m/s, gear %d, at (%.1f, %.1f), position %d" %
          (s.speed_mps, s.gear, s.x, s.y, s.position))
    assert s.speed_mps > 2.0, s.speed_mps
    assert s.position == 1

    size = ctypes.c_size_t()
    check(lib.traction_world_save(a, None, 0, ctypes.byref(size)), "save size")
    assert lib.traction_world_save(a, ctypes.create_string_buffer(8), 8, ctypes.byref(size)) == BUFFER_TOO_SMALL
    buf = ctypes.create_string_buffer(size.value)
    check(lib.traction_world_save(a, buf, size.value, ctypes.byref(size)), "save")
    b = world_p()
    check(lib.traction_world_create(b"city", 60.0, ctypes.byref(b)), "create b")
    check(lib.traction_world_restore(b, buf, size.value), "restore")
    check(lib.traction_world_set_input(b, car, ctypes.byref(full)), "input b")
    hashes = []
    for w in (a, b):
        check(lib.traction_world_step(w, 120), "step on")
        h = ctypes.c_uint64()
        check(lib.traction_world_state_hash(w, ctypes.byref(h)), "hash")
        hashes.append(h.value)
    print("saved at 60 ticks (%d bytes), both 120 ticks on: %016x %016x" % (size.value, hashes[0], hashes[1]))
    assert hashes[0] == hashes[1]

    # An AI driver laps on: the race's checkpoint events come through the list.
    driver = ctypes.c_void_p()
    check(lib.traction_driver_create(b, car, ctypes.c_double(1.0), ctypes.byref(driver)), "driver")
    checkpoints = 0
    for _ in range(1200):
        check(lib.traction_driver_drive(driver), "drive")
        check(lib.traction_world_step(b, 1), "step")
        n = ctypes.c_size_t()
        check(lib.traction_world_events(b, None, 0, ctypes.byref(n)), "events")
        events = (Event * max(1, n.value))()
        check(lib.traction_world_events(b, events, n.value, ctypes.byref(n)), "events")
        checkpoints += sum(1 for e in events[:n.value] if e.kind in (0, 1) and e.car == car.value)
    print("the AI driver crossed %d checkpoints in 20 s" % checkpoints)
    assert checkpoints >= 2

    # A jump: the car's flight as the state gives it (the height and vertical
    # speed of docs/physics.md, "Jumps"), off the ground and back on it.
    with tempfile.TemporaryDirectory() as folder:
        level = os.path.join(folder, "jump.json")
        with open(level, "w") as f:
            f.write(JUMP_LEVEL)
        j = world_p()
        check(lib.traction_world_create(level.encode(), 60.0, ctypes.byref(j)), "create jump")
    jumper = ctypes.c_int()
    check(lib.traction_world_add_car(j, b"buggy", 0, ctypes.byref(jumper)), "add jumper")
    check(lib.traction_world_set_input(j, jumper, ctypes.byref(full)), "input jumper")
    airborne_ticks, peak, rising, falling, took_off_x, landed_x = 0, 0.0, False, False, None, None
    for _ in range(600):
        check(lib.traction_world_step(j, 1), "step jumper")
        check(lib.traction_world_car_state(j, jumper, ctypes.byref(s)), "state jumper")
        if s.airborne:
            assert s.airborne == 1, s.airborne
            airborne_ticks += 1
            peak = max(peak, s.height_m)
            rising = rising or s.vertical_speed_mps > 0.5
            falling = falling or s.vertical_speed_mps < -0.5
            took_off_x = s.x if took_off_x is None else took_off_x
        else:
            assert s.height_m == 0.0 and s.vertical_speed_mps == 0.0, (s.height_m, s.vertical_speed_mps)
            if took_off_x is not None and landed_x is None:
                landed_x = s.x
    print("off the kicker at x %.1f m: %d ticks in the air, %.2f m up at the most, down at x %.1f m" %
          (took_off_x or 0.0, airborne_ticks, peak, landed_x or 0.0))
    assert airborne_ticks >= 20 and peak > 0.3 and rising and falling and landed_x is not None
    assert 8.0 < took_off_x < 13.0 and landed_x > took_off_x + 5.0
    lib.traction_world_destroy(j)

    # Failures: a status and a message that names what failed.
    none = world_p()
    status = lib.traction_world_create(b"atlantis", 60.0, ctypes.byref(none))
    message = lib.traction_last_error().decode()
    print("a missing level: status %d: %s" % (status, message))
    assert status == NOT_FOUND and "atlantis" in message and not none.value
    status = lib.traction_world_car_state(a, 99, ctypes.byref(s))
    assert status == NOT_FOUND and "no car 99" in lib.traction_last_error().decode()
    assert lib.traction_world_step(None, 1) == INVALID_ARGUMENT
    # A car where another stands is refused by name, never pushed out through a wall (issue 37).
    c = world_p()
    check(lib.traction_world_create(b"city", 60.0, ctypes.byref(c)), "create city")
    first, second = ctypes.c_int(0), ctypes.c_int(0)
    check(lib.traction_world_add_car(c, b"buggy", 0, ctypes.byref(first)), "first car on spawn 0")
    status = lib.traction_world_add_car(c, b"buggy", 0, ctypes.byref(second))
    message = lib.traction_last_error().decode()
    print("a car on another: status %d: %s" % (status, message))
    assert status == INVALID_ARGUMENT and message.endswith(
        'a "buggy" (4.8 x 2.1 m) does not fit at (70, 8): it overlaps vehicle id %d' % first.value), message
    lib.traction_world_destroy(c)
    lib.traction_world_destroy(a)
    lib.traction_world_destroy(b)

    # Only the C API is exported.
    names = subprocess.run(["nm", "-D", "--defined-only", path], capture_output=True, text=True, check=True).stdout
    exported = [line.split()[-1] for line in names.splitlines() if line.strip()]
    others = [n for n in exported if not n.startswith("traction_")]
    print("%d symbols exported, %d not traction_*" % (len(exported), len(others)))
    assert exported and not others, others[:10]
    print("ctypes smoke test passed")


if __name__ == "__main__":
    main(sys.argv[1])
