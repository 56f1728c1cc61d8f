#!/usr/bin/env bash
# The pilsim program as a user runs it. Usage: cli_test.sh CASE PILSIM
set -u
case_name=$1
pilsim=$2
scene=assets/scenes/table_assembly.json
# the default scenario runs the physical world with the camera perception (the main job);
# most cases here test the protocol and the files, in the symbolic world with the oracle
sym=(--world symbolic --perception oracle)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

case "$case_name" in
run_writes_outputs)
  "$pilsim" run "$scene" "${sym[@]}" --out "$tmp/o" > "$tmp/stdout" || fail "run exited $?"
  for f in trace.tsv metrics.json learnt.json learning.csv; do [ -s "$tmp/o/$f" ] || fail "no $f"; done
  [ "$(wc -l < "$tmp/o/learning.csv")" -eq 13 ] || fail "learning.csv: not a header and 12 legs"
  head -1 "$tmp/o/trace.tsv" | grep -q $'^t\tg_t\ta_t\th_t\te_next\tf_next\ta_next\tg_next\tmodule' \
    || fail "trace header: $(head -1 "$tmp/o/trace.tsv")"
  for k in gestures instruction_gestures feedback_gestures robot_actions manipulations \
           action_gazes face_gazes ie_s nt_s rad legs_total legs_delivered; do
    grep -q "\"$k\":" "$tmp/o/metrics.json" || fail "metrics.json lacks $k"
  done
  grep -q '"legs_delivered": 12' "$tmp/o/metrics.json" || fail "not 12 legs delivered"
  grep -q "legs delivered 12/12" "$tmp/stdout" || fail "summary: $(cat "$tmp/stdout")"
  ;;
run_same_seed_same_trace)
  "$pilsim" run "$scene" "${sym[@]}" --out "$tmp/a" --seed 9 --detection-rate 0.6 -q || fail "run a"
  "$pilsim" run "$scene" "${sym[@]}" --out "$tmp/b" --seed 9 --detection-rate 0.6 -q || fail "run b"
  "$pilsim" run "$scene" "${sym[@]}" --out "$tmp/c" --seed 10 --detection-rate 0.6 -q || fail "run c"
  cmp "$tmp/a/trace.tsv" "$tmp/b/trace.tsv" || fail "same seed, different traces"
  cmp "$tmp/a/metrics.json" "$tmp/b/metrics.json" || fail "same seed, different metrics"
  cmp "$tmp/a/timeline.jsonl" "$tmp/b/timeline.jsonl" || fail "same seed, different timelines"
  cmp -s "$tmp/a/trace.tsv" "$tmp/c/trace.tsv" && fail "another seed, same trace"
  ;;
timeline_joins)
  # issue 19: one timeline. trace.tsv's rows carry their simulated start and end; every event
  # of timeline.jsonl names its row and lies within it; the rows tile the episode's time
  "$pilsim" run "$scene" "${sym[@]}" --seed 4 --detection-rate 0.7 --out "$tmp/o" -q || fail "run"
  python3 - "$tmp/o" <<'PY' || fail "timeline does not join the trace"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f'{d}/trace.tsv'), delimiter='\t'))
events = [json.loads(l) for l in open(f'{d}/timeline.jsonl')]
m = json.load(open(f'{d}/metrics.json'))
assert rows and events[0]['event'] == 'start' and events[-1]['event'] == 'end', events[:1]
prev = 0.0
for r in rows:
    s, e = float(r['start_s']), float(r['end_s'])
    assert abs(s - prev) < 1e-9 and e >= s, (r['t'], s, e, prev)
    prev = e
# the clock is IE + NT + the windows waited through (symbolic: no wall-clock planning)
assert abs(events[-1]['end_s'] - m['episode_s']) < 1e-3, (events[-1], m['episode_s'])
by_row = {}
last = 0.0
for ev in events:
    # listed as they end: a feedback window holds the thumb's gesture and detection
    assert ev['start_s'] <= ev['end_s'] and ev['end_s'] >= last - 1e-9, ev
    last = ev['end_s']
    by_row.setdefault(ev['row'], []).append(ev)
