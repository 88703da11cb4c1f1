"""Preparing a suite's sequences and running orbgpu-slam on them, resumably.

Every product is written under a '.partial' name and renamed when complete, so a folder with the
final name is a finished step: an interrupted evaluation resumes where it stopped."""

import json
import os
import shutil
import subprocess
import time
from dataclasses import dataclass
from typing import List, Optional

from .suite import DatasetSource, Entry, SynthSource
from .tools import Tools

FINISHED_MARK = "finished.json"


class SequenceUnavailable(Exception):
    """The sequence cannot be run here (preset missing, dataset absent); the report lists why."""


@dataclass(frozen=True)
class Sequence:
    """A sequence ready to run and how its trajectories are evaluated."""
    folder: str
    ground_truth: str
    body_frame: bool
    windows: tuple  # KITTI window lengths (MIN, MAX) in metres
    kind: str       # "euroc" (EuRoC/ASL layout: synthetic, EuRoC, TUM-VI) or "kitti"


@dataclass(frozen=True)
class RunSpec:
    entry: Entry
    backend: str
    sequential: bool
    index: int  # 1..N for the threaded runs, 0 for the sequential one

    @property
    def label(self) -> str:
        return "sequential" if self.sequential else f"threaded-{self.index}"


def _run_tool(command: List[str], log_file: str) -> int:
    with open(log_file, "w", encoding="utf-8") as log:
        log.write("$ " + " ".join(command) + "\n")
        log.flush()
        return subprocess.run(command, stdout=log, stderr=subprocess.STDOUT).returncode


def _tail(log_file: str, lines: int = 3) -> str:
    try:
        with open(log_file, encoding="utf-8", errors="replace") as f:
            return " | ".join(line.strip() for line in f.read().splitlines()[-lines:])
    except OSError:
        return ""


def _default_windows(kind: str, source) -> tuple:
    driving = isinstance(source, SynthSource) and source.preset.startswith("driving")
    return (100.0, 800.0) if kind == "kitti" or driving else (5.0, 40.0)


def _kitti_ground_truth(sequence_folder: str, out_file: str) -> str:
    """KITTI's poses/NN.txt with the frame times of times.txt, as a TUM file (seconds), so that it
    associates by time with orbgpu-slam's trajectory, which leaves out lost frames."""
    folder = os.path.normpath(sequence_folder)
    poses = os.path.join(os.path.dirname(os.path.dirname(folder)), "poses", os.path.basename(folder) + ".txt")
    times_file = os.path.join(folder, "times.txt")
    if not os.path.isfile(poses):
        raise SequenceUnavailable(f"no ground truth {poses}")
    if os.path.isfile(out_file):
        return out_file
    with open(times_file, encoding="utf-8") as f:
        times = [line.strip() for line in f if line.strip()]
    with open(poses, encoding="utf-8") as f:
        rows = [line.split() for line in f if line.strip()]
    if len(rows) != len(times):
        raise SequenceUnavailable(f"{poses} has {len(rows)} poses, {times_file} {len(times)} times")
    lines = []
    for number, (t, row) in enumerate(zip(times, rows), start=1):
        if len(row) != 12:
            raise SequenceUnavailable(f"{poses}:{number}: expected 12 numbers, found {len(row)}")
        m = [float(v) for v in row]
        lines.append(f"{t} {m[3]!r} {m[7]!r} {m[11]!r} " + " ".join(repr(q) for q in _quaternion(m)))
    partial = out_file + ".partial"
    with open(partial, "w", encoding="utf-8") as f:
        f.write("# timestamp tx ty tz qx qy qz qw, from " + poses + "\n" + "\n".join(lines) + "\n")
    os.replace(partial, out_file)
    return out_file


