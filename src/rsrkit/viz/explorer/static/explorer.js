// rsrkit explorer page: sliders -> JSON requests over one websocket; the server answers
// with meshcat scene commands (binary, drawn by MeshCat.Viewer) and readouts (JSON).
// Units on the wire are SI and radians; the page shows degrees and millimetres.
"use strict";

const DEG = 180 / Math.PI;

function startExplorer(pane, withControls) {
  const viewer = new MeshCat.Viewer(pane);
  window.viewer = viewer;
  const ex = {
    viewer: viewer, controls: null, state: null, analysis: null, states: 0,
    sent: 0, inflight: null, pending: null, dragging: false, nextId: 1, cloud: null,
    lastError: null, batches: 0, applyMs: 0,
  };
  window.explorer = ex;
  const ws = new WebSocket(`ws://${location.host}/ws`);
  ws.binaryType = "arraybuffer";
  ex.ws = ws;

  ws.onmessage = (event) => {
    if (typeof event.data !== "string") {
      // A batch of meshcat commands: (4-byte big-endian length, msgpack bytes) each.
      const t0 = performance.now();
      const view = new DataView(event.data);
      for (let at = 0; at < view.byteLength;) {
        const n = view.getUint32(at);
        viewer.handle_command_bytearray(new Uint8Array(event.data, at + 4, n));
        at += 4 + n;
      }
      ex.batches += 1;
      ex.applyMs += performance.now() - t0;  // time spent applying scene commands
      return;
    }
    const msg = JSON.parse(event.data);
    if (msg.type === "controls") {
      ex.controls = msg;
      if (withControls) buildControls(ex, msg);
    } else if (msg.type === "state") {
      ex.state = msg;
      ex.states += 1;
      if (withControls) showState(ex, msg);
      if (ex.inflight !== null && msg.id === ex.inflight) { ex.inflight = null; pump(ex); }
    } else if (msg.type === "analysis") {
      ex.analysis = msg;
      if (withControls) showAnalysis(msg);
    } else if (msg.type === "cloud") {
      ex.cloud = msg;
      if (withControls) {
        text("cloud", msg.points === null ? `computing the cloud of ${msg.frame}...`
          : `${msg.points} closed poses of ${msg.frame}`);
      }
    } else if (msg.type === "where") {
      if (withControls) fillTarget(msg.position);
    } else if (msg.type === "error") {
      ex.lastError = msg.message;
      if (withControls) say(msg.message, "error");
      if (ex.inflight !== null && msg.id === ex.inflight) { ex.inflight = null; pump(ex); }
    }
  };
  ws.onclose = () => { if (withControls) say("the explorer server has stopped", "error"); };
  return ex;
}

// -- requests: one in flight, the latest pending one wins ------------------------------
function request(ex, msg) { ex.pending = msg; pump(ex); }

function pump(ex) {
  if (ex.inflight !== null || ex.pending === null || ex.ws.readyState !== 1) return;
  const msg = ex.pending;
  ex.pending = null;
  msg.id = ex.nextId++;
  ex.inflight = msg.id;
  ex.sent += 1;
  ex.ws.send(JSON.stringify(msg));
}

function send(ex, msg) {
  // Toggles and look-ups: not coalesced.
  if (ex.ws.readyState === 1) ex.ws.send(JSON.stringify(msg));
}

// -- building the panel ----------------------------------------------------------------
function el(tag, attrs, parent) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "text") node.textContent = v; else node.setAttribute(k, v);
  }
  if (parent) parent.appendChild(node);
  return node;
}

function text(id, value) { document.getElementById(id).textContent = value; }

function say(message, kind) {
  const box = document.getElementById("message");
  box.textContent = message;
  box.className = message ? kind : "";
}

// A motor shown in degrees (revolute) or millimetres (prismatic).
function shownScale(unit) { return unit === "m" ? 1000 : DEG; }

function slider(parent, id, name, lo, hi, scale, step, onInput) {
  const row = el("div", { class: "control" }, parent);
  el("span", { class: "name", text: name, title: name }, row);
  // step "any": a typed value is sent as typed, not snapped to a grid of the range.
  const range = el("input", {
    type: "range", id: id, min: String(lo * scale), max: String(hi * scale), step: "any",
  }, row);
  const box = el("input", { type: "number", id: id + "-value", step: step }, row);
  el("div", {
    class: "limits", text: `[${(lo * scale).toFixed(1)}, ${(hi * scale).toFixed(1)}]`,
  }, row);
  return { range, box, scale };
}

