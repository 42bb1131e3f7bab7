// The plan debugger: a plan's net drawn from its PNML (positions from the file or the
// automatic layout), the marking of each logged tick on it, fired transitions, the guards
// that decided them, stepping and jumps to interrupts, stalls and loops.
import { Timeline } from "./timeline.js";

const SVG = "http://www.w3.org/2000/svg";
const R = 16;                   // place radius, px
const T = { w: 10, h: 30 };     // transition box, px
const MARGIN = 50;
const MAX_SCALE = 1.25;
const MIN_SCALE = 0.9;
const FUNCTION = /[^\s[\]]+\.(start|end|fail|interrupt|interr|resume|res)\b/g;
const ATOM = /[a-zA-Z][-@a-zA-Z0-9._#{,}<>"+^/]*/g;
const $ = (id) => document.getElementById(id);

const state = { plan: null, index: 0, playing: false };
let data, timeline;

async function main() {
  data = await (await fetch("/api/plan")).json();
  $("name").textContent = data.log;
  for (const p of data.plans) $("plan").add(new Option(`${p.plan} (${p.file})`, p.plan));
  $("plan").hidden = data.plans.length < 2;
  if (data.without_pnml.length) $("note").textContent = `not drawn (no PNML given): ${data.without_pnml.join(", ")}`;
  timeline = new Timeline($("timeline"), seek);
  bindControls();
  window.debug = { state, data: () => data, seek, choose, frame: () => state.plan.frames[state.index] };
  choose(data.plans[0].plan);
  setInterval(() => { if (state.playing) advance(); }, 250);   // 4 ticks a second
}

function choose(path) {
  state.plan = data.plans.find((p) => p.plan === path);
  $("plan").value = path;
  drawNet(state.plan.net);
  timeline.count = state.plan.frames.length;
  const marks = state.plan.frames.filter((f) => f.fired.length).map((f) => ({ at: f.index, kind: "fired" }));
  for (const [kind, list] of Object.entries(state.plan.marks)) for (const at of list) marks.push({ at, kind });
  timeline.marks = marks;
  seek(0);
}

// --- the net ----------------------------------------------------------------------------

function el(name, attrs = {}, parent = null) {
  const node = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (parent) parent.appendChild(node);
  return node;
}

function drawNet(net) {
  const svg = $("net");
  svg.replaceChildren();
  const nodes = [...net.places, ...net.transitions];
  const xs = nodes.map((n) => n.at[0]), ys = nodes.map((n) => n.at[1]);
  const x0 = Math.min(...xs) - MARGIN, y0 = Math.min(...ys) - MARGIN;
  const w = Math.max(...xs) - x0 + MARGIN, h = Math.max(...ys) - y0 + MARGIN;
  // small nets are not blown up; wide ones scroll rather than shrink to illegible
  const scale = Math.max(MIN_SCALE, Math.min(MAX_SCALE, 930 / w, 560 / h));
  svg.setAttribute("viewBox", `${x0} ${y0} ${w} ${h}`);
  svg.setAttribute("width", Math.round(w * scale));
  svg.setAttribute("height", Math.round(h * scale));
  const defs = el("defs", {}, svg);
  const marker = el("marker", { id: "head", viewBox: "0 0 10 10", refX: 10, refY: 5, markerWidth: 9, markerHeight: 9, markerUnits: "userSpaceOnUse", orient: "auto-start-reverse" }, defs);
  el("path", { d: "M 0 0 L 10 5 L 0 10 z", fill: "#57606a" }, marker);
  const at = Object.fromEntries(nodes.map((n) => [n.id, n.at]));
  const isPlace = new Set(net.places.map((p) => p.id));
  for (const a of net.arcs) drawArc(svg, a, at, isPlace);
  for (const p of net.places) drawPlace(svg, p);
  for (const t of net.transitions) drawTransition(svg, t);
}

// An arc from centre to centre, cut at the node outlines so the arrowhead shows.
function drawArc(svg, arc, at, isPlace) {
  const points = [at[arc.source], ...arc.points, at[arc.target]];
  const cut = (p, q, place) => {
    const dx = q[0] - p[0], dy = q[1] - p[1], d = Math.hypot(dx, dy) || 1;
    const r = place ? R : Math.min(T.w / 2 / Math.max(1e-6, Math.abs(dx / d)), T.h / 2 / Math.max(1e-6, Math.abs(dy / d)));
    return [p[0] + dx / d * r, p[1] + dy / d * r];
  };
  points[0] = cut(points[0], points[1], isPlace.has(arc.source));
  const n = points.length - 1;
  points[n] = cut(points[n], points[n - 1], isPlace.has(arc.target));
  const line = el("polyline", { class: "arc", points: points.map((p) => p.join(",")).join(" "), "marker-end": "url(#head)" }, svg);
  line.dataset.source = arc.source; line.dataset.target = arc.target;
  if (arc.weight > 1) {
    const mid = points[Math.floor(n / 2)], next = points[Math.floor(n / 2) + 1];
    el("text", { x: (mid[0] + next[0]) / 2 + 4, y: (mid[1] + next[1]) / 2 - 4 }, svg).textContent = String(arc.weight);
  }
}

function drawPlace(svg, p) {
  const g = el("g", { class: `place${p.action ? " exec" : ""}${p.goal ? " goal" : ""}${p.fail ? " fail" : ""}`, id: `node-${p.id}` }, svg);
  g.dataset.id = p.id;
  el("circle", { class: "outline", cx: p.at[0], cy: p.at[1], r: R }, g);
  el("g", { class: "tokens" }, g);
  const label = el("text", { x: p.at[0], y: p.at[1] - R - 6, "text-anchor": "middle" }, g);
  label.textContent = p.label.replace(/\.(exec|ex)\b/, "").trim() || p.id;   // dashed = exec
  el("title", {}, g).textContent = `${p.id}: ${p.label}`;
}

function drawTransition(svg, t) {
  const g = el("g", { class: "transition", id: `node-${t.id}` }, svg);
  g.dataset.id = t.id;
  el("rect", { x: t.at[0] - T.w / 2, y: t.at[1] - T.h / 2, width: T.w, height: T.h }, g);
  const label = el("text", { class: "tlabel", x: t.at[0], y: t.at[1] + T.h / 2 + 12, "text-anchor": "middle" }, g);
  label.textContent = t.label.replace(FUNCTION, "$1").trim() || t.id;   // full label in the title
  el("title", {}, g).textContent = `${t.id}: ${t.label}\nguard: ${t.guard || "true"}`;
}

function drawTokens(p, n) {
  const g = document.querySelector(`#node-${CSS.escape(p.id)} .tokens`);
  g.replaceChildren();
  const [x, y] = p.at;
  if (n > 4) {
    el("text", { class: "tokens-count", x, y: y + 4, "text-anchor": "middle" }, g).textContent = String(n);
    return;
  }
  const spots = { 1: [[0, 0]], 2: [[-5, 0], [5, 0]], 3: [[-5, 4], [5, 4], [0, -5]], 4: [[-5, -5], [5, -5], [-5, 5], [5, 5]] }[n] || [];
  for (const [dx, dy] of spots) el("circle", { class: "token", cx: x + dx, cy: y + dy, r: 4 }, g);
}

// --- one tick ---------------------------------------------------------------------------

function seek(i) {
  const frames = state.plan.frames;
  state.index = Math.max(0, Math.min(frames.length - 1, i));
  show(frames[state.index], state.index ? frames[state.index - 1] : null);
}

function enabledBy(net, marking) {
  const need = {};
  for (const a of net.arcs) {
    if (!net.transitions.some((t) => t.id === a.target)) continue;
    (need[a.target] ||= []).push([a.source, a.weight]);
  }
  return net.transitions.filter((t) => need[t.id] && need[t.id].every(([p, w]) => (marking[p] || 0) >= w));
}

function show(frame, before) {
  const net = state.plan.net;
  for (const p of net.places) {
    const n = frame.marking[p.id] || 0;
    document.getElementById(`node-${p.id}`).classList.toggle("marked", n > 0);
    drawTokens(p, n);
  }
  const fired = new Set(frame.fired);
  const enabled = before ? enabledBy(net, before.marking) : [];
  for (const t of net.transitions) {
    const g = document.getElementById(`node-${t.id}`);
    g.classList.toggle("fired", fired.has(t.id));
    g.classList.toggle("enabled", enabled.includes(t) && !fired.has(t.id));
  }
  document.querySelectorAll("#net .arc").forEach((a) => a.classList.toggle("fired", fired.has(a.dataset.source) || fired.has(a.dataset.target)));
  $("tick").textContent = `tick ${frame.tick}`;
  $("status").textContent = frame.status;
  $("time").textContent = `t = ${frame.time.toFixed(2)} s`;
  $("frame").textContent = `${state.index} / ${state.plan.frames.length - 1}`;
  const label = (id) => (net.transitions.find((t) => t.id === id) || { label: "?" }).label;
  fillList("fired", frame.fired.map((id) => `${id}: ${label(id)}`));
  fillList("calls", frame.events.map(([a, fn]) => `${a}.${fn}`));
  showEnabled(enabled, frame);
  showGuards(frame.guards);
  timeline.draw(state.index);
  const first = document.querySelector("#net .place.marked");
  if (first) first.scrollIntoView({ block: "nearest", inline: "center" });
  document.body.dataset.index = String(state.index);
  document.body.dataset.tick = String(frame.tick);
}

function fillList(id, items) {
  const list = $(id);
  list.replaceChildren(...(items.length ? items : ["none"]).map((text) => {
    const li = document.createElement("li");
    li.textContent = text;
    return li;
  }));
}

// Each enabled transition's guard, its atoms coloured by the values sampled this tick.
function showEnabled(enabled, frame) {
  const list = $("enabled");
  list.replaceChildren();
  for (const t of enabled) {
    const li = document.createElement("li");
    li.dataset.id = t.id;
    li.append(`${t.id} ${frame.fired.includes(t.id) ? "fired" : "waits"}: `);
    const guard = t.guard || "true";
    let last = 0;
    for (const m of guard.matchAll(ATOM)) {
      li.append(guard.slice(last, m.index));
      const span = document.createElement("span");
      span.textContent = m[0];
      if (!["and", "or", "not"].includes(m[0].toLowerCase())) {
        const v = frame.guards[m[0]];
        span.className = v === undefined ? "unsampled" : String(v);
      }
      li.append(span);
      last = m.index + m[0].length;
    }
    li.append(guard.slice(last));
    list.appendChild(li);
  }
  if (!enabled.length) fillList("enabled", []);
}

function showGuards(guards) {
  const table = $("guards");
  table.replaceChildren();
  if (!Object.keys(guards).length) table.insertRow().insertCell().textContent = "none";
  for (const [atom, value] of Object.entries(guards)) {
    const tr = table.insertRow();
    tr.insertCell().textContent = atom;
    const cell = tr.insertCell();
    cell.textContent = String(value);
    cell.className = String(value);
  }
}

// --- input ------------------------------------------------------------------------------

function advance() {
  if (state.index >= state.plan.frames.length - 1) { setPlaying(false); return; }
  seek(state.index + 1);
}

function setPlaying(on) {
  state.playing = on;
  $("play").textContent = on ? "pause" : "play";
  $("play").classList.toggle("on", on);
}

function jump(list, direction) {
  const target = direction > 0 ? list.find((i) => i > state.index) : [...list].reverse().find((i) => i < state.index);
  if (target !== undefined) seek(target);
}

const firings = () => state.plan.frames.filter((f) => f.fired.length).map((f) => f.index);

function bindControls() {
  const marks = (kind) => state.plan.marks[kind];
  const click = {
    play: () => setPlaying(!state.playing), back: () => seek(state.index - 1), step: () => seek(state.index + 1),
    "next-firing": () => jump(firings(), 1),
    "prev-interrupt": () => jump(marks("interrupt"), -1), "next-interrupt": () => jump(marks("interrupt"), 1),
    "next-stall": () => jump(marks("stall"), 1), "next-loop": () => jump(marks("loop"), 1),
  };
  for (const [id, fn] of Object.entries(click)) $(id).addEventListener("click", fn);
  $("plan").addEventListener("change", (e) => { choose(e.target.value); e.target.blur(); });   // keys step again
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "SELECT") return;
    // a focused button would also "click" on the key's release: keys act once, here
    if (e.target.tagName === "BUTTON") e.target.blur();
    const keys = {
      " ": click.play, ArrowLeft: click.back, ArrowRight: click.step, f: click["next-firing"],
      Home: () => seek(0), End: () => seek(state.plan.frames.length - 1),
      i: () => jump(marks("interrupt"), 1), I: () => jump(marks("interrupt"), -1),
      s: () => jump(marks("stall"), 1), S: () => jump(marks("stall"), -1),
      l: () => jump(marks("loop"), 1), L: () => jump(marks("loop"), -1),
    };
    if (keys[e.key]) { e.preventDefault(); keys[e.key](); }
  });
}

main();
