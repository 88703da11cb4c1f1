"""Extraction through the bindings: the call shape, results against the C++ tool's dumps and
ORB-SLAM3's golden dumps (byte for byte), lapping, strides, pyramids and threads."""
import os
import subprocess
import sys
import threading
import time
import types

import numpy as np
import pytest

import orbgpu
from conftest import block_image, textured_image, write_pgm

FIELDS = ("x", "y", "size", "angle", "response", "octave")


def test_call_shape_and_types():
    image = block_image()
    kps, desc = orbgpu.Extractor(nfeatures=1200, scale_factor=1.2, nlevels=8, ini_fast=20,
                                 min_fast=7, backend="reference").extract(image, lapping=(0, 0))
    assert kps.dtype.names == FIELDS
    assert kps.dtype == orbgpu.KEYPOINT_DTYPE
    assert desc.dtype == np.uint8 and desc.shape == (len(kps), 32)
    # Spec test vector A (docs/algorithm.md 7): 1004 keypoints, all outside the lapping area.
    assert len(kps) == 1004
    assert np.bincount(kps["octave"]).tolist() == [54, 218, 182, 152, 128, 107, 89, 74]
    assert kps["size"][0] == 31.0


def _fnv1a(kps, desc):
    h = 0xCBF29CE484222325
    for k, d in zip(kps, desc):
        data = np.array([k["x"], k["y"], k["size"], k["angle"], k["response"]], "<f4").tobytes()
        data += np.array([k["octave"]], "<i4").tobytes() + d.tobytes()
        for byte in data:
            h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def test_spec_vector_hash_and_lapping():
    image = block_image(block=3)
    extractor = orbgpu.Extractor(nfeatures=1000)
    kps, desc = extractor.extract(image, lapping=(0, 1000))
    assert len(kps) == 1012 and extractor.mono_count == 0
    assert _fnv1a(kps, desc) == 0x48F03B2B17973234
    # The lapping area reverses the whole output: the first keypoint is the last of level 7.
    assert kps["octave"][0] == 7 and kps["octave"][-1] == 0


def _tool_dump(tool, image_path, dump_path, *flags):
    subprocess.run([str(tool), str(image_path), "--dump", str(dump_path), "--quiet", *flags],
                   check=True)
    return dump_path.read_text()


@pytest.mark.parametrize("backend", ["reference", "portable"])
def test_equals_tool_dump_byte_for_byte(tmp_path, extract_tool, backend):
    image = textured_image()
    write_pgm(tmp_path / "texture.pgm", image)
    expected = _tool_dump(extract_tool, tmp_path / "texture.pgm", tmp_path / "tool.tsv",
                          "--backend", backend, "--lapping", "0", "1000")
    extractor = orbgpu.Extractor(backend=backend)
    kps, desc = extractor.extract(image, lapping=(0, 1000))
    text = orbgpu.format_dump(kps, desc, (image.shape[1], image.shape[0]), extractor.mono_count)
    assert text == expected
    # The dump read back gives the very same arrays.
    dkps, ddesc, mono, size = orbgpu.read_dump(str(tmp_path / "tool.tsv"))
    assert dkps.tobytes() == kps.tobytes() and np.array_equal(ddesc, desc)
    assert mono == extractor.mono_count and size == (image.shape[1], image.shape[0])


@pytest.mark.parametrize("name", ["box", "left01", "chicky_512"])
def test_equals_orbslam3_golden(tmp_path, image_dir, golden_dir, name):
    path = next(p for p in (image_dir / f"{name}.{e}" for e in ("png", "jpg")) if p.exists())
    image = orbgpu.load_gray_image(str(path))
    extractor = orbgpu.Extractor(nfeatures=1200)
    kps, desc = extractor.extract(image, lapping=(0, 0))
    text = orbgpu.format_dump(kps, desc, (image.shape[1], image.shape[0]), extractor.mono_count)
    assert text == (golden_dir / "stereo" / f"{name}.tsv").read_text()
    tool = os.environ.get("ORBGPU_EXTRACT")
    if tool:  # and the C++ tool decodes the image file to the same result
        assert text == _tool_dump(tool, path, tmp_path / "tool.tsv", "--lapping", "0", "0")


def test_any_strides_give_the_same_result():
    base = textured_image(seed=5, width=700, height=500)
    extractor = orbgpu.Extractor(nfeatures=800)
    views = {
        "row stride > width": base[:, 30:-30],
        "every other pixel": base[::2, ::2],
        "transposed": base.T,
        "flipped": base[::-1, ::-1],
        "read-only": np.frombuffer(base.tobytes(), np.uint8).reshape(base.shape),
    }
    for what, view in views.items():
        kps, desc = extractor.extract(view)
        ckps, cdesc = extractor.extract(np.ascontiguousarray(view))
        assert kps.tobytes() == ckps.tobytes() and np.array_equal(desc, cdesc), what
        assert len(kps) > 0, what


