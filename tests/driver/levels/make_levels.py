#!/usr/bin/env python3
"""Writes the driver tests' levels (none has a driving line): a twisty
circuit, a stadium with a mud band on half of a straight, a hairpin painted
ice, and a narrow loop with obstacles in the road. Run it from this folder."""
import json, math

def ring(centre_fn, n, half_width):
    """Outer and inner wall loops either side of a closed centre line."""
    pts = [centre_fn(2 * math.pi * k / n) for k in range(n)]
    outer, inner = [], []
    for k in range(n):
        a, b = pts[k - 1], pts[(k + 1) % n]
        tx, ty = b[0] - a[0], b[1] - a[1]
        l = math.hypot(tx, ty)
        nx, ny = -ty / l, tx / l
        p = pts[k]
        outer.append([round(p[0] - nx * half_width, 2), round(p[1] - ny * half_width, 2)])
        inner.append([round(p[0] + nx * half_width, 2), round(p[1] + ny * half_width, 2)])
    return pts, outer, inner

def gates(pts, idx, half_width):
    out = []
    n = len(pts)
    for k in idx:
        a, b = pts[k - 1], pts[(k + 1) % n]
        tx, ty = b[0] - a[0], b[1] - a[1]
        l = math.hypot(tx, ty)
        nx, ny = -ty / l, tx / l
        p = pts[k]
        w = half_width + 0.5  # reaching into the walls
        out.append({"a": [round(p[0] - nx * w, 2), round(p[1] - ny * w, 2)],
                    "b": [round(p[0] + nx * w, 2), round(p[1] + ny * w, 2)]})
    return out

