"""The 3D clip: offscreen MuJoCo frames with speech captions, written as MP4 (H.264) and/or GIF."""

from __future__ import annotations

import math
from contextlib import nullcontext
from dataclasses import dataclass
from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np
from PIL import Image, ImageDraw

from genem.sim.render.mjcf import ROBOTS, scene_model
from genem.sim.render.scene import GL_HELP, MIN_SOUND_S, PERSON_LINE_S, Frames, font, person_colour, sample, walls_of
from genem.sim.trajectory import Trajectory

GIF_FPS = 10
AZIMUTH = 135.0  # degrees; the camera looks from ahead and to the right of the robot (which starts facing +x)
ELEVATION = -30.0
ROBOT_REACH = 0.55  # m around the robot's centre that the view keeps in frame
PERSON_REACH = 0.3
MIN_DISTANCE = 2.8
FIT_MARGIN = 1.08
CAPTION_LINES = 3  # per speaker; longer lines scroll
CAPTION_SHARE = 0.2  # of the frame height kept clear of the scene when there are speech captions
ROBOT_LABEL_RGB = (140, 210, 255)
MP4_QUALITY = 6  # imageio scale 0..10; 6 is libx264 CRF 20


# --- camera ------------------------------------------------------------------------------------------


def fit_camera(frames: Frames, fovy_deg: float, aspect: float, keep_bottom: float = 0.0) -> mujoco.MjvCamera:
    """A fixed 3/4 view whose frustum holds the robot's and everyone's whole paths (standing heights),
    leaving the bottom ``keep_bottom`` fraction of the image free for captions."""
    def corners(x: np.ndarray, y: np.ndarray, reach: float, height: float) -> list[np.ndarray]:
        return [np.stack([x + dx, y + dy, np.full(len(x), h)], 1)
                for dx in (-reach, reach) for dy in (-reach, reach) for h in (0.0, height)]

    c = frames.channels
    pts = corners(c["base_x"], c["base_y"], ROBOT_REACH, 1.3)
    for p in frames.people.values():
        pts += corners(p["x"], p["y"], PERSON_REACH, 1.85)
    pts = np.concatenate(pts)
    az, el = math.radians(AZIMUTH), math.radians(ELEVATION)
    forward = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    right = np.array([math.sin(az), -math.cos(az), 0.0])
    up = np.cross(right, forward)
    # Centre the points' spread across the view (an orthographic estimate), then back off until they fit.
    centre = (pts.min(axis=0) + pts.max(axis=0)) / 2
    across, along_up = (pts - centre) @ right, (pts - centre) @ up
    centre += right * (across.max() + across.min()) / 2 + up * (along_up.max() + along_up.min()) / 2
    v = pts - centre
    tan_h = math.tan(math.radians(fovy_deg) / 2) * aspect
    tan_v = math.tan(math.radians(fovy_deg) / 2) * (1 - keep_bottom)  # the part of the view above the captions
    # A point at depth z fits if |x| <= z tan_h and |y| <= z tan_v, with z = distance + v.forward.
    need = np.maximum(np.abs(v @ right) / tan_h, np.abs(v @ up) / tan_v) - v @ forward
    distance = max(MIN_DISTANCE, FIT_MARGIN * float(need.max()))
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    # Looking lower moves the scene up the image, into the part above the captions.
    cam.lookat[:] = centre - up * distance * math.tan(math.radians(fovy_deg) / 2) * keep_bottom
    cam.azimuth, cam.elevation = AZIMUTH, ELEVATION
    cam.distance = distance
    return cam


# --- captions ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Caption:
    start: float
    end: float
    label: str
    text: str
    rgb: tuple[int, int, int]


def captions(traj: Trajectory) -> tuple[list[Caption], list[Caption]]:
    """(speech, sounds): robot lines for their spoken duration, people's lines, sound labels."""
    order = {pid: i for i, pid in enumerate(traj.people)}
    speech, sounds = [], []
    for e in traj.events:
        t = float(e["t"])
        if e["kind"] == "say":
            speech.append(Caption(t, t + float(e.get("duration", 1.0)), "Robot", e["text"], ROBOT_LABEL_RGB))
        elif e["kind"] == "person_say":
            rgb = tuple(round(255 * (0.45 + 0.55 * v)) for v in person_colour(order.get(e["person"], 0)))
            speech.append(Caption(t, t + PERSON_LINE_S, e["person"], e["text"], rgb))
        elif e["kind"] == "sound":
            sounds.append(Caption(t, t + max(MIN_SOUND_S, float(e.get("duration", 0.0))), "", f"♪ {e['sound']}",
                                  (255, 230, 140)))
    return speech, sounds


