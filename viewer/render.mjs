#!/usr/bin/env node
// Renders a trajectory to a video (.mp4, .gif) or one picture (.png) with no
// display: the viewer page runs in headless Chromium, each output frame is
// shown with viewer.seek() and screenshotted, and the pictures are piped to
// ffmpeg. Frames are stepped, not played, so the result never depends on how
// fast the machine is. A video is written under a temporary name beside its
// destination and renamed when complete, so Ctrl-C or SIGTERM leaves no
// half-written video behind (exit status 130 or 143).
//
//   node viewer/render.mjs TRAJ.h5 --out robot.mp4 [options]   (--help)
import { spawn } from "node:child_process";
import { existsSync, rmSync } from "node:fs";
import { rename, writeFile } from "node:fs/promises";
import { basename, dirname, extname, join } from "node:path";
import { parseArgs } from "node:util";
import { launchBrowser, openViewer, screenshotter } from "./lib/browser.mjs";
import { startServer } from "./serve.mjs";

const USAGE = `usage: render.mjs TRAJ.h5 --out FILE.{mp4,gif,png} [options]
  --fps N          output frames per second (default 30)
  --speed X        simulated seconds per second of video (default 1)
  --start T        first simulated time [s] (default: the start)
  --end T          last simulated time [s] (default: the end)
  --time T         for .png: the simulated time to show (default: the end)
  --size WxH       picture size in pixels (default 1280x720)
  --color MODE     stress (default) or material
  --no-faces       springs and masses only
  --forces         draw ground reaction forces
  --no-trail       hide the centre-of-mass trail
  --follow         keep the camera on the centre of mass
  --ui             keep the viewer's controls in the picture`;

// The first SIGINT or SIGTERM: the frame loop stops at the next frame.
const stop = { signal: null };
for (const signal of ["SIGINT", "SIGTERM"]) process.on(signal, () => { stop.signal ??= signal; });
const exitCodeOf = { SIGINT: 130, SIGTERM: 143 };

function fail(message) {
  console.error(`springbok render: ${message}`);
  process.exit(2);
}

function parse() {
  const { values, positionals } = parseArgs({
    allowPositionals: true,
    options: {
      out: { type: "string" },
      fps: { type: "string", default: "30" },
      speed: { type: "string", default: "1" },
      start: { type: "string" },
      end: { type: "string" },
      time: { type: "string" },
      size: { type: "string", default: "1280x720" },
      color: { type: "string", default: "stress" },
      "no-faces": { type: "boolean", default: false },
      forces: { type: "boolean", default: false },
      "no-trail": { type: "boolean", default: false },
      follow: { type: "boolean", default: false },
      ui: { type: "boolean", default: false },
      help: { type: "boolean", short: "h" },
    },
  });
  if (values.help) {
    console.log(USAGE);
    process.exit(0);
  }
  if (positionals.length !== 1 || !values.out) fail(`expected TRAJ.h5 and --out\n${USAGE}`);
  const o = { ...values, trajectory: positionals[0] };
  if (!existsSync(o.trajectory)) fail(`${o.trajectory}: no such file`);
  o.kind = extname(o.out).toLowerCase().slice(1);
  if (!["mp4", "gif", "png"].includes(o.kind)) fail(`--out must end in .mp4, .gif or .png, got ${o.out}`);
  const size = /^(\d+)x(\d+)$/.exec(o.size);
  if (!size) fail(`--size must be WxH, got ${o.size}`);
  [o.width, o.height] = [Number(size[1]), Number(size[2])];
  // x264 with yuv420p needs even dimensions
  if (o.kind === "mp4" && (o.width % 2 || o.height % 2)) fail("--size must be even for .mp4");
  for (const key of ["fps", "speed", "start", "end", "time"]) {
    if (o[key] === undefined) continue;
    o[key] = Number(o[key]);
    if (!Number.isFinite(o[key])) fail(`--${key} must be a number`);
  }
  if (!(o.fps > 0) || !(o.speed > 0)) fail("--fps and --speed must be positive");
  if (!["stress", "material"].includes(o.color)) fail("--color must be stress or material");
  return o;
}

function pageQuery(o) {
  const q = new URLSearchParams({
    color: o.color,
    faces: o["no-faces"] ? "0" : "1",
    forces: o.forces ? "1" : "0",
    trail: o["no-trail"] ? "0" : "1",
    follow: o.follow ? "1" : "0",
  });
  if (!o.ui) q.set("ui", "render");
  return q.toString();
}

// "render [######----] 60%  frame 181/301  0:42 left", on a terminal only.
function progressLine(done, total, started) {
  const width = 30, fraction = done / total, filled = Math.floor(fraction * width);
  const left = Math.round(((Date.now() - started) / 1000) * (1 - fraction) / fraction);
  const clock = `${Math.floor(left / 60)}:${String(left % 60).padStart(2, "0")}`;
  return `render [${"#".repeat(filled)}${"-".repeat(width - filled)}] ${Math.round(100 * fraction)}%  ` +
    `frame ${done}/${total}  ${clock} left`;
}

