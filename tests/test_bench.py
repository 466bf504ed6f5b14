"""genem bench: suites on the null backend and on a scripted model, the report files, resume, leave-one-out,
and --concurrency against a real llama_cpp.server."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from genem.bench import suites as suites_module
from genem.bench.cases import generalize_cases
from genem.bench.command import bench
from genem.bench.runner import BenchError
from genem.bench.samples import Sample
from genem.bench.suites import Options
from genem.cli import app
from genem.llm import make_backend
from genem.llm.base import LLMRequest, LLMResponse, Message
from genem.pipeline.assemble import _bank_values
from genem.pipeline.feedback_bank import default_index
from genem.pipeline.session import Session

runner = CliRunner()


class Scripted:
    """A stand-in model that always answers usefully in the form asked: a short reasoning, a one-step
    procedure naming the robot's first skill in the prompt, and for values the worked answer it was shown."""

    name = "scripted"
    model = "scripted"

    def complete(self, request: LLMRequest) -> LLMResponse:
        if request.agent == "instruction":
            text = "Reasoning: be clear.\nHuman expression: Nod."
        elif request.agent == "procedure":
            text = "Reasoning: the head nods.\nProcedure:\n1. Nod (`wait`)."
        elif request.agent == "feedback":
            text = "Reasoning: more.\nChange: slower.\nRedo: code"
        else:  # values: repeat the worked answer (the assistant turn before the question)
            text = next(m.content for m in reversed(request.messages) if m.role == "assistant")
        return LLMResponse(text=text, backend=self.name, model=self.model)


@pytest.fixture
def scripted(monkeypatch):
    real = suites_module.make_backend
    monkeypatch.setattr(suites_module, "make_backend",
                        lambda name, **kw: Scripted() if name == "local" else real(name, **kw))


def test_null_backend_never_answers_usefully():
    llm = make_backend("null")
    response = llm.complete(LLMRequest(agent="codegen", messages=[Message(role="user", content="hi")]))
    assert response.text == "" and llm.name == "null"


def test_study1_on_null_writes_the_three_outputs_and_marks_fallbacks(tmp_path):
    out = tmp_path / "r"
    result = runner.invoke(app, ["bench", "study1", "--robots", "mobile", "--backend", "null",
                                 "--cases", "nod,follow", "--out", str(out)])
    assert result.exit_code == 0, result.output
    data = json.loads((out / "report.json").read_text())
    samples = [Sample(**s) for s in data["samples"]]
    assert len(samples) == 4  # 2 behaviours x 2 modes, null only
    assert all(not s.generated for s in samples)
    e2e = [s for s in samples if s.mode == "end-to-end"]
    assert all(s.fallback and s.executed for s in e2e)  # copy-and-adapt installed another example's defaults
    assert all(s.example not in ("nod", "follow") for s in e2e)  # leave-one-out
    assert all(s.dtw is not None and s.dtw > 0 for s in e2e)
    modular = [s for s in samples if s.mode == "modular"]
    assert all(s.fallback and not s.generated for s in modular)  # no agent gave anything usable
    report = (out / "report.md").read_text()
    assert "## Study 1" in report and "| nod |" in report
    assert (out / "study1_mobile_end-to-end.png").stat().st_size > 1000


def test_resume_skips_done_samples_and_refuses_to_overwrite(tmp_path):
    out = tmp_path / "r"
    args = ["bench", "study1", "--robots", "quadruped", "--modes", "end-to-end", "--backend", "null",
            "--cases", "nod", "--out", str(out)]
    assert runner.invoke(app, args).exit_code == 0
    before = (out / "report.json").read_text()
    again = runner.invoke(app, args)
    assert again.exit_code == 2 and "--resume" in again.output
    assert (out / "report.json").read_text() == before
    resumed = runner.invoke(app, [*args, "--resume"])
    assert resumed.exit_code == 0 and "already in" in resumed.output
    assert len(json.loads((out / "report.json").read_text())["samples"]) == 1


@pytest.mark.parametrize("args, message", [
    (["nosuch"], "unknown suite"),
    (["study1", "--robots", "drone"], "unknown robot"),
    (["study1", "--modes", "fast"], "unknown mode"),
    (["study1", "--cases", "dance", "--backend", "null"], "unknown behaviour"),
    (["generalize", "--split", "train", "--backend", "null"], "--split"),
    (["study1", "--samples", "0"], "at least 1"),
])
def test_bad_options_exit_2_and_write_nothing(tmp_path, args, message):
    out = tmp_path / "r"
    result = runner.invoke(app, ["bench", *args, "--out", str(out)])
    assert result.exit_code == 2 and message in result.output
    assert not out.exists()


