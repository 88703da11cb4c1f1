#!/usr/bin/env python3
"""orbgpu-eval against evo (the PyPI package) on the same trajectory files.

    compare_with_evo.py ORBGPU_EVAL WORK_DIR

Writes a ground truth (EuRoC CSV and TUM, 200 Hz) and a perturbed, rotated, scaled 20 Hz
estimate with jittered timestamps (TUM), plus a KITTI pair; runs orbgpu-eval --json with several
alignments and RPE deltas and computes the same figures with evo's Python API. Every figure must
agree to 1e-6 relative. Exit status 0 when all agree, 1 otherwise.
"""
import copy
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
from evo.core import metrics, sync
from evo.core.metrics import PoseRelation, Unit
from evo.tools import file_interface

RELATIVE_TOLERANCE = 1e-6
ABSOLUTE_FLOOR = 1e-12  # for figures that are zero up to rounding
STATISTICS = ("rmse", "mean", "median", "std", "min", "max")


def rotation(rx, ry, rz):
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    x = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    y = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    z = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return z @ y @ x


def quaternion_wxyz(r):
    """Unit quaternion of a rotation matrix (Shepperd's branch on the largest component)."""
    t = np.trace(r)
    if t > 0:
        s = 2 * np.sqrt(t + 1)
        q = [s / 4, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2 * np.sqrt(1 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = s / 4
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q)


def ground_truth_poses(count, rate):
    t = np.arange(count) / rate
    positions = np.stack([4 * np.cos(0.3 * t), 3 * np.sin(0.3 * t), 1 + 0.5 * np.sin(0.9 * t)], axis=1)
    rotations = [rotation(0.2 * np.sin(0.5 * s), 0.15 * np.cos(0.7 * s), 0.3 * s) for s in t]
    return t, positions, rotations


def perturbed(positions, rotations, rng, scale, offset_rotation, offset):
    """scale * R * (p + drift + noise) + t, orientations R * noise * R_i."""
    drift = np.cumsum(rng.normal(0, 0.002, positions.shape), axis=0)
    noise = rng.normal(0, 0.01, positions.shape)
    moved = scale * (offset_rotation @ (positions + drift + noise).T).T + offset
    turned = [offset_rotation @ rotation(*rng.normal(0, 0.01, 3)) @ r for r in rotations]
    return moved, turned


def write_tum(path, stamps, positions, rotations):
    with open(path, "w") as out:
        out.write("# timestamp tx ty tz qx qy qz qw\n")
        for s, p, r in zip(stamps, positions, rotations):
            w, x, y, z = quaternion_wxyz(r)
            out.write(" ".join(repr(float(v)) for v in (s, *p, x, y, z, w)) + "\n")


def write_euroc(path, stamps_ns, positions, rotations):
    with open(path, "w") as out:
        out.write("#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n")
        for s, p, r in zip(stamps_ns, positions, rotations):
            out.write(",".join([str(int(s))] + [repr(float(v)) for v in (*p, *quaternion_wxyz(r))]) + "\n")


def write_kitti(path, positions, rotations):
    with open(path, "w") as out:
        for p, r in zip(positions, rotations):
            m = np.hstack([r, np.reshape(p, (3, 1))])
            out.write(" ".join(repr(float(v)) for v in m.flatten()) + "\n")


def evo_figures(ref, est, align, align_first, delta, unit):
    if hasattr(ref, "timestamps"):
        ref, est = sync.associate_trajectories(ref, est, max_diff=0.01)
    est = copy.deepcopy(est)
    scale = 1.0
    if align != "none":
        _, _, s = est.align(ref, correct_scale=align == "sim3", n=align_first if align_first > 0 else -1)
        scale = float(s)
    ape = metrics.APE(PoseRelation.translation_part)
    ape.process_data((ref, est))
    rpe_unit = Unit.frames if unit == "frames" else Unit.meters
    rpe_t = metrics.RPE(PoseRelation.translation_part, delta, rpe_unit, all_pairs=False)
    rpe_t.process_data((ref, est))
    rpe_r = metrics.RPE(PoseRelation.rotation_angle_deg, delta, rpe_unit, all_pairs=False)
    rpe_r.process_data((ref, est))
    stats = lambda m: {k: float(m.get_statistic(metrics.StatisticsType(k))) for k in STATISTICS}
    return {"matched": ref.num_poses, "scale": scale, "ate": stats(ape), "trans": stats(rpe_t), "rot_deg": stats(rpe_r),
            "pairs": len(rpe_t.error)}


def devkit_relative_error(gt, est, lengths, step=10):
    """t_rel (%) and r_rel (deg/100 m) by the KITTI devkit's rules, restated in NumPy (evo has none):
    segments start every `step` frames and end at the first frame whose ground-truth path length
    exceeds the start's by the window length; errors are divided by the window length."""
    distance = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(gt[:, :3, 3], axis=0), axis=1))])
    t_errors, r_errors = [], []
    for first in range(0, len(gt), step):
        for length in lengths:
            beyond = np.nonzero(distance > distance[first] + length)[0]
            if beyond.size == 0:
                continue
            last = beyond[0]
            gt_motion = np.linalg.inv(gt[first]) @ gt[last]
            est_motion = np.linalg.inv(est[first]) @ est[last]
            error = np.linalg.inv(est_motion) @ gt_motion
            angle = np.arccos(np.clip((np.trace(error[:3, :3]) - 1) / 2, -1, 1))
            t_errors.append(np.linalg.norm(error[:3, 3]) / length)
            r_errors.append(angle / length)
    return 100 * np.mean(t_errors), 100 * np.degrees(np.mean(r_errors))


