#!/usr/bin/env bash
# Command-line tests of orbgpu-extract, one case per CTest test:
#   extract_cli_test.sh CASE TOOL GOLDEN_DIR IMAGE_DIR WORK_DIR [GOLDEN_STEREO_DIR]
# Golden dumps are ${GOLDEN_DIR}/<set>/<name>.tsv (sets as in tests/support/golden.cpp).
set -u

CASE=$1 TOOL=$2 GOLDEN=$3 IMAGES=$4 WORK=$5 GSTEREO=${6:-}
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
cd "$WORK" || exit 1

STEREO=(--nfeatures 1200 --scale-factor 1.2 --nlevels 8 --ini-fast 20 --min-fast 7 --lapping 0 0)
VARIANT=(--nfeatures 500 --scale-factor 1.5 --nlevels 4 --ini-fast 12 --min-fast 5 --lapping 100 400)

fail() { echo "FAIL [$CASE]: $*" >&2; exit 1; }

image() {  # the sample image file of a golden name
  local ext
  for ext in pgm png jpg; do
    [[ -f "$IMAGES/$1.$ext" ]] && { echo "$IMAGES/$1.$ext"; return; }
  done
  fail "sample image $1 not found in $IMAGES"
}

same_as_golden() {  # produced-file set name
  [[ -f "$1" ]] || fail "no dump written at $1"
  cmp -s "$1" "$GOLDEN/$2/$3.tsv" || fail "$1 differs from $GOLDEN/$2/$3.tsv: $(cmp "$1" "$GOLDEN/$2/$3.tsv" 2>&1)"
}

# Runs the tool, keeping its exit status in $status and its streams in out.txt / err.txt.
run() {
  "$TOOL" "$@" >out.txt 2>err.txt
  status=$?
}

expect_error() {  # expected-status args...
  local want=$1
  shift
  run "$@"
  [[ $status -eq $want ]] || fail "'$*' exited with $status, expected $want; stderr: $(cat err.txt)"
  [[ $(wc -l <err.txt) -eq 1 ]] || fail "'$*' should print exactly one error line, got: $(cat err.txt)"
  grep -q '^orbgpu-extract: error: ' err.txt || fail "'$*' error line lacks the prefix: $(cat err.txt)"
  [[ ! -s out.txt ]] || fail "'$*' printed to stdout: $(cat out.txt)"
}

write_settings() {  # file nfeatures scale levels ini min
  printf '%s\n' '%YAML:1.0' '' '# ORB Parameters' \
    "ORBextractor.nFeatures: $2" "ORBextractor.scaleFactor: $3" "ORBextractor.nLevels: $4" \
    "ORBextractor.iniThFAST: $5" "ORBextractor.minThFAST: $6" >"$1"
}

