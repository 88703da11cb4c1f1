"""Extractor.extract_stereo_timed: the features of extract_stereo and where the call's time went
(orbgpu.ExtractionTimes), as the C++ test tests/test_extraction_times.cpp checks them."""
import numpy as np
import pytest

import orbgpu
from conftest import textured_image

HOST_BACKENDS = ("reference", "portable")
CALIBRATION = orbgpu.StereoCalibration(435.2, 47.872)


def shifted_pair(seed):
    left = textured_image(seed=seed)
    return left, np.roll(left, -12, axis=1)  # a rectified pair with a 12-pixel disparity


def assert_same_pair(expected, got):
    for side in ("left", "right"):
        for a, b in zip(getattr(expected, side), getattr(got, side)):
            assert a.tobytes() == b.tobytes(), side
    assert (expected.left_mono_count, expected.right_mono_count) == (got.left_mono_count, got.right_mono_count)
    assert expected.u_right.tobytes() == got.u_right.tobytes()
    assert expected.depth.tobytes() == got.depth.tobytes()


@pytest.mark.parametrize("backend", HOST_BACKENDS)
def test_calibrated_pair_times_each_stage_and_keeps_the_features(backend):
    untimed, timed = orbgpu.Extractor(backend=backend), orbgpu.Extractor(backend=backend)
    for seed in (3, 8):
        left, right = shifted_pair(seed)
        expected = untimed.extract_stereo(left, right, CALIBRATION)
        pair, times = timed.extract_stereo_timed(left, right, CALIBRATION)
        assert len(expected.left[0]) > 100
        assert_same_pair(expected, pair)
        assert isinstance(times, orbgpu.ExtractionTimes)
        parts = (times.left_ms, times.right_ms, times.stereo_matching_ms)
        assert all(isinstance(part, float) and part > 0 for part in parts), repr(times)
        assert sum(parts) <= times.total_ms
        assert timed.mono_count == pair.left_mono_count
        for image in (0, 1):
            for a, b in zip(untimed.stereo_pyramid(image), timed.stereo_pyramid(image)):
                assert a.tobytes() == b.tobytes()


@pytest.mark.parametrize("backend", HOST_BACKENDS)
def test_pair_without_calibration_has_no_matching_time(backend):
    left, right = shifted_pair(5)
    lapping = (0, 0)
    expected = orbgpu.Extractor(backend=backend).extract_stereo(left, right, lapping, lapping)
    pair, times = orbgpu.Extractor(backend=backend).extract_stereo_timed(left, right, lapping, lapping)
    assert_same_pair(expected, pair)
    assert times.stereo_matching_ms is None
    assert times.left_ms > 0 and times.right_ms > 0
    assert times.left_ms + times.right_ms <= times.total_ms
    assert pair.u_right.size == 0 and pair.depth.size == 0


@pytest.mark.skipif(not orbgpu.cuda_available(), reason="no CUDA device (or a build without CUDA)")
def test_cuda_times_the_total_only():
    left, right = shifted_pair(3)
    pair, times = orbgpu.Extractor(backend="cuda").extract_stereo_timed(left, right, CALIBRATION)
    assert_same_pair(orbgpu.Extractor(backend="reference").extract_stereo(left, right, CALIBRATION), pair)
    assert times.total_ms > 0
    assert (times.left_ms, times.right_ms, times.stereo_matching_ms) == (None, None, None)


def test_times_are_read_only_and_shown():
    _, times = orbgpu.Extractor().extract_stereo_timed(*shifted_pair(4), CALIBRATION)
    with pytest.raises(AttributeError):
        times.total_ms = 0.0
    assert repr(times).startswith("orbgpu.ExtractionTimes(total_ms=")
    assert "stereo_matching_ms=" in repr(times)


def test_bad_timed_input_raises():
    extractor = orbgpu.Extractor()
    with pytest.raises(ValueError, match="equal sizes"):
        extractor.extract_stereo_timed(textured_image(width=640), textured_image(width=600), CALIBRATION)
    with pytest.raises(ValueError, match="uint8"):
        extractor.extract_stereo_timed(textured_image().astype(np.int16), textured_image())
