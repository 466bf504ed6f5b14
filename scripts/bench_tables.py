"""Kept for old command lines: `genem bench table3` and `genem bench table4` (options are passed to both)."""
import sys

from genem.cli import app

for suite in ("table3", "table4"):
    try:
        app(["bench", suite, "--out", f"out/bench-{suite}", *sys.argv[1:]])
    except SystemExit as e:
        if e.code:
            raise
