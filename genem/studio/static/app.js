// GenEM Studio: instruct, watch, shape, keep. Plain ES modules; every text from a model, a user or a file is
// put into the page as text (never as HTML).
import { View3D } from "./view3d.js";
import { Timeline, Plots, lanes } from "./plots.js";

const $ = (id) => document.getElementById(id);
const PERSON_LINE_S = 2.5, MIN_SOUND_S = 1.0;  // as genem.sim.render.scene: how long captions stay up

const S = {
  info: null, behaviour: null, run: null, t: 0, playing: false, speed: 1, job: null, source: null,
  preview: { inFlight: false, pending: null, started: 0 }, lastLatency: null, compare: null, events: [],
};
window.studio = S;  // for the browser tests and the benchmark

// --- small helpers ---------------------------------------------------------------------------------------

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "class") node.className = v;
    else if (k === "dataset") Object.assign(node.dataset, v);
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children.flat()) {
    if (c === undefined || c === null || c === false) continue;
    node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return node;
}

async function api(method, path, body, { raw = false, headers = {} } = {}) {
  const init = { method, headers: { ...headers } };
  if (body !== undefined) {
    if (raw) init.body = body;
    else { init.body = JSON.stringify(body); init.headers["Content-Type"] = "application/json"; }
  }
  const res = await fetch(path, init);
  let data = null;
  try { data = await res.json(); } catch { data = null; }
  if (!res.ok) {
    const d = data && data.detail;
    const message = typeof d === "string" ? d : d && d.message ? d.message
      : Array.isArray(d) ? d.map((x) => `${(x.loc || []).slice(1).join(".")}: ${x.msg}`).join("; ")
      : `${res.status} ${res.statusText}`;
    const err = new Error(message);
    err.status = res.status;
    err.detail = d;
    throw err;
  }
  return data;
}

function status(message, error = false) {
  const s = $("status");
  s.textContent = message || "";
  s.title = message || "";
  s.classList.toggle("error", !!error);
}

function fmt(x) { return typeof x === "number" ? (Number.isInteger(x) ? String(x) : (+x.toFixed(3)).toString()) : String(x); }

// --- start -----------------------------------------------------------------------------------------------

const view = new View3D($("view"));
S.view = view;
const timeline = new Timeline($("timeline"), (t) => { pause(); setTime(t); });
const plots = new Plots($("plots"), (t) => { pause(); setTime(t); });

async function init() {
  const url = new URL(location.href);
  if (url.searchParams.has("token")) {  // the cookie now carries it; keep it out of the address bar
    url.searchParams.delete("token");
    history.replaceState(null, "", url.pathname + url.search + url.hash);
  }
  S.info = await api("GET", "api/info");
  const info = S.info;
  for (const r of info.robots) $("robot").append(el("option", { value: r.name, title: r.summary }, r.name));
  for (const b of info.backends) $("backend").append(el("option", { value: b.name, title: b.note }, b.name));
  $("backend").value = info.backends.some((b) => b.name === info.default_backend) ? info.default_backend : "null";
  const replay = info.backends.find((b) => b.name === "replay");
  for (const t of replay ? replay.transcripts : []) {
    $("replay").append(el("option", { value: t }, t));
    $("feedback-replay").append(el("option", { value: t }, t));
  }
  for (const s of info.scenarios) {
    $("scenario").append(el("option", { value: s.name, title: s.summary }, `${s.name} (${s.people} people)`));
  }
  const oracles = el("optgroup", { label: "oracle behaviours (in this scenario)" });
  for (const o of info.oracles) oracles.append(el("option", { value: `oracle:${o.name}`, title: o.instruction }, `vs oracle: ${o.name}`));
  $("compare").append(oracles, el("optgroup", { label: "behaviours of the workspace", id: "compare-behaviours" }));
  $("workspace-path").textContent = info.workspace;
  backendChanged();
  scenarioChanged();
  await Promise.all([refreshBehaviours(), refreshSkills()]);
  const m = location.hash.match(/^#b=([A-Za-z0-9._-]+)/);
  if (m) await openBehaviour(m[1]);
  S.ready = true;
}

function backendChanged() {
  const b = $("backend").value;
  $("replay-label").hidden = b !== "replay";
  $("model-label").hidden = b !== "openai";
}

function scenarioChanged() {
  const name = $("scenario").value;
  const s = S.info && S.info.scenarios.find((x) => x.name === name);
  $("scenario-summary").textContent = s ? s.summary : "The scenario the retrieved example was made for.";
}

$("backend").addEventListener("change", backendChanged);
$("scenario").addEventListener("change", scenarioChanged);

// --- instruct and the stage stream -----------------------------------------------------------------------

$("instruct-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  const body = { instruction: $("instruction").value.trim(), robot: $("robot").value, backend: $("backend").value };
  if (!body.instruction) { status("the instruction is empty", true); return; }
  if ($("scenario").value) body.scenario = $("scenario").value;
  if (body.backend === "replay") body.replay = $("replay").value;
  if (body.backend === "openai" && $("model").value.trim()) body.model = $("model").value.trim();
  try {
    const r = await api("POST", "api/generate", body);
    $("stages").replaceChildren();
    follow(r.job, "generate", r.behaviour);
  } catch (err) { status(err.message, true); }
});

