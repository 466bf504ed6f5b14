"""Kept for old command lines: the same as `genem bench study1 [OPTIONS]`."""
import sys

from genem.cli import app

app(["bench", "study1", *sys.argv[1:]])
