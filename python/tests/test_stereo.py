"""Stereo matching through the bindings, byte for byte against ORB-SLAM3's stereo goldens."""
import pathlib
import subprocess

import numpy as np
import pytest

import orbgpu
from conftest import _env_path, textured_image


@pytest.fixture
def stereo_golden_dir():
    return _env_path("ORBGPU_GOLDEN_STEREO_DIR")


def read_stereo_golden(path):
    """(header fields, u_right, depth) of a stereo golden ("index uRight depth" per line)."""
    lines = pathlib.Path(path).read_text().splitlines()
    header = dict(field.split("=") for field in lines[0][2:].split())
    rows = [line.split("\t") for line in lines[1:]]
    u_right = np.array([r[1] for r in rows], dtype=np.float32)
    depth = np.array([r[2] for r in rows], dtype=np.float32)
    return header, u_right, depth


def test_calibrated_pair_equals_orbslam3_golden(image_dir, stereo_golden_dir):
    left = orbgpu.load_gray_image(str(image_dir / "aloeL.jpg"))
    right = orbgpu.load_gray_image(str(image_dir / "aloeR.jpg"))
    header, u_right, depth = read_stereo_golden(stereo_golden_dir / "aloe_full.tsv")
    calibration = orbgpu.StereoCalibration(fx=435.2, bf=47.872)
    pair = orbgpu.Extractor(nfeatures=1200).extract_stereo(left, right, calibration)
    assert len(pair.left[0]) == int(header["nLeft"]) and len(pair.right[0]) == int(header["nRight"])
    assert pair.u_right.tobytes() == u_right.tobytes()
    assert pair.depth.tobytes() == depth.tobytes()
    assert int((pair.u_right != -1).sum()) == int(header["matched"])
    golden_left = (stereo_golden_dir / "aloe_full.L.tsv").read_text()
    size = (left.shape[1], left.shape[0])
    assert orbgpu.format_dump(*pair.left, size, pair.left_mono_count) == golden_left
    assert orbgpu.format_stereo_dump(pair, size, calibration) == (
        stereo_golden_dir / "aloe_full.tsv").read_text()


def test_stereo_dump_equals_the_tool(tmp_path, stereo_golden_dir, extract_tool):
    inputs = stereo_golden_dir / "inputs"
    left = orbgpu.load_gray_image(str(inputs / "chess01_L.png"))
    right = orbgpu.load_gray_image(str(inputs / "chess01_R.png"))
    calibration = orbgpu.parse_stereo_settings(
        "%YAML:1.0\nCamera.fx: 510.062\nCamera.bf: 56.10682\n")
    pair = orbgpu.Extractor(backend="portable").extract_stereo(left, right, calibration)
    size = (left.shape[1], left.shape[0])
    orbgpu.write_stereo_dump(str(tmp_path / "py.tsv"), pair, size, calibration)
    subprocess.run([str(extract_tool), "--stereo", str(inputs / "chess01_L.png"),
                    str(inputs / "chess01_R.png"), "--fx", "510.062", "--bf", "56.10682",
                    "--backend", "portable", "--dump", str(tmp_path / "tool.tsv"), "--quiet"],
                   check=True)
    assert (tmp_path / "py.tsv").read_bytes() == (tmp_path / "tool.tsv").read_bytes()
    dump = orbgpu.read_stereo_dump(str(tmp_path / "tool.tsv"))
    assert dump["u_right"].tobytes() == pair.u_right.tobytes()
    assert dump["depth"].tobytes() == pair.depth.tobytes()
    assert dump["image_size"] == size and dump["left_count"] == len(pair.left[0])
    assert dump["calibration"].fx == calibration.fx


def test_parse_stereo_settings(tmp_path):
    v1 = orbgpu.parse_stereo_settings("%YAML:1.0\nCamera1.fx: 435.2\nStereo.b: 0.11\n")
    assert v1.fx == np.float32(435.2) and v1.bf == np.float32(435.2) * np.float32(0.11)
    path = tmp_path / "old.yaml"
    path.write_text("%YAML:1.0\nCamera.fx: 718.856\nCamera.bf: 386.1448\n")
    old = orbgpu.parse_stereo_settings(path)
    assert (old.fx, old.bf) == (np.float32(718.856), np.float32(386.1448))
    with pytest.raises(RuntimeError, match="no stereo calibration"):
        orbgpu.parse_stereo_settings("%YAML:1.0\nCamera.fx: 435.2\n")


def test_match_stereo_equals_the_calibrated_extraction():
    left = textured_image(seed=11)
    right = np.roll(left, -12, axis=1)  # a rectified pair with a 12-pixel disparity
    calibration = orbgpu.StereoCalibration(435.2, 47.872)
    extractor = orbgpu.Extractor()
    pair = extractor.extract_stereo(left, right, calibration)
    levels = (extractor.stereo_pyramid(0), extractor.stereo_pyramid(1))
    for matcher in ("portable", "reference"):
        u_right, depth = orbgpu.match_stereo(*pair.left, *pair.right, *levels, calibration,
                                             matcher=matcher)
        assert u_right.tobytes() == pair.u_right.tobytes(), matcher
        assert depth.tobytes() == pair.depth.tobytes(), matcher
    matched = pair.u_right != -1
    assert matched.sum() > 50
    disparity = pair.left[0]["x"][matched] - pair.u_right[matched]
    assert np.median(disparity) == pytest.approx(12, abs=0.5)


def test_bad_stereo_input_raises():
    with pytest.raises(ValueError):
        orbgpu.StereoCalibration(fx=0, bf=47.9)
    extractor = orbgpu.Extractor()
    with pytest.raises(ValueError, match="equal sizes"):
        extractor.extract_stereo(textured_image(width=640), textured_image(width=600),
                                 orbgpu.StereoCalibration(435.2, 47.872))
    with pytest.raises(ValueError, match="matcher"):
        orbgpu.match_stereo(*extractor.extract(textured_image()), *extractor.extract(textured_image()),
                            extractor.pyramid(), extractor.pyramid(),
                            orbgpu.StereoCalibration(435.2, 47.872), matcher="fast")
