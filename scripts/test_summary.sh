#!/usr/bin/env bash
# test_summary.sh DIR NAME... -- the last lines `make test` prints: one line
# per test program (its exit code, from DIR/NAME.rc) and, for each that
# failed, the lines of its output (DIR/NAME.out) that say why: Check's
# failure lines (file:line:F/E:...), sanitizer reports, "not ok" lines of
# the script tests.  A CI log that keeps only its tail still names the
# failure.
dir=$1; shift
bad=()
line="== summary:"
for t in "$@"; do
  rc=$(cat "$dir/$t.rc" 2>/dev/null || echo missing)
  if [ "$rc" = 0 ]; then line+=" $t ok,"; else line+=" $t FAILED (exit $rc),"; bad+=("$t"); fi
done
echo "${line%,}"
for t in "${bad[@]}"; do
  echo "== $t failed; why (from $dir/$t.out):"
  grep -a -E ':[0-9]+:[FE]:|ERROR: [A-Za-z]*Sanitizer|runtime error:|not ok|FAIL|Error|error:|problem\(s\)|Killed|Aborted' \
    "$dir/$t.out" 2>/dev/null | grep -v -E 'Failures: 0, Errors: 0' | tail -8 | cut -c1-600
done
[ ${#bad[@]} -eq 0 ] # the exit status of `make test`
