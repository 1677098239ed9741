// The explorer page: controls built from /api/flows and /api/ranges, the figure from
// /api/figure (the reports' SVG writer), the tables from /api/summary and /api/verify.
// The page's state lives in its URL query, so a permalink restores it.
"use strict";

const $ = (id) => document.getElementById(id);
const state = {
  flow: "heap", inputs: {}, params: {}, mui: {}, closure: "paper", mu_loose: "0.3",
  points: "200", depth: "", overlay: false,
};
let flows = [];
let muIParams = [];
let ranges = null;      // the last good /api/ranges answer
let generation = 0;     // the newest request; older answers are dropped
let lastVerify = null;

const flowInfo = () => flows.find((f) => f.name === state.flow);
const isPaper = () => flowInfo() && flowInfo().model === "paper";

// ---- the URL: the page's state as a query string ----------------------------------

function readUrl() {
  const q = new URLSearchParams(location.search);
  if (q.has("flow")) state.flow = q.get("flow");
  const flow = flowInfo() || flows[0];
  state.flow = flow.name;
  const paramNames = flow.params.map((p) => p.name);
  const muNames = muIParams.map((p) => p.name);
  for (const [k, v] of q) {
    if (k === "flow") continue;
    else if (k === "closure") state.closure = v;
    else if (k === "mu_loose") state.mu_loose = v;
    else if (k === "points") state.points = v;
    else if (k === "depth") state.depth = v;
    else if (k === "overlay") state.overlay = v === "mui";
    else if (paramNames.includes(k)) state.params[k] = v;
    else if (muNames.includes(k)) state.mui[k] = v;
    else state.inputs[k] = v;
  }
}

/// The keys every model request takes: inputs, parameters, closure.
function common() {
  const q = [];
  const flow = flowInfo();
  for (const name of flow.inputs) if (state.inputs[name] !== undefined) q.push([name, state.inputs[name]]);
  for (const p of flow.params) if (state.params[p.name] !== undefined) q.push([p.name, state.params[p.name]]);
  if (flow.closure && state.closure === "linear-friction") {
    q.push(["closure", "linear-friction"], ["mu_loose", state.mu_loose]);
  }
  return q;
}

function profileKeys() {
  const q = [["flow", state.flow], ...common(), ["points", state.points]];
  if (flowInfo().has_depth && state.depth !== "") q.push(["depth", state.depth]);
  return q;
}

function figureKeys() {
  const q = profileKeys();
  if (state.overlay && flowInfo().mu_i.flow) {
    q.push(["overlay", "mui"]);
    for (const [k, v] of Object.entries(state.mui)) q.push([k, v]);
  }
  return q;
}

const encode = (pairs) => pairs.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join("&");

function writeUrl() {
  const url = "/?" + encode(figureKeys());
  history.replaceState(null, "", url);
  $("permalink").href = url;
  $("dl-csv").href = "/api/profile?" + encode([...profileKeys(), ["format", "csv"]]);
  $("dl-csv").download = `${state.flow}-profile.csv`;
  $("dl-json").href = "/api/profile?" + encode(profileKeys());
  $("dl-json").download = `${state.flow}-profile.json`;
  $("dl-svg").href = "/api/figure?" + encode(figureKeys());
  $("dl-svg").download = `${state.flow}-profile.svg`;
  writeCommands();
}

// ---- copy as command ----------------------------------------------------------------

function writeCommands() {
  const flow = flowInfo();
  const flagOf = (name) => {
    const row = (ranges ? ranges.inputs : []).find((r) => r.name === name) || flow.params.find((p) => p.name === name);
    return row && row.flag ? row.flag : name.replace(/_/g, "-");
  };
  const cli = ["granshear", "profile", state.flow];
  const py = [JSON.stringify(state.flow), `points=${state.points}`];
  for (const [k, v] of profileKeys()) {
    if (k === "flow" || k === "points") continue;
    if (k === "closure") { cli.push("--closure", v); py.push(`closure="${v}"`); continue; }
    cli.push(`--${k === "mu_loose" ? "mu-loose" : flagOf(k)}`, v);
    py.push(`${k}=${v}`);
  }
  cli.push("--points", state.points);
  $("cmd-cli").textContent = cli.join(" ");
  $("cmd-py").textContent = `granshear.profile(${py.join(", ")})`;
}

// ---- controls -----------------------------------------------------------------------

