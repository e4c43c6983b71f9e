"""The README's Python example: a buggy on the bundled city for three seconds."""
import traction

world = traction.World(traction.load_level("city"))
car = world.add_vehicle(traction.load_vehicle("buggy"), spawn=0)
world.set_input(car, throttle=1.0, steer=-0.2)  # a little left
world.step(180)  # 3 s at 60 Hz, the GIL released
state = world.state(car)
print(f"after 3 s: {state.speed_mps * 3.6:.1f} km/h in gear {state.gear}")
assert state.speed_mps > 10.0
