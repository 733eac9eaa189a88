# The 3D replay and the video: a 5000-step replay file (size, offline in a real browser), an MP4
# and a GIF whose frame counts match steps and frame rate (ffprobe), and bad input.
# bash replay_test.sh MASTER WORKER STATUS ROGUE
source "$(dirname "$0")/../e2e/lib.sh"
here=$(cd "$(dirname "$0")" && pwd)
docs=$(cd "$here/../../docs" && pwd)
genome=$docs/../data/reproduction/steps5000-noise0.25x3-decoupled-seed1/best.json

"$WORKER" --eval "$genome" --steps 5000 --replay "$TMP/walk.html" > "$TMP/eval.json"
size=$(stat -c %s "$TMP/walk.html")
[ "$size" -lt 4000000 ] || fail "a 5000-step replay is $size bytes (more than 4 MB)"
pass "5000-step replay written: $size bytes"
grep -q '"steps":5000' "$TMP/eval.json" || fail "the replay's evaluation did not run 5000 steps: $(cat "$TMP/eval.json")"
if grep -Eo '(src|href)="(https?:)?//[^"]*"' "$TMP/walk.html"; then fail "the replay file names a network resource"; fi
node "$here/replay_test.mjs" "$TMP/walk.html" "${REPLAY_SCREENSHOT:-}"

frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
"$WORKER" --eval "$genome" --steps 500 --video "$TMP/walk.mp4" > /dev/null
[ "$(frames "$TMP/walk.mp4")" = 50 ] || fail "500 steps of 4 ms at 25 fps should be 50 frames, got $(frames "$TMP/walk.mp4")"
pass "MP4: 50 frames for 500 steps at 25 fps ($(stat -c %s "$TMP/walk.mp4") bytes)"
"$WORKER" --eval "$genome" --steps 500 --video "$TMP/walk.gif" --video-size 320x180 --video-fps 10 > /dev/null
[ "$(frames "$TMP/walk.gif")" = 20 ] || fail "500 steps at 10 fps should be 20 GIF frames, got $(frames "$TMP/walk.gif")"
pass "GIF: 20 frames for 500 steps at 10 fps ($(stat -c %s "$TMP/walk.gif") bytes)"

# Bad input: a message naming the problem, exit 2, no file left behind.
refuses() {
  local expect=$1; shift
  if "$WORKER" "$@" > "$TMP/out" 2> "$TMP/err"; then fail "accepted: $*"; fi
  grep -q -- "$expect" "$TMP/err" || fail "'$*' did not say '$expect': $(cat "$TMP/err")"
  pass "refused ($expect): $*"
}
echo '{"controller": "decoupled", "genes": [0.1, 0.2]}' > "$TMP/short.json"
refuses "genes" --eval "$TMP/short.json" --replay "$TMP/short.html"
[ ! -e "$TMP/short.html" ] || fail "a refused genome left a replay file"
echo '{"controller": "decoupled", "genes": [' > "$TMP/broken.json"
refuses "broken.json" --eval "$TMP/broken.json" --replay "$TMP/broken.html"
refuses ".mp4 or .gif" --eval "$genome" --video "$TMP/walk.avi"
refuses "video-size" --eval "$genome" --video "$TMP/x.mp4" --video-size 12x
refuses "video-fps" --eval "$genome" --video "$TMP/x.mp4" --video-fps 0
