#!/usr/bin/env bash
# Bad input never crashes, never half-runs (issue 13). Usage: bad_input_test.sh CASE PILSIM
# Every case asserts exit status 2 (or 130/143 for a signal), a message naming the file and
# the field, and that nothing is written into --out.
set -u
case_name=$1
pilsim=$2
corpus=tests/data/bad_scenarios
scene=assets/scenes/table_assembly.json
sym=(--world symbolic --perception oracle)
tmp=$(mktemp -d)
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# expect_bad NAME FRAGMENT CMD...: exit 2, stderr names NAME and holds FRAGMENT, is short,
# and $tmp/o was not created
expect_bad() {
  local name=$1 frag=$2
  shift 2
  rm -rf "$tmp/o"
  timeout 60 "$@" > "$tmp/stdout" 2> "$tmp/err"
  local rc=$?
  [ $rc -eq 2 ] || fail "$* -> exit $rc, expected 2: $(head -c 600 "$tmp/err")"
  grep -qF -- "$name" "$tmp/err" || fail "$* -> the message does not name $name: $(head -c 600 "$tmp/err")"
  grep -qF -- "$frag" "$tmp/err" || fail "$* -> the message lacks '$frag': $(head -c 600 "$tmp/err")"
  [ "$(wc -c < "$tmp/err")" -lt 2000 ] || fail "$* -> $(wc -c < "$tmp/err") bytes on stderr"
  [ ! -e "$tmp/o" ] || fail "$* -> wrote $tmp/o"
}

case "$case_name" in
corpus)
  # every file of the corpus is listed with what its message must say, and the reverse
  listed=$(grep -v '^#' "$corpus/EXPECTED.tsv" | cut -f1 | sort)
  present=$(cd "$corpus" && ls *.json | sort)
  [ "$listed" = "$present" ] || fail "EXPECTED.tsv and the corpus differ: $(diff <(echo "$listed") <(echo "$present"))"
  n=0
  files=()
  while IFS=$'\t' read -r file frag; do
    case "$file" in '#'*|'') continue ;; esac
    f="$corpus/$file"
    files+=("$f")
    expect_bad "$f" "$frag" "$pilsim" run "$f" --out "$tmp/o"
    # the sweep (symbolic world, oracle: no camera) for the kinds it reads differently
    case "$file" in
      number_*|dup_*|nesting_*|enc_*|range_sweep_*|type_rates_*|type_methods_*|type_reps_*|ref_learnt_*|name_sweep_*)
        expect_bad "$f" "$frag" "$pilsim" sweep "$f" --reps 1 --jobs 1 --out "$tmp/o" ;;
    esac
    n=$((n + 1))
  done < "$corpus/EXPECTED.tsv"
  # one check of them all: each reported on its own line, none stops the others
  "$pilsim" check "${files[@]}" > "$tmp/stdout" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "check of the corpus: exit $rc, expected 2"
  while IFS=$'\t' read -r file frag; do
    case "$file" in '#'*|'') continue ;; esac
    grep -F "pilsim check: $corpus/$file: " "$tmp/err" | grep -qF -- "$frag" \
      || fail "check does not report $file with '$frag'"
  done < "$corpus/EXPECTED.tsv"
  [ "$(wc -l < "$tmp/err")" -eq "$n" ] || fail "check printed $(wc -l < "$tmp/err") lines for $n files"
  [ "$n" -ge 100 ] || fail "only $n corpus files"
  echo "$n corpus files rejected by run and check (and some by sweep)"
  ;;
