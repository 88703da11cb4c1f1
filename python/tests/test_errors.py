"""Bad input raises Python exceptions with the C++ library's messages."""
import numpy as np
import pytest

import orbgpu
from conftest import block_image


@pytest.mark.parametrize("kwargs, message", [
    ({"nfeatures": 0}, "nfeatures"),
    ({"scale_factor": 1.0}, "scale_factor"),
    ({"nlevels": 0}, "nlevels"),
    ({"ini_fast": 256}, "ini_th_fast"),
    ({"backend": "gpu"}, "gpu"),
    ({"rounding": "sloppy"}, "rounding"),
])
def test_bad_settings_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        orbgpu.Extractor(**kwargs)


def test_bad_images_raise_value_error():
    extractor = orbgpu.Extractor()
    with pytest.raises(ValueError, match="ORB needs at least 67x67"):
        extractor.extract(np.zeros((10, 10), np.uint8))
    with pytest.raises(ValueError, match="is empty"):
        extractor.extract(np.zeros((0, 0), np.uint8))
    with pytest.raises(ValueError, match="2-D uint8 array.*float32"):
        extractor.extract(np.zeros((100, 100), np.float32))
    with pytest.raises(ValueError, match="2-D uint8 array.*3-D"):
        extractor.extract(np.zeros((100, 100, 3), np.uint8))
    with pytest.raises(ValueError, match="right image"):
        extractor.extract_stereo(block_image(), np.zeros(5, np.uint8))
    with pytest.raises(TypeError):
        extractor.extract(block_image(), lapping=(0,))


def test_cuda_without_a_device_raises():
    if orbgpu.cuda_available():
        pytest.skip("a CUDA device is usable here")
    with pytest.raises(RuntimeError):
        orbgpu.Extractor(backend="cuda")


def test_bad_arrays_for_dumps_and_comparisons():
    kps, desc = orbgpu.Extractor().extract(block_image())
    with pytest.raises(ValueError, match=r"\(n, 32\)"):
        orbgpu.format_dump(kps, desc[:10], (752, 480))
    with pytest.raises(ValueError, match="field 'x'"):
        orbgpu.format_dump(np.zeros(3), desc[:3], (752, 480))
    with pytest.raises(ValueError, match="mono_count"):
        orbgpu.compare_features((kps, desc, len(kps) + 1), (kps, desc))
    with pytest.raises(ValueError, match="reference must be"):
        orbgpu.compare_features(kps, (kps, desc))


def test_missing_files_raise_runtime_error(tmp_path):
    with pytest.raises(RuntimeError, match="no_such.pgm"):
        orbgpu.load_gray_image(str(tmp_path / "no_such.pgm"))
    with pytest.raises(RuntimeError, match="no_such.tsv"):
        orbgpu.read_dump(str(tmp_path / "no_such.tsv"))
    with pytest.raises(RuntimeError, match="cannot open"):
        orbgpu.parse_settings(tmp_path / "missing.yaml")
