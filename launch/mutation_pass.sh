#!/usr/bin/env bash
# The mutation pass: breaks one operator of core/, body/ or evolution/ at a time (the
# mutants of tests/mutation/mutants.txt), rebuilds the tests that should notice,
# runs them and says whether one failed (KILLED) or none did (SURVIVED). A
# survivor is a finding, not a failure of this script: it exits 0 once every
# mutant has run, unless --strict is given.
#
# usage: bash launch/mutation_pass.sh [--strict] [--check] [PATTERN]
#   PATTERN   run only the mutants whose line in mutants.txt matches it (grep -E)
#   --strict  exit 1 when a mutant survives
#   --check   only check that every mutant's original text occurs once
#
# Builds with GCC, Release, into build-mutation/ (under nice: the machine may
# be shared). The tests must pass unmutated first (the baseline); the build is
# then copied to build-mutation-clean/, and after each mutant the source file
# and the build both go back to that state, so that the next mutant rebuilds
# only what its own change touches. The file is restored on every exit, also
# an interrupted one. Logs: build-mutation-logs/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
list="$root/tests/mutation/mutants.txt"
apply="$root/tests/mutation/apply_mutant.py"
build="$root/build-mutation"
clean="$root/build-mutation-clean"
logs="$root/build-mutation-logs"
test_timeout=120   # [s] per test: a mutant that makes a test hang is killed by the timeout

strict=0 check_only=0 pattern=""
for arg in "$@"; do
  case "$arg" in
    --strict) strict=1 ;;
    --check) check_only=1 ;;
    -*) echo "mutation_pass.sh: unknown option $arg" >&2; exit 2 ;;
    *) pattern="$arg" ;;
  esac
done

# mutants.txt: id | file | original text | replacement | test targets | ctest -R regex | what it breaks
ids=() files=() originals=() replacements=() targets=() regexes=() breaks=()
while IFS= read -r line; do
  [[ -z "$line" || "$line" == \#* ]] && continue
  [[ -n "$pattern" ]] && ! grep -Eq -- "$pattern" <<<"$line" && continue
  IFS=$'\x1f' read -r id file original replacement target regex what <<<"${line// | /$'\x1f'}"
  if [[ -z "$what" ]]; then
    echo "mutants.txt: not seven fields separated by ' | ': $line" >&2
    exit 2
  fi
  ids+=("$id") files+=("$file") originals+=("$original") replacements+=("$replacement")
  targets+=("$target") regexes+=("$regex") breaks+=("$what")
done <"$list"
count=${#ids[@]}
if ((count == 0)); then
  echo "mutation_pass.sh: no mutant matches '$pattern'" >&2
  exit 2
fi

for ((i = 0; i < count; ++i)); do
  python3 "$apply" "$root/${files[i]}" "${originals[i]}" "${replacements[i]}" --check ||
    { echo "mutant ${ids[i]}: its original text must occur exactly once" >&2; exit 2; }
done
if ((check_only)); then
  echo "$count mutants, each original text found once"
  exit 0
fi

# The file of the mutant in flight goes back on any exit. Copied without
# keeping its time stamp, it is newer than the mutant's objects, so whatever
# build comes next recompiles it.
saved=$(mktemp)
in_flight=""
restore() {
  if [[ -n "$in_flight" ]]; then
    cp "$saved" "$root/$in_flight"
    echo "restored $in_flight" >&2
  fi
  rm -f "$saved"
}
trap restore EXIT
trap 'exit 130' INT TERM

build_targets() {  # build_targets LOG TARGET...
  local log=$1
  shift
  # shellcheck disable=SC2068  # the targets are one word each
  nice -n 10 cmake --build "$build" -j2 --target "$@" >"$log" 2>&1
}

run_tests() {  # run_tests LOG REGEX
  nice -n 10 ctest --test-dir "$build" -R "$2" -j2 --timeout "$test_timeout" --stop-on-failure \
    --no-tests=error >"$1" 2>&1
}

# The first failing test of a ctest log, and how it failed.
first_failure() {
  grep -E '\*\*\*|Failed|Timeout' "$1" | grep -E 'Test +#' | head -1 |
    sed -E 's/.*Test +#[0-9]+: ([^ ]+).*\*\*\*([A-Za-z]+).*/\1 (\2)/'
}

start=$SECONDS
mkdir -p "$logs"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  nice -n 10 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ >"$logs/configure.log" 2>&1
fi

# baseline: every test the selected mutants run passes unmutated
all_targets=$(printf '%s\n' "${targets[@]}" | tr ' ' '\n' | sort -u | tr '\n' ' ')
# shellcheck disable=SC2086
build_targets "$logs/baseline.build.log" $all_targets ||
  { echo "baseline build failed: $logs/baseline.build.log" >&2; exit 1; }
# each regex apart: CMake's regular expressions allow only a few groups
n=0
while IFS= read -r regex; do
  n=$((n + 1))
  run_tests "$logs/baseline.test.$n.log" "$regex" ||
    { echo "baseline tests fail unmutated: $logs/baseline.test.$n.log" >&2; exit 1; }
done < <(printf '%s\n' "${regexes[@]}" | sort -u)
rm -rf "$clean"
cp -a "$build" "$clean"
echo "baseline: $all_targets pass unmutated ($((SECONDS - start)) s)"

killed=0 survived=0
for ((i = 0; i < count; ++i)); do
  id=${ids[i]} file=${files[i]}
  began=$SECONDS
  cp -p "$root/$file" "$saved"
  in_flight=$file
  python3 "$apply" "$root/$file" "${originals[i]}" "${replacements[i]}"
  # shellcheck disable=SC2086
  if ! build_targets "$logs/$id.build.log" ${targets[i]}; then
    status=KILLED detail="the build failed"
    killed=$((killed + 1))
  elif ! run_tests "$logs/$id.test.log" "${regexes[i]}"; then
    status=KILLED detail="by $(first_failure "$logs/$id.test.log")"
    killed=$((killed + 1))
  else
    status=SURVIVED detail="($(grep -Eo 'out of [0-9]+' "$logs/$id.test.log" | grep -Eo '[0-9]+') tests, none failed)"
    survived=$((survived + 1))
  fi
  # the source with its own time stamp and the build it was built into: as before the mutant
  cp -p "$saved" "$root/$file"
  rm -rf "$build"
  cp -a "$clean" "$build"
  in_flight=""
  printf '%-20s %-9s %s  [%s: %s; %d s]\n' "$id" "$status" "$detail" "$file" "${breaks[i]}" \
    $((SECONDS - began))
done

echo "$count mutants: $killed killed, $survived survived ($((SECONDS - start)) s)"
if ((strict && survived > 0)); then exit 1; fi
exit 0
