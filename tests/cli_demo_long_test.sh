#!/usr/bin/env bash
# vtr demo --long on a short generated route (the 2 km run itself is a benchmark,
# docs/benchmarks.md): teach and one repeat at 5 Hz and 1 m/s, the long run's figures, and
# summary.json with memory samples per pass (increasing in distance) and the chained teach
# reconstruction's final error. Flags that do not go with --long are refused.
# Usage: cli_demo_long_test.sh VTR_BINARY
set -u
VTR="$1"
WORK=$(mktemp -d /tmp/vtr-long-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }
# exits NAME WANT ARGS...: vtr ARGS exits with WANT.
exits() {
  local name="$1" want="$2"; shift 2
  local out code
  out=$("$VTR" "$@" 2>&1); code=$?
  [ "$code" -eq "$want" ] && ok "$name: exit $code" || fail "$name: exit $code, want $want: $out"
}

exits "--long with --quick" 2 demo --long --quick --out "$WORK/x"
exits "--long with --passes" 2 demo --long --passes plain --out "$WORK/x"
exits "--rate 0" 2 demo --long --rate 0 --out "$WORK/x"
exits "--speed 5" 2 demo --long --speed 5 --out "$WORK/x"

OUT="$WORK/long"
log=$("$VTR" demo --long --world generated:40 --out "$OUT" 2>/dev/null); code=$?
[ "$code" -eq 0 ] && ok "demo --long completed" || fail "demo --long: exit $code: $log"
grep -qF "at 5 Hz, 1 m/s" <<<"$log" && ok "teach at 5 Hz, 1 m/s" || fail "pace not printed: $log"
grep -qE "^long run wall time [0-9]+ s \(teach [0-9]+ s, repeat [0-9]+ s\)" <<<"$log" &&
  ok "wall time printed" || fail "no wall time line: $log"
for f in reconstruction.png memory.png profile.png index.html summary.json; do
  [ -s "$OUT/$f" ] && ok "$f written" || fail "$f missing"
done
grep -qF "paper Fig. 6" "$OUT/index.html" && ok "index.html has the Fig. 6 section" ||
  fail "index.html has no Fig. 6 section"

checks=$(python3 - "$OUT/summary.json" <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1]))
def say(ok, what): print(("ok   " if ok else "FAIL ") + what)
r = j["repeats"][0]
say(r["completed"], "repeat completed: " + r["outcome"])
# 5 Hz at 1 m/s: an image every ~0.2 m (10 Hz at 0.5 m/s would be 0.05 m).
spacing = r["distance_m"] / r["frames"]
say(0.15 < spacing < 0.25, "repeat frame spacing %.3f m" % spacing)
say(r["lateral_rms_m"] <= 0.10 and r["lateral_max_m"] <= 0.40,
    "lateral RMS %.3f m, max %.3f m" % (r["lateral_rms_m"], r["lateral_max_m"]))
say(r["handoff_waits"] == 0, "handoff waits %d" % r["handoff_waits"])
passes = [p["pass"] for p in j["memory"]]
say(passes == ["teach", "plain-1"], "memory samples of %s" % passes)
for p in j["memory"]:
    s = p["samples"]
    d = [x["distance_m"] for x in s]
    say(len(s) >= 4, "%s: %d samples" % (p["pass"], len(s)))
    say(all(b > a for a, b in zip(d, d[1:])), "%s: distance increasing %s" % (p["pass"], d))
    say(d[-1] > 35, "%s: last sample at %.1f m" % (p["pass"], d[-1]))
    say(all(x["rss_mb"] > 10 for x in s), "%s: rss_mb %.1f..%.1f" %
        (p["pass"], min(x["rss_mb"] for x in s), max(x["rss_mb"] for x in s)))
    say(all(x["ms_per_frame"] > 0 for x in s), "%s: ms per frame > 0" % p["pass"])
    say(s[-1]["submaps"] >= 10, "%s: %d submaps" % (p["pass"], s[-1]["submaps"]))
rec = j["reconstruction"]
e = rec["final_error_m"]
say(e is not None and math.isfinite(e) and e < 0.05 * rec["length_m"],
    "reconstruction final error %s m of %s m" % (e, rec["length_m"]))
PY
)
echo "$checks"
passed=$((passed + $(grep -c '^ok' <<<"$checks")))
failed=$((failed + $(grep -c '^FAIL' <<<"$checks")))
[ -n "$checks" ] || fail "summary.json could not be checked"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
