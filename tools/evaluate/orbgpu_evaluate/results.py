"""The figures of finished runs, read back from their folders (orbgpu-eval's JSON and stats.json)."""

import json
import os
from typing import Dict, List, Optional

# The per-stage timing table's rows: (name, what it times). Per frame of the threaded runs: the
# stereo pair's features and their parts (host backends only: the Cuda backend extracts a pair as
# one device submission and records only its total), and tracking. Per keyframe of the sequential
# run (the threaded runs map and close loops on their own threads): local mapping, and loop closing
# with its detection; per verified loop candidate of the sequential run: the verification of a
# rejected one, and verification plus correction (essential graph and global BA) of a closed loop.
STAGES = (("features", "stereo pair: extraction of both images and stereo matching, per frame"),
          ("extraction_left", "extraction mono (left image), per frame"),
          ("extraction_right", "extraction stereo (right image), per frame"),
          ("stereo_matching", "stereo matching, per frame"),
          ("tracking", "tracking, per frame"),
          ("local_mapping", "local mapping, per keyframe (sequential run)"),
          ("loop_closing", "loop closing: detection, verification and correction, per keyframe (sequential run)"),
          ("loop_detection", "loop detection (database query, consistency check), per keyframe (sequential run)"),
          ("loop_verification", "loop verification of a rejected candidate, per candidate (sequential run)"),
          ("loop_correction", "verification and correction of a closed loop, global BA included, per loop "
                              "(sequential run)"))
FRAME_STAGES = (("features", "features_ms"), ("extraction_left", "left_extraction_ms"),
                ("extraction_right", "right_extraction_ms"), ("stereo_matching", "stereo_matching_ms"),
                ("tracking", "tracking_ms"))
KEYFRAME_STAGES = ("local_mapping", "loop_closing", "loop_detection", "loop_verification", "loop_correction")
METRICS = ("ate_se3", "ate_sim3", "sim3_scale", "rpe_trans", "rpe_rot_deg", "t_rel", "r_rel", "fps", "tracked")


def _load_json(path: str) -> Optional[dict]:
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _rmse(statistics: Optional[dict]) -> Optional[float]:
    return None if statistics is None else statistics.get("rmse")


def read_run(folder: str) -> dict:
    """One run's figures; a figure orbgpu-eval could not compute is None."""
    stats = _load_json(os.path.join(folder, "stats.json")) or {}
    summary = stats.get("summary", {})
    run = {"folder": folder, "frames": summary.get("frames"), "tracked": summary.get("tracked"),
           "lost": summary.get("lost"), "keyframes": summary.get("keyframes"), "fps": summary.get("mean_fps"),
           "wall_s": summary.get("wall_s"),
           # orbgpu-slam and both evaluations, as orbgpu-evaluate timed them (finished.json)
           "run_wall_s": (_load_json(os.path.join(folder, "finished.json")) or {}).get("wall_s")}
    for align in ("se3", "sim3"):
        report = _load_json(os.path.join(folder, f"eval-{align}.json"))
        estimate = report["estimates"][0] if report else None
        run[f"ate_{align}"] = _rmse(estimate["ate"]) if estimate else None
        if align == "se3":
            run["matched"] = estimate["matched"] if estimate else None
            run["rpe_trans"] = _rmse(estimate["rpe"]["trans"]) if estimate else None
            run["rpe_rot_deg"] = _rmse(estimate["rpe"]["rot_deg"]) if estimate else None
            run["t_rel"] = estimate["kitti"]["t_rel"] if estimate else None
            run["r_rel"] = estimate["kitti"]["r_rel"] if estimate else None
            run["kitti_segments"] = estimate["kitti"]["segments"] if estimate else None
        else:
            run["sim3_scale"] = estimate["scale"] if estimate else None
    return run


def stage_samples(folder: str) -> Dict[str, List[float]]:
    """A run's stage times (STAGES) from its stats.json. Per processed frame: the FRAME_STAGES
    that stats.json holds a number for (null: not timed on that backend). Per keyframe: local mapping
    where it took time (non-zero: the sequential run's), loop closing where the run closed loops and
    timed it (stats.json of orbgpu-slam before the timing have no loop_closing_ms), its detection (the
    keyframe's time less its candidates' verification and correction); per event of stats.json's
    loops: verification (rejected) or correction (accepted)."""
    stats = _load_json(os.path.join(folder, "stats.json")) or {}
    samples = {name: [] for name, _ in STAGES}
    loops = stats.get("loops", [])
    loop_closing = bool(stats.get("summary", {}).get("loop_closing"))
    processed = 0  # SlamSystem's frame number: the processed (not skipped) frames, in order
    for frame in stats.get("frames", []):
        if frame.get("state") == "skipped":
            continue
        for name, key in FRAME_STAGES:
            value = frame.get(key)
            if value is not None:
                samples[name].append(float(value))
        mapping = frame.get("local_mapping_ms")
        if mapping is not None and mapping > 0:
            samples["local_mapping"].append(float(mapping))
        closing = frame.get("loop_closing_ms")
        if loop_closing and frame.get("keyframe") and closing is not None and closing > 0:
            samples["loop_closing"].append(float(closing))
            verified = sum(float(e["ms"]) for e in loops if e["frame"] == processed)
            samples["loop_detection"].append(float(closing) - verified)
        processed += 1
    for event in loops:
        samples["loop_correction" if event.get("accepted") else "loop_verification"].append(float(event["ms"]))
    return samples


def median(values: List[float]) -> Optional[float]:
    """The median of the values (of an even count, the mean of the middle two); None when empty."""
    present = sorted(v for v in values if v is not None)
    if not present:
        return None
    middle = len(present) // 2
    return present[middle] if len(present) % 2 else (present[middle - 1] + present[middle]) / 2.0


def percentile(sorted_values: List[float], p: float) -> float:
    """Linear interpolation between closest ranks (numpy's default)."""
    position = (len(sorted_values) - 1) * p / 100.0
    low = int(position)
    high = min(low + 1, len(sorted_values) - 1)
    return sorted_values[low] + (sorted_values[high] - sorted_values[low]) * (position - low)


def timing_summary(samples: List[float]) -> Optional[dict]:
    if not samples:
        return None
    ordered = sorted(samples)
    return {"count": len(ordered), "mean": sum(ordered) / len(ordered), "p50": percentile(ordered, 50),
            "p90": percentile(ordered, 90), "p99": percentile(ordered, 99), "max": ordered[-1]}


def files_identical(a: str, b: str) -> bool:
    try:
        with open(a, "rb") as fa, open(b, "rb") as fb:
            return fa.read() == fb.read()
    except OSError:
        return False
