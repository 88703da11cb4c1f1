"""orbgpu-evaluate: suite files, resuming, the report against orbgpu-eval, the --quick suite.

Usage: test_evaluate.py CASE BIN_DIR WORK_DIR (CASE: suite_parsing, kitti_ground_truth, kitti_target,
stage_samples, resume, report_matches_eval, jobs, quick, python_choice). BIN_DIR holds orbgpu-evaluate and the tools it drives; its modules are
imported from BIN_DIR/../share/orbgpu/evaluate."""

import json
import math
import os
import shutil
import subprocess
import sys
import unittest

CASE, BIN_DIR, WORK_DIR = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
SHARE = os.path.join(os.path.dirname(BIN_DIR), "share", "orbgpu", "evaluate")
sys.path.insert(0, SHARE)

from orbgpu_evaluate import figures, interpreter, report, results  # noqa: E402
from orbgpu_evaluate.runs import _kitti_ground_truth  # noqa: E402
from orbgpu_evaluate.suite import DatasetSource, SuiteError, SynthSource, load_suite, parse_suite_text  # noqa: E402
from orbgpu_evaluate.tools import presets_from_help  # noqa: E402

EVALUATE = os.path.join(BIN_DIR, "orbgpu-evaluate")
EVAL = os.path.join(BIN_DIR, "orbgpu-eval")


def evaluate(*args):
    return subprocess.run([sys.executable, EVALUATE, *args], capture_output=True, text=True)


