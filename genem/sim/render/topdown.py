"""A top-down map of a run: metre grid, walls, the robot's path coloured by time, people's paths, events."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from genem.robots import ROBOTS, load_robot
from genem.robots.common import COLORS
from genem.sim.render.scene import extents, font, person_colour, walls_of
from genem.sim.trajectory import Trajectory

MARGIN_M = 0.9
MIN_SPAN_M = 5.0  # a robot that stays put still gets a map a few metres across
LEGEND_W = 215
MAX_MAP_PX = (720, 600)
# Viridis at five stops: early is purple, late is yellow.
TIME_STOPS = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]], float)
SPEECH_RGB = (40, 110, 200)
SOUND_RGB = (230, 130, 20)
WALL_RGB = (90, 80, 110)
LIGHT_OFF_RGB = (120, 120, 120)
INK = (40, 40, 46)


def time_colour(u: float) -> tuple[int, int, int]:
    """Colour for a fraction ``u`` (0..1) of the run."""
    x = min(max(u, 0.0), 1.0) * (len(TIME_STOPS) - 1)
    i = min(int(x), len(TIME_STOPS) - 2)
    return tuple(int(v) for v in TIME_STOPS[i] + (TIME_STOPS[i + 1] - TIME_STOPS[i]) * (x - i))


def _rgb255(rgb: tuple[float, float, float]) -> tuple[int, int, int]:
    return tuple(round(255 * v) for v in rgb)


class MapCanvas:
    """World metres -> pixels (y up) and the drawing helpers the map needs."""

    def __init__(self, bounds: tuple[float, float, float, float]):
        x0, x1, y0, y1 = bounds
        grow_x, grow_y = (max(0.0, MIN_SPAN_M - 2 * MARGIN_M - (hi - lo)) / 2 for lo, hi in ((x0, x1), (y0, y1)))
        x0, x1, y0, y1 = x0 - grow_x, x1 + grow_x, y0 - grow_y, y1 + grow_y
        self.x0, self.y1 = x0 - MARGIN_M, y1 + MARGIN_M
        span_x, span_y = x1 - x0 + 2 * MARGIN_M, y1 - y0 + 2 * MARGIN_M
        self.scale = max(30.0, min(90.0, MAX_MAP_PX[0] / span_x, MAX_MAP_PX[1] / span_y))
        self.map_w, self.map_h = math.ceil(span_x * self.scale), math.ceil(span_y * self.scale)
        self.image = Image.new("RGB", (self.map_w + LEGEND_W, max(self.map_h, 340)), (250, 250, 248))
        self.draw = ImageDraw.Draw(self.image)
        self.font, self.small = font(13), font(11)
        self._badges: dict[tuple[int, int], int] = {}

    def px(self, x: float, y: float) -> tuple[float, float]:
        return (x - self.x0) * self.scale, (self.y1 - y) * self.scale

    def grid(self) -> None:
        step = 1 if self.scale >= 40 else 2
        xs = range(math.ceil(self.x0), math.floor(self.x0 + self.map_w / self.scale) + 1)
        ys = range(math.ceil(self.y1 - self.map_h / self.scale), math.floor(self.y1) + 1)
        for x in xs:
            px, _ = self.px(x, 0)
            self.draw.line([(px, 0), (px, self.map_h)], fill=(200, 200, 200) if x else (160, 160, 160))
            if x % step == 0:
                self.draw.text((px + 2, self.map_h - 14), f"{x} m", font=self.small, fill=(130, 130, 130))
        for y in ys:
            _, py = self.px(0, y)
            self.draw.line([(0, py), (self.map_w, py)], fill=(200, 200, 200) if y else (160, 160, 160))
            if y % step == 0:
                self.draw.text((2, py + 1), f"{y} m", font=self.small, fill=(130, 130, 130))

    def arrow(self, x: float, y: float, yaw: float, length: float, fill, width: int = 2) -> None:
        a, b = self.px(x, y), self.px(x + length * math.cos(yaw), y + length * math.sin(yaw))
        self.draw.line([a, b], fill=fill, width=width)
        head = 0.35 * length * self.scale
        for side in (2.6, -2.6):
            self.draw.line([b, (b[0] + head * math.cos(yaw + side), b[1] - head * math.sin(yaw + side))],
                           fill=fill, width=width)

    def dot(self, x: float, y: float, r: float, fill=None, outline=None, width: int = 1) -> None:
        px, py = self.px(x, y)
        self.draw.ellipse((px - r, py - r, px + r, py + r), fill=fill, outline=outline, width=width)

    def badge(self, x: float, y: float, symbol: str, fill) -> None:
        """A round marker with a one-character symbol, up-right of the point it marks; markers for the
        same spot stack upwards instead of hiding each other."""
        px, py = self.px(x, y)
        spot = (round(px / 8), round(py / 8))
        stacked = self._badges.get(spot, 0)
        self._badges[spot] = stacked + 1
        cx, cy = px + 9, py - 9 - 16 * stacked
        self.draw.line([(px, py), (cx, cy)], fill=fill, width=1)
        self.draw.ellipse((cx - 7, cy - 7, cx + 7, cy + 7), fill=fill, outline=(255, 255, 255))
        self.draw.text((cx, cy), symbol, font=self.small, fill=(255, 255, 255), anchor="mm")


def _robot_layer(c: MapCanvas, traj: Trajectory) -> None:
    x, y, yaw = traj.channel("base_x"), traj.channel("base_y"), traj.channel("base_yaw")
    n = len(x)
    radius = load_robot(traj.robot).radius if traj.robot in ROBOTS else 0.3
    r_px = radius * c.scale
    c.dot(x[0], y[0], r_px, outline=time_colour(0), width=2)
    c.dot(x[-1], y[-1], r_px, outline=time_colour(1), width=2)
    for i in range(1, n):
        c.draw.line([c.px(x[i - 1], y[i - 1]), c.px(x[i], y[i])], fill=time_colour(i / max(1, n - 1)), width=6)
    for i in range(0, n, traj.rate_hz):  # thin, so the time colour of the path still shows around them
        c.arrow(x[i], y[i], yaw[i], 0.4, fill=INK, width=1)
    sx, sy = c.px(x[0], y[0])
    c.draw.text((sx - r_px, sy + r_px + 2), "start", font=c.small, fill=INK)
    ex, ey = c.px(x[-1], y[-1])
    c.draw.rectangle((ex - 4, ey - 4, ex + 4, ey + 4), fill=time_colour(1), outline=INK)
    c.draw.text((ex + r_px + 2, ey + 2), "end", font=c.small, fill=INK)


def _people_layer(c: MapCanvas, traj: Trajectory) -> None:
    for k, (pid, p) in enumerate(traj.people.items()):
        rgb = _rgb255(person_colour(k))
        pts = [c.px(px, py) for px, py in zip(p["x"], p["y"])]
        c.draw.line(pts, fill=rgb, width=2, joint="curve")
        for i in range(0, len(pts), traj.rate_hz):
            c.dot(p["x"][i], p["y"][i], 2.5, fill=rgb)
        for i in (i for i in range(1, len(pts)) if p["waving"][i] and not p["waving"][i - 1]):
            c.badge(p["x"][i], p["y"][i], "W", rgb)
        c.dot(p["x"][0], p["y"][0], 6, outline=rgb, width=2)
        c.draw.text((pts[0][0] + 8, pts[0][1] - 6), pid, font=c.font, fill=rgb)
        c.arrow(p["x"][-1], p["y"][-1], p["yaw"][-1], 0.4, fill=rgb, width=3)


def _events_layer(c: MapCanvas, traj: Trajectory) -> None:
    order = list(traj.people)
    for e in traj.events:
        i = traj.index_at(float(e["t"]))
        if e["kind"] in ("say", "sound", "light"):
            x, y = traj.channels["base_x"][i], traj.channels["base_y"][i]
            if e["kind"] == "say":
                c.badge(x, y, "S", SPEECH_RGB)
            elif e["kind"] == "sound":
                c.badge(x, y, "♪", SOUND_RGB)
            else:
                colour = COLORS.get(e.get("color", "")) if e.get("pattern") != "off" else None
                c.badge(x, y, "L", _rgb255(colour) if colour else LIGHT_OFF_RGB)
        elif e["kind"] == "person_say" and e.get("person") in traj.people:
            p = traj.people[e["person"]]
            c.badge(p["x"][i], p["y"][i], "S", _rgb255(person_colour(order.index(e["person"]))))


def _legend(c: MapCanvas, traj: Trajectory) -> None:
    d, left = c.draw, c.map_w + 12
    d.rectangle((c.map_w, 0, c.image.width, c.image.height), fill=(255, 255, 255))
    d.line([(c.map_w, 0), (c.map_w, c.image.height)], fill=(190, 190, 190))
    y = 10
    d.text((left, y), f"{traj.robot or 'robot'} · {traj.scenario or 'no scenario'}", font=c.font, fill=INK)
    y += 18
    d.text((left, y), f"{traj.duration:.1f} s, grid 1 m", font=c.small, fill=(110, 110, 110))
    y += 24
    d.text((left, y), "robot path, by time", font=c.small, fill=INK)
    y += 16
    for k in range(120):
        d.line([(left + k, y), (left + k, y + 10)], fill=time_colour(k / 119))
    d.text((left, y + 12), "0 s", font=c.small, fill=INK)
    d.text((left + 120, y + 12), f"{traj.duration:.1f} s", font=c.small, fill=INK, anchor="ra")
    y += 34
    d.line([(left, y + 6), (left + 24, y + 6)], fill=INK, width=2)
    d.line([(left + 24, y + 6), (left + 18, y + 2)], fill=INK, width=2)
    d.line([(left + 24, y + 6), (left + 18, y + 10)], fill=INK, width=2)
    d.text((left + 32, y), "heading, every 1 s", font=c.small, fill=INK)
    y += 20
    d.ellipse((left + 4, y, left + 16, y + 12), outline=INK, width=2)
    d.text((left + 32, y), "start (footprint)", font=c.small, fill=INK)
    y += 20
    d.rectangle((left + 6, y + 2, left + 14, y + 10), fill=time_colour(1), outline=INK)
    d.text((left + 32, y), "end", font=c.small, fill=INK)
    y += 24
    for k, pid in enumerate(traj.people):
        rgb = _rgb255(person_colour(k))
        d.line([(left, y + 6), (left + 24, y + 6)], fill=rgb, width=2)
        d.text((left + 32, y), f"{pid}'s path (dot each 1 s)", font=c.small, fill=INK)
        y += 20
    for symbol, rgb, text in (("S", SPEECH_RGB, "speech (robot / person)"), ("♪", SOUND_RGB, "sound"),
                              ("L", (60, 170, 60), "light, in its colour (grey: off)"), ("W", (150, 150, 150), "waving")):
        d.ellipse((left + 3, y - 1, left + 17, y + 13), fill=rgb)
        d.text((left + 10, y + 6), symbol, font=c.small, fill=(255, 255, 255), anchor="mm")
        d.text((left + 32, y), text, font=c.small, fill=INK)
        y += 20


def write_topdown(traj: Trajectory, path: Path) -> None:
    if not traj.t:
        raise ValueError("cannot draw an empty trajectory (it has no rows)")
    walls = walls_of(traj)
    c = MapCanvas(extents(traj, walls))
    c.grid()
    for w in walls:
        c.draw.line([c.px(w.x0, w.y0), c.px(w.x1, w.y1)], fill=WALL_RGB, width=max(3, round(0.08 * c.scale)))
    _people_layer(c, traj)
    _robot_layer(c, traj)
    _events_layer(c, traj)
    _legend(c, traj)
    c.image.save(path)