for r in rows:
    evs = by_row[int(r['t'])]
    s, e = float(r['start_s']), float(r['end_s'])
    assert all(s - 1e-3 <= ev['start_s'] and ev['end_s'] <= e + 1e-3 for ev in evs), (r['t'], evs)
    out = [ev for ev in evs if ev['event'] == 'outcome']
    assert len(out) == 1 and out[0]['action'] == r['a_next'], (r['t'], out)
    assert out[0]['outcome'] == ('executed' if r['f_next'] == 'ok' and r['note'] and
                                 not r['note'].startswith(('failed', 'interrupted')) else
                                 out[0]['outcome']), out
    if r['f_next'] == 'not_ok':
        assert out[0]['outcome'] in ('rejected', 'interrupted'), out
    gaze = [ev for ev in evs if ev['event'] == 'gaze' and ev['announces'] == r['a_next']]
    assert gaze and gaze[0]['gaze'] == r['e_next'], (r['t'], evs)
    fb = [ev for ev in evs if ev['event'] == 'feedback']
    assert not fb or fb[-1]['f'] == r['f_next'], (r['t'], fb)
shown = [ev for ev in events if ev['event'] == 'gesture']
assert len(shown) == m['gestures'] - m['early_gestures'], (len(shown), m['gestures'])
dets = [ev for ev in events if ev['event'] == 'detection']
assert len(dets) == len(shown), (len(dets), len(shown))
assert sum(1 for ev in dets if ev['as_shown'] is False) == m['misdetections'] + m['discarded']
assert sum(1 for ev in events if ev['event'] == 'action') == m['manipulations'] + m['world_failures']
assert sum(1 for ev in events if ev['event'] == 'gaze') == m['action_gazes'] + m['face_gazes']
PY
  ;;
run_bad_scenario_exit2)
  printf '{"user": {"palm_prob": 2}}' > "$tmp/bad.json"
  "$pilsim" run "$tmp/bad.json" --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "exit $rc, expected 2"
  grep -q "bad.json: /user/palm_prob: expected a probability" "$tmp/err" || fail "$(cat "$tmp/err")"
  [ ! -e "$tmp/o" ] || fail "output written for bad input"
  printf '{"seed": 1,' > "$tmp/broken.json"
  "$pilsim" run "$tmp/broken.json" --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "broken JSON: exit $rc"
  grep -q "broken.json: not valid JSON" "$tmp/err" || fail "$(cat "$tmp/err")"
  "$pilsim" run "$tmp/missing.json" --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "missing file: exit $rc"
  "$pilsim" run "$scene" --method pil9 --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "unknown method: exit $rc"
  [ ! -e "$tmp/o" ] || fail "output written for bad input"
  ;;
run_unknown_field_exit2)
  printf '{"detector": {"rate": 0.8, "speed": 3}}' > "$tmp/bad.json"
  "$pilsim" run "$tmp/bad.json" --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "exit $rc"
  grep -q "/detector/speed: unknown field" "$tmp/err" || fail "$(cat "$tmp/err")"
  ;;
run_camera_perception_fails_clearly)
  # the camera sees the physical world only; a model that is not there is named
  "$pilsim" run "$scene" --world symbolic --perception camera --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "camera in the symbolic world: exit $rc"
  grep -q "perception camera: the head camera sees the physical world" "$tmp/err" || fail "$(cat "$tmp/err")"
  [ ! -e "$tmp/o" ] || fail "output written"
  printf '{"world": "physical", "perception": "camera", "camera": {"model": "nope.yml"}}' > "$tmp/m.json"
  "$pilsim" run "$tmp/m.json" --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "missing model: exit $rc"
  grep -q "nope.yml" "$tmp/err" || fail "$(cat "$tmp/err")"
  [ ! -e "$tmp/o" ] || fail "output written"
  "$pilsim" run "$scene" "${sym[@]}" --dump-state --out "$tmp/o" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "--dump-state in the symbolic world: exit $rc"
  ;;