def fresh_dir(name):
    path = os.path.join(WORK_DIR, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


# A 1 s sequence keeps the runs to seconds; the second line exercises the absent and missing cases.
TINY_SUITE = """# tiny
tiny     stereo  reference,portable  grade=easy  windows=0.05:0.2  synth handheld 1 1 --threads 1
missing  stereo  reference  dataset /nonexistent/orbgpu/sequence
future   stereo  reference  synth no-such-preset 1 1
"""


class SuiteParsing(unittest.TestCase):
    def test_fields(self):
        suite = parse_suite_text(
            "# comment\n\nquick q stereo cuda,reference synth handheld 1 3\n"
            "a stereo-inertial reference grade=medium windows=10:80 synth drone 2 60.5 --noise 4 --no-blur\n"
            "b stereo cuda,portable dataset MH_01_easy  # trailing comment\n", "x.suite")
        self.assertEqual([e.name for e in suite.entries], ["q", "a", "b"])
        q, a, b = suite.entries
        self.assertTrue(q.quick)
        self.assertEqual(q.line, 3)
        self.assertEqual((a.mode, a.backends, a.grade, a.windows), ("stereo-inertial", ("reference",), "medium", (10.0, 80.0)))
        self.assertEqual(a.source, SynthSource("drone", 2, 60.5, ("--noise", "4", "--no-blur")))
        self.assertEqual(b.source, DatasetSource("MH_01_easy"))
        self.assertEqual(b.backends, ("cuda", "portable"))
        self.assertEqual([e.name for e in suite.quick_entries()], ["q"])
        self.assertEqual([e.name for e in suite.full_entries()], ["a", "b"])
        no_quick = parse_suite_text("a stereo reference synth handheld 1 3\nb stereo reference synth drone 1 3\n", "y")
        self.assertEqual([e.name for e in no_quick.quick_entries()], ["a"])

    def test_shipped_suites(self):
        counts = {}
        for name in ("synthetic-euroc", "synthetic-kitti", "euroc", "tumvi", "kitti"):
            suite = load_suite(name, os.path.join(SHARE, "suites"))
            counts[name] = len(suite.full_entries())
        self.assertEqual(counts, {"synthetic-euroc": 11, "synthetic-kitti": 3, "euroc": 11, "tumvi": 6, "kitti": 11})
        euroc = load_suite("synthetic-euroc", os.path.join(SHARE, "suites"))
        for entry in euroc.full_entries():
            self.assertTrue(60 <= entry.source.duration <= 120, entry.name)
            self.assertIn(entry.grade, ("easy", "medium", "difficult"))
        self.assertEqual({e.grade for e in euroc.full_entries()}, {"easy", "medium", "difficult"})

    def test_bad_lines_name_file_and_line(self):
        cases = {
            "a stereo reference\n": "expected NAME MODE BACKENDS",
            "a mono reference synth handheld 1 3\n": "unknown mode 'mono'",
            "a stereo gpu synth handheld 1 3\n": "unknown backend 'gpu'",
            "a stereo reference,reference synth handheld 1 3\n": "repeats a backend",
            "a stereo reference synth handheld x 3\n": "seed 'x'",
            "a stereo reference synth handheld 1 -3\n": "duration must be a positive",
            "a stereo reference synth handheld 1 nan\n": "duration must be a positive",
            "a stereo reference synth handheld 1\n": "needs PRESET SEED DURATION",
            "a stereo reference synth handheld 1 3 --out /tmp/x\n": "set by the suite itself",
            "a stereo reference video x.mp4\n": "unknown source 'video'",
            "a stereo reference dataset x y\n": "exactly one PATH",
            "a stereo reference grade=hard synth handheld 1 3\n": "unknown grade 'hard'",
            "a stereo reference windows=40:5 synth handheld 1 3\n": "MAX is smaller than MIN",
            "a stereo reference windows=5 synth handheld 1 3\n": "must be MIN:MAX",
            "a stereo reference colour=red synth handheld 1 3\n": "unknown option 'colour'",
            "a stereo reference grade=easy\n": "no source",
            "a/b stereo reference synth handheld 1 3\n": "name 'a/b'",
            "a stereo reference 'synth handheld 1 3\n": "cannot split",
        }
        for text, expected in cases.items():
            with self.subTest(text=text):
                with self.assertRaises(SuiteError) as caught:
                    parse_suite_text("# header\n" + text, "bad.suite")
                self.assertIn("bad.suite:2: ", str(caught.exception))
                self.assertIn(expected, str(caught.exception))
        with self.assertRaises(SuiteError) as caught:
            parse_suite_text("a stereo reference synth handheld 1 3\n\na stereo reference synth drone 1 3\n", "dup.suite")
        self.assertIn("dup.suite:3: name 'a' is already used on line 1", str(caught.exception))
        with self.assertRaises(SuiteError) as caught:
            parse_suite_text("# only comments\n\n", "empty.suite")
        self.assertIn("empty.suite: no sequences", str(caught.exception))

    def test_command_line_errors(self):
        work = fresh_dir("suite_parsing")
        bad = write(os.path.join(work, "bad.suite"), "a stereo reference synth handheld 1 3\nb stereo warp synth drone 1 3\n")
        result = evaluate(bad, "--out", os.path.join(work, "out"))
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"{bad}:2: unknown backend 'warp'", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(work, "out", "report.md")))
        result = evaluate(os.path.join(work, "nothing.suite"), "--out", os.path.join(work, "out"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("no such suite file", result.stderr)
        self.assertIn("synthetic-euroc", result.stderr)
        binary = write(os.path.join(work, "binary.suite"), "")
        with open(binary, "wb") as f:
            f.write(b"\xff\xfe\x00garbage")
        result = evaluate(binary, "--out", os.path.join(work, "out"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("cannot read", result.stderr)
        version = evaluate("--version")
        self.assertEqual(version.returncode, 0, version.stderr)
        self.assertRegex(version.stdout, r"^orbgpu-evaluate \d+\.\d+\.\d+ .*, driving .*orbgpu-slam\nCuda backend: ")
        blocker = write(os.path.join(work, "a-file"), "not a folder\n")
        result = evaluate("synthetic-euroc", "--out", blocker)
        self.assertEqual(result.returncode, 2)
        self.assertIn("cannot use it as the output folder", result.stderr)
        self.assertEqual(open(blocker, encoding="utf-8").read(), "not a folder\n")
        result = evaluate("synthetic-euroc", "--out", os.path.join(work, "out"), "--only", "room-easy-1,room-hard-9")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--only: room-hard-9 not among the sequences", result.stderr)
        for args in (["--runs", "0"], ["--backends", "reference,opencl"], ["--backends", "reference,reference"]):
            result = evaluate("synthetic-euroc", "--out", os.path.join(work, "out"), *args)
            self.assertEqual(result.returncode, 2, args)

    def test_presets_from_help(self):
        old = ("  --preset TEXT=handheld      Trajectory: handheld (slow), drone (fast), loop (returns to its start)\n"
               "  --width INT=752             Image width in pixels\n")
        self.assertEqual(presets_from_help(old), {"handheld", "drone", "loop"})
        checked = "  --preset TEXT:{handheld,drone,loop,driving} [handheld]\n                              Trajectory\n"
        self.assertEqual(presets_from_help(checked), {"handheld", "drone", "loop", "driving"})
        wrapped = ("  --preset TEXT [handheld]    Scene and motion: handheld (room, slow), drone (room, fast), loop (room,\n"
                   "                              returns to its start), corridor (a 62 m ring corridor, back at the\n"
                   "                              start every 50 s), driving\n"
                   "                              (a street at 6-14 m/s, KITTI-like stereo)\n"
                   "  --width INT                 Image width in pixels (default 752; driving: 1241)\n")
        self.assertEqual(presets_from_help(wrapped), {"handheld", "drone", "loop", "corridor", "driving"})
        self.assertEqual(presets_from_help("  --width INT=752\n"), set())


class KittiGroundTruth(unittest.TestCase):
    def test_poses_become_tum_with_times(self):
        root = fresh_dir("kitti_ground_truth")
        sequence = os.path.join(root, "dataset", "sequences", "07")
        os.makedirs(sequence)
        os.makedirs(os.path.join(root, "dataset", "poses"))
        write(os.path.join(sequence, "times.txt"), "0.000000e+00\n1.036203e-01\n")
        # Identity, then 90 degrees about the camera's y axis and a translation.
        write(os.path.join(root, "dataset", "poses", "07.txt"),
              "1 0 0 0 0 1 0 0 0 0 1 0\n0 0 1 1.5 0 1 0 -2 -1 0 0 3.25\n")
        out = _kitti_ground_truth(sequence, os.path.join(root, "gt.tum"))
        rows = [line.split() for line in open(out, encoding="utf-8") if not line.startswith("#")]
        self.assertEqual(rows[0], ["0.000000e+00", "0.0", "0.0", "0.0", "0.0", "0.0", "0.0", "1.0"])
        self.assertEqual(rows[1][:4], ["1.036203e-01", "1.5", "-2.0", "3.25"])
        half = math.sqrt(0.5)
        for got, expected in zip(map(float, rows[1][4:]), (0.0, half, 0.0, half)):
            self.assertAlmostEqual(got, expected, places=12)
        write(os.path.join(root, "dataset", "poses", "07.txt"), "1 0 0 0 0 1 0 0 0 0 1 0\n")
        from orbgpu_evaluate.runs import SequenceUnavailable
        with self.assertRaises(SequenceUnavailable) as caught:
            _kitti_ground_truth(sequence, os.path.join(root, "gt2.tum"))
        self.assertIn("1 poses", str(caught.exception))


class KittiTarget(unittest.TestCase):
    def test_t_rel_target_on_kittis_windows_only(self):
        def summary(median, sequential):
            return {"median": {"t_rel": median}, "sequential": None if sequential == "none" else {"t_rel": sequential}}
        self.assertTrue(report.kitti_target_met((100.0, 800.0), summary(0.6, 0.9)))
        self.assertFalse(report.kitti_target_met((100.0, 800.0), summary(0.6, 1.0)))
        self.assertFalse(report.kitti_target_met((100.0, 800.0), summary(1.2, 0.5)))
        self.assertFalse(report.kitti_target_met((100.0, 800.0), summary(None, 0.5)))  # shorter than 100 m
        self.assertTrue(report.kitti_target_met([100, 800], summary(0.5, "none")))
        self.assertIsNone(report.kitti_target_met((5.0, 40.0), summary(0.5, 0.5)))


class StageSamples(unittest.TestCase):
    def test_loop_stages_pair_events_with_processed_frames(self):
        """A loop event names SlamSystem's frame number, which counts processed frames only: with a
        skipped frame before it, the event belongs to the next stats.json index."""
        def frame(index, keyframe, closing, left=1.0):
            return {"index": index, "state": "ok", "keyframe": keyframe, "features_ms": 5.0, "left_extraction_ms": left,
                    "right_extraction_ms": 1.5, "stereo_matching_ms": 0.5, "tracking_ms": 2.0,
                    "local_mapping_ms": 3.0 if keyframe else 0.0, "loop_closing_ms": closing}
        frames = [frame(0, True, 0.5), {"index": 1, "state": "skipped", "reason": "unreadable"},
                  frame(2, False, 0.0, left=None), frame(3, True, 40.0), frame(4, True, 9.0)]
        loops = [{"frame": 2, "ms": 30.0, "accepted": False}, {"frame": 2, "ms": 6.0, "accepted": True},
                 {"frame": 3, "ms": 7.0, "accepted": False}]
        folder = fresh_dir("stage_samples")
        write(os.path.join(folder, "stats.json"),
              json.dumps({"frames": frames, "loops": loops, "summary": {"loop_closing": True}}))
        samples = results.stage_samples(folder)
        self.assertEqual(samples["features"], [5.0] * 4)
        self.assertEqual(samples["extraction_left"], [1.0, 1.0, 1.0])  # null: not timed
        self.assertEqual(samples["local_mapping"], [3.0] * 3)
        self.assertEqual(samples["loop_closing"], [0.5, 40.0, 9.0])
        self.assertEqual(samples["loop_detection"], [0.5, 40.0 - 36.0, 9.0 - 7.0])
        self.assertEqual(samples["loop_verification"], [30.0, 7.0])
        self.assertEqual(samples["loop_correction"], [6.0])
        write(os.path.join(folder, "stats.json"),
              json.dumps({"frames": frames, "loops": [], "summary": {"loop_closing": False}}))
        self.assertEqual(results.stage_samples(folder)["loop_closing"], [])


class Resume(unittest.TestCase):
    def test_finished_runs_are_not_redone(self):
        work = fresh_dir("resume")
        suite = write(os.path.join(work, "tiny.suite"), TINY_SUITE)
        out = os.path.join(work, "out")
        first = evaluate(suite, "--out", out, "--runs", "1", "--backends", "reference", "--no-figures")
        self.assertEqual(first.returncode, 0, first.stdout + first.stderr)
        self.assertIn("tiny: generating", first.stdout)
        self.assertEqual(first.stdout.count("frames tracked"), 2, first.stdout)
        trajectory = os.path.join(out, "runs", "tiny", "reference", "threaded-1", "CameraTrajectory.txt")
        stamp = os.stat(trajectory).st_mtime_ns
        report = json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))
        statuses = {s["name"]: s["status"] for s in report["sequences"]}
        self.assertEqual(statuses, {"tiny": "ok", "missing": "absent", "future": "preset not available"})

        second = evaluate(suite, "--out", out, "--runs", "1", "--backends", "reference", "--no-figures")
        self.assertEqual(second.returncode, 0, second.stdout + second.stderr)
        self.assertIn("tiny: sequence already generated", second.stdout)
        self.assertEqual(second.stdout.count("finished earlier, kept"), 2, second.stdout)
        self.assertNotIn("frames tracked", second.stdout)
        self.assertEqual(os.stat(trajectory).st_mtime_ns, stamp)
        self.assertEqual(json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))["sequences"],
                         report["sequences"])

        # A run interrupted before it finished (no mark) is redone, and only that one; more runs add to the kept ones.
        os.remove(os.path.join(out, "runs", "tiny", "reference", "sequential", "finished.json"))
        third = evaluate(suite, "--out", out, "--runs", "2", "--backends", "reference", "--no-figures")
        self.assertEqual(third.returncode, 0, third.stdout + third.stderr)
        self.assertIn("reference threaded-1: finished earlier, kept", third.stdout)
        self.assertRegex(third.stdout, r"reference threaded-2: \d+/\d+ frames tracked")
        self.assertRegex(third.stdout, r"reference sequential: \d+/\d+ frames tracked")
        self.assertEqual(os.stat(trajectory).st_mtime_ns, stamp)

        # Another backend list keeps the finished runs; another mode is another run.
        inertial = write(os.path.join(work, "inertial.suite"), TINY_SUITE.replace("tiny     stereo ", "tiny stereo-inertial "))
        fourth = evaluate(inertial, "--out", out, "--runs", "1", "--backends", "reference", "--no-figures")
        self.assertEqual(fourth.returncode, 0, fourth.stdout + fourth.stderr)
        self.assertRegex(fourth.stdout, r"reference threaded-1: \d+/\d+ frames tracked")
        self.assertNotEqual(os.stat(trajectory).st_mtime_ns, stamp)

        # A moved output folder keeps its runs.
        moved = os.path.join(work, "moved")
        shutil.move(out, moved)
        fifth = evaluate(inertial, "--out", moved, "--runs", "1", "--backends", "reference", "--no-figures")
        self.assertEqual(fifth.returncode, 0, fifth.stdout + fifth.stderr)
        self.assertEqual(fifth.stdout.count("finished earlier, kept"), 2, fifth.stdout)

    def test_changed_source_and_failed_runs(self):
        work = fresh_dir("resume_failures")
        suite = write(os.path.join(work, "tiny.suite"), TINY_SUITE.splitlines()[1] + "\n")
        out = os.path.join(work, "out")
        first = evaluate(suite, "--out", out, "--runs", "1", "--backends", "reference", "--no-figures")
        self.assertEqual(first.returncode, 0, first.stdout + first.stderr)
        # The cached sequence was rendered from another line: an error, nothing rendered over it.
        reseeded = write(os.path.join(work, "reseeded.suite"), TINY_SUITE.splitlines()[1].replace("handheld 1 1", "handheld 2 1") + "\n")
        second = evaluate(reseeded, "--out", out, "--runs", "1", "--backends", "reference", "--no-figures")
        self.assertEqual(second.returncode, 1)
        self.assertIn("was generated by 'orbgpu-synth --preset handheld --seed 1 --duration 1 --threads 1'", second.stdout)
        self.assertIn("the suite now says 'orbgpu-synth --preset handheld --seed 2", second.stdout)
        report = json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))
        self.assertEqual(report["sequences"][0]["status"], "failed")
        # A run orbgpu-slam fails on is reported as FAILED, the others are kept, the report is written.
        os.remove(os.path.join(out, "sequences", "tiny", "mav0", "cam1", "data.csv"))
        os.remove(os.path.join(out, "runs", "tiny", "reference", "sequential", "finished.json"))
        third = evaluate(suite, "--out", out, "--runs", "1", "--backends", "reference", "--no-figures")
        self.assertEqual(third.returncode, 1, third.stdout + third.stderr)
        self.assertIn("reference threaded-1: finished earlier, kept", third.stdout)
        self.assertIn("reference sequential: FAILED: orbgpu-slam exited with 2", third.stdout)
        self.assertIn("1 run(s) FAILED", third.stdout)
        report = json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))
        (item,) = report["sequences"]
        self.assertEqual(len(item["run_errors"]), 1)
        self.assertIsNone(item["backends"]["reference"]["sequential"])
        self.assertEqual(len(item["backends"]["reference"]["threaded_runs"]), 1)


