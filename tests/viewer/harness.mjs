// Shared by the viewer tests: command-line paths, running springbok, reading
// trajectories in Node, decoding and measuring screenshots.
import { spawn, spawnSync } from "node:child_process";
import { existsSync, mkdirSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { parseArgs } from "node:util";

// --springbok BIN --viewer DIR --scenes DIR --work DIR, from tests/viewer/CMakeLists.txt
export const paths = parseArgs({
  options: Object.fromEntries(["springbok", "viewer", "scenes", "work"].map((k) => [k, { type: "string" }])),
}).values;
for (const key of ["springbok", "viewer", "scenes", "work"]) {
  if (!paths[key]) throw new Error(`missing --${key}`);
}
if (!existsSync(join(paths.viewer, "node_modules", ".package-lock.json"))) {
  console.error(`viewer/node_modules is missing: run ${join(paths.viewer, "install.sh")}`);
  process.exit(1);
}
mkdirSync(paths.work, { recursive: true });

const viewerRequire = createRequire(join(paths.viewer, "package.json"));
const { PNG } = viewerRequire("pngjs");
const viewerModule = (rel) => import(pathToFileURL(join(paths.viewer, rel)).href);

export const browser = await viewerModule("lib/browser.mjs");
const { readTrajectory } = await viewerModule("src/trajectory.js");
const h5wasm = (await viewerModule("node_modules/h5wasm/dist/node/hdf5_hl.js")).default;
const { FS } = await h5wasm.ready;

export const work = (name) => join(paths.work, name);
export const scene = (name) => join(paths.scenes, `${name}.toml`);

/** Runs springbok with args; throws with its output unless it exits 0. */
export function springbok(args) {
  const r = spawnSync(paths.springbok, args, { encoding: "utf8" });
  if (r.status !== 0) {
    throw new Error(`springbok ${args.join(" ")} exited ${r.status}\n${r.stdout}${r.stderr}`);
  }
  return r;
}

/** Simulates a scene from scenes/ to work/<out>; returns the .h5 path. */
export function simulate(sceneName, out, ...extra) {
  const path = work(out);
  springbok(["simulate", scene(sceneName), "--out", path, ...extra]);
  return path;
}

export function readH5(path) {
  return readTrajectory({ File: h5wasm.File, FS }, readFileSync(path), path);
}

/**
 * Starts `springbok view FILE`; resolves to { url, stop() } once it prints
 * its address.
 */
export function view(file) {
  const child = spawn(paths.springbok, ["view", file], { stdio: ["ignore", "pipe", "pipe"] });
  process.once("exit", () => child.kill()); // never leave a server behind, even on a crash
  let output = "";
  return new Promise((ok, fail) => {
    const timer = setTimeout(() => fail(new Error(`springbok view printed no address:\n${output}`)), 15000);
    const onData = (chunk) => {
      output += chunk;
      const m = /http:\/\/127\.0\.0\.1:\d+\/\S*/.exec(output);
      if (!m) return;
      clearTimeout(timer);
      ok({
        url: m[0],
        stop: () => new Promise((done) => { child.once("exit", done); child.kill("SIGTERM"); }),
      });
    };
    child.stdout.on("data", onData);
    child.stderr.on("data", onData);
    child.once("exit", (code) => fail(new Error(`springbok view exited ${code}:\n${output}`)));
  });
}

export function decodePng(buffer) {
  return PNG.sync.read(buffer);
}

// Strongly coloured pixels only: the ends of the stress scale, not its
// greyish middle, the grey scenery, the purple trail or the green arrows.
export const isRed = (r, g, b) => r > g + 60 && r > b + 40;
export const isBlue = (r, g, b) => b > r + 60 && b > g + 30;
export const isGreen = (r, g, b) => g > r + 40 && g > b + 30;

export function countPixels(png, predicate) {
  let n = 0;
  const d = png.data;
  for (let i = 0; i < d.length; i += 4) if (predicate(d[i], d[i + 1], d[i + 2])) ++n;
  return n;
}

/** Fraction of pixels whose colour differs by more than a little. */
export function differingFraction(a, b) {
  if (a.width !== b.width || a.height !== b.height) return 1;
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) +
      Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 24) ++n;
  }
  return n / (a.width * a.height);
}

/** Width and height from a PNG's IHDR chunk. */
export function pngSize(buffer) {
  const signature = "89504e470d0a1a0a";
  if (buffer.subarray(0, 8).toString("hex") !== signature) throw new Error("not a PNG");
  return { width: buffer.readUInt32BE(16), height: buffer.readUInt32BE(20) };
}

/** Frames and size of a video, counted by decoding it (ffprobe). */
export function probeVideo(path) {
  const r = spawnSync("ffprobe", ["-v", "error", "-count_frames", "-select_streams", "v:0",
    "-show_entries", "stream=nb_read_frames,width,height", "-of", "json", path], { encoding: "utf8" });
  if (r.status !== 0) throw new Error(`ffprobe ${path}: ${r.stderr}`);
  const s = JSON.parse(r.stdout).streams[0];
  return { frames: Number(s.nb_read_frames), width: s.width, height: s.height };
}
