"""The `genem` command line: a thin layer over the package (robots, scenarios, run)."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any, Optional

import typer
from rich.console import Console
from rich.syntax import Syntax
from rich.table import Table

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False, rich_markup_mode=None,
                  help="GenEM: generative expressive robot behaviours, offline.")
out_console = Console()
err_console = Console(stderr=True)
VERBOSE = False


def _version(value: bool) -> None:
    if value:
        from importlib.metadata import PackageNotFoundError, version

        try:
            out_console.print(f"genem {version('genem')}", highlight=False)
        except PackageNotFoundError:  # pragma: no cover - running from a checkout that was never installed
            out_console.print("genem (not installed)")
        raise typer.Exit()


@app.callback()
def _options(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version."),
    verbose: bool = typer.Option(False, "--verbose", "-v", help="Show tracebacks of unexpected errors."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print only results and errors."),
) -> None:
    """GenEM: generative expressive robot behaviours, offline."""
    global VERBOSE
    VERBOSE = verbose
    if quiet:
        out_console.quiet = True


def _config():
    """The settings (defaults, config file, GENEM_* variables); a bad file or variable is one clear error."""
    from genem.config import ConfigError, load_config

    import os

    try:
        settings = load_config().settings
    except ConfigError as e:
        fail(str(e))
    if settings.threads and not os.environ.get("GENEM_THREADS"):  # the local backend reads it
        os.environ["GENEM_THREADS"] = str(settings.threads)
    if settings.request_deadline and not os.environ.get("GENEM_REQUEST_DEADLINE"):  # and the openai backend this
        os.environ["GENEM_REQUEST_DEADLINE"] = str(settings.request_deadline)
    if settings.stage_deadline and not os.environ.get("GENEM_STAGE_DEADLINE"):  # every stage of the session this
        os.environ["GENEM_STAGE_DEADLINE"] = str(settings.stage_deadline)
    return settings


def main() -> None:
    """The `genem` entry point: an unexpected error is one line (its traceback with --verbose)."""
    import sys

    try:
        app()
    except Exception as e:  # noqa: BLE001 - the last line of defence: typer.Exit and bad input never get here
        if VERBOSE or "--verbose" in sys.argv or "-v" in sys.argv:
            raise
        err_console.print(f"[bold red]error:[/] {type(e).__name__}: {_t(e)} (run with --verbose for the traceback)",
                          highlight=False, soft_wrap=True)
        sys.exit(EXIT_FAILED_RUN)

EXIT_FAILED_RUN = 1
EXIT_BAD_INPUT = 2
LIBRARY_OPTION = typer.Option(None, "--library", help="Library folder (default: GENEM_HOME or the user data folder).")


_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f\x9b]")


def _t(text: object) -> str:
    """Text that did not come from genem's own strings (a model's answer, a user's input, a file name), made safe
    to print: Rich markup escaped, terminal control characters removed."""
    from rich.markup import escape

    return escape(_CONTROL.sub("", str(text)))


def fail(message: str) -> None:
    """One clear line on stderr and exit 2."""
    err_console.print(f"[bold red]error:[/] {_t(message)}", highlight=False, soft_wrap=True)
    raise typer.Exit(EXIT_BAD_INPUT)


STRICT_OPTION = typer.Option(False, "--strict", help="Exit 1 when the program ran but the critic did not find "
                             "in its trace everything that was asked (otherwise a warning).")
FORCE_OPTION = typer.Option(False, "--force", help="Write into a folder that already has files: genem replaces "
                            "only the files it wrote there and keeps the rest.")


def _check_out(out: Path, force: bool) -> None:
    """Refuse an output folder before any work is done (the current folder, a file, a non-empty folder without
    --force, a parent that is a file or not writable): bad input never touches a folder."""
    import os

    from genem.execution.artifacts import FolderRefused, occupied, refuse_target

    try:
        refuse_target(out)
    except FolderRefused as e:
        fail(str(e))
    for parent in Path(out).absolute().parents:
        if parent.exists():
            if not parent.is_dir():
                fail(f"cannot write {out}: {parent} is a file, not a folder")
            if not os.access(parent, os.W_OK):
                fail(f"cannot write {out}: {parent} is not writable")
            break
    if occupied(out) and not force:
        fail(f"{out} already has files in it: pass --force to replace what genem wrote there (other files are "
             "kept), or choose another --out")


def _check_bag(out: Path, formats) -> None:
    """--render mcap writes OUT/bag/: refuse one genem did not write before any work is done."""
    from genem.execution.artifacts import foreign_subfolder

    if (bag := foreign_subfolder(out, formats)) is not None:
        fail(f"{bag} was not written by genem: move it away (--render mcap writes the bag there) or choose another --out")


LIVE_PORT = 8766  # genem.export.foxglove_live.DEFAULT_PORT (not imported here: the CLI starts without the SDK)
LIVE_OPTION = typer.Option(False, "--live", help="Serve the run live to Foxglove over WebSocket on 127.0.0.1 "
                           "(needs pip install 'genem[live]').")
LIVE_PORT_OPTION = typer.Option(LIVE_PORT, "--live-port", help="Port of the live view (0: any free one).")
LIVE_WAIT_OPTION = typer.Option(120.0, "--live-wait", help="Seconds the live view waits for a viewer before it "
                                "gives up (0: play at once).")
LIVE_SPEED_OPTION = typer.Option(1.0, "--live-speed", help="Live playback speed, a factor of real time.")
LIVE_EXIT_OPTION = typer.Option(False, "--live-exit", help="Stop the live view when the run has played (default: "
                                "keep showing the final frame until Ctrl-C).")


class _Live:
    """The live view of a run: bound before the work, played after the files are written."""

    def __init__(self, server, wait_s: float, speed: float, hold: bool):
        self.server, self.wait_s, self.speed, self.hold = server, wait_s, speed, hold

    def play(self, traj) -> None:
        from genem.export.foxglove_live import LiveError

        say = lambda line: err_console.print(_t(line), highlight=False, soft_wrap=True)  # noqa: E731
        try:
            self.server.play(traj, wait_s=self.wait_s, speed=self.speed, hold=self.hold, say=say)
        except LiveError as e:
            err_console.print(f"[bold red]error:[/] {_t(e)}", highlight=False, soft_wrap=True)
        except KeyboardInterrupt:
            if not self.server.holding:  # before the run had played: interrupted (the files are written)
                self.server.close()
                err_console.print("[bold yellow]interrupted:[/] live view stopped before the run had played",
                                  highlight=False)
                raise typer.Exit(130) from None
            say("live view: stopped")
        finally:
            self.server.close()


def _start_live(ctx: typer.Context, live: bool, port: int, wait_s: float, speed: float,
                exit_: bool) -> Optional[_Live]:
    """Check the live options and bind the live view's server before any work (bad input: nothing is written);
    it is closed when the command ends."""
    if not live:
        if (port, wait_s, speed, exit_) != (LIVE_PORT, 120.0, 1.0, False):
            fail("--live-port, --live-wait, --live-speed and --live-exit need --live")
        return None
    from genem.export.foxglove_live import LiveError, LiveServer, check_options

    try:
        check_options(port, wait_s, speed)
        server = LiveServer(port)
    except LiveError as e:
        fail(str(e))
    ctx.call_on_close(server.close)
    err_console.print(f"live view: {server.url} (Foxglove: Open connection > Foxglove WebSocket > {server.url}; "
                      f"or in a browser: {server.app_url()})", highlight=False, soft_wrap=True)
    return _Live(server, wait_s, speed, hold=not exit_)


JSON_OPTION = typer.Option(False, "--json", help="Print JSON.")


def _json(data) -> None:
    out_console.print_json(json.dumps(data, ensure_ascii=False))


MAX_TIME_LIMIT_S = 600.0
MAX_PROGRAM_BYTES = 200_000
MIN_PERSON_DISTANCE_M = 0.3  # the safety layer's distance to a person cannot be switched off


def _parse_value(text: str) -> Any:
    import math
    import sys

    lowered = text.lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    for cast in (int, float):
        try:
            value = cast(text)
        except ValueError:
            continue
        if isinstance(value, float) and not math.isfinite(value):
            fail(f"--set value {text[:40]!r} is not a finite number")
        if isinstance(value, int) and abs(value) > sys.float_info.max:  # no skill takes it; as a float it is inf
            fail(f"--set value {text[:40]!r}... is too large ({len(text)} digits)")
        return value
    return text


MAX_SAMPLES = 20
MAX_REPAIRS = 10
MAX_SEED = 2 ** 31 - 1


def _check_seed(seed: int) -> None:
    if not 0 <= seed <= MAX_SEED:  # backends take a 32-bit seed (and genem derives more from it)
        fail(f"--seed must be a whole number from 0 to {MAX_SEED}, not {str(seed)[:40]}")


def parse_sets(items: list[str]) -> dict[str, Any]:
    params: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip().isidentifier():
            fail(f"--set expects NAME=VALUE, got {item!r}")
        params[key.strip()] = _parse_value(value.strip())
    return params


@app.command()
def robots(name: Optional[str] = typer.Argument(None, metavar="NAME", help="Show this robot's API as the code "
                                                                            "agent sees it."),
           as_json: bool = JSON_OPTION) -> None:
    """List the robots, or print one robot's API."""
    from genem.robots import ROBOTS, load_robot

    if name is None and as_json:
        _json([{"robot": k, "description": c.description.summary, "skills": [s.name for s in c.description.skills]}
               for k, c in ROBOTS.items()])
        return
    if name is None:
        table = Table("robot", "description", "skills")
        for key, cls in ROBOTS.items():
            table.add_row(key, cls.description.summary, str(len(cls.description.skills)))
        out_console.print(table)
        return
    try:
        description = load_robot(name)
    except KeyError as e:
        fail(str(e.args[0]))
    if as_json:
        out_console.print_json(description.model_dump_json())
        return
    out_console.print(Syntax(description.api_listing(), "python", theme="ansi_dark", word_wrap=True))


