"""Kept for old command lines: the same as `genem bench speed [OPTIONS]`."""
import sys

from genem.cli import app

app(["bench", "speed", *sys.argv[1:]])
