// The live map: draws the mission from /api/state and polls it for newer snapshots
// (at most 20 per second), sends the operator's abort/replace with the token, and
// replays /trajectory.csv once the mission has ended. Plain JavaScript, no libraries.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const PALETTE = ["#0072B2", "#D55E00", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"];
const TARGET_COLOUR = "#009E73";
const FINAL = ["succeeded", "failed", "aborted", "error"];

const $ = (id) => document.getElementById(id);
let last = null;          // the latest snapshot
let trails = [];          // per UAV: [[x, y], ...], one point per step
let trailStep = -1;       // the step of the last trail point
let replay = null;        // {steps: [[ [x, y] per uav ]], timer}

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function colour(u) {
  return u.role === "target" ? TARGET_COLOUR : PALETTE[u.id % PALETTE.length];
}

// World y points up; SVG y points down.
function pt(p) { return [p[0], -p[1]]; }

function drawArena(s) {
  const svg = $("arena");
  svg.textContent = "";
  const bg = el("g", {class: "grid"}, svg);
  el("rect", {x: -1.5, y: -1.5, width: 3, height: 3, fill: "none", stroke: "#444",
              "stroke-width": 0.01}, bg);
  for (let g = -1; g <= 1.001; g += 0.5) {
    el("line", {x1: g, y1: -1.5, x2: g, y2: 1.5, stroke: "#eee", "stroke-width": 0.006}, bg);
    el("line", {x1: -1.5, y1: g, x2: 1.5, y2: g, stroke: "#eee", "stroke-width": 0.006}, bg);
  }
  el("rect", {x: -1, y: -1, width: 2, height: 2, fill: "none", stroke: "#bbb",
              "stroke-width": 0.006, "stroke-dasharray": "0.03 0.03"}, bg);
  el("g", {id: "axes"}, svg);  // drawn by fitView: the view grows with the UAVs
  // Reconnaissance: the area under everything, the footprints above it.
  const area = el("g", {id: "recon-area"}, svg);
  const footprints = el("g", {id: "footprints"}, svg);
  const old = el("g", {id: "old-places"}, svg);
  const fixed = el("g", {id: "fixed"}, svg);
  const tr = el("g", {id: "trails"}, svg);
  const uavs = el("g", {id: "uav-markers"}, svg);
  return {area, footprints, old, fixed, tr, uavs};
}

let layers = null;

function drawFixed(s) {
  layers.area.textContent = "";
  if (s.reconnaissance) {
    el("polygon", {points: s.reconnaissance.area.filter((p) => p).map((p) => pt(p).join(",")).join(" "),
                   fill: "#56B4E9", "fill-opacity": 0.08, stroke: "#0072B2", "stroke-width": 0.01,
                   class: "recon-area"}, layers.area);
  }
  layers.fixed.textContent = "";
  const navigate = s.mission === "navigate";
  s.fixed.forEach((f, k) => {
    if (!f.p) return;
    const [x, y] = pt(f.p);
    if (navigate) {
      el("circle", {cx: x, cy: y, r: s.sizes.occupy_radius, fill: f.covered ? "#2a7" : "none",
                    "fill-opacity": 0.2, stroke: "#333", "stroke-width": 0.006,
                    "stroke-dasharray": "0.02 0.02", class: f.covered ? "landmark covered" : "landmark",
                    "data-landmark": k}, layers.fixed);
      el("circle", {cx: x, cy: y, r: Math.max(s.sizes.fixed, 0.015), fill: "#333"}, layers.fixed);
    } else {
      el("circle", {cx: x, cy: y, r: s.sizes.fixed, fill: "#999", "fill-opacity": 0.6,
                    stroke: "#555", "stroke-width": 0.006, class: "obstacle"}, layers.fixed);
    }
  });
  // Earlier revisions' places, faded, so every replace stays visible.
  layers.old.textContent = "";
  const history = [s.initial_places].concat(s.replaces.map((r) => r.places)).slice(0, -1);
  if (s.replaces.length > 0) {
    for (const places of history) {
      for (const p of places || []) {
        if (!p) continue;
        const [x, y] = pt(p);
        el("path", {d: `M${x},${y - 0.04}L${x + 0.04},${y}L${x},${y + 0.04}L${x - 0.04},${y}Z`,
                    fill: "none", stroke: "#7B3294", "stroke-opacity": 0.4, "stroke-width": 0.008,
                    class: "old-place"}, layers.old);
      }
    }
  }
}

