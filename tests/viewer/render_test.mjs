// `springbok render`: videos with as many frames as the duration, speed and
// frame rate ask for, and a still picture of the requested size.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { before, test } from "node:test";
import { decodePng, countPixels, isRed, pngSize, probeVideo, simulate, springbok, work } from "./harness.mjs";

let file;
before(() => {
  // 2 s, frames every 10 ms
  file = simulate("bouncing_cube", "bounce.h5", "--every", "100");
});

test("a GIF of the whole run at 10 fps has 21 frames", () => {
  const out = work("bounce.gif");
  springbok(["render", file, "--out", out, "--fps", "10", "--size", "320x240"]);
  assert.deepEqual(probeVideo(out), { frames: 21, width: 320, height: 240 });
});

test("an MP4 of 0.5..1.5 s at 12 fps and half speed has 25 frames", () => {
  const out = work("bounce.mp4");
  springbok(["render", file, "--out", out, "--fps", "12", "--speed", "0.5", "--start", "0.5", "--end", "1.5",
    "--size", "320x240", "--forces"]);
  assert.deepEqual(probeVideo(out), { frames: 25, width: 320, height: 240 });
});

test("a PNG still shows the chosen moment at the chosen size", () => {
  const out = work("bounce.png");
  // 0.27 s: just after the first impact, springs in tension
  springbok(["render", file, "--out", out, "--time", "0.27", "--size", "640x400", "--no-faces"]);
  const bytes = readFileSync(out);
  assert.deepEqual(pngSize(bytes), { width: 640, height: 400 });
  assert.ok(countPixels(decodePng(bytes), isRed) > 100, "no tension colours in the still");
});

test("bad arguments are refused before anything runs", () => {
  assert.throws(() => springbok(["render", file, "--out", work("x.avi")]), /must end in \.mp4, \.gif or \.png/);
  assert.throws(() => springbok(["render", file, "--out", work("x.mp4"), "--size", "321x240"]), /even/);
  assert.throws(() => springbok(["render", file, "--out", work("x.gif"), "--size", "big"]), /WxH/);
});
