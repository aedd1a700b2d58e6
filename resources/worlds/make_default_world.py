#!/usr/bin/env python3
"""Generates resources/worlds/default.json, the default office floor (docs/world-format.md).

Run from anywhere:  python3 resources/worlds/make_default_world.py
Plain python3, no third-party modules. Edit this script, not the JSON.

Layout (floor coordinates [x, z] in metres, y up; the robot starts at the origin facing +z):
- a corridor centred on x = 0 from z = -1.5 to z = 40, 2.4 m wide (walls at x = +-1.2),
  2.6 m high;
- eleven doors every 3.5 m, alternating left (x = +1.2) and right (x = -1.2) walls (left and
  right as seen by the robot at the start: +x is its left, docs/frames.md);
- 4 x 4 m rooms behind six of them (open doors always lead into a room);
- posters from real photographs, some above the cameras (bottom >= 1.7 m);
- deliberately textureless walls: the corridor walls are plain paint and z = 23..30 carries no
  poster on either side (the turn-around and time-to-contact tests need such stretches);
- a pillar at x = 0.75, z = 20 (surface 0.55 m from the centre line, which stays free for a
  robot of radius 0.25 with 0.3 m to spare everywhere between z = 0 and z = 35);
- a docking station with four markers in the left room at z = 14..18, a poster above it.
"""

import json
import os

HALF_WIDTH = 1.2
LENGTH = (-1.5, 40.0)
HEIGHT = 2.6
THICK = 0.1
DOOR_W = 0.9
ROOM = 4.0

PAINT = [0.86, 0.85, 0.80]        # corridor walls: plain, textureless
ROOM_PAINT = [0.80, 0.84, 0.86]
DOOR_PAINT = [0.55, 0.58, 0.62]   # a few painted doors without texture
FRAME = [0.30, 0.30, 0.32]
WOOD = {"texture": "door_wood.jpg"}


def side_x(side):
    return HALF_WIDTH if side == "left" else -HALF_WIDTH


# Door centres every 3.5 m; even index left, odd right. Open doors need a room behind.
DOORS = []
for i in range(11):
    DOORS.append({"i": i, "z": 2.0 + 3.5 * i, "side": "left" if i % 2 == 0 else "right"})
OPEN = {0, 1, 4, 6, 9}
ROOMS = {0, 1, 3, 4, 6, 9}       # room behind these doors (3 is a closed room)
PAINTED = {5, 8}                  # doors without texture; all others share door_wood.jpg


def wall(a, b, material=None, height=HEIGHT):
    w = {"a": [round(a[0], 3), round(a[1], 3)], "b": [round(b[0], 3), round(b[1], 3)]}
    if height != HEIGHT:
        w["height"] = height
    w["material"] = material if material is not None else PAINT
    return w


def corridor_walls():
    walls = [wall((-HALF_WIDTH, LENGTH[0]), (HALF_WIDTH, LENGTH[0])),
             wall((-HALF_WIDTH, LENGTH[1]), (HALF_WIDTH, LENGTH[1]))]
    for side in ("left", "right"):
        x = side_x(side)
        gaps = sorted(d["z"] for d in DOORS if d["side"] == side)
        z = LENGTH[0]
        for g in gaps + [None]:
            end = LENGTH[1] if g is None else g - DOOR_W / 2
            # The last right stretch (after the final right door) is a brick wall.
            brick = side == "right" and g is None
            walls.append(wall((x, z), (x, end),
                              {"texture": "wall_brick.jpg", "tile": 1.0} if brick else None))
            if g is not None:
                z = g + DOOR_W / 2
    return walls


def room_walls(door):
    x0, zc = side_x(door["side"]), door["z"]
    x1 = x0 + (ROOM if door["side"] == "left" else -ROOM)
    z0, z1 = zc - ROOM / 2, zc + ROOM / 2
    material = {"texture": "wall_brick.jpg", "tile": 1.0} if door["i"] == 3 else ROOM_PAINT
    return [wall((x0, z0), (x1, z0), ROOM_PAINT), wall((x1, z0), (x1, z1), material),
            wall((x1, z1), (x0, z1), ROOM_PAINT)]


