#!/usr/bin/env python3
"""Regenerates the binary assets of the shipped worlds (deterministic; standard library only).

  maps/office_floor.png   occupancy map of office_floor.yaml (ROS map_server conventions)
  meshes/sculpture.obj    a bumpy sphere for cluttered_hall.yaml (z up)
  meshes/chair.obj        a chair modelled y-up for cluttered_hall.yaml (loaded with up: y)

Run from anywhere: python3 deploy/worlds/make_assets.py
"""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write_png(path, rows):
    """8-bit greyscale PNG from a list of rows (top row first) of ints 0..255."""
    height, width = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + bytes(row) for row in rows)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def office_map():
    """24 x 14 m office floor at 0.05 m/px with a 0.5 m unknown margin: a corridor (y 6.0..8.5)
    between three offices on each side, 1 m doors, 0.2 m outer and 0.15 m inner walls, a
    diagonal screen and a few specks of noise, as a real map would have."""
    res, margin = 0.05, 0.5
    width, height = int(round((24 + 2 * margin) / res)), int(round((14 + 2 * margin) / res))
    UNKNOWN, FREE, OCC = 205, 254, 0
    grid = [[UNKNOWN] * width for _ in range(height)]

    def px(x, y):  # building coordinates (m) -> (col, row) of the pixel containing them
        return int(math.floor((x + margin) / res)), height - 1 - int(math.floor((y + margin) / res))

    def fill(x0, y0, x1, y1, value):
        c0, r1 = px(x0, y0)
        c1, r0 = px(x1 - 1e-9, y1 - 1e-9)
        for r in range(r0, r1 + 1):
            for c in range(c0, c1 + 1):
                grid[r][c] = value

    fill(-0.1, -0.1, 24.1, 14.1, OCC)           # outer walls, 0.2 m thick on the building's edge
    fill(0.1, 0.1, 23.9, 13.9, FREE)
    for y in (6.0, 8.5):                         # corridor walls
        fill(0.1, y - 0.075, 23.9, y + 0.075, OCC)
    for x in (8.0, 16.0):                        # office partitions
        fill(x - 0.075, 0.1, x + 0.075, 5.925, OCC)
        fill(x - 0.075, 8.575, x + 0.075, 13.9, OCC)
    for x in (3.5, 11.5, 19.5):                  # doors, 1 m wide
        for y in (6.0, 8.5):
            fill(x - 0.5, y - 0.075, x + 0.5, y + 0.075, FREE)
    for k in range(57):                          # diagonal screen, 1 px wide, 8-connected
        c, r = px(17.5 + k * res, 12.5 - k * res)
        grid[r][c] = OCC
    for x, y in ((5.0, 2.0), (13.3, 12.2), (21.1, 4.4)):  # specks
        c, r = px(x, y)
        grid[r][c] = OCC
    write_png(os.path.join(HERE, "maps", "office_floor.png"), grid)


def write_obj(path, header, vertices, faces):
    with open(path, "w") as f:
        f.write("# " + header + "\n")
        for v in vertices:
            f.write("v %.5f %.5f %.5f\n" % v)
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def sculpture():
    """Icosphere (2 subdivisions, 320 triangles), radius 0.45 m with gentle bumps, z up."""
    t = (1 + 5 ** 0.5) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
             (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(2):
        cache, new_faces = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(p + q) / 2 for p, q in zip(verts[a], verts[b])]
                n = math.sqrt(sum(x * x for x in m))
                verts.append(tuple(x / n for x in m))
                cache[key] = len(verts) - 1
            return cache[key]

        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new_faces
    bumpy = []
    for x, y, z in verts:
        r = 0.45 * (1 + 0.06 * math.sin(5 * x) * math.cos(4 * y) + 0.04 * math.sin(6 * z))
        bumpy.append((r * x, r * y, r * z))
    write_obj(os.path.join(HERE, "meshes", "sculpture.obj"), "bumpy sphere, radius ~0.45 m, z up", bumpy, faces)


def chair():
    """A chair of boxes modelled y-up (seat 0.45 m high, back to 0.9 m), origin under its centre."""
    verts, faces = [], []

    def box(x0, x1, y0, y1, z0, z1):  # x right, y up, z towards the viewer
        base = len(verts)
        for x in (x0, x1):
            for y in (y0, y1):
                for z in (z0, z1):
                    verts.append((x, y, z))
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        for q in quads:
            faces.append(tuple(base + i for i in q))

    leg = 0.04
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (0.22 - leg / 2), sz * (0.22 - leg / 2)
            box(x - leg / 2, x + leg / 2, 0.0, 0.42, z - leg / 2, z + leg / 2)
    box(-0.23, 0.23, 0.42, 0.46, -0.23, 0.23)      # seat
    box(-0.23, 0.23, 0.46, 0.90, -0.23, -0.19)     # back
    write_obj(os.path.join(HERE, "meshes", "chair.obj"), "chair, y up, metres", verts, faces)


if __name__ == "__main__":
    office_map()
    sculpture()
    chair()