$("cancel").addEventListener("click", async () => {
  if (!S.job) return;
  try { await api("POST", `api/jobs/${S.job.id}/cancel`); } catch (err) { status(err.message, true); }
});

function stageCard(stage, agent, label) {
  let card = S.job && S.job.cards[stage];
  if (card) return card;
  card = el("div", { class: "stage running", dataset: { stage } },
            el("div", { class: "head" }, el("span", { class: "agent" }, agent || stage),
               el("span", { class: "label dim" }, label || ""), el("span", { class: "secs" }, "…")),
            el("div", { class: "body" }));
  $("stages").append(card);
  if (S.job) S.job.cards[stage] = card;
  return card;
}

function follow(jobId, kind, bid) {
  if (S.source) S.source.close();
  S.job = { id: jobId, kind, behaviour: bid, cards: {}, current: null, started: performance.now() };
  S.events = [];
  $("cancel").disabled = false;
  $("generate").disabled = kind === "generate";
  $("feedback-send").disabled = true;
  if (kind === "feedback") $("stages").append(el("div", { class: "hint" }, `feedback on ${bid}`));
  const source = new EventSource(`api/jobs/${jobId}/events`);
  S.source = source;
  source.onmessage = (m) => {
    const e = JSON.parse(m.data);
    S.events.push(e);
    onEvent(e);
  };
  source.onerror = () => {
    if (S.job && S.job.id === jobId && S.job.finished) source.close();
  };
}

function jobEnded() {
  if (S.job) S.streamShownFor = S.job.behaviour;
  if (S.source) S.source.close();
  S.source = null;
  if (S.job) S.job.finished = true;
  $("cancel").disabled = true;
  $("generate").disabled = false;
  $("queue-status").textContent = "";
  $("feedback-send").disabled = !S.behaviour || !S.behaviour.ran;
}