def orbgpu_figures(tool, gt, est, align, align_first, delta, unit, json_path):
    command = [tool, str(gt), str(est), "--align", align, "--align-first", str(align_first),
               "--rpe-delta", repr(delta), "--rpe-unit", unit, "--json", str(json_path)]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed ({result.returncode}):\n{result.stdout}{result.stderr}")
    e = json.loads(Path(json_path).read_text())["estimates"][0]
    return {"matched": e["matched"], "scale": e["scale"], "ate": e["ate"], "trans": e["rpe"]["trans"],
            "rot_deg": e["rpe"]["rot_deg"], "pairs": e["rpe"]["trans"]["count"], "kitti": e["kitti"]}


def compare(name, ours, theirs):
    """Returns the failures; prints the worst relative difference of the case."""
    failures, worst = [], 0.0
    for key in ("matched", "pairs"):
        if ours[key] != theirs[key]:
            failures.append(f"{name}: {key} {ours[key]} != evo {theirs[key]}")
    figures = [("scale", ours["scale"], theirs["scale"])]
    for group in ("ate", "trans", "rot_deg"):
        figures += [(f"{group}.{k}", ours[group][k], theirs[group][k]) for k in STATISTICS]
    for label, a, b in figures:
        difference = abs(a - b)
        relative = difference / abs(b) if b != 0 else (0.0 if a == 0 else float("inf"))
        worst = max(worst, relative if b != 0 else difference)
        if difference > ABSOLUTE_FLOOR and relative > RELATIVE_TOLERANCE:
            failures.append(f"{name}: {label} {a!r} != evo {b!r} (relative {relative:.3g})")
    print(f"{name}: matched {ours['matched']}, ATE rmse {ours['ate']['rmse']:.6f} m, worst relative difference {worst:.2e}")
    return failures


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    tool, work = sys.argv[1], Path(sys.argv[2])
    work.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(20261215)

    # Timed: 40 s of ground truth at 200 Hz; the estimate every 10th pose (20 Hz), timestamps
    # jittered by up to 4 ms, plus poses before the ground truth starts (unmatched).
    t, positions, rotations = ground_truth_poses(8000, 200.0)
    start_ns = 1403636579763555584
    stamps_ns = start_ns + np.round(t * 1e9).astype(np.int64)
    write_euroc(work / "gt.csv", stamps_ns, positions, rotations)
    write_tum(work / "gt.txt", stamps_ns / 1e9, positions, rotations)
    picked = np.arange(0, 8000, 10)
    est_stamps = stamps_ns[picked] / 1e9 + rng.uniform(-0.004, 0.004, picked.size)
    est_stamps = np.concatenate([est_stamps[0] - np.arange(5, 0, -1) * 0.05, est_stamps])
    est_positions, est_rotations = perturbed(positions[picked], [rotations[i] for i in picked], rng, 0.8,
                                             rotation(0.3, -0.2, 1.1), np.array([2.0, -1.0, 0.5]))
    est_positions = np.concatenate([np.repeat(est_positions[:1], 5, axis=0), est_positions])
    est_rotations = [est_rotations[0]] * 5 + est_rotations
    write_tum(work / "est.txt", est_stamps, est_positions, est_rotations)

    # KITTI: 600 frames, index-paired.
    _, k_positions, k_rotations = ground_truth_poses(600, 10.0)
    write_kitti(work / "kitti_gt.txt", k_positions, k_rotations)
    ke_positions, ke_rotations = perturbed(k_positions, k_rotations, rng, 1.05, rotation(0, 0, 0.2), np.zeros(3))
    write_kitti(work / "kitti_est.txt", ke_positions, ke_rotations)

    cases = [  # (name, gt file, evo reader of it, estimate, evo reader, align, align_first, delta, unit)
        ("euroc-gt se3 frames 1", "gt.csv", "euroc", "est.txt", "tum", "se3", 0, 1, "frames"),
        ("euroc-gt sim3 frames 10", "gt.csv", "euroc", "est.txt", "tum", "sim3", 0, 10, "frames"),
        ("euroc-gt none frames 1", "gt.csv", "euroc", "est.txt", "tum", "none", 0, 1, "frames"),
        ("tum-gt sim3 metres 2", "gt.txt", "tum", "est.txt", "tum", "sim3", 0, 2.0, "m"),
        ("tum-gt se3 first 100 metres 0.5", "gt.txt", "tum", "est.txt", "tum", "se3", 100, 0.5, "m"),
        ("kitti se3 frames 1", "kitti_gt.txt", "kitti", "kitti_est.txt", "kitti", "se3", 0, 1, "frames"),
        ("kitti sim3 frames 5", "kitti_gt.txt", "kitti", "kitti_est.txt", "kitti", "sim3", 0, 5, "frames"),
    ]
    readers = {"euroc": file_interface.read_euroc_csv_trajectory, "tum": file_interface.read_tum_trajectory_file,
               "kitti": file_interface.read_kitti_poses_file}
    failures = []
    for i, (name, gt, gt_reader, est, est_reader, align, first, delta, unit) in enumerate(cases):
        ours = orbgpu_figures(tool, work / gt, work / est, align, first, delta, unit, work / f"case{i}.json")
        theirs = evo_figures(readers[gt_reader](work / gt), readers[est_reader](work / est), align, first, delta, unit)
        failures += compare(name, ours, theirs)
    # KITTI relative error with windows scaled to this 70 m path (--kitti-windows 5:40), no alignment
    # (as the devkit). arccos loses digits for tiny angles, so r_rel is held to 1e-6 absolute.
    command = [tool, str(work / "kitti_gt.txt"), str(work / "kitti_est.txt"), "--align", "none",
               "--kitti-windows", "5:40", "--json", str(work / "kitti.json")]
    subprocess.run(command, check=True, capture_output=True)
    kitti = json.loads((work / "kitti.json").read_text())["estimates"][0]["kitti"]
    load = lambda name: np.array([np.vstack([np.reshape(row, (3, 4)), [0, 0, 0, 1]])
                                  for row in np.loadtxt(work / name)])
    t_rel, r_rel = devkit_relative_error(load("kitti_gt.txt"), load("kitti_est.txt"), range(5, 45, 5))
    print(f"kitti devkit rules: t_rel {kitti['t_rel']:.6f} % (NumPy {t_rel:.6f}), "
          f"r_rel {kitti['r_rel']:.6f} deg/100m (NumPy {r_rel:.6f})")
    if abs(kitti["t_rel"] - t_rel) > RELATIVE_TOLERANCE * abs(t_rel):
        failures.append(f"kitti t_rel {kitti['t_rel']!r} != {t_rel!r}")
    if abs(kitti["r_rel"] - r_rel) > 1e-6:
        failures.append(f"kitti r_rel {kitti['r_rel']!r} != {r_rel!r}")

    for failure in failures:
        print("MISMATCH", failure)
    print("all figures agree with evo" if not failures else f"{len(failures)} figures differ from evo")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