// The view: the arena, grown to keep every UAV in sight (an untrained actor flies far).
const VIEW_HALF = 1.8;  // m: the arena (1.5) and room for the axes' labels
function fitView(points) {
  let half = VIEW_HALF;
  for (const p of points) {
    // Room for the marker, its shield ring and its label beyond the point (they grow with
    // the view, by half / 1.6).
    if (p) half = Math.max(half, (Math.abs(p[0]) + 0.05) * 1.1, (Math.abs(p[1]) + 0.05) * 1.1);
  }
  half = Math.min(half, 50);
  $("arena").setAttribute("viewBox", `${-half} ${-half} ${2 * half} ${2 * half}`);
  const k = half / VIEW_HALF;  // how much larger than the arena: markers and lines grow with it
  drawAxes(half, k);
  return k;
}

// Axes in m along the view's bottom and left edges (world y up), ticks at 0.5, 1, 2, 5, ... m
// (5 to 11 across the view), and a scale bar of one tick step above the top right corner.
let axesHalf = -1;
function drawAxes(half, k) {
  if (half === axesHalf) return;
  axesHalf = half;
  const axes = $("axes");
  axes.textContent = "";
  const edge = half - 0.2 * k;  // where the axes run: inside the view, room for the labels
  // The largest step that still gives two ticks or more each side of 0 (at most 5).
  const step = [50, 20, 10, 5, 2, 1, 0.5].find((d) => Math.floor(edge / d) >= 2) || 0.5;
  const font = 0.06 * k;
  const g = el("g", {"font-size": font, fill: "#555"}, axes);
  el("line", {x1: -edge, y1: edge, x2: edge, y2: edge, stroke: "#999", "stroke-width": 0.005 * k}, g);
  el("line", {x1: -edge, y1: -edge, x2: -edge, y2: edge, stroke: "#999", "stroke-width": 0.005 * k}, g);
  const n = Math.floor(edge / step);
  for (let i = -n; i <= n; ++i) {
    const v = i * step;
    const label = (step < 1 ? v.toFixed(1) : `${v}`).replace(/^-0(\.0)?$/, "0$1");
    el("line", {x1: v, y1: edge, x2: v, y2: edge + 0.03 * k, stroke: "#555", "stroke-width": 0.006 * k}, g);
    el("text", {x: v, y: edge + 0.1 * k, "text-anchor": "middle", class: "tick-x"}, g).textContent = label;
    el("line", {x1: -edge - 0.03 * k, y1: -v, x2: -edge, y2: -v, stroke: "#555", "stroke-width": 0.006 * k}, g);
    el("text", {x: -edge - 0.05 * k, y: -v + 0.02 * k, "text-anchor": "end", class: "tick-y"}, g).textContent = label;
  }
  el("text", {x: edge, y: edge + 0.17 * k, "text-anchor": "end", class: "axis-label"}, g).textContent = "x (m)";
  el("text", {x: -edge, y: -edge - 0.04 * k, "text-anchor": "middle", class: "axis-label"}, g).textContent = "y (m)";
  const bar = el("g", {id: "scale-bar"}, axes);
  const x1 = edge, y = -edge - 0.03 * k;  // above the arena, clear of its lines
  el("path", {d: `M${x1 - step},${y - 0.03 * k}V${y}H${x1}V${y - 0.03 * k}`, fill: "none",
              stroke: "#222", "stroke-width": 0.01 * k}, bar);
  el("text", {x: x1 - step / 2, y: y - 0.02 * k, "text-anchor": "middle", "font-size": 0.055 * k,
              fill: "#222"}, bar).textContent = `${step} m`;
}

// Reconnaissance: each live UAV's detection footprint (a disc of the footprint radius).
function drawFootprints(uavs, positions) {
  layers.footprints.textContent = "";
  if (!last.reconnaissance) return;
  const r = last.reconnaissance.footprint_radius;
  uavs.forEach((u, i) => {
    const p = positions ? positions[i] : u.p;
    if (!p || u.state === "lost") return;
    const [x, y] = pt(p);
    el("circle", {cx: x, cy: y, r, fill: colour(u), "fill-opacity": 0.12, stroke: colour(u),
                  "stroke-width": 0.006, "stroke-dasharray": "0.03 0.015", class: "footprint",
                  "data-uav": u.id}, layers.footprints);
  });
}

