"""Move robot tables written inline in genem/pipeline/examples/<name>.toml (the bank's old layout) into
genem/robots/<robot>/examples/<name>.toml, keeping their text as written; then check that the bank loads as before.

For a branch that still edits the old layout: ``python scripts/split_example_bank.py`` after merging. A robot's
file that already exists with other content is left alone and reported (the loader then refuses the example,
which has that robot's side twice), so nothing is overwritten silently.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BANK = ROOT / "genem" / "pipeline" / "examples"
HEADER = re.compile(r"^\[([A-Za-z_][A-Za-z0-9_]*)\]\s*$")


def split(path: Path) -> list[str]:
    """Split one shared file; returns what could not be moved."""
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    heads = [i for i, line in enumerate(lines) if HEADER.match(line)]
    if not heads:
        return []
    problems, keep = [], lines[:heads[0]]
    for k, i in enumerate(heads):
        robot = HEADER.match(lines[i]).group(1)
        end = heads[k + 1] if k + 1 < len(heads) else len(lines)
        body = "".join(lines[i + 1:end]).strip("\n") + "\n"
        target = ROOT / "genem" / "robots" / robot / "examples" / path.name
        text = f"# {robot}'s side of the worked example genem/pipeline/examples/{path.name}\n" + body
        if target.exists() and target.read_text(encoding="utf-8") != text:
            problems.append(f"{target.relative_to(ROOT)} exists with other content; [{robot}] left in {path.name}")
            keep += lines[i:end]
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        (target.parent / "__init__.py").touch()
        target.write_text(text, encoding="utf-8")
    path.write_text("".join(keep).rstrip() + "\n", encoding="utf-8")
    return problems


def main() -> int:
    sys.path.insert(0, str(ROOT))
    from genem.pipeline import examples

    before = json.dumps([e.model_dump() for e in examples.load_examples()], sort_keys=True)
    problems = [p for f in sorted(BANK.glob("*.toml")) if f.name != examples.PARAPHRASES_FILE for p in split(f)]
    examples._examples.cache_clear()
    after = json.dumps([e.model_dump() for e in examples.load_examples()], sort_keys=True)
    for p in problems:
        print(p)
    print("the bank loads as before" if before == after else "the bank changed: compare the files by hand")
    return 1 if problems or before != after else 0


if __name__ == "__main__":
    raise SystemExit(main())