class ReportMatchesEval(unittest.TestCase):
    def test_1_tables_recomputed_from_kept_trajectories(self):
        work = fresh_dir("report_matches_eval")
        suite = write(os.path.join(work, "tiny.suite"), TINY_SUITE.splitlines()[1] + "\n")
        out = os.path.join(work, "out")
        result = evaluate(suite, "--out", out, "--runs", "2")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        report = json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))
        markdown = open(os.path.join(out, "report.md"), encoding="utf-8").read()
        (sequence,) = report["sequences"]
        self.assertEqual(sorted(sequence["backends"]), ["portable", "reference"])
        folder = sequence["folder"]
        for backend, summary in sequence["backends"].items():
            runs = summary["threaded_runs"] + [summary["sequential"]]
            self.assertEqual(len(runs), 3)
            for run in runs:
                trajectory = os.path.join(run["folder"], "CameraTrajectory.txt")
                recomputed = {}
                for align in ("se3", "sim3"):
                    json_file = os.path.join(work, f"{backend}-{os.path.basename(run['folder'])}-{align}.json")
                    subprocess.run([EVAL, folder, trajectory, "--body-frame", "--align", align, "--kitti-windows",
                                    f"{sequence['windows'][0]:g}:{sequence['windows'][1]:g}",
                                    "--json", json_file], check=True, capture_output=True)
                    recomputed[align] = json.load(open(json_file, encoding="utf-8"))["estimates"][0]
                self.assertEqual(run["ate_se3"], recomputed["se3"]["ate"]["rmse"])
                self.assertEqual(run["ate_sim3"], recomputed["sim3"]["ate"]["rmse"])
                self.assertEqual(run["sim3_scale"], recomputed["sim3"]["scale"])
                self.assertEqual(run["rpe_trans"], recomputed["se3"]["rpe"]["trans"]["rmse"])
                self.assertEqual(run["rpe_rot_deg"], recomputed["se3"]["rpe"]["rot_deg"]["rmse"])
                self.assertEqual(run["t_rel"], recomputed["se3"]["kitti"]["t_rel"])
                self.assertEqual(run["r_rel"], recomputed["se3"]["kitti"]["r_rel"])
                self.assertIsNotNone(run["t_rel"])
                self.assertEqual(run["matched"], recomputed["se3"]["matched"])
                stats = json.load(open(os.path.join(run["folder"], "stats.json"), encoding="utf-8"))["summary"]
                self.assertEqual((run["tracked"], run["frames"], run["fps"]),
                                 (stats["tracked"], stats["frames"], stats["mean_fps"]))
            threaded = summary["threaded_runs"]
            self.assertEqual(summary["median"]["ate_se3"], (threaded[0]["ate_se3"] + threaded[1]["ate_se3"]) / 2)
            self.assertEqual(summary["median"]["fps"], (threaded[0]["fps"] + threaded[1]["fps"]) / 2)
            self.check_timing_table(sequence["name"], backend, summary, markdown)
            self.assertIn(f"| {sequence['name']} | easy | stereo | {backend} | 2 | ", markdown)
            self.assertIn(f"{summary['median']['ate_se3'] * 100:.3f}", markdown)
        gap = sequence["gap"]["portable"]
        reference, portable = sequence["backends"]["reference"], sequence["backends"]["portable"]
        self.assertEqual(gap["ate_se3_median_gap"], portable["median"]["ate_se3"] - reference["median"]["ate_se3"])
        identical = (open(os.path.join(portable["sequential"]["folder"], "CameraTrajectory.txt"), "rb").read() ==
                     open(os.path.join(reference["sequential"]["folder"], "CameraTrajectory.txt"), "rb").read())
        self.assertEqual(gap["sequential_identical"], identical)
        self.assertTrue(identical, "Reference and Portable --sequential trajectories differ")
        self.assertEqual(gap["sequential_ate_se3_gap"], 0.0)
        for path in sequence["figures"].values():
            self.assertTrue(os.path.getsize(path) > 0, path)
            self.assertIn(os.path.relpath(path, out), markdown)

    def check_timing_table(self, name, backend, summary, markdown):
        """The per-stage timing recomputed from the kept stats.json: per frame of the threaded runs, per
        keyframe of the sequential run; every stage with samples is a row of report.md."""
        expected = {stage: [] for stage in ("features", "extraction_left", "extraction_right", "stereo_matching",
                                            "tracking", "local_mapping", "loop_closing", "loop_detection")}
        parts = {"extraction_left": "left_extraction_ms", "extraction_right": "right_extraction_ms",
                 "stereo_matching": "stereo_matching_ms"}
        for run in summary["threaded_runs"]:
            frames = json.load(open(os.path.join(run["folder"], "stats.json"), encoding="utf-8"))["frames"]
            for f in frames:
                if f["state"] == "skipped":
                    continue
                expected["features"].append(f["features_ms"])
                expected["tracking"].append(f["tracking_ms"])
                for stage, key in parts.items():
                    expected[stage].append(f[key])
                self.assertLessEqual(sum(f[key] for key in parts.values()), f["features_ms"])
        stats = json.load(open(os.path.join(summary["sequential"]["folder"], "stats.json"), encoding="utf-8"))
        self.assertTrue(stats["summary"]["loop_closing"])
        self.assertEqual(stats["loops"], [], "the 1 s sequence has no loop to verify")
        for f in stats["frames"]:
            if f["keyframe"]:
                expected["local_mapping"].append(f["local_mapping_ms"])
                expected["loop_closing"].append(f["loop_closing_ms"])
                expected["loop_detection"].append(f["loop_closing_ms"])  # no candidate verified
        self.assertGreaterEqual(len(expected["loop_closing"]), 1)
        try:
            import numpy
        except ImportError:
            numpy = None  # the percentiles are then not recomputed
        for stage, values in expected.items():
            t = summary["timing_ms"][stage]
            self.assertIsNotNone(t, stage)
            self.assertEqual(t["count"], len(values), stage)
            self.assertEqual(t["max"], max(values), stage)
            self.assertAlmostEqual(t["mean"], sum(values) / len(values), places=9, msg=stage)
            for p in ((50, 90, 99) if numpy is not None else ()):
                self.assertAlmostEqual(t[f"p{p}"], float(numpy.percentile(values, p)), places=9, msg=stage)
            self.assertIn(f"| {name} | {backend} | {stage} | {len(values)} | {t['mean']:.2f} | {t['p50']:.2f} | "
                          f"{t['p90']:.2f} | {t['p99']:.2f} | {t['max']:.2f} |", markdown)
        for stage in ("loop_verification", "loop_correction"):
            self.assertIsNone(summary["timing_ms"][stage], stage)
            self.assertNotIn(f"| {name} | {backend} | {stage} |", markdown)

    def test_2_figure_errors_equal_eval(self):
        try:
            import numpy  # noqa: F401
        except ImportError:
            self.skipTest("numpy is not importable by this Python: the error-coloured figure is not drawn")
        out = os.path.join(WORK_DIR, "report_matches_eval", "out")
        if not os.path.isfile(os.path.join(out, "report.json")):
            self.skipTest("needs the run of test_1_tables_recomputed_from_kept_trajectories")
        from orbgpu_evaluate.runs import Sequence
        report = json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))
        (item,) = report["sequences"]
        sequence = Sequence(item["folder"], item["ground_truth"], item["body_frame"], tuple(item["windows"]), item["kind"])
        for run in item["backends"]["reference"]["threaded_runs"]:
            _, _, errors, _ = figures.aligned_errors(sequence, run["folder"])
            self.assertEqual(len(errors), run["matched"])
            rmse = float(numpy.sqrt(numpy.mean(errors ** 2)))
            self.assertAlmostEqual(rmse, run["ate_se3"], delta=1e-9 * max(1.0, run["ate_se3"]))