case "$CASE" in
  golden_stereo)  # reference backend, every extractor flag given explicitly
    for name in box left01 chicky_512; do
      run "$(image "$name")" "${STEREO[@]}" --dump "$name.tsv" --quiet
      [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
      same_as_golden "$name.tsv" stereo "$name"
    done
    ;;
  golden_variant)  # non-default values of every flag reach the extractor
    for name in left01 chicky_512; do
      run "$(image "$name")" "${VARIANT[@]}" --dump "$name.tsv" --quiet
      [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
      same_as_golden "$name.tsv" variant "$name"
    done
    ;;
  golden_portable)
    run "$(image box)" --backend portable "${STEREO[@]}" --dump box.tsv --quiet
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    same_as_golden box.tsv stereo box
    run "$(image box)" --backend PORTABLE --lapping 0 1000 --dump box_mono.tsv --quiet
    same_as_golden box_mono.tsv default box
    ;;
  cuda)  # a GPU build with a device must match the golden dump; otherwise a clear error
    run "$(image box)" --backend cuda "${STEREO[@]}" --dump box.tsv --quiet
    if [[ $status -eq 0 ]]; then
      same_as_golden box.tsv stereo box
    else
      expect_error 2 "$(image box)" --backend cuda "${STEREO[@]}" --dump box.tsv --quiet
      grep -qi cuda err.txt || fail "the error does not name the cuda backend: $(cat err.txt)"
    fi
    ;;
  help)
    run --help
    [[ $status -eq 0 ]] || fail "--help exited with $status"
    for flag in --dump --dump-dir --backend --nfeatures --scale-factor --nlevels --ini-fast --min-fast \
      --lapping --settings --fused-offsets --quiet --help reference portable cuda Example; do
      grep -q -- "$flag" out.txt || fail "--help does not mention $flag"
    done
    ;;
  summary)
    run "$(image box)" "${STEREO[@]}"
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    grep -Eq '^box\.png: 324x223, 1133 keypoints \(1133 mono\), per octave \[262 219 182 152 126 105 87 0\], [0-9.]+ ms$' out.txt ||
      fail "unexpected summary: $(cat out.txt)"
    run "$(image box)" --quiet
    [[ $status -eq 0 && ! -s out.txt ]] || fail "--quiet printed: $(cat out.txt)"
    ;;
  fused_offsets)  # the switch reaches the extractor: same keypoints, descriptors may differ
    run "$(image box)" "${STEREO[@]}" --fused-offsets --dump fused.tsv --quiet
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    cut -f1-7 fused.tsv >fused_keypoints.txt
    cut -f1-7 "$GOLDEN/stereo/box.tsv" >golden_keypoints.txt
    cmp -s fused_keypoints.txt golden_keypoints.txt || fail "--fused-offsets changed the keypoints"
    ;;
  missing_file)
    expect_error 2 "$WORK/no_such_image.png" --dump x.tsv
    grep -q 'no_such_image.png' err.txt || fail "the error does not name the file: $(cat err.txt)"
    [[ ! -e x.tsv ]] || fail "a dump was written"
    ;;
  dump_dir)
    mkdir in
    cp "$(image left01)" "$(image box)" "$(image chicky_512)" in/ || exit 1
    echo "not an image" >in/readme.txt
    run in --dump-dir out "${STEREO[@]}"
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    for name in box chicky_512 left01; do same_as_golden "out/$name.tsv" stereo "$name"; done
    [[ $(ls out | wc -l) -eq 3 ]] || fail "expected 3 dumps, got: $(ls out)"
    [[ "$(cut -d: -f1 out.txt | tr '\n' ' ')" == "box.png chicky_512.png left01.jpg " ]] ||
      fail "images not processed in name order: $(cat out.txt)"
    ;;
  settings)
    # Values that differ from the defaults, so that ignoring the file cannot pass.
    write_settings variant.yaml 500 1.5 4 12 5
    run "$(image left01)" --settings variant.yaml --lapping 100 400 --dump left01.tsv --quiet
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    same_as_golden left01.tsv variant left01
    # Explicit flags override the file.
    write_settings other.yaml 900 1.3 6 30 9
    run "$(image left01)" --settings other.yaml "${VARIANT[@]}" --dump override.tsv --quiet
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    same_as_golden override.tsv variant left01
    # Keys absent from the file keep their defaults.
    printf '%s\n' '%YAML:1.0' 'ORBextractor.nFeatures: 1200' 'Camera.fps: 20' >partial.yaml
    run "$(image box)" --settings partial.yaml --lapping 0 0 --dump partial.tsv --quiet
    same_as_golden partial.tsv stereo box
    ;;
  bad_values)
    img=$(image box)
    write_settings bad.yaml 0 1.2 8 20 7
    printf 'not: [valid yaml\n' >broken.yaml
    expect_error 2 "$img" --nfeatures 0
    expect_error 2 "$img" --nfeatures abc
    expect_error 2 "$img" --scale-factor 1.0
    expect_error 2 "$img" --scale-factor nan
    expect_error 2 "$img" --nlevels 0
    expect_error 2 "$img" --ini-fast 256
    expect_error 2 "$img" --min-fast -1
    expect_error 2 "$img" --backend gpu
    expect_error 2 "$img" --lapping 5
    expect_error 2 "$img" --lapping a b
    expect_error 2 "$img" --bogus
    expect_error 2 "$img" --dump a.tsv --dump-dir d
    expect_error 2 "$img" --settings missing.yaml
    expect_error 2 "$img" --settings bad.yaml
    expect_error 2 "$img" --settings broken.yaml
    expect_error 2 "$img" --dump "$WORK/no/such/folder/x.tsv"
    expect_error 2 "$IMAGES" --dump x.tsv
    expect_error 2
    ;;
  no_images)
    mkdir empty
    echo "text" >empty/notes.txt
    expect_error 2 empty --dump-dir out
    grep -q 'no images' err.txt || fail "unclear message: $(cat err.txt)"
    ;;
  unreadable_image)
    echo "this is not a PNG file" >junk.png
    expect_error 2 junk.png --dump junk.tsv
    grep -q 'junk.png' err.txt || fail "the error does not name the file: $(cat err.txt)"
    ;;
  ascii_pgm)  # ASCII PGM (P2) is decoded by OpenCV in builds with image codecs
    { echo P2; echo 80 80; echo 255; for _ in $(seq 6400); do echo 128; done; } >flat.pgm
    run flat.pgm --dump flat.tsv
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    grep -q '^# n=0 monoIndex=0 w=80 h=80' flat.tsv || fail "unexpected dump: $(head -1 flat.tsv)"
    ;;
  extraction_failure)  # an image below ORB's 67x67 minimum
    { printf 'P5\n10 10\n255\n'; head -c 100 /dev/zero | tr '\0' '\200'; } >tiny.pgm
    expect_error 1 tiny.pgm --dump tiny.tsv
    ;;
  stereo_golden)  # --stereo writes the golden-stereo format, byte-identical to ORB-SLAM3's matcher
    P=$GSTEREO/inputs
    run --stereo "$P/aloe752_L.png" "$P/aloe752_R.png" --fx 435.2 --bf 47.872 --dump aloe.tsv
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    cmp -s aloe.tsv "$GSTEREO/aloe_752.tsv" || fail "aloe_752 differs: $(cmp aloe.tsv "$GSTEREO/aloe_752.tsv" 2>&1)"
    grep -q '352 stereo matches' out.txt || fail "summary: $(cat out.txt)"
    printf '%s\n' '%YAML:1.0' 'Camera.fx: 510.062' 'Camera.bf: 56.10682' 'ORBextractor.nFeatures: 1500' \
      'ORBextractor.iniThFAST: 12' >chess.yaml
    run --stereo "$P/chess03_L.png" "$P/chess03_R.png" --settings chess.yaml --backend portable --dump chess.tsv -q
    [[ $status -eq 0 ]] || fail "exit $status: $(cat err.txt)"
    cmp -s chess.tsv "$GSTEREO/chess03_12.tsv" || fail "chess03_12 differs: $(cmp chess.tsv "$GSTEREO/chess03_12.tsv" 2>&1)"
    [[ ! -s out.txt ]] || fail "--quiet printed: $(cat out.txt)"
    ;;
  stereo_errors)
    P=$GSTEREO/inputs
    expect_error 2 --stereo "$P/aloe752_L.png" "$P/aloe752_R.png" --dump x.tsv
    expect_error 2 --stereo "$P/aloe752_L.png" "$P/chess01_R.png" --fx 435.2 --bf 47.872
    expect_error 2 --stereo "$P/aloe752_L.png" "$P/aloe752_R.png" --fx -1 --bf 47.872
    expect_error 2 --stereo "$P/aloe752_L.png" "$P/aloe752_R.png" --fx 435.2 --bf 47.872 --dump-dir d
    expect_error 2 --stereo "$P/aloe752_L.png" "$P/aloe752_R.png" --fx 435.2 --bf 47.872 --lapping 0 1000
    expect_error 2 --stereo "$P/aloe752_L.png" "$P/missing.png" --fx 435.2 --bf 47.872
    expect_error 2 "$P/aloe752_L.png" --fx 435.2
    expect_error 2 "$P/aloe752_L.png" --stereo "$P/aloe752_L.png" "$P/aloe752_R.png"
    printf '%s\n' '%YAML:1.0' 'Camera.fx: 435.2' >nobf.yaml
    expect_error 2 --stereo "$P/aloe752_L.png" "$P/aloe752_R.png" --settings nobf.yaml
    [[ ! -e x.tsv ]] || fail "a failed run wrote a dump"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "PASS [$CASE]"