generated)
  # too large or too special to commit: made here
  python3 -c "print('[' * 100000 + ']' * 100000)" > "$tmp/deep.json"
  expect_bad deep.json "expected at most 64 levels" "$pilsim" run "$tmp/deep.json" --out "$tmp/o"
  python3 -c "print('{\"a\": ' * 100000 + '1' + '}' * 100000)" > "$tmp/deep_objects.json"
  expect_bad deep_objects.json "expected at most 64 levels" "$pilsim" check "$tmp/deep_objects.json"
  python3 -c "print('{\"name\": ' + '[1, ' * 50000 + '1' + ']' * 50000 + '}')" > "$tmp/deep_lists.json"
  expect_bad deep_lists.json "expected at most 64 levels" "$pilsim" run "$tmp/deep_lists.json" --out "$tmp/o"
  # 50 MB: refused by its size, quickly and without printing it back
  python3 -c "import sys; sys.stdout.write('{\"seed\": \"' + 'x' * 50000000 + '\"}')" > "$tmp/huge.json"
  start=$(date +%s)
  expect_bad huge.json "bytes, expected a JSON file of at most" "$pilsim" run "$tmp/huge.json" --out "$tmp/o"
  [ $(($(date +%s) - start)) -le 5 ] || fail "50 MB took $(($(date +%s) - start)) s"
  # 3 MB of a wrongly typed value: taken in, quoted as a short excerpt
  python3 -c "import sys; sys.stdout.write('{\"seed\": \"' + 'x' * 3000000 + '\"}')" > "$tmp/long.json"
  expect_bad long.json "(a string of 3000000 bytes)" "$pilsim" run "$tmp/long.json" --out "$tmp/o"
  # a name of 1.5 MB given twice: the vocabulary quotes it, the message is cut
  python3 -c "n = 'g' * 1500000; print('{\"vocabulary\": {\"gestures\": [\"%s\", \"%s\"], \"actions\": [{\"name\": \"object\", \"gaze\": \"object\"}]}}' % (n, n))" > "$tmp/names.json"
  expect_bad names.json "bytes, cut)" "$pilsim" run "$tmp/names.json" --out "$tmp/o"
  # special files: a folder, a device, a pipe
  mkdir "$tmp/folder.json"
  expect_bad folder.json "is a folder, expected a JSON file" "$pilsim" run "$tmp/folder.json" --out "$tmp/o"
  expect_bad /dev/null "is not a regular file" "$pilsim" run /dev/null --out "$tmp/o"
  expect_bad /dev/zero "is not a regular file" "$pilsim" check /dev/zero
  mkfifo "$tmp/pipe.json"
  expect_bad pipe.json "is not a regular file" "$pilsim" run "$tmp/pipe.json" --out "$tmp/o"
  expect_bad missing.json "no such file" "$pilsim" run "$tmp/missing.json" --out "$tmp/o"
  if [ "$(id -u)" -ne 0 ]; then  # root reads anything
    printf '{}' > "$tmp/locked.json"
    chmod 000 "$tmp/locked.json"
    expect_bad locked.json "cannot open" "$pilsim" run "$tmp/locked.json" --out "$tmp/o"
  fi
  ;;
command_line)
  expect_bad "--seed" "expected a non-negative integer" "$pilsim" run "$scene" "${sym[@]}" --seed -1 --out "$tmp/o"
  expect_bad "--seed" "expected a non-negative integer" "$pilsim" run "$scene" "${sym[@]}" --seed 99999999999999999999 --out "$tmp/o"
  expect_bad "--seed" "expected a non-negative integer" "$pilsim" run "$scene" "${sym[@]}" --seed " 1" --out "$tmp/o"
  expect_bad "--seed" "expected a non-negative integer" "$pilsim" sweep "$scene" --seed -5 --out "$tmp/o"
  expect_bad "--seed" "expected a non-negative integer" "$pilsim" view "$scene" --seed 1x
  expect_bad "--detection-rate" "expected a number in [0, 1]" "$pilsim" run "$scene" "${sym[@]}" --detection-rate nan --out "$tmp/o"
  expect_bad "--detection-rate" "expected a number in [0, 1]" "$pilsim" run "$scene" "${sym[@]}" --detection-rate inf --out "$tmp/o"
  expect_bad "--detection-rate" "expected a number in [0, 1]" "$pilsim" run "$scene" "${sym[@]}" --detection-rate 0.5x --out "$tmp/o"
  expect_bad "--rates" "without empty items" "$pilsim" sweep "$scene" --rates "" --out "$tmp/o"
  expect_bad "--rates" "without empty items" "$pilsim" sweep "$scene" --rates "0.6,,1" --out "$tmp/o"
  expect_bad "--rates" "expected detection rates in [0, 1]" "$pilsim" sweep "$scene" --rates "0.6,nan" --out "$tmp/o"
  expect_bad "--rates" "expected detection rates in [0, 1]" "$pilsim" sweep "$scene" --rates " 0.6" --out "$tmp/o"
  # issue 17: the camera's conditions are noise scales; the oracle's are rates
  expect_bad "--noise-scales" "the camera perception's conditions" "$pilsim" sweep "$scene" --noise-scales 1 --out "$tmp/o"
  expect_bad "--rates" "measures its detection rate" "$pilsim" sweep "$scene" --world physical --perception camera --rates 0.6 --out "$tmp/o"
  expect_bad "--noise-scales" "expected noise scales in [0, 100]" "$pilsim" sweep "$scene" --world physical --perception camera --noise-scales 1,-2 --out "$tmp/o"
  expect_bad "--methods" "without empty items" "$pilsim" sweep "$scene" --methods "" --out "$tmp/o"
  expect_bad "--methods" "expected pil2" "$pilsim" sweep "$scene" --methods "pil2,irl1@ 0.5" --out "$tmp/o"
  expect_bad "--method" "got 'irl1@ 0.5'" "$pilsim" run "$scene" "${sym[@]}" --method "irl1@ 0.5" --out "$tmp/o"
  expect_bad "--method" "expected pil2" "$pilsim" run "$scene" "${sym[@]}" --method "irl1@0.5 " --out "$tmp/o"
  expect_bad "frobnicate" "unknown subcommand 'frobnicate'" "$pilsim" frobnicate
  # the canonical forms still run
  "$pilsim" run "$scene" "${sym[@]}" --method irl1@0.5 --seed 18446744073709551615 \
    --detection-rate 0.8 --out "$tmp/ok" -q || fail "a canonical command line failed"
  grep -q '"method": "irl1@0.5"' "$tmp/ok/metrics.json" || fail "method not recorded"
  grep -q '"seed": 18446744073709551615' "$tmp/ok/metrics.json" || fail "seed not recorded"
  ;;
