// Wires the page together: loading, the 3D stage, playback, options, readouts.
//
// URL parameters (all optional):
//   file=URL        trajectory to load at start
//   frame=N         frame to show first
//   color=stress|material   scale=run|frame
//   faces, masses, trail, forces, follow, loop = 0|1
//   speed=X         playback speed factor;  autoplay=1 starts playing
//   ui=render       readouts and legend only, no controls (for `springbok render`)
//
// For scripts and tests: window.viewerState mirrors what is shown, and
// window.viewer.seek(frame) shows a frame synchronously.
import h5wasm from "h5wasm";
import { analyse, frameAt, frameBounds, frameStressMax } from "./analysis.js";
import { Hud } from "./hud.js";
import { installLoaders } from "./loader.js";
import { sceneMaterials, sceneName } from "./materials.js";
import { GroundForces, Trail } from "./overlays.js";
import { Player } from "./player.js";
import { Robot } from "./robot.js";
import { Stage } from "./stage.js";
import { readTrajectory } from "./trajectory.js";

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

const state = (window.viewerState = {
  loaded: false,
  loading: false,
  file: null,
  frame: 0,
  frames: 0,
  time: 0,
  timeRange: [0, 0],
  playing: false,
  faces: 0,
  stressScale: 0,
  stiffnessKnown: false,
  errors: [],
});

function report(error) {
  const message = error instanceof Error ? error.message : String(error);
  state.errors.push(message);
  state.loading = false;
  const status = $("status");
  status.textContent = message;
  status.className = "error";
  console.error(error);
}
window.addEventListener("error", (e) => report(e.error || e.message));
window.addEventListener("unhandledrejection", (e) => report(e.reason));

// ------------------------------------------------------------------ options

const bool = (name, fallback) => (params.has(name) ? params.get(name) !== "0" : fallback);
const options = {
  color: params.get("color") === "material" ? "material" : "stress",
  scale: params.get("scale") === "frame" ? "frame" : "run",
  faces: bool("faces", true),
  masses: bool("masses", true),
  trail: bool("trail", true),
  forces: bool("forces", false),
  follow: bool("follow", false),
  loop: bool("loop", true),
  speed: Number(params.get("speed")) || 1,
};
if (params.get("ui") === "render") document.body.classList.add("render-only");

function syncControls() {
  document.querySelector(`input[name=color][value=${options.color}]`).checked = true;
  $("scale").value = options.scale;
  $("show-faces").checked = options.faces;
  $("show-masses").checked = options.masses;
  $("show-trail").checked = options.trail;
  $("show-forces").checked = options.forces;
  $("follow").checked = options.follow;
  $("loop").checked = options.loop;
  const speed = $("speed-select");
  if (![...speed.options].some((o) => Number(o.value) === options.speed)) {
    speed.add(new Option(`${options.speed}×`, String(options.speed)));
  }
  speed.value = String(options.speed);
}

// ------------------------------------------------------------------ stage

const stage = new Stage($("view"));
const hud = new Hud();
let run = null; // everything about the loaded trajectory

stage.onResize((w, h) => {
  if (run) run.robot.setResolution(w, h);
});

// Keep the body clear of the readouts on the left and the playback bar below,
// where the window is wide enough to spare the room.
function panelInsets() {
  const w = window.innerWidth, h = window.innerHeight;
  const hud = $("hud").getBoundingClientRect();
  const bar = $("controls").getBoundingClientRect();
  return {
    left: hud.width && hud.right < 0.4 * w ? hud.right : 0,
    bottom: bar.height && h - bar.top < 0.2 * h ? h - bar.top : 0,
  };
}
// The whole run in view, or when following, the body where it is now with
// room around it to move.
function frameRun() {
  stage.setInsets(panelInsets());
  let box = run.info.bounds;
  if (options.follow) {
    const now = frameBounds(run.traj, run.player.frame), pad = 0.75 * run.info.size;
    box = { min: now.min.map((v, c) => v - pad * (c < 2 ? 1 : 0)), max: now.max.map((v) => v + pad) };
  }
  stage.frame(box);
  followed = null;
  if (options.follow) follow(run.player.frame);
  stage.render();
}

function applyVisibility() {
  if (!run) return;
  run.robot.setSkinVisible(options.faces);
  run.robot.setMassesVisible(options.masses);
  run.trail.group.visible = options.trail;
  run.forces.group.visible = options.forces && run.traj.attrs.groundEnabled;
  run.player.loop = options.loop;
  run.player.speed = options.speed;
}

function refreshLegend() {
  const { traj, info, robot, materialReason } = run;
  const cables = traj.cable.reduce((n, c) => n + (c ? 1 : 0), 0);
  hud.legend(options.color, {
    scale: options.scale === "frame" ? frameStressMax(traj, run.player.frame) : info.stressScale,
    perFrame: options.scale === "frame",
    hasTension: Boolean(traj.tension),
    kRange: robot.stiffnessRange(),
    reason: materialReason,
    cables,
    forces: options.forces && traj.attrs.groundEnabled,
    forceScale: { force: run.forces.refForce, length: run.forces.refLength },
    trail: options.trail,
    gridStep: stage.gridStep,
  });
}

let followed = null; // the CoM the camera last followed
function follow(f) {
  const com = run.info.com;
  const now = [com[3 * f], com[3 * f + 1]];
  if (options.follow && followed) stage.pan(now[0] - followed[0], now[1] - followed[1], 0);
  followed = now;
}

