"""GenEM Studio in real Chromium (Debian's `chromium`, driven by Playwright through its executable path: no browser
download). The studio runs on a free 127.0.0.1 port in a thread, with the replay and null backends. Each test
keeps a screenshot when it fails (in its pytest tmp folder, and out/studio-browser-failures/)."""

from __future__ import annotations

import os
import shutil
import socket
import threading
import time
from pathlib import Path

import pytest

FIXTURES = Path(__file__).parent / "fixtures"
FAILURES = Path(__file__).resolve().parents[1] / "out" / "studio-browser-failures"
CHROMIUM = os.environ.get("GENEM_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-dev-shm-usage", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--ignore-gpu-blocklist"]
NOD_GREEN = "Nod your head, then blink green"

playwright_api = pytest.importorskip("playwright.sync_api", reason="the playwright package is not installed "
                                     "(scripts/install.sh --test installs it)")
if not Path(CHROMIUM).is_file():
    pytest.skip(f"no Chromium at {CHROMIUM}: scripts/install.sh --test installs Debian's chromium (or set "
                "GENEM_CHROMIUM)", allow_module_level=True)


def start_studio(workspace: Path, library: Path):
    """The studio on a free loopback port, in a thread; returns (url, stop)."""
    from genem.studio import create_app, make_server

    app = create_app(workspace, library, replay_dir=FIXTURES)
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    server = make_server(app, "127.0.0.1", port)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.time() + 30
    while not server.started and time.time() < deadline:
        time.sleep(0.05)
    assert server.started, "the studio did not start"

    def stop():
        server.should_exit = True
        thread.join(10)
        sock.close()

    return f"http://127.0.0.1:{port}/", stop


@pytest.fixture(scope="module")
def studio_url(tmp_path_factory):
    saved = os.environ.get("GENEM_RETRIEVAL")
    os.environ["GENEM_RETRIEVAL"] = "bm25"  # the transcripts were recorded with BM25 retrieval
    root = tmp_path_factory.mktemp("studio")
    url, stop = start_studio(root / "ws", root / "lib")
    yield url
    stop()
    if saved is None:
        os.environ.pop("GENEM_RETRIEVAL", None)
    else:
        os.environ["GENEM_RETRIEVAL"] = saved


@pytest.fixture(scope="module")
def browser():
    pw = playwright_api.sync_playwright().start()
    try:
        try:
            b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        except Exception as e:  # noqa: BLE001 - a Chromium that cannot start here is a skip, not a failure
            pytest.skip(f"Chromium at {CHROMIUM} did not start: {str(e).splitlines()[0]}")
        yield b
        b.close()
    finally:
        pw.stop()


@pytest.fixture
def page(browser, studio_url, request, tmp_path):
    context = browser.new_context(viewport={"width": 1500, "height": 950})
    pg = context.new_page()
    problems: list[str] = []
    pg.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    pg.on("console", lambda m: problems.append(f"console: {m.text}") if m.type == "error" else None)
    pg.problems = problems
    failed_before = request.session.testsfailed
    pg.goto(studio_url)
    pg.wait_for_function("window.studio && (window.studio.ready || window.studio.initError)", timeout=30_000)
    assert pg.evaluate("window.studio.initError || null") is None
    yield pg
    if request.session.testsfailed > failed_before:  # this test failed: keep what the page looked like
        shot = tmp_path / f"{request.node.name}.png"
        pg.screenshot(path=str(shot), full_page=True)
        FAILURES.mkdir(parents=True, exist_ok=True)
        shutil.copy(shot, FAILURES / shot.name)
        print(f"screenshot of the failure: {shot} (and {FAILURES / shot.name}); page problems: {problems}")
    context.close()


def generate(pg, instruction: str, backend: str = "null", transcript: str | None = None, robot: str = "mobile"):
    pg.fill("#instruction", instruction)
    pg.select_option("#robot", robot)
    pg.select_option("#backend", backend)
    if transcript:
        pg.select_option("#replay", transcript)
    pg.click("#generate")
    pg.wait_for_selector("[data-testid=job-done], [data-testid=job-end]", timeout=90_000)
    assert pg.locator("[data-testid=job-done]").count() == 1, pg.inner_text("#stages")
    pg.wait_for_function("window.studio.run && window.studio.run.frames && window.studio.behaviour", timeout=30_000)


def scrub(pg, t: float) -> None:
    pg.evaluate("t => { const s = document.getElementById('scrub'); s.value = t;"
                " s.dispatchEvent(new Event('input', {bubbles: true})); }", t)


def set_slider(pg, name: str, value, commit: bool) -> None:
    pg.evaluate("([name, value, commit]) => { const s = document.querySelector(`[data-testid=param-${name}]`);"
                " s.value = value; s.dispatchEvent(new Event('input', {bubbles: true}));"
                " if (commit) s.dispatchEvent(new Event('change', {bubbles: true})); }", [name, value, commit])


def test_generate_streams_the_stages_and_the_view_plays_and_scrubs(page):
    generate(page, "Nod your head.", backend="replay", transcript="mobile_nod_modular.json")
    stages = page.eval_on_selector_all("#stages .stage", "els => els.map(e => e.dataset.stage)")
    assert stages[:4] == ["grounding", "instruction", "procedure", "code"]
    instruction = page.locator("#stages .stage[data-stage=instruction]")
    assert "instruction agent" in instruction.inner_text() and " s" in instruction.locator(".secs").inner_text()
    assert page.locator("#stages .stage[data-stage=code] pre").count() >= 1  # the program as it came out
    assert page.locator("#stages details.answer").count() >= 3  # each model answer, labelled
    # the 3D view drew the robot, the program is shown, the timeline has the calls
    assert page.evaluate("window.studio.view.rendered") > 0
    assert page.evaluate("window.studio.view.bodies.size") >= 4
    assert page.locator("#program .ln").count() >= 3
    duration = page.evaluate("window.studio.duration")
    assert duration > 0.5
    scrub(page, 0.0)
    head_at_0 = page.evaluate("window.studio.view.bodyQuaternion('head')")
    calls = page.evaluate("window.studio.run.calls")
    tilt = next(c for c in calls if c["skill"] == "tilt_head" and c["args"].get("angle", 0) != 0)
    scrub(page, tilt["t_end"])
    assert page.evaluate("window.studio.t") == pytest.approx(tilt["t_end"], abs=0.01)
    assert page.inner_text("[data-testid=time]").startswith(f"{tilt['t_end']:.2f}")
    assert page.evaluate("window.studio.view.bodyQuaternion('head')") != head_at_0, "the head nodded"
    assert page.locator("#program .ln.running").count() >= 1, "the running line is highlighted"
    page.click("#play")
    page.wait_for_function("!window.studio.playing", timeout=20_000)  # played to the end
    assert page.evaluate("window.studio.t") == pytest.approx(duration, abs=0.05)
    page.select_option("#compare", "oracle:nod")  # the oracle beside it, in the same scenario, with their DTW
    page.wait_for_selector("#compare-box:not([hidden])", timeout=20_000)
    assert "DTW" in page.inner_text("#compare-title") and page.evaluate("window.studio.compare.view.rendered") > 0
    assert not page.problems, page.problems


def test_moving_a_slider_resimulates_and_releasing_it_keeps_a_round(page):
    generate(page, NOD_GREEN)
    before = page.evaluate("window.studio.duration")
    rounds = page.locator("#history > li").count()
    set_slider(page, "nod_times", 6, commit=False)
    page.wait_for_function(f"window.studio.duration > {before} + 0.5", timeout=20_000)
    assert page.evaluate("window.studio.lastLatency.ms") < 10_000
    assert page.locator("#history > li").count() == rounds, "a preview keeps no round"
    assert "re-simulated in" in page.inner_text("[data-testid=latency]")
    set_slider(page, "nod_times", 6, commit=True)
    page.wait_for_function(f"document.querySelectorAll('#history > li').length === {rounds + 1}", timeout=20_000)
    assert page.locator("#history > li").last.get_attribute("data-kind") == "tune"
    assert "nod_times: int = 6" in page.inner_text("#program")
    page.select_option("[data-testid=param-blink_light_color]", "blue")
    page.wait_for_function("window.studio.run.trajectory.events.some(e => e.color === 'blue')", timeout=20_000)
    assert not page.problems, page.problems


def test_feedback_round_then_undo(page):
    generate(page, "Nod your head.", backend="replay", transcript="mobile_nod_modular.json")
    page.select_option("#feedback-replay", "mobile_nod_feedback_slower.json")
    page.fill("#feedback-text", "Nod more slowly.")
    page.click("#feedback-send")
    page.wait_for_selector("#history > li[data-kind=feedback]", timeout=60_000)
    assert page.locator("#stages .stage[data-stage=feedback]").count() == 1
    assert "feedback" in page.inner_text("#stages")
    page.click("#undo")
    page.wait_for_selector("#history > li.undone", timeout=20_000)
    assert page.locator("#history > li:not(.undone)").count() == 1
    assert "undid round 1" in page.inner_text("#status")
    assert not page.problems, page.problems


def test_save_as_skill_and_find_it_in_the_library(page):
    generate(page, NOD_GREEN)
    page.fill("#skill-name", "studio_nod_glow")
    page.click("#skill-save")
    page.wait_for_selector("#skills li[data-skill=studio_nod_glow]", timeout=20_000)
    page.click("#skills li[data-skill=studio_nod_glow]")
    page.wait_for_selector("#skill-source:not([hidden])", timeout=10_000)
    assert "def studio_nod_glow(" in page.inner_text("#skill-source")
    assert not page.problems, page.problems


def test_a_hand_edit_that_does_not_pass_shows_its_errors(page):
    generate(page, NOD_GREEN)
    page.click("#edit")
    page.fill("#editor", page.input_value("#editor") + "\n    import os\n")
    page.click("#edit-run")
    page.wait_for_selector("#edit-errors li", timeout=20_000)
    assert "line" in page.inner_text("#edit-errors")
    page.click("#edit-cancel")
    assert page.locator("#history > li").count() == 1, "nothing was changed"


def test_a_behaviour_reopened_later_shows_its_run_and_what_its_agents_said(page):
    generate(page, NOD_GREEN)
    bid = page.evaluate("window.studio.behaviour.id")
    page.reload()
    page.wait_for_function("window.studio && window.studio.ready && window.studio.run && window.studio.run.frames",
                           timeout=30_000)
    assert page.evaluate("window.studio.behaviour.id") == bid
    assert page.locator(f"#behaviours li.active[data-id='{bid}']").count() == 1
    assert page.locator("#stages .stage[data-stage=code] pre").count() == 1
    assert page.evaluate("window.studio.view.rendered") > 0
    assert not page.problems, page.problems