function drawUavs(uavs, positions) {
  const k = fitView(positions || uavs.map((u) => u.p));
  drawFootprints(uavs, positions);
  layers.tr.textContent = "";
  layers.uavs.textContent = "";
  uavs.forEach((u, i) => {
    const c = colour(u);
    const t = trails[i] || [];
    if (t.length > 1) {
      el("polyline", {points: t.filter((p) => p).map((p) => pt(p).join(",")).join(" "),
                      fill: "none", stroke: c, "stroke-width": 0.01 * k, "stroke-opacity": 0.7},
         layers.tr);
    }
    const p = positions ? positions[i] : u.p;
    if (!p) return;
    const [x, y] = pt(p);
    const size = u.role === "target" ? last.sizes.target : last.sizes.uav;
    // The replay has no shield record: only the live view marks it.
    const shield = !positions && u.shield_active;
    const g = el("g", {class: `uav state-${u.state}` + (shield ? " shield-active" : ""),
                       "data-uav": u.id, "data-state": u.state, "data-shield": shield ? "active" : "",
                       transform: `translate(${x},${y})`}, layers.uavs);
    if (shield) {
      // The shield changed this UAV's action in the last steps: an amber ring.
      el("circle", {r: Math.max(size, 0.03 * k) + 0.035 * k, fill: "none", stroke: "#E69F00",
                    "stroke-width": 0.012 * k, class: "shield-ring"}, g);
    }
    el("circle", {r: Math.max(size, 0.03 * k), fill: c, "fill-opacity": u.state === "lost" ? 0.15 : 0.6,
                  stroke: u.state === "lost" ? "#c33" : c, "stroke-width": 0.01 * k,
                  "stroke-dasharray": u.state === "lost" ? `${0.02 * k} ${0.02 * k}` : "none"}, g);
    if (!positions) {
      const h = u.heading;
      el("line", {x1: 0, y1: 0, x2: 0.08 * k * Math.cos(h), y2: -0.08 * k * Math.sin(h),
                  stroke: "#000", "stroke-width": 0.01 * k}, g);
    }
    const label = el("text", {x: 0.05 * k, y: -0.05 * k, "font-size": 0.07 * k, fill: "#222"}, g);
    label.textContent = (u.state === "active" ? `${u.id}` : `${u.id} ${u.state}`) + (shield ? " shield" : "");
  });
}

function setText(id, v) { $(id).textContent = v; }

function showFigures(s) {
  setText("mission", `${s.reconnaissance ? "reconnaissance" : s.mission} · mission ${s.mission_id} · ${s.mode}`);
  const o = $("outcome");
  o.textContent = s.outcome + (s.error ? `: ${s.error}` : "");
  o.className = `badge ${s.outcome}`;
  setText("step", s.step);
  setText("steps", s.steps);
  setText("rate", s.mode === "realtime" ? `${s.rate_hz} Hz` : "lockstep");
  setText("step-time", s.step_us >= 0 ? `${(s.step_us / 1000).toFixed(2)} ms` : "-");
  setText("missed", s.missed_deadlines);
  setText("collisions", s.collisions);
  setText("captures", s.captures);
  setText("covered", `${s.landmarks_occupied} / ${s.fixed.length}`);
  $("row-captures").hidden = s.mission !== "roundup";
  $("row-covered").hidden = s.mission !== "navigate";
  $("row-area").hidden = !s.reconnaissance;
  if (s.reconnaissance) {
    setText("area-covered", `${s.reconnaissance.covered_fraction.toFixed(3)} / ` +
                            `${s.reconnaissance.planned_fraction.toFixed(3)}`);
  }
  setText("return", s.R === null ? "-" : s.R.toFixed(3));
  setText("revision", s.revision);
  const body = $("uavs").tBodies[0];
  body.textContent = "";
  for (const u of s.uavs) {
    const row = body.insertRow();
    row.id = `uav-row-${u.id}`;
    row.insertCell().textContent = u.id;
    row.insertCell().textContent = u.role;
    const st = row.insertCell();
    st.textContent = u.state;
    st.className = `state-${u.state}`;
    st.id = `uav-state-${u.id}`;
    row.insertCell().textContent = u.failsafe_steps;
    row.insertCell().textContent = u.missed;
    // "active" while the shield changed its action within the last steps; then the count.
    const sh = row.insertCell();
    sh.id = `uav-shield-${u.id}`;
    sh.textContent = u.shield_active ? `active (${u.shield_interventions})` : `${u.shield_interventions}`;
    sh.className = u.shield_active ? "shield-active" : "";
    sh.title = u.shield_last_step >= 0 ? `last changed an action at step ${u.shield_last_step}` : "never acted";
  }
  const rev = $("revisions");
  rev.textContent = "";
  const li0 = document.createElement("li");
  li0.textContent = "start: the mission's places";
  rev.appendChild(li0);
  for (const r of s.replaces) {
    const li = document.createElement("li");
    li.textContent = `from step ${r.step}: ` +
        r.places.map((p) => (p ? `(${p[0].toFixed(2)}, ${p[1].toFixed(2)})` : "?")).join(" ");
    rev.appendChild(li);
  }
  if (s.aborted_at >= 0) {
    const li = document.createElement("li");
    li.textContent = `aborted at step ${s.aborted_at}`;
    li.className = "abort";
    rev.appendChild(li);
  }
  const lost = s.uavs.filter((u) => u.state === "lost").map((u) => u.id);
  document.querySelector("header").classList.toggle("warning", lost.length > 0);
  $("warning").hidden = lost.length === 0;
  setText("warning", lost.length === 0 ? "" : `UAV ${lost.join(", ")} lost`);
  const done = FINAL.includes(s.outcome);
  if (done) showLink();
  $("abort").disabled = done;
  $("replace").disabled = done;
}

