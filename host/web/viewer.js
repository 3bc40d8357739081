// SPDX-License-Identifier: MIT
// The viewer's page (docs/viewer.md): it keeps a scene document, changes it as the user drags,
// edits the transfer function or the mode, and asks the server to render it (POST /api/render).
// While the pointer is down it asks for a reduced frame, on release for the full one; at most
// one request is in flight, and the newest change wins.
"use strict";

const viewer = {
  scene: null,      // the scene document the page renders
  original: null,   // as the server gave it (reset)
  volume: null,     // dims, spacing, value range, histogram
  points: [],       // the transfer function: [value, r, g, b, opacity, ...]
  selected: -1,
  client: Math.random().toString(36).slice(2),
  seq: 0,
  inFlight: false,
  pending: null,    // the scale of a render asked while one was in flight
  report: null,
  image: null,     // the frame shown: {type, data (base64)}
  frames: 0,        // frames shown (the tests wait on it)
};
window.viewer = viewer;

const $ = (id) => document.getElementById(id);
const clone = (x) => JSON.parse(JSON.stringify(x));

// ---- vectors -------------------------------------------------------------------------------
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const mul = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => mul(a, 1 / Math.hypot(a[0], a[1], a[2]));
// v turned by angle about the unit axis k (Rodrigues).
function rotate(v, k, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  return add(add(mul(v, c), mul(cross(k, v), s)), mul(k, dot(k, v) * (1 - c)));
}

// ---- the server ----------------------------------------------------------------------------
async function api(path, body) {
  const response = await fetch(path, body === undefined ? {} : {
    method: "POST", headers: {"Content-Type": "application/json"}, body: JSON.stringify(body)});
  const json = await response.json();
  if (!response.ok) throw new Error(json.error || response.statusText);
  return json;
}

function showError(message) {
  const box = $("error");
  box.hidden = !message;
  box.textContent = message || "";
}

// The transfer function into the scene: the points' form, keeping the index mode.
function sceneLut() {
  const old = viewer.scene.lut;
  const lut = {points: viewer.points.map((p) => p.slice())};
  if (old && typeof old === "object" && old.index) lut.index = old.index;
  return lut;
}

function render(scale) {
  if (viewer.inFlight) { viewer.pending = Math.max(viewer.pending || 0, scale); return; }
  viewer.inFlight = true;
  const seq = ++viewer.seq;
  // A named view or a fit is placed by the server: its answer's camera replaces the scene's.
  // Otherwise the page's camera is the truth (it may have moved on while this frame rendered).
  const placed = ["view", "fit", "azimuth", "elevation", "distance"].some((k) => k in (viewer.scene.camera || {}));
  $("status").textContent = scale < 1 ? "rendering (preview)" : "rendering";
  // Previews as JPEG (a fifth of the bytes, faster to encode), the full frame as PNG.
  api("/api/render", {client: viewer.client, seq, scale, scene: viewer.scene,
                      format: scale < 1 ? "jpeg" : "png"})
    .then((r) => {
      if (r.superseded) return;
      showError("");
      if (placed) adoptCamera(r.camera);
      if (r.lut_points && !Array.isArray(viewer.scene.lut?.points)) {
        viewer.points = r.lut_points; drawTf();
      }
      viewer.report = r.report;
      viewer.image = {type: r.image_type, data: r.image};
      const img = $("frame");
      img.onload = () => { viewer.frames++; img.dataset.scale = String(scale); };
      img.src = `data:${r.image_type};base64,${r.image}`;
      showReport(r.report, scale);
      $("status").textContent = `${r.width} x ${r.height}`;
    })
    .catch((e) => { showError(e.message); $("status").textContent = "error"; })
    .finally(() => {
      viewer.inFlight = false;
      if (viewer.pending !== null) { const s = viewer.pending; viewer.pending = null; render(s); }
    });
}