class Jobs(unittest.TestCase):
    """--jobs: the --sequential runs share the cores, the threaded runs run alone, and nothing the
    sequential runs compute depends on it."""

    def test_parallel_work_computes_the_same(self):
        work = fresh_dir("jobs")
        line = TINY_SUITE.splitlines()[1]
        suite = write(os.path.join(work, "two.suite"),
                      line.replace("tiny ", "one  ") + "\n" + line.replace("tiny ", "two  ").replace("handheld 1 1", "loop 2 1") + "\n")
        outputs = {}
        for jobs in ("1", "2"):
            out = os.path.join(work, f"jobs-{jobs}")
            if jobs == "2":  # the same rendered sequences (a moved cache is reused), to save the time
                shutil.copytree(os.path.join(outputs["1"][0], "sequences"), os.path.join(out, "sequences"))
            result = evaluate(suite, "--out", out, "--runs", "1", "--backends", "reference", "--jobs", jobs,
                              "--no-figures")
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertEqual(result.stdout.count("frames tracked"), 4, result.stdout)
            outputs[jobs] = (out, json.load(open(os.path.join(out, "report.json"), encoding="utf-8")))
        (out1, report1), (out2, report2) = outputs["1"], outputs["2"]
        self.assertEqual([s["name"] for s in report2["sequences"]], ["one", "two"])
        for name in ("one", "two"):
            trajectories = [open(os.path.join(out, "runs", name, "reference", "sequential", "CameraTrajectory.txt"),
                                 "rb").read() for out in (out1, out2)]
            self.assertEqual(trajectories[0], trajectories[1], name)
        for s1, s2 in zip(report1["sequences"], report2["sequences"]):
            sequential1, sequential2 = (s["backends"]["reference"]["sequential"] for s in (s1, s2))
            for key in ("ate_se3", "ate_sim3", "rpe_trans", "t_rel", "tracked"):
                self.assertEqual(sequential1[key], sequential2[key], key)
        # The two sequential runs ran side by side; no threaded run shared the machine with another run of ours.
        intervals = []
        for name in ("one", "two"):
            for label in ("threaded-1", "sequential"):
                mark = json.load(open(os.path.join(out2, "runs", name, "reference", label, "finished.json"), encoding="utf-8"))
                intervals.append((f"{name} {label}", mark["started_at"], mark["ended_at"]))
        for run, start, end in intervals:
            if "threaded" not in run:
                continue
            for other, other_start, other_end in intervals:
                if other != run:
                    self.assertTrue(other_end <= start or other_start >= end, f"{run} overlapped {other}")
        (_, one_start, one_end), (_, two_start, two_end) = [i for i in intervals if "sequential" in i[0]]
        self.assertLess(max(one_start, two_start), min(one_end, two_end), "the sequential runs did not overlap")

    def test_bad_jobs(self):
        out = os.path.join(fresh_dir("jobs_bad"), "out")
        result = evaluate("synthetic-euroc", "--quick", "--out", out, "--jobs", "0")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--jobs must be at least 1", result.stderr)
        self.assertFalse(os.path.exists(out))


