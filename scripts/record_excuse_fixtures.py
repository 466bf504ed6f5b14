"""Re-record tests/fixtures/mobile_excuse_*.json from the embedded model, the way tests/test_pipeline_replay.py
replays them: lexical retrieval, the generate round replayed fresh before each feedback kind.

    .venv/bin/python scripts/record_excuse_fixtures.py   # about 4 minutes on 2 cores; prints each kind's edit
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

os.environ["GENEM_RETRIEVAL"] = "bm25"
os.environ.setdefault("GENEM_HOME", tempfile.mkdtemp())  # no user's learned skills or config in the prompts
os.environ.setdefault("GENEM_CACHE_DIR", tempfile.mkdtemp())
os.environ.setdefault("GENEM_CONFIG", str(Path(tempfile.mkdtemp()) / "config.toml"))

from genem import GenEM  # noqa: E402
from genem.bench.feedback import feedback_cases, feedback_met  # noqa: E402
from genem.oracle import BEHAVIOURS  # noqa: E402

FIXTURES = Path(__file__).resolve().parent.parent / "tests" / "fixtures"


def main() -> None:
    info = BEHAVIOURS["excuse"]
    base = FIXTURES / "mobile_excuse_modular.json"
    GenEM("mobile", backend="local", strategy="adapt", record=base).generate(info["instruction"],
                                                                              scenario=info["scenario"])
    for kind, case in feedback_cases()["excuse"].items():
        engine = GenEM("mobile", backend="replay", replay=base)
        b = engine.generate(info["instruction"], scenario=info["scenario"])
        live = GenEM("mobile", backend="local", strategy="adapt", record=FIXTURES / f"mobile_excuse_feedback_{kind}.json")
        after = live.feedback(b, case["feedback"])
        print(kind, after.ran, after.record.last.edits, "met" if feedback_met(case, after.result.trace,
                                                                               b.result.trace) else "NOT met")


if __name__ == "__main__":
    main()
