#!/usr/bin/env python3
"""Writes the seed inputs of tests/fuzz/corpus/<harness>/seed_*; libFuzzer adds what it finds
to its own working corpus (scripts/fuzz.sh), and inputs of fixed findings are committed next to
the seeds as finding_*. Run from anywhere: python3 tests/fuzz/make_seeds.py"""
import os
import random
import struct
import tarfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")


def put(harness, name, data):
    folder = os.path.join(CORPUS, harness)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "seed_" + name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def textured(w, h, seed):
    """Blocks, edges and noise: enough corners for FAST on a small image."""
    rng = random.Random(seed)
    rects = [(rng.randrange(w), rng.randrange(h), rng.randrange(4, 30), rng.randrange(4, 30),
              rng.randrange(256)) for _ in range(25)]
    out = bytearray()
    for y in range(h):
        for x in range(w):
            v = 128
            for rx, ry, rw, rh, c in rects:
                if rx <= x < rx + rw and ry <= y < ry + rh:
                    v = c
            out.append((v + rng.randrange(-6, 7)) & 0xFF)
    return bytes(out)


def pgm(w, h, pixels, comment=None):
    header = b"P5\n" + (b"# " + comment + b"\n" if comment else b"")
    return header + b"%d %d\n255\n" % (w, h) + pixels


