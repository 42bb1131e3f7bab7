// Drawing the 2005 four-legged field and what is on it, to scale, on a 2D canvas.
// World: mm, origin at the centre spot, +x towards the skyblue goal, +y left (up on screen).

export const COLORS = {
  carpet: "#2f8f3f", line: "#ffffff", yellow: "#f2d21b", skyblue: "#5ec8f0", pink: "#ff5fb0",
  ball: "#ff8c00", red: "#d62828", blue: "#1d4ed8", fov: "rgba(255,255,210,0.22)",
  selected: "#ffe14d", penalized: "#8a8a8a",
};
const BODY = { length: 240, width: 134 };
const FOV = 56.9 * Math.PI / 180;
const FOV_RANGE = 2000;
const BENCH = 500;  // room beyond the side lines: penalized robots wait at y = +-2400
const BEACONS = [   // [x sign, y sign, top band, bottom band] from FIELD.md
  [1, 1, "skyblue", "pink"], [1, -1, "pink", "skyblue"],
  [-1, 1, "yellow", "pink"], [-1, -1, "pink", "yellow"],
];

// The mapping from field millimetres to canvas pixels.
export class View {
  constructor(canvas, field) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.field = field;
    this.halfW = field.carpet_length / 2 + 100;
    this.halfH = field.carpet_width / 2 + BENCH;
    this.scale = canvas.width / (2 * this.halfW);
    canvas.height = Math.round(2 * this.halfH * this.scale);
  }
  px(x, y) { return [(x + this.halfW) * this.scale, (this.halfH - y) * this.scale]; }
  mm(u, v) { return [u / this.scale - this.halfW, this.halfH - v / this.scale]; }
  len(d) { return d * this.scale; }
}

function rect(view, x0, y0, x1, y1) {
  const [u0, v0] = view.px(x0, y0), [u1, v1] = view.px(x1, y1);
  view.ctx.rect(Math.min(u0, u1), Math.min(v0, v1), Math.abs(u1 - u0), Math.abs(v1 - v0));
}

export function drawField(view) {
  const { ctx, field: f } = view;
  const L = f.length / 2, W = f.width / 2;
  ctx.fillStyle = "#1e5d29";
  ctx.fillRect(0, 0, view.canvas.width, view.canvas.height);
  ctx.fillStyle = COLORS.carpet;
  ctx.beginPath(); rect(view, -f.carpet_length / 2, -f.carpet_width / 2, f.carpet_length / 2, f.carpet_width / 2); ctx.fill();
  ctx.strokeStyle = COLORS.line;
  ctx.lineWidth = Math.max(1, view.len(f.line_width));
  ctx.beginPath();
  rect(view, -L, -W, L, W);
  ctx.moveTo(...view.px(0, -W)); ctx.lineTo(...view.px(0, W));
  for (const s of [-1, 1]) {
    rect(view, s * L, -f.penalty_area_width / 2, s * (L - f.penalty_area_depth), f.penalty_area_width / 2);
  }
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(...view.px(0, 0), view.len(f.center_circle_radius), 0, 2 * Math.PI);
  ctx.stroke();
  for (const [s, color] of [[1, COLORS.skyblue], [-1, COLORS.yellow]]) {
    ctx.fillStyle = color;
    ctx.beginPath(); rect(view, s * L, -f.goal_width / 2, s * (L + f.goal_depth), f.goal_width / 2); ctx.fill();
  }
  for (const [sx, sy, top, bottom] of BEACONS) drawBeacon(view, sx * f.beacon_x, sy * f.beacon_y, top, bottom);
}

// Seen from above a beacon is a disc: its top band as the ring, the lower band inside.
function drawBeacon(view, x, y, top, bottom) {
  const { ctx } = view;
  const [u, v] = view.px(x, y);
  const r = Math.max(4, view.len(50));
  ctx.fillStyle = COLORS[top];
  ctx.beginPath(); ctx.arc(u, v, r, 0, 2 * Math.PI); ctx.fill();
  ctx.fillStyle = COLORS[bottom];
  ctx.beginPath(); ctx.arc(u, v, r * 0.55, 0, 2 * Math.PI); ctx.fill();
  ctx.strokeStyle = "#ffffff"; ctx.lineWidth = 1;
  ctx.beginPath(); ctx.arc(u, v, r, 0, 2 * Math.PI); ctx.stroke();
}

// A robot body: a rotated box with a head bump forward; `style` = {fill, stroke, dash}.
function bodyPath(view, x, y, theta) {
  const { ctx } = view;
  const [u, v] = view.px(x, y);
  ctx.save();
  ctx.translate(u, v);
  ctx.rotate(-theta);
  const l = view.len(BODY.length), w = view.len(BODY.width);
  ctx.beginPath();
  ctx.rect(-l / 2, -w / 2, l, w);
  ctx.moveTo(l / 2 + w / 4, 0);
  ctx.arc(l / 2, 0, w / 4, 0, 2 * Math.PI);
  ctx.restore();
}