physical_decides)
  # issue 14: the default physical run (oracle perception) still delivers 12/12 without a
  # contact; its state dump replays byte for byte
  "$pilsim" run "$scene" --world physical --perception oracle --dump-state --out "$tmp/p" -q || fail "physical"
  grep -q '"legs_delivered": 12' "$tmp/p/metrics.json" || fail "not 12 delivered"
  grep -q '"legs_lost": 0' "$tmp/p/metrics.json" || fail "legs lost"
  grep -q '"contacts_robot_user": 0' "$tmp/p/metrics.json" || fail "robot-user contacts"
  grep -q '"contacts_robot_table": 0' "$tmp/p/metrics.json" || fail "robot-table contacts"
  grep -q '"handovers_failed": 0' "$tmp/p/metrics.json" || fail "a handover failed"
  [ "$(wc -l < "$tmp/p/state.jsonl")" -gt 100 ] || fail "state.jsonl too short"
  "$pilsim" run "$scene" --world physical --perception oracle --dump-state --out "$tmp/p2" -q || fail "physical 2"
  cmp "$tmp/p/state.jsonl" "$tmp/p2/state.jsonl" || fail "state dumps differ"
  # under faults on purpose the physics changes the outcome: the physical trace differs from
  # the symbolic one, legs fall and are grasped again, and every leg is accounted for
  faults=assets/scenes/handover_faults.json
  "$pilsim" run "$faults" "${sym[@]}" --out "$tmp/fs" -q || fail "faults symbolic"
  "$pilsim" run "$faults" --out "$tmp/fp" -q
  rc=$?; [ $rc -le 1 ] || fail "faults physical exited $rc"
  python3 - "$tmp/fp/metrics.json" <<'PY' || fail "faults metrics"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["legs_dropped"] >= 1, m
assert m["legs_delivered"] + m["legs_lost"] == m["legs_total"], m
PY
  cmp -s <(cut -f1-12 "$tmp/fs/trace.tsv") <(cut -f1-12 "$tmp/fp/trace.tsv") \
    && fail "the physical trace under faults equals the symbolic one"
  grep -q "handover failed\|placement failed\|slipped" "$tmp/fp/trace.tsv" || fail "no fault in the trace notes"
  ;;
sweep_shards_merge)
  # issue 17: three shards merged give the bytes of one sweep, in the symbolic and the
  # physical world, and with the head camera over noise scales; --resume runs only what is
  # missing; bad shards are refused
  printf '{"task": {"tables": 1}}' > "$tmp/one.json"
  for world in symbolic physical camera; do
    if [ $world = symbolic ]; then sc=$scene; grid=(--reps 3 --rates 0.6,1.0)
    elif [ $world = physical ]; then sc=$tmp/one.json
         grid=(--world physical --methods pil2,reactive --rates 1.0 --reps 1)
    else sc=$tmp/one.json  # two episodes in three shards: one shard has none
         grid=(--world physical --perception camera --methods pil2 --noise-scales 1,4 --reps 1); fi
    # (--resume on a new folder: the whole grid, its episodes kept as files)
    "$pilsim" sweep "$sc" "${grid[@]}" --out "$tmp/$world/whole" --resume -q || fail "$world sweep"
    for k in 1 2 3; do
      "$pilsim" sweep "$sc" "${grid[@]}" --shard $k/3 --out "$tmp/$world/s$k" -q || fail "$world shard $k"
    done
    "$pilsim" merge "$tmp/$world"/s{1,2,3} --out "$tmp/$world/merged" -q || fail "$world merge"
    for f in results.csv summary.json comparison.md learning.csv figure4.png; do
      cmp "$tmp/$world/whole/$f" "$tmp/$world/merged/$f" || fail "$world: merged $f differs"
    done
  done
  # the camera's conditions are its noise scales; the detection rate comes from the pixels
  python3 - "$tmp/camera/whole" <<'PY' || fail "camera sweep's measured rates"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/results.csv")))