function onEvent(e) {
  const job = S.job;
  if (!job || e.job !== job.id) return;
  $("stages-time").textContent = `${e.t.toFixed(1)} s`;
  switch (e.type) {
    case "queued":
      $("queue-status").textContent = e.ahead > 0 ? `queued: position ${e.position} (${e.ahead} ahead)` : "starting…";
      break;
    case "started":
      $("queue-status").textContent = "running";
      break;
    case "stage_start": {
      const before = job.current && job.cards[job.current];
      if (before && before.classList.contains("running")) {  // it ended without an output (no usable answer)
        before.classList.remove("running");
        before.classList.add("failed");
        before.querySelector(".secs").textContent = `${(e.t - (+before.dataset.started || e.t)).toFixed(2)} s · no usable answer`;
      }
      const card = stageCard(e.stage, e.agent, e.label);
      card.dataset.started = e.t;
      job.current = e.stage;
      break;
    }
    case "call": {
      const card = stageCard(job.current || e.agent, job.current ? undefined : e.agent);
      card.querySelector(".body").append(el("div", { class: "dim call" }, `${e.agent} agent asks the model…`));
      break;
    }
    case "answer": {
      const card = stageCard(job.current || e.agent);
      const calls = card.querySelectorAll(".call");
      const last = calls[calls.length - 1];
      const answer = el("details", { class: "answer" },
                        el("summary", {}, `${e.agent}: answered in ${e.seconds.toFixed(2)} s, ${e.tokens} tokens`),
                        el("pre", {}, e.text));
      if (last) last.replaceWith(answer); else card.querySelector(".body").append(answer);
      break;
    }
    case "stage": {
      const card = stageCard(e.stage, e.agent, e.label);
      card.classList.remove("running");
      card.classList.add("done");
      const secs = e.seconds ? `${e.seconds.toFixed(2)} s${e.tokens ? `, ${e.tokens} tok` : ""}`
                             : `${(e.t - (+card.dataset.started || e.t)).toFixed(2)} s`;
      card.querySelector(".secs").textContent = `${secs} · at ${e.t.toFixed(1)} s`;
      const body = card.querySelector(".body");
      if (e.reasoning) body.append(el("div", { class: "reasoning" }, e.reasoning));
      if (e.text) body.append(el("div", { class: "text" }, e.text));
      if (e.skills && e.skills.length) body.append(el("div", { class: "dim" }, `skills: ${e.skills.join(", ")}`));
      if (e.refused && e.refused.length) body.append(el("div", { class: "dim" }, `ruled out: ${e.refused.join(", ")}`));
      if (e.code) {
        if (e.how) body.append(el("div", { class: "dim" }, e.how));
        body.append(el("pre", { class: "code small" }, e.code));
      }
      if (e.missing && e.missing.length) body.append(el("div", { class: "badge warn" }, `missing: ${e.missing.join("; ")}`));
      break;
    }
    case "cancelling":
      status(e.message);
      break;
    case "done": {
      const bid = e.behaviour || job.behaviour;
      for (const c of Object.values(job.cards)) c.classList.remove("running");
      const verdict = e.ok ? "ok" : e.ran ? "ran, with things missing" : "no working program";
      $("stages").append(el("div", { class: `badge ${e.ok ? "ok" : e.ran ? "warn" : "bad"}`, "data-testid": "job-done" },
                            `${job.kind} done: ${verdict}${e.seconds ? ` in ${e.seconds.toFixed(1)} s` : ""}`));
      if (e.error) $("stages").append(el("div", { class: "errors" }, e.error));
      if (job.kind === "feedback" && e.changed === false) {
        status("this feedback changed nothing in the program: rephrase it with the action and the value, or move a slider");
      } else status(`${job.kind} done: ${verdict}`);
      jobEnded();
      refreshBehaviours();
      openBehaviour(bid);
      break;
    }
    case "failed":
    case "cancelled":
      for (const c of Object.values(job.cards)) { c.classList.remove("running"); c.classList.add("failed"); }
      $("stages").append(el("div", { class: "badge bad", "data-testid": "job-end" },
                            `${job.kind} ${e.type}: ${e.error || e.message || ""}`));
      status(`${job.kind} ${e.type}: ${e.error || e.message || ""}`, e.type === "failed");
      jobEnded();
      break;
  }
}

// --- behaviours ------------------------------------------------------------------------------------------

