"""orbgpu-evaluate SUITE --out DIR: every sequence of a suite through orbgpu-slam and orbgpu-eval."""

import argparse
import datetime
import os
import subprocess
import sys
import threading
import time
from typing import List, Optional, Tuple

from . import figures, interpreter, report
from .machine import describe_machine
from .runs import RunSpec, SequenceUnavailable, execute_run, prepare_sequence, run_folder
from .scheduler import Scheduler, available_cores
from .suite import BACKENDS, SuiteError, load_suite
from .tools import ToolError, Tools, gpu_present, synth_presets

QUICK_RUNS = 1


def _parse_arguments(argv: List[str], suites_dir: str):
    shipped = sorted(f[:-6] for f in os.listdir(suites_dir) if f.endswith(".suite")) if os.path.isdir(suites_dir) else []
    parser = argparse.ArgumentParser(
        prog="orbgpu-evaluate",
        description="Runs every sequence of a suite with orbgpu-slam (N threaded runs and one --sequential run "
                    "per backend), evaluates the trajectories with orbgpu-eval and writes OUT/report.md and "
                    "OUT/report.json. Resumable: finished runs are kept and not redone. Shipped suites: "
                    + (", ".join(shipped) or "none") + " (docs/evaluation.md).")
    parser.add_argument("suite", help="a suite file, or the name of a shipped suite")
    parser.add_argument("--out", required=True, help="output folder (runs, sequences, report)")
    parser.add_argument("--runs", type=int, default=None,
                        help="threaded runs per backend (default 5; 1 with --quick)")
    parser.add_argument("--quick", action="store_true",
                        help="only the suite's 'quick' lines (else its first line): the CI subset")
    parser.add_argument("--backends", default=None,
                        help="comma-separated backends to run instead of each line's own (cuda, reference, portable)")
    parser.add_argument("--datasets", default=os.environ.get("ORBGPU_DATASETS", "datasets"),
                        help="root of the downloaded datasets that relative dataset paths name "
                             "(default $ORBGPU_DATASETS, else ./datasets)")
    parser.add_argument("--bin-dir", default=os.path.dirname(os.path.abspath(sys.argv[0])),
                        help="folder of orbgpu-synth, orbgpu-slam and orbgpu-eval (default: this program's)")
    parser.add_argument("--only", default=None,
                        help="comma-separated names of the suite's sequences to run (default: all)")
    parser.add_argument("--no-figures", action="store_true", help="no PNG figures")
    parser.add_argument("--jobs", type=int, default=available_cores(),
                        help="--sequential runs side by side (default: the cores available, here "
                             f"{available_cores()}); they run after every threaded run, which always runs alone "
                             "(its result depends on the load). 1: one run at a time")
    parser.add_argument("--version", action="store_true",
                        help="the version of the orbgpu tools it drives (orbgpu-slam's), then exit")
    args = parser.parse_args(argv)
    if args.runs is not None and args.runs < 1:
        parser.error("--runs must be at least 1")
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    if args.backends is not None:
        chosen = args.backends.split(",")
        unknown = [b for b in chosen if b not in BACKENDS]
        if unknown or not chosen or len(set(chosen)) != len(chosen):
            parser.error(f"--backends '{args.backends}': a comma-separated list of distinct backends of "
                         f"{', '.join(BACKENDS)}")
        args.backends = tuple(chosen)
    return args


_print_lock = threading.Lock()


def _progress(message: str) -> None:
    with _print_lock:  # the scheduler's workers report too
        print(f"orbgpu-evaluate: {message}", flush=True)