/// The slider's span for a range: the bounds where finite (nudged inside when open),
/// else a span around the value.
function span(row) {
  const v = Number(row.value);
  let lo = row.low === null ? Math.min(v, 0) - Math.max(Math.abs(v), 1) : row.low;
  let hi = row.high === null ? Math.max(4 * Math.abs(v), lo + 1) : row.high;
  const pad = (hi - lo) * 1e-3;
  if (row.low !== null && row.low_open) lo += pad;
  if (row.high !== null && row.high_open) hi -= pad;
  return [lo, hi];
}

function decimals(step) {
  return Math.max(0, Math.min(12, -Math.floor(Math.log10(step)) + 1));
}

function setSlider(slider, lo, hi, value) {
  const step = (hi - lo) / 1000;
  slider.min = lo; slider.max = hi; slider.step = step;
  slider.dataset.decimals = decimals(step);
  const v = Number(value);
  if (Number.isFinite(v)) slider.value = v;
}

/// One control: a label, a text field (any text: the server checks it), the valid range,
/// and a slider.
function control(container, row, get, set) {
  const div = document.createElement("div");
  div.className = "control";
  div.dataset.name = row.name;
  const id = `in-${row.name}`;
  const unit = row.unit && row.unit !== "1" ? ` (${row.unit === "deg" ? "°" : row.unit})` : "";
  div.innerHTML = `<div class="head"><label for="${id}" title="${row.description || ""}">${row.symbol}${unit}</label>
    <input type="text" inputmode="decimal" id="${id}" name="${row.name}" aria-label="${row.name}"></div>
    <input type="range" aria-label="${row.name} slider" data-for="${row.name}">
    <div class="range"></div>`;
  container.appendChild(div);
  const field = div.querySelector("input[type=text]");
  const slider = div.querySelector("input[type=range]");
  field.value = get();
  field.addEventListener("input", () => { set(field.value.trim()); slider.value = Number(field.value); changed(); });
  slider.addEventListener("input", () => {
    const text = String(parseFloat(Number(slider.value).toFixed(Number(slider.dataset.decimals))));
    field.value = text; set(text); changed();
  });
  return { div, field, slider };
}

/// A range for display: six significant digits, degrees marked.
function rangeText(row) {
  if (row.low === undefined || (row.low === null && row.high === null)) return row.text;
  const deg = row.unit === "deg" ? "°" : "";
  const b = (x, sign) => (x === null ? `${sign}∞` : `${fmt(x)}${deg}`);
  return `${row.low_open ? "(" : "["}${b(row.low, "-")}, ${b(row.high, "")}${row.high_open ? ")" : "]"}`;
}

function buildInputs() {
  const box = $("inputs");
  box.innerHTML = "";
  for (const row of ranges.inputs) {
    if (state.inputs[row.name] === undefined) state.inputs[row.name] = String(row.value);
    const c = control(box, row, () => state.inputs[row.name], (v) => { state.inputs[row.name] = v; });
    c.div.querySelector(".range").textContent = `valid ${rangeText(row)}`;
    const [lo, hi] = span({ ...row, value: state.inputs[row.name] });
    setSlider(c.slider, lo, hi, state.inputs[row.name]);
  }
}

/// Parameter sliders span half to one and a half times the default, inside the range
/// where its text gives numeric bounds.
function paramSpan(p) {
  const d = p.default;
  let [lo, hi] = d === 0 ? [0, 1] : [0.5 * d, 1.5 * d];
  const m = /^[([]\s*([-\d.e]+)\s*,\s*([-\d.e]+)\s*[)\]]$/.exec(p.range);
  if (m) { lo = Math.max(lo, Number(m[1])); hi = Math.min(hi, Number(m[2])); }
  return [lo, hi];
}

function buildParams(box, rows, store) {
  box.innerHTML = "";
  for (const p of rows) {
    const c = control(box, { ...p, unit: "" }, () => store[p.name] ?? String(p.default), (v) => {
      if (v === String(p.default)) delete store[p.name]; else store[p.name] = v;
    });
    c.div.querySelector(".range").textContent = `valid ${p.range}; default ${p.default}`;
    const [lo, hi] = paramSpan(p);
    setSlider(c.slider, lo, hi, store[p.name] ?? p.default);
  }
}

