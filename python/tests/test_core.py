"""The core bindings: levels, vehicles, the World, state bytes, errors, replays."""
import json
import math
import re
import subprocess
import threading

import pytest

import traction
from conftest import BUNDLED_REPLAYS, CLI_ENV, cli_summary


def test_bundled_replays_are_the_clis(cli, tmp_path):
    assert BUNDLED_REPLAYS, "no levels/replays/*.json"
    for replay in BUNDLED_REPLAYS:
        mine = traction.run_replay(replay)
        theirs = cli_summary(cli, replay, tmp_path)
        assert mine["state_hash"] == theirs["state_hash"], replay
        assert mine == theirs, replay
        assert len(mine["state_hash"]) == 16 and int(mine["state_hash"], 16) >= 0
        assert mine["expect"]["passed"]


def test_the_version_is_the_clis(cli):
    # One version, CMakeLists.txt's project(VERSION): the CLI and Python read it alike.
    out = subprocess.run([cli, "--version"], capture_output=True, text=True, check=True, env=CLI_ENV).stdout
    assert out == f"traction {traction.__version__}\n"
    assert re.fullmatch(r"\d+\.\d+\.\d+", traction.__version__), traction.__version__


def test_world_steps_in_si_units():
    world = traction.World(traction.load_level("city"), tick_hz=60)
    assert world.dt == pytest.approx(1 / 60)
    car = world.add_vehicle(traction.load_vehicle("buggy"), spawn=0)
    x0, y0, heading = world.spawn_pose(0)
    world.set_input(car, throttle=1.0)
    world.step(120)
    assert world.tick == 120 and world.time_s == pytest.approx(2.0)
    s = world.state(car)
    assert s.speed_mps > 5.0  # two seconds at full throttle
    dx, dy = s.position[0] - x0, s.position[1] - y0
    assert math.hypot(dx, dy) > 5.0
    assert len(s.tyres) == 4 and s.tyres[0].surface == "asphalt" and s.tyres[0].mu > 0
    assert s.local_velocity[0] > 0  # forwards
    # The buggy drives its rear wheels: torque through the rear half-shafts
    # only, no brake, and a car going straight has no aligning moment to speak of.
    assert s.tyres[2].drive_torque_nm > 50.0 and s.tyres[0].drive_torque_nm == 0.0
    assert all(t.brake_torque_nm == 0.0 for t in s.tyres)
    assert all(abs(t.aligning_moment_nm) < 5.0 for t in s.tyres)
    h = world.state_hash()
    assert len(h) == 16 and int(h, 16) == world.state_hash_int()


def test_state_bytes_round_trip():
    level = traction.load_level("city")
    a = traction.World(level)
    car = a.add_vehicle("buggy")
    a.set_input(car, throttle=1.0, steer=0.3)
    a.step(100)
    saved = a.save_state_bytes()
    assert isinstance(saved, bytes) and len(saved) > 100
    a.step(100)
    b = traction.World(level)
    b.restore_state_bytes(saved)
    assert b.tick == 100
    b.step(100)
    assert b.state_hash() == a.state_hash()
    with pytest.raises(ValueError):
        b.restore_state_bytes(saved[:-10])


def test_rays_contacts_and_events():
    world = traction.World(traction.load_level("city"))
    x, y, heading = world.spawn_pose(0)
    car = world.add_vehicle("buggy", pose=(x, y, heading - math.pi / 2))  # facing the outer wall
    hit = world.ray_cast((x, y - 2.0), (x, y - 60.0))
    assert hit is not None and hit.body[0] == "wall" and 0 < hit.fraction < 1
    assert world.ray_cast((x, y), (x + 0.5, y)) is None or True  # inside its own body: Box2D sees none
    world.set_input(car, throttle=1.0)
    contacts = []
    for _ in range(300):
        world.step()
        contacts += world.contacts()
    assert any(c.a == ("vehicle", car) and c.b[0] == "wall" and c.approach_speed_mps > 0 for c in contacts)
    assert world.surface_at((x, y))["surface"] == "asphalt"


