"""Shared fixtures of the orbgpu binding tests.

Environment (set by the CTest test python/tests/CMakeLists.txt; tests that need a missing one skip):
  ORBGPU_EXTRACT         the orbgpu-extract tool of the same source tree
  ORBGPU_TEST_IMAGE_DIR  the opencv-doc sample images the golden dumps were made from
  ORBGPU_GOLDEN_DIR      the unpacked golden dumps of ORB-SLAM3 (tests/data/golden.tar.xz)
  ORBGPU_GOLDEN_STEREO_DIR  its stereo-matching goldens (tests/data/golden-stereo.tar.xz)
"""
import os
import pathlib

import numpy as np
import pytest


def _env_path(name):
    value = os.environ.get(name)
    if not value or not pathlib.Path(value).exists():
        pytest.skip(f"{name} is not set to an existing path")
    return pathlib.Path(value)


@pytest.fixture
def extract_tool():
    return _env_path("ORBGPU_EXTRACT")


@pytest.fixture
def image_dir():
    return _env_path("ORBGPU_TEST_IMAGE_DIR")


@pytest.fixture
def golden_dir():
    return _env_path("ORBGPU_GOLDEN_DIR")


def block_image(block=8, width=752, height=480):
    """Test input A/B of docs/algorithm.md 7: blocks of hashed intensities."""
    x = np.arange(width, dtype=np.uint32) // block
    y = np.arange(height, dtype=np.uint32) // block
    with np.errstate(over="ignore"):
        h = (x[None, :] * np.uint32(2654435761)) ^ (y[:, None] * np.uint32(2246822519))
        h ^= h >> np.uint32(15)
        h *= np.uint32(2246822519)
        h ^= h >> np.uint32(13)
    return (h >> np.uint32(24)).astype(np.uint8)


def textured_image(seed=3, width=640, height=480):
    """A smooth random texture with corners at many scales."""
    rng = np.random.default_rng(seed)
    image = np.zeros((height, width))
    for cells in (8, 24, 80):
        coarse = rng.random((cells, cells * width // height))
        reps = (-(-height // coarse.shape[0]), -(-width // coarse.shape[1]))
        image += np.kron(coarse, np.ones(reps))[:height, :width]
    return (255 * image / image.max()).astype(np.uint8)


def write_pgm(path, image):
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (image.shape[1], image.shape[0]))
        f.write(np.ascontiguousarray(image).tobytes())