async function refreshBehaviours() {
  const data = await api("GET", "api/behaviours");
  const ul = $("behaviours");
  ul.replaceChildren();
  const others = $("compare-behaviours");
  if (others) others.replaceChildren(...data.behaviours.filter((b) => !b.error && b.ran)
    .map((b) => el("option", { value: `other:${b.id}`, title: b.instruction, dataset: { robot: b.robot } },
                   `vs ${b.robot}: ${b.instruction.slice(0, 50)}`)));
  for (const b of data.behaviours) {
    const badge = b.error ? el("span", { class: "badge bad" }, "unreadable")
      : el("span", { class: `badge ${b.ok ? "ok" : b.ran ? "warn" : "bad"}` }, b.ok ? "ok" : b.ran ? "ran" : "failed");
    ul.append(el("li", { class: S.behaviour && S.behaviour.id === b.id ? "active" : "", dataset: { id: b.id },
                         onclick: () => openBehaviour(b.id), title: b.error || b.instruction },
                 el("div", {}, badge, " ", b.instruction || b.id),
                 el("div", { class: "meta" }, `${b.id} · ${b.robot || "?"} · ${b.scenario || "?"} · ${b.rounds} round(s)`)));
  }
}

async function openBehaviour(bid) {
  try {
    const data = await api("GET", `api/behaviours/${encodeURIComponent(bid)}`);
    history.replaceState(null, "", `#b=${bid}`);
    showBehaviour(data.behaviour);
    showRun(data.run, { keepCamera: false });
    if (!S.job || S.job.finished) showRecordedStages(data.behaviour);
    for (const li of $("behaviours").children) li.classList.toggle("active", li.dataset.id === bid);
    closeCompare();
  } catch (err) { status(`cannot open ${bid}: ${err.message}`, true); }
}

function showRecordedStages(b) {
  // what the last round's agents said, as the stream showed it (for a behaviour opened from the list)
  if (S.streamShownFor === b.id) return;  // the stream of its own job stays up
  S.streamShownFor = null;
  const box = $("stages");
  box.replaceChildren(el("div", { class: "hint" }, `recorded in round ${b.rounds.length - 1} (${b.rounds[b.rounds.length - 1].kind})`));
  for (const e of b.stages || []) {
    const body = el("div", { class: "body" });
    if (e.reasoning) body.append(el("div", { class: "reasoning" }, e.reasoning));
    if (e.text) body.append(el("div", { class: "text" }, e.text));
    if (e.skills && e.skills.length) body.append(el("div", { class: "dim" }, `skills: ${e.skills.join(", ")}`));
    if (e.code) {
      if (e.how) body.append(el("div", { class: "dim" }, e.how));
      body.append(el("pre", { class: "code small" }, e.code));
    }
    box.append(el("div", { class: "stage done", dataset: { stage: e.stage } },
                  el("div", { class: "head" }, el("span", { class: "agent" }, e.agent), el("span", { class: "label dim" }, e.label),
                     el("span", { class: "secs" }, e.seconds ? `${e.seconds.toFixed(2)} s${e.tokens ? `, ${e.tokens} tok` : ""}` : "")),
                  body));
  }
}

function showBehaviour(b) {
  S.behaviour = b;
  $("behaviour-title").textContent = `${b.instruction} — ${b.robot} in ${b.scenario || "?"} (${b.backend})`;
  $("program-entry").textContent = b.entry ? `${b.entry}()` : "";
  $("folder-path").textContent = `folder: ${b.folder} (open it with the CLI: genem tune ${b.folder} --set …)`;
  const note = $("hand-edit");
  note.hidden = !b.hand_edit;
  note.textContent = b.hand_edit ? b.hand_edit.note : "";
  renderProgram(b.code || "");
  renderParams(b.params || []);
  renderHistory(b);
  $("edit").disabled = !b.code;
  $("feedback-send").disabled = !b.ran || !!(S.job && !S.job.finished);
  $("undo").disabled = !b.can_undo;
  $("feedback-replay-label").hidden = b.backend !== "replay";
  $("skill-save").disabled = !b.ran;
  if (!$("skill-name").value && b.entry) $("skill-name").value = b.entry;
}

function renderProgram(code) {
  const box = $("program");
  box.replaceChildren(...code.split("\n").map((line, i) => el("span", { class: "ln", dataset: { line: i + 1 } }, line || " ")));
  S.programLines = box.children;
}

function highlight(lines, errorLine) {
  if (!S.programLines) return;
  for (const node of S.programLines) {
    const n = +node.dataset.line;
    node.classList.toggle("running", lines.has(n));
    node.classList.toggle("error", n === errorLine);
  }
}

