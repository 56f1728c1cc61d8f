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

# --realtime (issue 16): the window plays as an open one does, never waiting for the episode:
# 40 frames go by in much less than 40 pauses' time, and the scene is drawn again only when a
# new pause shows something new (the rest of the frames blit the last image)
"$pilsim" view "$tmp/one.json" --frames 40 --realtime --report "$tmp/rt.json" -q \
  2> "$tmp/err" || fail "view --realtime exited $?: $(cat "$tmp/err")"
python3 - "$tmp/rt.json" "$tmp/report.json" <<'PY' || fail "realtime report: $(head -c 300 "$tmp/rt.json")"
import json, sys
rt, scripted = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert rt["frames"] == 40, rt["frames"]
assert rt["scene_draws"] < rt["frames"], rt["scene_draws"]           # not one draw per frame
assert scripted["scene_draws"] == scripted["frames"], scripted["scene_draws"]  # scripted: every frame a pause
PY
"$pilsim" view "$tmp/one.json" --realtime 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--realtime: expected --frames" "$tmp/err" || fail "--realtime alone: $rc $(cat "$tmp/err")"

# the camera perception (the scenario's): the keyed gesture is what the detector saw
printf '{"task": {"tables": 1}, "world": "physical", "perception": "camera"}' > "$tmp/camera.json"
"$pilsim" view "$tmp/camera.json" --frames 2 --keys 0:3 --report "$tmp/camera_report.json" -q \
  2> "$tmp/err" || fail "view (camera) exited $?: $(cat "$tmp/err")"
grep -q '"perception": "camera"' "$tmp/camera_report.json" || fail "camera report: $(head -c 400 "$tmp/camera_report.json")"
grep -q '"detected": "grasp"' "$tmp/camera_report.json" || fail "camera report: $(cat "$tmp/camera_report.json")"

# bad input: exit status 2, no window
printf '{"task": {"tables": 1}, "world": "physical", "perception": "camera", "camera": {"model": "%s/none.yml"}}' \
  "$tmp" > "$tmp/no_model.json"
"$pilsim" view "$tmp/no_model.json" --frames 2 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] || fail "no detector model: exit $rc"
grep -q "none.yml" "$tmp/err" || fail "$(cat "$tmp/err")"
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
# MP4 where OpenCV's writer can encode it, else AVI; the summary says which (issue 19)
if [ -s "$tmp/demo/demo.mp4" ]; then
  grep -Eq "demo.mp4 \((H.264|MPEG-4 part 2), " "$tmp/stdout" || fail "summary: $(cat "$tmp/stdout")"
else
  [ -s "$tmp/demo/demo.avi" ] || fail "no demo.mp4 or demo.avi"
  grep -q "demo.avi (Motion JPEG, " "$tmp/stdout" || fail "summary: $(cat "$tmp/stdout")"
fi
n=$(ls "$tmp/demo/frames" | grep -c '^[0-9]\{4\}\.png$')
[ "$n" -ge 6 ] || fail "only $n frames"
grep -q "and $n pictures" "$tmp/stdout" || fail "summary: $(cat "$tmp/stdout")"
"$pilsim" demo gaze "$tmp/one.json" --video mkv 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] || fail "demo --video mkv: exit $rc"
echo ok
