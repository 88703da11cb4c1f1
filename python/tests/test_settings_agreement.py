"""ORB-SLAM3 settings files and the agreement comparison."""
import numpy as np
import pytest

import orbgpu
from conftest import block_image

SETTINGS = """%YAML:1.0
ORBextractor.nFeatures: 900
ORBextractor.scaleFactor: 1.3
ORBextractor.nLevels: 6
ORBextractor.iniThFAST: 25
ORBextractor.minThFAST: 9
"""


def test_parse_settings_text_and_file(tmp_path):
    expected = {"nfeatures": 900, "nlevels": 6, "ini_fast": 25, "min_fast": 9}
    from_text = orbgpu.parse_settings(SETTINGS)
    path = tmp_path / "settings.yaml"
    path.write_text(SETTINGS)
    from_file = orbgpu.parse_settings(path)
    for parsed in (from_text, from_file):
        assert {k: parsed[k] for k in expected} == expected
        assert parsed["scale_factor"] == pytest.approx(1.3)
    extractor = orbgpu.Extractor(**from_file)
    assert (extractor.nfeatures, extractor.nlevels) == (900, 6)
    partial = orbgpu.parse_settings("%YAML:1.0\nORBextractor.nFeatures: 1500\n")
    assert partial["nfeatures"] == 1500 and partial["nlevels"] == 8
    with pytest.raises(ValueError, match="nFeatures|nfeatures"):
        orbgpu.parse_settings("%YAML:1.0\nORBextractor.nFeatures: 0\n")


def test_compare_features():
    image = block_image()
    ref = orbgpu.Extractor(backend="reference").extract(image)
    same = orbgpu.Extractor(backend="portable").extract(image)
    agreement = orbgpu.compare_features(ref, same)
    assert agreement.identical() and agreement.identical_row_rate == 1.0
    assert agreement.rows == len(ref[0]) == agreement.identical_rows

    kps, desc = ref[0].copy(), ref[1].copy()
    kps["angle"][3] += 1.0
    desc[7, 0] ^= 1
    changed = orbgpu.compare_features(ref, (kps, desc))
    assert not changed.identical()
    assert changed.identical_rows == len(kps) - 2
    assert changed.hamming_histogram[1] == 1
    kinds = sorted(m["kind"] for m in changed.mismatches)
    assert len(kinds) == 2 and changed.mismatch_count == 2
    assert sum(o.reference_count for o in changed.per_octave) == len(kps)
    reversed_rows = orbgpu.compare_features(ref, (ref[0][::-1], ref[1][::-1]))
    assert reversed_rows.exact_matched_rate == 1.0 and not reversed_rows.identical()