function buildFlow() {
  const flow = flowInfo();
  $("flow").value = flow.name;
  $("flow-method").textContent = flow.method;
  $("closure-box").hidden = !flow.closure;
  $("closure").value = state.closure;
  $("mu_loose").value = state.mu_loose;
  $("mu-loose-row").hidden = state.closure !== "linear-friction";
  $("depth-row").hidden = !flow.has_depth;
  $("depth").value = state.depth || "5";
  $("points").value = state.points;
  buildParams($("params"), flow.params, state.params);
  const overlay = $("overlay");
  overlay.disabled = !flow.mu_i.flow;
  overlay.checked = state.overlay && !!flow.mu_i.flow;
  $("overlay-note").textContent = flow.mu_i.flow ? `overlays ${flow.mu_i.flow}` : flow.mu_i.reason;
  const showMu = overlay.checked;
  $("mu-i-params").hidden = !showMu;
  if (showMu) buildParams($("mu-i-params"), muIParams, state.mui);
}

// ---- requests -----------------------------------------------------------------------

async function getJson(path, pairs) {
  const r = await fetch(`${path}?${encode(pairs)}`);
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || `HTTP ${r.status}`);
  return body;
}

function showError(message) {
  const box = $("error");
  box.hidden = !message;
  box.textContent = message || "";
  document.querySelectorAll(".control").forEach((c) => {
    const n = c.dataset.name;
    const named = message && (message.startsWith(`${n} =`) || message.includes(` for ${n}:`) || message.includes(`input ${n}`));
    c.classList.toggle("invalid", !!named);
  });
  $("figure").classList.toggle("stale", !!message);
}

const fmt = (x) => (x === null || x === undefined ? "" : Math.abs(x) >= 1e6 || (Math.abs(x) < 1e-4 && x !== 0) ? x.toExponential(5) : String(Number(x.toPrecision(6))));

function writeQuantities(rows) {
  const body = $("quantities").querySelector("tbody");
  body.innerHTML = "";
  for (const r of rows) {
    const tr = document.createElement("tr");
    tr.dataset.quantity = r.quantity;
    const cells = [r.quantity, "", r.unit, "", r.summary];
    tr.innerHTML = cells.map((c, k) => `<td class="${["name", "value", "unit", "estimate", "summary"][k]}"></td>`).join("");
    tr.children[0].textContent = r.quantity;
    tr.children[2].textContent = r.unit;
    tr.children[4].textContent = r.summary || "";
    const value = tr.children[1];
    if (r.needs) { value.textContent = `needs ${r.needs.join(", ")}`; value.className = "needs"; }
    else if (r.error) { value.textContent = r.error; value.className = "failed"; value.colSpan = 1; }
    else {
      value.textContent = r.value === null ? "none" : fmt(r.value);
      value.dataset.value = r.value === null ? "" : String(r.value);
      value.title = r.method;
      tr.children[3].textContent = r.error_estimate === null ? "exact form" : fmt(r.error_estimate);
      if (r.warnings.length) { tr.className = "warned"; tr.title = r.warnings.join("; "); }
    }
    body.appendChild(tr);
  }
}

function writeWarnings(list) {
  const ul = $("warnings");
  ul.innerHTML = "";
  for (const w of list) {
    const li = document.createElement("li");
    li.textContent = `warning: ${w}`;
    ul.appendChild(li);
  }
}

function refreshRanges(answer) {
  ranges = answer;
  for (const row of answer.inputs) {
    const div = document.querySelector(`#inputs .control[data-name="${row.name}"]`);
    if (!div) continue;
    div.querySelector(".range").textContent = `valid ${rangeText(row)}`;
    const slider = div.querySelector("input[type=range]");
    if (document.activeElement !== slider) {
      const [lo, hi] = span({ ...row, value: state.inputs[row.name] });
      setSlider(slider, lo, hi, state.inputs[row.name]);
    }
  }
}

async function refresh() {
  const mine = ++generation;
  writeUrl();
  const figureReq = fetch(`/api/figure?${encode(figureKeys())}`);
  const summaryReq = getJson("/api/summary", [["flow", state.flow], ...common()]);
  const rangesReq = getJson("/api/ranges", [["flow", state.flow], ...common()]);
  try {
    const figure = await figureReq;
    if (!figure.ok) throw new Error((await figure.json()).error);
    const svg = await figure.text();
    const note = figure.headers.get("x-granshear-note");
    const warnings = JSON.parse(decodeURIComponent(figure.headers.get("x-granshear-warnings") || "[]"));
    const summary = await summaryReq;
    if (mine !== generation) return;
    $("figure").innerHTML = svg;
    if (state.overlay) $("overlay-note").textContent = note ? decodeURIComponent(note) : "";
    const quantityWarnings = summary.quantities.flatMap((q) => (q.warnings || []).map((w) => `${q.quantity}: ${w}`));
    writeWarnings([...warnings, ...quantityWarnings]);
    writeQuantities(summary.quantities);
    showError(null);
    document.body.dataset.ready = String(mine);
  } catch (e) {
    if (mine !== generation) return;
    showError(e.message);
    document.body.dataset.ready = String(mine);
  }
  rangesReq.then((r) => { if (mine === generation) refreshRanges(r); }).catch(() => {});
  refreshVerify();
}