assert [r["noise_scale"] for r in rows] == ["1.000000", "4.000000"], rows
d = [float(r["detection_rate_measured"]) for r in rows]
# measured (issue 15's eleventh pass): 0.81 at 1, 0.55 at 4 (0.44 before lost depth pixels
# stopped cutting the skin round them)
assert d[0] > 0.6 and d[1] < d[0] - 0.2, d
s = json.load(open(sys.argv[1] + "/summary.json"))
assert [round(x["detection_rate_measured_mean"], 6) for x in s] == [round(x, 6) for x in d], s
assert all("detection_rate" not in x for x in s), s
PY
  ls "$tmp/camera/whole/episodes" | grep -qx "pil2_n4.000_r00.json" || fail "camera episode file name"
  # resume: one episode file gone, one episode run again, the same results
  rm "$tmp/symbolic/whole/episodes/pil2_d0.600_r01.json"
  "$pilsim" sweep "$scene" --reps 3 --rates 0.6,1.0 --out "$tmp/symbolic/whole" --resume -q || fail "resume"
  [ -s "$tmp/symbolic/whole/episodes/pil2_d0.600_r01.json" ] || fail "resume did not run the missing one"
  cmp "$tmp/symbolic/whole/results.csv" "$tmp/symbolic/merged/results.csv" || fail "resumed results differ"
  "$pilsim" sweep "$scene" --reps 2 --out "$tmp/symbolic/whole" --resume -q 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] && grep -q "another grid" "$tmp/err" || fail "resume of another grid: $rc $(cat "$tmp/err")"
  "$pilsim" sweep --status "$tmp/symbolic/s2" | grep -q "shard 2/3: 16 of 16 episodes done" || fail "status"
  for bad in 0/3 4/3 a/b 3; do
    "$pilsim" sweep "$scene" --shard $bad --out "$tmp/bad" -q 2> "$tmp/err"; rc=$?
    [ $rc -eq 2 ] && grep -q -- "--shard: expected K/N" "$tmp/err" || fail "--shard $bad: $rc"
  done
  "$pilsim" merge "$tmp/symbolic/s1" "$tmp/symbolic/s1" --out "$tmp/bad" -q 2> "$tmp/err"
  grep -q "given twice" "$tmp/err" || fail "a shard twice: $(cat "$tmp/err")"
  ;;
render_writes_pngs)
  # issue 5: pilsim render writes RGB, 16-bit depth and id PNGs of the scenario's size
  printf '{"camera": {"width": 320, "height": 200, "hfov_deg": 60}}' > "$tmp/cam.json"
  env -u DISPLAY "$pilsim" render "$tmp/cam.json" --camera head --camera overview \
    --out "$tmp/r" > "$tmp/stdout" 2> "$tmp/err" || fail "render exited $?: $(cat "$tmp/err")"
  grep -q "OpenGL 4" "$tmp/err" || fail "no driver line: $(cat "$tmp/err")"
  for v in head overview; do
    for k in rgb depth ids; do [ -s "$tmp/r/${v}_$k.png" ] || fail "no ${v}_$k.png"; done
  done
  python3 - "$tmp/r" <<'PY' || fail "png headers"
import struct, sys
def hdr(f):
    b = open(f, 'rb').read(33)
    assert b[:8] == b'\x89PNG\r\n\x1a\n', f
    w, h, depth, colour = struct.unpack('>IIBB', b[16:26])
    return w, h, depth, colour
d = sys.argv[1]
for v in ('head', 'overview'):
    assert hdr(f'{d}/{v}_rgb.png') == (320, 200, 8, 2), hdr(f'{d}/{v}_rgb.png')
    assert hdr(f'{d}/{v}_depth.png') == (320, 200, 16, 0), hdr(f'{d}/{v}_depth.png')
    assert hdr(f'{d}/{v}_ids.png')[:2] == (320, 200)