def _quaternion(m: List[float]) -> tuple:
    """qx qy qz qw of the rotation in the row-major 3x4 matrix m (Shepperd's method)."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]
    trace = r00 + r11 + r22
    if trace > 0:
        s = 2.0 * (trace + 1.0) ** 0.5
        return ((r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s, 0.25 * s)
    if r00 > r11 and r00 > r22:
        s = 2.0 * (1.0 + r00 - r11 - r22) ** 0.5
        return (0.25 * s, (r01 + r10) / s, (r02 + r20) / s, (r21 - r12) / s)
    if r11 > r22:
        s = 2.0 * (1.0 + r11 - r00 - r22) ** 0.5
        return ((r01 + r10) / s, 0.25 * s, (r12 + r21) / s, (r02 - r20) / s)
    s = 2.0 * (1.0 + r22 - r00 - r11) ** 0.5
    return ((r02 + r20) / s, (r12 + r21) / s, 0.25 * s, (r10 - r01) / s)


def prepare_sequence(entry: Entry, tools: Tools, presets, out_dir: str, datasets_root: str, progress) -> Sequence:
    """The sequence of an entry: generated once into OUT/sequences/NAME, or the dataset folder."""
    source = entry.source
    if isinstance(source, SynthSource):
        if source.preset not in presets:
            raise SequenceUnavailable(f"preset not available: orbgpu-synth has no preset '{source.preset}'"
                                      f" (it lists {', '.join(sorted(presets)) or 'none'})")
        folder = os.path.join(out_dir, "sequences", entry.name)
        source_file = folder + ".source"
        if os.path.isdir(folder):
            try:
                with open(source_file, encoding="utf-8") as f:
                    recorded = f.read().strip()
            except OSError:
                recorded = None
            if recorded != source.describe():
                raise RuntimeError(f"{entry.name}: {folder} was generated by '{recorded}', the suite now says "
                                   f"'{source.describe()}': remove it or choose another --out")
        if not os.path.isdir(folder):
            partial = folder + ".partial"
            shutil.rmtree(partial, ignore_errors=True)
            os.makedirs(partial)
            command = [tools.synth, "--out", partial, "--preset", source.preset, "--seed", str(source.seed),
                       "--duration", repr(source.duration), *source.extra_flags]
            progress(f"{entry.name}: generating ({source.describe()})")
            started = time.monotonic()
            log = os.path.join(out_dir, "sequences", entry.name + ".synth.log")
            if _run_tool(command, log) != 0:
                raise RuntimeError(f"{entry.name}: orbgpu-synth failed ({_tail(log)}); see {log}")
            with open(source_file, "w", encoding="utf-8") as f:
                f.write(source.describe() + "\n")
            os.replace(partial, folder)
            progress(f"{entry.name}: generated in {time.monotonic() - started:.0f} s")
        else:
            progress(f"{entry.name}: sequence already generated")
        return Sequence(folder, folder, True, entry.windows or _default_windows("euroc", source), "euroc")
    assert isinstance(source, DatasetSource)
    folder = source.resolve(datasets_root)
    if os.path.isdir(os.path.join(folder, "mav0")):
        return Sequence(folder, folder, True, entry.windows or _default_windows("euroc", source), "euroc")
    if os.path.isfile(os.path.join(folder, "calib.txt")) and os.path.isfile(os.path.join(folder, "times.txt")):
        os.makedirs(os.path.join(out_dir, "sequences"), exist_ok=True)
        truth = _kitti_ground_truth(folder, os.path.join(out_dir, "sequences", entry.name + ".groundtruth.tum"))
        return Sequence(folder, truth, False, entry.windows or _default_windows("kitti", source), "kitti")
    raise SequenceUnavailable(f"absent: {folder} (neither an EuRoC/ASL folder with mav0/ nor a KITTI sequence)")


def run_folder(out_dir: str, spec: RunSpec) -> str:
    return os.path.join(out_dir, "runs", spec.entry.name, spec.backend, spec.label)


def evaluate_trajectory(tools: Tools, sequence: Sequence, trajectory: str, align: str, json_file: str,
                        log_file: str) -> int:
    command = [tools.eval, sequence.ground_truth, trajectory, "--align", align,
               "--kitti-windows", f"{sequence.windows[0]:g}:{sequence.windows[1]:g}", "--json", json_file]
    if sequence.body_frame:
        command.append("--body-frame")
    return _run_tool(command, log_file)


def execute_run(spec: RunSpec, sequence: Sequence, tools: Tools, out_dir: str) -> Optional[str]:
    """Runs orbgpu-slam and evaluates its trajectory; returns None when the run was already
    finished, else a one-line summary. Raises RuntimeError when orbgpu-slam fails."""
    folder = run_folder(out_dir, spec)
    partial = folder + ".partial"
    command = [tools.slam, sequence.folder, "--out", partial, "--backend", spec.backend,
               "--mode", spec.entry.mode, "--quiet"]
    if spec.sequential:
        command.append("--sequential")
    inside = os.path.commonpath([os.path.abspath(sequence.folder), out_dir]) == out_dir
    # A rendered sequence is named relative to OUT, so that a moved output folder keeps its runs.
    settings = {"sequence": os.path.relpath(sequence.folder, out_dir) if inside else sequence.folder, "backend": spec.backend, "mode": spec.entry.mode,
                "sequential": spec.sequential, "windows": list(sequence.windows)}
    try:
        with open(os.path.join(folder, FINISHED_MARK), encoding="utf-8") as f:
            if json.load(f).get("settings") == settings:
                return None
    except (OSError, ValueError):
        pass  # not finished, or finished with other settings: run it (again)
    shutil.rmtree(partial, ignore_errors=True)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(partial)
    started = time.monotonic()
    started_at = time.time()
    log = os.path.join(partial, "slam.log")
    status = _run_tool(command, log)
    if status != 0:
        raise RuntimeError(f"orbgpu-slam exited with {status}: {_tail(log)} (log kept in {log})")
    trajectory = os.path.join(partial, "CameraTrajectory.txt")
    evaluation = {}
    for align in ("se3", "sim3"):
        json_file = os.path.join(partial, f"eval-{align}.json")
        eval_log = os.path.join(partial, f"eval-{align}.log")
        if evaluate_trajectory(tools, sequence, trajectory, align, json_file, eval_log) != 0:
            evaluation[align] = _tail(eval_log, 1)  # e.g. too few poses to align: reported as n/a
    with open(os.path.join(partial, FINISHED_MARK), "w", encoding="utf-8") as f:
        json.dump({"settings": settings, "command": command, "wall_s": time.monotonic() - started,
                   "started_at": started_at, "ended_at": time.time(), "eval_errors": evaluation}, f, indent=1)
    os.replace(partial, folder)
    return folder