let verifyTimer = null;
function refreshVerify() {
  const pairs = isPaper() ? Object.entries(state.params) : [];
  const key = encode(pairs);
  if (key === lastVerify) return;
  clearTimeout(verifyTimer);
  verifyTimer = setTimeout(async () => {
    lastVerify = key;
    const body = $("verify").querySelector("tbody");
    try {
      const v = await getJson("/api/verify", pairs);
      body.innerHTML = "";
      for (const c of v.rows) {
        const tr = document.createElement("tr");
        tr.innerHTML = "<td></td><td></td><td></td><td></td>";
        tr.children[0].textContent = c.label;
        tr.children[1].textContent = c.statement;
        tr.children[2].textContent = `${c.route}: ${c.computed}`;
        tr.children[3].textContent = c.status;
        tr.children[3].className = `status ${c.holds ? "holds" : "other"}`;
        body.appendChild(tr);
      }
      const other = v.rows.filter((c) => !c.holds).length;
      $("verify-count").textContent = `${v.rows.length} checks, ${v.rows.length - other} hold, ${other} approximate or disagree; ${v.failures} unexpected`;
    } catch (e) {
      body.innerHTML = "";
      $("verify-count").textContent = e.message;
    }
  }, 250);
}

// Requests follow the controls at the pace the server answers: one at a time, the last
// state wins.
let pending = false;
let running = false;
function changed() {
  pending = true;
  if (running) return;
  running = true;
  (async () => {
    while (pending) {
      pending = false;
      await refresh();
    }
    running = false;
  })();
}

async function loadFlow() {
  const flow = flowInfo();
  for (const k of Object.keys(state.inputs)) if (!flow.inputs.includes(k)) delete state.inputs[k];
  for (const k of Object.keys(state.params)) if (!flow.params.some((p) => p.name === k)) delete state.params[k];
  buildFlow();
  try {
    ranges = await getJson("/api/ranges", [["flow", state.flow], ...common()]);
    buildInputs();
  } catch (e) {
    // The URL's inputs or parameters are refused: show fields for them anyway.
    ranges = { inputs: flow.inputs.map((n) => ({ name: n, symbol: n, value: state.inputs[n] ?? "", text: "", low: null, high: null })) };
    buildInputs();
  }
  changed();
}

async function main() {
  const answer = await (await fetch("/api/flows")).json();
  flows = answer.flows;
  muIParams = answer.mu_i_params;
  const select = $("flow");
  for (const f of flows) {
    const o = document.createElement("option");
    o.value = f.name;
    o.textContent = f.model === "mu(I)" ? `${f.name} (μ(I))` : f.model === "ngf" ? `${f.name} (NGF)` : f.name;
    select.appendChild(o);
  }
  readUrl();
  select.addEventListener("change", () => { state.flow = select.value; loadFlow(); });
  $("closure").addEventListener("change", () => {
    state.closure = $("closure").value;
    $("mu-loose-row").hidden = state.closure !== "linear-friction";
    changed();
  });
  $("mu_loose").addEventListener("input", () => { state.mu_loose = $("mu_loose").value.trim(); changed(); });
  $("points").addEventListener("input", () => { state.points = $("points").value.trim(); changed(); });
  $("depth").addEventListener("input", () => { state.depth = $("depth").value.trim(); changed(); });
  $("overlay").addEventListener("change", () => { state.overlay = $("overlay").checked; buildFlow(); changed(); });
  $("reset").addEventListener("click", () => {
    Object.assign(state, { inputs: {}, params: {}, mui: {}, closure: "paper", points: "200", depth: "", overlay: false });
    loadFlow();
  });
  document.querySelectorAll("button[data-copy]").forEach((b) => b.addEventListener("click", async () => {
    const text = $(b.dataset.copy).textContent;
    try { await navigator.clipboard.writeText(text); b.textContent = "copied"; }
    catch { getSelection().selectAllChildren($(b.dataset.copy)); b.textContent = "selected"; }
    setTimeout(() => { b.textContent = "copy"; }, 1200);
  }));
  loadFlow();
}

main();