scenarios_app = typer.Typer(help="The scenarios (people and walls the robot meets): built-in, or your own "
                                  "NAME.toml (see `genem scenarios show empty`).")
app.add_typer(scenarios_app, name="scenarios")


def _check_scenario(name: str):
    from genem.sim.scenarios import ScenarioError, get_scenario

    try:
        return get_scenario(name)
    except KeyError as e:
        fail(str(e.args[0]))
    except ScenarioError as e:
        fail(str(e))


@scenarios_app.callback(invoke_without_command=True)
def scenarios(ctx: typer.Context, as_json: bool = typer.Option(False, "--json", help="Print JSON.")) -> None:
    """List the scenarios (people and walls the robot meets)."""
    from genem.sim.scenarios import SCENARIOS

    if ctx.invoked_subcommand is not None:
        return
    if as_json:
        _json([{"scenario": s.name, "people": len(s.people), "summary": s.summary} for s in SCENARIOS.values()])
        return
    table = Table("scenario", "people", "what happens")
    for s in SCENARIOS.values():
        table.add_row(s.name, str(len(s.people)), s.summary)
    out_console.print(table)


@scenarios_app.command("show")
def scenarios_show(name: str = typer.Argument(..., metavar="NAME", help="A built-in scenario or a NAME.toml file."),
                   as_json: bool = typer.Option(False, "--json", help="Print JSON.")) -> None:
    """Show a scenario as its TOML (copy a built-in one to start your own), after checking it."""
    from importlib import resources

    from genem.sim.scenarios import SCENARIOS

    scenario = _check_scenario(name)
    if as_json:
        from dataclasses import asdict

        _json(asdict(scenario))
        return
    if name in SCENARIOS:
        text = resources.files("genem.sim").joinpath("scenario_files", f"{name}.toml").read_text(encoding="utf-8")
    else:
        text = Path(name).read_text(encoding="utf-8")
    out_console.print(Syntax(text, "toml", theme="ansi_dark"))


@app.command()
def oracles(as_json: bool = typer.Option(False, "--json", help="Print JSON.")) -> None:
    """List the hand-authored oracle behaviours and their scenarios."""
    from genem.oracle import BEHAVIOURS

    if as_json:
        _json([{"behaviour": n, "scenario": i["scenario"], "instruction": i["instruction"]}
               for n, i in BEHAVIOURS.items()])
        return
    table = Table("behaviour", "scenario", "instruction")
    for name, info in BEHAVIOURS.items():
        table.add_row(name, info["scenario"], info["instruction"])
    out_console.print(table)


TARGET_OPTION = typer.Option(None, "--target", help="Then play the checked behaviour on a robot: reachy-mini "
                             "(on localhost), reachy-mini:HOST or reachy-mini:HOST:PORT (robot reachy_mini; "
                             "needs pip install 'genem[reachy]').")
CONNECT_TIMEOUT_OPTION = typer.Option(5.0, "--connect-timeout", help="Seconds to wait for the --target robot "
                                      "to answer.")


def _read_program(path: Path) -> str:
    if not path.exists():
        fail(f"program file not found: {path}")
    if not path.is_file():
        fail(f"program path is not a file: {path}")
    try:
        size = path.stat().st_size
        if size > MAX_PROGRAM_BYTES:  # checked before reading: a huge file is never read whole
            fail(f"{path} is {size} bytes; a behaviour program is at most {MAX_PROGRAM_BYTES} bytes")
        data = path.read_bytes()
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror or e}")
    if data.startswith(b"\xef\xbb\xbf"):  # a UTF-8 byte-order mark, as some editors write
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        fail(f"{path} is not UTF-8 text (byte {e.start}: {data[e.start:e.start + 1]!r})")
    raise AssertionError  # unreachable


