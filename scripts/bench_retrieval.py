"""Kept for old command lines: the same as `genem bench retrieval [OPTIONS]`."""
import sys

from genem.cli import app

app(["bench", "retrieval", *sys.argv[1:]])