function renderHistory(b) {
  const ol = $("history");
  ol.replaceChildren();
  for (const r of b.rounds) {
    const diff = r.diff ? el("details", {}, el("summary", {}, "diff"),
                             el("pre", { class: "diff" }, ...r.diff.split("\n").map((l) =>
                               el("span", { class: l.startsWith("+") && !l.startsWith("+++") ? "add"
                                 : l.startsWith("-") && !l.startsWith("---") ? "del" : "" }, `${l}\n`)))) : null;
    const state = r.error ? el("span", { class: "badge bad" }, "failed")
      : r.missing.length ? el("span", { class: "badge warn", title: r.missing.join("; ") }, "missing")
      : el("span", { class: "badge ok" }, "ok");
    const changed = r.kind !== "generate" && r.ok && !r.diff ? el("span", { class: "dim" }, " (no change in the program)") : null;
    ol.append(el("li", { dataset: { kind: r.kind, index: r.index } },
                 el("b", {}, r.kind), " ", state, " ", r.text, changed,
                 r.plan ? el("div", { class: "dim" }, `redo ${r.plan.redo}: ${r.plan.f_hat || ""}`) : null,
                 r.edits && r.edits.length ? el("div", { class: "dim" }, `edit: ${r.edits.join("; ")}`) : null,
                 r.error ? el("div", { class: "errors" }, r.error) : null, diff));
  }
  for (const u of b.undone.slice().reverse()) {
    ol.append(el("li", { class: "undone", dataset: { kind: u.kind } }, el("b", {}, u.kind), " ", u.text, " (undone)"));
  }
}

// --- the run: 3D view, captions, timeline, plots, program highlight ---------------------------------------

function showRun(run, { keepCamera = true, keepTime = false } = {}) {
  S.run = run;
  const has = run && run.trajectory;
  $("view-empty").hidden = !!has;
  $("play").disabled = !has;
  $("scrub").disabled = !has;
  const err = $("run-error");
  err.hidden = !(run && run.error);
  err.textContent = run && run.error ? `the run stopped: ${run.error}` : "";
  if (!has) { view.clear(); timeline.load([], 0); plots.load(null); S.duration = 0; setTime(0); return; }
  view.load(run.geometry, run.frames, { keepCamera });
  S.duration = run.frames.t[run.frames.t.length - 1];
  S.lanes = lanes(run.calls);
  $("scrub").max = S.duration;
  timeline.load(run.calls, S.duration);
  plots.load(run.trajectory);
  if (run.code && S.behaviour && run.code !== S.behaviour.code) renderProgram(run.code);
  else if (S.behaviour) renderProgram(S.behaviour.code || "");
  setTime(keepTime ? Math.min(S.t, S.duration) : 0);
}

function captionsAt(t) {
  const out = [];
  const traj = S.run && S.run.trajectory;
  if (!traj) return out;
  for (const e of traj.events) {
    if (e.kind === "say" && e.t <= t && t < e.t + (e.duration || 1)) out.push(["Robot", e.text, "robot"]);
    else if (e.kind === "person_say" && e.t <= t && t < e.t + PERSON_LINE_S) out.push([e.person, e.text, "person"]);
    else if (e.kind === "sound" && e.t <= t && t < e.t + Math.max(e.duration || 0, MIN_SOUND_S)) out.push(["♪", e.sound, "robot"]);
  }
  return out;
}

function setTime(t) {
  S.t = Math.max(0, Math.min(t, S.duration || 0));
  view.setTime(S.t);
  if (S.compare) S.compare.view.setTime(Math.min(S.t, S.compare.view.duration));
  timeline.setTime(S.t);
  plots.setTime(S.t);
  $("scrub").value = S.t;
  $("time").textContent = `${S.t.toFixed(2)} / ${(S.duration || 0).toFixed(2)} s`;
  const caps = captionsAt(S.t);
  $("captions").replaceChildren(...caps.map(([who, text, cls]) => el("div", {}, el("span", { class: cls }, who), text)));
  const running = new Set((S.lanes ? S.lanes.top : []).filter((c) => c.t_start <= S.t + 1e-9 && S.t < (c.t_end ?? c.t_start) + 1e-9)
                                                       .map((c) => c.line).filter((x) => x));
  highlight(running, S.run && S.run.error_line);
}