def test_scripted_model_counts_as_generated_beside_null(tmp_path, scripted):
    case = generalize_cases("dev", "mobile")[0]
    report = bench(Options(suite="generalize", robots=("mobile",), modes=("end-to-end",), cases=(case.name,)),
                   tmp_path / "g")
    by_backend = {s.backend: s for s in report.samples}
    assert set(by_backend) == {"local", "null"}
    assert by_backend["local"].generated and not by_backend["local"].fallback
    assert by_backend["null"].fallback and not by_backend["null"].generated
    assert by_backend["local"].split == "dev" and by_backend["local"].check_details
    assert "## Generalize" in (tmp_path / "g" / "report.md").read_text()


def test_table4_rows_per_kind_and_phrasing(tmp_path, scripted):
    report = bench(Options(suite="table4", cases=("excuse",)), tmp_path / "t4")
    ours = [s for s in report.samples if s.backend == "local"]
    assert {(s.kind, s.phrasing) for s in ours} == {(k, p) for k in ("insert", "swap", "loop", "remove")
                                                     for p in ("bank", "new")}
    assert all(s.extra.get("feedback") for s in ours if s.executed)
    assert "Table 4" in (tmp_path / "t4" / "report.md").read_text()


def test_table3_counts_learned_skills_and_leaves_the_behaviour_out(tmp_path, scripted):
    report = bench(Options(suite="table3", cases=("confusion",)), tmp_path / "t3")
    ours = next(s for s in report.samples if s.backend == "local")
    assert ours.robot == "quadruped" and "learned_called" in ours.extra
    assert ours.example != "express_confusion"  # its own worked example is left out
    assert "Table 3" in (tmp_path / "t3" / "report.md").read_text()


def test_leave_one_out_reaches_every_retrieval():
    session = Session("mobile", Scripted(), exclude=("nod",))
    b = session.generate("Nod your head.", scenario="empty")
    rnd = b.record.last
    examples = {k: v for k, v in rnd.retrieved.items() if k in ("instruction", "procedure", "codegen")}
    assert len(examples) == 3 and all("nod" not in names for names in examples.values()), rnd.retrieved
    assert all(c.example != "nod" for c in rnd.candidates)
    shots = default_index().closest("Nod twice.", 10, "mobile", exclude=("nod",))
    assert shots and all(s.example != "nod" for s in shots)
    assert any(s.example == "nod" for s in default_index().closest("Nod twice.", 10, "mobile"))
    everything, without = _bank_values("mobile"), _bank_values("mobile", frozenset({"nod"}))
    assert sum(map(len, without.values())) < sum(map(len, everything.values()))


def test_retrieval_suite_prints_figures_beside_chance(tmp_path):
    report = bench(Options(suite="retrieval"), tmp_path / "ret")
    fig = report.figures["retrieval"]
    assert fig["bm25"]["top1"] > fig["chance"]["top1"]
    assert fig["semantic"]["top1"] > fig["bm25"]["top1"]  # the embedded MiniLM, installed with the package
    assert "chance" in (tmp_path / "ret" / "report.md").read_text()


def test_unknown_suite_is_refused(tmp_path):
    with pytest.raises(BenchError):
        bench(Options(suite="nosuch"), tmp_path / "x")


from tests.test_openai_backend import ALIAS, server_url  # noqa: E402,F401  (the real llama_cpp.server fixture)


def test_concurrency_against_a_real_llama_cpp_server(tmp_path, server_url):  # noqa: F811
    """Two samples at once against python -m llama_cpp.server: both reach the report, beside null."""
    out = tmp_path / "c"
    result = runner.invoke(app, ["bench", "study1", "--backend", "openai", "--base-url", server_url,
                                 "--model", ALIAS, "--strategy", "adapt", "--robots", "mobile",
                                 "--modes", "end-to-end", "--cases", "nod,shake", "--concurrency", "2",
                                 "--out", str(out)])
    assert result.exit_code == 0, result.output
    samples = [Sample(**s) for s in json.loads((out / "report.json").read_text())["samples"]]
    ours = [s for s in samples if s.backend == "openai"]
    assert sorted(s.case for s in ours) == ["nod", "shake"]
    assert all(s.model == ALIAS for s in ours)
    assert len([s for s in samples if s.backend == "null"]) == 2
