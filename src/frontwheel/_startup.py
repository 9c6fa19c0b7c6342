"""A signal while the command line starts: ``frontwheel ...`` (the console script, ``frontwheel.cli:main``) and
``python -m frontwheel`` import the package, NumPy and the compiled kernels (about 0.15 s) before
:func:`frontwheel.cli.main` sets its own handlers.  A Ctrl-C there was a traceback: Python's KeyboardInterrupt,
which NumPy's C import (``import_array``) prints and turns into an ImportError.  So, in the command line's
process alone, this module (the package's first import, importing nothing of its own) sets SIGINT, SIGTERM
and SIGHUP to stop it at once with the one line and the status 130 that main() gives once it runs: nothing
has been written then, and there is nothing to clean up.  main() takes the signals over when it starts.
"""
import os
import signal
import sys

# the names the command line's process has: python -m <one of these>, or the console script's file
_MODULES = ("frontwheel", "frontwheel.cli", "frontwheel.__main__")
_SCRIPTS = ("frontwheel", "frontwheel.exe", "frontwheel-script.py")
SIGNALS = ("SIGINT", "SIGTERM", "SIGHUP")
ORIGINAL: dict = {}  # signal -> the handler before this module's, for main() to put back when it ends


def is_command() -> bool:
    """This process is the command line, starting: ``python -m frontwheel`` (sys.argv[0] is "-m" while
    runpy finds the module) or the console script ``frontwheel``."""
    argv = sys.argv or [""]
    if argv[0] == "-m":
        orig = list(getattr(sys, "orig_argv", ()))
        for k, arg in enumerate(orig):
            if arg.startswith("-m"):
                name = arg[2:] or (orig[k + 1] if k + 1 < len(orig) else "")
                return name in _MODULES
        return False
    return os.path.basename(argv[0]) in _SCRIPTS


def _stop(signum, frame):
    name = "interrupted (SIGINT)" if signum == signal.SIGINT else signal.Signals(signum).name
    command = sys.argv[1] if len(sys.argv) > 1 and sys.argv[1] in ("sweep", "loads") else ""
    try:
        os.write(2, f"frontwheel{' ' + command if command else ''}: {name}: stopped; no output written\n".encode())
    except OSError:
        pass
    os._exit(130)


def hold():
    """In the command line's process, stop on SIGINT, SIGTERM or SIGHUP until main() takes them over."""
    if not is_command():
        return
    for name in SIGNALS:
        if hasattr(signal, name):
            sig = getattr(signal, name)
            try:
                ORIGINAL[sig] = signal.signal(sig, _stop)
            except (ValueError, OSError):  # not the main thread
                return


hold()
