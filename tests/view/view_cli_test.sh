#!/usr/bin/env bash
# pilsim view and pilsim demo as a user runs them (issue 7), under xvfb-run. Usage: PILSIM
set -u
pilsim=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
printf '{"task": {"tables": 1}}' > "$tmp/one.json"

# scripted frames, a screenshot of the window's size and a report of the panels
"$pilsim" view "$tmp/one.json" --frames 4 --size 1024x640 --screenshot "$tmp/shot.png" \
  --report "$tmp/report.json" > "$tmp/stdout" 2> "$tmp/err" || fail "view exited $?: $(cat "$tmp/err")"
[ -s "$tmp/shot.png" ] || fail "no screenshot"
file "$tmp/shot.png" 2>/dev/null | grep -q "1024 x 640" || [ ! -x "$(command -v file)" ] \
  || fail "screenshot size: $(file "$tmp/shot.png")"
grep -q '"frames": 4' "$tmp/report.json" || fail "report: $(head -c 300 "$tmp/report.json")"
grep -q "pilsim view: 4 frames" "$tmp/stdout" || fail "summary: $(cat "$tmp/stdout")"

# bad input: exit status 2, no window
"$pilsim" view "$tmp/one.json" --frames 2 --keys "x:space" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] || fail "bad --keys: exit $rc"
grep -q -- "--keys: expected FRAME:KEY" "$tmp/err" || fail "$(cat "$tmp/err")"
"$pilsim" view "$tmp/one.json" --frames 2 --size 10 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] || fail "bad --size: exit $rc"
"$pilsim" demo film "$tmp/one.json" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] || fail "demo film: exit $rc"

# the demo, headless: a video and one PNG per frame
env -u DISPLAY "$pilsim" demo gaze "$tmp/one.json" --steps 3 --size 320x240 --out "$tmp/demo" \
  > "$tmp/stdout" 2> "$tmp/err" || fail "demo exited $?: $(cat "$tmp/err")"
[ -s "$tmp/demo/demo.avi" ] || fail "no demo.avi"
n=$(ls "$tmp/demo/frames" | grep -c '^[0-9]\{4\}\.png$')
[ "$n" -ge 6 ] || fail "only $n frames"
grep -q "and $n frames" "$tmp/stdout" || fail "summary: $(cat "$tmp/stdout")"
echo ok