class Quick(unittest.TestCase):
    def test_quick_suite_end_to_end(self):
        out = fresh_dir("quick")
        result = evaluate("synthetic-euroc", "--quick", "--out", out)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        report = json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))
        self.assertTrue(report["suite"]["quick"])
        self.assertEqual([s["name"] for s in report["sequences"]], ["smoke"])
        (smoke,) = report["sequences"]
        self.assertEqual(smoke["status"], "ok")
        self.assertIn("reference", smoke["backends"])
        self.assertIn("portable", smoke["backends"])
        for summary in smoke["backends"].values():
            self.assertEqual(len(summary["threaded_runs"]), 1)
            self.assertEqual(summary["median"]["tracked"], summary["threaded_runs"][0]["frames"])
            self.assertLess(summary["median"]["ate_se3"], 0.05)
            self.assertIsNotNone(summary["median"]["t_rel"])
        self.assertTrue(smoke["gap"]["portable"]["sequential_identical"])
        markdown = open(os.path.join(out, "report.md"), encoding="utf-8").read()
        for heading in ("## Sequences", "## Backend gap", "## Relative error across datasets", "## Per-stage timing",
                        "## Figures"):
            self.assertIn(heading, markdown)
        self.assertTrue(os.path.isfile(os.path.join(out, "figures", "smoke", "ate_over_time.png")))


