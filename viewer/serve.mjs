#!/usr/bin/env node
// Serves the viewer, and optionally one trajectory, on 127.0.0.1.
//
//   node viewer/serve.mjs [TRAJ.h5] [--port N]
//
// Prints the address to open. The trajectory is served at /data/<its name>,
// read from disk on every request so a re-run simulation shows on reload.
// Only the viewer's own files and that one trajectory are reachable.
import { createReadStream, existsSync, realpathSync, statSync } from "node:fs";
import { createServer } from "node:http";
import { basename, dirname, extname, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";

const VIEWER_DIR = dirname(fileURLToPath(import.meta.url));
// the page, its modules, and the three packages it imports; nothing else
const PUBLIC = ["index.html", "style.css", "src/", "node_modules/three/", "node_modules/h5wasm/",
  "node_modules/smol-toml/"];
const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".json": "application/json",
  ".wasm": "application/wasm",
  ".png": "image/png",
  ".svg": "image/svg+xml",
  ".h5": "application/x-hdf5",
};

function send(res, status, text) {
  res.writeHead(status, { "content-type": "text/plain; charset=utf-8" });
  res.end(text);
}

function sendFile(res, path, cache) {
  let size;
  try {
    const st = statSync(path);
    if (!st.isFile()) return send(res, 404, "not found\n");
    size = st.size;
  } catch {
    return send(res, 404, "not found\n");
  }
  res.writeHead(200, {
    "content-type": TYPES[extname(path).toLowerCase()] || "application/octet-stream",
    "content-length": size,
    "cache-control": cache ? "max-age=3600" : "no-store",
  });
  createReadStream(path).pipe(res);
}

/**
 * Starts the server. Resolves to { url, dataUrl, close() }: url opens the page
 * (with ?file= when a trajectory is given), dataUrl is the trajectory's path.
 */
export function startServer({ trajectory = null, port = 0, host = "127.0.0.1" } = {}) {
  const file = trajectory ? resolve(trajectory) : null;
  const dataPath = file ? `/data/${encodeURIComponent(basename(file))}` : null;
  const server = createServer((req, res) => {
    if (req.method !== "GET" && req.method !== "HEAD") return send(res, 405, "GET only\n");
    const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
    if (dataPath && path === decodeURIComponent(dataPath)) return sendFile(res, file, false);
    const rel = path === "/" ? "index.html" : normalize(path.slice(1));
    if (rel.startsWith("..") || !PUBLIC.some((p) => rel === p || rel.startsWith(p.replace(/\//g, sep)))) {
      return send(res, 404, "not found\n");
    }
    // the page's own files may change while it is open; the packages do not
    sendFile(res, join(VIEWER_DIR, rel), rel.startsWith("node_modules"));
  });
  return new Promise((ok, fail) => {
    server.once("error", fail);
    server.listen(port, host, () => {
      const base = `http://${host}:${server.address().port}`;
      ok({
        // the query value is decoded once by the page, so its escapes are escaped
        url: dataPath ? `${base}/?file=${dataPath.replace(/%/g, "%25")}` : `${base}/`,
        base,
        close: () => new Promise((done) => { server.closeAllConnections?.(); server.close(done); }),
      });
    });
  });
}

async function main() {
  const { values, positionals } = parseArgs({
    allowPositionals: true,
    options: { port: { type: "string", default: "0" }, help: { type: "boolean", short: "h" } },
  });
  if (values.help || positionals.length > 1) {
    console.log("usage: serve.mjs [TRAJ.h5] [--port N]   (port 0: any free port)");
    process.exit(values.help ? 0 : 2);
  }
  const trajectory = positionals[0] || null;
  if (trajectory && !existsSync(trajectory)) {
    console.error(`springbok view: ${trajectory}: no such file`);
    process.exit(2);
  }
  if (!existsSync(join(VIEWER_DIR, "node_modules", "three"))) {
    console.error(`springbok view: the viewer's packages are missing: run  npm ci --prefix ${VIEWER_DIR}`);
    process.exit(1);
  }
  const { url } = await startServer({ trajectory, port: Number(values.port) });
  console.log(`springbok viewer: ${url}`);
  console.log("open it in a browser; Ctrl-C stops the server");
  for (const signal of ["SIGINT", "SIGTERM"]) process.on(signal, () => process.exit(0));
}

// run as a program, not imported (by render.mjs): compare real paths, since the
// script may be reached through a symlink
const invoked = process.argv[1] && existsSync(process.argv[1]) ? realpathSync(process.argv[1]) : "";
if (invoked === realpathSync(fileURLToPath(import.meta.url))) main();
