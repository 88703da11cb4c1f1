#!/usr/bin/env bash
# Reruns the stereo / stereo-inertial accuracy runs of bench/RESULTS.md: generates orbgpu-synth
# sequences, runs orbgpu-slam --sequential --gt on each in the given modes, one run at a time,
# and appends one Markdown row per run to WORK/results.md (scripts/slam-accuracy-row.py).
#
#   scripts/slam-accuracy.sh [options] PRESET:SEED...
#     --work DIR         sequences, runs and results.md (default slam-accuracy); keeps what
#                        exists, so an interrupted call resumes where it stopped
#     --bin DIR          orbgpu-synth and orbgpu-slam (default build/bin)
#     --modes "M..."     orbgpu-slam --mode values (default "stereo stereo-inertial")
#     --duration S       sequence length (default 60)
#     --dropout "A:L..." orbgpu-synth --dropout intervals, e.g. "15:1 30:1 45:1"
#     --still-start S    orbgpu-synth --still-start S (the initialization time is also given
#                        after the hold)
#     --backend B        orbgpu-slam --backend (default reference)
#     --no-loop-closing  orbgpu-slam --no-loop-closing (issue 21's loop targets are without it)
#     --python PY        Python with numpy (default build/pyenv/bin/python, else python3)
#
# Examples (the runs of RESULTS.md, 60 s, one per line):
#   scripts/slam-accuracy.sh --work W handheld:111 handheld:121 drone:112 drone:122 loop:113 loop:123
#   scripts/slam-accuracy.sh --work W --modes stereo-inertial --dropout "15:1 30:1 45:1" handheld:111 ...
#   scripts/slam-accuracy.sh --work W --modes stereo-inertial --still-start 5 --duration 20 handheld:111 ...
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
work=slam-accuracy
bin=$root/build/bin
modes="stereo stereo-inertial"
duration=60
dropout=""
still=""
backend=reference
python=""
slam_options=()
run_suffix=""

die() { echo "slam-accuracy.sh: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --work) work=${2:?}; shift 2 ;;
    --bin) bin=${2:?}; shift 2 ;;
    --modes) modes=${2:?}; shift 2 ;;
    --duration) duration=${2:?}; shift 2 ;;
    --dropout) dropout=${2:?}; shift 2 ;;
    --still-start) still=${2:?}; shift 2 ;;
    --backend) backend=${2:?}; shift 2 ;;
    --python) python=${2:?}; shift 2 ;;
    --no-loop-closing) slam_options+=(--no-loop-closing); run_suffix+="-nolc"; shift ;;
    -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option $1 (see --help)" ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || die "no PRESET:SEED given (see --help)"
for spec in "$@"; do
  [[ $spec =~ ^[a-z]+:[0-9]+$ ]] || die "'$spec' is not PRESET:SEED"
done
for tool in orbgpu-synth orbgpu-slam; do
  [ -x "$bin/$tool" ] || die "$bin/$tool not found (build it, or pass --bin)"
done
if [ -z "$python" ]; then
  if [ -x "$root/build/pyenv/bin/python" ]; then python=$root/build/pyenv/bin/python; else python=python3; fi
fi
"$python" -c "import numpy" 2>/dev/null || die "$python has no numpy (pass --python)"

synth_options=(--duration "$duration")
suffix=""
for interval in $dropout; do synth_options+=(--dropout "$interval"); done
[ -z "$dropout" ] || suffix+="-dropout"
if [ -n "$still" ]; then synth_options+=(--still-start "$still"); suffix+="-still$still"; fi

mkdir -p "$work"
results=$work/results.md
[ -s "$results" ] || "$python" "$here/slam-accuracy-row.py" --header > "$results"

for spec in "$@"; do
  preset=${spec%:*}; seed=${spec#*:}
  name=$preset-$seed-${duration}s$suffix
  sequence=$work/$name
  if [ ! -d "$sequence/mav0" ]; then
    echo "slam-accuracy.sh: generating $name" >&2
    rm -rf "$sequence.tmp"
    "$bin/orbgpu-synth" --out "$sequence.tmp" --preset "$preset" --seed "$seed" "${synth_options[@]}" \
      --quiet > "$sequence.synth.log" 2>&1 || die "orbgpu-synth failed, see $sequence.synth.log"
    mv "$sequence.tmp" "$sequence"
  fi
  label="$preset seed $seed, ${duration} s"
  [ -z "$dropout" ] || label+=", dropout $dropout"
  [ -z "$still" ] || label+=", still start $still s"
  [ -z "$run_suffix" ] || label+=", no loop closing"
  row_options=()
  [ -z "$still" ] || row_options=(--motion-start "$still")
  for mode in $modes; do
    run=$sequence-$mode$run_suffix
    if [ ! -s "$run/stats.json" ]; then
      echo "slam-accuracy.sh: $name, $mode" >&2
      rm -rf "$run" "$run.tmp"
      "$bin/orbgpu-slam" "$sequence" --out "$run.tmp" --mode "$mode" --backend "$backend" \
        --sequential --gt --quiet "${slam_options[@]}" > "$run.log" 2>&1 || die "orbgpu-slam failed, see $run.log"
      mv "$run.tmp" "$run"
    fi
    if [ ! -s "$run/row.md" ]; then
      "$python" "$here/slam-accuracy-row.py" "$sequence" "$run" "$label" "${row_options[@]}" > "$run/row.md"
      cat "$run/row.md" >> "$results"
    fi
    cat "$run/row.md"
  done
done
