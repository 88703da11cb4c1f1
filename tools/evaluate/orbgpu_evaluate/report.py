"""report.json and report.md from the finished runs."""

import json
import os
from typing import Dict, List, Optional

from .results import KEYFRAME_STAGES, METRICS, STAGES, files_identical, median, read_run, stage_samples, timing_summary


def backend_summary(run_folders: List[str], sequential_folder: Optional[str]) -> dict:
    """Every run kept, the median of the threaded runs, the sequential run and the per-stage timing."""
    threaded = [read_run(folder) for folder in run_folders]
    summary = {"threaded_runs": threaded,
               "median": {metric: median([run[metric] for run in threaded]) for metric in METRICS},
               "ate_se3_range": _range([run["ate_se3"] for run in threaded]),
               "sequential": read_run(sequential_folder) if sequential_folder else None}
    # Per-frame stages from every frame of the threaded runs; per-keyframe and loop stages from the
    # sequential run: the threaded runs map and close loops on their own threads (stats.json has
    # only local mapping's mean of them).
    samples: Dict[str, List[float]] = {name: [] for name, _ in STAGES}
    for folder in run_folders:
        for name, values in stage_samples(folder).items():
            if name not in KEYFRAME_STAGES:
                samples[name].extend(values)
    if sequential_folder:
        sequential_samples = stage_samples(sequential_folder)
        for name in KEYFRAME_STAGES:
            samples[name] = sequential_samples[name]
    summary["timing_ms"] = {name: timing_summary(values) for name, values in samples.items()}
    return summary


KITTI_T_REL_TARGET = 1.0  # percent, on KITTI's 100-800 m windows (issue 24)


def kitti_target_met(windows, summary: dict) -> Optional[bool]:
    """On KITTI's 100-800 m windows: whether t_rel is under the target for the threaded runs' median
    and the sequential run (False when either could not be computed); None on other windows."""
    if list(windows) != [100, 800]:
        return None
    values = [summary["median"]["t_rel"]] + ([summary["sequential"]["t_rel"]] if summary["sequential"] else [])
    return all(v is not None and v < KITTI_T_REL_TARGET for v in values)


def run_time_totals(sequences: List[dict]) -> Dict[str, tuple]:
    """Per backend: (runs with a recorded time, their summed wall time in s)."""
    totals: Dict[str, tuple] = {}
    for seq in sequences:
        for backend, summary in seq.get("backends", {}).items():
            runs = summary["threaded_runs"] + ([summary["sequential"]] if summary["sequential"] else [])
            times = [run["run_wall_s"] for run in runs if run.get("run_wall_s") is not None]
            count, seconds = totals.get(backend, (0, 0.0))
            totals[backend] = (count + len(times), seconds + sum(times))
    return totals


def _range(values):
    present = [v for v in values if v is not None]
    return [min(present), max(present)] if present else None


def gaps(backends: Dict[str, dict]) -> Dict[str, dict]:
    """Each backend against Reference: median ATE difference of the threaded runs, the sequential
    runs' ATE difference and whether their trajectories are byte-identical."""
    reference = backends.get("reference")
    if reference is None:
        return {}
    result = {}
    for name, summary in backends.items():
        if name == "reference":
            continue
        entry = {"ate_se3_median_gap": _difference(summary["median"]["ate_se3"], reference["median"]["ate_se3"]),
                 "ate_sim3_median_gap": _difference(summary["median"]["ate_sim3"], reference["median"]["ate_sim3"])}
        if summary["sequential"] and reference["sequential"]:
            entry["sequential_ate_se3_gap"] = _difference(summary["sequential"]["ate_se3"],
                                                          reference["sequential"]["ate_se3"])
            entry["sequential_identical"] = files_identical(
                os.path.join(summary["sequential"]["folder"], "CameraTrajectory.txt"),
                os.path.join(reference["sequential"]["folder"], "CameraTrajectory.txt"))
        result[name] = entry
    return result


def _difference(a, b):
    return None if a is None or b is None else a - b


def write_json(report: dict, out_dir: str) -> str:
    path = os.path.join(out_dir, "report.json")
    partial = path + ".partial"
    with open(partial, "w", encoding="utf-8") as f:
        json.dump(report, f, indent=1)
        f.write("\n")
    os.replace(partial, path)
    return path


