// The page: a form of ClosedLoop's settings, a run of the FMU's WebAssembly component
// (web/src/loop.js) on each submit, the FMU's own tracking measures, and five uPlot plots.
// The settings live in the query string, so a link restores the form and reruns it.
import { loadComponent } from "./fmu.js";
import { runClosedLoop, variablesOf } from "./loop.js";

/** The communication step, fixed: the paper's and every scenario's 1 ms. */
const STEP = 1e-3;
/** Beyond this the arrays (7 per point) and the plots get too heavy for a page. */
const STOP_LIMIT = 1000;
/** The log plot's floor: |e| is exactly 0 at t = 0, which a log axis cannot show. */
const LOG_FLOOR = 1e-12;
const PLOT_HEIGHT = 230;

/** The form's start, the FMU's start values (the limits empty: no limit). */
const DEFAULTS = {
  scenario: "paper-with-observer",
  switching: "periodic",
  use_observer: true,
  c: 2.5,
  k_f: 0.25,
  k1: 1200,
  k2: 250,
  reaching_law: 1,
  phi: 0.05,
  q: 0,
  st_alpha: 1.5,
  st_beta: 1.1,
  u_min: "",
  u_max: "",
  du_max: "",
  tau_D: 2,
  tau_a: 0.5,
  seed: 1,
  stop: 20,
};

/** The controller settings each preset stands for (scenarios/paper.toml). */
const SCENARIOS = {
  "paper-with-observer": { c: 2.5, k_f: 0.25, k1: 1200, k2: 250, use_observer: true },
  "paper-without-observer": { c: 2.85, k_f: 5, k1: 1200, k2: 250, use_observer: false },
};

/** plant.switching_law's items, by the switching select's values. */
const SWITCHING_LAWS = { periodic: 1, random: 2 };
/** controller.reaching_law's items, for links that name the law instead of its number. */
const REACHING_LAWS = { sign: 1, saturation: 2, tanh: 3, exponential: 4, super_twisting: 5 };

/**
 * The inputs that become ClosedLoop variables. `when` says whether an input counts for the
 * current settings: a law's parameters only for that law, so a hidden input cannot fail a run.
 * `optional`: empty means "not set" (the FMU's start value, no limit).
 */
const FIELDS = [
  { id: "use_observer", variable: "controller.use_observer", kind: "boolean" },
  { id: "c", variable: "controller.c" },
  { id: "k_f", variable: "controller.k_f" },
  { id: "k1", variable: "controller.k1" },
  { id: "k2", variable: "controller.k2" },
  { id: "reaching_law", variable: "controller.reaching_law", kind: "integer" },
  { id: "phi", variable: "controller.phi", when: (form) => [2, 3].includes(reachingLaw(form)) },
  { id: "q", variable: "controller.q", when: (form) => reachingLaw(form) === 4 },
  { id: "st_alpha", variable: "controller.st_alpha", when: (form) => reachingLaw(form) === 5 },
  { id: "st_beta", variable: "controller.st_beta", when: (form) => reachingLaw(form) === 5 },
  { id: "u_min", variable: "controller.u_min", optional: true },
  { id: "u_max", variable: "controller.u_max", optional: true },
  { id: "du_max", variable: "controller.du_max", optional: true },
  { id: "tau_D", variable: "plant.tau_D", when: (form) => form.switching.value === "periodic" },
  { id: "tau_a", variable: "plant.tau_a", when: (form) => form.switching.value === "random" },
  { id: "seed", variable: "plant.seed", kind: "integer", when: (form) => form.switching.value === "random" },
];

const COLORS = { theta: "#1f5fbf", r: "#d9480f", e: "#1f5fbf", u: "#2b8a3e", f: "#c92a2a", fHat: "#1f5fbf" };
const MODE_2_FILL = "rgba(250, 176, 5, 0.16)";

const form = document.getElementById("settings");
const statusLine = document.getElementById("status");
const runButton = document.getElementById("run");
const shareLink = document.getElementById("share");
const body = document.body;

function reachingLaw(form) {
  return Number(form.reaching_law.value);
}

// ---------------------------------------------------------------------------------------
// The form: defaults, presets, the URL, sliders, which inputs show

