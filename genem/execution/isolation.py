"""The outer wall of the sandbox: a run happens in a child process with a hard wall-clock deadline, a CPU-time
limit and an address-space limit, enforced by the kernel and the parent, so that work the instrumentation never
sees (a comprehension filter or a comparison running in C, a huge string format) cannot starve or exhaust the
process that asked for the run.

The child is forked (it inherits the validated program and the simulator already set up, and costs milliseconds),
runs, and sends its RunResult back through a pipe; the parent waits at most ``wall_time_s`` + GRACE_S and then
kills it. ``GENEM_ISOLATE=0`` runs in process instead (for debugging; the in-process budgets still apply). Where
``os.fork`` does not exist the run is in process.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import time
from typing import Callable

GRACE_S = 2.0  # beyond the wall budget, for the child to send its result
MEMORY_LIMIT_BYTES = 512 << 20  # address space a run may add to what the process already maps
MAX_RESULT_BYTES = 256 << 20


class IsolatedFailure(Exception):
    """The child did not send a result: ``kind`` is "wall-time", "memory" or "crashed"."""

    def __init__(self, kind: str, message: str):
        super().__init__(message)
        self.kind = kind


def enabled() -> bool:
    return hasattr(os, "fork") and os.environ.get("GENEM_ISOLATE", "1") != "0"


def _address_space() -> int:
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def _limit_child(wall_time_s: float, memory_bytes: int) -> None:
    import resource

    cpu = int(wall_time_s + GRACE_S) + 1
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    used = _address_space()
    if used:
        limit = used + memory_bytes
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        if hard != resource.RLIM_INFINITY:
            limit = min(limit, hard)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def run_isolated(work: Callable[[], object], wall_time_s: float,
                 memory_bytes: int = MEMORY_LIMIT_BYTES) -> object:
    """``work()``'s return value, computed in a child process under the limits; an exception it raises is raised
    here (if it can be pickled; otherwise IsolatedFailure("crashed")). IsolatedFailure when the child runs past
    the deadline, runs out of memory or dies."""
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        status = 0
        try:
            os.close(read_fd)
            try:
                _limit_child(wall_time_s, memory_bytes)
                payload = ("ok", work())
            except MemoryError:
                payload = ("memory", None)
            except BaseException as e:  # noqa: BLE001 - passed to the parent as it is
                payload = ("raise", e)
            try:
                data = pickle.dumps(payload, protocol=pickle.HIGHEST_PROTOCOL)
            except Exception as e:  # noqa: BLE001
                data = pickle.dumps(("crashed", f"the run's result could not be sent: {e}"))
            with os.fdopen(write_fd, "wb") as out:
                out.write(data)
        except BaseException:  # noqa: BLE001
            status = 1
        finally:
            os._exit(status)
    os.close(write_fd)
    deadline = time.monotonic() + wall_time_s + GRACE_S
    chunks, size, timed_out = [], 0, False
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                timed_out = True
                break
            ready, _, _ = select.select([read_fd], [], [], left)
            if not ready:
                continue
            chunk = os.read(read_fd, 1 << 20)
            if not chunk:
                break
            size += len(chunk)
            if size > MAX_RESULT_BYTES:
                timed_out = False
                chunks = []
                break
            chunks.append(chunk)
    finally:
        os.close(read_fd)
    if timed_out or size > MAX_RESULT_BYTES:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    _, status = os.waitpid(pid, 0)
    if timed_out:
        raise IsolatedFailure("wall-time", f"program computed for more than {wall_time_s:g} s of real time "
                                           "(work the step counter does not see, such as a long comprehension)")
    if size > MAX_RESULT_BYTES:
        raise IsolatedFailure("memory", "the run's result was larger than "
                                        f"{MAX_RESULT_BYTES >> 20} MB")
    if not chunks:
        sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else None
        if sig in (signal.SIGXCPU, signal.SIGKILL):
            raise IsolatedFailure("wall-time", f"program used more than {wall_time_s:g} s of CPU time")
        raise IsolatedFailure("memory" if sig in (signal.SIGSEGV, signal.SIGABRT, signal.SIGBUS) else "crashed",
                              f"the run's process died (signal {sig})" if sig else
                              "the run's process died without a result (out of memory?)")
    kind, value = pickle.loads(b"".join(chunks))
    if kind == "ok":
        return value
    if kind == "raise":
        raise value
    if kind == "memory":
        raise IsolatedFailure("memory", f"program needed more than {memory_bytes >> 20} MB of memory")
    raise IsolatedFailure("crashed", str(value))


__all__ = ["GRACE_S", "IsolatedFailure", "MEMORY_LIMIT_BYTES", "enabled", "run_isolated"]
