#!/usr/bin/env bash
# Bounded libFuzzer run of the rovercosim fuzz targets (scenario, samples, mcap).
# Configures a separate clang build (CC=clang CXX=clang++, ROVERCOSIM_FUZZ=ON, libraries
# instrumented with -fsanitize=fuzzer-no-link,address,undefined), builds the fuzzers and runs
# each for BUDGET seconds on a copy of the committed corpus. Fails on any crash, hang (an input
# slower than 10 s), sanitizer report, leak or out-of-memory (> 2 GB); the input that failed is
# kept as WORK_DIR/artifacts/<target>-crash-..., reproduce with: <fuzzer binary> <artifact>.
# Skips (exit 0, "fuzz: SKIP ...") only when clang or libFuzzer is not installed.
#
# With --units it fuzzes nothing: it builds the unit-test executables in the same tree (the
# libraries are the fuzzers' instrumented ones) and runs each once under AddressSanitizer, its
# leak check and UndefinedBehaviorSanitizer; any report fails it.
#
# Usage: tests/fuzz/run_fuzz.sh [--budget S] [--build-dir DIR] [--work-dir DIR] [--jobs N]
#                               [--keep-corpus] [--units] [TARGET...]
#   --budget S      seconds per target (default 20; env FUZZ_BUDGET_S)
#   --build-dir DIR clang build tree (default build-fuzz-clang in the project root)
#   --work-dir DIR  corpus copies, new inputs and crash artifacts (default DIR/../fuzz-work)
#   --keep-corpus   merge new interesting inputs back into tests/fuzz/corpus/<target>
#   TARGET          scenario, samples, mcap (default: all)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
budget="${FUZZ_BUDGET_S:-20}"
build_dir="$root/build-fuzz-clang"
work_dir=""
jobs="${JOBS:-$(nproc)}"
keep_corpus=0
units=0
targets=()
while (($#)); do
  case "$1" in
    --budget) budget="$2"; shift 2 ;;
    --build-dir) build_dir="$2"; shift 2 ;;
    --work-dir) work_dir="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --keep-corpus) keep_corpus=1; shift ;;
    --units) units=1; shift ;;
    -h|--help) sed -n '2,23p' "${BASH_SOURCE[0]}"; exit 0 ;;
    scenario|samples|mcap) targets+=("$1"); shift ;;
    *) echo "run_fuzz: unknown argument '$1' (allowed: --budget S, --build-dir DIR, --work-dir DIR, --jobs N, --keep-corpus, --units, scenario|samples|mcap)" >&2; exit 2 ;;
  esac
