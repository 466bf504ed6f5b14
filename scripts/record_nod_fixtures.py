"""Re-record tests/fixtures/mobile_nod_{modular,feedback_slower,feedback_green}.json from the embedded model, the way
tests/test_pipeline_replay.py replays them: lexical retrieval, a fresh GenEM home for each round (no preference
remembered from the round before), the green round on the replayed slower one.

    .venv/bin/python scripts/record_nod_fixtures.py   # about a minute on 2 cores; prints each round's plan
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

os.environ["GENEM_RETRIEVAL"] = "bm25"
os.environ["GENEM_HOME"] = tempfile.mkdtemp()  # no user's learned skills, preferences or config in the prompts
os.environ.setdefault("GENEM_CACHE_DIR", tempfile.mkdtemp())
os.environ.setdefault("GENEM_CONFIG", str(Path(tempfile.mkdtemp()) / "config.toml"))

from genem import GenEM  # noqa: E402

FIXTURES = Path(__file__).resolve().parent.parent / "tests" / "fixtures"
NOD = "Nod your head."


def main() -> None:
    base, slower, green = (FIXTURES / f"mobile_nod_{n}.json" for n in ("modular", "feedback_slower", "feedback_green"))
    GenEM("mobile", backend="local", record=base).generate(NOD)
    b = GenEM("mobile", backend="replay", replay=base).generate(NOD)
    first = GenEM("mobile", backend="local", record=slower).feedback(b, "Nod more slowly.")
    print("slower", first.ran, first.record.last.plan, first.record.last.edits)
    os.environ["GENEM_HOME"] = tempfile.mkdtemp()  # as in the test: the slower round's preference is not remembered
    b = GenEM("mobile", backend="replay", replay=base).generate(NOD)
    first = GenEM("mobile", backend="replay", replay=slower).feedback(b, "Nod more slowly.")
    after = GenEM("mobile", backend="local", record=green).feedback(first, "Blink the light green before you nod.")
    print("green", after.ran, after.record.last.plan, after.record.last.edits)


if __name__ == "__main__":
    main()
