"""ORB-SLAM3's ORB feature extraction, bit for bit (orbgpu)"""

import os
from typing import Annotated, overload

import numpy.dtypes
from numpy.typing import NDArray


KEYPOINT_DTYPE: numpy.dtypes.VoidDType = ...

def scale_tables(nfeatures: int = 1200, scale_factor: float = 1.2, nlevels: int = 8) -> dict:
    """
    ORB-SLAM3's scale tables and per-level feature budgets for the given settings.

    Parameters
    ----------
    nfeatures, scale_factor, nlevels
        As for Extractor.

    Returns
    -------
    dict[str, numpy.ndarray]
        scale_factors, inv_scale_factors, sigma2, inv_sigma2 (float32), features_per_level and
        patch_sizes (int32), one entry per level.

    Raises
    ------
    ValueError
        A setting out of range.
    """

class ExtractionTimes:
    """
    Where the time of one Extractor.extract_stereo_timed call went, in
    milliseconds of the host's steady clock.

    The reference and portable backends run the stages one after another on the host and time each
    (stereo_matching_ms only for a call with a StereoCalibration); the cuda backend extracts both
    images and matches them in one device submission, so it sets total_ms only and the parts are
    None. Where the parts are set, left_ms + right_ms (+ stereo_matching_ms) <= total_ms.
    """

    @property
    def total_ms(self) -> float:
        """The whole call: input checks, both extractions, matching, copies."""

    @property
    def left_ms(self) -> float | None:
        """
        The left image's extraction, or None where the backend does not time it apart.
        """

    @property
    def right_ms(self) -> float | None:
        """
        The right image's extraction (it runs first), or None where the backend does not time it apart.
        """

    @property
    def stereo_matching_ms(self) -> float | None:
        """
        Stereo matching, or None: a call without a calibration, or the cuda backend.
        """

    def __repr__(self) -> str: ...

def cuda_available() -> bool:
    """
    Whether backend="cuda" can work here.

    Returns
    -------
    bool
        True when a CUDA device is usable; always False in builds without CUDA.
    """

class StereoFeatures:
    """Both images of a pair, as Extractor.extract_stereo returns them."""

    @property
    def left(self) -> tuple:
        """The left image's (keypoints, descriptors)."""

    @property
    def right(self) -> tuple:
        """The right image's (keypoints, descriptors)."""

    @property
    def left_mono_count(self) -> int:
        """The left extraction's mono count."""

    @property
    def right_mono_count(self) -> int:
        """The right extraction's mono count."""

    @property
    def u_right(self) -> object:
        """
        float32, one per left keypoint: the matched right x (-1 when unmatched); empty without a calibration.
        """

    @property
    def depth(self) -> object:
        """
        float32, one per left keypoint: the depth in metres (-1 when unmatched); empty without a calibration.
        """