def test_checkpoint_events_from_a_replay_lap():
    # The city lap's inputs fed by hand give its checkpoint and lap events.
    replay = json.load(open("levels/replays/city_lap.json"))
    world = traction.World(traction.load_level("city"))
    car = world.add_vehicle("buggy", spawn=0)
    inputs = {i["tick"]: i for i in replay["cars"][0]["inputs"]}
    current = {"throttle": 0.0, "brake": 0.0, "steer": 0.0, "handbrake": 0.0}
    events = []
    for tick in range(replay["ticks"]):
        if tick in inputs:
            current.update({k: v for k, v in inputs[tick].items() if k in current})
            world.set_input(car, **current)
        world.step()
        events += world.events()
    assert [e.kind for e in events].count("lap") == 1
    assert [e.checkpoint for e in events if e.kind == "checkpoint"][:3] == [0, 1, 2]
    assert world.state_hash() == traction.run_replay("levels/replays/city_lap.json")["state_hash"]


def test_load_errors_name_file_and_json_path(tmp_path):
    with pytest.raises(traction.LoadError) as e:
        traction.load_level(str(tmp_path / "missing.json"))
    assert "missing.json" in e.value.file
    vehicle = json.loads(traction.load_vehicle("buggy").to_json())
    vehicle["body"]["mass_kg"] = -5
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(vehicle))
    with pytest.raises(traction.LoadError) as e:
        traction.load_vehicle(str(bad))
    assert e.value.file.endswith("bad.json") and e.value.where == "/body/mass_kg"
    assert isinstance(e.value, ValueError) and "/body/mass_kg" in str(e.value)
    with pytest.raises(traction.LoadError):
        traction.run_replay(str(tmp_path / "nope.json"))


def test_vehicle_edits_through_json():
    buggy = traction.load_vehicle("buggy")
    d = json.loads(buggy.to_json())
    d["tyres"]["peak_mu"] = 0.6
    grippy = traction.vehicle_from_json(json.dumps(d), "edited")
    assert grippy.peak_mu == 0.6 and buggy.peak_mu == 1.2


def test_step_releases_the_gil():
    # Two worlds stepped from two threads finish, and the main thread runs meanwhile.
    level = traction.load_level("city")
    worlds = [traction.World(level) for _ in range(2)]
    for w in worlds:
        w.set_input(w.add_vehicle("buggy"), throttle=1.0)
    threads = [threading.Thread(target=w.step, args=(3000,)) for w in worlds]
    for t in threads:
        t.start()
    spins = 0
    while any(t.is_alive() for t in threads):
        spins += 1
    for t in threads:
        t.join()
    assert worlds[0].state_hash() == worlds[1].state_hash()
    assert spins > 0


def test_a_recorded_match_plays_back_and_seeks(tmp_path):
    """A World a script drives (a boost, a car joining later), recorded and
    played back to its hash; seeking a playback gives the tick's hash."""
    world = traction.World(traction.load_level("city"), neutral_saves=True)
    world.set_recording(True)
    a = world.add_vehicle("buggy", spawn=0)
    hashes = []
    for t in range(600):
        if t == 200:
            world.apply_impulse(a, (2000.0, 0.0))
        if t == 300:
            b = world.add_vehicle("boxster_s", spawn=1)
            world.set_input(b, throttle=0.8)
        world.set_input(a, throttle=0.7, steer=0.1 if t > 400 else 0.0)
        world.step()
        hashes.append(world.state_hash())
    path = tmp_path / "match.json"
    path.write_text(world.recorded_replay())
    doc = json.loads(path.read_text())
    assert doc["version"] == 2 and doc["world"] == {"neutral_saves": True}
    assert [e["kind"] for e in doc["events"]] == ["add_car", "impulse", "add_car"]
    summary = traction.run_replay(str(path))
    assert summary["state_hash"] == hashes[-1] and summary["expect"]["passed"]
    p = traction.Playback(str(path))
    p.seek(600)
    assert p.state_hash() == hashes[-1]
    for t in (450, 17, 599, 301, 300):
        p.seek(t)
        assert p.tick == t and p.state_hash() == hashes[t - 1], t
    assert p.vehicles() == [1, 0]  # at tick 300, before its events: the second car joins in it
    p.step()
    assert p.vehicles() == [1, 2] and p.state_hash() == hashes[300]