@app.command()
def run(
    program: Optional[Path] = typer.Argument(None, metavar="PROGRAM", help="Behaviour program (.py) to run, or a "
                                             "behaviour folder (its program.py, robot and scenario)."),
    robot: Optional[str] = typer.Option(None, "--robot", "-r", help="A robot of `genem robots` (default: the folder's, "
                                        "or mobile)."),
    scenario: Optional[str] = typer.Option(None, "--scenario", "-s", help="Scenario (default: the oracle's, or empty)."),
    out: Path = typer.Option(Path("out/run"), "--out", "-o", help="Folder for the results."),
    render: str = typer.Option("", "--render", help="Comma-separated clips: mp4,gif,html,png,mcap (a ROS 2 bag in bag/)."),
    oracle: Optional[str] = typer.Option(None, "--oracle", help="Run a built-in oracle behaviour instead of a file."),
    name: Optional[str] = typer.Option(None, "--name", help="Name of the behaviour function (default: inferred)."),
    set_: list[str] = typer.Option([], "--set", help="Override a behaviour parameter, NAME=VALUE (repeatable)."),
    time_limit: float = typer.Option(60.0, "--time-limit", help="Simulated-time budget in seconds."),
    min_distance: float = typer.Option(0.5, "--min-distance", help="Closest the base may come to a person (m)."),
    as_json: bool = typer.Option(False, "--json", help="Print a JSON summary instead of tables."),
    force: bool = FORCE_OPTION,
    library: Optional[Path] = LIBRARY_OPTION,
    live: bool = LIVE_OPTION,
    live_port: int = LIVE_PORT_OPTION,
    live_wait: float = LIVE_WAIT_OPTION,
    live_speed: float = LIVE_SPEED_OPTION,
    live_exit: bool = LIVE_EXIT_OPTION,
    ctx: typer.Context = typer.Option(None, hidden=True),
    target: Optional[str] = TARGET_OPTION,
    connect_timeout: float = CONNECT_TIMEOUT_OPTION,
) -> None:
    """Check a behaviour program, run it in the simulator and write trajectory, trace and clips. The program may
    call the robot's motifs and the library's learned skills. With --target reachy-mini[:HOST[:PORT]] a run that
    passed the safety layer is then played on a Reachy Mini (robot reachy_mini; needs genem[reachy]).

    Exit 0 on success, 1 if the program stopped with an error while running (or the robot was not sent it,
    or playing was interrupted: 130 on Ctrl-C), 2 on bad input, a rejected program or no robot answering.
    """
    from genem.execution import Limits, ParameterRejected, ProgramRejected, run_program
    from genem.execution.artifacts import parse_formats, write_rejection, write_run
    from genem.robots import ROBOTS

    if program is not None and program.is_dir():  # a behaviour folder: its program, robot and scenario
        from genem.pipeline.behaviour import Behaviour

        if not (program / "behaviour.json").is_file() or not (program / "program.py").is_file():
            fail(f"{program} is a folder without behaviour.json and program.py: give a program file or a folder "
                 "written by genem")
        try:
            rec = Behaviour.load_record(program / "behaviour.json")
        except (OSError, ValueError) as e:  # BehaviourError: one line naming the file and what is wrong
            fail(str(e).splitlines()[0])
        robot = robot or rec.robot
        scenario = scenario or rec.scenario
        program = program / "program.py"
    robot = robot or "mobile"
    if robot not in ROBOTS:
        fail(f"unknown robot {robot!r}; choose one of: {', '.join(ROBOTS)}")
    spec = _check_target(target, robot, connect_timeout)
    try:
        formats = parse_formats(render)
    except ValueError as e:
        fail(str(e))
    if (program is None) == (oracle is None):
        fail("give either a PROGRAM file or --oracle NAME (not both)")
    if oracle is not None:
        from genem.oracle import BEHAVIOURS, oracle_source

        if oracle not in BEHAVIOURS:
            fail(f"unknown oracle behaviour {oracle!r}; choose one of: {', '.join(BEHAVIOURS)}")
        source = oracle_source(robot, oracle)
        scenario = scenario or BEHAVIOURS[oracle]["scenario"]
        name = name or oracle
    else:
        source = _read_program(program)
    scenario = scenario or "empty"
    _check_scenario(scenario)
    import math

    if not (math.isfinite(time_limit) and 0 < time_limit <= MAX_TIME_LIMIT_S):
        fail(f"--time-limit must be a number of seconds in (0, {MAX_TIME_LIMIT_S:g}], not {time_limit}")
    if not (math.isfinite(min_distance) and MIN_PERSON_DISTANCE_M <= min_distance <= 5.0):
        fail(f"--min-distance must be a distance in metres from {MIN_PERSON_DISTANCE_M:g} to 5, not {min_distance}")
    _check_out(out, force)
    _check_bag(out, formats)
    params = parse_sets(set_)
    live_view = _start_live(ctx, live, live_port, live_wait, live_speed, live_exit)
    from genem.skills.library import callable_code

    try:
        result = run_program(source, robot, scenario, name=name, params=params,
                             limits=Limits(sim_time_s=time_limit), min_person_distance=min_distance,
                             learned=callable_code(robot, _library(library)))
    except ParameterRejected as e:
        fail("; ".join(err.message for err in e.errors))
    except ProgramRejected as e:
        path = write_rejection(e.errors, out, source, replace=force)
        if as_json:
            out_console.print_json(json.dumps({"ok": False, "stage": "validate",
                                               "errors": [x.model_dump() for x in e.errors]}))
        else:
            err_console.print(f"[bold red]program rejected[/] ({len(e.errors)} error(s)):", highlight=False)
            for err in e.errors:
                err_console.print(f"  {_t(err)}", highlight=False, soft_wrap=True)
            err_console.print(f"errors written to {_t(path)}", highlight=False)
        raise typer.Exit(EXIT_BAD_INPUT)
    files = write_run(result, out, formats, replace=force)
    _report(result, files, as_json)
    if spec is not None:
        _play(result, spec, connect_timeout, as_json)
    if live_view:
        live_view.play(result.trajectory)
    if not result.ok:
        raise typer.Exit(EXIT_FAILED_RUN)


def _check_target(target: Optional[str], robot: str, connect_timeout: float):
    """Check --target before anything runs or is written: the value, the robot it fits, the SDK."""
    import math

    if target is None:
        return None
    from genem.robots.reachy_mini import target as reachy

    try:
        spec = reachy.parse_target(target)
    except ValueError as e:
        fail(str(e))
    if robot != reachy.ROBOT_NAME:
        fail(f"--target {reachy.TARGET_NAME} plays {reachy.ROBOT_NAME} behaviours, not {robot!r}: "
             f"give --robot {reachy.ROBOT_NAME}")
    if not (math.isfinite(connect_timeout) and 0 < connect_timeout <= 60):
        fail(f"--connect-timeout must be a number of seconds in (0, 60], not {connect_timeout}")
    import importlib.util

    if importlib.util.find_spec("reachy_mini") is None:
        fail(f"--target {reachy.TARGET_NAME} needs the Reachy Mini SDK: {reachy.INSTALL_HINT}")
    return spec


def _play(result, spec, connect_timeout: float, as_json: bool) -> None:
    """Play a checked run on the --target robot, or say why not; exits non-zero unless it played to the end."""
    from genem.robots import load_robot
    from genem.robots.reachy_mini import target as reachy

    problems = reachy.dry_run_problems(result)
    if problems:
        err_console.print(f"[bold red]not sent to the robot:[/] {_t('; '.join(problems))} (see trace.json)",
                          highlight=False, soft_wrap=True)
        raise typer.Exit(EXIT_FAILED_RUN)
    say = err_console if as_json else out_console  # with --json stdout is the summary alone
    say.print(f"connecting to Reachy Mini at {_t(spec)} to play {result.trajectory.duration:.1f} s...",
              highlight=False)
    try:
        report = reachy.play_on_target(result.trajectory, load_robot(result.robot), spec, timeout=connect_timeout,
                                       caption=lambda t, text: say.print(f"[{t:6.2f}s] {_t(text)}",
                                                                         highlight=False))
    except KeyboardInterrupt:
        err_console.print("[bold yellow]interrupted:[/] the robot was sent to its rest pose", highlight=False)
        raise typer.Exit(130)
    except reachy.TargetError as e:
        fail(str(e))
    for x in report.enforcements[:10]:
        say.print(f"[yellow]limit on the way out[/] {_t(x)}", highlight=False)
    if len(report.enforcements) > 10:
        say.print(f"[yellow]limit on the way out[/] ... {len(report.enforcements) - 10} more", highlight=False)
    say.print(f"[green]played[/]: {report.sent} samples in {report.wall_s:.2f} s (simulated "
              f"{report.sim_duration_s:.2f} s), robot at rest", highlight=False)