let lastTick = 0;
function tick(now) {
  if (!S.playing) return;
  const dt = (now - lastTick) / 1000;
  lastTick = now;
  let t = S.t + dt * S.speed;
  if (t >= S.duration) { t = S.duration; pause(); }
  setTime(t);
  if (S.playing) requestAnimationFrame(tick);
}

function play() {
  if (!S.run || !S.run.trajectory) return;
  if (S.t >= S.duration) setTime(0);
  S.playing = true;
  $("play").textContent = "❚❚";
  lastTick = performance.now();
  requestAnimationFrame(tick);
}

function pause() {
  S.playing = false;
  $("play").textContent = "▶";
}

$("play").addEventListener("click", () => (S.playing ? pause() : play()));
$("scrub").addEventListener("input", () => { pause(); setTime(+$("scrub").value); });
$("speed").addEventListener("change", () => { S.speed = +$("speed").value; });
document.addEventListener("keydown", (e) => {
  if (e.code === "Space" && !["INPUT", "TEXTAREA", "SELECT", "BUTTON"].includes(document.activeElement.tagName)) {
    e.preventDefault();
    S.playing ? pause() : play();
  }
});

// --- compare with an oracle --------------------------------------------------------------------------------

$("compare").addEventListener("change", async () => {
  const choice = $("compare").value;
  if (!choice || !S.behaviour) { closeCompare(); return; }
  const [kind, name] = choice.split(":");
  try {
    const r = await api("GET", `api/behaviours/${S.behaviour.id}/compare?${kind}=${encodeURIComponent(name)}`);
    $("compare-box").hidden = false;
    if (!S.compare) S.compare = { view: new View3D($("compare-view")) };
    S.compare.view.resize();
    S.compare.view.load(r.run.geometry, r.run.frames);
    $("compare-title").textContent = `${r.title} · DTW ${r.dtw === null ? "∞" : r.dtw.toFixed(2)} over ${r.channels.join(", ")}`;
    S.compare.dtw = r.dtw;
    setTime(S.t);
  } catch (err) { status(err.message, true); }
});

function closeCompare() {
  $("compare-box").hidden = true;
  $("compare").value = "";
}
$("compare-close").addEventListener("click", closeCompare);

// --- shape: parameters --------------------------------------------------------------------------------------

function renderParams(params) {
  const box = $("params");
  box.replaceChildren();
  if (!params.length) { box.append(el("p", { class: "hint" }, "The behaviour function has no parameters.")); return; }
  for (const p of params) {
    const value = el("span", { class: "pvalue", "data-testid": `value-${p.name}` }, fmt(p.value) + (p.unit ? ` ${p.unit}` : ""));
    let input;
    if (p.type === "int" || p.type === "float") {
      input = el("input", { type: "range", min: p.min, max: p.max, step: p.step, value: p.value, name: p.name,
                            "data-testid": `param-${p.name}`, title: p.ranged ? `${p.min} to ${p.max}` : "a span around the value (the robot description gives no range)" });
      const read = () => (p.type === "int" ? parseInt(input.value, 10) : +input.value);
      input.addEventListener("input", () => { value.textContent = fmt(read()) + (p.unit ? ` ${p.unit}` : ""); previewParam(p.name, read()); });
      input.addEventListener("change", () => commitParam(p.name, read()));
    } else if (p.type === "bool") {
      input = el("input", { type: "checkbox", name: p.name, "data-testid": `param-${p.name}` });
      input.checked = !!p.value;
      input.addEventListener("change", () => commitParam(p.name, input.checked));
    } else if (p.type === "choice") {
      input = el("select", { name: p.name, "data-testid": `param-${p.name}` }, ...p.choices.map((c) => el("option", { value: c }, c)));
      input.value = p.value;
      input.addEventListener("change", () => commitParam(p.name, input.value));
    } else if (p.type === "str") {
      input = el("input", { type: "text", value: p.value, maxlength: p.max_length || 200, name: p.name,
                            "data-testid": `param-${p.name}` });
      input.addEventListener("change", () => commitParam(p.name, input.value));
    } else {
      input = el("span", { class: "dim" }, "(no control for this value)");
    }
    box.append(el("div", { class: "param" },
                  el("div", { class: "pname" }, el("code", {}, p.name), value),
                  input,
                  p.feeds.length ? el("div", { class: "feeds" }, `→ ${p.feeds.join(", ")}${p.doc ? ` · ${p.doc}` : ""}`) : null));
  }
}