/** Puts `settings` (id -> value) into the form; ids it does not name keep their value. */
function writeForm(settings) {
  for (const [id, value] of Object.entries(settings)) {
    const input = form.elements[id];
    if (!input) continue;
    if (input.type === "checkbox") input.checked = value === true || value === "true" || value === "1";
    else input.value = String(value);
  }
  syncSliders();
  showRelevantInputs();
}

/** The form as a query string: every input (a law's unused parameters too, so they survive). */
function formQuery() {
  const query = new URLSearchParams();
  for (const id of Object.keys(DEFAULTS)) {
    const input = form.elements[id];
    if (input.type === "checkbox") query.set(id, String(input.checked));
    else if (input.value.trim() !== "") query.set(id, input.value.trim());
  }
  return query;
}

/** The form of a link: the defaults, then the link's preset, then its own values. */
function restoreForm(query) {
  writeForm(DEFAULTS);
  const preset = SCENARIOS[query.get("scenario")];
  if (preset) writeForm(preset);
  const given = {};
  for (const id of Object.keys(DEFAULTS)) if (query.has(id)) given[id] = query.get(id);
  if (given.reaching_law in REACHING_LAWS) given.reaching_law = REACHING_LAWS[given.reaching_law];
  if (given.switching !== undefined && !(given.switching in SWITCHING_LAWS)) delete given.switching;
  delete given.scenario; // shown by what the values match, below
  writeForm(given);
  form.scenario.value = matchingScenario();
}

/** The preset whose controller settings the form holds, or "custom". */
function matchingScenario() {
  for (const [name, preset] of Object.entries(SCENARIOS)) {
    const matches = Object.entries(preset).every(([id, value]) => {
      const input = form.elements[id];
      return input.type === "checkbox" ? input.checked === value : Number(input.value) === value;
    });
    if (matches) return name;
  }
  return "custom";
}

function pageUrl(query) {
  return `${location.origin}${location.pathname}?${query}`;
}

function updateShareLink() {
  shareLink.href = pageUrl(formQuery());
}

/** Shows a reaching law's parameters only with that law, a switching law's only with it. */
function showRelevantInputs() {
  const law = form.reaching_law.value;
  for (const element of form.querySelectorAll("[data-laws]")) {
    element.hidden = !element.dataset.laws.split(" ").includes(law);
  }
  for (const element of form.querySelectorAll("[data-switching]")) {
    element.hidden = element.dataset.switching !== form.switching.value;
  }
}

/**
 * A range slider beside a number input: the slider's 0..1000 positions map onto [min, max],
 * evenly or logarithmically (the observer's gains span decades). The number input stays the
 * truth; the slider writes a 3-digit value into it and follows it, clamped, when it is typed.
 */
const SLIDER_POSITIONS = 1000;
function sliderScale(field) {
  const min = Number(field.dataset.min);
  const max = Number(field.dataset.max);
  if (field.dataset.slider === "log") {
    const [low, high] = [Math.log10(min), Math.log10(max)];
    return {
      toValue: (p) => 10 ** (low + ((high - low) * p) / SLIDER_POSITIONS),
      toPosition: (v) => (v > 0 ? ((Math.log10(v) - low) / (high - low)) * SLIDER_POSITIONS : 0),
    };
  }
  return {
    toValue: (p) => min + ((max - min) * p) / SLIDER_POSITIONS,
    toPosition: (v) => ((v - min) / (max - min)) * SLIDER_POSITIONS,
  };
}

function setUpSliders() {
  for (const field of form.querySelectorAll(".field.slider")) {
    const [range, number] = [field.querySelector("input[type=range]"), field.querySelector("input[type=number]")];
    Object.assign(range, { min: 0, max: SLIDER_POSITIONS, step: 1 });
    const scale = sliderScale(field);
    range.addEventListener("input", () => {
      number.value = String(Number(scale.toValue(Number(range.value)).toPrecision(3)));
      number.dispatchEvent(new Event("input", { bubbles: true }));
    });
    number.addEventListener("input", () => syncSlider(field));
  }
}

function syncSlider(field) {
  const [range, number] = [field.querySelector("input[type=range]"), field.querySelector("input[type=number]")];
  const value = Number(number.value);
  if (number.value === "" || !Number.isFinite(value)) return;
  const position = sliderScale(field).toPosition(value);
  range.value = String(Math.round(Math.min(SLIDER_POSITIONS, Math.max(0, position))));
}

