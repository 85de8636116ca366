#!/usr/bin/env bash
# gsbump demo and gsbump study, end to end.
#   demo_test.sh GSBUMP DEMO_CHECK XVFB_RUN GROUP [MAKE_MOTION_FIXTURES]
# The demo runs under xvfb-run (a virtual X server, GLX on Mesa llvmpipe).
set -u
bin="$1"; check="$2"; xvfb="$3"; group="$4"; fixtures="${5:-}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures+1)); }
x() { "$xvfb" -a -s "-screen 0 1024x768x24" "$@"; }

# expect CODE "substring of stderr" args...: exit code, message, and one line only.
expect() {
  local code="$1" needle="$2"; shift 2
  local err; err=$("$@" 2>&1 >/dev/null); local rc=$?
  if [ "$rc" != "$code" ]; then fail "$* -> exit $rc, expected $code; stderr: $err"; return; fi
  if ! grep -qF -- "$needle" <<<"$err"; then fail "$* -> stderr lacks '$needle': $err"; return; fi
  if [ "$code" != 0 ] && [ "$(grep -c . <<<"$err")" != 1 ]; then fail "$* -> error is not one line: $err"; return; fi
  echo "ok: $* -> $rc"
}

case "$group" in
  no_display)
    expect 3 "no display" env -u DISPLAY -u WAYLAND_DISPLAY "$bin" demo
    expect 3 "gsbump render" env -u DISPLAY -u WAYLAND_DISPLAY "$bin" demo --frames 2 --screenshot s.png
    [ -e s.png ] && fail "a screenshot was written without a display"
    ;;
  bad_arguments)
    # Checked before any window opens: exit 2 with or without a display.
    expect 2 "--frames: '0' must be an integer" "$bin" demo --frames 0
    expect 2 "--script: token 'zz' is not a key" "$bin" demo --script "S zz"
    expect 2 "--script: token 'drag:1' is malformed" "$bin" demo --script "drag:1"
    expect 2 "--script: token 'Y' is not a bound key" "$bin" demo --script "Y"
    expect 2 "--view: unknown view 'x-ray'" "$bin" demo --view x-ray
    expect 2 "--orbit: '1,2' is malformed" "$bin" demo --orbit 1,2
    expect 2 "--orbit: pitch" "$bin" render --scene torus --path gs --out r.png --orbit 0,95,3
    expect 2 "--orbit: distance must be > 0" "$bin" render --scene torus --path gs --out r.png --orbit 0,10,0
    expect 2 "--light: 'a,b,c' is malformed" "$bin" render --scene torus --path gs --out r.png --light a,b,c
    expect 2 "'analytic' needs an analytic frame" "$bin" demo --scene brick-wall --path analytic
    expect 2 "--screenshot:" "$bin" demo --frames 1 --screenshot /nonexistent-dir/s.png
    expect 2 "--out-dir does not apply to 'demo'" "$bin" demo --out-dir x
    expect 2 "study needs --scene S (or --mesh FILE) and --out DIR" "$bin" study --scene torus
    expect 2 "unknown scene 'nope'" "$bin" study --scene nope --out st
    echo x > plain-file
    expect 2 "--out: 'plain-file' exists and is not a directory" "$bin" study --scene torus --out plain-file
    expect 2 "--size: '0x4' must be positive" "$bin" study --scene torus --out st --size 0x4
    for f in r.png s.png; do [ -e "$f" ] && fail "partial output $f left behind"; done
    [ -e st ] && fail "study made its directory for a bad scene"
    ;;
  screenshot)
    # The demo's screenshot against `gsbump render` of the same view (camera and light
    # given to both), within the tolerance `gsbump compare` uses for the scene; the
    # window (with the overlay) equals the screenshot outside the overlay's box.
    for spec in "torus gs 20,25,4.5 1.5,-2,3" "sheared gs-kilgard -15,5,3 1,1.2,1.6" "two-planes cpu 30,35,4 0.6,1.5,0.5"; do
      set -- $spec
      scene=$1 path=$2 orbit=$3 light=$4
      if ! x "$bin" demo --scene "$scene" --path "$path" --size 256x256 --orbit "$orbit" --light "$light" --frames 3 \
           --screenshot "demo-$scene.png" --window-shot "window-$scene.png" >out.txt 2>&1; then
        fail "demo on $scene exited non-zero: $(cat out.txt)"; continue
      fi
      "$bin" render --scene "$scene" --path "$path" --size 256x256 --orbit "$orbit" --light "$light" --out "render-$scene.png" || { fail "render $scene"; continue; }
      "$check" not-blank "demo-$scene.png" || fail "$scene: screenshot is blank"
      "$check" equal "$scene" "demo-$scene.png" "render-$scene.png" || fail "$scene: screenshot differs from gsbump render"
      "$check" overlay "demo-$scene.png" "window-$scene.png" || fail "$scene: window does not show the screenshot and an overlay"
    done
    # The orbit and light options are not ignored: the default view is another image.
    "$bin" render --scene torus --path gs --size 256x256 --out default-torus.png || fail "render torus"
    "$check" equal torus demo-torus.png default-torus.png >/dev/null 2>&1 && fail "--orbit/--light made no difference"
    # --verbose prints the status line (path, scene, frame time, live gs-vs-cpu) to stdout.
    x "$bin" demo --size 128x128 --frames 2 --verbose >v.txt 2>&1 || fail "demo --verbose"
    grep -q "demo: torus | gs | shaded | bump scene | .* ms | gs vs cpu max .*: pass, 0 px over the pair budget (max 0\.[0-9]* of it)" v.txt || fail "--verbose lacks the status line: $(cat v.txt)"
    ;;
  animation)
    # A --mesh file's animation: the demo at --time T draws what `gsbump render --time T`
    # draws; Space plays it (the tube moves), scrubbing forward and back returns to the
    # same picture; the options are refused where nothing moves.
    "$fixtures" fx >/dev/null || fail "make_motion_fixtures"
    view="--size 160x160 --orbit 10,20,3 --light 1,2,3"
    x "$bin" demo --mesh fx/tube.gltf $view --time 0.5 --frames 3 --screenshot d.png >out.txt 2>&1 || fail "demo --time: $(cat out.txt)"
    "$bin" render --mesh fx/tube.gltf $view --time 0.5 --path gs --out r.png 2>/dev/null || fail "render --time"
    cmp -s d.png r.png && echo "ok: demo at 0.5 s is render --time 0.5" || fail "the demo at 0.5 s differs from gsbump render --time 0.5"
    x "$bin" demo --mesh fx/tube.gltf $view --frames 10 --screenshot still.png >/dev/null 2>&1 || fail "demo still"
    x "$bin" demo --mesh fx/tube.gltf $view --frames 10 --script "space" --screenshot played.png >/dev/null 2>&1 || fail "demo space"
    cmp -s still.png played.png && fail "Space did not play the animation" || echo "ok: Space plays"
    x "$bin" demo --mesh fx/tube.gltf $view --frames 6 --script ". . , ," --screenshot scrubbed.png >/dev/null 2>&1 || fail "demo scrub"
    cmp -s still.png scrubbed.png && echo "ok: scrubbing back and forth returns" || fail "scrubbing forward and back changed the picture"
    x "$bin" demo --mesh fx/tube.gltf $view --script ". space space" >scrub.txt 2>&1 || fail "demo scrub script"
    grep -q "^script: \. .* t=0.042\$" scrub.txt || fail "'.' did not scrub to 1/24 of the animation: $(cat scrub.txt)"
    # Space starts it (the frame of the key shows the same pose), the next frame is 1/30 s on,
    # and the second Space pauses it there.
    grep -q "^script: space .* t=0.042 playing\$" scrub.txt || fail "Space did not start the animation: $(cat scrub.txt)"
    grep -q "^script: space .* view_changed_pixels=[1-9].* t=0.075\$" scrub.txt || fail "the animation did not play on 1/30 s and pause: $(cat scrub.txt)"
    expect 2 "no such animation (it has 0 'Bend'" "$bin" demo --mesh fx/tube.gltf --animation Walk
    expect 2 "--time applies to a --mesh file with animations" "$bin" demo --time 1
    ;;
  controls)
    # Every control through the handlers the window's callbacks call, one token per frame.
    # Each must change the state, and the rendered view (H and T: the overlay instead).
    script="P P shift+P B B [ ] V 3 4 5 C 6 1 left right up down drag:20,5 = - scroll:1 pageup pagedown J L I K U O ctrl+drag:10,10 rdrag:-10,5 R H H T T S S S S S"
    x "$bin" demo --size 160x160 --script "$script" >out.txt 2>&1 || fail "demo --script exited non-zero: $(cat out.txt)"
    n=$(grep -c '^script: ' out.txt)
    want=$(wc -w <<<"$script")
    [ "$n" = "$want" ] || fail "$n script lines for $want tokens: $(cat out.txt)"
    prev=""
    while read -r _ token changed overlay state; do
      px=${changed#view_changed_pixels=}
      ov=${overlay#overlay_lines=}
      case "$token" in
        H|T) [ "${ov%->*}" != "${ov#*->}" ] || fail "$token did not change the overlay ($ov)" ;;
        *) [ "$px" -gt 0 ] || fail "$token did not change the view ($changed; $state)" ;;
      esac
      [ "$state" != "$prev" ] || fail "$token did not change the state ($state)"
      prev="$state"
      echo "ok: $token $changed $overlay"
    done < <(grep '^script: ' out.txt)
    # Every scene was visited, every view mode and the path cycle included analytic on the torus.
    for s in brick-wall two-planes torus instances sheared; do grep -q "scene=$s " out.txt || fail "scene $s never shown"; done
    for v in shaded normal-map frames handedness difference fallback; do grep -q "view=$v " out.txt || fail "view $v never shown"; done
    x "$bin" demo --size 96x96 --script "P P P P P" >paths.txt 2>&1 || fail "path cycle"
    for p in gs-kilgard cpu cpu-smooth analytic derivative; do grep -q "path=$p " paths.txt || fail "path $p not reached on the torus"; done
    x "$bin" demo --scene brick-wall --size 96x96 --script "P P P P P" >paths2.txt 2>&1 || fail "path cycle on brick-wall"
    grep -q "path=analytic " paths2.txt && fail "analytic offered on brick-wall"
    # Q and Esc end the demo: the tokens after them are never applied.
    for quit in Q esc; do
      x "$bin" demo --size 96x96 --script "S $quit S S" >quit.txt 2>&1 || fail "demo with $quit exited non-zero"
      [ "$(grep -c '^script: ' quit.txt)" = 2 ] || fail "$quit did not end the demo: $(cat quit.txt)"
    done
    # A loaded PNG is the fourth bump map.
    "$bin" render --scene brick-wall --path gs --size 64x64 --out bump.png >/dev/null
    x "$bin" demo --size 96x96 --normal-map bump.png --script "B B B B" >bump.txt 2>&1 || fail "bump cycle with a file"
    grep -q "bump=file" bump.txt || fail "the loaded normal map is not offered: $(cat bump.txt)"
    awk '/^script:/ { sub("view_changed_pixels=", "", $3); if ($3 == 0) bad = 1 } END { exit bad }' bump.txt || fail "a bump switch with a file changed nothing: $(cat bump.txt)"
    ;;
  study)
    "$bin" study --scene torus --out st --size 128x128 >out.txt 2>&1 || fail "study exited non-zero: $(cat out.txt)"
    "$check" csv torus st/frames.csv || fail "frames.csv"
    for f in index.html frames.csv height.png normal-map.png shaded-gs.png shaded-cpu.png shaded-gs-kilgard.png view-normal-map.png \
             view-frames.png view-frames-gs-kilgard.png view-handedness.png view-fallback.png heat-gs-vs-cpu.png heat-gs-kilgard-vs-gs.png shaded-gs-cube.png \
             heat-cube-vs-normalize.png; do
      [ -s "st/$f" ] || fail "study did not write $f"
      case "$f" in *.png) grep -q "src=\"$f\"" st/index.html || fail "index.html does not show $f" ;; esac
    done
    for f in shaded-gs.png view-normal-map.png view-frames.png view-handedness.png; do "$check" not-blank "st/$f" || fail "$f is blank"; done
    # The torus chart is mirrored (w = -1): every triangle is left-handed.
    awk -F, 'NR > 1 && $12 != -1 { bad = 1 } END { exit bad }' st/frames.csv || fail "a torus triangle is not mirrored in frames.csv"
    # The sheared plane: its right half is mirrored, so both signs appear.
    "$bin" study --scene sheared --out sh --size 64x64 >/dev/null 2>&1 || fail "study sheared"
    "$check" csv sheared sh/frames.csv || fail "sheared frames.csv"
    [ "$(awk -F, 'NR > 1 { print $12 }' sh/frames.csv | sort -u | tr '\n' ' ')" = "-1 1 " ] || fail "sheared handedness is not both signs"
    ;;
  *) echo "unknown group $group"; exit 2 ;;
esac
[ "$failures" = 0 ] && echo "all ok" || echo "$failures failure(s)"
[ "$failures" = 0 ]
