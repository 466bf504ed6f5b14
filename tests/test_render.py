"""Rendering: MP4/GIF clips through MuJoCo, the top-down PNG and the self-contained HTML replay."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import imageio.v2 as imageio
import numpy as np
import pytest
from PIL import Image, ImageSequence

from genem.execution import run_program
from genem.sim.render import render
from genem.sim.render.scene import extents, walls_of
from genem.sim.render.topdown import LEGEND_W, MapCanvas
from genem.sim.trajectory import Trajectory

INJECTION = "</script><script>alert(1)</script>"
FPS = 30

MOBILE = f'''def hello():
    """Light up green, speak, then look around with the light off."""
    set_light(color="green", pattern="solid", duration=1.0)
    say(text="{INJECTION}", wait=False)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    pan_head(angle=0.8, speed=0.5)
'''

QUADRUPED = '''def hello():
    """Glow red while raising a paw, then stand with the LEDs off."""
    set_leds(color="red", pattern="solid", duration=1.0)
    play_sound(sound="beep")
    raise_front_leg(leg="right", height=0.2)
    lower_front_leg(leg="right")
    set_body_pose(pitch=0.2, speed_scale=0.5)
    stand()
'''

# Per robot: program, scenario, the light's colour channel, and times when the light is on and off.
CASES = {"mobile": (MOBILE, "empty", 1, 0.5, 1.8), "quadruped": (QUADRUPED, "stop_by", 0, 0.5, 1.4)}


@pytest.fixture(scope="module", params=sorted(CASES))
def rendered(request, tmp_path_factory) -> tuple[str, Trajectory, dict[str, Path]]:
    robot = request.param
    source, scenario, *_ = CASES[robot]
    result = run_program(source, robot, scenario)
    assert result.ok, result.error
    out = tmp_path_factory.mktemp(f"render_{robot}")
    return robot, result.trajectory, render(result.trajectory, out, {"mp4", "gif", "html", "png"}, fps=FPS)


def _light_share(frame: np.ndarray, channel: int) -> int:
    """Pixels clearly of the light's pure colour: that channel high, the other two low (stricter than
    anyone's shirt colour, which is never that saturated)."""
    others = [c for c in range(3) if c != channel]
    f = frame.astype(int)
    return int(((f[..., channel] > 160) & (f[..., others[0]] < 60) & (f[..., others[1]] < 60)).sum())


def test_writes_every_format(rendered):
    _, _, paths = rendered
    assert {k: p.name for k, p in paths.items()} == {
        "mp4": "clip.mp4", "gif": "clip.gif", "html": "replay.html", "png": "paths.png"}
    assert all(p.stat().st_size > 0 for p in paths.values())


def test_mp4_decodes_with_a_frame_per_tick(rendered):
    _, traj, paths = rendered
    frames = imageio.mimread(paths["mp4"], memtest=False)
    assert abs(len(frames) - traj.duration * FPS) <= 2
    assert frames[0].shape == (240, 320, 3)
    assert frames[0].std() > 10  # a scene, not a blank image


def test_mp4_shows_the_light_colour(rendered):
    robot, _, paths = rendered
    _, _, channel, t_on, t_off = CASES[robot]
    frames = imageio.mimread(paths["mp4"], memtest=False)
    lit, unlit = _light_share(frames[round(t_on * FPS)], channel), _light_share(frames[round(t_off * FPS)], channel)
    assert lit >= 20 and lit > 5 * unlit, (lit, unlit)


def test_gif_is_a_short_animation(rendered):
    _, traj, paths = rendered
    with Image.open(paths["gif"]) as gif:
        assert gif.size == (320, 240)
        assert gif.n_frames > 5
        # Pillow merges identical consecutive frames into one longer frame, so compare play time, not count.
        total_ms = sum(frame.info["duration"] for frame in ImageSequence.Iterator(gif))
    assert abs(total_ms - traj.duration * 1000) <= 200


def test_png_map_has_the_canvas_size(rendered):
    _, traj, paths = rendered
    canvas = MapCanvas(extents(traj, walls_of(traj)))
    with Image.open(paths["png"]) as png:
        png.load()
        assert png.format == "PNG"
        assert png.size == (canvas.map_w + LEGEND_W, max(canvas.map_h, 340))


class _Scripts(HTMLParser):
    """Collects every <script> element's attributes and text the way a browser's parser splits them."""

    def __init__(self):
        super().__init__()
        self.scripts: list[tuple[dict, str]] = []
        self._open: dict | None = None

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            self._open = dict(attrs)
            self.scripts.append((self._open, ""))

    def handle_data(self, data):
        if self._open is not None:
            attrs, text = self.scripts[-1]
            self.scripts[-1] = (attrs, text + data)

    def handle_endtag(self, tag):
        if tag == "script":
            self._open = None


def _scripts(html: str) -> list[tuple[dict, str]]:
    parser = _Scripts()
    parser.feed(html)
    return parser.scripts


def test_html_embeds_the_trajectory(rendered):
    _, traj, paths = rendered
    html = paths["html"].read_text(encoding="utf-8")
    data_scripts = [text for attrs, text in _scripts(html) if attrs.get("type") == "application/json"]
    assert len(data_scripts) == 1
    assert json.loads(data_scripts[0])["trajectory"] == json.loads(json.dumps(traj.to_dict()))


def test_html_is_self_contained(rendered):
    _, _, paths = rendered
    html = paths["html"].read_text(encoding="utf-8")
    assert not re.search(r"""(src|href)\s*=\s*["']?\s*(https?:)?//""", html, re.I)
    assert "http://" not in html and "https://" not in html
    assert all("src" not in attrs for attrs, _ in _scripts(html))


def test_spoken_text_cannot_close_the_script(rendered):
    robot, traj, paths = rendered
    html = paths["html"].read_text(encoding="utf-8")
    assert INJECTION not in html
    scripts = _scripts(html)
    assert [attrs.get("type") for attrs, _ in scripts] == ["application/json", None]
    if robot == "mobile":
        said = [e["text"] for e in json.loads(scripts[0][1])["trajectory"]["events"] if e["kind"] == "say"]
        assert said == [INJECTION]


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")
def test_replay_script_parses(rendered, tmp_path):
    _, _, paths = rendered
    code = [text for attrs, text in _scripts(paths["html"].read_text(encoding="utf-8")) if not attrs][0]
    script = tmp_path / "replay.js"
    script.write_text(code, encoding="utf-8")
    subprocess.run(["node", "--check", str(script)], check=True)


def test_unknown_format_is_refused(tmp_path):
    traj = run_program(MOBILE, "mobile", "empty").trajectory
    with pytest.raises(ValueError, match=r"webm.*mp4, gif, html, png"):
        render(traj, tmp_path, {"mp4", "webm"})
    assert not list(tmp_path.iterdir())