// The camera as rendered, explicit: a named view or a fit becomes its eye, centre and up.
function adoptCamera(c) {
  const cam = viewer.scene.camera || {};
  for (const k of ["view", "fit", "azimuth", "elevation", "distance"]) delete cam[k];
  Object.assign(cam, {projection: c.projection, eye: c.eye, center: c.center, up: c.up,
                      width: c.width, height: c.height});
  if (c.fov_deg !== undefined) cam.fov_deg = c.fov_deg;
  if (c.view_height !== undefined) cam.view_height = c.view_height;
  viewer.scene.camera = cam;
  $("fov").value = cam.fov_deg !== undefined ? cam.fov_deg : "";
}

function showReport(r, scale) {
  const ms = r.simulated_ns / 1e6;
  $("sim-ms").textContent = `${ms.toFixed(1)} ms` + (scale < 1 ? " (preview size)" : "");
  $("fps").textContent = (1000 / ms).toFixed(1);
  $("wall-ms").textContent = `${(r.render_wall_seconds * 1000).toFixed(0)} ms (${r.simulator.threads} threads)`;
  $("rays").textContent = `${r.rays} / ${r.samples}`;
  $("computed").textContent = String(r.simulator.computed_samples);
  $("stalls").textContent = `${r.vmu.bank_conflicts} / ${r.vmu.stall_cycles}`;
  $("transactions").textContent = Object.entries(r.transactions).map(([k, v]) => `${k} ${v}`).join(", ");
}

// ---- the camera by mouse -------------------------------------------------------------------
function setupCamera() {
  const img = $("frame");
  let last = null;
  img.addEventListener("pointerdown", (e) => {
    last = {x: e.clientX, y: e.clientY, pan: e.shiftKey};
    try { img.setPointerCapture(e.pointerId); } catch (_) { /* a synthetic pointer */ }
    img.classList.add("dragging");
  });
  // A named view is placed by the server: until its answer the camera has no eye to move.
  const movable = () => Array.isArray(viewer.scene.camera?.eye) && Array.isArray(viewer.scene.camera?.center);
  img.addEventListener("pointermove", (e) => {
    if (!last || !movable()) return;
    const dx = e.clientX - last.x, dy = e.clientY - last.y;
    last.x = e.clientX; last.y = e.clientY;
    if (dx === 0 && dy === 0) return;
    const c = viewer.scene.camera;
    const forward = sub(c.center, c.eye);
    const right = norm(cross(forward, c.up));
    const up = norm(cross(right, forward));
    if (last.pan) {
      const distance = Math.hypot(...forward);
      const half = c.projection === "parallel" ? c.view_height / 2
                                               : distance * Math.tan((c.fov_deg || 30) * Math.PI / 360);
      const px = 2 * half / (img.clientHeight || 512); // world units a pixel of the frame
      const shift = add(mul(right, -dx * px), mul(up, dy * px));
      c.eye = add(c.eye, shift); c.center = add(c.center, shift);
    } else {
      let offset = sub(c.eye, c.center);
      offset = rotate(offset, norm(c.up), -dx * 0.01);
      const r2 = norm(cross(mul(offset, -1), c.up));
      const turned = rotate(offset, r2, dy * 0.01);
      // Not over the pole: the up vector stays meaningful.
      if (Math.abs(dot(norm(turned), norm(c.up))) < 0.98) offset = turned;
      c.eye = add(c.center, offset);
    }
    render(0.5);
  });
  const release = () => {
    if (!last) return;
    last = null; img.classList.remove("dragging");
    render(1);
  };
  img.addEventListener("pointerup", release);
  img.addEventListener("pointercancel", release);
  img.addEventListener("wheel", (e) => {
    e.preventDefault();
    if (!movable()) return;
    const c = viewer.scene.camera, f = Math.exp(e.deltaY * 0.001);
    if (c.projection === "parallel") c.view_height *= f;
    else c.eye = add(c.center, mul(sub(c.eye, c.center), f));
    render(0.5);
    clearTimeout(viewer.wheelTimer);
    viewer.wheelTimer = setTimeout(() => render(1), 250);
  }, {passive: false});
  for (const b of document.querySelectorAll("#views button[data-view]")) {
    b.addEventListener("click", () => {
      const c = viewer.scene.camera;
      viewer.scene.camera = {projection: c.projection, view: b.dataset.view, fit: true,
                             width: c.width, height: c.height,
                             ...(c.fov_deg !== undefined ? {fov_deg: c.fov_deg} : {view_height: c.view_height})};
      render(1);
    });
  }
  $("reset").addEventListener("click", () => {
    viewer.scene = clone(viewer.original);
    viewer.points = clone(viewer.originalPoints);
    syncControls(); drawTf(); render(1);
  });
}

