"""Measure the live Foxglove view: start `genem run --oracle ORACLE --live`, connect a WebSocket client on 127.0.0.1,
subscribe to every channel and report the message rate, the bytes sent and how far each frame's arrival strays
from the wall-clock schedule (arrival - t / speed, against the median frame's).

    python scripts/bench_live.py [--oracle teach] [--robot mobile] [--speed 1]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import re
import struct
import sys
import tempfile
import time
from pathlib import Path

import websockets

ROOT = Path(__file__).resolve().parents[1]


async def bench(oracle: str, robot: str, speed: float) -> dict:
    out = Path(tempfile.mkdtemp(prefix="genem_live_")) / "run"
    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    started = time.monotonic()
    proc = await asyncio.create_subprocess_exec(
        sys.executable, "-m", "genem.cli", "run", "--oracle", oracle, "--robot", robot, "--out", str(out), "--live",
        "--live-port", "0", "--live-exit", "--live-speed", str(speed), "--live-wait", "60", env=env,
        cwd=str(out.parent), stdout=asyncio.subprocess.DEVNULL, stderr=asyncio.subprocess.PIPE)
    while True:
        line = (await proc.stderr.readline()).decode()
        if not line:
            raise SystemExit("genem ended before it served")
        if m := re.search(r"ws://127\.0\.0\.1:(\d+)", line):
            port = int(m.group(1))
            break
    bound_s = time.monotonic() - started
    per_topic: dict[str, list[int]] = {}
    state: list[tuple[float, float]] = []  # (arrival, simulated t)
    async with websockets.connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"], max_size=None) as ws:
        connected_s = time.monotonic() - started
        topics: dict[int, str] = {}
        subscribed_at = None
        async for raw in ws:
            if isinstance(raw, str):
                msg = json.loads(raw)
                if msg["op"] == "advertise":  # subscribe to each channel as it comes
                    subs = []
                    for ch in msg["channels"]:
                        topics[ch["id"]] = ch["topic"]
                        subs.append({"id": ch["id"], "channelId": ch["id"]})
                    await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
                    subscribed_at = subscribed_at or time.monotonic()
                continue
            if raw[0] != 0x01:
                continue
            sub, _ = struct.unpack_from("<IQ", raw, 1)
            per_topic.setdefault(topics[sub], []).append(len(raw))
            if topics[sub] == "/state":
                state.append((time.monotonic(), json.loads(raw[13:])["t"]))
    await proc.wait()
    first = state[0][0]
    offsets = sorted((arr - t / speed) * 1000 for arr, t in state)  # arrival less the frame's schedule
    late = [o - offsets[len(offsets) // 2] for o in offsets]  # against the median frame: the pacing's jitter
    wall = state[-1][0] - first
    n = sum(len(v) for v in per_topic.values())
    size = sum(sum(v) for v in per_topic.values())
    return {"oracle": oracle, "robot": robot, "speed": speed, "simulated_s": state[-1][1], "wall_s": round(wall, 3),
            "server_bound_after_s": round(bound_s, 2), "connected_after_s": round(connected_s, 2),
            "first_frame_after_subscribe_s": round(first - subscribed_at, 3),
            "frames": len(state), "messages": n, "messages_per_s": round(n / wall, 1),
            "kbytes": round(size / 1024, 1), "kbytes_per_s": round(size / 1024 / wall, 1),
            "per_topic": {t: {"messages": len(v), "mean_bytes": round(sum(v) / len(v))} for t, v in per_topic.items()},
            "frame_vs_median_schedule_ms": {"p90": round(late[int(len(late) * 0.9)], 2),
                              "p99": round(late[int(len(late) * 0.99)], 2), "max": round(late[-1], 2),
                              "min": round(late[0], 2)}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--oracle", default="teach")
    ap.add_argument("--robot", default="mobile")
    ap.add_argument("--speed", type=float, default=1.0)
    args = ap.parse_args()
    print(json.dumps(asyncio.run(bench(args.oracle, args.robot, args.speed)), indent=2))


if __name__ == "__main__":
    main()
