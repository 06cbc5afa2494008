// The viewer page, served by `springbok view` and driven in headless Chromium:
// it loads a simulated trajectory without errors, plays, and its screenshots
// show what the data says (tension red, compression blue, ground forces,
// faces, motion).
import assert from "node:assert/strict";
import { writeFileSync } from "node:fs";
import { after, before, test } from "node:test";
import {
  browser, countPixels, decodePng, differingFraction, isBlue, isGreen, isRed, readH5, simulate, view, work,
} from "./harness.mjs";

const WIDTH = 960, HEIGHT = 600;
let server, chromium, page, errors, shoot, data;

// frames chosen from the data: the viewer's colour scale is the 98th
// percentile of |tension|; "strong" is half of it, well into the saturated colours
function strongCounts(f, scale) {
  let tension = 0, compression = 0;
  for (let s = 0; s < data.springs; ++s) {
    const v = data.tension[f * data.springs + s];
    if (v > 0.5 * scale) ++tension;
    if (v < -0.5 * scale) ++compression;
  }
  return { tension, compression };
}
function findFrame(scale, wanted) {
  for (let f = 0; f < data.frames; ++f) if (wanted(strongCounts(f, scale))) return f;
  throw new Error("no frame in the trajectory has the stresses this test needs");
}

// the 3D view alone: panels (whose legend holds every colour) hidden
async function sceneShot(name, f, options = {}) {
  await page.evaluate(({ f, options }) => {
    for (const [k, v] of Object.entries(options)) window.viewer.setOption(k, v);
    window.viewer.seek(f);
  }, { f, options });
  const png = await shoot();
  writeFileSync(work(`${name}.png`), png);
  return decodePng(png);
}

before(async () => {
  // the bouncing cube: compression only on impact, tension only as it springs back
  const file = simulate("bouncing_cube", "bounce.h5", "--every", "100");
  data = readH5(file);
  server = await view(file);
  chromium = await browser.launchBrowser();
  ({ page, errors } = await browser.openViewer(chromium.context, server.url, { width: WIDTH, height: HEIGHT }));
  shoot = await browser.screenshotter(page);
});

after(async () => {
  if (chromium) await chromium.close();
  if (server) await server.stop();
});

test("the served page loads the trajectory with no console errors", async () => {
  const state = await page.evaluate(() => window.viewerState);
  assert.equal(state.loaded, true);
  assert.equal(state.file, "bounce.h5");
  assert.equal(state.frames, data.frames);
  assert.equal(state.faces, 12);
  assert.equal(state.stiffnessKnown, true);
  assert.deepEqual(state.errors, []);
  assert.deepEqual(errors, []);
  writeFileSync(work("page.png"), await page.screenshot());
});

test("play advances the frames and pause stops them", async () => {
  await page.evaluate(() => window.viewer.seek(0));
  await page.click("#play");
  await page.waitForFunction(() => window.viewerState.frame >= 10, null, { timeout: 20000 });
  await page.click("#play");
  const stopped = await page.evaluate(() => window.viewerState);
  assert.equal(stopped.playing, false);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.viewerState.frame), stopped.frame);
});

test("the scrub slider and the readouts follow the frame", async () => {
  await page.locator("#scrub").fill("150");
  const state = await page.evaluate(() => window.viewerState);
  assert.equal(state.frame, 150);
  assert.equal(await page.textContent("#time"), `${data.time[150].toFixed(3)} s`);
  assert.equal(await page.textContent("#frame"), `150 / ${data.frames - 1}`);
});

test("stress colours: blue on impact, red on the rebound, both after", async () => {
  await page.addStyleTag({ content: ".panel { visibility: hidden !important; }" });
  const scale = await page.evaluate(() => window.viewerState.stressScale);
  const squeezed = findFrame(scale, (c) => c.compression >= 4 && c.tension === 0);
  const stretched = findFrame(scale, (c) => c.tension >= 4 && c.compression === 0);
  const mixed = findFrame(scale, (c) => c.tension >= 4 && c.compression >= 4);
  const show = { color: "stress", faces: false, trail: false, forces: false };

  const count = (png) => ({ red: countPixels(png, isRed), blue: countPixels(png, isBlue) });
  const a = count(await sceneShot("compression", squeezed, show));
  assert.ok(a.blue > 300 && a.red < a.blue / 10, `frame ${squeezed} (compression only): ${JSON.stringify(a)}`);
  const b = count(await sceneShot("tension", stretched, show));
  assert.ok(b.red > 300 && b.blue < b.red / 10, `frame ${stretched} (tension only): ${JSON.stringify(b)}`);
  const c = count(await sceneShot("mixed", mixed, show));
  assert.ok(c.red > 300 && c.blue > 300, `frame ${mixed} (both): ${JSON.stringify(c)}`);

  // the same frame coloured by stiffness (one k for all) has neither
  const m = count(await sceneShot("material", mixed, { ...show, color: "material" }));
  assert.ok(m.red < 30 && m.blue < 30, `stiffness colouring: ${JSON.stringify(m)}`);
});

test("ground reaction arrows appear at contact, only when switched on", async () => {
  const contact = data.positions.findIndex((v, j) => j % 3 === 2 && v < -1e-4);
  const f = Math.floor(contact / (3 * data.nodes));
  const off = countPixels(await sceneShot("forces-off", f, { forces: false }), isGreen);
  const on = countPixels(await sceneShot("forces-on", f, { forces: true }), isGreen);
  assert.ok(on > 100 && off < 10, `frame ${f}: green pixels ${off} without arrows, ${on} with`);
});

test("the faces toggle draws the exterior skin", async () => {
  const f = data.frames - 1;
  const bare = await sceneShot("faces-off", f, { forces: false, faces: false });
  const skin = await sceneShot("faces-on", f, { faces: true });
  const changed = differingFraction(bare, skin);
  assert.ok(changed > 0.003, `faces changed ${(100 * changed).toFixed(2)} % of the picture`);
});

test("a later frame looks different from frame 0", async () => {
  const first = await sceneShot("frame-first", 0, { faces: true, trail: true });
  const last = await sceneShot("frame-last", data.frames - 1);
  const changed = differingFraction(first, last);
  assert.ok(changed > 0.01, `only ${(100 * changed).toFixed(2)} % of the picture changed`);
});

test("a trajectory opened from the file picker or dropped on the page replaces the first", async () => {
  const walk = simulate("walking_cube", "walk.h5", "--duration", "1", "--every", "100");
  await page.setInputFiles("#file-input", walk);
  await page.waitForFunction(() => window.viewerState.file === "walk.h5" && window.viewerState.loaded);
  assert.equal(await page.evaluate(() => window.viewerState.frames), readH5(walk).frames);

  // a drop carries the bytes of the bouncing cube, fetched from the server
  await page.evaluate(async () => {
    const url = new URLSearchParams(location.search).get("file");
    const bytes = await (await fetch(url)).arrayBuffer();
    const dt = new DataTransfer();
    dt.items.add(new File([bytes], "dropped.h5"));
    for (const type of ["dragenter", "dragover", "drop"]) {
      window.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }
  });
  await page.waitForFunction(() => window.viewerState.file === "dropped.h5" && window.viewerState.loaded);
  assert.equal(await page.evaluate(() => window.viewerState.frames), data.frames);
  assert.deepEqual(await page.evaluate(() => window.viewerState.errors), []);
  assert.deepEqual(errors, []);
});