def door(d):
    x, zc = side_x(d["side"]), d["z"]
    lo, hi = zc - DOOR_W / 2, zc + DOOR_W / 2
    # Hinge a is chosen so the leaf's normal (a->b rotated +90 deg about y) points into the room:
    # an open door swings into the room, never into the corridor.
    a, b = ((x, lo), (x, hi)) if d["side"] == "left" else ((x, hi), (x, lo))
    return {"name": "door %d (%s, z %.1f)" % (d["i"], d["side"], zc),
            "a": [a[0], round(a[1], 3)], "b": [b[0], round(b[1], 3)], "height": 2.0,
            "open": d["i"] in OPEN,
            "material": DOOR_PAINT if d["i"] in PAINTED else WOOD, "frame": FRAME}


def poster(side, z0, width, bottom, top, texture):
    """A poster on a corridor wall, facing the corridor, from z0 to z0 + width."""
    x = side_x(side) - THICK / 2 if side == "left" else side_x(side) + THICK / 2
    # Facing -x on the left wall needs a->b along -z; facing +x on the right wall along +z.
    a, b = ((x, z0 + width), (x, z0)) if side == "left" else ((x, z0), (x, z0 + width))
    return {"a": [round(a[0], 3), round(a[1], 3)], "b": [round(b[0], 3), round(b[1], 3)],
            "bottom": bottom, "top": top, "material": texture}


def room_poster(door_i, width, bottom, top, texture):
    """A poster centred on the far wall of the room behind door door_i, facing the door."""
    d = DOORS[door_i]
    left = d["side"] == "left"
    x = side_x(d["side"]) + (ROOM - THICK / 2 if left else -(ROOM - THICK / 2))
    z0, z1 = d["z"] - width / 2, d["z"] + width / 2
    a, b = ((x, z1), (x, z0)) if left else ((x, z0), (x, z1))
    return {"a": [round(a[0], 3), round(a[1], 3)], "b": [round(b[0], 3), round(b[1], 3)],
            "bottom": bottom, "top": top, "material": texture}


POSTERS = [
    poster("right", 1.0, 0.8, 1.0, 1.8, "poster_astronaut.jpg"),
    poster("left", 4.0, 1.2, 1.0, 1.8, "poster_coffee.jpg"),
    poster("right", 8.0, 1.2, 0.9, 1.7, "poster_chelsea.jpg"),
    poster("left", 11.0, 2.0, 1.0, 2.0, "map_bluemarble.jpg"),
    poster("right", 14.0, 1.125, 1.75, 2.5, "poster_rocket.jpg"),  # above the cameras
    poster("left", 18.5, 0.7, 1.8, 2.5, "poster_camera.jpg"),  # above the cameras
    poster("right", 21.0, 1.6, 1.0, 1.8, "map_citylights.jpg"),
    # z = 23 .. 30: no posters on either wall (textureless stretch)
    poster("left", 31.0, 1.2, 1.0, 1.8, "poster_rocket.jpg"),
    poster("right", 35.0, 0.9, 1.8, 2.4, "poster_astronaut.jpg"),  # above the cameras
    room_poster(0, 1.2, 1.0, 1.8, "poster_chelsea.jpg"),
    room_poster(1, 1.2, 1.0, 1.8, "poster_coffee.jpg"),
    room_poster(6, 2.0, 1.0, 2.0, "map_bluemarble.jpg"),
    room_poster(9, 0.8, 1.0, 1.8, "poster_camera.jpg"),
    # Above the docking station (bottom 1.15 m: out of the pan-tilt view at the docking pose):
    # the approach through door 4 looks at this wall; bare, it is a textureless field that
    # turns the robot around in the doorway.
    room_poster(4, 1.2, 1.15, 1.95, "poster_astronaut.jpg"),
]


def box(name, centre, size, height, material, yaw_deg=0.0, bottom=0.0):
    b = {"name": name, "centre": list(centre), "size": list(size), "height": height,
         "material": material}
    if yaw_deg:
        b["yaw_deg"] = yaw_deg
    if bottom:
        b["bottom"] = bottom
    return b


def room_furniture(door_i, tag):
    """A desk and a cabinet in the room behind door door_i (kept off the door's swing)."""
    d = DOORS[door_i]
    s = 1.0 if d["side"] == "left" else -1.0
    x0, zc = side_x(d["side"]), d["z"]
    desk = {"texture": "door_wood.jpg", "tile": 0.9}
    return [box("desk " + tag, (round(x0 + s * 2.4, 3), zc + 1.35), (1.4, 0.7), 0.75, desk),
            box("cabinet " + tag, (round(x0 + s * 2.6, 3), zc - 1.7), (1.0, 0.45), 1.2,
                {"texture": "floor_gravel.jpg", "tile": 0.5})]


