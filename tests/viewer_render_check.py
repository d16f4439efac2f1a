#!/usr/bin/env python3
"""Checks two screenshots of a `skillseq viewer` page (standard library only).

Projects known points of the episode (robot link primitives, the cabinet top,
the block) with the camera the page was opened with, then checks that the
pixels there show the right things: not the background colour, and of the
expected colour class (green block, slate cabinet, dark or red robot); and
that the two screenshots differ where the robot moved but not on the static
cabinet.

usage: viewer_render_check.py EPISODE.json --cam px,py,pz,tx,ty,tz [--fov 45]
                              SHOT1.png T1 SHOT2.png T2
"""
import argparse
import json
import math
import struct
import sys
import zlib

BACKGROUND = (0xDF, 0xE6, 0xEE)  # scene.background of bench/viewer/src/viewer.js
# Screen areas the page's panels cover at the top left (HUD) and the bottom
# (controls and timeline), from the viewer's CSS; points there are not checked.
HUD_BOX = (0, 0, 335, 100)  # x0, y0, x1, y1 [px]
PANEL_HEIGHT = 80  # [px]


def read_png(path):
    """8-bit RGB or RGBA, non-interlaced PNG -> (width, height, rows of RGB tuples)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        ftype, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if ftype == 1:
                line[x] = (line[x] + a) & 255
            elif ftype == 2:
                line[x] = (line[x] + b) & 255
            elif ftype == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x:x + 3]) for x in range(0, stride, bpp)])
        prev = line
    return width, height, rows


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def rotate(q, v):
    w, x, y, z = qmul(qmul(q, (0.0, *v)), (q[0], -q[1], -q[2], -q[3]))
    return (x, y, z)


def transform(pose, v):
    """World point of `v` given in the frame `pose` = [x, y, z, qw, qx, qy, qz]."""
    r = rotate(tuple(pose[3:7]), v)
    return (pose[0] + r[0], pose[1] + r[1], pose[2] + r[2])


def frame_at(episode, t):
    frames = episode["frames"]
    return min(frames, key=lambda f: abs(f["t"] - t))


class Camera:
    def __init__(self, cam, fov_deg, width, height):
        self.eye = cam[:3]
        target = cam[3:]
        z = norm(sub(self.eye, target))
        x = norm(cross((0.0, 0.0, 1.0), z))  # camera.up = +z, as in the viewer
        self.axes = (x, cross(z, x), z)
        self.tan = math.tan(math.radians(fov_deg) / 2)
        self.width, self.height = width, height

    def project(self, p):
        d = sub(p, self.eye)
        cx, cy, cz = (dot(a, d) for a in self.axes)
        if cz >= 0:
            return None
        aspect = self.width / self.height
        nx, ny = cx / (-cz * self.tan * aspect), cy / (-cz * self.tan)
        return ((nx + 1) / 2 * self.width, (1 - ny) / 2 * self.height)


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    n = math.sqrt(dot(a, a))
    return tuple(x / n for x in a)


def visible(px, width, height):
    if px is None:
        return False
    x, y = px
    if not (3 <= x < width - 3 and 3 <= y < height - PANEL_HEIGHT - 3):
        return False
    return not (HUD_BOX[0] <= x < HUD_BOX[2] and HUD_BOX[1] <= y < HUD_BOX[3])


def patch(rows, px, r):
    x0, y0 = int(px[0]), int(px[1])
    pix = [rows[y][x] for y in range(y0 - r, y0 + r + 1) for x in range(x0 - r, x0 + r + 1)]
    return tuple(sum(p[c] for p in pix) / len(pix) for c in range(3))


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def lum(c):
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]


def occluded_by_robot(camera, p, robot, radius_px=40):
    """True if a robot primitive nearer to the camera projects within radius_px of p."""
    q = camera.project(p)
    depth = dist(p, camera.eye)
    for _, r in robot:
        qr = camera.project(r)
        if qr is not None and dist(r, camera.eye) < depth and dist(q, qr) < radius_px:
            return True
    return False


def scene_points(episode, t):
    """World points at time t: robot (arm link primitive centres), cabinet top, block top."""
    f = frame_at(episode, t)
    robot, cabinet, block = [], None, None
    for g in episode["geometry"]:
        if g["body"] == "link" and (g["name"].startswith("right_") or g["name"].startswith("r_gripper")):
            for s in g["shapes"]:
                robot.append((g["name"], transform(f["links"][g["link"]], s["pose"][:3])))
        elif g["name"] == "cabinet":
            top = max(g["shapes"], key=lambda s: s["pose"][2])
            cabinet = tuple(top["pose"][:3])
        elif g["name"] == "block":
            s = g["shapes"][0]
            centre = transform(s["pose"], (0.0, 0.0, s["size"][2] / 2))  # top face centre
            block = transform(f["blocks"][g["index"]], centre)
    return robot, cabinet, block


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("episode")
    ap.add_argument("shot1")
    ap.add_argument("t1", type=float)
    ap.add_argument("shot2")
    ap.add_argument("t2", type=float)
    ap.add_argument("--cam", required=True)
    ap.add_argument("--fov", type=float, default=45.0)
    a = ap.parse_args()
    episode = json.load(open(a.episode))
    cam = [float(v) for v in a.cam.split(",")]
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    shots = []
    blocks_checked = 0
    for path, t in ((a.shot1, a.t1), (a.shot2, a.t2)):
        width, height, rows = read_png(path)
        camera = Camera(cam, a.fov, width, height)
        robot, cabinet, block = scene_points(episode, t)
        shots.append((rows, camera, robot, cabinet, block))
        print(f"{path} at t={t}: {width}x{height}")
        lums = [lum(rows[y][x]) for y in range(0, height, 7) for x in range(0, width, 7)]
        mean = sum(lums) / len(lums)
        sd = math.sqrt(sum((v - mean) ** 2 for v in lums) / len(lums))
        check(sd > 15, f"  image is not blank (luminance spread {sd:.1f})")

        px = camera.project(block)
        if not visible(px, width, height):
            check(False, f"  block projects into view ({px})")
        elif occluded_by_robot(camera, block, robot):
            print(f"  block at ({px[0]:.0f}, {px[1]:.0f}): not checked, the arm is in front of it")
        else:
            c = patch(rows, px, 1)
            blocks_checked += 1
            check(dist(c, BACKGROUND) > 40 and c[1] - max(c[0], c[2]) > 25,
                  f"  block at ({px[0]:.0f}, {px[1]:.0f}) is green: rgb {fmt(c)}")

        px = camera.project(cabinet)
        if visible(px, width, height):
            c = patch(rows, px, 2)
            check(dist(c, BACKGROUND) > 40 and c[2] - c[0] > 15,
                  f"  cabinet at ({px[0]:.0f}, {px[1]:.0f}) is slate blue: rgb {fmt(c)}")
        else:
            check(False, f"  cabinet projects into view ({px})")

        seen = [(n, camera.project(p)) for n, p in robot]
        seen = [(n, q) for n, q in seen if visible(q, width, height)]
        like = 0
        for n, q in seen:
            c = patch(rows, q, 2)
            is_robot = dist(c, BACKGROUND) > 40 and (lum(c) < 110 or c[0] - c[1] > 50)
            like += is_robot
            print(f"    {n:22s} ({q[0]:4.0f}, {q[1]:4.0f}) rgb {fmt(c)} {'robot' if is_robot else '?'}")
        check(len(seen) >= 3 and like >= 0.6 * len(seen),
              f"  robot: {like} of {len(seen)} visible link points look like the robot")

    check(blocks_checked >= 1, f"the block was checked in {blocks_checked} of 2 screenshots")

    # Where the robot moved: link points that moved on screen, seen in both.
    (rows1, cam1, robot1, cabinet1, _), (rows2, cam2, robot2, _, _) = shots
    moved = differ = 0
    for (n, p1), (_, p2) in zip(robot1, robot2):
        q1, q2 = cam1.project(p1), cam2.project(p2)
        if not (visible(q1, cam1.width, cam1.height) and visible(q2, cam2.width, cam2.height)):
            continue
        if dist(q1, q2) < 30:
            continue
        moved += 1
        d = max(dist(patch(rows1, q, 2), patch(rows2, q, 2)) for q in (q1, q2))
        differ += d > 30
        print(f"    moved {n:16s} ({q1[0]:.0f}, {q1[1]:.0f}) -> ({q2[0]:.0f}, {q2[1]:.0f}): colour change {d:.0f}")
    check(moved >= 2 and differ >= 0.75 * moved,
          f"screenshots differ where the robot moved ({differ} of {moved} moved points)")
    q = cam1.project(cabinet1)
    d = dist(patch(rows1, q, 2), patch(rows2, q, 2))
    check(d < 15, f"screenshots agree on the static cabinet top (colour change {d:.1f})")

    print(f"{len(failures)} failed" if failures else "all render checks passed")
    return 1 if failures else 0


def fmt(c):
    return "(" + ", ".join(f"{v:.0f}" for v in c) + ")"


if __name__ == "__main__":
    sys.exit(main())