function syncSliders() {
  for (const field of form.querySelectorAll(".field.slider")) syncSlider(field);
}

// ---------------------------------------------------------------------------------------
// From the form to the run's values

/** The ClosedLoop values and the stop time the form gives; an Error names a bad input. */
function runSettings() {
  const values = {};
  for (const field of FIELDS) {
    if (field.when && !field.when(form)) continue;
    const input = form.elements[field.id];
    if (field.kind === "boolean") {
      values[field.variable] = input.checked;
      continue;
    }
    const text = input.value.trim();
    if (text === "") {
      if (field.optional) continue;
      throw new Error(`${field.id}: enter a number`);
    }
    const value = Number(text);
    if (!Number.isFinite(value)) throw new Error(`${field.id}: ${text} is not a number`);
    if (field.kind === "integer" && !Number.isInteger(value)) throw new Error(`${field.id}: ${text} is not an integer`);
    values[field.variable] = value;
  }
  values["plant.switching_law"] = SWITCHING_LAWS[form.switching.value];

  const stop = Number(form.stop.value);
  if (form.stop.value.trim() === "" || !Number.isFinite(stop) || stop < STEP) {
    throw new Error(`stop: enter a time of at least ${STEP} s`);
  }
  if (stop > STOP_LIMIT) throw new Error(`stop: at most ${STOP_LIMIT} s in the browser`);
  return { values, stop };
}

// ---------------------------------------------------------------------------------------
// The model: the component and its description, loaded once

async function loadModel() {
  const description = new URL("fmu/modelDescription.xml", location.href);
  const response = await fetch(description);
  if (!response.ok) throw new Error(`${description.pathname}: HTTP ${response.status}`);
  const xml = new DOMParser().parseFromString(await response.text(), "application/xml");
  const component = await loadComponent(new URL("fmu/ClosedLoop.js", location.href).href, {
    log: (instance, status, category, message) => console.debug(`[${instance}] ${status} ${category}: ${message}`),
  });
  return {
    component,
    token: xml.documentElement.getAttribute("instantiationToken"),
    variables: variablesOf(xml),
  };
}

// ---------------------------------------------------------------------------------------
// Results: the measures and the plots

const MEASURE_IDS = ["e_rms", "e_abs_max", "u_variation_per_s"];

function showMeasures(measures) {
  for (const id of MEASURE_IDS) {
    const value = measures?.[id];
    // the exact cell is the shortest text that reads back as the same double: tests compare it
    document.getElementById(id).textContent = value === undefined ? "—" : String(value);
    document.querySelector(`[data-for="${id}"]`).textContent = value === undefined ? "—" : rounded(value);
  }
}

function rounded(value) {
  if (value === 0 || !Number.isFinite(value)) return String(value);
  const magnitude = Math.abs(value);
  return magnitude >= 1e-3 && magnitude < 1e6 ? String(Number(value.toPrecision(4))) : value.toExponential(3);
}

/** The [start, end] times of every stretch in mode 2, for the plots' shading. */
function mode2Intervals(time, mode) {
  const intervals = [];
  let start = null;
  for (let k = 0; k < mode.length; k++) {
    if (mode[k] === 2 && start === null) start = time[k];
    if (mode[k] !== 2 && start !== null) {
      intervals.push([start, time[k]]);
      start = null;
    }
  }
  if (start !== null) intervals.push([start, time[time.length - 1]]);
  return intervals;
}

/** A drawClear hook: the mode-2 stretches as bands behind the grid and the curves. */
function shadeIntervals(intervals) {
  return (plot) => {
    const { ctx, bbox } = plot;
    const [left, right] = [bbox.left, bbox.left + bbox.width];
    ctx.save();
    ctx.fillStyle = MODE_2_FILL;
    for (const [start, end] of intervals) {
      const x0 = Math.max(left, plot.valToPos(start, "x", true));
      const x1 = Math.min(right, plot.valToPos(end, "x", true));
      if (x1 > x0) ctx.fillRect(x0, bbox.top, x1 - x0, bbox.height);
    }
    ctx.restore();
  };
}

