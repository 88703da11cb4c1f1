"""orbgpu: ORB-SLAM3's ORB feature extraction, bit for bit, from Python.

    import orbgpu
    kps, desc = orbgpu.Extractor(nfeatures=1200, backend="reference").extract(gray)

``kps`` is a structured NumPy array (:data:`KEYPOINT_DTYPE`: x y size angle response octave)
in ORB-SLAM3's output order and ``desc`` an (n, 32) uint8 array. See docs/api.md.
"""
import os
import tempfile

from ._orbgpu import (  # noqa: F401  (the public API)
    KEYPOINT_DTYPE,
    Extractor,
    FrameAgreement,
    OctaveAgreement,
    StereoCalibration,
    StereoFeatures,
    compare_features,
    cuda_available,
    format_dump,
    load_gray_image,
    match_stereo,
    read_dump,
    scale_tables,
    write_dump,
)
from . import _orbgpu

__version__ = "0.1.0"


def parse_settings(settings):
    """The ``ORBextractor.*`` values of an ORB-SLAM3 settings file as a dict of Extractor
    keyword arguments: ``orbgpu.Extractor(**orbgpu.parse_settings("EuRoC.yaml"))``.

    ``settings`` is a path, or the YAML text itself (anything starting with ``%YAML``).
    Keys the file lacks keep the Extractor defaults. Raises ValueError for out-of-range values
    and RuntimeError when the file cannot be read or parsed.
    """
    if isinstance(settings, str) and settings.lstrip().startswith("%YAML"):
        fd, path = tempfile.mkstemp(suffix=".yaml")
        try:
            with os.fdopen(fd, "w") as f:
                f.write(settings)
            return _orbgpu._load_settings(path)
        finally:
            os.unlink(path)
    return _orbgpu._load_settings(os.fspath(settings))


def to_cv_keypoints(keypoints):
    """The keypoints as a list of ``cv2.KeyPoint`` (needs opencv-python), e.g. for
    ``cv2.drawKeypoints``. Fields keep their float32 values; class_id is -1 as in ORB-SLAM3."""
    try:
        import cv2
    except ImportError as e:
        raise ImportError("orbgpu.to_cv_keypoints needs OpenCV's Python package "
                          "(pip install opencv-python-headless)") from e
    return [cv2.KeyPoint(float(k["x"]), float(k["y"]), float(k["size"]), float(k["angle"]),
                         float(k["response"]), int(k["octave"]), -1) for k in keypoints]


__all__ = [
    "KEYPOINT_DTYPE", "Extractor", "FrameAgreement", "OctaveAgreement", "StereoCalibration",
    "StereoFeatures", "compare_features", "cuda_available", "format_dump", "load_gray_image",
    "match_stereo", "parse_settings", "read_dump",
    "scale_tables", "to_cv_keypoints", "write_dump",
]