async function previewParam(name, value) {
  const pv = S.preview;
  pv.pending = { [name]: value };
  pv.started = pv.started || performance.now();
  if (pv.inFlight) return;
  while (pv.pending) {
    const params = pv.pending;
    const started = pv.started;
    pv.pending = null;
    pv.started = 0;
    pv.inFlight = true;
    try {
      const r = await api("POST", `api/behaviours/${S.behaviour.id}/tune`, { params, commit: false });
      const answered = performance.now();
      showRun(r.run, { keepTime: true });
      const drawn = performance.now();
      await new Promise((resolve) => requestAnimationFrame(resolve));  // the new frame is on the screen
      S.lastLatency = { ms: performance.now() - started, request_ms: answered - started, draw_ms: drawn - answered,
                        server_ms: r.seconds * 1000, simulate_ms: r.simulate_seconds * 1000, params };
      $("latency").textContent = `re-simulated in ${Math.round(S.lastLatency.ms)} ms`;
    } catch (err) {
      status(err.message, true);
    } finally {
      pv.inFlight = false;
    }
  }
}

async function commitParam(name, value) {
  const started = performance.now();
  while (S.preview.inFlight) await new Promise((r) => setTimeout(r, 20));
  S.preview.pending = null;
  try {
    const r = await api("POST", `api/behaviours/${S.behaviour.id}/tune`, { params: { [name]: value }, commit: true });
    showBehaviour(r.behaviour);
    showRun(r.run, { keepTime: true });
    S.lastCommit = { ms: performance.now() - started, params: { [name]: value } };
    status(`tuned ${name} = ${fmt(value)} (round ${r.behaviour.rounds.length - 1})`);
    refreshBehaviours();
  } catch (err) {
    status(err.message, true);
    if (S.behaviour) openBehaviour(S.behaviour.id);  // back to what the folder holds
  }
}

// --- shape: feedback, undo, hand edits ------------------------------------------------------------------------

$("feedback-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  const text = $("feedback-text").value.trim();
  if (!text || !S.behaviour) return;
  const body = { text };
  const backend = S.behaviour.backend;
  if (backend === "replay") body.replay = $("feedback-replay").value;
  try {
    const r = await api("POST", `api/behaviours/${S.behaviour.id}/feedback`, body);
    $("feedback-text").value = "";
    follow(r.job, "feedback", r.behaviour);
  } catch (err) { status(err.message, true); }
});

$("undo").addEventListener("click", async () => {
  if (!S.behaviour) return;
  try {
    const r = await api("POST", `api/behaviours/${S.behaviour.id}/undo`);
    showBehaviour(r.behaviour);
    showRun(r.run, { keepTime: true });
    status(`undid round ${r.undid.index} (${r.undid.kind}: ${r.undid.text})`);
    refreshBehaviours();
  } catch (err) { status(err.message, true); }
});

$("edit").addEventListener("click", () => {
  $("editor").value = S.behaviour.code || "";
  $("editor-box").hidden = false;
  $("program").hidden = true;
  $("edit").hidden = true;
  $("edit-run").hidden = false;
  $("edit-cancel").hidden = false;
  $("edit-errors").replaceChildren();
});