class Extractor:
    """
    ORB-SLAM3's ORBextractor, bit for bit, on the reference, portable or cuda backend.

    Parameters
    ----------
    nfeatures : int
        Features per image, ORBextractor.nFeatures (1 or more).
    scale_factor : float
        Scale between pyramid levels, ORBextractor.scaleFactor (above 1; used as float32).
    nlevels : int
        Pyramid levels, ORBextractor.nLevels (1 or more).
    ini_fast : int
        FAST threshold of every cell, ORBextractor.iniThFAST (0 to 255).
    min_fast : int
        FAST threshold of the second pass, ORBextractor.minThFAST (0 to 255), run only in the cells
        where ini_fast found no corner. As in ORB-SLAM3, any value is accepted: one above ini_fast
        is a stricter second pass, which finds no corner where the first found none.
    backend : str
        "reference" (OpenCV primitives, the ground truth), "portable" (orbgpu's own arithmetic) or
        "cuda" (the GPU; see cuda_available()).
    rounding : str
        "separate" (ORB-SLAM3 built without FMA contraction, the golden dumps) or "fused" (built
        with -march=native on an FMA CPU).

    Raises
    ------
    ValueError
        A setting out of range, or an unknown backend or rounding name.
    RuntimeError
        backend="cuda" where no CUDA device is available, or the backend fails to start.
    """

    def __init__(self, nfeatures: int = 1200, scale_factor: float = 1.2, nlevels: int = 8, ini_fast: int = 20, min_fast: int = 7, backend: str = 'reference', rounding: str = 'separate') -> None: ...

    def extract(self, image: Annotated[NDArray, dict(device='cpu', writable=False)], lapping: tuple[int, int] | None = None) -> tuple:
        """
        Extracts ORB features from one image, as ORBextractor::operator() does.

        Parameters
        ----------
        image : numpy.ndarray
            A 2-D uint8 array (8-bit gray), any strides, at least 67x67 pixels.
        lapping : tuple[int, int] or None
            ORB-SLAM3's lapping area (begin, end): keypoints with begin <= x <= end come last, in
            reverse order. None (the default, as in C++ and orbgpu-extract) is no lapping area.

        Returns
        -------
        tuple[numpy.ndarray, numpy.ndarray]
            (keypoints, descriptors): a KEYPOINT_DTYPE array in ORB-SLAM3's output order and an (n, 32)
            uint8 array, row i describing keypoint i. mono_count then holds ORB-SLAM3's return value.

        Raises
        ------
        ValueError
            The image is not a 2-D uint8 array, is empty or smaller than 67x67.
        RuntimeError
            A CUDA failure (backend "cuda").
        """

    @overload
    def extract_stereo(self, left: Annotated[NDArray, dict(device='cpu', writable=False)], right: Annotated[NDArray, dict(device='cpu', writable=False)], left_lapping: tuple[int, int] | None = None, right_lapping: tuple[int, int] | None = None) -> StereoFeatures:
        """
        Extracts both images of a pair (no matching; pass a StereoCalibration to match).

        Parameters
        ----------
        left, right : numpy.ndarray
            2-D uint8 arrays of equal size.
        left_lapping, right_lapping : tuple[int, int] or None
            Each image's lapping area, as in extract(); None (the default) is none.

        Returns
        -------
        StereoFeatures
            left and right as (keypoints, descriptors); u_right and depth empty.

        Raises
        ------
        ValueError
            An image that is not a 2-D uint8 array, or images of unequal size.
        RuntimeError
            A CUDA failure (backend "cuda").
        """

    @overload
    def extract_stereo(self, left: Annotated[NDArray, dict(device='cpu', writable=False)], right: Annotated[NDArray, dict(device='cpu', writable=False)], calibration: StereoCalibration) -> StereoFeatures:
        """
        A rectified pinhole pair as ORB-SLAM3's stereo Frame processes it: both images
        extracted with lapping (0, 0), then Frame::ComputeStereoMatches.

        Parameters
        ----------
        left, right : numpy.ndarray
            2-D uint8 arrays of equal size.
        calibration : StereoCalibration
            The pair's fx and bf.

        Returns
        -------
        StereoFeatures
            left and right as (keypoints, descriptors), and u_right and depth: float32, one per left
            keypoint, -1 where unmatched.

        Raises
        ------
        ValueError
            An image that is not a 2-D uint8 array, or images of unequal size.
        RuntimeError
            A CUDA failure (backend "cuda").
        """

    @overload
    def extract_stereo_timed(self, left: Annotated[NDArray, dict(device='cpu', writable=False)], right: Annotated[NDArray, dict(device='cpu', writable=False)], left_lapping: tuple[int, int] | None = None, right_lapping: tuple[int, int] | None = None) -> tuple[StereoFeatures, ExtractionTimes]:
        """
        extract_stereo(left, right, left_lapping, right_lapping), timed: the same features and
        where the call's time went.

        Parameters
        ----------
        left, right : numpy.ndarray
            2-D uint8 arrays of equal size.
        left_lapping, right_lapping : tuple[int, int] or None
            Each image's lapping area, as in extract(); None (the default) is none.

        Returns
        -------
        tuple[StereoFeatures, ExtractionTimes]
            The features extract_stereo returns, and the call's times: total_ms always; left_ms and
            right_ms on the reference and portable backends, None on cuda; stereo_matching_ms None
            (nothing is matched).

        Raises
        ------
        ValueError
            An image that is not a 2-D uint8 array, or images of unequal size.
        RuntimeError
            A CUDA failure (backend "cuda").
        """

    @overload
    def extract_stereo_timed(self, left: Annotated[NDArray, dict(device='cpu', writable=False)], right: Annotated[NDArray, dict(device='cpu', writable=False)], calibration: StereoCalibration) -> tuple[StereoFeatures, ExtractionTimes]:
        """
        extract_stereo(left, right, calibration), timed: the same features and matches, and
        where the call's time went.

        Parameters
        ----------
        left, right : numpy.ndarray
            2-D uint8 arrays of equal size.
        calibration : StereoCalibration
            The pair's fx and bf.

        Returns
        -------
        tuple[StereoFeatures, ExtractionTimes]
            The StereoFeatures extract_stereo returns, and the call's times: total_ms always; left_ms,
            right_ms and stereo_matching_ms on the reference and portable backends (their sum is at
            most total_ms), None on cuda (one device submission, not timed apart).

        Raises
        ------
        ValueError
            An image that is not a 2-D uint8 array, or images of unequal size.
        RuntimeError
            A CUDA failure (backend "cuda").
        """

    def pyramid(self) -> list:
        """
        The last extracted image's pyramid, as ORB-SLAM3's mvImagePyramid.

        Returns
        -------
        list[numpy.ndarray]
            One 2-D uint8 array (a copy) per level, level 0 first;
            empty before the first extraction.
        """

    def scale_tables(self) -> dict:
        """
        The scale tables of this extractor's settings.

        Returns
        -------
        dict[str, numpy.ndarray]
            scale_factors, inv_scale_factors, sigma2, inv_sigma2 (float32),
            features_per_level and patch_sizes (int32), one entry per level.
        """

    @property
    def mono_count(self) -> int:
        """
        How many keypoints of the last extraction lie outside the lapping area (they come first): ORB-SLAM3's return value. 0 before the first extraction.
        """

    @property
    def backend(self) -> str:
        """The backend's name: "reference", "portable" or "cuda"."""

    @property
    def nfeatures(self) -> int:
        """ORBextractor.nFeatures."""

    @property
    def scale_factor(self) -> float:
        """
        ORBextractor.scaleFactor, as typed (the extractor uses its float32 value).
        """

    @property
    def nlevels(self) -> int:
        """ORBextractor.nLevels."""

    @property
    def ini_fast(self) -> int:
        """ORBextractor.iniThFAST."""

    @property
    def min_fast(self) -> int:
        """ORBextractor.minThFAST."""

    @property
    def rounding(self) -> str:
        """"separate" or "fused" (see the class documentation)."""

    def __repr__(self) -> str: ...

    def stereo_pyramid(self, image: int) -> list:
        """
        The pyramid of one image of the last stereo extraction.

        Parameters
        ----------
        image : int
            0 (left) or 1 (right).

        Returns
        -------
        list[numpy.ndarray]
            One 2-D uint8 array (a copy) per level.

        Raises
        ------
        ValueError
            image is neither 0 nor 1.
        """