PY
  printf '{"camera": {"hfov_deg": 200}}' > "$tmp/bad.json"
  "$pilsim" render "$tmp/bad.json" --out "$tmp/b" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "bad camera: exit $rc"
  grep -q "bad.json: /camera/hfov_deg: expected a horizontal field of view" "$tmp/err" \
    || fail "$(cat "$tmp/err")"
  [ ! -e "$tmp/b" ] || fail "output written for bad input"
  ;;
dump_images_one_table)
  # issue 5: run --dump-images writes the head view and the overview at every step
  printf '{"task": {"tables": 1}, "camera": {"width": 160, "height": 120}}' > "$tmp/one.json"
  env -u DISPLAY "$pilsim" run "$tmp/one.json" --world physical --dump-images "$tmp/img" \
    --out "$tmp/o" -q || fail "run exited $?"
  rows=$(($(wc -l < "$tmp/o/trace.tsv") - 1))
  [ "$rows" -gt 5 ] || fail "only $rows rows"
  for v in head overview; do
    [ -s "$tmp/img/step_0000_start_${v}_rgb.png" ] || fail "no start $v"
    n=$(ls "$tmp/img" | grep -c "_${v}_rgb.png")
    [ "$n" -eq $((2 * rows + 1)) ] || fail "$n $v images for $rows rows"
  done
  [ -s "$tmp/img/step_0001_gaze_head_depth.png" ] || fail "no first gaze depth"
  # two images of the head camera differ when the robot has gazed elsewhere
  cmp -s "$tmp/img/step_0000_start_head_rgb.png" "$tmp/img/step_0001_gaze_head_rgb.png" \
    && fail "the gaze did not move the head camera's view"
  "$pilsim" run "$scene" "${sym[@]}" --dump-images "$tmp/x" --out "$tmp/o2" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "symbolic --dump-images: exit $rc"
  [ ! -e "$tmp/x" ] || fail "images written for the symbolic world"
  ;;
camera_closed_loop_one_table)
  # issue 6: the closed loop from rendered images: the hand shown to the head camera, the
  # detector's reading drives PIL; one table, every leg delivered; the same seed, the same trace
  printf '{"task": {"tables": 1}, "world": "physical", "perception": "camera"}' > "$tmp/cam.json"
  env -u DISPLAY "$pilsim" run "$tmp/cam.json" --out "$tmp/a" -q || fail "run exited $?"
  grep -q '"legs_delivered": 4' "$tmp/a/metrics.json" || fail "not 4 delivered: $(cat "$tmp/a/metrics.json")"
  grep -q '"perception": "camera"' "$tmp/a/metrics.json" || fail "not the camera perception"
  python3 - "$tmp/a" <<'PY' || fail "detection record"
import csv, json, sys
d = sys.argv[1]
m = json.load(open(f'{d}/metrics.json'))
assert m['detection_rate_measured'] >= 0.8, m['detection_rate_measured']
assert m['contacts_robot_user'] == 0 and m['contacts_robot_table'] == 0, m
rows = list(csv.DictReader(open(f'{d}/trace.tsv'), delimiter='\t'))
seen = [r['detected'] for r in rows if r['detected']]
assert seen, 'no detections recorded'
# every sign shown (repeats included) is recorded with what was detected and its confidence
import re
entries = [e for r in rows if r['detected'] for e in r['detected'].split(';')]
for e in entries:
    assert re.fullmatch(r'(pointing|give_me|grasp|release|thumb_up|thumb_down|discard)@[01]\.\d\d', e), e
assert len(entries) == m['gestures'], (len(entries), m['gestures'])
# every handover went to the palm the head camera saw, within 3 cm of the true palm
assert m['handovers'] >= 1 and m['handover_palms_seen'] == m['handovers'], m
assert m['handover_palms_missed'] == 0, m
assert 0 < m['handover_palm_error_mean_m'] <= m['handover_palm_error_max_m'] < 0.03, m
PY
  # the second run dumps what the camera saw (the trace is the same with and without dumps):
  # one look for the palm per handover, each found
  env -u DISPLAY "$pilsim" run "$tmp/cam.json" --out "$tmp/b" --dump-images "$tmp/seen" -q \
    --dump-state || fail "second run exited $?"
  cmp "$tmp/a/trace.tsv" "$tmp/b/trace.tsv" || fail "same seed, different traces"
  # one timeline (issue 19): the image files are named by trace row and phase and listed with
  # their events; state.jsonl records the row; apart from the image lists the timeline replays
  python3 - "$tmp/a" "$tmp/b" "$tmp/seen" <<'PY' || fail "timeline, images and state do not join"
