"""Kept for old command lines: the same as `genem bench foundations [OPTIONS]`."""
import sys

from genem.cli import app

app(["bench", "foundations", *sys.argv[1:]])
