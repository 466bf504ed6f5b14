"""A tampered behaviour.json (not JSON, not UTF-8, wrong types, missing fields, values genem cannot use, a program
that does not pass the checks) on `genem tune`, `genem feedback` and `genem run DIR`: one clear line naming the file
and what is wrong, exit 2, and nothing in the folder changed. Also `--set` values that are not finite numbers."""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from genem.cli import app

runner = CliRunner()


@pytest.fixture(scope="module")
def made(tmp_path_factory) -> Path:
    """A behaviour folder written by `genem generate` (null backend: no model)."""
    root = tmp_path_factory.mktemp("made")
    folder = root / "nod"
    env_home = root / "home"
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", "Nod your head", "--backend", "null",
                        "--out", str(folder)], capture_output=True, text=True, timeout=300,
                       env={**__import__("os").environ, "GENEM_HOME": str(env_home), "GENEM_RETRIEVAL": "bm25"})
    assert r.returncode == 0, r.stderr
    return folder


def _tampered(record: dict, how: str) -> bytes:
    d = json.loads(json.dumps(record))
    first = d["rounds"][0]
    if how == "invalid_json":
        return b"{not json"
    if how == "empty":
        return b""
    if how == "not_an_object":
        return b"[1, 2]"
    if how == "not_utf8":
        return b"\xff\xfe{}"
    if how == "rounds_not_a_list":
        d["rounds"] = "x"
    elif how == "no_rounds":
        d["rounds"] = []
    elif how == "no_instruction":
        del d["instruction"]
    elif how == "robot_not_text":
        d["robot"] = 5
    elif how == "unknown_robot":
        d["robot"] = "tank"
    elif how == "unknown_scenario":
        d["scenario"] = "moon"
    elif how == "unknown_backend":
        d["backend"] = "evil"
    elif how == "code_not_text":
        first["code"] = 5
    elif how == "index_not_a_number":
        first["index"] = "zero"
    elif how == "bad_render":
        d["render"] = ["exe"]
    elif how == "newer_version":
        d["version"] = 99
    elif how == "chosen_out_of_range":
        first["chosen"] = 99
    elif how == "round_null":
        d["rounds"] = [None]
    elif how == "program_fails_checks":
        first["code"] = "import os\n\ndef nod():\n    os.system('echo hi')\n"
    elif how == "program_syntax":
        first["code"] = "def (:\n"
    else:
        raise AssertionError(how)
    return json.dumps(d).encode()


TAMPERING = ["invalid_json", "empty", "not_an_object", "not_utf8", "rounds_not_a_list", "no_rounds",
             "no_instruction", "robot_not_text", "unknown_robot", "unknown_scenario", "unknown_backend",
             "code_not_text", "index_not_a_number", "bad_render", "newer_version", "chosen_out_of_range",
             "round_null", "program_fails_checks", "program_syntax"]
COMMANDS = {
    "tune": ["tune", "{d}", "--set", "nod_times=3"],
    "feedback": ["feedback", "{d}", "nod three times"],
    "undo": ["feedback", "{d}", "--undo"],
    "run": ["run", "{d}", "--out", "{o}"],
}
# run DIR runs the folder's program.py; the record gives it only the robot and the scenario
NOT_FOR_RUN = {"program_fails_checks", "program_syntax", "code_not_text", "chosen_out_of_range", "unknown_backend",
               "bad_render", "index_not_a_number"}
ONLY_FOR = {"unknown_backend": "feedback"}  # (the one command that asks a backend)


def _snapshot(folder: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in folder.iterdir()}