// Simulated time of each output frame: t0, t0 + speed/fps, ... up to t1.
function sampleTimes(t0, t1, fps, speed) {
  const count = Math.floor(((t1 - t0) * fps) / speed + 1e-9) + 1;
  return Array.from({ length: Math.max(1, count) }, (_, k) => t0 + (k * speed) / fps);
}

// "walk.gif" -> ".walk.partial.gif": the same folder (so renaming is atomic)
// and the same extension (ffmpeg picks the format from it).
function partialPath(out) {
  const ext = extname(out);
  return join(dirname(out), `.${basename(out, ext)}.partial${ext}`);
}

function ffmpeg(o, path) {
  const codec = o.kind === "gif"
    // one palette for the whole clip, made from the frames themselves
    ? ["-vf", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a", "-loop", "0"]
    : ["-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20", "-preset", "medium", "-movflags", "+faststart"];
  const args = ["-hide_banner", "-loglevel", "error", "-y", "-f", "image2pipe", "-framerate", String(o.fps),
    "-c:v", "png", "-i", "-", ...codec, path];
  const child = spawn("ffmpeg", args, { stdio: ["pipe", "inherit", "inherit"] });
  const done = new Promise((ok, bad) => {
    child.on("error", (e) => bad(new Error(`cannot run ffmpeg (apt-get install ffmpeg): ${e.message}`)));
    child.on("close", (code) => (code === 0 ? ok() : bad(new Error(`ffmpeg exited with ${code}`))));
  });
  return { stdin: child.stdin, done, kill: () => child.kill("SIGKILL") };
}

function write(stream, buffer) {
  return new Promise((ok, bad) => stream.write(buffer, (e) => (e ? bad(e) : ok())));
}

async function main(o) {
  const server = await startServer({ trajectory: o.trajectory });
  const browser = await launchBrowser({ closeOnSignals: false });
  try {
    const { page, errors } = await openViewer(browser.context, `${server.url}&${pageQuery(o)}`,
      { width: o.width, height: o.height });
    const [first, last] = await page.evaluate(() => window.viewerState.timeRange);
    const shoot = await screenshotter(page);
    // shows the frame for simulated time t; returns the time of that frame
    const show = (t) => page.evaluate((time) => window.viewer.seek(window.viewer.frameAt(time)), t);
    const shot = async (t) => (await show(t), shoot());

    if (o.kind === "png") {
      const shown = await show(o.time ?? last);
      await writeFile(o.out, await shoot());
      console.log(`springbok render: wrote ${o.out} (t = ${shown.toFixed(3)} s)`);
    } else {
      const t0 = Math.max(first, o.start ?? first), t1 = Math.min(last, o.end ?? last);
      if (t1 < t0) fail(`--start ${t0} is after --end ${t1}`);
      const times = sampleTimes(t0, t1, o.fps, o.speed);
      const partial = partialPath(o.out);
      const out = ffmpeg(o, partial);
      const started = Date.now();
      try {
        for (let k = 0; k < times.length; ++k) {
          if (stop.signal) throw new Interrupted(k, times.length);
          await write(out.stdin, await shot(times[k]));
          if (process.stderr.isTTY) process.stderr.write(`\r${progressLine(k + 1, times.length, started)}\x1b[K`);
        }
        out.stdin.end();
        await out.done;
        await rename(partial, o.out);
      } catch (e) {
        out.done.catch(() => {});  // ffmpeg's end is no news now
        out.kill();
        rmSync(partial, { force: true });
        throw stop.signal && !(e instanceof Interrupted) ? new Interrupted(null, times.length) : e;
      } finally {
        if (process.stderr.isTTY) process.stderr.write("\r\x1b[K");
      }
      console.log(`springbok render: wrote ${o.out} (${times.length} frames at ${o.fps} fps, ` +
        `t = ${t0.toFixed(3)}..${t1.toFixed(3)} s, ${o.speed}x)`);
    }
    if (errors.length) console.error(`springbok render: the page reported: ${errors.join("; ")}`);
  } finally {
    await browser.close();
    await server.close();
  }
}

class Interrupted extends Error {
  constructor(frame, frames) {
    super(`cut short by ${stop.signal}${frame === null ? "" : ` at frame ${frame + 1}/${frames}`}; ` +
      "no video written");
  }
}

const options = parse();
main(options).catch((e) => {
  console.error(`springbok render: ${e.message}`);
  // Chromium shares the terminal: Ctrl-C may end it before the loop sees the flag
  process.exit(stop.signal ? exitCodeOf[stop.signal] : 1);
});
