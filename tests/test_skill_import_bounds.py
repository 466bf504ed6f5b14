"""Skill import reads bounded data, follows no links, and says clearly what is wrong with a malformed export."""

from __future__ import annotations

import json
import os
import zipfile

import pytest

from genem.skills import SkillError, SkillLibrary

NOD = 'def nodder(times: int = 2):\n    """Nod."""\n    for i in range(times):\n        tilt_head(angle=0.3)\n' \
      '        tilt_head(angle=0.0)\n'


def export(folder, meta, files=None):
    folder.mkdir()
    (folder / "skills.json").write_text(json.dumps(meta))
    for name, text in (files or {}).items():
        (folder / f"{name}.py").write_text(text)
    return folder


@pytest.mark.parametrize("meta, fragment", [
    ([1], "must be an object with a name"),
    ([{"name": "nodder"}], "robots must list"),
    ([{"name": "nodder", "robots": ["hexapod"]}], "robots must list"),
    ([{"name": "nodder", "robots": ["mobile"], "calls": "x"}], "calls must be a list"),
    ({"name": "nodder"}, "must be a list"),
    ([{"name": "x" * 10_000, "robots": ["mobile"]}], "longer than 64"),
])
def test_a_malformed_export_is_one_clear_error(tmp_path, meta, fragment):
    src = export(tmp_path / "exp", meta, {"nodder": NOD})
    with pytest.raises(SkillError, match=fragment):
        SkillLibrary(tmp_path / "lib").import_(src)


def test_a_deep_calls_chain_is_refused_not_a_traceback(tmp_path):
    meta = [{"name": f"s{i}", "robots": ["mobile"], "calls": [f"s{i + 1}"]} for i in range(3000)]
    src = export(tmp_path / "exp", meta, {f"s{i}": NOD.replace("nodder", f"s{i}") for i in range(3)})
    with pytest.raises(SkillError):
        SkillLibrary(tmp_path / "lib").import_(src)


def test_links_are_not_followed(tmp_path):
    src = tmp_path / "exp"
    src.mkdir()
    os.symlink("/dev/zero", src / "skills.json")
    with pytest.raises(SkillError, match="not a plain file"):
        SkillLibrary(tmp_path / "lib").import_(src)


def test_a_zip_bomb_is_refused_before_it_is_inflated(tmp_path):
    bomb = tmp_path / "bomb.zip"
    with zipfile.ZipFile(bomb, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("skills.json", json.dumps([{"name": "nodder", "robots": ["mobile"]}]))
        z.writestr("nodder.py", "#" * (50 << 20))
    assert bomb.stat().st_size < 1 << 20
    with pytest.raises(SkillError, match="at most"):
        SkillLibrary(tmp_path / "lib").import_(bomb)
    assert SkillLibrary(tmp_path / "lib").list() == []


def test_a_good_export_still_imports(tmp_path):
    src = export(tmp_path / "exp", [{"name": "nodder", "robots": ["mobile"]}], {"nodder": NOD})
    saved = SkillLibrary(tmp_path / "lib").import_(src)
    assert [s.name for s in saved] == ["nodder"]
