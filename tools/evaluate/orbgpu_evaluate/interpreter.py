"""The Python that runs orbgpu-evaluate, and whether it can draw the error-coloured top view.

The top view coloured by ATE needs numpy and matplotlib in the interpreter that runs
orbgpu-evaluate. The system's python3 often has neither, so the launcher runs under the project's
Python environment (scripts/python-env.sh, scripts/python-requirements.txt) when the build recorded
one (share/orbgpu/evaluate/python, from ORBGPU_PYTHON_ENV); $ORBGPU_EVALUATE_PYTHON names another.
Whichever runs, the first line of output says which and whether the figures are drawn."""

import importlib.util
import os
import shutil
import sys
from typing import Dict, List, Mapping, Optional, Tuple

ENV_VARIABLE = "ORBGPU_EVALUATE_PYTHON"
RECORD_FILE = "python"  # in share/orbgpu/evaluate: one line, the project environment's interpreter
FIGURE_MODULES = ("numpy", "matplotlib")
_CHILD_MARK = "ORBGPU_EVALUATE_CHOSEN_PYTHON"  # set before re-executing, so the child does not again


class InterpreterError(Exception):
    """$ORBGPU_EVALUATE_PYTHON names no executable file."""


def recorded_python(share_dir: str) -> Optional[str]:
    """The interpreter the build recorded in share_dir, or None without a record."""
    try:
        with open(os.path.join(share_dir, RECORD_FILE), encoding="utf-8") as f:
            line = f.readline().strip()
    except OSError:
        return None
    return line or None


def _executable(path: str) -> bool:
    return os.path.isfile(path) and os.access(path, os.X_OK)


def choose_python(environ: Mapping[str, str], recorded: Optional[str], current: str) -> Tuple[str, str]:
    """(interpreter, why it was chosen): $ORBGPU_EVALUATE_PYTHON, else the recorded project
    environment where it exists, else the current interpreter. Paths are compared as given
    (a venv's python is a symbolic link to the system's, but not the same environment)."""
    named = environ.get(ENV_VARIABLE)
    if named:
        if os.sep not in named:
            named = shutil.which(named) or named  # a command name, looked up on PATH
        if not _executable(named):
            raise InterpreterError(f"${ENV_VARIABLE}={named}: not an executable file")
        return named, f"${ENV_VARIABLE}"
    if recorded and _executable(recorded):
        return recorded, "the project's Python environment, recorded by the build"
    if recorded:
        return current, f"the Python running orbgpu-evaluate; the recorded project environment {recorded} is missing"
    return current, "the Python running orbgpu-evaluate"


def missing_figure_modules(find_spec=importlib.util.find_spec) -> List[str]:
    """Those of numpy and matplotlib this interpreter cannot import."""
    return [name for name in FIGURE_MODULES if find_spec(name) is None]


def startup_message(python: str, reason: str, missing: List[str], figures_wanted: bool) -> str:
    head = f"python {python} ({reason})"
    if not figures_wanted:
        return f"{head}; figures off (--no-figures)"
    if not missing:
        return f"{head}: {' and '.join(FIGURE_MODULES)} found, the error-coloured top views are drawn"
    return (f"{head}: no {', no '.join(missing)}, so the error-coloured top views are skipped (orbgpu-eval's own "
            f"figures are still drawn); scripts/python-env.sh DIR installs {' and '.join(FIGURE_MODULES)} "
            f"(scripts/python-requirements.txt), then run with {ENV_VARIABLE}=DIR/bin/python")


def _same_path(a: str, b: str) -> bool:
    return os.path.abspath(a) == os.path.abspath(b)


def run_under_chosen_python(script: str, argv: List[str], share_dir: str,
                            environ: Optional[Dict[str, str]] = None) -> Tuple[str, str]:
    """Re-executes `script` under the chosen interpreter if that is not this one (does not return
    then); else returns (interpreter, reason). Prints the error and exits with status 2 for a bad
    $ORBGPU_EVALUATE_PYTHON."""
    environ = dict(os.environ if environ is None else environ)
    try:
        python, reason = choose_python(environ, recorded_python(share_dir), sys.executable)
    except InterpreterError as error:
        print(f"orbgpu-evaluate: {error}", file=sys.stderr)
        sys.exit(2)
    if not _same_path(python, sys.executable) and environ.get(_CHILD_MARK) != python:
        environ[_CHILD_MARK] = python
        sys.stdout.flush()
        os.execve(python, [python, script, *argv], environ)
    return python, reason