@app.command()
def generate(
    instruction: str = typer.Argument(..., metavar="INSTRUCTION", help="What the robot should express, or the social situation."),
    robot: str = typer.Option("mobile", "--robot", "-r", help="A robot of `genem robots`: mobile, quadruped, reachy_mini."),
    scenario: Optional[str] = typer.Option(None, "--scenario", "-s", help="Scenario (default: the one that fits)."),
    backend: Optional[str] = typer.Option(None, "--backend", "-b", help="local, openai, replay or null (default: "
                                          "the config's, or local)."),
    model: Optional[str] = typer.Option(None, "--model", "-m", help="GGUF path (local) or model name (openai); "
                                        "default: GENEM_LOCAL_MODEL / GENEM_REMOTE_MODEL or the config's."),
    base_url: Optional[str] = typer.Option(None, "--base-url", help="OpenAI-compatible server (default: "
                                           "GENEM_BASE_URL, OPENAI_BASE_URL or the config's)."),
    api_key: Optional[str] = typer.Option(None, "--api-key", help="API key (or OPENAI_API_KEY)."),
    replay: Optional[Path] = typer.Option(None, "--replay", help="Transcript to play back (backend replay)."),
    record: Optional[Path] = typer.Option(None, "--record", help="Write every LLM call to this transcript."),
    mode: str = typer.Option("modular", "--mode", help="modular (the four agents) or end-to-end (one call)."),
    strategy: Optional[str] = typer.Option(None, "--strategy", help="both (compose + adapt, the critic picks), "
                                           "adapt (copy-and-adapt), compose (from the instruction's clauses) or "
                                           "write (whole programs); default: both for local, write for openai."),
    samples: int = typer.Option(1, "--samples", "-n", help="Candidates to generate; the critic keeps the best."),
    max_repairs: int = typer.Option(3, "--max-repairs", help="Repair attempts after a rejected program."),
    out: Path = typer.Option(Path("out/behaviour"), "--out", "-o", help="Folder for the results."),
    render: str = typer.Option("", "--render", help="Comma-separated clips: mp4,gif,html,png,mcap (a ROS 2 bag in bag/)."),
    as_json: bool = typer.Option(False, "--json", help="Print a JSON summary instead of the stages."),
    library: Optional[Path] = typer.Option(None, "--library", help="Learned-skill library (default: GENEM_HOME or "
                                           "the user data folder)."),
    seed: int = typer.Option(0, "--seed", help="0 decodes greedily (repeatable); another seed samples."),
    force: bool = FORCE_OPTION,
    strict: bool = STRICT_OPTION,
    live: bool = LIVE_OPTION,
    live_port: int = LIVE_PORT_OPTION,
    live_wait: float = LIVE_WAIT_OPTION,
    live_speed: float = LIVE_SPEED_OPTION,
    live_exit: bool = LIVE_EXIT_OPTION,
    ctx: typer.Context = typer.Option(None, hidden=True),
    target: Optional[str] = TARGET_OPTION,
    connect_timeout: float = CONNECT_TIMEOUT_OPTION,
) -> None:
    """Generate an expressive behaviour from language, run it in the simulator and save everything.

    Exit 0 on success, 1 if no working program came out, 2 on bad input (then nothing is written).
    """
    from genem.api import GenEM
    from genem.execution.artifacts import parse_formats
    from genem.llm import BACKENDS, LLMError
    from genem.pipeline.session import MODES
    from genem.robots import ROBOTS

    _check_out(out, force)
    cfg = _config()
    backend = backend or cfg.backend
    model = model or cfg.model_for(backend)
    base_url = base_url or cfg.base_url
    strategy = strategy or cfg.strategy
    if robot not in ROBOTS:
        fail(f"unknown robot {robot!r}; choose one of: {', '.join(ROBOTS)}")
    if backend not in BACKENDS:
        fail(f"unknown backend {backend!r}; choose one of: {', '.join(BACKENDS)}")
    if mode not in MODES:
        fail(f"unknown mode {mode!r}; choose one of: {', '.join(MODES)}")
    if not (1 <= samples <= MAX_SAMPLES and 0 <= max_repairs <= MAX_REPAIRS):
        fail(f"--samples must be from 1 to {MAX_SAMPLES} and --max-repairs from 0 to {MAX_REPAIRS}")
    _check_seed(seed)
    spec = _check_target(target, robot, connect_timeout)
    try:
        formats = parse_formats(render)
    except ValueError as e:
        fail(str(e))
    _check_bag(out, formats)
    live_view = _start_live(ctx, live, live_port, live_wait, live_speed, live_exit)
    with _Progress(not as_json) as progress:
        try:
            engine = GenEM(robot, backend=backend, model=model, mode=mode, strategy=strategy, samples=samples,
                           max_repairs=max_repairs, base_url=base_url, api_key=api_key, replay=replay,
                           record=record, library=library or True)
        except (LLMError, ValueError) as e:
            fail(str(e))
        if engine.library_problem:
            err_console.print(f"[yellow]warning:[/] {_t(engine.library_problem)}; going on without learned skills",
                              highlight=False, soft_wrap=True)
        behaviour = engine.generate(instruction, scenario, on_stage=None if as_json else progress.end, seed=seed,
                                    on_start=progress.start)
    if behaviour.record.last.error_kind == "input":  # the instruction itself was refused: nothing is written
        fail(behaviour.error)
    files = behaviour.save(out, formats if behaviour.result is not None else None, replace=force)
    rnd = behaviour.record.last
    if as_json:
        out_console.print_json(json.dumps({
            "ok": behaviour.ok, "ran": behaviour.ran, "missing": behaviour.missing, "error": behaviour.error,
            "robot": robot, "scenario": behaviour.record.scenario,
            "mode": mode, "strategy": behaviour.record.strategy, "backend": engine.llm.name,
            "model": engine.llm.model, "h": rnd.h, "r": rnd.r, "code": behaviour.code, "seconds": rnd.seconds,
            "files": {k: str(v) for k, v in files.items()}}))
    else:
        if behaviour.result is not None:
            _report(behaviour.result, files, False)
        out_console.print(f"generated in {rnd.seconds:.1f} s with {engine.llm.name} ({engine.llm.model})",
                          highlight=False)
    if live_view and behaviour.result is not None:
        live_view.play(behaviour.result.trajectory)
    elif live_view:
        err_console.print("live view: nothing to show (no program ran)", highlight=False)
    if not behaviour.ran:
        err_console.print(f"[bold red]error:[/] {_t(behaviour.error)}", highlight=False, soft_wrap=True)
        raise typer.Exit(EXIT_BAD_INPUT if rnd.error_kind == "input" else EXIT_FAILED_RUN)
    if spec is not None and behaviour.result is not None:
        _play(behaviour.result, spec, connect_timeout, as_json)
    _say_missing(behaviour, strict)


