#!/usr/bin/env bash
# The CI-sized fuzzing run (docs/fuzzing.md): every target of a SENSEGRAPH_FUZZ build executes
# its whole seed corpus once (a reproducer of a fixed finding that crashes again fails the
# run), then mutates it for a bounded time. New inputs and any crash go to a scratch directory,
# never into tests/fuzz/corpus; a crash's input is kept in $FUZZ_ARTIFACTS (default: a temp
# directory, printed) so CI can upload it.
#
#   tests/fuzz/run_corpus.sh BUILD_DIR [SECONDS_PER_TARGET]   (default 20; 0: corpus only)
set -euo pipefail

build="${1:?usage: $0 BUILD_DIR [SECONDS_PER_TARGET]}"
seconds="${2:-20}"
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
artifacts="${FUZZ_ARTIFACTS:-$(mktemp -d -t sensegraph-fuzz.XXXXXX)}"
mkdir -p "$artifacts"

# target max_len [seed files]: JSON and XML files up to 64 KiB, one-line specs and scripts up
# to 16 KiB. Seed files are test data kept outside the corpus (one copy, used by the tests too;
# the same as the SEEDS of tests/fuzz/CMakeLists.txt), relative to the repository.
targets=(
  "motion 65536"
  "webots_motion 65536"
  "robot_urdf 65536 tests/core/data/two_links.urdf"
  "robot_side_file 65536"
  "graph 65536"
  "condition 16384"
  "ui_script 16384"
)

# Leaks are findings too; a UBSan report must fail the run (the build already makes it fatal).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# fuzz_one NAME MAX_LEN [SEED_FILES]: the corpus run, then the mutation run, of one target.
# Its report goes to $artifacts/NAME.report (printed whole at the end, so that targets run
# side by side do not interleave their lines), its exit status to $artifacts/NAME.status.
fuzz_one() {
  local name="$1" max_len="$2" seed_files="${3:-}"
  local exe="$build/tests/fuzz/fuzz_$name" corpus="$here/corpus/$name" dict="$here/fuzz_$name.dict"
  local report="$artifacts/$name.report" ok=0
  local common=(-max_len="$max_len" -timeout=10 -rss_limit_mb=2048
                -artifact_prefix="$artifacts/$name-" -print_final_stats=1)
  if [ -n "$seed_files" ]; then
    local seeds="" f
    for f in $seed_files; do seeds="${seeds:+$seeds,}$root/$f"; done
    common+=(-seed_inputs="$seeds")
  fi
  {
    echo "== fuzz_$name: corpus"
    if ! "$exe" "${common[@]}" -runs=0 "$corpus" >"$artifacts/$name-corpus.log" 2>&1; then
      tail -n 40 "$artifacts/$name-corpus.log"
      echo "FAILED: $name (corpus)"
      return 1
    fi
    grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)' "$artifacts/$name-corpus.log" | tail -n 1 || true
    if [ "$seconds" -gt 0 ]; then
      echo "== fuzz_$name: ${seconds}s of mutation"
      local scratch
      scratch="$(mktemp -d -t "sensegraph-fuzz-$name.XXXXXX")"
      # The scratch directory comes first: libFuzzer adds new inputs to the first corpus only.
      if ! "$exe" "${common[@]}" -dict="$dict" -max_total_time="$seconds" "$scratch" "$corpus" \
          >"$artifacts/$name-fuzz.log" 2>&1; then
        tail -n 40 "$artifacts/$name-fuzz.log"
        echo "FAILED: $name (mutation)"
        ok=1
      else
        grep -E '^#[0-9]+[[:space:]]+DONE' "$artifacts/$name-fuzz.log" | tail -n 1 || true
      fi
      rm -rf "$scratch"
    fi
    return $ok
  } >"$report" 2>&1
}

for entry in "${targets[@]}"; do
  read -r name _ <<<"$entry"
  exe="$build/tests/fuzz/fuzz_$name"
  [ -x "$exe" ] || { echo "missing $exe (configure with the 'fuzz' preset)" >&2; exit 2; }
done

# The targets are independent: FUZZ_JOBS of them at a time (default: the machine's cores),
# each for the same SECONDS_PER_TARGET as when they ran one after another.
parallel="${FUZZ_JOBS:-$(nproc)}"
for entry in "${targets[@]}"; do
  read -r name max_len seed_files <<<"$entry"
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
  (
    status=0
    fuzz_one "$name" "$max_len" "${seed_files:-}" || status=$?
    echo "$status" >"$artifacts/$name.status"
  ) &
done
wait
failed=()
for entry in "${targets[@]}"; do
  read -r name _ <<<"$entry"
  cat "$artifacts/$name.report"
  [ "$(cat "$artifacts/$name.status" 2>/dev/null)" = 0 ] || failed+=("$name")
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found problems in: ${failed[*]}; inputs and logs in $artifacts" >&2
  exit 1
fi
echo "all fuzz targets passed; logs in $artifacts"