export function drawRobot(view, robot, team, number, { selected = false, penalized = false } = {}) {
  const { ctx } = view;
  const [x, y, theta] = robot;
  bodyPath(view, x, y, theta);
  ctx.fillStyle = penalized ? COLORS.penalized : COLORS[team] || "#888";
  ctx.fill();
  ctx.lineWidth = selected ? 3 : 1;
  ctx.strokeStyle = selected ? COLORS.selected : "#111";
  ctx.stroke();
  const [u, v] = view.px(x, y);
  ctx.fillStyle = "#fff";
  ctx.font = "bold 11px sans-serif";
  ctx.textAlign = "center"; ctx.textBaseline = "middle";
  ctx.fillText(String(number), u, v);
}

// What the selected robot believes: its pose (dashed outline, line from the truth) and the
// uncertainty circle of its deviation.
export function drawBelief(view, truth, pose) {
  const { ctx } = view;
  const [x, y, theta, deviation] = pose;
  ctx.save();
  ctx.setLineDash([4, 3]);
  ctx.strokeStyle = "#ffffff";
  ctx.lineWidth = 2;
  bodyPath(view, x, y, theta);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(...view.px(truth[0], truth[1])); ctx.lineTo(...view.px(x, y));
  ctx.stroke();
  if (deviation > 0) {
    ctx.setLineDash([2, 4]);
    ctx.beginPath(); ctx.arc(...view.px(x, y), view.len(deviation), 0, 2 * Math.PI); ctx.stroke();
  }
  ctx.restore();
}

export function drawBallBelief(view, ball, believed) {
  const { ctx } = view;
  ctx.save();
  ctx.strokeStyle = COLORS.ball; ctx.lineWidth = 2; ctx.setLineDash([3, 3]);
  const [u, v] = view.px(believed[0], believed[1]);
  ctx.beginPath(); ctx.arc(u, v, Math.max(7, view.len(90)), 0, 2 * Math.PI); ctx.stroke();
  ctx.beginPath(); ctx.moveTo(u, v); ctx.lineTo(...view.px(ball[0], ball[1])); ctx.stroke();
  ctx.restore();
}

// The camera's horizontal field of view from the true pose, head pan included.
export function drawFieldOfView(view, robot) {
  const { ctx } = view;
  const [x, y, theta, , head] = robot;
  const heading = theta + (head ? head[1] : 0);
  const [u, v] = view.px(x, y);
  const r = view.len(FOV_RANGE);
  ctx.fillStyle = COLORS.fov;
  ctx.beginPath();
  ctx.moveTo(u, v);
  ctx.arc(u, v, r, -heading - FOV / 2, -heading + FOV / 2);
  ctx.closePath();
  ctx.fill();
}

export function drawBall(view, ball) {
  const { ctx } = view;
  ctx.fillStyle = COLORS.ball;
  ctx.beginPath();
  ctx.arc(...view.px(ball[0], ball[1]), Math.max(4, view.len(42)), 0, 2 * Math.PI);
  ctx.fill();
}

export function drawTrail(view, points) {
  const { ctx } = view;
  if (points.length < 2) return;
  ctx.save();
  ctx.strokeStyle = "rgba(255,140,0,0.55)"; ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(...view.px(points[0][0], points[0][1]));
  for (const p of points.slice(1)) ctx.lineTo(...view.px(p[0], p[1]));
  ctx.stroke();
  ctx.restore();
}

// The selected robot's particle subsample: a dot per particle and a short heading tick.
export const PARTICLE_COLOR = "#c040ff";
export function drawParticles(view, particles) {
  const { ctx } = view;
  ctx.save();
  ctx.strokeStyle = PARTICLE_COLOR; ctx.fillStyle = PARTICLE_COLOR; ctx.lineWidth = 1.5;
  const tick = view.len(90);
  for (const [x, y, theta] of particles) {
    const [u, v] = view.px(x, y);
    ctx.beginPath(); ctx.arc(u, v, 2.5, 0, 2 * Math.PI); ctx.fill();
    ctx.beginPath(); ctx.moveTo(u, v); ctx.lineTo(u + tick * Math.cos(theta), v - tick * Math.sin(theta)); ctx.stroke();
  }
  ctx.restore();
}

// Team messages the selected robot heard this frame: a line from each sender to it.
export const RADIO_COLOR = "#7fffd4";
export function drawRadio(view, receiver, senders) {
  const { ctx } = view;
  ctx.save();
  ctx.strokeStyle = RADIO_COLOR; ctx.lineWidth = 2; ctx.setLineDash([6, 4]);
  for (const s of senders) {
    ctx.beginPath(); ctx.moveTo(...view.px(s[0], s[1])); ctx.lineTo(...view.px(receiver[0], receiver[1])); ctx.stroke();
  }
  ctx.restore();
}

// The 2-sigma ellipse of a position covariance [xx, xy, yy] (mm^2) around (x, y).
export function drawCovariance(view, x, y, [xx, xy, yy]) {
  const { ctx } = view;
  const mean = (xx + yy) / 2, diff = Math.sqrt(((xx - yy) / 2) ** 2 + xy * xy);
  const major = 2 * Math.sqrt(Math.max(0, mean + diff)), minor = 2 * Math.sqrt(Math.max(0, mean - diff));
  const angle = 0.5 * Math.atan2(2 * xy, xx - yy);
  ctx.save();
  ctx.strokeStyle = PARTICLE_COLOR; ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.ellipse(...view.px(x, y), Math.max(2, view.len(major)), Math.max(2, view.len(minor)), -angle, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.restore();
}