@app.command()
def export(
    folder: Path = typer.Argument(..., metavar="DIR", help="A behaviour folder written by generate or run."),
    fmt: str = typer.Option("mcap", "--format", "-f", help="mcap: a ROS 2 bag (MCAP file and rosbag2 metadata.yaml)."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Bag folder, or a FILE.mcap (default: DIR/bag/)."),
    force: bool = typer.Option(False, "--force", help="Replace files genem did not write there."),
) -> None:
    """Export a behaviour for other tools: ``--format mcap`` writes a ROS 2 bag that `ros2 bag play` and Foxglove
    open (joint states, tf, people and light markers, speech, clock). Needs ``pip install 'genem[ros]'``."""
    if fmt.strip().lower() != "mcap":
        fail(f"unknown export format {fmt!r}; choose from: mcap")
    from genem.export.mcap_bag import ExportError, export_bag

    try:
        files = export_bag(folder, out, force=force)
    except ExportError as e:
        fail(str(e))
    for path in files:
        out_console.print(f"wrote {_t(path)}", highlight=False)


def _say_missing(behaviour, strict: bool) -> None:
    """A program that ran but left out what was asked is not reported as a success."""
    if not behaviour.missing:
        return
    level = "[bold red]not done:[/]" if strict else "[yellow]warning:[/] the program ran, but"
    err_console.print(f"{level} the critic did not find in the run: " + _t("; ".join(behaviour.missing)),
                      highlight=False, soft_wrap=True)
    if strict:
        raise typer.Exit(EXIT_FAILED_RUN)


@app.command()
def bench(
    suite: str = typer.Argument(..., metavar="SUITE", help="study1, generalize, table3, table4, retrieval, speed or foundations."),
    robots: str = typer.Option("mobile,quadruped", "--robots", help="Comma-separated robots."),
    modes: str = typer.Option("modular,end-to-end", "--modes", help="Comma-separated: modular, end-to-end."),
    samples: int = typer.Option(1, "--samples", "-n", help="Samples per case: 0 greedy, the others at T=0.7."),
    backend: Optional[str] = typer.Option(None, "--backend", "-b", help="local, openai or null (default: the "
                                          "config's, or local; the null backend is always run beside the others "
                                          "as the baseline)."),
    model: Optional[str] = typer.Option(None, "--model", "-m", help="GGUF path (local) or model name (openai)."),
    base_url: Optional[str] = typer.Option(None, "--base-url", help="OpenAI-compatible server (or OPENAI_BASE_URL)."),
    api_key: Optional[str] = typer.Option(None, "--api-key", help="API key (or OPENAI_API_KEY)."),
    concurrency: int = typer.Option(1, "--concurrency", help="Samples in parallel (remote servers only)."),
    out: Path = typer.Option(Path("out/bench"), "--out", "-o", help="Folder for report.json, report.md, plots."),
    resume: bool = typer.Option(False, "--resume", help="Continue a report: skip the samples it already has."),
    in_bank: bool = typer.Option(False, "--in-bank", help="Leave each behaviour's own worked example in "
                                 "retrieval (the labelled exception to leave-one-out)."),
    split: Optional[str] = typer.Option(None, "--split", help="generalize: dev or test (default both)."),
    cases: str = typer.Option("", "--cases", help="Only these behaviours or cases (comma-separated)."),
    strategy: Optional[str] = typer.Option(None, "--strategy", help="both, adapt, compose or write (default: both for local, "
                                           "write for openai; the null baseline always adapts)."),
) -> None:
    """Measure the paper's experiments so that they can fail: every figure beside the null baseline."""
    from genem.bench.command import bench as run_bench, parse_list
    from genem.bench.runner import BenchError
    from genem.bench.suites import Options
    from genem.llm import LLMError
    from genem.robots import ROBOTS

    cfg = _config()
    backend = backend or cfg.backend
    model = model or cfg.model_for(backend)
    base_url = base_url or cfg.base_url
    try:
        if split is not None and split not in ("dev", "test"):
            raise BenchError(f"--split must be dev or test, not {split!r}")
        options = Options(suite=suite, robots=parse_list(robots, tuple(ROBOTS), "robot"),
                          modes=parse_list(modes, ("modular", "end-to-end"), "mode"), samples=samples,
                          backend=backend, model=model, base_url=base_url, api_key=api_key, in_bank=in_bank,
                          split=split, cases=tuple(c.strip() for c in cases.split(",") if c.strip()),
                          strategy=strategy)
        run_bench(options, out, concurrency=concurrency, resume=resume, console=out_console)
    except (BenchError, LLMError) as e:
        fail(str(e))


def _load_behaviour(folder: Path, library: Optional[Path] = None, absorb_edits: bool = False):
    """A behaviour folder, loaded with the skill library its program may call. ``absorb_edits``: a program.py
    changed by hand since genem wrote it becomes an "edit" round (validated, run, diffed) instead of being
    overwritten by the next round."""
    from genem.execution.artifacts import file_hash, manifest
    from genem.execution.errors import ProgramRejected
    from genem.pipeline.behaviour import Behaviour, BehaviourError, current_round

    from genem.skills import SkillError, SkillLibrary

    try:
        lib = SkillLibrary(library)
    except (SkillError, OSError) as e:  # the behaviour may not need it: go on, and say so
        lib = None
        err_console.print(f"[yellow]warning:[/] {_t(e)}; going on without learned skills", highlight=False,
                          soft_wrap=True)
    try:
        behaviour = Behaviour.load(folder, library=lib)
    except BehaviourError as e:
        fail(str(e))
    program = folder / "program.py"
    current = current_round(behaviour.record)
    if not absorb_edits or current is None or not program.is_file():
        return behaviour
    written = manifest(folder).get("program.py")
    try:
        text = program.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        fail(f"cannot read {program}: {e}")
    edited = file_hash(program) != written if written else text.strip() != (current.code or "").strip()
    if edited:
        try:
            rnd = behaviour.edit(text)
        except ProgramRejected as e:
            fail(f"{program} was edited by hand and does not pass the checks: "
                 f"{'; '.join(str(x) for x in e.errors)}. Fix it (or restore it) and try again; nothing was changed")
        except BehaviourError as e:
            fail(f"{program} was edited by hand: {e}")
        out_console.print(f"{_t(program)} was edited by hand: kept as round {rnd.index} (edit)", highlight=False)
        if rnd.diff:
            out_console.print(Syntax(rnd.diff, "diff", theme="ansi_dark"))
    return behaviour


def _formats(render: str):
    from genem.execution.artifacts import parse_formats

    try:
        return parse_formats(render) if render else None  # None: the formats the folder already has
    except ValueError as e:
        fail(str(e))


@app.command()
def feedback(
    folder: Path = typer.Argument(..., metavar="FOLDER", help="A folder written by `genem generate`."),
    text: Optional[str] = typer.Argument(None, metavar="TEXT", help="What to change, e.g. \"When you first see the person, nod\"."),
    undo: bool = typer.Option(False, "--undo", help="Take back the last feedback, tune or edit round instead."),
    backend: Optional[str] = typer.Option(None, "--backend", "-b", help="local, openai or replay (default: the "
                                          "backend that made the behaviour)."),
    model: Optional[str] = typer.Option(None, "--model", "-m", help="Model (default: the one that made it)."),
    base_url: Optional[str] = typer.Option(None, "--base-url", help="OpenAI-compatible server (default: the "
                                           "behaviour's)."),
    api_key: Optional[str] = typer.Option(None, "--api-key", help="API key (or OPENAI_API_KEY)."),
    replay: Optional[Path] = typer.Option(None, "--replay", help="Transcript to play back (backend replay)."),
    record: Optional[Path] = typer.Option(None, "--record", help="Write every LLM call to this transcript."),
    render: str = typer.Option("", "--render", help="Comma-separated clips (default: the ones the folder has)."),
    as_json: bool = typer.Option(False, "--json", help="Print a JSON summary."),
    library: Optional[Path] = LIBRARY_OPTION,
    strict: bool = STRICT_OPTION,
    seed: Optional[int] = typer.Option(None, "--seed", help="0 decodes greedily; another seed samples (default: "
                                       "the behaviour's)."),
) -> None:
    """Improve a behaviour from feedback (up to 10 rounds), or --undo the last round. Only the files genem wrote
    in the folder are replaced; a program.py edited by hand first becomes a round of its own."""
    from genem.execution.artifacts import folder_lock

    with folder_lock(folder):
        _feedback(folder, text, undo, backend, model, base_url, api_key, replay, record, render, as_json, library,
                  strict, seed)


def _engine_for(rec, backend, model, base_url, api_key, replay, record, library):
    """The backend, model, server and strategy that made the behaviour, unless the user names others."""
    from genem.api import GenEM, default_strategy
    from genem.llm import LLMError

    _config()  # the deadlines and threads of the config file and variables (a bad one is one clear error)
    from genem.llm import BACKENDS

    same = backend is None or backend == rec.backend
    backend = backend or rec.backend
    if backend not in BACKENDS:
        fail(f"behaviour.json names the backend {rec.backend[:60]!r}, which the command line cannot use: give "
             f"--backend {' or '.join(BACKENDS)}")
    if backend == "replay" and replay is None:
        fail("the behaviour was made with the replay backend: give --replay FILE, or --backend local|openai")
    if model is None and same and rec.model:
        model = rec.model if backend != "local" or Path(rec.model).is_file() else None
    if base_url is None and same:
        base_url = rec.base_url
    strategy = rec.strategy if same and rec.strategy else default_strategy(backend)
    try:
        return GenEM(rec.robot, backend=backend, model=model, mode=rec.mode, strategy=strategy, base_url=base_url,
                     api_key=api_key, replay=replay, record=record, library=library or True)
    except (LLMError, ValueError) as e:
        fail(str(e))


def _feedback(folder, text, undo, backend, model, base_url, api_key, replay, record, render, as_json, library,
              strict=False, seed=None):
    from genem.pipeline.behaviour import BehaviourError

    formats = _formats(render)
    if seed is not None:
        _check_seed(seed)
    if undo and text:
        fail("give feedback text or --undo, not both")
    if not undo and (not text or not text.strip()):
        fail("the feedback is empty")
    behaviour = _load_behaviour(folder, library, absorb_edits=True)
    if undo:
        try:
            taken = behaviour.undo()
        except BehaviourError as e:
            fail(str(e))
        behaviour.save(folder, formats, replace=True)
        out_console.print(f"undid round {taken.index} ({taken.kind}: {_t(taken.text)})", highlight=False)
        return
    before = behaviour.code
    with _Progress(not as_json) as progress:
        engine = _engine_for(behaviour.record, backend, model, base_url, api_key, replay, record, library)
        progress.bar.update(progress.task, description="feedback round: reading the feedback, revising")
        behaviour = engine.feedback(behaviour, text, seed=behaviour.record.seed if seed is None else seed)
    if behaviour.failed is not None:
        fail(behaviour.failed.error)
    behaviour.save(folder, formats if behaviour.result is not None else None, replace=True)
    rnd = behaviour.record.last
    unchanged = rnd.ok and (rnd.code or "").strip() == (before or "").strip()
    if as_json:
        out_console.print_json(json.dumps({"ok": behaviour.ok, "ran": behaviour.ran, "missing": behaviour.missing,
                                           "round": rnd.index, "plan": rnd.plan, "r": rnd.r,
                                           "edits": rnd.edits, "refused": rnd.refused, "diff": rnd.diff,
                                           "changed": not unchanged, "error": rnd.error}))
    else:
        if rnd.plan:
            out_console.rule(f"[bold]feedback round {rnd.index}: redo {rnd.plan['redo']}")
            out_console.print(f"[dim]{_t(rnd.plan['f_cot'])}[/]\n{_t(rnd.plan['f_hat'])}", highlight=False)
        if rnd.edits:
            out_console.print("edit: " + _t("; ".join(rnd.edits)), highlight=False)
        if rnd.refused:
            out_console.print("no longer used: " + ", ".join(rnd.refused), highlight=False)
        if rnd.diff:
            out_console.print(Syntax(rnd.diff, "diff", theme="ansi_dark"))
        if unchanged:
            params = ", ".join(_param_names(rnd.code))
            err_console.print("[yellow]warning:[/] this feedback changed nothing in the program. Rephrase it with "
                              "the action and the value you want (e.g. \"nod three times\", \"use a blue light\"), "
                              f"or set a value directly: genem tune {folder} --set NAME=VALUE"
                              + (f" (parameters: {params})" if params else ""), highlight=False, soft_wrap=True)
    if not behaviour.ran:
        err_console.print(f"[bold red]error:[/] {_t(behaviour.error)}", highlight=False, soft_wrap=True)
        raise typer.Exit(EXIT_FAILED_RUN)
    _say_missing(behaviour, strict)


def _param_names(code: str | None) -> list[str]:
    import ast

    try:
        fn = next(n for n in ast.parse(code or "").body if isinstance(n, ast.FunctionDef))
    except (SyntaxError, StopIteration):
        return []
    return [a.arg for a in fn.args.args]


@app.command()
def tune(
    folder: Path = typer.Argument(..., metavar="FOLDER", help="A folder written by `genem generate`."),
    set_: list[str] = typer.Option([], "--set", help="NAME=VALUE for a behaviour parameter (repeatable)."),
    render: str = typer.Option("", "--render", help="Comma-separated clips (default: the ones the folder has)."),
    library: Optional[Path] = LIBRARY_OPTION,
) -> None:
    """Change the behaviour function's parameters, with no LLM call. Only the files genem wrote in the folder are
    replaced; a program.py edited by hand first becomes a round of its own."""
    from genem.execution.artifacts import folder_lock

    with folder_lock(folder):
        _tune(folder, set_, render, library)


def _tune(folder: Path, set_: list[str], render: str, library: Optional[Path] = None) -> None:
    from genem.execution import ParameterRejected
    from genem.pipeline.behaviour import BehaviourError

    if not set_:
        fail("nothing to tune: give --set NAME=VALUE")
    formats = _formats(render)
    params = parse_sets(set_)
    behaviour = _load_behaviour(folder, library, absorb_edits=True)
    from genem.pipeline.behaviour import current_round

    if current_round(behaviour.record) is None:  # nothing ran: bad input, not a stopped run
        fail(f"{folder} has no working program to tune (its last round: {behaviour.record.last.error or 'no code'})")
    try:
        rnd = behaviour.tune(params)
    except ParameterRejected as e:
        fail("; ".join(err.message for err in e.errors))
    except BehaviourError as e:
        err_console.print(f"[bold red]run stopped:[/] {_t(e)}", highlight=False, soft_wrap=True)
        raise typer.Exit(EXIT_FAILED_RUN)
    behaviour.save(folder, formats, replace=True)
    out_console.print(Syntax(rnd.diff or "(no change)", "diff", theme="ansi_dark"))


config_app = typer.Typer(no_args_is_help=True, help="Settings: a TOML file, GENEM_* variables, flags over both.")
app.add_typer(config_app, name="config")


@config_app.command("show")
def config_show(as_json: bool = typer.Option(False, "--json", help="Print JSON.")) -> None:
    """Print every setting, its value and where it came from (default, the file, a variable)."""
    from genem.config import ConfigError, load_config

    try:
        cfg = load_config()
    except ConfigError as e:
        fail(str(e))
    values = cfg.settings.model_dump()
    if as_json:
        out_console.print_json(json.dumps({"file": str(cfg.path), "settings": values, "sources": cfg.sources}))
        return
    table = Table("setting", "value", "from", title=f"config file: {cfg.path}"
                  + ("" if cfg.path.is_file() else " (none)"))
    for key, value in values.items():
        table.add_row(key, "" if value is None else str(value), cfg.sources[key])
    out_console.print(table)


skills_app = typer.Typer(no_args_is_help=True, help="The learned-skill library (GENEM_HOME or --library).")
app.add_typer(skills_app, name="skills")


def _library(path: Optional[Path]):
    from genem.skills import SkillError, SkillLibrary

    try:
        return SkillLibrary(path)
    except OSError as e:
        fail(f"cannot open the skill library at {path}: {e}")
    except SkillError as e:
        fail(str(e))


def _skill_call(fn, *args, **kwargs):
    from genem.skills import SkillError

    try:
        return fn(*args, **kwargs)
    except SkillError as e:
        fail(str(e))


@skills_app.command("save")
def skills_save(folder: Path = typer.Argument(..., metavar="FOLDER", help="A folder written by `genem generate`."),
                name: str = typer.Option(..., "--name", help="The skill's name (an identifier)."),
                library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Save a generated behaviour as a learned skill (a new version if the name exists). A program.py edited by
    hand is what is saved (it becomes the folder's next round first)."""
    from genem.execution.artifacts import folder_lock
    from genem.pipeline.behaviour import current_round

    with folder_lock(folder):
        behaviour = _load_behaviour(folder, library, absorb_edits=True)
        if behaviour.record.last.kind == "edit":
            behaviour.save(folder, replace=True)
    rec = behaviour.record
    current = current_round(rec)
    if current is None:
        fail(f"the behaviour in {folder} has no working program to save")
    feedback = [r.text for r in rec.rounds if r.kind == "feedback" and r.ok]
    skill = _skill_call(_library(library).save, name, current.code, rec.robot, instruction=rec.instruction,
                        feedback=feedback)
    out_console.print(f"saved {skill.name} v{skill.version} for {', '.join(skill.robots)}", highlight=False)


@skills_app.command("list")
def skills_list(robot: Optional[str] = typer.Option(None, "--robot", help="Only this robot's skills."),
                library: Optional[Path] = LIBRARY_OPTION, as_json: bool = typer.Option(False, "--json",
                                                                                 help="Print JSON.")) -> None:
    """List the learned skills (newest versions)."""
    if as_json:
        _json([{"skill": s.name, "version": s.version, "robots": s.robots, "params": s.params, "calls": s.calls,
                "doc": s.doc} for s in _library(library).list(robot)])
        return
    table = Table("skill", "version", "robots", "parameters", "calls", "description")
    for s in _library(library).list(robot):
        table.add_row(s.name, str(s.version), ", ".join(s.robots), ", ".join(f"{k}={v!r}" for k, v in s.params.items()),
                      ", ".join(s.calls), s.doc)
    out_console.print(table)


@skills_app.command("show")
def skills_show(name: str = typer.Argument(..., metavar="NAME", help="The skill's name."),
                version: Optional[int] = typer.Option(None, "--version", help="This version (default: the newest)."),
                library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Show one skill: its source, signature, origin and versions."""
    lib = _library(library)
    s = _skill_call(lib.get, name, version)
    out_console.print(f"[bold]{s.name}[/] v{s.version} (versions {lib.versions(name)}) for {', '.join(s.robots)}; "
                      f"saved {s.created}", highlight=False)
    if s.instruction:
        out_console.print(f"instruction: {_t(s.instruction)}", highlight=False)
    for f in s.feedback:
        out_console.print(f"feedback: {_t(f)}", highlight=False)
    out_console.print(Syntax(s.source, "python", theme="ansi_dark", line_numbers=True))


@skills_app.command("rm")
def skills_rm(name: str = typer.Argument(..., metavar="NAME", help="The skill to remove."), library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Remove a skill (all its versions)."""
    n = _skill_call(_library(library).remove, name)
    out_console.print(f"removed {name} ({n} version(s))", highlight=False)


@skills_app.command("rename")
def skills_rename(old: str = typer.Argument(..., metavar="OLD", help="The skill's name now."),
                  new: str = typer.Argument(..., metavar="NEW", help="Its new name."), library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Rename a skill (all its versions)."""
    _skill_call(_library(library).rename, old, new)
    out_console.print(f"renamed {old} to {new}", highlight=False)


@skills_app.command("export")
def skills_export(target: Path = typer.Argument(..., metavar="TARGET", help="A folder, or a file ending in .zip."),
                  name: list[str] = typer.Option([], "--name", help="Only these skills (repeatable)."),
                  library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Export skills (sources and metadata) to a folder or a zip."""
    path = _skill_call(_library(library).export, target, name or None)
    out_console.print(f"exported to {path}", highlight=False)


@skills_app.command("import")
def skills_import(source: Path = typer.Argument(..., metavar="SOURCE", help="A folder or zip written by `genem skills export`."),
                  library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Import skills; every one is validated before any is saved."""
    if not source.exists():
        fail(f"not found: {source}")
    saved = _skill_call(_library(library).import_, source)
    out_console.print(f"imported {', '.join(f'{s.name} v{s.version}' for s in saved) or 'nothing'}", highlight=False)


prefs_app = typer.Typer(no_args_is_help=True, help="Preferences remembered from repeated feedback, per user.")
app.add_typer(prefs_app, name="prefs")
USER_OPTION = typer.Option(None, "--user", help="Whose preferences (default: the login name).")


def _prefs(library: Optional[Path], user: Optional[str]):
    from genem.skills.preferences import Preferences

    return Preferences(_library(library), user)


@prefs_app.command("list")
def prefs_list(user: Optional[str] = USER_OPTION, library: Optional[Path] = LIBRARY_OPTION,
               as_json: bool = typer.Option(False, "--json", help="Print JSON.")) -> None:
    """List the preference notes that later prompts are told."""
    if as_json:
        _json([{"id": p.id, "note": p.note, "count": p.count} for p in _prefs(library, user).list()])
        return
    table = Table("id", "note", "times asked")
    for p in _prefs(library, user).list():
        table.add_row(str(p.id), p.note, str(p.count))
    out_console.print(table)


@prefs_app.command("rm")
def prefs_rm(pid: int = typer.Argument(..., metavar="ID", help="The preference's id (see prefs list)."), user: Optional[str] = USER_OPTION, library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Forget one preference note."""
    _skill_call(_prefs(library, user).remove, pid)
    out_console.print(f"removed preference {pid}")


@prefs_app.command("clear")
def prefs_clear(user: Optional[str] = USER_OPTION, library: Optional[Path] = LIBRARY_OPTION) -> None:
    """Forget every preference note and the feedback history they came from."""
    n = _prefs(library, user).clear()
    out_console.print(f"cleared {n} preference(s)")


STAGE_LABELS = {"instruction": "stage 1/3: how a person would express it",
                "procedure": "stage 2/3: planning what the robot will do",
                "code": "stage 3/3: writing and checking the program"}


class _Progress:
    """A spinner line from the first moment (loading the model, each stage, its elapsed time), on the terminal
    only; the stages' outputs print above it as they arrive."""

    def __init__(self, enabled: bool):
        from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

        self.bar = Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(),
                            console=out_console, transient=True, disable=not enabled or out_console.quiet)
        self.task = None

    def __enter__(self):
        self.bar.__enter__()
        self.task = self.bar.add_task("loading the model and the worked examples", total=None)
        return self

    def __exit__(self, *exc):
        self.bar.__exit__(*exc)

    def start(self, stage: str) -> None:
        self.bar.reset(self.task, description=STAGE_LABELS.get(stage, stage))

    def end(self, stage: str, rnd) -> None:
        _show_stage(stage, rnd)


def _timing(rnd, agent: str) -> str:
    """ "7.1 s, 179 tokens, 25 tok/s" for an agent's stage in the round ('' if it made no call)."""
    record = rnd.stages.get(agent)
    if record is None or not record.attempts:
        return ""
    secs, toks = record.seconds, record.completion_tokens
    rate = f", {toks / secs:.0f} tok/s" if secs > 0 and toks else ""
    return f" [dim]({secs:.1f} s, {toks} tokens{rate})[/]"


def _show_stage(stage: str, rnd) -> None:
    if stage == "grounding" and rnd.grounding is not None:
        from genem.pipeline.grounding import Grounding

        out_console.rule("[bold]0 · what the instruction states")
        out_console.print(_t(Grounding(**rnd.grounding).summary()), highlight=False)
    elif stage == "instruction" and rnd.h:
        out_console.rule("[bold]1 · how a person would express it" + _timing(rnd, "instruction"))
        out_console.print(f"[dim]{_t(rnd.h['h_cot'])}[/]", highlight=False)
        out_console.print(_t(rnd.h["h_exp"]), highlight=False)
    elif stage == "procedure" and rnd.r:
        out_console.rule("[bold]2 · what the robot will do" + _timing(rnd, "procedure"))
        out_console.print(f"[dim]{_t(rnd.r['r_cot'])}[/]", highlight=False)
        out_console.print(_t(rnd.r["r_exp"]), highlight=False)
    elif stage == "code" and rnd.code:
        chosen = rnd.candidates[rnd.chosen] if rnd.chosen is not None else None
        how = ("assembled from the procedure" if chosen and chosen.assembled
               else "composed from the instruction's clauses" if chosen and chosen.composed
               else f"adapted from example '{chosen.example}'" if chosen and chosen.example else "")
        title = f"3 · code ({how})" if how else "3 · code"
        agent = "end_to_end" if "end_to_end" in rnd.stages else "codegen"
        out_console.rule(f"[bold]{title}" + _timing(rnd, agent))
        out_console.print(Syntax(rnd.code, "python", theme="ansi_dark", line_numbers=True))


def _report(result, files: dict[str, Path], as_json: bool) -> None:
    if as_json:
        summary = {"ok": result.ok, "behaviour": result.program.entry, "robot": result.robot,
                   "scenario": result.scenario, "duration_s": result.trajectory.duration,
                   "calls": len(result.trace), "interventions": len(result.interventions),
                   "error": result.error.model_dump() if result.error else None,
                   "files": {k: str(v) for k, v in files.items()}}
        out_console.print_json(json.dumps(summary))
        return
    table = Table("t (s)", "skill", "arguments", "line", title=f"{result.program.entry} on {result.robot} "
                                                                  f"in {result.scenario}")
    for call in result.trace[:60]:
        args = ", ".join(f"{k}={v}" for k, v in call["args"].items())
        table.add_row(f"{call['t_start']:.2f}", _t(call["skill"]), _t(args[:70]), str(call["line"]))
    if len(result.trace) > 60:
        table.add_row("…", f"{len(result.trace) - 60} more calls", "", "")
    out_console.print(table)
    for x in result.interventions:
        out_console.print(f"[yellow]safety[/] t={x['t']:.2f}s {x['kind']}: "  # (person ids come from scenario files)
                          + _t(", ".join(f"{k}={v}" for k, v in x.items() if k not in ("t", "kind"))), highlight=False)
    if result.error:
        err_console.print(f"[bold red]run stopped:[/] {_t(result.error)}", highlight=False)
    else:
        out_console.print(f"[green]ok[/]: {result.trajectory.duration:.1f} s simulated, {len(result.trace)} calls")
    for fname, path in files.items():
        out_console.print(f"  {_t(path)}", highlight=False)


@app.command()
def studio(
    host: str = typer.Option("127.0.0.1", "--host", help="Address to listen on; any but a loopback one needs a "
                             "token (--token, GENEM_STUDIO_TOKEN, or one is generated and printed)."),
    port: int = typer.Option(8765, "--port", help="Port to listen on."),
    library: Optional[Path] = LIBRARY_OPTION,
    workspace: Optional[Path] = typer.Option(None, "--workspace", help="Folder of the studio's behaviour folders "
                                             "(default: studio/ in the library's folder)."),
    token: Optional[str] = typer.Option(None, "--token", envvar="GENEM_STUDIO_TOKEN", help="Require this token "
                                        "on every request (on a loopback address too)."),
    replay_dir: Optional[Path] = typer.Option(None, "--replay-dir", help="Folder of recorded transcripts the "
                                              "replay backend may play."),
) -> None:
    """GenEM Studio: instruct, watch in 3D, shape with sliders and feedback, keep skills, in the browser."""
    from genem.skills import default_home
    from genem.studio.server import create_app, is_loopback, make_server, new_token

    _config()
    if not 0 < port < 65536:
        fail(f"--port must be from 1 to 65535, not {port}")
    if replay_dir is not None and not replay_dir.is_dir():
        fail(f"--replay-dir {replay_dir} is not a folder")
    loopback = is_loopback(host)
    if not loopback and not token:
        token = new_token()
    folder = workspace or (library if library is not None else default_home()) / "studio"
    try:
        app_ = create_app(folder, library, token=token, loopback_only=loopback, replay_dir=replay_dir)
    except OSError as e:
        fail(f"cannot use the workspace {folder}: {e}")
    shown = f"[{host}]" if ":" in host else host
    address = f"http://{shown}:{port}/" + (f"?token={token}" if token else "")
    out_console.print(f"GenEM Studio on {address}", highlight=False, soft_wrap=True)
    out_console.print(f"  behaviour folders: {_t(folder)}", highlight=False)
    if not loopback:
        out_console.print(f"  listening on {host}: every request needs the token", highlight=False)
    try:
        make_server(app_, host, port).run()
    except OSError as e:
        fail(f"cannot listen on {host}:{port}: {e}")


if __name__ == "__main__":
    main()
