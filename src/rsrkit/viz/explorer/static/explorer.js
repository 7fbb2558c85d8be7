// rsrkit explorer page: sliders -> JSON requests over one websocket; the server answers
// with meshcat scene commands (binary, drawn by MeshCat.Viewer) and readouts (JSON).
// Units on the wire are SI and radians; the page shows degrees and millimetres.
// Each page with controls is a tab with its own session on the server; a page without
// (the view alone) mirrors a tab: `mirror` is its number (tab 0: the Python caller's).
"use strict";

const DEG = 180 / Math.PI;
//: Window [ms] over which the solve and frame rates are counted.
const RATE_WINDOW = 1000;

function startExplorer(pane, withControls, mirror) {
  const viewer = new MeshCat.Viewer(pane);
  window.viewer = viewer;
  const ex = {
    viewer: viewer, controls: null, state: null, analysis: null, states: 0,
    sent: 0, inflight: null, pending: null, dragging: false, nextId: 1, cloud: null,
    lastError: null, batches: 0, applyMs: 0, solveTimes: [], batchTimes: [], frameTimes: [],
    rates: null, closed: null,
  };
  window.explorer = ex;
  const query = mirror === undefined || mirror === null ? "" : `?mirror=${encodeURIComponent(mirror)}`;
  const ws = new WebSocket(`ws://${location.host}/ws${query}`);
  ws.binaryType = "arraybuffer";
  ex.ws = ws;
  startRates(ex, withControls);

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
      ex.batchTimes.push(t0);
      ex.applyMs += performance.now() - t0;  // time spent applying scene commands
      countRates(ex, withControls);
      return;
    }
    const msg = JSON.parse(event.data);
    if (msg.type === "controls") {
      ex.controls = msg;
      showTab(msg);
      if (withControls) buildControls(ex, msg);
    } else if (msg.type === "state") {
      ex.state = msg;
      ex.states += 1;
      if (msg.request !== "home") {
        ex.solveTimes.push(performance.now());
        countRates(ex, withControls);
      }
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
    } else if (msg.type === "closed") {  // no tab for this page (any more): why
      ex.closed = msg.message;
      if (withControls) say(msg.message, "error"); else showTabNote(msg.message);
    } else if (msg.type === "error") {
      ex.lastError = msg.message;
      if (withControls) say(msg.message, "error");
      if (ex.inflight !== null && msg.id === ex.inflight) { ex.inflight = null; pump(ex); }
    }
  };
  ws.onclose = () => {
    if (ex.closed !== null) return;  // the server said why
    if (withControls) say("the explorer server has stopped", "error");
    else showTabNote("the explorer server has stopped");
  };
  return ex;
}

// -- which tab this page is ------------------------------------------------------------
function showTab(controls) {
  const note = controls.drives
    ? `tab ${controls.tab}: a session of its own (another tab has its own pose)`
    : `this view mirrors tab ${controls.tab}, which drives it` +
      (controls.tab === 0 ? " (the session driven from Python)" : "");
  showTabNote(note);
}

function showTabNote(note) {
  const node = document.getElementById("tab");
  if (node) node.textContent = note;
}

// -- solve and frame rates ---------------------------------------------------------------
function startRates(ex, withControls) {
  const frame = (t) => { ex.frameTimes.push(t); requestAnimationFrame(frame); };
  requestAnimationFrame(frame);
  setInterval(() => countRates(ex, withControls), 250);
}

//: Count the solves, scene updates and frames of the last RATE_WINDOW, and show them.
//: Called every 250 ms and at each solve and update, so that the highest rates so far
//: (`peak`) count every one even when the timer runs late on a loaded machine.
function countRates(ex, withControls) {
  const now = performance.now();
  const recent = (times) => {
    while (times.length && times[0] < now - RATE_WINDOW) times.shift();
    return times.length * 1000 / RATE_WINDOW;
  };
  const solves = recent(ex.solveTimes), updates = recent(ex.batchTimes);
  const peak = ex.rates ? ex.rates.peak : { solves: 0, updates: 0 };
  ex.rates = {
    solves: solves, updates: updates, fps: recent(ex.frameTimes),
    peak: { solves: Math.max(peak.solves, solves), updates: Math.max(peak.updates, updates) },
  };
  const node = document.getElementById("rates");
  if (withControls && node) {
    node.textContent = `${ex.rates.solves.toFixed(0)} solves/s; view ` +
      `${ex.rates.updates.toFixed(0)} updates/s, ${ex.rates.fps.toFixed(0)} frames/s`;
  }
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
  // beyond: a value sent that the range input cannot hold (typed outside its range where
  // nothing clamps it: no limits, or limits lifted); null: the range's value is sent.
  return { range, box, scale, lo: lo * scale, hi: hi * scale, beyond: null };
}

function setShown(s, value) {
  s.range.value = String(value);
  s.beyond = Number(s.range.value) === value ? null : value;
}

function shownValue(s) { return s.beyond === null ? Number(s.range.value) : s.beyond; }