class Captioner:
    """Draws the captions active at a time onto a frame: speech at the bottom, sounds top-right."""

    def __init__(self, traj: Trajectory, width: int, height: int):
        self.speech, self.sounds = captions(traj)
        self.width, self.height = width, height
        self.font = font(max(9, height // 19))
        self.line_h = round(getattr(self.font, "size", 11) * 1.3)
        self._wrapped: dict[Caption, list[str]] = {}

    def active(self, t: float) -> tuple[list[Caption], list[Caption]]:
        return ([c for c in self.speech if c.start <= t < c.end], [c for c in self.sounds if c.start <= t < c.end])

    def _wrap(self, cap: Caption) -> list[str]:
        if cap not in self._wrapped:
            lines, line = [], f"{cap.label}:"
            for word in cap.text.split():
                trial = f"{line} {word}"
                if self.font.getlength(trial) > self.width - 12:
                    lines.append(line)
                    line = word
                else:
                    line = trial
            self._wrapped[cap] = [*lines, line]
        return self._wrapped[cap]

    def _visible(self, cap: Caption, t: float) -> tuple[list[str], bool]:
        """The lines to show now, and whether they start with the speaker's label: a long line scrolls
        through ``CAPTION_LINES`` at a time as it is spoken."""
        lines = self._wrap(cap)
        extra = len(lines) - CAPTION_LINES
        if extra <= 0:
            return lines, True
        first = min(extra, int((t - cap.start) / (cap.end - cap.start) * (extra + 1)))
        return lines[first:first + CAPTION_LINES], first == 0

    def draw(self, frame: np.ndarray, t: float) -> np.ndarray:
        speech, sounds = self.active(t)
        if not speech and not sounds:
            return frame
        blocks = [(c, *self._visible(c, t)) for c in speech]
        n_lines = sum(len(lines) for _, lines, _ in blocks)
        top = self.height - n_lines * self.line_h - 6
        if n_lines:
            frame[max(0, top - 2):] = (frame[max(0, top - 2):] * 0.3).astype(np.uint8)
        image = Image.fromarray(frame)
        draw = ImageDraw.Draw(image)
        y = top
        for cap, lines, labelled in blocks:
            for k, line in enumerate(lines):
                draw.text((6, y), line, font=self.font, fill=(255, 255, 255))
                if k == 0 and labelled:
                    draw.text((6, y), f"{cap.label}:", font=self.font, fill=cap.rgb)
                y += self.line_h
        x = self.width - 6
        for cap in sounds:
            w = self.font.getlength(cap.text)
            draw.rounded_rectangle((x - w - 8, 4, x, 6 + self.line_h), radius=4, fill=(30, 30, 40))
            draw.text((x - w - 4, 5), cap.text, font=self.font, fill=cap.rgb)
            x -= w + 14
        return np.asarray(image)


# --- clips -------------------------------------------------------------------------------------------


def _mp4_writer(path: Path, fps: float):
    return imageio.get_writer(str(path), format="FFMPEG", mode="I", fps=fps, codec="libx264",
                              quality=MP4_QUALITY, pixelformat="yuv420p", macro_block_size=2,
                              ffmpeg_log_level="error", ffmpeg_params=["-preset", "veryfast"])


def _renderer(model: mujoco.MjModel, height: int, width: int) -> mujoco.Renderer:
    try:
        return mujoco.Renderer(model, height, width)
    except Exception as err:  # the GL backend's errors have no common base class
        raise RuntimeError(f"MuJoCo could not open an offscreen OpenGL context: {err}. {GL_HELP}") from err


def write_clips(traj: Trajectory, mp4: Path | None, gif: Path | None, *, width: int = 320, height: int = 240,
                fps: int = 30) -> None:
    """Render the trajectory once and write it as an MP4 at ``fps`` and/or a GIF at about 10 fps."""
    if mp4 is None and gif is None:
        return
    if traj.robot not in ROBOTS:
        raise ValueError(f"cannot render robot {traj.robot!r}: models exist for {', '.join(ROBOTS)}")
    gif_step = max(1, round(fps / GIF_FPS))
    render_fps = fps if mp4 is not None else fps / gif_step
    frames = sample(traj, render_fps)
    scene = scene_model(traj.robot, len(traj.people), walls_of(traj))
    model = scene.model
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
    model.vis.global_.offheight = max(model.vis.global_.offheight, height)
    data = mujoco.MjData(model)
    poses = scene.poses(frames)
    captioner = Captioner(traj, width, height)
    camera = fit_camera(frames, float(model.vis.global_.fovy), width / height,
                        keep_bottom=CAPTION_SHARE if captioner.speech else 0.0)
    gif_images: list[Image.Image] = []
    buffer = np.empty((height, width, 3), np.uint8)
    with _renderer(model, height, width) as renderer, \
            (_mp4_writer(mp4, fps) if mp4 is not None else nullcontext()) as writer:
        for i, t in enumerate(frames.t):
            poses.apply(model, data, i)
            renderer.update_scene(data, camera)
            frame = captioner.draw(renderer.render(out=buffer), float(t))
            if writer is not None:
                writer.append_data(frame)
            if gif is not None and (mp4 is None or i % gif_step == 0):
                gif_images.append(Image.fromarray(frame).quantize(colors=128, method=Image.Quantize.FASTOCTREE))
    if gif is not None:
        gif_images[0].save(gif, save_all=True, append_images=gif_images[1:], loop=0,
                           duration=round(1000 * gif_step / fps), optimize=False)