class PythonChoice(unittest.TestCase):
    """Which Python runs orbgpu-evaluate (the figures need numpy and matplotlib there) and what it says."""

    def setUp(self):
        self.work = fresh_dir("python_choice")
        self.fake = write(os.path.join(self.work, "fake-python"), "#!/bin/sh\n")
        os.chmod(self.fake, 0o755)
        self.plain = write(os.path.join(self.work, "not-executable"), "")

    def test_order_of_choice(self):
        env = interpreter.ENV_VARIABLE
        choose = interpreter.choose_python
        self.assertEqual(choose({env: self.fake}, "/recorded/python", "/current"), (self.fake, f"${env}"))
        self.assertEqual(choose({}, self.fake, "/current"),
                         (self.fake, "the project's Python environment, recorded by the build"))
        python, reason = choose({}, os.path.join(self.work, "gone", "python"), "/current")
        self.assertEqual(python, "/current")
        self.assertIn("the recorded project environment " + os.path.join(self.work, "gone", "python") + " is missing",
                      reason)
        self.assertEqual(choose({}, None, "/current"), ("/current", "the Python running orbgpu-evaluate"))
        self.assertEqual(choose({env: ""}, None, "/current")[0], "/current")
        self.assertEqual(choose({env: "sh"}, None, "/current")[0], shutil.which("sh"))
        for bad in (self.plain, os.path.join(self.work, "nothing"), self.work):
            with self.assertRaisesRegex(interpreter.InterpreterError, "not an executable file"):
                choose({env: bad}, self.fake, "/current")

    def test_record(self):
        self.assertIsNone(interpreter.recorded_python(self.work))
        write(os.path.join(self.work, interpreter.RECORD_FILE), "")
        self.assertIsNone(interpreter.recorded_python(self.work))
        write(os.path.join(self.work, interpreter.RECORD_FILE), "/env/bin/python\n")
        self.assertEqual(interpreter.recorded_python(self.work), "/env/bin/python")

    def test_message(self):
        self.assertEqual(interpreter.missing_figure_modules(lambda name: None), ["numpy", "matplotlib"])
        self.assertEqual(interpreter.missing_figure_modules(lambda name: None if name == "matplotlib" else object()),
                         ["matplotlib"])
        skipped = interpreter.startup_message("/usr/bin/python3", "why", ["numpy", "matplotlib"], True)
        self.assertTrue(skipped.startswith("python /usr/bin/python3 (why): no numpy, no matplotlib, so the "
                                           "error-coloured top views are skipped"), skipped)
        self.assertIn("scripts/python-env.sh DIR", skipped)
        self.assertIn(f"{interpreter.ENV_VARIABLE}=DIR/bin/python", skipped)
        drawn = interpreter.startup_message("/env/bin/python", "why", [], True)
        self.assertEqual(drawn, "python /env/bin/python (why): numpy and matplotlib found, the error-coloured top "
                                "views are drawn")
        self.assertEqual(interpreter.startup_message("/p", "why", ["numpy"], False), "python /p (why); figures off "
                                                                                     "(--no-figures)")

    def test_the_program_runs_under_the_chosen_python(self):
        missing_suite = os.path.join(self.work, "nothing.suite")
        out = os.path.join(self.work, "out")
        # Without a choice: the build's record where it names an interpreter, else this one.
        recorded = interpreter.recorded_python(SHARE)
        expected = recorded if recorded and os.access(recorded, os.X_OK) else sys.executable
        env = {k: v for k, v in os.environ.items() if k != interpreter.ENV_VARIABLE}
        result = subprocess.run([sys.executable, EVALUATE, missing_suite, "--out", out], capture_output=True,
                                text=True, env=env)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertTrue(result.stdout.startswith(f"orbgpu-evaluate: python {expected} ("), result.stdout)
        result = subprocess.run([sys.executable, EVALUATE, missing_suite, "--out", out], capture_output=True,
                                text=True, env={**env, interpreter.ENV_VARIABLE: self.plain})
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"${interpreter.ENV_VARIABLE}={self.plain}: not an executable file", result.stderr)
        self.assertEqual(result.stdout, "")
        # A bare environment (no numpy, no matplotlib): re-executed there, it says the figures are skipped.
        bare = os.path.join(self.work, "bare")
        made = subprocess.run([sys.executable, "-m", "venv", "--without-pip", bare], capture_output=True, text=True)
        if made.returncode != 0:
            self.skipTest(f"python -m venv failed: {made.stderr.strip()}")
        bare_python = os.path.join(bare, "bin", "python")
        result = subprocess.run([sys.executable, EVALUATE, missing_suite, "--out", out], capture_output=True,
                                text=True, env={**env, interpreter.ENV_VARIABLE: bare_python})
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertTrue(result.stdout.startswith(
            f"orbgpu-evaluate: python {bare_python} (${interpreter.ENV_VARIABLE}): no numpy, no matplotlib, so the "
            "error-coloured top views are skipped"), result.stdout)
        self.assertIn("no such suite file", result.stderr)


if __name__ == "__main__":
    classes = {"suite_parsing": SuiteParsing, "kitti_ground_truth": KittiGroundTruth, "kitti_target": KittiTarget,
               "stage_samples": StageSamples,
               "resume": Resume,
               "report_matches_eval": ReportMatchesEval, "jobs": Jobs, "quick": Quick, "python_choice": PythonChoice}
    os.makedirs(WORK_DIR, exist_ok=True)
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(classes[CASE])
    outcome = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if outcome.wasSuccessful() else 1)
