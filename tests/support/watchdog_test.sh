#!/usr/bin/env bash
# The watchdog ends a hung test with its name and every thread's stack: the self-test binary's
# test sleeps 60 s, the watchdog's limit is 1 s; it must abort within 30 s, name the test and
# print the hung test's frame.
#   watchdog_test.sh SELFTEST_BINARY
set -uo pipefail
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
start=$SECONDS
ROVERCOSIM_WATCHDOG_SELFTEST=1 ROVERCOSIM_TEST_WATCHDOG_S=1 timeout 30 "$1" >"$out" 2>&1
code=$?
elapsed=$((SECONDS - start))
fail() { cat "$out"; echo "FAIL: $*"; exit 1; }
[ "$code" -eq 134 ] || fail "exit $code after $elapsed s, expected 134 (SIGABRT from the watchdog; 124: not stopped)"
grep -q '^watchdog: Watchdog.HangsWhenAsked still running after 1 s' "$out" || fail "the watchdog did not name the test"
grep -q 'Watchdog_HangsWhenAsked_Test::TestBody' "$out" || fail "no stack with the hung test's frame"
echo "PASS: the watchdog stopped the hung test after $elapsed s with its stacks"