check_every_file)
  # a bad file among good ones: every file is checked and reported, the status is 2
  printf '{"seed": 1e400}' > "$tmp/a_overflow.json"
  printf '{"seed": 1, "seed": 2}' > "$tmp/c_duplicate.json"
  cat > "$tmp/b_good.json" <<'JSON'
{"expect": {"all_legs_delivered": true}}
JSON
  "$pilsim" check "$tmp/a_overflow.json" "$tmp/b_good.json" "$tmp/c_duplicate.json" \
    > "$tmp/stdout" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "exit $rc, expected 2"
  grep -q "check $tmp/b_good.json: passed 1/1" "$tmp/stdout" || fail "good file not checked: $(cat "$tmp/stdout")"
  grep -q "a_overflow.json: /seed: expected a number within a double's range" "$tmp/err" || fail "$(cat "$tmp/err")"
  grep -q "c_duplicate.json: /seed: duplicate key" "$tmp/err" || fail "$(cat "$tmp/err")"
  ;;
out_checked_first)
  # --out is checked before the episode runs: the default scenario (the physical world with
  # the camera, about 4 s on a 2-core machine) stops at once
  touch "$tmp/file"
  start=$(date +%s)
  expect_bad "--out" "exists and is not a folder" "$pilsim" run "$scene" --out "$tmp/file"
  expect_bad "--out" "is not a folder" "$pilsim" run "$scene" --out "$tmp/file/sub"
  expect_bad "--out" "exists and is not a folder" "$pilsim" sweep "$scene" --out "$tmp/file"
  expect_bad "--out" "cannot create the folder" "$pilsim" run "$scene" --out /proc/pilsim-nope
  expect_bad "--dump-images" "exists and is not a folder" "$pilsim" run "$scene" --dump-images "$tmp/file" --out "$tmp/o"
  [ $(($(date +%s) - start)) -le 6 ] || fail "the checks took $(($(date +%s) - start)) s: work ran first"
  if [ "$(id -u)" -ne 0 ]; then
    mkdir "$tmp/ro" && chmod 555 "$tmp/ro"
    expect_bad "--out" "cannot create the folder" "$pilsim" run "$scene" "${sym[@]}" --out "$tmp/ro/o"
  fi
  ;;
