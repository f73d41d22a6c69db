#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# sim_box2d refuses bad input with a message naming it and its exit status (2: a bad option
# or value, 1: an unreadable or malformed model or an unwritable output), never a crash.
#   bash cli_bad_input.sh SIM_BINARY MODEL.cpgmodel
set -u
SIM=$1
MODEL=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
head -c 400 "$MODEL" >"$TMP/cut.cpgmodel"                                   # truncated
printf 'hello\n' >"$TMP/corrupt.cpgmodel"                                    # not a model
# a format-2 model edited on purpose is resealed (its crc32 recomputed, zlib's CRC-32),
# so the value checks fire, not the checksum
reseal() {
  python3 -c 'import sys, zlib
t = open(sys.argv[1], "rb").read(); i = t.find(b"\ncrc32 ")
if i >= 0: t = t[:i + 7] + b"%08x" % zlib.crc32(t[:i + 1]) + t[i + 15:]
open(sys.argv[1], "wb").write(t)' "$1"
}
sed 's/^\(joint hip y_m [^ ]* w\) [^ ]*/\1 nan/' "$MODEL" >"$TMP/nan.cpgmodel"  # a NaN weight
sed 's/^\(joint hip y_m [^ ]* w\) [^ ]*/\1 1e300/' "$MODEL" >"$TMP/huge.cpgmodel" # inf as float
reseal "$TMP/nan.cpgmodel"; reseal "$TMP/huge.cpgmodel"
# format 2 with a crc over the body, then one weight changed after the crc was computed
python3 - "$MODEL" "$TMP" <<'PY'
import sys, zlib
text = open(sys.argv[1]).read().replace("libcpg-model 1", "libcpg-model 2", 1)
body = text[: text.rindex("end\n")]
good = body + "crc32 %08x\nend\n" % zlib.crc32(body.encode())
open(sys.argv[2] + "/v2.cpgmodel", "w").write(good)
i = good.index(" w ") + 3
open(sys.argv[2] + "/flip.cpgmodel", "w").write(good[:i] + ("9" if good[i] != "9" else "8") + good[i + 1:])
PY
head -c 3000 /dev/urandom >"$TMP/random.cpgmodel"
fails=0
# expect STATUS ARGS... -- MESSAGE: exit STATUS and MESSAGE on stderr
expect() {
  local want=$1 args=() msg
  shift
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  msg=$2
  [[ " ${args[*]} " == *" --model "* ]] || args+=(--model "$MODEL")
  local err rc
  err=$("$SIM" --quiet --duration 0.1 "${args[@]}" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qF -- "$msg" <<<"$err"; then
    echo "FAIL: ${args[*]}: exit $rc, stderr '$err' (want $want and '$msg')"
    fails=$((fails + 1))
  fi
}
# the walk's own bounds: duration, dt and the tick count
expect 2 --duration -1 -- "--duration must be in [0, 1000000000 ticks x dt] s"
expect 2 --duration inf -- "--duration must be in"
expect 2 --duration 1e300 -- "--duration must be in"
expect 2 --duration 1x -- "not a number"
expect 2 --dt 1e-5 --duration 1e5 -- "--duration must be in [0, 1000000000 ticks x dt] s"
expect 2 --dt 1e-300 -- "dt_s = 1e-300: must be finite and in [1e-05, inf] s"
expect 2 --dt 1e-12 --duration 1 -- "dt_s = 1e-12"
expect 2 --dt nan -- "dt_s = nan"
expect 2 --dt 0.05 -- "dt_s = 0.05: must be at most libcpg's dt_max 0.02"
# controller settings: libcpg's rule, named
expect 2 --K 2 -- "libcpg refuses K = 2 (cpg_controller_init:"
expect 2 --omega0 nan -- "omega0_rad_s = nan: must be finite"
expect 2 --omega0 0 -- "libcpg refuses omega0_rad_s = 0"
expect 2 --tau-max -3 -- "libcpg refuses tau_max_Nm = -3"
expect 2 --phase-coupling 51 -- "libcpg refuses phase_coupling_per_s = 51"
expect 2 --phase-coupling -1 -- "libcpg refuses phase_coupling_per_s = -1"
expect 2 --level-gain 1.5 -- "libcpg refuses level_gain = 1.5"
expect 2 --level-gain -0.1 -- "libcpg refuses level_gain = -0.1"
expect 2 --level-offset-max 0.6 -- "libcpg refuses level_offset_max_rad = 0.6"
expect 2 --kd -0.1 -- "libcpg refuses kd_Nms_per_rad = -0.1"
expect 2 --startup inf -- "startup_duration_s = inf: must be finite"
expect 2 --kp-hip 1e39 -- "kp_hip_Nm_per_rad = 1e+39: must be finite"
# robot settings: the Box2D robot's rule
expect 2 --friction nan -- "friction must be finite"
expect 2 --torso-mass 0 -- "torso_mass must be finite and > 0 kg"
expect 2 --thigh-com 0.5 -- "thigh_com must be in [0, l_thigh] m"
expect 2 --init-knee -1 -- "standing posture"
expect 2 --iterations 8,3x -- "--iterations V,P"
expect 2 --iterations 0,3 -- "iterations must be"
expect 2 --iterations 8,2000000000 -- "iterations must be"
expect 2 --contact soft -- "--contact rigid|penalty"
expect 2 --substeps 2.5 -- "--substeps needs an integer"
expect 2 --contact penalty --contact-k 0 -- "penalty contact needs contact_k > 0"
expect 2 --contact penalty --contact-c nan -- "penalty contact needs"
expect 2 --contact-ct -1 -- "penalty contact needs"
expect 2 --torso loose -- "--torso locked|free"
expect 2 --scale 0.01 -- "linear slop"                 # Box2D would abort (area assertion)
expect 2 --scale 1e30 -- "scale must be in (0, 100]"   # Box2D would abort (inertia assertion)
expect 2 --foot-radius 0.0999 -- "linear slop"
# the sim's own settings and the option syntax
expect 2 --seed -1 -- "--seed needs an integer"
expect 2 --seed 1.5 -- "--seed needs an integer"
expect 2 --init-noise 2 -- "init_noise_rad = 2: must be finite and in [0, 1] rad"
expect 2 --ym-hip abc -- "--ym-hip: not a number or 'sym'"
expect 2 --model "$MODEL" --kp-hip -- "--kp-hip needs a value"
expect 2 --no-such-option -- "unknown option"
expect 2 --demo "$TMP/x.csv" -- "python -m cpg fit $TMP/x.csv --out M.cpgmodel"
# sensors, disturbances and robot variations: the sim's ranges, nothing walked
expect 2 --push 6 -- "push_impulse_Ns = 6: must be finite and in [-5, 5] N s"
expect 2 --push nan -- "push_impulse_Ns = nan"
expect 2 --push-time -1 -- "push_time_s = -1"
expect 2 --push-phase 7 -- "push_phase_rad = 7"
expect 2 --push-leg middle -- "--push-leg left|right"
expect 2 --slope 25 -- "slope_deg = 25: must be finite and in [-20, 20] deg"
expect 2 --slope -inf -- "slope_deg = -inf"
expect 2 --step-height 0.15 -- "step_height_m = 0.15: must be finite and in [-0.1, 0.1] m"
expect 2 --rough 0.1 -- "rough_height_m = 0.1"
expect 2 --rough-segment 0 -- "rough_segment_m = 0"
expect 2 --terrain-at 0 -- "terrain_at_m = 0"
expect 2 --contact penalty --slope 2 -- "needs the rigid contact"
expect 2 --angle-noise -0.01 -- "angle_noise_rad = -0.01"
expect 2 --velocity-noise 100 -- "velocity_noise_rad_s = 100"
expect 2 --contact-miss 1.5 -- "contact_miss = 1.5"
expect 2 --contact-chatter -1 -- "contact_chatter_per_s = -1"
expect 2 --contact-stuck 2 -- "contact_stuck = 2"
expect 2 --contact-stuck-time 20 -- "contact_stuck_s = 20"
expect 2 --encoder-offset 0.6,0 -- "encoder_offset_rad = 0.6"
expect 2 --encoder-offset 0.01,0.02,0.03 -- "--encoder-offset H,K|LH,LK,RH,RK (2 or 4 numbers)"
expect 2 --encoder-offset 0.01,x -- "(2 or 4 numbers)"
expect 2 --leg-scale 0.3 -- "leg_scale = 0.3: must be finite and in [0.5, 2]"
expect 2 --mass-scale 0 -- "mass_scale = 0"
expect 2 --sensor-seed -3 -- "--sensor-seed needs an integer"
# model files
expect 1 --model /nonexistent/m.cpgmodel -- "cannot open model '/nonexistent/m.cpgmodel'"
expect 1 --model "$TMP" -- "model '$TMP'"
expect 1 --model "$TMP/corrupt.cpgmodel" -- "not a libcpg model file"
expect 1 --model "$TMP/random.cpgmodel" -- "model '$TMP/random.cpgmodel'"
expect 1 --model "$TMP/cut.cpgmodel" -- "cut.cpgmodel': missing 'end' line (truncated file?)"
expect 1 --model "$TMP/nan.cpgmodel" -- "joint hip w: non-finite number 'nan'"
expect 1 --model "$TMP/huge.cpgmodel" -- "huge.cpgmodel': h, alpha_z, beta_z and every weight must be finite"
expect 1 --model "$TMP/flip.cpgmodel" -- "crc32 mismatch"
# outputs are checked before the walk
expect 1 --summary /nonexistent/s.json -- "cannot write '/nonexistent/s.json'"
expect 1 --log /nonexistent/l.csv -- "cannot write log '/nonexistent/l.csv'"
# a good format 2 model walks
if ! "$SIM" --quiet --duration 0.1 --model "$TMP/v2.cpgmodel" >/dev/null; then
  echo "FAIL: the format 2 model was refused"
  fails=$((fails + 1))
fi
[ "$fails" -eq 0 ] && echo "cli_bad_input: all rejected" || exit 1
