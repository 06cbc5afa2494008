// Headless Chromium (Debian's) through playwright-core, with WebGL on the
// SwiftShader software renderer so it runs without a GPU or display. Shared by
// `springbok render` and the viewer tests.
import { mkdtempSync, rmSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import { join } from "node:path";

const require = createRequire(import.meta.url);
const { chromium } = require("playwright-core");

export const CHROMIUM = process.env.SPRINGBOK_CHROMIUM || "/usr/bin/chromium";

const ARGS = [
  "--no-sandbox", // running as root
  "--disable-gpu",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader", // allow WebGL on the software rasteriser
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--hide-scrollbars",
];

/**
 * Launches a browser with a fresh profile. Resolves to { browser, close() };
 * close() also removes the profile. With closeOnSignals false, SIGINT and
 * SIGTERM leave the browser to the caller, who finishes its frame first.
 */
export async function launchBrowser({ closeOnSignals = true } = {}) {
  const profile = mkdtempSync(join(tmpdir(), "springbok-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: ARGS,
    viewport: null,
    handleSIGINT: closeOnSignals,
    handleSIGTERM: closeOnSignals,
  });
  return {
    context,
    close: async () => {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/**
 * Opens url in a page of the given size and waits until the viewer has loaded
 * its trajectory. Console errors and page errors are collected in `errors`.
 */
export async function openViewer(context, url, { width = 1280, height = 720, timeout = 30000 } = {}) {
  const page = await context.newPage();
  await page.setViewportSize({ width, height });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.viewerState && (window.viewerState.loaded || window.viewerState.errors.length),
    null, { timeout });
  const state = await page.evaluate(() => window.viewerState);
  if (!state.loaded) throw new Error(`the viewer failed to load ${url}: ${state.errors.join("; ")}`);
  return { page, errors };
}

/**
 * Returns shoot(): a PNG of the page as it is now. Goes to the DevTools
 * protocol directly with fast compression: the same pixels as
 * page.screenshot(), in about half the time.
 */
export async function screenshotter(page) {
  const cdp = await page.context().newCDPSession(page);
  return async () => {
    const { data } = await cdp.send("Page.captureScreenshot", { format: "png", optimizeForSpeed: true });
    return Buffer.from(data, "base64");
  };
}