interrupted)
  # SIGTERM during a long sweep, SIGINT during a physical run: the status says which, the
  # message says so, and no output (nor a temporary file) is left
  # interrupt SIGNAL AFTER_S STATUS OUTDIR CMD...
  interrupt() {
    local sig=$1 after=$2 want=$3 out=$4
    shift 4
    "$@" --out "$out" -q 2> "$tmp/err" &
    local pid=$!
    # wait until pilsim catches SIGINT and SIGTERM (bits 2 and 15 of SigCgt), then let it work
    for _ in $(seq 100); do
      local cgt
      cgt=$(awk '/^SigCgt/ {print $2}' /proc/$pid/status 2>/dev/null)
      [ -n "$cgt" ] && (( (16#$cgt & 0x4002) == 0x4002 )) && break
      sleep 0.1
    done
    sleep "$after"
    kill -"$sig" $pid
    wait $pid; local rc=$?
    [ $rc -eq "$want" ] || fail "$* after SIG$sig: exit $rc, expected $want"
    grep -q "interrupted by SIG$sig; stopped, no output written" "$tmp/err" || fail "$(cat "$tmp/err")"
    [ ! -e "$out" ] || fail "$* left $(ls -A "$out")"
  }
  interrupt TERM 1 143 "$tmp/sweep" "$pilsim" sweep "$scene" --reps 20000 --jobs 2
  # a sweep that keeps its episodes as files (issue 17) leaves the finished ones, whole, and
  # says so; no results, no temporary file
  "$pilsim" sweep "$scene" --reps 20000 --jobs 2 --resume --out "$tmp/rs" -q 2> "$tmp/err" &
  pid=$!
  # until it has finished some episodes (a loaded machine starts it slowly), then a moment more
  for _ in $(seq 300); do
    [ -n "$(ls "$tmp/rs/episodes" 2>/dev/null | head -1)" ] && break
    sleep 0.1
  done
  sleep 1
  kill -TERM $pid
  wait $pid; rc=$?
  [ $rc -eq 143 ] || fail "resumable sweep after SIGTERM: exit $rc"
  grep -q "no output written; the episodes done are in $tmp/rs/episodes" "$tmp/err" || fail "$(cat "$tmp/err")"
  [ ! -e "$tmp/rs/results.csv" ] || fail "results.csv written"
  ! ls "$tmp/rs/episodes" | grep -q '\.tmp$' || fail "a temporary episode file left"
  python3 - "$tmp/rs/episodes" <<'PY' || fail "an episode file is not whole"
import json, os, sys
names = [n for n in os.listdir(sys.argv[1]) if n.endswith(".json")]
assert names, "no episode kept"
for n in names:
    json.load(open(os.path.join(sys.argv[1], n)))
PY
  # the default run (the physical world with the camera, about 4 s on a 2-core machine) a
  # second in: the physical world with the oracle took 2 s after issue 16's speed-ups, and
  # a SIGINT two seconds in once came after it had finished
  interrupt INT 1 130 "$tmp/run" env -u DISPLAY "$pilsim" run "$scene"
  ;;
fuzz_regressions)
  # every input the fuzzer (tools/fuzz.sh) once crashed on, through pilsim itself: status 0,
  # 1 or 2, never a signal or an internal error
  n=0
  for f in tests/data/fuzz_regressions/scenario/*; do
    timeout 60 "$pilsim" check "$f" > /dev/null 2> "$tmp/err"; rc=$?
    [ $rc -le 2 ] || fail "check $f: exit $rc: $(head -c 600 "$tmp/err")"
    n=$((n + 1))
  done
  for f in tests/data/fuzz_regressions/learnt/*; do
    timeout 60 "$pilsim" run "$scene" "${sym[@]}" --learnt "$f" --out "$tmp/o" -q 2> "$tmp/err"; rc=$?
    [ $rc -le 2 ] || fail "run --learnt $f: exit $rc: $(head -c 600 "$tmp/err")"
    [ $rc -eq 0 ] || [ ! -e "$tmp/o" ] || fail "run --learnt $f: exit $rc and wrote $tmp/o"
    rm -rf "$tmp/o"
    n=$((n + 1))
  done
  [ "$n" -ge 2 ] || fail "only $n regression inputs"
  echo "$n fuzz regression inputs replayed"
  ;;
datasets)
  # the detector's datasets (docs/vision.md, "Dataset format"): one of an older format, or a
  # sample without one of its images, is refused by eval-detector and train-detector, naming
  # the file, and nothing is written
  # two runs into the same --out at once: each writes its own temporary folder, the first to
  # end renames it, and the other ends with status 2 and writes nothing (before, they shared
  # one, and a dataset with images missing was left). The second starts once the first has
  # begun writing, and ends first (7 samples against 60)
  "$pilsim" dataset --out "$tmp/race" --n 60 --seed 1 --noise-scale 0 -q > /dev/null 2> "$tmp/race1.err" &
  first=$!
  for _ in $(seq 200); do
    compgen -G "$tmp/race.partial-*" > /dev/null && break
    sleep 0.05
  done
  "$pilsim" dataset --out "$tmp/race" --n 7 --seed 2 --noise-scale 0 -q > /dev/null 2> "$tmp/race2.err" &
  second=$!
  wait $first; rc1=$?
  wait $second; rc2=$?
  [ $((rc1 + rc2)) = 2 ] && [ $((rc1 * rc2)) = 0 ] || fail "two datasets into one --out: exit $rc1 and $rc2"
  grep -q "another run wrote it meanwhile" "$tmp/race1.err" "$tmp/race2.err" ||
    fail "no clear error for the run that ended second: $(cat "$tmp/race1.err" "$tmp/race2.err")"
  won=$([ $rc1 = 0 ] && echo 60 || echo 7)
  [ "$(wc -l < "$tmp/race/labels.jsonl")" = "$won" ] || fail "the dataset raced into is not whole"
  [ "$(find "$tmp/race" -name '*_rgb.png' | wc -l)" = "$won" ] || fail "the dataset raced into misses images"
  ! compgen -G "$tmp/race.partial*" > /dev/null || fail "a temporary folder left"
  # (seven samples: the seventh, pointing, aims its ray off the target at noise scale 3)
  "$pilsim" dataset --out "$tmp/ds" --n 7 --seed 1 --noise-scale 0 -q > /dev/null || fail "dataset"
  expect_bad "--held-leg-share" "expected a number in [0, 1]" \
    "$pilsim" dataset --out "$tmp/o" --n 2 --held-leg-share 1.5 -q
  cp -r "$tmp/ds" "$tmp/old"
  sed -i 's/pilsim-gestures-2/pilsim-gestures-1/' "$tmp/old/dataset.json"
  for cmd in "eval-detector $tmp/old --json $tmp/o/eval.json" "train-detector $tmp/old --out $tmp/o/m.yml.gz"; do
    # shellcheck disable=SC2086
    expect_bad "$tmp/old/dataset.json" "format: expected 'pilsim-gestures-2', got 'pilsim-gestures-1'" "$pilsim" $cmd
  done
  for img in known workspace depth; do
    rm -rf "$tmp/broken" && cp -r "$tmp/ds" "$tmp/broken" && rm "$tmp/broken/00003_$img.png"
    expect_bad "$tmp/broken/00003_$img.png" "cannot be read as 16-bit depth" \
      "$pilsim" eval-detector "$tmp/broken" --json "$tmp/o/eval.json"
    expect_bad "$tmp/broken/00003_$img.png" "cannot be read as 16-bit depth" \
      "$pilsim" train-detector "$tmp/broken" --noise-scale 0,1 --out "$tmp/o/m.yml.gz"
  done
  # and the dataset itself reads (the broken copies were refused for what was broken)
  "$pilsim" eval-detector "$tmp/ds" --json "$tmp/ds_eval.json" -q || fail "eval-detector of the dataset"
  # --misses: one picture per frame not read as shown, and one per pointing hand read as such
  # whose ray meets the table farther than 12 cm from its target (or meets none), into a new or
  # empty folder only
  mkdir -p "$tmp/full" && touch "$tmp/full/keep"
  expect_bad "$tmp/full" "exists and is not an empty folder" \
    "$pilsim" eval-detector "$tmp/ds" --json "$tmp/o/eval.json" --misses "$tmp/full"
  "$pilsim" eval-detector "$tmp/ds" --noise-scale 3 --json "$tmp/ds_eval3.json" --misses "$tmp/misses" -q ||
    fail "eval-detector --misses"
  want=$(python3 -c "import json,sys; print(sum(s['detected'] != s['shown'] for s in json.load(open(sys.argv[1]))['samples']))" "$tmp/ds_eval3.json")
  got=$(find "$tmp/misses" -name '*_miss.png' 2> /dev/null | wc -l)
  [ "$got" = "$want" ] || fail "--misses wrote $got pictures for $want misses"
  want_aim=$(python3 -c "import json,sys; print(sum('pointing_error_m' in s and (s['pointing_error_m'] is None or s['pointing_error_m'] > 0.12) for s in json.load(open(sys.argv[1]))['samples']))" "$tmp/ds_eval3.json")
  got_aim=$(find "$tmp/misses" -name '*_aim.png' 2> /dev/null | wc -l)
  [ "$want_aim" -ge 1 ] || fail "no ray off its target to picture"
  [ "$got_aim" = "$want_aim" ] || fail "--misses wrote $got_aim pictures for $want_aim rays off their target"
  echo "datasets of an older format and with missing images refused; $got misses and $got_aim rays off their target pictured"
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "1 passed, 0 failed"