import json, os, re, sys
a, b, seen = sys.argv[1:]
ta = [json.loads(l) for l in open(f'{a}/timeline.jsonl')]
tb = [json.loads(l) for l in open(f'{b}/timeline.jsonl')]
assert all(not e['images'] for e in ta), 'images listed without --dump-images'
strip = lambda t: [{k: v for k, v in e.items() if k != 'images'} for e in t]
assert strip(ta) == strip(tb), 'the timeline differs with --dump-images'
listed = [f for e in tb for f in e['images']]
assert len(listed) == len(set(listed)), 'an image listed twice'
assert sorted(listed) == sorted(os.listdir(seen)), 'the folder and the timeline differ'
for e in tb:
    for f in e['images']:
        m = re.match(r'step_(\d{4})_(start|gaze|feedback|end|seen|handover)_', f)
        assert m, f
        assert int(m.group(1)) == e['row'], (f, e['row'], e['event'])
dets = [e for e in tb if e['event'] == 'detection' and e['images']]
assert dets and all(any('_seen_' in f for f in e['images']) for e in dets), 'detector frames'
rows = [json.loads(l)['row'] for l in open(f'{b}/state.jsonl')]
assert rows[0] == 0 and rows == sorted(rows) and rows[-1] >= 4, rows[-3:]
PY
  handovers=$(python3 -c "import json; print(json.load(open('$tmp/a/metrics.json'))['handovers'])")
  found=$(ls "$tmp/seen" | grep -c "_handover_[0-9]*_palm_found_rgb.png")
  [ "$found" -eq "$handovers" ] || fail "$found palm views found for $handovers handovers"
  ls "$tmp/seen" | grep -q "_handover_[0-9]*_palm_not_found" && fail "a palm view without a palm"
  ;;
camera_high_noise_one_table)
  # issue 15: the head camera's sensor at three times its noise: the detector errs from the
  # pixels (seed 1: 3 of 15 signs discarded and shown again), and every leg is still
  # delivered; metrics.json counts each sign class
  printf '{"task": {"tables": 1}, "world": "physical", "perception": "camera"}' > "$tmp/cam.json"
  env -u DISPLAY "$pilsim" run "$tmp/cam.json" --noise-scale 3 --seed "${PILSIM_NOISY_SEED:-1}" \
    --out "$tmp/a" -q || fail "run exited $?"
  python3 - "$tmp/a" <<'PY' || fail "noisy camera run: $(cat "$tmp/a/metrics.json")"
import json, sys
m = json.load(open(f'{sys.argv[1]}/metrics.json'))
assert m['perception'] == 'camera', m
assert m['legs_delivered'] == 4 and m['completed'], m
# the detector errs: at this noise mostly signs it is unsure of (discards, shown again);
# misreads reaching the loop are CameraPerceptionLoop.AMisreadFrameReachesTheLoopAsWhatWasRead's
assert m['discarded'] + m['misdetections'] >= 3, m
assert m['detection_rate_measured'] < 0.9, m
signs = m['signs']
assert sum(v['shown'] for v in signs.values()) == m['gestures'], signs
assert sum(v['detected'] for v in signs.values()) == m['detected_correctly'], signs
assert all(0 <= v['detected'] <= v['shown'] for v in signs.values()), signs
PY
  ;;