def test_variant_settings_and_rounding():
    image = textured_image(seed=9)
    extractor = orbgpu.Extractor(nfeatures=500, scale_factor=1.5, nlevels=4, ini_fast=12,
                                 min_fast=5, rounding="fused")
    kps, _ = extractor.extract(image, lapping=(100, 400))
    assert set(np.unique(kps["octave"])) <= {0, 1, 2, 3}
    assert (extractor.nfeatures, extractor.nlevels, extractor.rounding) == (500, 4, "fused")
    inside = (kps["x"] >= 100) & (kps["x"] <= 400)
    assert not inside[: extractor.mono_count].any() and inside[extractor.mono_count:].all()


def test_pyramid_and_scale_tables():
    image = block_image()
    extractor = orbgpu.Extractor()
    extractor.extract(image)
    levels = extractor.pyramid()
    assert [lv.shape for lv in levels][:3] == [(480, 752), (400, 627), (333, 522)]
    assert np.array_equal(levels[0], image)
    tables = extractor.scale_tables()
    assert tables["features_per_level"].tolist() == [261, 217, 181, 151, 126, 105, 87, 72]
    assert tables["patch_sizes"].tolist() == [31, 37, 44, 53, 64, 77, 92, 111]
    assert tables["scale_factors"].view(np.uint32)[1] == 0x3F99999A
    assert orbgpu.scale_tables(nfeatures=1000)["features_per_level"].tolist() == [
        217, 181, 151, 126, 105, 87, 73, 60]


def test_stereo_pair_equals_two_extractions():
    left, right = textured_image(seed=1), textured_image(seed=2)
    extractor = orbgpu.Extractor()
    pair = extractor.extract_stereo(left, right)
    for side, image in ((pair.left, left), (pair.right, right)):
        kps, desc = orbgpu.Extractor().extract(image)
        assert side[0].tobytes() == kps.tobytes() and np.array_equal(side[1], desc)
    assert len(pair.u_right) == 0 and len(pair.depth) == 0  # no calibration, no matching


def test_the_gil_is_released_during_extraction():
    image = textured_image(seed=4, width=1920, height=1080)
    extractor = orbgpu.Extractor(nfeatures=4000)
    started = threading.Event()
    times = {}

    def work():
        started.set()
        times["start"] = time.perf_counter()
        extractor.extract(image)
        times["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    resumed = time.perf_counter()  # needs the GIL, which the worker holds unless it released it
    worker.join()
    duration = times["end"] - times["start"]
    # Released: this thread resumes at once, and the extraction runs on for nearly all of its
    # duration. Held: this thread resumes only near the end.
    assert times["end"] - resumed > 0.5 * duration, (duration, times["end"] - resumed)


def test_threads_share_one_extractor_safely():
    images = [textured_image(seed=s) for s in range(4)]
    extractor = orbgpu.Extractor()
    expected = [extractor.extract(im)[0].tobytes() for im in images]
    results = [None] * len(images)

    def work(i):
        results[i] = extractor.extract(images[i])[0].tobytes()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(images))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == expected


def test_cuda_backend_matches_reference():
    if not orbgpu.cuda_available():
        pytest.skip("no usable CUDA device (or orbgpu built without CUDA)")
    image = textured_image(seed=6)
    ref = orbgpu.Extractor(backend="reference").extract(image)
    cuda = orbgpu.Extractor(backend="cuda").extract(image)
    assert orbgpu.compare_features(ref, cuda).identical()


def test_cv2_keypoints():
    cv2 = pytest.importorskip("cv2")
    kps, _ = orbgpu.Extractor().extract(block_image())
    cv_kps = orbgpu.to_cv_keypoints(kps)
    assert len(cv_kps) == len(kps) and isinstance(cv_kps[0], cv2.KeyPoint)
    assert cv_kps[5].pt == (float(kps["x"][5]), float(kps["y"][5]))
    assert cv_kps[5].octave == kps["octave"][5] and cv_kps[5].class_id == -1


def test_cv2_keypoints_conversion_with_a_stand_in(monkeypatch):
    class KeyPoint:  # cv2.KeyPoint's positional constructor
        def __init__(self, x, y, size, angle, response, octave, class_id):
            self.pt, self.size, self.angle = (x, y), size, angle
            self.response, self.octave, self.class_id = response, octave, class_id

    monkeypatch.setitem(sys.modules, "cv2", types.SimpleNamespace(KeyPoint=KeyPoint))
    kps, _ = orbgpu.Extractor().extract(block_image())
    converted = orbgpu.to_cv_keypoints(kps)
    assert [(k.pt, k.size, k.angle, k.response, k.octave) for k in converted] == [
        ((float(k["x"]), float(k["y"])), float(k["size"]), float(k["angle"]),
         float(k["response"]), int(k["octave"])) for k in kps]
    monkeypatch.setitem(sys.modules, "cv2", None)  # not importable
    with pytest.raises(ImportError, match="opencv-python"):
        orbgpu.to_cv_keypoints(kps)