// The updates' badge: "live" while polls answer, then how the mission ended.
function showLink(state) {
  const l = $("link");
  if (last && FINAL.includes(last.outcome)) {
    state = last.outcome === "aborted" || last.outcome === "error" ? last.outcome : "ended";
  }
  l.textContent = state;
  l.className = `badge ${state}`;
}

// The event log: what changed between two snapshots, with the step and the mission time.
let events = [];
function logEvent(s, text, cls) {
  const t = s.mode === "realtime" && s.rate_hz > 0 ? `, t = ${(s.step / s.rate_hz).toFixed(1)} s` : "";
  const clock = new Date().toLocaleTimeString([], {hour12: false});
  const li = document.createElement("li");
  li.textContent = `${clock} step ${s.step}${t}: ${text}`;
  li.className = cls;
  li.dataset.event = cls;
  $("events").appendChild(li);
  events.push(cls);
}

function logChanges(prev, s) {
  const was = prev ? prev.outcome : "waiting";
  if (was === "waiting" && s.outcome !== "waiting") logEvent(s, `mission ${s.mission_id} started`, "start");
  const nrep = prev ? prev.replaces.length : 0;
  for (const r of s.replaces.slice(nrep)) logEvent(s, `places replaced from step ${r.step} (revision ${r.revision})`, "replace");
  s.uavs.forEach((u, i) => {
    const before = prev ? prev.uavs[i].state : "waiting";
    if (u.state === "lost" && before !== "lost") logEvent(s, `UAV ${u.id} lost`, "lost");
    if (u.state !== "lost" && before === "lost") logEvent(s, `UAV ${u.id} back (${u.state})`, "back");
  });
  if (s.aborted_at >= 0 && (!prev || prev.aborted_at < 0)) logEvent(s, `aborted at step ${s.aborted_at}`, "abort");
  if (FINAL.includes(s.outcome) && !FINAL.includes(was)) logEvent(s, `mission ended: ${s.outcome}`, "end");
}

function render(s) {
  const first = last === null;
  logChanges(last, s);
  last = s;
  if (first) layers = drawArena(s);
  // One trail point per step; a stream that skipped steps (the 20 Hz cap) joins the points.
  if (s.step > trailStep) {
    s.uavs.forEach((u, i) => { (trails[i] = trails[i] || []).push(u.p); });
    trailStep = s.step;
  }
  showFigures(s);
  if (replay) return;  // the replay owns the drawing
  drawFixed(s);
  drawUavs(s.uavs, null);
  if (FINAL.includes(s.outcome)) loadReplay();
}

async function start() {
  const m = /token=([0-9a-fA-F]+)/.exec(location.hash);
  if (m) $("token").value = m[1];
  try {
    const s = await (await fetch("/api/state", {cache: "no-store"})).json();
    trails = s.uavs.map((u) => (u.trail || []).slice());
    trailStep = s.step;
    render(s);
  } catch (e) {
    setText("mission", `cannot read /api/state: ${e}`);
  }
  poll();
}

// Updates: a short request every POLL_MS for a snapshot newer than the last (204: none).
// Not the event stream /api/events: an open stream keeps a headless browser's virtual
// time from running out, so a screenshot with --virtual-time-budget never returns.
const POLL_MS = 50;  // the stream's cap too: at most 20 updates per second
async function poll() {
  if (last && FINAL.includes(last.outcome)) { showLink(); return; }  // nothing more will come
  try {
    const r = await fetch(`/api/state?trails=0&since=${last ? last.seq : 0}`, {cache: "no-store"});
    if (r.status === 200) {
      const s = await r.json();
      if (!last || s.seq > last.seq) render(s);
    }
    if (r.ok) showLink("live");
    else showLink("reconnecting");
  } catch (e) {
    showLink("reconnecting");
  }
  setTimeout(poll, POLL_MS);
}

