// The paper's closed loop from the ClosedLoop FMU's fmi-ls-wasm component: values set by
// name, then a co-simulation step per communication point t_k = k h (k h, not a running
// sum, as every host of this project does), the signals read at each point, and the FMU's
// own tracking measures at the end. The page and the tests run this same code.

/** The signals read at every point, by their names in ClosedLoop's description. */
export const SIGNALS = {
  theta: "plant.theta",
  e: "controller.e",
  u: "controller.u",
  f: "plant.f",
  f_hat: "controller.f_hat",
};
export const MODE = "plant.sigma";
/** ClosedLoop's monitor, over the controller samples from controller.monitor_start on. */
export const MEASURES = {
  e_rms: "controller.e_rms",
  e_abs_max: "controller.e_abs_max",
  u_variation_per_s: "controller.u_variation_per_s",
};

/**
 * The variables of an FMI 3.0 modelDescription.xml, as a parsed XML document (the browser's
 * DOMParser gives one): name -> { vr, type }, the type being the element's name.
 */
export function variablesOf(document) {
  const variables = {};
  const list = document.getElementsByTagName("ModelVariables")[0];
  for (const element of Array.from(list.children)) {
    variables[element.getAttribute("name")] = {
      vr: Number(element.getAttribute("valueReference")),
      type: element.tagName,
    };
  }
  return variables;
}

const SETTERS = {
  Float64: ["setFloat64", (values) => new Float64Array(values)],
  Int32: ["setInt32", (values) => new Int32Array(values)],
  // FMI 3.0 passes Enumerations as Int64
  Enumeration: ["setInt64", (values) => new BigInt64Array(values.map(BigInt))],
  Boolean: ["setBoolean", (values) => values.map(Boolean)],
};

/** Sets each `name: value` of `values` through the setter of its type, one call per type. */
export function setValues(instance, variables, values) {
  const byType = new Map();
  for (const [name, value] of Object.entries(values)) {
    const variable = variables[name];
    if (!variable) throw new Error(`the FMU has no variable ${name}`);
    const [setter, array] = SETTERS[variable.type] ?? [];
    if (!setter) throw new Error(`${name} is a ${variable.type}, which this page cannot set`);
    const group = byType.get(setter) ?? { array, vrs: [], values: [] };
    group.vrs.push(variable.vr);
    group.values.push(value);
    byType.set(setter, group);
  }
  for (const [setter, group] of byType) {
    instance.call(setter, new Uint32Array(group.vrs), group.array(group.values));
  }
}

/**
 * Runs ClosedLoop from 0 to `stop` at communication step `step` with the start values
 * `values` (name -> number or boolean). Returns the time, every signal of SIGNALS and the
 * mode at each point, the measures of MEASURES at the end, and the seconds it took.
 */
export function runClosedLoop(component, token, variables, { values = {}, step = 1e-3, stop = 20 } = {}) {
  const began = performance.now();
  const points = Math.round(stop / step) + 1;
  const instance = component.instantiate("ClosedLoop", token);
  try {
    setValues(instance, variables, values);
    instance.call("enterInitializationMode", undefined, 0, stop);
    instance.call("exitInitializationMode");
    const names = Object.keys(SIGNALS);
    const signalVrs = new Uint32Array(names.map((name) => variables[SIGNALS[name]].vr));
    const modeVr = new Uint32Array([variables[MODE].vr]);
    const time = new Float64Array(points);
    const signals = Object.fromEntries(names.map((name) => [name, new Float64Array(points)]));
    const mode = new Int32Array(points);
    for (let k = 0; k < points; k++) {
      const t = k * step;
      time[k] = t;
      const read = instance.call("getFloat64", signalVrs);
      for (let i = 0; i < names.length; i++) signals[names[i]][k] = read[i];
      mode[k] = instance.call("getInt32", modeVr)[0];
      if (k + 1 < points) instance.call("doStep", t, step, true);
    }
    const measureNames = Object.keys(MEASURES);
    const measured = instance.call(
      "getFloat64", new Uint32Array(measureNames.map((name) => variables[MEASURES[name]].vr)));
    const measures = Object.fromEntries(measureNames.map((name, i) => [name, measured[i]]));
    instance.call("terminate");
    return { time, signals, mode, measures, seconds: (performance.now() - began) / 1000 };
  } finally {
    instance.free();
  }
}
