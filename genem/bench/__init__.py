"""Benchmarking behaviours: checks that read a run's trajectory and say whether it shows the behaviour."""

from genem.bench.checks import CHECKS, CheckResult, run_check

__all__ = ["CHECKS", "CheckResult", "run_check"]