class StereoCalibration:
    """
    A rectified pair's calibration, ORB-SLAM3's Camera.fx and Camera.bf.

    Parameters
    ----------
    fx : float
        Focal length of the rectified left camera in pixels (finite, positive; used as float32).
    bf : float
        Baseline in metres times fx (finite, positive; used as float32).

    Raises
    ------
    ValueError
        fx or bf not finite and positive.
    """

    def __init__(self, fx: float, bf: float) -> None: ...

    @property
    def fx(self) -> float:
        """Camera.fx, as typed (matching uses its float32 value)."""

    @property
    def bf(self) -> float:
        """Camera.bf, as typed (matching uses its float32 value)."""

    def __repr__(self) -> str: ...

def match_stereo(left_keypoints: object, left_descriptors: object, right_keypoints: object, right_descriptors: object, left_pyramid: object, right_pyramid: object, calibration: StereoCalibration, nfeatures: int = 1200, scale_factor: float = 1.2, nlevels: int = 8, matcher: str = 'portable') -> tuple:
    """
    ORB-SLAM3's stereo matching (Frame::ComputeStereoMatches) of two extractions you have.

    Parameters
    ----------
    left_keypoints, left_descriptors, right_keypoints, right_descriptors : numpy.ndarray
        Both images' Extractor.extract results, made with lapping (0, 0).
    left_pyramid, right_pyramid : list[numpy.ndarray]
        Both images' Extractor.pyramid() (2-D uint8 arrays, level 0 first).
    calibration : StereoCalibration
        The pair's fx and bf.
    nfeatures, scale_factor, nlevels
        The extractions' settings (they give the scale tables).
    matcher : str
        "portable" (orbgpu's arithmetic, as the Cuda backend) or "reference" (OpenCV's).

    Returns
    -------
    tuple[numpy.ndarray, numpy.ndarray]
        (u_right, depth): float32, one per left keypoint, -1 where unmatched.

    Raises
    ------
    ValueError
        Arrays of the wrong dtype, shape or length, pyramids that do not fit the settings, bad
        settings or an unknown matcher.
    """