@pytest.mark.parametrize("command", sorted(COMMANDS))
@pytest.mark.parametrize("how", TAMPERING)
def test_a_tampered_record_is_one_line_naming_the_file_exit_2_nothing_changed(made, tmp_path, how, command):
    if command == "run" and how in NOT_FOR_RUN:
        pytest.skip("run DIR does not use this part of the record")
    if ONLY_FOR.get(how, command) != command:
        pytest.skip(f"only {ONLY_FOR[how]} uses this part of the record")
    folder = tmp_path / "b"
    shutil.copytree(made, folder)
    record = json.loads((made / "behaviour.json").read_text(encoding="utf-8"))
    (folder / "behaviour.json").write_bytes(_tampered(record, how))
    before = _snapshot(folder)
    out = tmp_path / "out"
    r = runner.invoke(app, [a.format(d=folder, o=out) for a in COMMANDS[command]])
    text = (r.stderr if hasattr(r, "stderr") else r.output).strip()
    assert r.exit_code == 2, (r.exit_code, text, r.exception)
    lines = [line for line in text.splitlines() if line.strip()]
    assert lines and lines[0].startswith("error:"), text
    one = " ".join(lines)  # (the console wraps long lines)
    assert "behaviour.json" in one and "Traceback" not in one, one
    assert _snapshot(folder) == before and not out.exists()


def test_what_is_wrong_is_said(made, tmp_path):
    folder = tmp_path / "b"
    shutil.copytree(made, folder)
    record = json.loads((made / "behaviour.json").read_text(encoding="utf-8"))
    expected = {"index_not_a_number": "rounds.0.index:", "no_instruction": "instruction: Field required",
                "unknown_robot": "robot: 'tank' is not one of mobile, quadruped",
                "chosen_out_of_range": "rounds.0.chosen: 99", "newer_version": "version 99",
                "program_fails_checks": "the program of round 0 does not pass the checks"}
    for how, fragment in expected.items():
        (folder / "behaviour.json").write_bytes(_tampered(record, how))
        r = runner.invoke(app, ["tune", str(folder), "--set", "nod_times=3"])
        assert fragment in " ".join(r.output.split()), (how, r.output)


def test_a_record_without_a_working_program_is_bad_input_for_tune(made, tmp_path):
    folder = tmp_path / "b"
    shutil.copytree(made, folder)
    record = json.loads((made / "behaviour.json").read_text(encoding="utf-8"))
    record["rounds"][0]["ok"], record["rounds"][0]["error"] = False, "no candidate program passed the checks"
    (folder / "behaviour.json").write_text(json.dumps(record), encoding="utf-8")
    before = _snapshot(folder)
    r = runner.invoke(app, ["tune", str(folder), "--set", "nod_times=3"])
    assert r.exit_code == 2 and "no working program to tune" in " ".join(r.output.split())
    assert _snapshot(folder) == before


def test_the_untampered_folder_still_tunes(made, tmp_path):
    folder = tmp_path / "b"
    shutil.copytree(made, folder)
    r = runner.invoke(app, ["tune", str(folder), "--set", "nod_times=3"])
    assert r.exit_code == 0, r.output


@pytest.mark.parametrize("value", ["1e400", "-1e400", "inf", "-inf", "nan", "NaN", "infinity", "1" + "0" * 400,
                                   "-" + "9" * 5000])
def test_set_refuses_values_that_are_not_finite_or_overflow(made, tmp_path, value):
    folder = tmp_path / "b"
    shutil.copytree(made, folder)
    before = _snapshot(folder)
    for args in (["tune", str(folder), "--set", f"nod_depth={value}"],
                 ["run", "--oracle", "nod", "--out", str(tmp_path / "o"), "--set", f"times={value}"]):
        r = runner.invoke(app, args)
        assert r.exit_code == 2, (args, r.output, r.exception)
        assert "--set" in r.output and "Traceback" not in r.output, r.output
    assert _snapshot(folder) == before and not (tmp_path / "o").exists()


@pytest.mark.parametrize("args, fragment", [(["--seed", "-1"], "--seed"), (["--seed", "9" * 30], "--seed"),
                                            (["--samples", "1000000000"], "--samples"),
                                            (["--max-repairs", "99999999999"], "--max-repairs")])
def test_generate_refuses_numbers_out_of_their_range(tmp_path, args, fragment):
    out = tmp_path / "o"
    r = runner.invoke(app, ["generate", "Nod your head", "--backend", "null", "--out", str(out), *args])
    assert r.exit_code == 2 and fragment in r.output and not out.exists(), r.output