sweep_jobs_independent)
  "$pilsim" sweep "$scene" --reps 3 --jobs 1 --out "$tmp/j1" -q || fail "jobs 1"
  "$pilsim" sweep "$scene" --reps 3 --jobs 2 --out "$tmp/j2" -q || fail "jobs 2"
  cmp "$tmp/j1/results.csv" "$tmp/j2/results.csv" || fail "results differ with --jobs"
  cmp "$tmp/j1/summary.json" "$tmp/j2/summary.json" || fail "summary differs with --jobs"
  [ "$(wc -l < "$tmp/j1/results.csv")" -eq $((8 * 3 * 3 + 1)) ] || fail "row count"
  for f in learning.csv comparison.md; do
    cmp "$tmp/j1/$f" "$tmp/j2/$f" || fail "$f differs with --jobs"
  done
  [ -e "$tmp/j1/figure4_bars.png" ] && fail "figure4_bars.png with three rates"
  # one rate: the bar chart too
  "$pilsim" sweep "$scene" --reps 2 --rates 0.8 --out "$tmp/one" -q || fail "one rate"
  [ -s "$tmp/one/figure4_bars.png" ] || fail "no figure4_bars.png with one rate"
  ;;
sweep_paper_findings)
  "$pilsim" sweep "$scene" --out "$tmp/s" > "$tmp/stdout" || fail "sweep exited $?"
  for f in results.csv summary.json figure4.png comparison.md learning.csv learning.png; do
    [ -s "$tmp/s/$f" ] || fail "no $f"
  done
  grep -q '"gestures_diff_ci95"' "$tmp/s/summary.json" || fail "summary lacks gestures_diff_ci95"
  grep -q '"vs": "reactive"' "$tmp/s/summary.json" || fail "summary not against reactive"
  file "$tmp/s/figure4.png" 2>/dev/null | grep -qi png || head -c 8 "$tmp/s/figure4.png" | grep -q PNG \
    || fail "figure4.png is not a PNG"
  [ "$(wc -l < "$tmp/s/results.csv")" -eq $((8 * 3 * 20 + 1)) ] || fail "480 episodes expected"
  grep -q '"gestures_sd"' "$tmp/s/summary.json" || fail "summary lacks gestures_sd"
  ;;
learnt_reuse)
  # a second task starts from the first one's associations: nothing left to explore, so
  # fewer announced actions
  "$pilsim" run "$scene" "${sym[@]}" --seed 3 --out "$tmp/first" -q || fail "first"
  "$pilsim" run "$scene" "${sym[@]}" --seed 3 --out "$tmp/second" --learnt "$tmp/first/learnt.json" -q \
    || fail "second"
  a1=$(grep '"action_gazes":' "$tmp/first/metrics.json" | tr -dc 0-9)
  a2=$(grep '"action_gazes":' "$tmp/second/metrics.json" | tr -dc 0-9)
  [ "$a2" -lt "$a1" ] || fail "second task announced $a2 actions, first $a1"
  grep -q $'\tanticipation\t' "$tmp/first/trace.tsv" || fail "first task never anticipated"
  printf '{"format": "pilsim-learnt-1", "gestures": ["wave"], "actions": [], "hand_states": []}' > "$tmp/other.json"
  "$pilsim" run "$scene" "${sym[@]}" --out "$tmp/o" --learnt "$tmp/other.json" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "foreign learnt.json: exit $rc"
  grep -q "another vocabulary" "$tmp/err" || fail "$(cat "$tmp/err")"
  ;;
check_reports_miss)
  cat > "$tmp/miss.json" <<'JSON'
{"expect": {"all_legs_delivered": true, "metrics": {"gestures": {"max": 3}},
            "rows": [{"step": 1, "action": "object"}]}}
JSON
  "$pilsim" check "$tmp/miss.json" > "$tmp/out"; rc=$?
  [ $rc -eq 1 ] || fail "exit $rc, expected 1"
  grep -q "MISS  gestures <= 3" "$tmp/out" || fail "$(cat "$tmp/out")"
  grep -q "got: " "$tmp/out" || fail "no diff"
  grep -q "ok    all legs delivered" "$tmp/out" || fail "$(cat "$tmp/out")"
  ;;
urdf_matches_generator)
  python3 tools/gen_robin_urdf.py --check assets/robots/robin.urdf || fail "robin.urdf is stale"
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "1 passed, 0 failed"