def format_stereo_dump(pair: StereoFeatures, image_size: tuple[int, int], calibration: StereoCalibration) -> str:
    """
    The stereo-match dump of a calibrated extract_stereo result, byte for byte what
    orbgpu-extract --stereo --dump writes.

    Parameters
    ----------
    pair : StereoFeatures
        A calibrated Extractor.extract_stereo result.
    image_size : tuple[int, int]
        (width, height) of the images.
    calibration : StereoCalibration
        The calibration the pair was matched with.

    Returns
    -------
    str
        The header line and one line per left keypoint.
    """

def write_stereo_dump(path: str | os.PathLike, pair: StereoFeatures, image_size: tuple[int, int], calibration: StereoCalibration) -> None:
    """
    Writes format_stereo_dump(pair, image_size, calibration) to a file.

    Parameters
    ----------
    path : str or os.PathLike
        The dump file (replaced if it exists).
    pair : StereoFeatures
        A calibrated Extractor.extract_stereo result.
    image_size : tuple[int, int]
        (width, height) of the images.
    calibration : StereoCalibration
        The calibration the pair was matched with.

    Raises
    ------
    RuntimeError
        The file cannot be written.
    """

def read_stereo_dump(path: str | os.PathLike) -> dict:
    """
    Reads a stereo-match dump (orbgpu-extract --stereo --dump, write_stereo_dump).

    Parameters
    ----------
    path : str or os.PathLike
        The dump file.

    Returns
    -------
    dict
        left_count, right_count, matched (int), image_size ((width, height)), calibration
        (StereoCalibration), u_right and depth (float32 arrays).

    Raises
    ------
    RuntimeError
        The file is missing, unreadable or not a stereo dump.
    """

class OctaveAgreement:
    """The agreement figures of one octave."""

    @property
    def reference_count(self) -> int: ...

    @property
    def candidate_count(self) -> int: ...

    @property
    def exact_matched(self) -> int: ...

    @property
    def position_matched(self) -> int: ...

    @property
    def identical_descriptors(self) -> int: ...

    @property
    def equal_bits(self) -> int: ...

    @property
    def exact_matched_rate(self) -> float: ...

    @property
    def position_rate(self) -> float: ...

    @property
    def bit_agreement(self) -> float: ...

    @property
    def identical_descriptor_rate(self) -> float: ...

class FrameAgreement:
    """How far a candidate extraction is from a reference, all bitwise."""

    @property
    def reference_count(self) -> int:
        """Keypoints of the reference side."""

    @property
    def candidate_count(self) -> int:
        """Keypoints of the candidate side."""

    @property
    def rows(self) -> int:
        """The larger of the two counts: what the rates divide by."""

    @property
    def reference_mono_count(self) -> int:
        """The reference side's mono count."""

    @property
    def candidate_mono_count(self) -> int:
        """The candidate side's mono count."""

    @property
    def exact_same_index(self) -> int:
        """Rows whose keypoints are bitwise equal at the same output index."""

    @property
    def identical_rows(self) -> int:
        """
        Rows whose keypoints and descriptors are bitwise equal at the same index.
        """

    @property
    def exact_matched(self) -> int:
        """
        Keypoints bitwise equal to a partner matched by (x, y, octave), at any index.
        """

    @property
    def position_matched(self) -> int:
        """Keypoints with a partner of equal (x, y, octave): the position pairs."""

    @property
    def identical_descriptors(self) -> int:
        """Position pairs with identical descriptors."""

    @property
    def equal_bits(self) -> int:
        """Equal descriptor bits over the position pairs."""

    @property
    def mismatch_count(self) -> int:
        """All mismatches; the first max_mismatches are in mismatches."""

    @property
    def per_octave(self) -> list[OctaveAgreement]:
        """An OctaveAgreement per octave."""

    @property
    def hamming_histogram(self) -> list[int]:
        """
        257 counts: position pairs by the Hamming distance of their descriptors.
        """

    @property
    def mismatches(self) -> list:
        """
        The first mismatches: dicts of kind, reference_index, candidate_index, hamming.
        """

    @property
    def exact_same_index_rate(self) -> float:
        """exact_same_index / rows."""

    @property
    def identical_row_rate(self) -> float:
        """identical_rows / rows: the exact agreement."""

    @property
    def exact_matched_rate(self) -> float:
        """exact_matched / rows."""

    @property
    def position_rate(self) -> float:
        """position_matched / rows."""

    @property
    def bit_agreement(self) -> float:
        """equal_bits / (256 position pairs)."""

    @property
    def identical_descriptor_rate(self) -> float:
        """identical_descriptors / position pairs."""

    def identical(self) -> bool:
        """Both outputs equal in every bit, order and mono count included."""

    def __repr__(self) -> str: ...

