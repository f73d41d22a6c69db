#!/usr/bin/env bash
# sim_box2d rejects bad input with a message naming it and its exit status (2: a bad option
# or value, 1: an unreadable or malformed file).
#   bash cli_bad_input.sh SIM_BINARY DEMO.csv
set -u
SIM=$1
DEMO=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
head -c 400 "$DEMO" >"$TMP/corrupt.cpgmodel"           # not a model at all
sed 's/^0.05000,\([^,]*\),[^,]*,/0.05000,\1,1e308,/' "$DEMO" >"$TMP/huge.csv"    # hip 1e308 deg
printf 'libcpg-model 1\nn_basis 25\njoint hip y_m 0 w 1 2\n' >"$TMP/cut.cpgmodel"
fails=0
# expect STATUS ARGS... -- MESSAGE: exit STATUS and MESSAGE on stderr; --demo DEMO is
# added unless ARGS name a --model or --demo (the default demo path is relative to the
# repository root)
expect() {
  local want=$1 args=() msg
  shift
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  msg=$2
  [[ " ${args[*]} " == *" --model "* || " ${args[*]} " == *" --demo "* ]] || args+=(--demo "$DEMO")
  local err rc
  err=$("$SIM" --quiet --duration 0.1 "${args[@]}" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qF -- "$msg" <<<"$err"; then
    echo "FAIL: ${args[*]}: exit $rc, stderr '$err' (want $want and '$msg')"
    fails=$((fails + 1))
  fi
}
expect 2 --duration -1 -- "--duration must be in [0, 1e6] s"
expect 2 --duration inf -- "--duration must be in [0, 1e6] s"
expect 2 --duration 1x -- "not a number"
expect 2 --K 2 -- "K = 2: must be in [0, 1]"
expect 2 --omega0 nan -- "omega0 = nan"
expect 2 --omega0 0 -- "omega0 = 0"
expect 2 --tau-max -3 -- "tau_max = -3"
expect 2 --friction nan -- "friction = nan"
expect 2 --iterations 8,3x -- "--iterations V,P"
expect 2 --iterations 0,3 -- "iterations must be"
expect 2 --contact soft -- "--contact rigid|penalty"
expect 2 --substeps 2.5 -- "--substeps needs an integer"
expect 2 --contact penalty --contact-k 0 -- "contact_k = 0"
expect 2 --contact penalty --contact-c nan -- "contact_c = nan"
expect 2 --contact-ct -1 -- "contact_ct = -1"
expect 2 --iterations 8,2000000000 -- "iterations must be"
expect 2 --torso loose -- "--torso locked|free"
expect 2 --scale 0.01 -- "linear slop"                 # Box2D would abort (area assertion)
expect 2 --scale 1e30 -- "scale must be in (0, 100]"   # Box2D would abort (inertia assertion)
expect 2 --foot-radius 0.0999 -- "linear slop"
expect 1 --model /nonexistent/m.cpgmodel -- "cannot open model '/nonexistent/m.cpgmodel'"
expect 1 --model "$TMP/corrupt.cpgmodel" -- "first line must be 'libcpg-model 1'"
expect 1 --model "$TMP/cut.cpgmodel" -- "cut.cpgmodel': joint hip has 2 weights, expected 50"
expect 1 --demo /nonexistent/d.csv -- "cannot open demo CSV"
expect 1 --demo "$TMP/huge.csv" -- "huge.csv': hip_deg = 1e308 is beyond +-360 deg"
expect 2 --model "$TMP/cut.cpgmodel" --demo "$DEMO" -- "give --demo or --model, not both"
expect 2 --no-such-option -- "unknown option"
expect 1 --summary /nonexistent/s.json -- "cannot write '/nonexistent/s.json'"
[ "$fails" -eq 0 ] && echo "cli_bad_input: all rejected" || exit 1