// ---- the transfer-function editor ----------------------------------------------------------
function tfGeometry() {
  const canvas = $("tf");
  const [lo, hi] = viewer.volume.value_range;
  return {canvas, lo, hi,
          x: (v) => (v - lo) / (hi - lo) * canvas.width,
          y: (a) => canvas.height - 4 - a * (canvas.height - 8),
          value: (x) => lo + x / canvas.width * (hi - lo),
          opacity: (y) => Math.min(1, Math.max(0, (canvas.height - 4 - y) / (canvas.height - 8)))};
}

const hex = (p) => "#" + [p[1], p[2], p[3]].map((c) =>
  Math.round(Math.min(1, Math.max(0, c)) * 255).toString(16).padStart(2, "0")).join("");

function drawTf() {
  const g = tfGeometry(), ctx = g.canvas.getContext("2d");
  ctx.clearRect(0, 0, g.canvas.width, g.canvas.height);
  const counts = viewer.volume.histogram.counts, top = Math.log1p(Math.max(...counts));
  ctx.fillStyle = "#2b3040";
  const w = g.canvas.width / counts.length;
  counts.forEach((n, i) => {
    const h = Math.log1p(n) / top * (g.canvas.height - 8);
    ctx.fillRect(i * w, g.canvas.height - 4 - h, w - 1, h);
  });
  ctx.strokeStyle = "#dde"; ctx.beginPath();
  viewer.points.forEach((p, i) => { const f = i ? "lineTo" : "moveTo"; ctx[f](g.x(p[0]), g.y(p[4])); });
  ctx.stroke();
  viewer.points.forEach((p, i) => {
    ctx.fillStyle = hex(p); ctx.strokeStyle = i === viewer.selected ? "#ff0" : "#888";
    ctx.beginPath(); ctx.arc(g.x(p[0]), g.y(p[4]), 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
  });
}

function setupTf() {
  const canvas = $("tf");
  let dragging = -1;
  const at = (e) => { const r = canvas.getBoundingClientRect();
    return {x: (e.clientX - r.left) * canvas.width / r.width, y: (e.clientY - r.top) * canvas.height / r.height}; };
  const nearest = (q) => {
    const g = tfGeometry();
    let best = -1, d = 64;
    viewer.points.forEach((p, i) => { const dd = (g.x(p[0]) - q.x) ** 2 + (g.y(p[4]) - q.y) ** 2; if (dd < d) { d = dd; best = i; } });
    return best;
  };
  const changed = (scale) => { viewer.scene.lut = sceneLut(); $("preset").value = ""; drawTf(); render(scale); };
  canvas.addEventListener("pointerdown", (e) => {
    const q = at(e), g = tfGeometry();
    let i = nearest(q);
    if (i < 0) { // a new point, coloured as the function is there
      const v = g.value(q.x);
      const after = viewer.points.findIndex((p) => p[0] > v);
      const base = viewer.points[Math.max(0, after < 0 ? viewer.points.length - 1 : after - 1)];
      const p = base.slice(); p[0] = v; p[4] = g.opacity(q.y);
      i = after < 0 ? viewer.points.length : after;
      viewer.points.splice(i, 0, p);
      changed(0.5);
    }
    viewer.selected = dragging = i;
    $("tf-colour").value = hex(viewer.points[i]);
    try { canvas.setPointerCapture(e.pointerId); } catch (_) { /* a synthetic pointer */ }
    drawTf();
  });
  canvas.addEventListener("pointermove", (e) => {
    if (dragging < 0) return;
    const q = at(e), g = tfGeometry(), pts = viewer.points, p = pts[dragging];
    // Strictly between the neighbours: the scene's point values must increase.
    const eps = (g.hi - g.lo) * 1e-4;
    const lo = dragging > 0 ? pts[dragging - 1][0] + eps : g.lo;
    const hi = dragging < pts.length - 1 ? pts[dragging + 1][0] - eps : g.hi;
    p[0] = Math.min(hi, Math.max(lo, g.value(q.x)));
    p[4] = g.opacity(q.y);
    changed(0.5);
  });
  canvas.addEventListener("pointerup", () => { if (dragging >= 0) { dragging = -1; changed(1); } });
  canvas.addEventListener("dblclick", (e) => {
    const i = nearest(at(e));
    if (i >= 0 && viewer.points.length > 2) { viewer.points.splice(i, 1); viewer.selected = -1; changed(1); }
  });
  $("tf-colour").addEventListener("input", (e) => {
    const p = viewer.points[viewer.selected];
    if (!p) return;
    const c = e.target.value;
    [1, 2, 3].forEach((k, j) => { p[k] = parseInt(c.slice(1 + 2 * j, 3 + 2 * j), 16) / 255; });
    changed(1);
  });
  $("preset").addEventListener("change", (e) => {
    if (!e.target.value) return;
    viewer.scene.lut = e.target.value;
    render(1); // the answer carries the preset's points for the editor
  });
}

// ---- the mode's controls -------------------------------------------------------------------
function syncControls() {
  const s = viewer.scene, sh = s.shading || {}, dp = s.datapath || {};
  $("model").value = s.model || "discrete";
  $("projection").value = (s.camera && s.camera.projection) || "perspective";
  $("shading").value = sh.gradient ? "gradient" : sh.depth_gradient ? "depth" : "none";
  $("precision").value = dp.precision || "float";
  $("opacity-correction").checked = !!dp.opacity_correction;
  $("raytrace").checked = s.mode === "raytrace";
  $("fov").value = s.camera && s.camera.fov_deg !== undefined ? s.camera.fov_deg : "";
  $("size").value = String((s.camera && s.camera.width) || 512);
}

function setupControls() {
  const s = () => viewer.scene;
  const on = (id, f) => $(id).addEventListener("change", () => { f($(id)); render(1); });
  on("model", (e) => { s().model = e.value; });
  on("projection", (e) => {
    const c = s().camera;
    c.projection = e.value;
    const d = Math.hypot(...sub(c.center, c.eye));
    if (e.value === "parallel" && c.view_height === undefined) c.view_height = 2 * d * Math.tan((c.fov_deg || 30) * Math.PI / 360);
    if (e.value === "perspective" && c.fov_deg === undefined) c.fov_deg = 30;
  });
  on("shading", (e) => {
    const old = s().shading || {};
    const terms = {ambient: old.ambient ?? 0.25, diffuse: old.diffuse ?? 0.75};
    s().shading = e.value === "depth" ? {depth_gradient: true, ...terms}
                : e.value === "gradient" ? {gradient: true, ...terms} : {depth_gradient: false};
  });
  on("precision", (e) => { s().datapath = {...(s().datapath || {}), precision: e.value}; });
  on("opacity-correction", (e) => { s().datapath = {...(s().datapath || {}), opacity_correction: e.checked}; });
  on("fov", (e) => { s().camera.fov_deg = Number(e.value); });
  on("size", (e) => { s().camera.width = s().camera.height = Number(e.value); });
  const raytrace = () => {
    if ($("raytrace").checked) {
      // What ray tracing runs on (s.4.2.2): the discrete model, no shading, float, no section.
      s().mode = "raytrace";
      s().model = "discrete";
      s().shading = {depth_gradient: false};
      s().datapath = {...(s().datapath || {}), precision: "float"};
      delete s().cross_section;
      $("section").checked = false;
      s().raytrace = {...(s().raytrace || {delta: 40}), max_bounces: Number($("bounces").value)};
      syncControls();
    } else { s().mode = "volume"; delete s().raytrace; }
  };
  on("raytrace", raytrace);
  on("bounces", raytrace);
  const box = () => viewer.volume.dims.map((n, i) => n * viewer.volume.spacing[i]);
  const cut = () => {
    if (!$("cut").checked) { delete s().cut_planes; return; }
    const axis = "xyz".indexOf($("cut-axis").value), b = box();
    const point = b.map((x) => x / 2), normal = [0, 0, 0];
    point[axis] = b[axis] * Number($("cut-at").value); normal[axis] = 1;
    s().cut_planes = [{point, normal}];
  };
  on("cut", cut); on("cut-axis", cut); on("cut-at", cut);
  on("section", (e) => {
    if (!e.checked) { delete s().cross_section; return; }
    const b = box();
    s().cross_section = {point: b.map((x) => x / 2), normal: [0, 0, 1], over_volume: true};
  });
  $("reference").addEventListener("click", () => {
    $("reference-result").textContent = "rendering the reference...";
    api("/api/reference", {scene: viewer.scene, scale: 0.5})
      .then((r) => { $("reference-result").textContent = `RMSE ${r.rmse.toFixed(4)} at ${r.width} x ${r.height}`; })
      .catch((e) => { $("reference-result").textContent = ""; showError(e.message); });
  });
}

// ---- files ---------------------------------------------------------------------------------
function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob); a.download = name; a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
const bytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));