/** Legend values: four significant digits, whatever the magnitude. */
function legendValue(_plot, value) {
  return value == null ? "—" : rounded(value);
}

/**
 * A log axis' range: whole decades around the values above the floor, so that the one exact
 * zero at t = 0 (e(0) = r(0) - theta(0) = 0) does not stretch the axis down to 1e-12.
 */
function decadesOf(values) {
  let [low, high] = [Infinity, 0];
  for (const value of values) {
    if (value > LOG_FLOOR && value < low) low = value;
    if (value > high) high = value;
  }
  if (!(low < Infinity)) return [LOG_FLOOR / 10, LOG_FLOOR * 10];
  const [bottom, top] = [Math.floor(Math.log10(low)), Math.ceil(Math.log10(high))];
  return [10 ** bottom, 10 ** Math.max(top, bottom + 1)];
}

const isPowerOfTen = (value) => {
  const power = Math.log10(value);
  return Math.abs(power - Math.round(power)) < 1e-9;
};

/** A log axis' ticks and grid lines: over more than 3 decades, the powers of ten only. */
function decadeSplits(plot, splits) {
  const [bottom, top] = [plot.scales.y.min, plot.scales.y.max];
  const decades = Math.log10(top / bottom);
  return decades > 3 ? splits.map((value) => (isPowerOfTen(value) ? value : null)) : splits;
}

/** A log axis' labels: the powers of ten as 1e-3, the others as 2e-3. */
function logLabels(_plot, splits) {
  return splits.map((value) => {
    if (value == null) return "";
    return isPowerOfTen(value) ? `1e${Math.round(Math.log10(value))}` : value.toExponential(0).replace("+", "");
  });
}

const LOG_AXIS = {
  filter: decadeSplits,
  values: logLabels,
  grid: { filter: decadeSplits },
  ticks: { filter: decadeSplits },
};

/** The five plots: which figure, the y axis, the curves and how each comes from a run. */
const PLOTS = [
  {
    figure: "plot-tracking",
    yLabel: "θ, r (rad)",
    series: [
      { label: "θ (rad)", stroke: COLORS.theta, data: (run) => run.signals.theta },
      { label: "r (rad)", stroke: COLORS.r, dash: [7, 5], data: (run) => run.reference },
    ],
  },
  {
    figure: "plot-error",
    yLabel: "e (rad)",
    series: [{ label: "e (rad)", stroke: COLORS.e, data: (run) => run.signals.e }],
  },
  {
    figure: "plot-error-log",
    yLabel: "|e| (rad)",
    log: true,
    series: [{ label: "|e| (rad)", stroke: COLORS.e, data: (run) => run.absError }],
  },
  {
    figure: "plot-input",
    yLabel: "u (N.m)",
    series: [{ label: "u (N.m)", stroke: COLORS.u, data: (run) => run.signals.u }],
  },
  {
    figure: "plot-disturbance",
    yLabel: "f, f_hat (rad/s²)",
    series: [
      { label: "f (rad/s²)", stroke: COLORS.f, data: (run) => run.signals.f },
      { label: "f_hat (rad/s²)", stroke: COLORS.fHat, dash: [7, 5], data: (run) => run.signals.f_hat },
    ],
  },
];

let plots = [];
let zooming = false;

/** Zooming one plot's time axis zooms them all (double-click resets). */
function followTimeZoom(plot, scaleKey) {
  if (scaleKey !== "x" || zooming) return;
  zooming = true;
  const { min, max } = plot.scales.x;
  for (const other of plots) if (other !== plot) other.setScale("x", { min, max });
  zooming = false;
}