def png(w, h, pixels):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    rows = b"".join(b"\0" + pixels[y * w:(y + 1) * w] for y in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def seeds_images():
    small = textured(8, 6, 1)
    put("pgm_reader", "small", pgm(8, 6, small))
    put("pgm_reader", "comment", pgm(8, 6, small, b"made by make_seeds.py"))
    put("pgm_reader", "67x67", pgm(67, 67, textured(67, 67, 2)))
    put("pgm_reader", "truncated", pgm(8, 6, small[:20]))
    put("pgm_reader", "ascii_p2", b"P2\n2 2\n255\n0 1 2 3\n")
    put("pgm_reader", "maxval15", b"P5 2 2 15 \x00\x01\x02\x03")
    # image_loader: first byte picks the extension (0 .pgm, 2 .png, 3 .jpg, 5 none).
    put("image_loader", "pgm", b"\x00" + pgm(8, 6, small))
    put("image_loader", "pgm_upper", b"\x01" + pgm(8, 6, small))
    put("image_loader", "png", b"\x02" + png(8, 6, small))
    put("image_loader", "png_as_pgm", b"\x00" + png(8, 6, small))
    put("image_loader", "pgm_as_png", b"\x02" + pgm(8, 6, small))
    put("image_loader", "no_extension", b"\x05" + pgm(8, 6, small))


def seeds_csv():
    cam = ("#timestamp [ns],filename\n1403636579763555584,1403636579763555584.png\n"
           "1403636579813555456,1403636579813555456.png\n1403636579863555584,1403636579863555584.png\n")
    imu = ("#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
           "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n"
           "1403636579758555392,-0.099134701513277898,0.14730578886832138,0.02722713633111154,"
           "8.1476917083333333,-0.37592158333333331,-2.4026292499999999\n"
           "1403636579763555584,-0.099134701513277898,0.14032447186034408,0.029321531433504733,"
           "8.033280791666666,-0.40861041666666664,-2.4026292499999999\n")
    gt = ("#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
          "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad s^-1], "
          "b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], "
          "b_a_RS_S_z [m s^-2]\n"
          "1403636580838555648,4.688319,-1.786938,0.783338,0.534108,-0.153029,-0.827383,-0.082152,"
          "-0.027876,0.033207,0.800006,-0.003172,0.021267,0.078502,-0.025266,0.136696,0.075593\n"
          "1403636580843555328,4.688177,-1.786770,0.787350,0.534640,-0.152990,-0.826976,-0.082863,"
          "-0.029272,0.033992,0.804588,-0.003172,0.021267,0.078502,-0.025266,0.136696,0.075593\n")
    put("euroc_csv", "camera", "\x00" + cam)
    put("euroc_csv", "imu", "\x01" + imu)
    put("euroc_csv", "ground_truth", "\x02" + gt)
    put("euroc_csv", "camera_crlf_spaces", "\x00" + cam.replace(",", " , ").replace("\n", "\r\n"))
    right = cam.replace("555584", "555590")
    # mode 3: 8 bytes of tolerance, a flag byte, cam0 list, NUL, cam1 list.
    put("euroc_csv", "stereo", b"\x03" + struct.pack(">q", 20) + b"\x01" + cam.encode() + b"\0" +
        right.encode())
    put("euroc_csv", "mono_sequence", b"\x03" + struct.pack(">q", 0) + b"\x00" + cam.encode())


def seeds_yaml():
    camera = ("# General sensor definitions.\nsensor_type: camera\ncomment: VI-Sensor cam0 (MT9M034)\n\n"
              "T_BS:\n  cols: 4\n  rows: 4\n"
              "  data: [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,\n"
              "         0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,\n"
              "        -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,\n"
              "         0.0, 0.0, 0.0, 1.0]\n\n"
              "rate_hz: 20\nresolution: [752, 480]\ncamera_model: pinhole\n"
              "intrinsics: [458.654, 457.296, 367.215, 248.375] #fu, fv, cu, cv\n"
              "distortion_model: radial-tangential\n"
              "distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n")
    opencv = ("%YAML:1.0\n---\nT_BS: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
              "   data: [ 1., 0., 0., 0.5, 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n"
              "rate_hz: 30\nresolution: [ 640, 480 ]\nintrinsics: [ 500., 501., 320., 240. ]\n")
    imu = ("#Default imu sensor yaml file\nsensor_type: imu\ncomment: VI-Sensor IMU (ADIS16448)\n\n"
           "T_BS:\n  cols: 4\n  rows: 4\n  data: [1.0, 0.0, 0.0, 0.0,\n         0.0, 1.0, 0.0, 0.0,\n"
           "         0.0, 0.0, 1.0, 0.0,\n         0.0, 0.0, 0.0, 1.0]\nrate_hz: 200\n\n"
           "gyroscope_noise_density: 1.6968e-04\ngyroscope_random_walk: 1.9393e-05\n"
           "accelerometer_noise_density: 2.0000e-3\naccelerometer_random_walk: 3.0000e-3\n")
    put("sensor_yaml", "camera", "\x00" + camera)
    put("sensor_yaml", "camera_opencv", "\x00" + opencv)
    put("sensor_yaml", "imu", "\x01" + imu)


def seeds_settings():
    full = ("%YAML:1.0\n\nCamera.type: \"PinHole\"\nCamera1.fx: 458.654\nCamera.width: 752\n"
            "Camera.height: 480\nCamera.fps: 20\n\n"
            "ORBextractor.nFeatures: 1000\nORBextractor.scaleFactor: 1.2\nORBextractor.nLevels: 8\n"
            "ORBextractor.iniThFAST: 20\nORBextractor.minThFAST: 7\n")
    put("orbslam3_settings", "euroc", full)
    put("orbslam3_settings", "partial", "%YAML:1.0\nORBextractor.nFeatures: 1200\nCamera.fps: 20\n")
    put("orbslam3_settings", "kitti", full.replace("1000", "2000").replace("iniThFAST: 20",
                                                                           "iniThFAST: 12"))
    put("orbslam3_settings", "string_value", "%YAML:1.0\nORBextractor.nLevels: \"eight\"\n")
    put("orbslam3_settings", "matrix", "%YAML:1.0\nTbc: !!opencv-matrix\n   rows: 2\n   cols: 2\n"
        "   dt: f\n   data: [1., 0., 0., 1.]\nORBextractor.scaleFactor: 2.0\n")


def seeds_dump():
    archive = os.path.join(HERE, "..", "data", "golden.tar.xz")
    with tarfile.open(archive) as tar:
        text = tar.extractfile("default/tmpl.tsv").read().decode()
    lines = text.splitlines()
    body = lines[1:6]
    put("golden_dump", "five_keypoints", "# n=5 monoIndex=3 w=100 h=130\n" + "\n".join(body) + "\n")
    put("golden_dump", "empty", "# n=0 monoIndex=0 w=67 h=67\n")
    put("golden_dump", "short", "# n=3 monoIndex=3 w=100 h=130\n" + "\n".join(body[:2]) + "\n")


def seeds_extractor():
    def header(w, h, nfeatures, nlevels, scale_byte, ini, mini, flags, lap_begin, lap_end):
        return bytes([w - 67, h - 67]) + struct.pack("<H", nfeatures - 1) + bytes(
            [nlevels - 1, scale_byte, ini, mini, flags]) + struct.pack("<HH", lap_begin + 20,
                                                                        lap_end + 20)
    # scale byte 25 -> 1 + 26/128 = 1.203; 0xff -> 16
    put("extractor_agreement", "default_like",
        header(160, 120, 1200, 8, 25, 20, 7, 0, 0, 1000 % 200) + textured(160, 120, 3))
    put("extractor_agreement", "min_size_many_levels",
        header(67, 67, 500, 32, 25, 20, 7, 0, 0, 0) + textured(67, 67, 4))
    put("extractor_agreement", "big_scale_roi_fused",
        header(226, 200, 3000, 4, 0xff, 12, 5, 3, 40, 120) + textured(226, 200, 5))
    put("extractor_agreement", "flat", header(100, 90, 100, 4, 50, 0, 0, 0, 0, 0))
    put("extractor_agreement", "noise_low_threshold",
        header(130, 70, 2500, 5, 10, 1, 0, 1, 10, 60) + bytes(random.Random(6).randrange(256)
                                                               for _ in range(130 * 70)))


def seeds_trajectory():
    tum = ("# timestamp tx ty tz qx qy qz qw\n"
           "1403636580.838555648 4.688319 -1.786938 0.783338 -0.153029 -0.827383 -0.082152 0.534108\n"
           "1403636580.888555648 4.688177 -1.786770 0.787350 -0.152990 -0.826976 -0.082863 0.534640\n"
           "1403636580.938555648 4.687901 -1.786560 0.791360 -0.152793 -0.826541 -0.083569 0.535245\n")
    tum_ns = ("1403636580838555648 4.688319 -1.786938 0.783338 -0.153029 -0.827383 -0.082152 0.534108\n"
              "1403636580888555648 4.688177 -1.786770 0.787350 -0.152990 -0.826976 -0.082863 0.534640\n")
    kitti = ("1.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 "
             "0.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00\n"
             "9.999978e-01 5.272628e-04 -2.066935e-03 -4.690294e-02 -5.296506e-04 9.999992e-01 "
             "-1.154865e-03 -2.839928e-02 2.066324e-03 1.155958e-03 9.999971e-01 8.586941e-01\n")
    euroc = ("#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
             "q_RS_z []\n1403636580838555648,4.688319,-1.786938,0.783338,0.534108,-0.153029,-0.827383,"
             "-0.082152\n1403636580843555328,4.688177,-1.786770,0.787350,0.534640,-0.152990,-0.826976,"
             "-0.082863\n")
    put("trajectory_file", "tum_detect", "\x00" + tum)
    put("trajectory_file", "tum_nanoseconds", "\x01" + tum_ns)
    put("trajectory_file", "kitti", "\x02" + kitti)
    put("trajectory_file", "euroc_csv", "\x03" + euroc)
    put("trajectory_file", "ground_truth_file", "\x04" + euroc)
    put("trajectory_file", "kitti_detect", "\x00" + kitti)


def vocabulary_nodes():
    """A k=3, L=2 tree: two inner nodes under the root, leaves under them and one at level 1."""
    rng = random.Random(22)
    nodes = [(0, 0, 0.0), (0, 0, 0.0), (0, 1, 1.25), (1, 1, 0.5), (1, 1, 0.25), (1, 1, 2.0),
             (2, 1, 0.75), (2, 1, 0.0)]
    return [(p, leaf, bytes(rng.randrange(256) for _ in range(32)), w) for p, leaf, w in nodes]


def seeds_vocabulary():
    nodes = vocabulary_nodes()
    text = "3 2  0 0\n" + "".join(
        "%d %d %s  %r\n" % (p, leaf, " ".join(str(b) for b in d) + " ", w) for p, leaf, d, w in nodes)
    body = b"ORBGVOCB" + struct.pack("<IIIIIIQ", 1, 32, 3, 2, 0, 0, len(nodes))
    for p, leaf, d, w in nodes:
        body += struct.pack("<IB", p, leaf) + d + struct.pack("<d", w)
    h = 0xcbf29ce484222325
    full = len(body) // 8 * 8
    for i in range(0, full, 8):
        h = ((h ^ struct.unpack("<Q", body[i:i + 8])[0]) * 0x100000001b3) % 2**64
    for c in body[full:]:
        h = ((h ^ c) * 0x100000001b3) % 2**64
    binary = body + struct.pack("<Q", h)
    put("vocabulary_file", "text", "\x00" + text)
    put("vocabulary_file", "binary", b"\x01" + binary)
    put("vocabulary_file", "binary_unsealed", b"\x02" + body[8:])  # the harness adds magic and checksum
    put("vocabulary_file", "detect_text", "\x03" + text)
    put("vocabulary_file", "detect_binary", b"\x03" + binary)


def map_payload():
    """A small map in the map file's payload layout (src/slam/map_file.cpp): the rig of the
    harness, two keyframes of six keypoints, four points seen by both, the second keyframe a
    child of the first with a loop edge to it."""
    rng = random.Random(23)
    none = 2**64 - 1
    scale, factors = struct.unpack("<f", struct.pack("<f", 1.2))[0], [1.0]
    for _ in range(7):
        factors.append(struct.unpack("<f", struct.pack("<f", factors[-1] * scale))[0])
    rig = struct.pack("<5d", 458.0, 458.0, 367.0, 248.0, 458.0 * 0.11) + struct.pack("<iiI", 752, 480, 8)
    rig += struct.pack("<8f", *factors)
    identity = struct.pack("<9d", 1, 0, 0, 0, 1, 0, 0, 0, 1)
    descriptors = [bytes(rng.randrange(256) for _ in range(32)) for _ in range(6)]
    keyframes = struct.pack("<I", 2)
    for k in range(2):
        keyframes += struct.pack("<QQq", k, 10 * k, 1000000000 + 500000000 * k) + identity
        keyframes += struct.pack("<3d", -0.1 * k, 0, 0) + struct.pack("<BQ", 1 if k == 0 else 0, none if k == 0 else 0)
        keyframes += struct.pack("<IQ", 1, 1 - k)  # the loop edge, on both sides
        keyframes += struct.pack("<B", 0) + identity + struct.pack("<12d", *([0.0] * 12))
        keyframes += struct.pack("<I", 6)
        for i in range(6):
            x, y, depth = 100.0 + 80 * i + 3 * k, 120.0 + 40 * i, 2.0 + 0.25 * i
            keyframes += struct.pack("<5f2i", x, y, 31.0, 10.0 * i, 0.5, i % 2, -1) + descriptors[i]
            keyframes += struct.pack("<ffQ", x - 458.0 * 0.11 / depth, depth, i if i < 4 else none)
    points = struct.pack("<I", 4)
    for i in range(4):
        points += struct.pack("<Q3d3d", i, 0.3 * i - 0.5, 0.1 * i, 2.0 + 0.25 * i, 0, 0, 1) + descriptors[i]
        points += struct.pack("<ddQQiiI", 1.0, 4.0, 0, 0, 2, 2, 2) + struct.pack("<QIQI", 0, i, 1, i)
    payload = b""
    for tag, body in ((0x20474952, rig), (0x4d52464b, keyframes), (0x5354504d, points)):
        payload += struct.pack("<IQ", tag, len(body)) + body
    return payload


def one_step_preintegration():
    """The IMU preintegrated over one step whose gyro equals the gyro bias (no rotation), in the
    chain section's layout: then the deltas, Jacobians and covariance the reader recomputes from
    the step are short closed forms (src/slam/imu_preintegration.cpp's propagate with dR = I)."""
    bg, ba = (0.001, -0.002, 0.003), (-0.04, 0.05, 0.06)
    rate, gnd, grw, andn, arw = 200.0, 1.7e-4, 1.9393e-5, 2.0e-3, 3.0e-3
    accel, dt = (0.3, -0.2, 9.81), 0.005
    acc = [accel[i] - ba[i] for i in range(3)]
    g2, a2 = (gnd * rate ** 0.5) ** 2, (andn * rate ** 0.5) ** 2
    eye = lambda f: [f, 0, 0, 0, f, 0, 0, 0, f]
    cov = [[0.0] * 15 for _ in range(15)]
    for i in range(3):
        cov[i][i] = dt * dt * g2
        cov[3 + i][3 + i] = dt * dt * a2
        cov[6 + i][3 + i] = cov[3 + i][6 + i] = 0.5 * dt ** 3 * a2
        cov[6 + i][6 + i] = 0.25 * dt ** 4 * a2
        cov[9 + i][9 + i] = grw * grw * dt
        cov[12 + i][12 + i] = arw * arw * dt
    out = struct.pack("<6d", *bg, *ba) + struct.pack("<5d", rate, gnd, grw, andn, arw)
    out += struct.pack("<Bid", 0, 1, dt) + struct.pack("<d", dt)
    out += struct.pack("<9d", *eye(1.0)) + struct.pack("<3d", *[a * dt for a in acc])
    out += struct.pack("<3d", *[0.5 * a * dt * dt for a in acc])
    out += struct.pack("<9d", *eye(-dt)) + struct.pack("<9d", *eye(0.0)) + struct.pack("<9d", *eye(-dt))
    out += struct.pack("<9d", *eye(0.0)) + struct.pack("<9d", *eye(-0.5 * dt * dt))
    out += b"".join(struct.pack("<15d", *row) for row in cov)
    out += struct.pack("<I", 1) + struct.pack("<7d", *accel, *bg, dt)
    return out


def seal(version, sections, payload):
    h = 0xcbf29ce484222325
    for c in payload:
        h = ((h ^ c) * 0x100000001b3) % 2**64
    return b"ORBGPUMP" + struct.pack("<IIQQ", version, sections, len(payload), h) + payload


def seeds_map():
    payload = map_payload()
    put("map_file", "file", b"\x00" + seal(2, 3, payload))
    put("map_file", "payload", b"\x01" + payload)  # the harness adds the header
    # The inertial section of a stereo-inertial map (version 2): initialized, one refinement.
    state = struct.pack("<BIq6d", 1, 1, 1250000000, 0.001, -0.002, 0.003, -0.04, 0.05, 0.06)
    inertial = struct.pack("<IQ", 0x20554d49, len(state)) + state
    put("map_file", "file_inertial_v2", b"\x00" + seal(2, 4, payload + inertial))
    # Version 3 adds the IMU chain: keyframe 1 follows keyframe 0 with one IMU step between them.
    links = struct.pack("<I", 2) + struct.pack("<QB", 2**64 - 1, 0) + struct.pack("<QB", 0, 1) + one_step_preintegration()
    chain = struct.pack("<IQ", 0x4e484349, len(links)) + links
    put("map_file", "file_inertial_v3", b"\x00" + seal(3, 5, payload + inertial + chain))
    put("map_file", "payload_inertial", b"\x02" + payload + inertial + chain)  # the harness adds the header


if __name__ == "__main__":
    seeds_images()
    seeds_csv()
    seeds_yaml()
    seeds_settings()
    seeds_dump()
    seeds_extractor()
    seeds_trajectory()
    seeds_vocabulary()
    seeds_map()
