# Shared by the CLI regression scripts (sourced; tests/cli/lib is not a test itself).
# fail MESSAGE: counts a failure in $failures and prints it.
# run NAME EXPECTED_RC FRAGMENT OUTPUT... -- COMMAND...: the exit code, a message on stderr
# containing FRAGMENT (when non-zero), no signal, and none of the OUTPUT files (nor .partial)
# left behind. With RUN_FRESH_OUT=1, out.h5 and its partial are removed before each command;
# with RUN_NO_NAN=1, a successful command must not print "nan".
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

run() {
  local name=$1 want=$2 fragment=$3
  shift 3
  local outputs=()
  while [ "$1" != "--" ]; do outputs+=("$1"); shift; done
  shift
  [ "${RUN_FRESH_OUT:-0}" = 1 ] && rm -f out.h5 out.h5.partial
  timeout -k 5 60 "$@" >"$name.stdout" 2>"$name.stderr"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    fail "$name: exit code $rc, expected $want: $(head -c 400 "$name.stderr")"
    return
  fi
  if [ "$want" -ne 0 ]; then
    [ -s "$name.stderr" ] || fail "$name: no message on stderr"
    grep -qF -- "$fragment" "$name.stderr" ||
      fail "$name: message lacks '$fragment': $(head -c 400 "$name.stderr")"
    for o in "${outputs[@]}"; do
      [ ! -e "$o" ] || fail "$name: output $o left behind"
      [ ! -e "$o.partial" ] || fail "$name: $o.partial left behind"
    done
  fi
  if [ "$want" -eq 0 ] && [ "${RUN_NO_NAN:-0}" = 1 ] && grep -qi -w 'nan' "$name.stderr"; then
    fail "$name: prints nan: $(cat "$name.stderr")"
  fi
}
