// The live page: subscribes through the bridge (foxglove.websocket.v1) to the probe image, the
// current and desired contours, the features, the commanded twist and the servo status, and draws
// them. window.sonoservoLive counts what arrived and what was drawn (read by the browser test).
import { decode } from "./cdr.js";

const wanted = {
  "/probe/image": "image",
  "/probe/geometry": "geometry",
  "/segmentation/contour": "contour",
  "/servo/desired_contour": "desired",
  "/servo/features": "features",
  "/servo/cmd_twist": "twist",
  "/servo/status": "status",
};
const STATES = ["idle", "servoing", "converged", "holding", "fault", "finished"];
const COLORS = ["#4af", "#fa4", "#4f8", "#f4a", "#ff4", "#a8f", "#8ff", "#f84"];
const WINDOW_S = 20;

const live = (window.sonoservoLive = { messages: {}, framesDrawn: 0, errors: [] });
const state = { image: null, geometry: null, contours: new Map(), desired: new Map(), status: null };
const series = { errors: { names: [], rows: [] }, velocities: { names: ["vx", "vy", "vz", "wx", "wy", "wz"], rows: [] } };
const channels = new Map(); // channel id -> {topic, schemaName}
const subscriptions = new Map(); // subscription id -> channel
let dirty = false;

function connect() {
  const ws = new WebSocket(`ws://${location.host}/`, ["foxglove.websocket.v1"]);
  ws.binaryType = "arraybuffer";
  ws.onopen = () => {
    // A new session: the server's channel and subscription ids start over.
    channels.clear();
    subscriptions.clear();
    document.getElementById("connection").textContent = `connected to ${location.host}`;
  };
  ws.onclose = () => {
    document.getElementById("connection").textContent = "disconnected: retrying";
    setTimeout(connect, 1000);
  };
  ws.onmessage = (event) => (typeof event.data === "string" ? onJson(ws, JSON.parse(event.data)) : onBinary(event.data));
}

function onJson(ws, message) {
  if (message.op !== "advertise") return;
  const subscribe = [];
  for (const c of message.channels) {
    const known = channels.has(c.id);
    channels.set(c.id, c);
    if (wanted[c.topic] && !known) {
      const id = subscriptions.size + 1;
      subscriptions.set(id, c);
      subscribe.push({ id, channelId: c.id });
    }
  }
  if (subscribe.length) ws.send(JSON.stringify({ op: "subscribe", subscriptions: subscribe }));
}

function onBinary(buffer) {
  const view = new DataView(buffer);
  if (view.getUint8(0) !== 1) return;
  const channel = subscriptions.get(view.getUint32(1, true));
  if (!channel) return;
  let m;
  try {
    m = decode(channel.schemaName, new Uint8Array(buffer, 13));
    if (m === undefined) return;
  } catch (e) {
    live.errors.push(`${channel.topic}: ${e.message}`);
    return;
  }
  const kind = wanted[channel.topic];
  live.messages[kind] = (live.messages[kind] ?? 0) + 1;
  if (kind === "image") state.image = m;
  else if (kind === "geometry") state.geometry = m;
  else if (kind === "contour") state.contours.set(m.section_id, m);
  else if (kind === "desired") state.desired.set(m.section_id, m);
  else if (kind === "status") state.status = m;
  else if (kind === "features") {
    series.errors.names = m.names;
    state.errorNorm = Math.hypot(...m.error);
    state.frame = m.frame_sequence;
    push(series.errors, m.header.stamp, m.error);
  } else if (kind === "twist") {
    push(series.velocities, m.header.stamp, [m.linear.x, m.linear.y, m.linear.z, m.angular.x, m.angular.y, m.angular.z]);
  }
  dirty = true;
}

function push(s, t, values) {
  s.rows.push({ t, values });
  while (s.rows.length && s.rows[0].t < t - WINDOW_S) s.rows.shift();
}