def spawns_behind(pts, k0, count, lateral):
    """Spawns behind centre point k0 facing along the line, two abreast."""
    out = []
    n = len(pts)
    for i in range(count):
        k = (k0 - 3 - 3 * (i // 2)) % n
        a, b = pts[k - 1], pts[(k + 1) % n]
        tx, ty = b[0] - a[0], b[1] - a[1]
        l = math.hypot(tx, ty)
        nx, ny = -ty / l, tx / l
        side = lateral if i % 2 == 0 else -lateral
        p = pts[k]
        out.append({"position": [round(p[0] + nx * side, 2), round(p[1] + ny * side, 2)],
                    "heading_deg": round(math.degrees(math.atan2(ty, tx)), 2)})
    return out

def level(name, comment, walls, checkpoints, spawns, regions=(), obstacles=(), default="asphalt"):
    return {"_comment": comment, "format": "traction-level", "version": 1, "name": name,
            "default_surface": default, "regions": list(regions),
            "walls": [{"points": w, "loop": True} for w in walls],
            "obstacles": list(obstacles), "spawns": spawns, "checkpoints": checkpoints}

def write(path, d):
    with open(path, "w") as f:
        json.dump(d, f, indent=1)
        f.write("\n")

# 1. Twisty: a wobbly closed circuit 16 m wide, about 1.1 km.
def twisty_c(t):
    r = 150 + 35 * math.sin(3 * t) + 18 * math.cos(5 * t + 0.7)
    return (250 + r * math.cos(t), 250 + 0.8 * r * math.sin(t))
N = 240
pts, outer, inner = ring(twisty_c, N, 8.0)
write("twisty.json", level("Twisty", "A wobbly circuit 16 m wide between walls, no driving line: the racing line comes from the checkpoints and walls.",
      [outer, inner], gates(pts, [12, 42, 72, 102, 132, 162, 192, 222, 2], 8.0), spawns_behind(pts, 12, 4, 3.0)))

# 2. Mud band: a stadium (two 200 m straights, 50 m radius ends), 20 m wide;
# the south straight's inner half is mud for 120 m.
def stadium(t, L=200.0, R=50.0):
    per = 2 * L + 2 * math.pi * R
    s = (t / (2 * math.pi)) * per
    if s < L: return (50 + s, 50)                          # south straight, east
    s -= L
    if s < math.pi * R: a = -math.pi / 2 + s / R; return (250 + R * math.cos(a), 100 + R * math.sin(a))
    s -= math.pi * R
    if s < L: return (250 - s, 150)                         # north straight, west
    s -= L
    a = math.pi / 2 + s / R
    return (50 + R * math.cos(a), 100 + R * math.sin(a))
N = 200
pts, outer, inner = ring(stadium, N, 10.0)
write("mud_band.json", level("Mud band", "A stadium 20 m wide; on the south straight the inner (north) half is mud for 120 m: the line should keep to the asphalt half. A mud pit in the infield for recovery tests.",
      [outer, inner], gates(pts, [20, 60, 100, 140, 180, 10], 10.0), spawns_behind(pts, 20, 4, 3.0),
      regions=[{"name": "mud band", "surface": "mud", "rect": {"center": [185, 55], "size": [110, 10]}},
               {"name": "mud pit", "surface": "mud", "circle": {"center": [150, 144], "radius": 5}}]))

# 3. Ice hairpin: a long loop whose east end is a tight hairpin painted ice.
def hairpin(t, L=220.0, R=22.0):
    per = 2 * L + 2 * math.pi * R
    s = (t / (2 * math.pi)) * per
    if s < L: return (40 + s, 40)
    s -= L
    if s < math.pi * R: a = -math.pi / 2 + s / R; return (260 + R * math.cos(a), 40 + R + R * math.sin(a))
    s -= math.pi * R
    if s < L: return (260 - s, 40 + 2 * R)
    s -= L
    a = math.pi / 2 + s / R
    return (40 + R * math.cos(a), 40 + R + R * math.sin(a))
N = 200
pts, outer, inner = ring(hairpin, N, 8.0)
write("ice_hairpin.json", level("Ice hairpin", "A long loop 16 m wide; its east hairpin (22 m radius) is ice, and the approach to it too: brake early.",
      [outer, inner], gates(pts, [14, 50, 90, 110, 150, 190, 4], 8.0), spawns_behind(pts, 14, 4, 3.0),
      regions=[{"name": "ice hairpin", "surface": "ice", "rect": {"center": [275, 62], "size": [60, 70]}}]))

# 4. Narrow with obstacles: a rounded rectangle 10 m wide, a few static
# bollards and boxes in the road, and cones that move.
def rounded(t, W=260.0, H=140.0, R=30.0):
    per = 2 * (W - 2 * R) + 2 * (H - 2 * R) + 2 * math.pi * R
    s = (t / (2 * math.pi)) * per
    x0, y0 = 30.0, 30.0
    segs = [("L", W - 2 * R, (x0 + R, y0), (1, 0)), ("A", R, (x0 + W - R, y0 + R), -math.pi / 2),
            ("L", H - 2 * R, (x0 + W, y0 + R), (0, 1)), ("A", R, (x0 + W - R, y0 + H - R), 0.0),
            ("L", W - 2 * R, (x0 + W - R, y0 + H), (-1, 0)), ("A", R, (x0 + R, y0 + H - R), math.pi / 2),
            ("L", H - 2 * R, (x0, y0 + H - R), (0, -1)), ("A", R, (x0 + R, y0 + R), math.pi)]
    for kind, length, p, d in segs:
        seg_len = length if kind == "L" else math.pi / 2 * R
        if s <= seg_len:
            if kind == "L": return (p[0] + d[0] * s, p[1] + d[1] * s)
            a = d + s / R
            return (p[0] + R * math.cos(a), p[1] + R * math.sin(a))
        s -= seg_len
    return (x0 + R, y0)
N = 240
pts, outer, inner = ring(rounded, N, 5.0)
write("narrow_obstacles.json", level("Narrow with obstacles", "A rounded rectangle only 10 m wide with bollards and boxes in the road and cones that move: the line must weave clear of them.",
      [outer, inner], gates(pts, [10, 60, 120, 180, 3], 5.0), spawns_behind(pts, 10, 2, 2.5),
      obstacles=[{"circle": {"center": [120, 32.5], "radius": 0.6}},
                 {"circle": {"center": [200, 27.5], "radius": 0.6}},
                 {"rect": {"center": [292.5, 100], "size": [3, 2]}},
                 {"rect": {"center": [150, 168], "size": [2, 3]}},
                 {"circle": {"center": [31, 100], "radius": 0.3}, "mass": 4, "ground_friction": 0.8},
                 {"circle": {"center": [29, 110], "radius": 0.3}, "mass": 4, "ground_friction": 0.8}]))

# 5. Tight hairpin: a stadium whose one end is a hairpin of 10 m radius on
# the centre (inner wall 5 m, outer 15 m: a 10 m road) where the buggy turns
# no tighter than 10.7 m at full lock; the other end a 30 m bend. The two
# straights converge toward the hairpin, tangent to both ends.
def belt(t, r=10.0, R=30.0, c_small=(150.0, 30.0), c_big=(30.0, 30.0)):
    d = c_small[0] - c_big[0]
    phi = math.asin((R - r) / d)  # the straights' slope toward the hairpin
    top, bottom = math.pi / 2 - phi, -(math.pi / 2 - phi)  # tangent points' angles on the small circle
    arc_small = r * (top - bottom)
    straight = d * math.cos(phi)
    arc_big = R * (2 * math.pi - (top - bottom))
    per = arc_small + arc_big + 2 * straight
    s = t / (2 * math.pi) * per
    # Counter-clockwise from the bottom straight's start (on the big circle).
    def on(c, rad, a): return (c[0] + rad * math.cos(a), c[1] + rad * math.sin(a))
    a0, b0 = on(c_big, R, bottom), on(c_small, r, bottom)
    if s <= straight:
        f = s / straight
        return (a0[0] + (b0[0] - a0[0]) * f, a0[1] + (b0[1] - a0[1]) * f)
    s -= straight
    if s <= arc_small: return on(c_small, r, bottom + s / r)
    s -= arc_small
    a1, b1 = on(c_small, r, top), on(c_big, R, top)
    if s <= straight:
        f = s / straight
        return (a1[0] + (b1[0] - a1[0]) * f, a1[1] + (b1[1] - a1[1]) * f)
    s -= straight
    return on(c_big, R, top + s / R)
N = 200
pts, outer, inner = ring(belt, N, 5.0)
write("tight_hairpin.json", level("Tight hairpin", "A stadium whose hairpin (10 m radius on the centre, a 10 m road: inner wall 5 m) is tighter than the buggy's 10.7 m turning circle on the inside: the line must use the outside.",
      [outer, inner], gates(pts, [15, 60, 100, 140, 180], 5.0), spawns_behind(pts, 15, 2, 2.0)))

# 6. Dead end: a square circuit with a 14 m road and, off its south straight,
# a side street 8 m wide and 30 m long that ends at a wall: a car started in
# it facing the end must back out (a buggy turns no tighter than 10.7 m) to
# reach the racing line.
outer = [[20, 40], [100, 40], [100, 10], [108, 10], [108, 40], [220, 40], [220, 160], [20, 160]]
inner = [[34, 54], [206, 54], [206, 146], [34, 146]]
def gate(a, b): return {"a": list(a), "b": list(b)}
write("dead_end.json", level("Dead end", "A square circuit, road 14 m wide, with a dead-end side street (8 m by 30 m) off the south straight: the recovery tests start a car in it facing the end.",
      [outer, inner],
      [gate((60, 39.5), (60, 54.5)), gate((160, 39.5), (160, 54.5)), gate((205.5, 100), (220.5, 100)),
       gate((120, 145.5), (120, 160.5)), gate((19.5, 100), (34.5, 100))],
      [{"position": [50, 47], "heading_deg": 0.0}, {"position": [44, 47], "heading_deg": 0.0}]))

# 7. Narrow passage: the mud band's stadium, 14 m wide, whose north straight
# narrows to a passage 4.5 m wide (2.1 buggy widths) for 20 m between two
# blocks: raceable single file (a passage of 1.3 car widths is).
N = 200
pts, outer, inner = ring(stadium, N, 7.0)
write("narrow_passage.json", level("Narrow passage", "A stadium 14 m wide whose north straight narrows to a passage 4.5 m wide for 20 m between two blocks: single file.",
      [outer, inner], gates(pts, [20, 60, 100, 140, 180, 10], 7.0), spawns_behind(pts, 20, 4, 2.5),
      obstacles=[{"rect": {"center": [150, 155.125], "size": [20, 5.75]}},
                 {"rect": {"center": [150, 144.875], "size": [20, 5.75]}}]))