function buildControls(ex, controls) {
  const motors = document.getElementById("motors");
  motors.innerHTML = "";
  ex.motorInputs = controls.motors.map((m, k) => {
    const s = slider(motors, `motor-${k}`, m.name, m.lower, m.upper, shownScale(m.unit), 0.05);
    const sendMotors = () => request(ex, { op: "motors", values: motorValues(ex) });
    s.range.addEventListener("input", () => { s.box.value = s.range.value; sendMotors(); });
    s.box.addEventListener("change", () => { s.range.value = s.box.value; sendMotors(); });
    s.range.addEventListener("pointerdown", () => { ex.dragging = true; });
    s.range.addEventListener("pointerup", () => { ex.dragging = false; resync(ex); });
    return s;
  });
  ex.taskInputs = [];
  if (controls.task.length) {
    document.getElementById("task-section").hidden = false;
    const task = document.getElementById("task");
    task.innerHTML = "";
    ex.taskInputs = controls.task.map((t) => {
      const scale = t.unit === "m" ? 1000 : DEG;
      const s = slider(task, `task-${t.name}`, t.name, t.lower, t.upper, scale, 0.05);
      const sendTask = () => {
        const v = ex.taskInputs.map((x) => Number(x.range.value) / x.scale);
        request(ex, { op: "task", z: v[0], rx: v[1], ry: v[2] });
      };
      s.range.addEventListener("input", () => { s.box.value = s.range.value; sendTask(); });
      s.box.addEventListener("change", () => { s.range.value = s.box.value; sendTask(); });
      s.range.addEventListener("pointerdown", () => { ex.dragging = true; });
      s.range.addEventListener("pointerup", () => { ex.dragging = false; resync(ex); });
      return s;
    });
  }
  const select = document.getElementById("target-frame");
  select.innerHTML = "";
  for (const name of controls.frames) el("option", { value: name, text: name }, select);
  select.addEventListener("change", () => send(ex, { op: "where", frame: select.value }));
  document.getElementById("target-go").addEventListener("click", () => {
    const p = ["x", "y", "z"].map((a) => Number(document.getElementById(`target-${a}`).value) / 1000);
    request(ex, { op: "target", frame: select.value, position: p });
  });
  send(ex, { op: "where", frame: select.value });
  for (const name of ["screws", "frames", "knees", "workspace"]) {
    const box = document.getElementById(`toggle-${name}`);
    box.checked = Boolean(controls.toggles[name]);
    box.addEventListener("change", () => {
      if (name === "workspace") {
        send(ex, { op: "cloud_frame", frame: select.value });
      }
      send(ex, { op: "toggle", name: name, on: box.checked });
    });
  }
}

function motorValues(ex) {
  return ex.motorInputs.map((s) => Number(s.range.value) / s.scale);
}

function fillTarget(position) {
  ["x", "y", "z"].forEach((a, k) => {
    document.getElementById(`target-${a}`).value = (position[k] * 1000).toFixed(2);
  });
}

// Sliders follow the pose shown (after IK, or back to the last good pose after a refusal),
// except the one being dragged.
function resync(ex) {
  const st = ex.state;
  if (!st || ex.dragging) return;
  // Full precision in the slider (it is what the next request sends), 2 decimals shown.
  st.motors.forEach((v, k) => {
    const s = ex.motorInputs[k];
    s.range.value = String(v * s.scale);
    s.box.value = (v * s.scale).toFixed(2);
  });
  if (st.task && ex.taskInputs.length) {
    st.task.forEach((v, k) => {
      const s = ex.taskInputs[k];
      s.range.value = String(v * s.scale);
      s.box.value = (v * s.scale).toFixed(2);
    });
  }
}

function showState(ex, st) {
  if (st.ok) say("", ""); else say(`${st.message} (the view keeps the last good pose)`, "error");
  if (st.ok || !ex.dragging) resync(ex);
  const poses = document.getElementById("poses");
  poses.innerHTML = "";
  for (const [name, f] of Object.entries(st.frames)) {
    const p = f.position.map((v) => (v * 1000).toFixed(3)).join(", ");
    const r = f.rotation_vector.map((v) => (v * DEG).toFixed(3)).join(", ");
    const row = el("tr", { "data-frame": name }, poses);
    el("td", { text: name }, row);
    el("td", { text: `(${p}) mm, rotation vector (${r}) deg` }, row);
  }
  // The target boxes follow the selected frame while nobody is typing in them.
  const selected = document.getElementById("target-frame").value;
  const typing = document.activeElement && document.activeElement.id.startsWith("target-");
  if (st.ok && st.frames[selected] && !typing) fillTarget(st.frames[selected].position);
  text("residual", `${st.residual.toExponential(2)} m`);
  text("elapsed", `${st.request}: ${(1000 * st.elapsed).toFixed(1)} ms in the solver and scene`);
  text("mode", st.mode);
  const rc = document.getElementById("rcond");
  rc.textContent = `${st.rcond.toExponential(2)} (passive block, 0 = forward singular)`;
  rc.className = `band-${st.band}`;
}

function showAnalysis(a) {
  if (a.message) { text("mobility", a.message); return; }
  text("mobility", `${a.mobility} (platform ${a.platform}: ${a.platform_dof} DOF)`);
  text("motion-type", a.motion_type + (a.actuation_ok ? "" : " (motors do not determine it)"));
  const s = Object.entries(a.sigma_min).map(([k, v]) =>
    `${k} ${v === null ? "-" : v.toExponential(2)} (${a.ratio[k] === null ? "-" : a.ratio[k].toExponential(1)})`);
  text("sigma", s.join(", "));
  const band = document.getElementById("band");
  band.textContent = a.band === "regular" ? "regular"
    : a.band === "near" ? "near a singularity" : `singular: ${a.singular.join(", ")}`;
  band.className = `band-${a.band}`;
}
