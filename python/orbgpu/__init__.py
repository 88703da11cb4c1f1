"""orbgpu: ORB-SLAM3's ORB feature extraction, bit for bit, from Python.

    import orbgpu
    kps, desc = orbgpu.Extractor(nfeatures=1200, backend="reference").extract(gray)

``kps`` is a structured NumPy array (:data:`KEYPOINT_DTYPE`: x y size angle response octave)
in ORB-SLAM3's output order and ``desc`` an (n, 32) uint8 array. See docs/api.md.
"""
import os
import tempfile
from typing import Any, Dict, List, Union

import numpy as np

from ._orbgpu import (  # noqa: F401  (the public API)
    KEYPOINT_DTYPE,
    ExtractionTimes,
    Extractor,
    FrameAgreement,
    OctaveAgreement,
    StereoCalibration,
    StereoFeatures,
    compare_features,
    cuda_available,
    format_dump,
    format_stereo_dump,
    load_gray_image,
    match_stereo,
    read_dump,
    read_stereo_dump,
    scale_tables,
    write_dump,
    write_stereo_dump,
)
from . import _orbgpu

__version__ = "0.1.0"


def _read_settings(settings, loader):
    """Runs loader on a settings file given as a path or as YAML text (starting with %YAML)."""
    if isinstance(settings, str) and settings.lstrip().startswith("%YAML"):
        fd, path = tempfile.mkstemp(suffix=".yaml")
        try:
            with os.fdopen(fd, "w") as f:
                f.write(settings)
            return loader(path)
        finally:
            os.unlink(path)
    return loader(os.fspath(settings))


def parse_settings(settings: Union[str, "os.PathLike[str]"]) -> Dict[str, Union[int, float]]:
    """The ``ORBextractor.*`` values of an ORB-SLAM3 settings file as Extractor keyword arguments:
    ``orbgpu.Extractor(**orbgpu.parse_settings("config/EuRoC.yaml"))``.

    Parameters
    ----------
    settings : str or os.PathLike
        A path, or the YAML text itself (anything starting with ``%YAML``).

    Returns
    -------
    dict
        nfeatures, scale_factor, nlevels, ini_fast, min_fast; keys the file lacks keep the
        Extractor defaults.

    Raises
    ------
    ValueError
        An out-of-range value.
    RuntimeError
        The file cannot be read or parsed.
    """
    return _read_settings(settings, _orbgpu._load_settings)


def parse_stereo_settings(settings: Union[str, "os.PathLike[str]"]) -> StereoCalibration:
    """The rectified calibration of an ORB-SLAM3 settings file.

    Parameters
    ----------
    settings : str or os.PathLike
        A path, or the YAML text itself (anything starting with ``%YAML``).

    Returns
    -------
    StereoCalibration
        Camera.fx and Camera.bf, or v1.0's Camera1.fx and Stereo.b (times Camera1.fx).

    Raises
    ------
    RuntimeError
        The file cannot be read, or has neither.
    ValueError
        Values that are not finite and positive.
    """
    return _read_settings(settings, _orbgpu._load_stereo_settings)


def to_cv_keypoints(keypoints: np.ndarray) -> List[Any]:
    """The keypoints as ``cv2.KeyPoint`` objects, e.g. for ``cv2.drawKeypoints``.

    Parameters
    ----------
    keypoints : numpy.ndarray
        A :data:`KEYPOINT_DTYPE` array, as Extractor.extract returns it.

    Returns
    -------
    list of cv2.KeyPoint
        Fields keep their float32 values; class_id is -1 as in ORB-SLAM3.

    Raises
    ------
    ImportError
        OpenCV's Python package (opencv-python) is not installed.
    """
    try:
        import cv2
    except ImportError as e:
        raise ImportError("orbgpu.to_cv_keypoints needs OpenCV's Python package "
                          "(pip install opencv-python-headless)") from e
    return [cv2.KeyPoint(float(k["x"]), float(k["y"]), float(k["size"]), float(k["angle"]),
                         float(k["response"]), int(k["octave"]), -1) for k in keypoints]


__all__ = [
    "KEYPOINT_DTYPE", "ExtractionTimes", "Extractor", "FrameAgreement", "OctaveAgreement", "StereoCalibration",
    "StereoFeatures", "compare_features", "cuda_available", "format_dump", "format_stereo_dump",
    "load_gray_image", "match_stereo", "parse_settings", "parse_stereo_settings", "read_dump",
    "read_stereo_dump", "scale_tables", "to_cv_keypoints", "write_dump", "write_stereo_dump",
]