function drawPlots(result) {
  // r = theta + e: the controller's e = r - theta, at the same points as theta
  const { theta, e } = result.signals;
  const run = {
    ...result,
    reference: theta.map((value, k) => value + e[k]),
    absError: e.map((value) => Math.max(Math.abs(value), LOG_FLOOR)),
  };
  const shade = shadeIntervals(mode2Intervals(result.time, result.mode));
  for (const plot of plots) plot.destroy();
  plots = PLOTS.map((spec) => {
    const chart = document.querySelector(`#${spec.figure} .chart`);
    const options = {
      width: chart.clientWidth,
      height: PLOT_HEIGHT,
      pxAlign: 0,
      scales: { x: { time: false }, y: spec.log ? { distr: 3, log: 10, range: decadesOf(run.absError) } : {} },
      axes: [
        { label: "t (s)", labelSize: 20, size: 36 },
        { label: spec.yLabel, labelSize: 20, size: 64, ...(spec.log ? LOG_AXIS : {}) },
      ],
      series: [
        { label: "t (s)", value: legendValue },
        ...spec.series.map(({ label, stroke, dash }) => ({ label, stroke, dash, width: 1.25, value: legendValue })),
      ],
      // one time cursor across the plots; a horizontal line would mean nothing in the others
      cursor: { sync: { key: "closed-loop" }, y: false, drag: { x: true, y: false } },
      hooks: { drawClear: [shade], setScale: [followTimeZoom] },
    };
    const data = [run.time, ...spec.series.map((series) => series.data(run))];
    return new uPlot(options, data, chart);
  });
}

/** Keeps the plots as wide as their column when the window changes. */
function followWidth() {
  let pending = false;
  new ResizeObserver(() => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      for (const plot of plots) {
        const width = plot.root.parentElement.clientWidth;
        if (width !== plot.width) plot.setSize({ width, height: PLOT_HEIGHT });
      }
    });
  }).observe(document.getElementById("plots"));
}

// ---------------------------------------------------------------------------------------
// A run

const nextFrame = () => new Promise(requestAnimationFrame);
let modelReady;
let running = false;

async function run() {
  if (running) return;
  const began = performance.now();
  running = true;
  runButton.disabled = true;
  body.dataset.state = "running";
  statusLine.className = "";
  statusLine.textContent = "running…";
  try {
    // let "running…" reach the screen before the simulation holds the main thread
    await new Promise((resolve) => setTimeout(resolve, 0));
    await nextFrame();
    const { values, stop } = runSettings();
    const model = await modelReady;
    const result = runClosedLoop(model.component, model.token, model.variables, { values, step: STEP, stop });
    showMeasures(result.measures);
    drawPlots(result);
    document.getElementById("plots").classList.remove("stale");
    const query = formQuery();
    history.replaceState(null, "", `?${query}`);
    shareLink.href = pageUrl(query);
    // two frames: the plots are painted, not only drawn to their canvases
    await nextFrame();
    await nextFrame();
    const runMs = performance.now() - began;
    const simulationMs = result.seconds * 1000;
    body.dataset.runMs = runMs.toFixed(1);
    body.dataset.simulationMs = simulationMs.toFixed(1);
    statusLine.textContent =
      `ran ${stop} s of simulated time in ${runMs.toFixed(1)} ms (simulation ${simulationMs.toFixed(1)} ms)`;
    body.dataset.state = "done";
  } catch (error) {
    showError(error);
  } finally {
    running = false;
    runButton.disabled = false;
  }
}

/** The message, an FmiError's with the FMU's log line; the measures are cleared and the old
 * plots stay, dimmed, as no longer the settings' run. */
function showError(error) {
  console.error(error);
  showMeasures(undefined);
  document.getElementById("plots").classList.add("stale");
  statusLine.className = "error";
  statusLine.textContent = error?.message ?? String(error);
  body.dataset.state = "error";
}

// ---------------------------------------------------------------------------------------
// Start: the form from the URL, the events, the model, a first run

function start() {
  setUpSliders();
  restoreForm(new URLSearchParams(location.search));
  updateShareLink();

  form.addEventListener("submit", (event) => {
    event.preventDefault();
    run();
  });
  form.scenario.addEventListener("change", () => {
    const preset = SCENARIOS[form.scenario.value];
    if (preset) writeForm(preset);
    updateShareLink();
  });
  form.addEventListener("input", (event) => {
    if (event.target !== form.scenario) form.scenario.value = matchingScenario();
    showRelevantInputs();
    updateShareLink();
  });
  form.addEventListener("change", () => {
    showRelevantInputs();
    updateShareLink();
  });
  followWidth();

  modelReady = loadModel();
  modelReady.then(
    ({ component }) => {
      document.getElementById("fmi-version").textContent = `FMI ${component.version()}.`;
    },
    () => {}, // the run shows the error
  );
  run();
}

start();
