// `springbok render`: videos with as many frames as the duration, speed and
// frame rate ask for, a still picture of the requested size, and no video at all
// when the render is cut short.
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { existsSync, readFileSync, rmSync } from "node:fs";
import { before, test } from "node:test";
import { setTimeout as sleep } from "node:timers/promises";
import { decodePng, countPixels, isRed, paths, pngSize, probeVideo, simulate, springbok, work } from "./harness.mjs";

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

test("SIGTERM mid-video leaves neither the video nor its partial file, and says so", async () => {
  const out = work("cut.gif");
  const partial = work(".cut.partial.gif");
  for (const path of [out, partial]) rmSync(path, { force: true });
  // 1,201 frames: far longer than the test waits
  const child = spawn(paths.springbok, ["render", file, "--out", out, "--fps", "60", "--speed", "0.1",
    "--size", "160x120"], { stdio: ["ignore", "pipe", "pipe"] });
  let stderr = "";
  child.stderr.on("data", (chunk) => { stderr += chunk; });
  const exited = new Promise((done) => child.once("exit", (code) => done(code)));
  // ffmpeg creates the partial file once the first frames are in
  const deadline = Date.now() + 120000;
  while (!existsSync(partial) && Date.now() < deadline) await sleep(100);
  assert.ok(existsSync(partial), `no ${partial} within 120 s:\n${stderr}`);
  child.kill("SIGTERM");
  assert.equal(await exited, 143, stderr);
  assert.match(stderr, /cut short by SIGTERM at frame \d+\/1201; no video written/);
  assert.ok(!existsSync(out), "a video was left behind");
  assert.ok(!existsSync(partial), "the partial file was left behind");
});