// A typed value outside a motor's limits: clamped to the limit, and the page says so.
// An entry that is no finite number (empty, a word, 1e999) puts the shown value back and
// is not sent: false (Number("") is 0, which would move the motor to 0).
function typedMotor(ex, k, s, m) {
  const text = s.box.value.trim();
  const typed = Number(text);
  if (text === "" || !Number.isFinite(typed)) {
    s.box.value = shownValue(s).toFixed(2);
    return false;
  }
  const respected = m.limited && ex.controls.toggles.limits;
  const value = respected ? Math.min(Math.max(typed, s.lo), s.hi) : typed;
  const note = document.getElementById("clamped");
  if (value !== typed) {
    const unit = m.unit === "m" ? " mm" : "°";
    note.textContent = `${m.name}: ${typed.toFixed(2)}${unit} is outside its limits ` +
      `[${s.lo.toFixed(2)}, ${s.hi.toFixed(2)}]${unit}; clamped to the limit ${value.toFixed(2)}${unit}`;
    note.hidden = false;
    s.box.value = value.toFixed(2);
  } else {
    note.textContent = "";
    note.hidden = true;
  }
  setShown(s, value);
  return true;
}

function buildControls(ex, controls) {
  const motors = document.getElementById("motors");
  motors.innerHTML = "";
  ex.motorInputs = controls.motors.map((m, k) => {
    const s = slider(motors, `motor-${k}`, m.name, m.lower, m.upper, shownScale(m.unit), 0.05);
    const sendMotors = () => request(ex, { op: "motors", values: motorValues(ex) });
    s.range.addEventListener("input", () => {
      s.box.value = s.range.value; s.beyond = null; document.getElementById("clamped").hidden = true;
      sendMotors();
    });
    s.box.addEventListener("change", () => { if (typedMotor(ex, k, s, m)) sendMotors(); });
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
        const v = ex.taskInputs.map((x) => shownValue(x) / x.scale);
        request(ex, { op: "task", z: v[0], rx: v[1], ry: v[2] });
      };
      // The task ranges are sampled reach, not limits: a typed value is sent as typed.
      s.range.addEventListener("input", () => {
        s.box.value = s.range.value; s.beyond = null; sendTask();
      });
      s.box.addEventListener("change", () => {
        setShown(s, Number(s.box.value)); sendTask();
      });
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
  // How requests are solved: they may re-ask a refused request, so they wait their turn.
  for (const name of ["any_mode", "limits"]) {
    const box = document.getElementById(`toggle-${name}`);
    box.checked = Boolean(controls.toggles[name]);
    box.addEventListener("change", () => {
      controls.toggles[name] = box.checked;
      request(ex, { op: "toggle", name: name, on: box.checked });
    });
  }
}

function motorValues(ex) {
  return ex.motorInputs.map((s) => shownValue(s) / s.scale);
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
    setShown(s, v * s.scale);
    s.box.value = (v * s.scale).toFixed(2);
  });
  if (st.task && ex.taskInputs.length) {
    st.task.forEach((v, k) => {
      const s = ex.taskInputs[k];
      setShown(s, v * s.scale);
      s.box.value = (v * s.scale).toFixed(2);
    });
  }
}

// A refusal: what happened and what to do, in the page's words; the error behind "details".
function refuse(st) {
  const box = document.getElementById("message");
  box.className = "error";
  box.textContent = "";
  el("div", { class: "summary", text: `${st.summary} (the view keeps the last good pose)` }, box);
  const details = el("details", {}, box);
  el("summary", { text: "details" }, details);
  el("pre", { class: "details", text: st.message }, details);
  for (const name of ["any_mode", "limits"]) {
    const label = document.getElementById(`toggle-${name}`).parentElement;
    label.classList.toggle("suggested", st.actions.includes(name));
  }
}

function showState(ex, st) {
  if (st.ok) say("", ""); else refuse(st);
  if (st.ok) {
    for (const label of document.querySelectorAll(".suggested")) label.classList.remove("suggested");
  }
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
  const each = Object.entries(a.end_effectors).map(([name, [dof, type]]) => `${name}: ${dof} DOF ${type}`);
  text("mobility", `${a.mobility}` + (each.length ? ` (${each.join("; ")})` : ` (${a.platform}: ${a.platform_dof} DOF)`));
  text("motion-type", a.motion_type + (a.actuation_ok ? "" : " (motors do not determine it)"));
  const s = Object.entries(a.sigma_min).map(([k, v]) =>
    `${k} ${v === null ? "-" : v.toExponential(2)} (${a.ratio[k] === null ? "-" : a.ratio[k].toExponential(1)})`);
  text("sigma", s.join(", "));
  const band = document.getElementById("band");
  band.textContent = a.band === "regular" ? "regular"
    : a.band === "near" ? "near a singularity" : `singular: ${a.singular.join(", ")}`;
  band.className = `band-${a.band}`;
  const meaning = document.getElementById("band-meaning");
  meaning.textContent = a.note;  // what the band means, at home or not, and what to do
  meaning.hidden = !a.note;
}
