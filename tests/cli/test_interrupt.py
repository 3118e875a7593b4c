"""Ctrl-C: a command stops with exit code 130, one line on stderr, no traceback and no file written."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from hzd_cli.cli.interrupt import EXIT_INTERRUPTED, MESSAGE
from tests.support.paths import REPO

GAIT = REPO / "configs" / "ames2011_table2_s1_gait.yaml"
#: The console script's code, run with -X importtime so that the test sees when start-up reached main().
ENTRY = "import sys; from hzd_cli.cli.main import main; sys.argv[0] = 'hzd'; main()"


#: Lines a third-party import prints when the interrupt lands inside it: rtree's library finder
#: catches the KeyboardInterrupt while loading libspatialindex and prints "unexpected error", after
#: which hzd's own handler still ends the command.
THIRD_PARTY = ("rtree.finder (",)


def stderr_lines(text: str) -> list[str]:
    """stderr without the lines of -X importtime and of an interrupted third-party import."""
    return [line for line in text.splitlines()
            if not line.startswith("import time:") and not line.startswith(THIRD_PARTY)]


def start_when_in_main(args: list[str], cwd: Path) -> subprocess.Popen:
    """Start ``hzd ARGS``; return once its start-up is inside main() (the handler is installed)."""
    process = subprocess.Popen([sys.executable, "-X", "importtime", "-c", ENTRY, *args], cwd=cwd,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen_main = False
    for line in process.stderr:
        if seen_main:
            return process
        seen_main = line.rstrip().endswith("| hzd_cli.cli.main")
    raise AssertionError("the command ended before its start-up reached main()")


@pytest.mark.parametrize("delay", [0.2, 1.0, 3.0])
def test_ctrl_c_at_any_time_aborts_simulate_without_writing(tmp_path, delay):
    out = tmp_path / "out"
    out.mkdir()
    process = start_when_in_main(["simulate", str(GAIT), "--steps", "400", "-o", str(out / "sim.h5")], tmp_path)
    time.sleep(delay)
    process.send_signal(signal.SIGINT)
    try:
        stdout, rest = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()
        raise AssertionError(f"still running 30 s after SIGINT at {delay} s")
    lines = stderr_lines(rest)
    assert (process.returncode, lines) == (EXIT_INTERRUPTED, [MESSAGE]), (process.returncode, rest[-2000:])
    assert stdout == ""
    assert list(out.iterdir()) == []


def test_an_interrupt_a_library_swallows_is_raised_again(tmp_path):
    """trimesh catches BaseException around its optional imports; the interrupt must still stop the command."""
    marker = tmp_path / "reached"
    script = textwrap.dedent(f"""
        import os, signal, time
        from hzd_cli.cli.interrupt import abort_on_interrupt
        with abort_on_interrupt():
            try:
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(1)
            except BaseException:
                pass
            time.sleep(5)
            open({str(marker)!r}, "w").close()
    """)
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
    assert (done.returncode, done.stderr, done.stdout) == (EXIT_INTERRUPTED, MESSAGE + "\n", "")
    assert not marker.exists()
    assert time.perf_counter() - start < 4.0


def test_an_error_from_what_a_library_swallowed_ends_as_the_interrupt(tmp_path):
    """trimesh keeps a placeholder for a module whose import SIGINT interrupted, and its next annotation
    using it raises TypeError: after a SIGINT that error too ends the command with 130 and one line."""
    script = textwrap.dedent("""
        import os, signal, time
        from hzd_cli.cli.interrupt import abort_on_interrupt
        with abort_on_interrupt():
            try:
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(1)
            except BaseException as swallowed:
                placeholder = swallowed
            placeholder | None
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
    assert (done.returncode, done.stderr, done.stdout) == (EXIT_INTERRUPTED, MESSAGE + "\n", "")


def test_an_error_without_an_interrupt_is_not_reported_as_one():
    script = "from hzd_cli.cli.interrupt import abort_on_interrupt\nwith abort_on_interrupt():\n    None | 1\n"
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
    assert done.returncode == 1 and "TypeError" in done.stderr and MESSAGE not in done.stderr


def test_an_interrupt_python_cannot_propagate_is_not_printed(tmp_path):
    """A SIGINT during a finalizer (as in the import system's weakref callbacks) cannot propagate;
    Python would print it as 'Exception ignored'. The repeated interrupt ends the command: one line."""
    script = textwrap.dedent("""
        import os, signal, time
        from hzd_cli.cli.interrupt import abort_on_interrupt

        class Finalized:
            def __del__(self):
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.5)

        with abort_on_interrupt():
            Finalized()
            time.sleep(5)
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
    assert (done.returncode, done.stderr, done.stdout) == (EXIT_INTERRUPTED, MESSAGE + "\n", "")


def test_an_interrupt_waits_for_the_import_it_lands_in(tmp_path):
    """Raised inside a module's initialisation an interrupt can abort a compiled module's import (exit -6,
    seen once in CI); it is raised by the repeated interrupt once the import has returned."""
    (tmp_path / "slow_module.py").write_text(textwrap.dedent(f"""
        import os, signal, time
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.5)
        open({str(tmp_path / "imported")!r}, "w").close()
    """))
    script = textwrap.dedent(f"""
        import sys, time
        sys.path.insert(0, {str(tmp_path)!r})
        from hzd_cli.cli.interrupt import abort_on_interrupt
        with abort_on_interrupt():
            import slow_module
            time.sleep(5)
            open({str(tmp_path / "after")!r}, "w").close()
    """)
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30, cwd=REPO)
    assert (done.returncode, done.stderr, done.stdout) == (EXIT_INTERRUPTED, MESSAGE + "\n", "")
    assert (tmp_path / "imported").exists() and not (tmp_path / "after").exists()
    assert time.perf_counter() - start < 4.0
