// `springbok plot`: the energy plot is a PNG of the requested size, and bad
// input fails with a message rather than a traceback.
import assert from "node:assert/strict";
import { readFileSync, statSync, writeFileSync } from "node:fs";
import { test } from "node:test";
import { pngSize, simulate, springbok, work } from "./harness.mjs";

test("the energy plot is a non-empty PNG of the requested size", () => {
  const file = simulate("walking_cube", "walk.h5", "--duration", "2", "--every", "100");
  const out = work("energy.png");
  const r = springbok(["plot", file, "--out", out, "--size", "900x600"]);
  assert.match(r.stdout, /wrote/);
  assert.deepEqual(pngSize(readFileSync(out)), { width: 900, height: 600 });
  // a blank 900x600 PNG is a few kB; the curves, labels and legend are more
  assert.ok(statSync(out).size > 30000, `only ${statSync(out).size} bytes`);
});

test("the default size is 1200x800", () => {
  const file = simulate("bouncing_cube", "bounce.h5", "--duration", "0.5", "--every", "100");
  const out = work("default.png");
  springbok(["plot", file, "--out", out]);
  assert.deepEqual(pngSize(readFileSync(out)), { width: 1200, height: 800 });
});

test("a file that is not a trajectory is refused with a message", () => {
  const bogus = work("bogus.h5");
  writeFileSync(bogus, "not hdf5\n");
  assert.throws(() => springbok(["plot", bogus, "--out", work("bogus.png")]), (e) =>
    /springbok plot: .*bogus\.h5/.test(e.message) && !/Traceback/.test(e.message));
});