function setupFiles() {
  // Each download its own client: a second click does not supersede the first.
  const once = () => `${viewer.client}-file-${Date.now()}-${Math.random()}`;
  $("dl-png").addEventListener("click", () => {
    api("/api/render", {client: once(), seq: 1, scale: 1, scene: viewer.scene})
      .then((r) => download("frame.png", new Blob([bytes(r.image)], {type: "image/png"})))
      .catch((e) => showError(e.message));
  });
  $("dl-report").addEventListener("click", () => viewer.report && download("report.json", new Blob([JSON.stringify(viewer.report, null, 2)])));
  $("dl-scene").addEventListener("click", () => download("scene.json", new Blob([JSON.stringify(viewer.scene, null, 2)])));
  $("dl-exr").addEventListener("click", () => {
    api("/api/render", {client: once(), seq: 1, scale: 1, scene: viewer.scene, exr: true})
      .then((r) => download("frame.exr", new Blob([bytes(r.exr)], {type: "image/x-exr"})))
      .catch((e) => showError(e.message));
  });
  $("load-scene").addEventListener("change", async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    try {
      viewer.scene = JSON.parse(await file.text());
      if (Array.isArray(viewer.scene.lut?.points)) viewer.points = clone(viewer.scene.lut.points);
      syncControls(); drawTf(); render(1);
    } catch (err) { showError(`${file.name}: ${err.message}`); }
  });
}

async function start() {
  try {
    const doc = await api("/api/scene");
    viewer.volume = await api("/api/volume");
    viewer.points = doc.lut_points; delete doc.lut_points;
    for (const name of doc.presets || []) {
      const o = document.createElement("option"); o.textContent = name; $("preset").appendChild(o);
    }
    delete doc.presets;
    viewer.scene = doc;
    viewer.original = clone(doc);
    viewer.originalPoints = clone(viewer.points);
    $("scene-name").textContent = doc.name || "";
    syncControls(); setupCamera(); setupTf(); setupControls(); setupFiles(); drawTf();
    render(1);
  } catch (e) { showError(e.message); }
}
start();