def compare_features(reference: object, candidate: object, max_mismatches: int = 20) -> FrameAgreement:
    """
    Compares a candidate extraction with a reference one, bitwise.

    Parameters
    ----------
    reference, candidate : tuple
        Each (keypoints, descriptors) or (keypoints, descriptors, mono_count), as Extractor.extract
        and read_dump return them; a missing mono_count means all keypoints.
    max_mismatches : int
        How many mismatching keypoints to list in FrameAgreement.mismatches.

    Returns
    -------
    FrameAgreement
        Counts and rates: identical rows, exact and position matches, descriptor bits, per octave.

    Raises
    ------
    ValueError
        A side that is not such a tuple, or arrays of the wrong dtype, shape or length.
    """

def format_dump(keypoints: object, descriptors: object, image_size: tuple[int, int], mono_count: int | None = None) -> str:
    """
    The dump text of an extraction, byte for byte what orbgpu-extract --dump writes.

    Parameters
    ----------
    keypoints : numpy.ndarray
        A KEYPOINT_DTYPE array (as Extractor.extract returns it).
    descriptors : numpy.ndarray
        An (n, 32) uint8 array, one row per keypoint.
    image_size : tuple[int, int]
        (width, height) of the image, written to the header.
    mono_count : int or None
        Keypoints outside the lapping area (Extractor.mono_count); None means all of them.

    Returns
    -------
    str
        The header line and one line per keypoint.

    Raises
    ------
    ValueError
        Arrays of the wrong dtype or shape, or of different lengths.
    """

def write_dump(path: str | os.PathLike, keypoints: object, descriptors: object, image_size: tuple[int, int], mono_count: int | None = None) -> None:
    """
    Writes format_dump(keypoints, descriptors, image_size, mono_count) to a file.

    Parameters
    ----------
    path : str or os.PathLike
        The dump file (replaced if it exists).
    keypoints, descriptors, image_size, mono_count
        As for format_dump.

    Raises
    ------
    ValueError
        Arrays of the wrong dtype or shape, or of different lengths.
    RuntimeError
        The file cannot be written.
    """

def read_dump(path: str | os.PathLike) -> tuple:
    """
    Reads a dump file of orbgpu-extract --dump or write_dump (the golden format).

    Parameters
    ----------
    path : str or os.PathLike
        The dump file.

    Returns
    -------
    tuple[numpy.ndarray, numpy.ndarray, int, tuple[int, int]]
        (keypoints, descriptors, mono_count, (width, height)).

    Raises
    ------
    RuntimeError
        The file is missing, unreadable or not a dump (the message names the file and line).
    """

def load_gray_image(path: str | os.PathLike) -> object:
    """
    Decodes an image file as 8-bit gray, exactly as orbgpu-extract does.

    Parameters
    ----------
    path : str or os.PathLike
        The image file: binary PGM always; PNG, JPEG and the other OpenCV formats in builds with
        image codecs. Color images are converted by OpenCV.

    Returns
    -------
    numpy.ndarray
        A 2-D uint8 array (rows, columns).

    Raises
    ------
    RuntimeError
        The file is missing or cannot be decoded (the message names it).
    """
