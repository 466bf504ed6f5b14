"""GenEM Studio's slider-to-frame latency for a 10 s behaviour (issue 12 asks for 300 ms).

    .venv/bin/python scripts/bench_studio.py [--reps 15] [--no-browser] [--screenshot docs/studio.png]

1. server side, through the API in process (FastAPI's test client): a slider preview is the program with the new
   value checked and run in the sandboxed simulator (`simulate`), then the 3D view's poses computed with MuJoCo and
   the answer encoded (`answer`); also the commit when the slider is let go (a tune round, the folder written).
2. end to end in Chromium (when Debian's chromium and playwright are installed): from the slider's input event in
   the page to the next animation frame after the new run is drawn, through the real server on 127.0.0.1.
The behaviour is made with the null backend (no model) and tuned to last 10 s.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import socket
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

INSTRUCTION = "Nod your head three times, then blink blue five times, then shake your head twice"
SHOT_INSTRUCTION = "When the person stops by, nod at them, say 'Hello there!' and glow blue"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-dev-shm-usage", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--ignore-gpu-blocklist"]


def stats(values: list[float]) -> str:
    values = sorted(values)
    p90 = values[min(len(values) - 1, round(0.9 * (len(values) - 1)))]
    return (f"median {statistics.median(values):6.0f} ms   p90 {p90:6.0f} ms   min {values[0]:5.0f}   "
            f"max {values[-1]:5.0f}")


def events(client, job: str) -> list[dict]:
    with client.stream("GET", f"/api/jobs/{job}/events") as s:
        return [json.loads(x[5:]) for x in s.iter_lines() if x.startswith("data:")]


def ten_second_behaviour(client) -> tuple[str, float]:
    """A behaviour made without a model, its blink lengthened until the run lasts 10 s (±0.1)."""
    r = client.post("/api/generate", json={"instruction": INSTRUCTION, "backend": "null", "robot": "mobile",
                                           "scenario": "empty"}).json()
    done = events(client, r["job"])[-1]
    assert done["type"] == "done" and done["ran"], done
    bid = r["behaviour"]
    lo, hi = 0.1, 2.0
    for _ in range(20):
        x = round((lo + hi) / 2, 4)
        params = {"blink_light_on_s": x, "blink_light_off_s": x}
        run = client.post(f"/api/behaviours/{bid}/tune", json={"params": params, "commit": False}).json()["run"]
        if abs(run["duration"] - 10.0) <= 0.1:
            break
        lo, hi = (x, hi) if run["duration"] < 10.0 else (lo, x)
    r = client.post(f"/api/behaviours/{bid}/tune", json={"params": {"blink_light_on_s": x, "blink_light_off_s": x}})
    return bid, r.json()["run"]["duration"]


def server_side(client, bid: str, reps: int) -> dict:
    simulate, answer, total, sizes = [], [], [], []
    for i in range(reps + 1):
        depth = 0.3 + 0.2 * (i % 2)
        started = time.perf_counter()
        r = client.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_depth": depth}, "commit": False})
        elapsed = time.perf_counter() - started
        data = r.json()
        if i == 0:
            continue  # the first also warms caches
        simulate.append(1000 * data["simulate_seconds"])
        answer.append(1000 * (data["seconds"] - data["simulate_seconds"]))
        total.append(1000 * elapsed)
        sizes.append(len(r.content))
    commits = []
    for i in range(max(3, reps // 3)):
        started = time.perf_counter()
        client.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_depth": 0.35 + 0.05 * (i % 2)}})
        commits.append(1000 * (time.perf_counter() - started))
    return {"simulate": simulate, "answer": answer, "total": total, "commit": commits,
            "kb": statistics.median(sizes) / 1024}


def browser_side(workspace: Path, library: Path, bid: str, reps: int, screenshot: Path | None) -> list[dict] | str:
    chromium = os.environ.get("GENEM_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return "playwright is not installed"
    if not Path(chromium).is_file():
        return f"no Chromium at {chromium}"
    # the server in a process of its own, as `genem studio` runs (not sharing this one's GIL with Playwright)
    import subprocess
    import urllib.request

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()
    server = subprocess.Popen([sys.executable, "-m", "genem.cli", "studio", "--port", str(port), "--workspace",
                               str(workspace), "--library", str(library)], stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, cwd=Path(__file__).resolve().parents[1])
    deadline = time.time() + 60
    while True:
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/api/info", timeout=2).read()
            break
        except OSError:
            if time.time() > deadline or server.poll() is not None:
                server.kill()
                return f"the studio did not start: {server.stderr.read().decode()[-300:]}"
            time.sleep(0.2)
    out: list[dict] = []
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1500, "height": 950})
            page.goto(f"http://127.0.0.1:{port}/#b={bid}")
            page.wait_for_function("window.studio && window.studio.ready && window.studio.run", timeout=60_000)
            for i in range(reps + 1):
                depth = 0.3 + 0.2 * (i % 2)
                page.evaluate("d => { window.studio.lastLatency = null; const s = document.querySelector("
                              "'[data-testid=param-nod_depth]'); s.value = d; "
                              "s.dispatchEvent(new Event('input', {bubbles: true})); }", depth)
                page.wait_for_function("window.studio.lastLatency !== null", timeout=30_000)
                if i:
                    out.append(page.evaluate("window.studio.lastLatency"))
            if screenshot is not None:  # a behaviour with a person, generated in the page, at its first words
                page.fill("#instruction", SHOT_INSTRUCTION)
                page.select_option("#backend", "null")
                page.select_option("#scenario", "stop_by")
                page.click("#generate")
                page.wait_for_selector("[data-testid=job-done]", timeout=120_000)
                page.wait_for_function("window.studio.run && window.studio.run.frames && "
                                       "window.studio.behaviour.instruction.startsWith('When the person')")
                said = page.evaluate("(window.studio.run.trajectory.events.find(e => e.kind === 'say') || {t: 1}).t")
                page.evaluate("t => { const s = document.getElementById('scrub'); s.value = t;"
                              " s.dispatchEvent(new Event('input', {bubbles: true})); }", said + 0.6)
                page.wait_for_timeout(300)
                screenshot.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(screenshot))
            browser.close()
    finally:
        server.terminate()
        server.wait(10)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=15)
    ap.add_argument("--no-browser", action="store_true", help="Only the server-side figures.")
    ap.add_argument("--screenshot", type=Path, help="Also save a screenshot of the studio (e.g. docs/studio.png).")
    args = ap.parse_args()
    from fastapi.testclient import TestClient

    from genem.studio import create_app

    root = Path(tempfile.mkdtemp(prefix="genem-bench-studio-"))
    os.environ.setdefault("GENEM_HOME", str(root / "home"))
    workspace, library = root / "ws", root / "lib"
    try:
        with TestClient(create_app(workspace, library), base_url="http://127.0.0.1") as client:
            bid, duration = ten_second_behaviour(client)
            print(f"behaviour: {INSTRUCTION!r} (null backend), tuned to {duration:.2f} s simulated, mobile robot")
            s = server_side(client, bid, args.reps)
        print(f"server, slider preview (n={args.reps}):")
        print(f"  simulate (check + sandboxed run)      {stats(s['simulate'])}")
        print(f"  3D poses + answer ({s['kb']:.0f} KB JSON)        {stats(s['answer'])}")
        print(f"  whole request, in process             {stats(s['total'])}")
        print(f"  commit on release (tune round, save)  {stats(s['commit'])}")
        if not args.no_browser:
            e2e = browser_side(workspace, library, bid, args.reps, args.screenshot)
            if isinstance(e2e, str):
                print(f"browser: not measured ({e2e})")
            else:
                print("browser, slider input -> next frame after the new run is drawn "
                      f"(Chromium, software GL, n={len(e2e)}):")
                print(f"  in the studio: simulate               {stats([x['simulate_ms'] for x in e2e])}")
                print(f"  in the studio: simulate + poses        {stats([x['server_ms'] for x in e2e])}")
                print(f"  request (HTTP, server, JSON parse)    {stats([x['request_ms'] for x in e2e])}")
                print(f"  draw (3D view, timeline, plots)       {stats([x['draw_ms'] for x in e2e])}")
                print(f"  end to end                            {stats([x['ms'] for x in e2e])}")
            if args.screenshot:
                print(f"screenshot: {args.screenshot}")
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