def _run_plan(plan, runs: int, args, tools: Tools, presets, out_dir: str, total: int, scheduler: "Scheduler"):
    """Renders and runs every sequence of the plan; returns (the report's sequences, failed runs).

    The order: each sequence is rendered (orbgpu-synth uses every core) and its threaded runs run
    one at a time, with nothing else of ours running beside them (their results depend on the
    load); then all --sequential runs, up to scheduler.jobs side by side (they are deterministic:
    sharing the cores changes nothing they compute). Each sequence's summary and figures follow
    once its runs have finished; the report keeps the suite's order."""
    sequences_report = []
    failures = 0
    cuda_built = [True]  # until orbgpu-slam says otherwise
    done = 0
    ready = []  # sequences whose threaded runs have finished: (entry, item, backends, sequence, errors, futures)

    def report_run(prefix: str, spec: RunSpec, sequence) -> Tuple[str, Optional[str]]:
        """('ok' | 'kept' | 'failed' | 'no cuda', error) of one run, reported as it ends."""
        started = time.monotonic()
        try:
            finished = execute_run(spec, sequence, tools, out_dir)
        except RuntimeError as error:
            if spec.backend == "cuda" and "built without CUDA" in str(error):
                cuda_built[0] = False
                _progress(f"{prefix}: skipped, orbgpu-slam was built without CUDA")
                return "no cuda", None
            _progress(f"{prefix}: FAILED: {error}")
            return "failed", f"{spec.backend} {spec.label}: {error}"
        if finished is None:
            _progress(f"{prefix}: finished earlier, kept")
            return "kept", None
        run = report.read_run(finished)
        _progress(f"{prefix}: {run['tracked']}/{run['frames']} frames tracked, ATE SE(3) "
                  f"{report.format_cm(run['ate_se3'])} cm, {report.format_number(run['fps'], 1)} FPS "
                  f"({time.monotonic() - started:.0f} s)")
        return "ok", None

    for entry, backends, skipped in plan:
        item = {"name": entry.name, "grade": entry.grade, "mode": entry.mode, "source": entry.source.describe(),
                "backends_skipped": skipped}
        sequences_report.append(item)
        try:
            sequence = prepare_sequence(entry, tools, presets, out_dir, os.path.abspath(args.datasets), _progress)
        except SequenceUnavailable as reason:
            text = str(reason)
            item.update(status="preset not available" if text.startswith("preset not available") else "absent",
                        detail=text)
            done += (runs + 1) * len(backends)
            _progress(f"{entry.name}: {text}")
            continue
        except RuntimeError as error:
            item.update(status="failed", detail=str(error))
            failures += 1
            done += (runs + 1) * len(backends)
            _progress(str(error))
            continue
        item.update(status="ok", folder=sequence.folder, ground_truth=sequence.ground_truth,
                    body_frame=sequence.body_frame, windows=list(sequence.windows), kind=sequence.kind)
        errors = []  # of the threaded runs; the sequential runs' come from their futures
        for backend in backends:
            for i in range(1, runs + 1):
                done += 1
                prefix = f"[{done}/{total}] {entry.name} {backend} threaded-{i}"
                if backend == "cuda" and not cuda_built[0]:
                    _progress(f"{prefix}: skipped, orbgpu-slam was built without CUDA")
                    continue
                errors.append(report_run(prefix, RunSpec(entry, backend, False, i), sequence)[1])
        ready.append((entry, item, backends, sequence, errors, []))

    for entry, item, backends, sequence, _, futures in ready:
        for backend in backends:
            done += 1
            prefix = f"[{done}/{total}] {entry.name} {backend} sequential"
            if backend == "cuda" and not cuda_built[0]:
                _progress(f"{prefix}: skipped, orbgpu-slam was built without CUDA")
                continue
            futures.append(scheduler.submit(report_run, prefix, RunSpec(entry, backend, True, 0), sequence))
    for entry, item, backends, sequence, errors, futures in ready:
        errors += [future.result()[1] for future in futures]
        run_errors = [error for error in errors if error is not None]
        failures += len(run_errors)
        _summarize(entry, item, backends, sequence, runs, run_errors, cuda_built[0], args, tools, out_dir)
    return sequences_report, failures


def _summarize(entry, item: dict, backends: List[str], sequence, runs: int, run_errors: List[str], cuda_built: bool,
               args, tools: Tools, out_dir: str) -> None:
    """The report's entry of a sequence whose runs have finished: summaries, gaps, figures."""
    if "cuda" in backends and not cuda_built:
        backends.remove("cuda")
        item["backends_skipped"].append("cuda (orbgpu-slam built without CUDA)")
    backends_report = {}
    for backend in backends:
        threaded = [run_folder(out_dir, RunSpec(entry, backend, False, i)) for i in range(1, runs + 1)]
        threaded = [f for f in threaded if os.path.isdir(f)]
        sequential = run_folder(out_dir, RunSpec(entry, backend, True, 0))
        backends_report[backend] = report.backend_summary(threaded, sequential if os.path.isdir(sequential) else None)
    item["backends"] = backends_report
    item["gap"] = report.gaps(backends_report)
    item["kitti_target_met"] = {backend: report.kitti_target_met(sequence.windows, summary)
                                for backend, summary in backends_report.items()}
    if run_errors:
        item["run_errors"] = run_errors
    if not args.no_figures:
        item["figures"] = figures.sequence_figures(tools, sequence, backends_report,
                                                   os.path.join(out_dir, "figures", entry.name))


