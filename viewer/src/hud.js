// The on-screen readouts (time, energy terms, centre-of-mass displacement)
// and the colour legend.
import { STIFFNESS_STOPS, STRESS_STOPS, cssGradient } from "./colors.js";
import { FORCE_COLOR, TRAIL_COLOR } from "./overlays.js";

const $ = (id) => document.getElementById(id);

function fixed(v, digits) {
  return Number.isFinite(v) ? v.toFixed(digits) : "–";
}

// Energies are printed with the same number of decimals so that columns align.
function joules(v) {
  if (!Number.isFinite(v)) return "–";
  return Math.abs(v) >= 1000 ? v.toExponential(3) : v.toFixed(4);
}

function metres(v) {
  return Math.abs(v) < 1 ? `${(100 * v).toFixed(2)} cm` : `${v.toFixed(3)} m`;
}

/** A short, human number for a legend: 3 significant digits. */
export function short(v) {
  if (!Number.isFinite(v)) return "–";
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e5 || a < 1e-2)) return v.toExponential(1);
  return Number(v.toPrecision(3)).toString();
}

function swatch(hex) {
  return `<span class="swatch" style="background:#${hex.toString(16).padStart(6, "0")}"></span>`;
}

export class Hud {
  constructor() {
    this.energyCells = [...document.querySelectorAll("#energy td[data-term]")];
  }

  setTrajectory(traj, info, sceneName) {
    this.traj = traj;
    this.info = info;
    $("title").textContent = sceneName || traj.name;
    const dt = traj.attrs.dt;
    const parts = [traj.name, `${traj.nodes} masses, ${traj.springs} springs`];
    if (traj.attrs.integrator) parts.push(`${traj.attrs.integrator}, dt ${short(dt)} s`);
    if (!traj.attrs.groundEnabled) parts.push("no ground");
    $("subtitle").textContent = parts.join(" · ");
    $("hud").hidden = false;
  }

  update(f) {
    const { traj, info } = this;
    const t = traj.time[f];
    $("time").textContent = `${fixed(t, 3)} s`;
    $("frame").textContent = `${f} / ${traj.frames - 1}`;
    const com = info.com;
    const dx = com[3 * f] - com[0], dy = com[3 * f + 1] - com[1];
    const d = Math.hypot(dx, dy);
    $("displacement").textContent = metres(d);
    $("dxdy").textContent = `${metres(dx)}, ${metres(dy)}`;
    $("speed").textContent = t > 0 ? `${(100 * d / t).toFixed(2)} cm/s` : "–";
    for (const cell of this.energyCells) {
      const term = cell.dataset.term;
      const series = term === "ledger" ? info.ledger : traj.energy[term];
      cell.textContent = series ? joules(series[f]) : "–";
    }
  }

  /**
   * @param {"stress"|"material"} mode
   * @param {object} o  {scale, perFrame, hasTension} for stress; {kRange, reason}
   *   for material; for both {cables, forces, forceScale: {force, length},
   *   trail, gridStep}
   */
  legend(mode, o) {
    $("legend").hidden = false;
    const [lo, mid, hi] = document.querySelectorAll("#legend-ticks span");
    const notes = [];
    if (mode === "stress") {
      $("legend-title").textContent = "Spring axial force [N]";
      $("legend-bar").style.background = cssGradient(STRESS_STOPS);
      lo.textContent = `−${short(o.scale)} compression`;
      mid.textContent = "0";
      hi.textContent = `tension +${short(o.scale)}`;
      notes.push(o.perFrame ? "scale: largest force in this frame"
        : "scale: 98th percentile over the run; beyond it, full colour");
      if (!o.hasTension) notes.push("this file has no /tension: springs drawn grey");
    } else {
      $("legend-title").textContent = "Spring stiffness k [N/m]";
      const [kMin, kMax] = o.kRange;
      if (o.reason) {
        $("legend-bar").style.background = "#5a6169";
        lo.textContent = mid.textContent = hi.textContent = "";
        notes.push(`stiffness unknown: ${o.reason}`);
      } else if (kMin === kMax) {
        const c = STIFFNESS_STOPS[STIFFNESS_STOPS.length >> 1].map((v) => Math.round(255 * v));
        $("legend-bar").style.background = `rgb(${c.join(" ")})`;
        lo.textContent = hi.textContent = "";
        mid.textContent = `all springs ${short(kMin)}`;
      } else {
        $("legend-bar").style.background = cssGradient(STIFFNESS_STOPS);
        lo.textContent = short(kMin);
        mid.textContent = `${short(Math.sqrt(kMin * kMax))} (log scale)`;
        hi.textContent = short(kMax);
      }
    }
    if (o.cables) notes.push(`${o.cables} cable${o.cables > 1 ? "s" : ""}: pull only, grey when slack`);
    if (o.forces) {
      notes.push(`${swatch(FORCE_COLOR)}ground force: arrow of ${metres(o.forceScale.length)} = ${short(o.forceScale.force)} N`);
    }
    if (o.trail) notes.push(`${swatch(TRAIL_COLOR)}centre of mass and its path`);
    notes.push(`grid: ${metres(o.gridStep)} squares`);
    $("legend-notes").innerHTML = notes.map((n) => `<div>${n}</div>`).join("");
  }
}