def format_cm(value):
    return "n/a" if value is None else f"{value * 100:.3f}"


def format_number(value, digits=3):
    return "n/a" if value is None else f"{value:.{digits}f}"


def _relative(out_dir: str, path: str) -> str:
    return os.path.relpath(path, out_dir)


def render_markdown(report: dict, out_dir: str) -> str:
    lines = [f"# orbgpu-evaluate: {report['suite']['name']}", "",
             f"Suite `{report['suite']['file']}`, {report['created']}, machine: {report['machine']['description']}. "
             f"{report['settings']['runs']} threaded run(s) per backend (median reported, every run kept under "
             f"`runs/`) and one `--sequential` run. ATE in the body frame (EuRoC/ASL layout) in cm; "
             f"RPE per frame; t_rel [%] and r_rel [deg/100 m] by KITTI's estimator over the windows named.", ""]
    sequences = report["sequences"]
    lines += ["## Sequences", "",
              "| sequence | grade | mode | backend | runs | frames tracked | ATE SE(3) [cm] (range) | ATE Sim(3) [cm] | scale | "
              "RPE trans [cm] | RPE rot [deg] | FPS | sequential ATE SE(3) [cm] |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for seq in sequences:
        if seq["status"] != "ok":
            lines.append(f"| {seq['name']} | {seq.get('grade') or ''} | {seq['mode']} | {seq['status']} | | | | | | | | | |")
            continue
        for backend, summary in seq["backends"].items():
            m = summary["median"]
            spread = summary["ate_se3_range"]
            spread_text = f" ({format_cm(spread[0])}-{format_cm(spread[1])})" if spread else ""
            frames = summary["threaded_runs"][0]["frames"] if summary["threaded_runs"] else None
            sequential = summary["sequential"]
            lines.append(
                f"| {seq['name']} | {seq.get('grade') or ''} | {seq['mode']} | {backend} | {len(summary['threaded_runs'])} | "
                f"{format_number(m['tracked'], 0)}/{frames if frames is not None else 'n/a'} | {format_cm(m['ate_se3'])}{spread_text} | "
                f"{format_cm(m['ate_sim3'])} | {format_number(m['sim3_scale'], 4)} | {format_cm(m['rpe_trans'])} | {format_number(m['rpe_rot_deg'], 4)} | "
                f"{format_number(m['fps'], 1)} | {format_cm(sequential['ate_se3']) if sequential else 'n/a'} |")
    lines += ["", "## Backend gap (against Reference)", "",
              "The threaded runs' gap is the difference of the medians: run-to-run variation of the threaded "
              "pipeline, not a difference of the features. The sequential runs are deterministic.", "",
              "| sequence | backend | median ATE SE(3) gap [cm] | median ATE Sim(3) gap [cm] | sequential ATE gap [cm] | "
              "sequential trajectories byte-identical |", "|---|---|---|---|---|---|"]
    for seq in sequences:
        for backend, gap in seq.get("gap", {}).items():
            identical = gap.get("sequential_identical")
            lines.append(f"| {seq['name']} | {backend} | {format_cm(gap['ate_se3_median_gap'])} | {format_cm(gap['ate_sim3_median_gap'])} | "
                         f"{format_cm(gap.get('sequential_ate_se3_gap'))} | "
                         f"{'n/a' if identical is None else ('yes' if identical else 'NO')} |")
    lines += ["", "## Relative error across datasets (KITTI estimator)", "",
              "KITTI's sub-sequence estimator on every sequence over the windows shown: unless the suite line "
              "names its own, KITTI's 100-800 m for driving sequences and 20x smaller (5-40 m) for the indoor "
              "ones, so both land on one axis.", "",
              f"On KITTI's own windows (100-800 m) the last columns check the target t_rel < {KITTI_T_REL_TARGET:g} % "
              "(ORB-SLAM2 stereo's level on KITTI) for the median of the threaded runs and for the sequential run.", "",
              "| sequence | backend | windows [m] | segments | t_rel [%] | r_rel [deg/100 m] | sequential t_rel [%] | "
              f"t_rel < {KITTI_T_REL_TARGET:g} % |", "|---|---|---|---|---|---|---|---|"]
    for seq in sequences:
        if seq["status"] != "ok":
            continue
        for backend, summary in seq["backends"].items():
            runs = summary["threaded_runs"]
            segments = runs[0]["kitti_segments"] if runs else None
            sequential = summary["sequential"]
            target = kitti_target_met(seq["windows"], summary)
            lines.append(f"| {seq['name']} | {backend} | {seq['windows'][0]:g}-{seq['windows'][1]:g} | "
                         f"{segments if segments is not None else 'n/a'} | {format_number(summary['median']['t_rel'])} | "
                         f"{format_number(summary['median']['r_rel'])} | "
                         f"{format_number(sequential['t_rel']) if sequential else 'n/a'} | "
                         f"{'' if target is None else ('yes' if target else 'NO')} |")
    lines += ["", "## Per-stage timing [ms]", "",
              "From `stats.json`. Per frame, all frames of the threaded runs pooled: the stereo pair's features "
              "and their parts (the host backends time the left extraction, the right extraction and stereo "
              "matching apart; the Cuda backend runs a pair as one device submission, so only its total is "
              "timed), and tracking. Per keyframe, of the sequential run (the threaded runs map and close loops "
              "on their own threads): local mapping, loop closing and its detection; per verified loop candidate "
              "of the sequential run: verification (rejected) or verification and correction with the global BA "
              "(a closed loop). A stage with no samples is left out.", "",
              "| stage | what it times |", "|---|---|"]
    lines += [f"| {stage} | {meaning} |" for stage, meaning in STAGES]
    lines += ["", "| sequence | backend | stage | samples | mean | p50 | p90 | p99 | max |", "|---|---|---|---|---|---|---|---|---|"]
    for seq in sequences:
        if seq["status"] != "ok":
            continue
        for backend, summary in seq["backends"].items():
            for stage, _ in STAGES:
                t = summary["timing_ms"][stage]
                if t is None:
                    continue
                lines.append(f"| {seq['name']} | {backend} | {stage} | {t['count']} | {t['mean']:.2f} | {t['p50']:.2f} | "
                             f"{t['p90']:.2f} | {t['p99']:.2f} | {t['max']:.2f} |")
    totals = run_time_totals(sequences)
    if totals:
        lines += ["", "## Run time", "",
                  "Wall time of each backend's runs summed over the suite (`orbgpu-slam` and both `orbgpu-eval` "
                  "calls, from each run's `finished.json`; rendering the sequences and the figures not included; "
                  "runs finished by an earlier invocation count with their own time).", "",
                  "| backend | runs | wall time [min] |", "|---|---|---|"]
        lines += [f"| {backend} | {count} | {seconds / 60:.1f} |" for backend, (count, seconds) in totals.items()]
    figures = [seq for seq in sequences if seq.get("figures")]
    if figures:
        lines += ["", "## Figures", ""]
        for seq in figures:
            lines.append(f"### {seq['name']}")
            lines.append("")
            for caption, path in seq["figures"].items():
                lines.append(f"![{seq['name']}: {caption}]({_relative(out_dir, path)})")
            lines.append("")
    unavailable = [seq for seq in sequences if seq["status"] != "ok"]
    partly = [seq for seq in sequences if seq.get("backends_skipped") or seq.get("run_errors")]
    if unavailable or partly:
        lines += ["", "## Not run", ""]
        lines += [f"- {seq['name']}: {seq['detail']}" for seq in unavailable]
        for seq in partly:
            lines += [f"- {seq['name']}: {backend} skipped" for backend in seq.get("backends_skipped", [])]
            lines += [f"- {seq['name']}: FAILED {error}" for error in seq.get("run_errors", [])]
    return "\n".join(lines) + "\n"


def write_markdown(report: dict, out_dir: str) -> str:
    path = os.path.join(out_dir, "report.md")
    partial = path + ".partial"
    with open(partial, "w", encoding="utf-8") as f:
        f.write(render_markdown(report, out_dir))
    os.replace(partial, path)
    return path