def _print_version(bin_dir: str) -> int:
    """orbgpu-evaluate runs no code of the library itself: its version is that of the tools it drives."""
    try:
        tools = Tools.find(bin_dir)
    except ToolError as error:
        print(f"orbgpu-evaluate: {error}", file=sys.stderr)
        return 2
    result = subprocess.run([tools.slam, "--version"], capture_output=True, text=True)
    lines = result.stdout.strip().splitlines()
    if result.returncode != 0 or not lines:
        print(f"orbgpu-evaluate: {tools.slam} --version failed", file=sys.stderr)
        return 2
    print(lines[0].replace("orbgpu-slam", "orbgpu-evaluate", 1) + f", driving {tools.slam}")
    print("\n".join(lines[1:]))
    return 0


def main(argv: List[str], suites_dir: str, python: Optional[Tuple[str, str]] = None) -> int:
    """python: (interpreter, why) as the launcher chose it (interpreter.run_under_chosen_python)."""
    if "--version" in argv:
        bin_dir = os.path.dirname(os.path.abspath(sys.argv[0]))
        if "--bin-dir" in argv[:-1]:
            bin_dir = argv[argv.index("--bin-dir") + 1]
        return _print_version(bin_dir)
    args = _parse_arguments(argv, suites_dir)
    python_path, python_reason = python or (sys.executable, "the Python running orbgpu-evaluate")
    _progress(interpreter.startup_message(python_path, python_reason, interpreter.missing_figure_modules(),
                                          not args.no_figures))
    try:
        suite = load_suite(args.suite, suites_dir)
        tools = Tools.find(args.bin_dir)
    except (SuiteError, ToolError) as error:
        print(f"orbgpu-evaluate: {error}", file=sys.stderr)
        return 2
    runs = args.runs if args.runs is not None else (QUICK_RUNS if args.quick else 5)
    entries = suite.quick_entries() if args.quick else suite.full_entries()
    if args.only is not None:
        wanted = args.only.split(",")
        unknown = [name for name in wanted if name not in {e.name for e in entries}]
        if unknown:
            print(f"orbgpu-evaluate: --only: {', '.join(unknown)} not among the sequences of {suite.path}"
                  f"{' --quick' if args.quick else ''} ({', '.join(e.name for e in entries)})", file=sys.stderr)
            return 2
        entries = [e for e in entries if e.name in wanted]
    out_dir = os.path.abspath(args.out)
    try:
        os.makedirs(out_dir, exist_ok=True)
        if not os.access(out_dir, os.W_OK):
            raise PermissionError(f"{out_dir} is not writable")
    except OSError as error:
        print(f"orbgpu-evaluate: --out {args.out}: cannot use it as the output folder: {error}", file=sys.stderr)
        return 2
    presets = synth_presets(tools)
    has_gpu = gpu_present()
    machine = describe_machine()

    plan = []  # (entry, sequence or None, backends, note)
    for entry in entries:
        backends = [b for b in (args.backends or entry.backends)]
        skipped = []
        if "cuda" in backends and not has_gpu:
            backends.remove("cuda")
            skipped.append("cuda (no GPU on this machine)")
        plan.append((entry, backends, skipped))
    total = sum((runs + 1) * len(backends) for _, backends, _ in plan)
    _progress(f"suite {suite.path}: {len(entries)} sequence(s), {total} run(s) "
              f"({runs} threaded + 1 sequential per backend), output {out_dir}")

    scheduler = Scheduler(args.jobs)
    try:
        sequences_report, failures = _run_plan(plan, runs, args, tools, presets, out_dir, total, scheduler)
    finally:
        scheduler.close()

    result = {"tool": "orbgpu-evaluate",
              "suite": {"name": os.path.basename(suite.path).rsplit(".suite", 1)[0], "file": suite.path,
                        "quick": args.quick},
              "created": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
              "machine": machine,
              "settings": {"runs": runs, "backends": list(args.backends) if args.backends else None,
                           "datasets": os.path.abspath(args.datasets)},
              "units": {"ate": "m", "rpe_trans": "m", "rpe_rot_deg": "deg", "t_rel": "%", "r_rel": "deg/100m",
                        "timing": "ms", "fps": "frames/s"},
              "sequences": sequences_report}
    json_path = report.write_json(result, out_dir)
    md_path = report.write_markdown(result, out_dir)
    _progress(f"wrote {md_path} and {json_path}" + (f"; {failures} run(s) FAILED" if failures else ""))
    return 1 if failures else 0