function closeEditor() {
  $("editor-box").hidden = true;
  $("program").hidden = false;
  $("edit").hidden = false;
  $("edit-run").hidden = true;
  $("edit-cancel").hidden = true;
}
$("edit-cancel").addEventListener("click", closeEditor);

$("edit-run").addEventListener("click", async () => {
  try {
    const r = await api("POST", `api/behaviours/${S.behaviour.id}/edit`, { code: $("editor").value });
    closeEditor();
    showBehaviour(r.behaviour);
    showRun(r.run, { keepTime: true });
    status("the edited program passed the checks and ran: kept as an edit round");
    refreshBehaviours();
  } catch (err) {
    const list = $("edit-errors");
    const errors = err.detail && err.detail.errors;
    list.replaceChildren(...(errors ? errors.map((x) => el("li", {}, `${x.line ? `line ${x.line}: ` : ""}${x.message}`))
                                    : [el("li", {}, err.message)]));
    status(err.message, true);
  }
});

// --- keep: skills and the library -------------------------------------------------------------------------------

$("skill-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  const name = $("skill-name").value.trim();
  if (!name || !S.behaviour) return;
  try {
    const r = await api("POST", `api/behaviours/${S.behaviour.id}/skill`, { name });
    status(`saved ${r.skill.name} v${r.skill.version} for ${r.skill.robots.join(", ")}`);
    await refreshSkills();
  } catch (err) { status(err.message, true); }
});

async function refreshSkills() {
  const ul = $("skills");
  try {
    const data = await api("GET", "api/skills");
    ul.replaceChildren();
    if (!data.skills.length) ul.append(el("li", { class: "hint" }, "No learned skills yet: save a behaviour as one."));
    for (const s of data.skills) {
      const show = async () => {
        const full = await api("GET", `api/skills/${encodeURIComponent(s.name)}`);
        const pre = $("skill-source");
        pre.hidden = false;
        pre.textContent = `# ${full.name} v${full.version} (versions ${full.versions.join(", ")}) for ${full.robots.join(", ")}\n`
          + (full.instruction ? `# instruction: ${full.instruction}\n` : "") + full.source;
      };
      const rename = async (ev) => {
        ev.stopPropagation();
        const name = prompt(`Rename ${s.name} to:`, s.name);
        if (!name || name === s.name) return;
        try { await api("POST", `api/skills/${encodeURIComponent(s.name)}/rename`, { new: name }); await refreshSkills(); }
        catch (err) { status(err.message, true); }
      };
      const remove = async (ev) => {
        ev.stopPropagation();
        if (!confirm(`Remove ${s.name} (all its versions)?`)) return;
        try { await api("DELETE", `api/skills/${encodeURIComponent(s.name)}`); await refreshSkills(); }
        catch (err) { status(err.message, true); }
      };
      ul.append(el("li", { dataset: { skill: s.name }, onclick: show, title: s.doc },
                   el("div", {}, el("b", {}, s.name), ` v${s.version}`,
                      el("span", { class: "dim" }, ` · ${s.robots.join(", ")}`), " ",
                      el("button", { class: "small secondary", onclick: rename }, "rename"), " ",
                      el("button", { class: "small secondary", onclick: remove }, "delete")),
                   el("div", { class: "meta" }, `${s.doc || ""} · ${Object.entries(s.params).map(([k, v]) => `${k}=${fmt(v)}`).join(", ")}`)));
    }
  } catch (err) {
    ul.replaceChildren(el("li", { class: "errors" }, err.message));
  }
}

$("import-skills").addEventListener("change", async () => {
  const file = $("import-skills").files[0];
  if (!file) return;
  try {
    const r = await api("POST", "api/skills/import", await file.arrayBuffer(), { raw: true, headers: { "Content-Type": "application/zip" } });
    status(`imported ${r.imported.map((s) => `${s.name} v${s.version}`).join(", ") || "nothing"}`);
    await refreshSkills();
  } catch (err) { status(err.message, true); }
  $("import-skills").value = "";
});

init().catch((err) => { status(`the studio could not start: ${err.message}`, true); S.initError = err.message; });