BOXES = ([box("corridor cabinet", (-0.925, 10.5), (0.45, 1.0), 1.2, "poster_camera.jpg"),
          box("corridor bench", (0.95, 27.0), (0.4, 1.5), 0.45, [0.35, 0.25, 0.2])]
         + room_furniture(0, "room 0") + room_furniture(1, "room 1")
         + room_furniture(3, "room 3") + room_furniture(6, "room 6")
         + room_furniture(9, "room 9")
         + [box("low shelf room 4", (2.4, 17.6), (1.2, 0.4), 0.9, "carpet_grass.jpg")])

# The docking station stands against the far wall (x = 5.2) of the left room at z = 14..18 and
# faces -x (its +z axis rotated by -90 deg about y) into the room.
DOCK = {"centre": [round(HALF_WIDTH + ROOM - THICK / 2 - 0.15, 3), 16.0], "yaw_deg": -90.0,
        "size": [0.6, 0.3], "height": 0.6, "marker_radius": 0.03,
        "markers": [[-0.2, 0.15], [0.2, 0.15], [-0.2, -0.15], [0.2, -0.12]],
        "material": [0.9, 0.9, 0.9]}

LIGHTS = ([{"name": "corridor %d" % i, "position": [0.0, 2.5, z], "intensity": 0.32}
           for i, z in enumerate((4.0, 12.0, 20.0, 28.0, 36.0))]
          + [{"name": "dock room", "position": [3.2, 2.5, 16.0], "intensity": 0.5},
             {"name": "room 0", "position": [3.2, 2.5, 2.0], "colour": [1.0, 0.95, 0.85],
              "intensity": 0.45}])

ROBOT = {
    "start": {"x": 0.0, "z": 0.0, "heading_deg": 0.0},
    "radius": 0.25, "wheel_base": 0.33, "max_wheel_speed": 0.6, "max_wheel_accel": 1.0,
    "odometry_noise": {"translation_per_m": 0.01, "rotation_per_rad": 0.01,
                       "rotation_per_m": 0.005},
    "pan_tilt": {"height": 1.1, "forward": 0.1, "min_pan_deg": -165.0, "max_pan_deg": 165.0,
                 "min_tilt_deg": -30.0, "max_tilt_deg": 75.0,
                 "max_pan_rate_deg": 90.0, "max_tilt_rate_deg": 60.0},
    "perspective": {"width": 640, "height": 480, "fx": 525.0, "fy": 525.0, "cx": 319.5,
                    "cy": 239.5, "distortion": [0.0, 0.0, 0.0, 0.0, 0.0]},
    "omni": {"size": 640, "h": 197.0, "min_elevation_deg": -35.0, "max_elevation_deg": 25.0,
             "height": 1.4},
}


def world():
    walls = corridor_walls()
    for d in DOORS:
        if d["i"] in ROOMS:
            walls += room_walls(d)
    return {
        "format": "visnav-world", "version": 1,
        "name": "default office",
        "texture_dir": "../textures",
        "floor": {"texture": "floor_gravel.jpg", "tile": 1.0},
        "ceiling": [0.93, 0.93, 0.91],
        "ceiling_height": HEIGHT,
        "ambient": [0.3, 0.3, 0.3],
        "walls": walls,
        "doors": [door(d) for d in DOORS],
        "posters": POSTERS,
        "boxes": BOXES,
        "cylinders": [{"name": "pillar", "centre": [0.75, 20.0], "radius": 0.2, "height": HEIGHT,
                       "material": [0.75, 0.74, 0.72]}],
        "docks": [DOCK],
        "lights": LIGHTS,
        "robot": ROBOT,
    }


def dump(value, indent=""):
    """JSON with anything that fits on one line (<= 100 columns) kept on one line."""
    inline = json.dumps(value, separators=(", ", ": "))
    if len(indent) + len(inline) <= 100 or not isinstance(value, (dict, list)):
        return inline
    inner = indent + "  "
    if isinstance(value, dict):
        items = [inner + json.dumps(k) + ": " + dump(v, inner).lstrip() for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    return "[\n" + ",\n".join(inner + dump(v, inner) for v in value) + "\n" + indent + "]"


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "default.json")
    with open(out, "w", encoding="utf-8") as f:
        f.write(dump(world()) + "\n")
    print("wrote", out)


if __name__ == "__main__":
    main()