function drawImage() {
  const canvas = document.getElementById("image");
  const ctx = canvas.getContext("2d");
  const im = state.image;
  if (!im || im.encoding !== "mono8") return;
  if (canvas.width !== im.width || canvas.height !== im.height) {
    canvas.width = im.width;
    canvas.height = im.height;
  }
  const pixels = ctx.createImageData(im.width, im.height);
  for (let row = 0; row < im.height; ++row)
    for (let col = 0; col < im.width; ++col) {
      const v = im.data[row * im.step + col];
      const i = 4 * (row * im.width + col);
      pixels.data[i] = pixels.data[i + 1] = pixels.data[i + 2] = v;
      pixels.data[i + 3] = 255;
    }
  ctx.putImageData(pixels, 0, 0);
  const g = state.geometry;
  if (!g) return;
  const toPixel = (p) => [(p.x - g.origin_x) / g.spacing_x, (p.y - g.origin_y) / g.spacing_y];
  const outline = (contours, color) => {
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    for (const c of contours.values()) {
      if (!c.points.length) continue;
      ctx.beginPath();
      c.points.forEach((p, i) => (i ? ctx.lineTo(...toPixel(p)) : ctx.moveTo(...toPixel(p))));
      ctx.closePath();
      ctx.stroke();
    }
  };
  outline(state.desired, "#f44");
  outline(state.contours, "#3f3");
}

function drawPlot(id, s) {
  const canvas = document.getElementById(id);
  const ctx = canvas.getContext("2d");
  ctx.fillStyle = "#000";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.strokeStyle = "#333";
  ctx.beginPath();
  ctx.moveTo(0, canvas.height / 2);
  ctx.lineTo(canvas.width, canvas.height / 2);
  ctx.stroke();
  if (s.rows.length < 2) return;
  const t1 = s.rows[s.rows.length - 1].t;
  const t0 = t1 - WINDOW_S;
  // Each series on its own scale (metres and radians mix): ±1 = its largest |value| in the window.
  const n = s.rows[0].values.length;
  const max = new Array(n).fill(1e-12);
  for (const r of s.rows) r.values.forEach((v, k) => (max[k] = Math.max(max[k], Math.abs(v))));
  const x = (t) => ((t - t0) / WINDOW_S) * canvas.width;
  const y = (v, k) => canvas.height / 2 - (v / max[k]) * (canvas.height / 2 - 4);
  for (let k = 0; k < n; ++k) {
    ctx.strokeStyle = COLORS[k % COLORS.length];
    ctx.beginPath();
    s.rows.forEach((r, i) => (i ? ctx.lineTo(x(r.t), y(r.values[k], k)) : ctx.moveTo(x(r.t), y(r.values[k], k))));
    ctx.stroke();
  }
  // Names come from the graph: set as text, never as HTML.
  const legend = document.getElementById(`${id}-legend`);
  legend.replaceChildren(
    ...s.names.map((name, k) => {
      const span = document.createElement("span");
      span.style.color = COLORS[k % COLORS.length];
      span.textContent = `${name} ±${(max[k] ?? 0).toPrecision(2)}`;
      return span;
    }),
  );
}

function drawStatus() {
  const s = state.status;
  if (!s) return;
  // The status is latched (sent when the state changes); the error norm of the latest features is live.
  const now = state.errorNorm === undefined ? "" : `\nframe ${state.frame}: |s − s*| ${state.errorNorm.toExponential(3)}`;
  document.getElementById("status").textContent =
    `state ${STATES[s.state] ?? s.state}, target ${s.target_id}${s.fault_reason ? `, fault: ${s.fault_reason}` : ""}${now}`;
}

function frame() {
  requestAnimationFrame(frame);  // first: a drawing error must not stop the page
  if (!dirty) return;
  dirty = false;
  try {
    drawImage();
    drawPlot("errors", series.errors);
    drawPlot("velocities", series.velocities);
    drawStatus();
    live.framesDrawn++;
  } catch (e) {
    live.errors.push(`drawing: ${e.message}`);
  }
}

connect();
requestAnimationFrame(frame);