// Operator actions: the same checks as swarm-ctl's places file, a confirmation, then the
// ground station's answer (it checks the count and the arena, as for swarm-ctl).
function parsePlaces(text) {
  const places = [];
  const lines = text.split("\n").map((l) => l.trim()).filter((l) => l.length > 0);
  if (lines.length === 0) throw new Error("places: expected one \"x, y\" per line");
  lines.forEach((l, k) => {
    const parts = l.replace(/[[\]()]/g, "").split(/[,\s]+/).filter((x) => x.length > 0);
    const v = parts.map(Number);
    if (v.length !== 2 || !v.every(Number.isFinite)) {
      throw new Error(`places: line ${k + 1} ("${l}") is not "x, y" in m`);
    }
    places.push(v);
  });
  return places;
}

function answer(text, ok) {
  const a = $("answer");
  a.textContent = text;
  a.className = ok ? "ok" : "refused";
}

async function send(body, question) {
  const token = $("token").value.trim();
  if (!token) { answer("enter the operator token printed by swarm-groundstation", false); return; }
  if (!window.confirm(question)) { answer("cancelled", false); return; }
  answer("sent; waiting for the ground station...", true);
  try {
    const r = await fetch("/api/command", {method: "POST", body: JSON.stringify(body),
                                           headers: {"Content-Type": "application/json",
                                                     "X-Swarm-Token": token}});
    const j = await r.json();
    answer((j.ok ? "done: " : "") + j.reply, j.ok);
  } catch (e) {
    answer(`no answer: ${e}`, false);
  }
}

$("abort").addEventListener("click", () => {
  const step = last ? last.step : "?";
  send({command: "abort"}, `Abort mission ${last ? last.mission_id : ""} at step ${step}? ` +
       "Every UAV goes to failsafe (zero acceleration) and the mission ends.");
});

$("replace").addEventListener("click", () => {
  let places;
  try {
    places = parsePlaces($("places").value);
  } catch (e) {
    answer(e.message, false);
    return;
  }
  const list = places.map((p) => `(${p[0]}, ${p[1]})`).join(" ");
  send({command: "replace", places}, `Replace the places of mission ${last ? last.mission_id : ""} ` +
       `with ${list}? The UAVs continue from the next step.`);
});

// Replay of the finished mission from trajectory.csv (episode,step,uav,x,y,...).
async function loadReplay() {
  if (replay) return;
  replay = {steps: [], timer: null};
  let text = null;
  for (let i = 0; i < 20 && text === null; ++i) {
    const r = await fetch("/trajectory.csv", {cache: "no-store"});
    if (r.ok) text = await r.text();
    else await new Promise((res) => setTimeout(res, 250));
  }
  if (text === null) { replay = null; return; }
  const rows = text.trim().split("\n");
  const head = rows.shift().split(",");
  const [ci, cs, cx, cy] = ["uav", "step", "x", "y"].map((c) => head.indexOf(c));
  for (const row of rows) {
    const f = row.split(",");
    const k = Number(f[cs]);
    (replay.steps[k] = replay.steps[k] || [])[Number(f[ci])] = [Number(f[cx]), Number(f[cy])];
  }
  const n = replay.steps.length - 1;
  const slider = $("replay");
  slider.max = n;
  slider.value = n;
  $("replay-box").hidden = false;
  showReplayStep(n);
}

function showReplayStep(k) {
  setText("replay-step", `step ${k} / ${replay.steps.length - 1}`);
  trails = last.uavs.map((u, i) => replay.steps.slice(0, k + 1).map((s) => s[i]));
  drawFixed(last);
  drawUavs(last.uavs, replay.steps[k]);
}

$("replay").addEventListener("input", (e) => showReplayStep(Number(e.target.value)));
$("play").addEventListener("click", () => {
  if (replay.timer) { clearInterval(replay.timer); replay.timer = null; $("play").textContent = "Play"; return; }
  let k = 0;
  $("play").textContent = "Pause";
  replay.timer = setInterval(() => {
    $("replay").value = k;
    showReplayStep(k);
    if (++k >= replay.steps.length) { clearInterval(replay.timer); replay.timer = null; $("play").textContent = "Play"; }
  }, 50);
});

// After the load event, so nothing the page asks for keeps it loading.
if (document.readyState === "complete") start();
else window.addEventListener("load", () => start());