function show(f) {
  const { traj, info, robot } = run;
  const scale = options.scale === "frame" ? frameStressMax(traj, f) : info.stressScale;
  robot.update(f, { mode: options.color, scale });
  run.trail.update(f);
  if (run.forces.group.visible) run.forces.update(f);
  follow(f);
  hud.update(f);
  if (options.scale === "frame") refreshLegend();
  $("scrub").value = String(f);
  $("clock").textContent = `${traj.time[f].toFixed(3)} / ${traj.time[traj.frames - 1].toFixed(3)} s`;
  stage.render();
  state.frame = f;
  state.time = traj.time[f];
}

function dispose(object) {
  object.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    if (o.material) o.material.dispose();
  });
}

async function open(bytes, name) {
  state.loading = true; // `loaded` keeps describing what is on screen until this succeeds
  const status = $("status");
  status.textContent = `Loading ${name}…`;
  status.className = "busy";
  const { FS } = await h5wasm.ready;
  const traj = readTrajectory({ File: h5wasm.File, FS }, bytes, name);
  const info = analyse(traj);

  let material = null, materialReason = "";
  try {
    material = sceneMaterials(traj.attrs.scene, traj.nodes, traj.ends);
  } catch (e) {
    materialReason = e.message;
  }
  if (traj.stiffness) {
    material = { k: traj.stiffness, fixed: material ? material.fixed : new Uint8Array(traj.nodes) };
    materialReason = "";
  }

  if (run) {
    run.player.pause();
    for (const g of [run.robot.group, run.trail.group, run.forces.group]) {
      stage.scene.remove(g);
      dispose(g);
    }
  }
  const robot = new Robot(traj, info, material);
  const groundZ = traj.attrs.groundEnabled ? 0 : Math.min(0, info.bounds.min[2]);
  const trail = new Trail(info, traj.frames, groundZ, 1.2 * robot.massRadius);
  const forces = new GroundForces(traj, info);
  stage.scene.add(robot.group, trail.group, forces.group);
  stage.setWorld(info.bounds, info.size, traj.attrs.groundEnabled);
  robot.setResolution(stage.container.clientWidth, stage.container.clientHeight);

  const player = new Player(traj.time, (f) => show(f), (playing) => {
    state.playing = playing;
    $("play").textContent = playing ? "❚❚" : "▶";
  });
  run = { traj, info, robot, trail, forces, player, materialReason };

  hud.setTrajectory(traj, info, sceneName(traj.attrs.scene));
  $("scrub").max = String(traj.frames - 1);
  for (const id of ["controls", "legend"]) $(id).hidden = false;
  $("welcome").hidden = true;
  frameRun(); // once the panels are laid out
  applyVisibility();
  refreshLegend();
  const first = Number(params.get("frame")) || 0;
  player.seek(state.file === null ? first : 0);

  Object.assign(state, {
    loaded: true, loading: false, file: name, frames: traj.frames,
    timeRange: [traj.time[0], traj.time[traj.frames - 1]],
    faces: robot.faceCount, stressScale: info.stressScale, stiffnessKnown: Boolean(material),
  });
  status.className = "";
  if (params.get("autoplay") === "1") player.play();
}

// ------------------------------------------------------------------ controls

function setOption(name, value) {
  options[name] = value;
  if (!run) return;
  applyVisibility();
  if (name === "follow") frameRun();
  refreshLegend();
  show(run.player.frame);
}

document.querySelectorAll("input[name=color]").forEach((r) =>
  r.addEventListener("change", () => setOption("color", r.value)));
$("scale").addEventListener("change", (e) => setOption("scale", e.target.value));
for (const [id, name] of [["show-faces", "faces"], ["show-masses", "masses"], ["show-trail", "trail"],
  ["show-forces", "forces"], ["follow", "follow"], ["loop", "loop"]]) {
  $(id).addEventListener("change", (e) => setOption(name, e.target.checked));
}
$("speed-select").addEventListener("change", (e) => setOption("speed", Number(e.target.value)));
$("play").addEventListener("click", () => run && run.player.toggle());
$("scrub").addEventListener("input", (e) => {
  if (!run) return;
  run.player.pause();
  run.player.seek(Number(e.target.value));
});
$("reframe").addEventListener("click", () => run && frameRun());

window.addEventListener("keydown", (e) => {
  if (!run || e.target.tagName === "SELECT") return;
  const p = run.player;
  const step = e.shiftKey ? 10 : 1;
  if (e.code === "Space") p.toggle();
  else if (e.code === "ArrowRight") { p.pause(); p.seek(p.frame + step); }
  else if (e.code === "ArrowLeft") { p.pause(); p.seek(p.frame - step); }
  else if (e.code === "Home") { p.pause(); p.seek(0); }
  else if (e.code === "End") { p.pause(); p.seek(run.traj.frames - 1); }
  else if (e.code === "KeyF") frameRun();
  else return;
  e.preventDefault();
});

window.viewer = {
  /** Shows frame f now; returns the simulated time shown. */
  seek(f) {
    run.player.pause();
    run.player.seek(f);
    return state.time;
  },
  /** The frame shown at simulated time t. */
  frameAt(t) {
    return frameAt(run.traj.time, t);
  },
  setOption,
  play: () => run.player.play(),
  pause: () => run.player.pause(),
};

// small windows start with the display options folded away
if (window.matchMedia("(max-width: 760px), (max-height: 500px)").matches) $("display").open = false;
syncControls();
installLoaders(open, report);