done
((${#targets[@]})) || targets=(scenario samples mcap)
[[ "$budget" =~ ^[0-9]+$ ]] && ((budget >= 1)) || { echo "run_fuzz: --budget must be a whole number of seconds >= 1, got '$budget'" >&2; exit 2; }
[ -n "$work_dir" ] || work_dir="$(dirname "$build_dir")/fuzz-work"

if ! command -v clang >/dev/null || ! command -v clang++ >/dev/null; then
  echo "fuzz: SKIP: clang/clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)"
  exit 0
fi
probe="$(mktemp -d)"
trap 'rm -rf "$probe"' EXIT
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' >"$probe/p.cpp"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" 2>"$probe/err"; then
  echo "fuzz: SKIP: clang cannot link libFuzzer (Debian: apt-get install libclang-rt-14-dev): $(head -c 300 "$probe/err")"
  exit 0
fi

# Libraries get coverage + sanitizers through the global flags; the fuzzers add -fsanitize=fuzzer.
# UB aborts (no recovery) so libFuzzer sees it as a crash.
san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
echo "fuzz: configuring $build_dir (clang, ROVERCOSIM_FUZZ=ON)"
CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DROVERCOSIM_FUZZ=ON -DROVERCOSIM_BUILD_BENCH=OFF -DROVERCOSIM_BUILD_TESTS=ON \
  -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >"$build_dir.configure.log" 2>&1 \
  || { cat "$build_dir.configure.log" >&2; echo "run_fuzz: configure failed" >&2; exit 1; }
# Leak checks need ptrace-like access some sandboxes deny; LSan then reports "LeakSanitizer
# has encountered a fatal error", which we treat as a failure too (not silently ignored).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
if ((units)); then
  # The GoogleTest executables of the libraries (not the multi-process tests: those run in the
  # normal build). A leak inside a DDS vendor's own library at exit would be theirs, not ours.
  unit_tests=(messages_tests terrain_tests plant_tests controller_tests telemetry_unit_tests mcap_tests
              runtime_tests transport_tests distributed_tests)
  echo "fuzz: building the unit tests with the sanitizers (-j$jobs): ${unit_tests[*]}"
  unit_targets=()
  for t in "${unit_tests[@]}"; do unit_targets+=(--target "$t"); done
  cmake --build "$build_dir" -j "$jobs" "${unit_targets[@]}" >"$build_dir.units.log" 2>&1 \
    || { tail -50 "$build_dir.units.log" >&2; echo "run_fuzz: unit-test build failed (log: $build_dir.units.log)" >&2; exit 1; }
  mkdir -p "$work_dir"
  status=0
  for t in "${unit_tests[@]}"; do
    bin="$(find "$build_dir" -name "$t" -type f -perm -u+x | head -1)"
    [ -n "$bin" ] || { echo "fuzz: unit test $t not built" >&2; status=1; continue; }
    log="$work_dir/$t.sanitized.log"
    asan="$ASAN_OPTIONS"
    # Fast DDS 2.9's own RTPSReader::~RTPSReader deletes a 64-byte object through a 56-byte
    # type (new-delete-type-mismatch inside libfastrtps, reached from delete_datareader); the
    # check stays on for every other executable.
    [ "$t" = transport_tests ] && asan="$asan:new_delete_type_mismatch=0"
    if (cd "$(dirname "$bin")" && ASAN_OPTIONS="$asan" "$bin" --gtest_brief=1) >"$log" 2>&1; then
      echo "fuzz: $t clean under ASan+LSan+UBSan: $(grep -Eo '[0-9]+ tests? from [0-9]+ test suites? ran' "$log" | tail -1)"
    else
      status=1
      echo "fuzz: $t FAILED under the sanitizers (log $log):" >&2
      grep -E 'ERROR|SUMMARY|runtime error|FAILED' "$log" | head -30 >&2 || true
      tail -30 "$log" >&2
    fi
  done
  exit "$status"
fi
echo "fuzz: building ${targets[*]/#/fuzz_} (-j$jobs)"
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "fuzz_$t"); done
cmake --build "$build_dir" -j "$jobs" "${build_targets[@]}" >"$build_dir.build.log" 2>&1 \
  || { tail -50 "$build_dir.build.log" >&2; echo "run_fuzz: build failed (log: $build_dir.build.log)" >&2; exit 1; }

# Largest input per target [bytes]: scenarios are a few KiB of JSON, a sample at most
# 1 + 1 + 8 + 8 + 147 * 9 bytes, MCAP seeds a few KiB.
declare -A max_len=([scenario]=8192 [samples]=1400 [mcap]=16384)
status=0
for t in "${targets[@]}"; do
  bin="$build_dir/tests/fuzz/fuzz_$t"
  corpus="$work_dir/corpus/$t"
  artifacts="$work_dir/artifacts"
  mkdir -p "$corpus" "$artifacts"
  echo "fuzz: $t for ${budget}s (corpus $here/corpus/$t, new inputs in $corpus)"
  log="$work_dir/$t.log"
  extra=()
  [ -f "$here/$t.dict" ] && extra+=(-dict="$here/$t.dict")
  if "$bin" -max_total_time="$budget" -timeout=10 -rss_limit_mb=2048 -max_len="${max_len[$t]}" \
       -print_final_stats=1 -artifact_prefix="$artifacts/$t-" "${extra[@]}" \
       "$corpus" "$here/corpus/$t" >"$log" 2>&1; then
    echo "fuzz: $t clean: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') runs," \
         "$(grep -E '^stat::new_units_added' "$log" | awk '{print $2}') new inputs," \
         "$(grep -Eo 'cov: [0-9]+' "$log" | tail -1)"
    if ((keep_corpus)); then
      "$bin" -merge=1 -max_len="${max_len[$t]}" "$here/corpus/$t" "$corpus" >>"$log" 2>&1
      echo "fuzz: $t corpus merged into $here/corpus/$t ($(ls "$here/corpus/$t" | wc -l) files)"
    fi
  else
    status=1
    echo "fuzz: $t FAILED (log $log):" >&2
    grep -E 'ERROR|SUMMARY|fuzz_|Test unit written|==[0-9]+==' "$log" | head -30 >&2 || true
    tail -40 "$log" >&2
  fi
done
exit "$status"
