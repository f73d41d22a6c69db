#!/usr/bin/env bash
# sim_box2d rejects bad input with a message naming it and a non-zero exit.
#   bash cli_bad_input.sh SIM_BINARY DEMO.csv
set -u
SIM=$1
DEMO=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
head -c 400 "$DEMO" >"$TMP/corrupt.cpgmodel"           # not a model at all
printf 'libcpg-model 1\nn_basis 25\njoint hip y_m 0 w 1 2\n' >"$TMP/cut.cpgmodel"
fails=0
# expect ARGS... -- MESSAGE: exit status != 0 and MESSAGE on stderr; --demo DEMO is
# added unless ARGS name a --model or --demo (the default demo path is relative to the
# repository root)
expect() {
  local args=() msg
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  msg=$2
  [[ " ${args[*]} " == *" --model "* || " ${args[*]} " == *" --demo "* ]] || args+=(--demo "$DEMO")
  local err rc
  err=$("$SIM" --quiet --duration 0.1 "${args[@]}" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -eq 0 ] || ! grep -qF -- "$msg" <<<"$err"; then
    echo "FAIL: ${args[*]}: exit $rc, stderr '$err' (want non-zero and '$msg')"
    fails=$((fails + 1))
  fi
}
expect --duration -1 -- "--duration must be in [0, 1e6] s"
expect --duration inf -- "--duration must be in [0, 1e6] s"
expect --duration 1x -- "not a number"
expect --K 2 -- "K = 2: must be in [0, 1]"
expect --omega0 nan -- "omega0 = nan"
expect --omega0 0 -- "omega0 = 0"
expect --tau-max -3 -- "tau_max = -3"
expect --friction nan -- "friction = nan"
expect --iterations 8,3x -- "--iterations V,P"
expect --iterations 0,3 -- "iterations must be"
expect --torso loose -- "--torso locked|free"
expect --model /nonexistent/m.cpgmodel -- "cannot open model '/nonexistent/m.cpgmodel'"
expect --model "$TMP/corrupt.cpgmodel" -- "first line must be 'libcpg-model 1'"
expect --model "$TMP/cut.cpgmodel" -- "cut.cpgmodel': joint hip has 2 weights, expected 50"
expect --demo /nonexistent/d.csv -- "cannot open demo CSV"
expect --model "$TMP/cut.cpgmodel" --demo "$DEMO" -- "give --demo or --model, not both"
expect --no-such-option -- "unknown option"
expect --summary /nonexistent/s.json -- "cannot write '/nonexistent/s.json'"
[ "$fails" -eq 0 ] && echo "cli_bad_input: all rejected" || exit 1
