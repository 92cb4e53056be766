// A WebAssembly host for the tests: runs an fmi-ls-wasm component, transpiled by jco, through
// its WIT interface, with the importer (web/src/fmu.js) and the loop (web/src/loop.js) the
// page uses. The plan on the command line names the components, tokens, value references and
// start values; the loops know only the names of the signals the paper's loop couples
// (theta, omega, sigma, u) and records.
//
//   node tests/wasm/run.mjs PLAN.json
//
// PLAN is { "loop": "closed" | "pair" | "model-exchange", "step", "stop", and
//   closed: "module", "token", "variables", "values": the ClosedLoop run of web/src/loop.js;
//   pair: "plant" and "controller", each { "module", "token", "variables", "values" }: the
//         plain C host's loop (tests/hosts/paper_loop.c) through the component's WIT;
//   model-exchange: as closed, run through the model-exchange interface by the forward Euler
//         of modelExchangeLoop below, at most "step" apart, stepping to each time event }.
// It prints two signals at each point as the 16 hex digits of their IEEE bits, one point a
// line (theta and u; for Model Exchange the time and theta after each event), then a last line
// of JSON with the measures (closed loop) and the seconds taken; every line the FMUs log goes
// to stderr.
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";
import { dirname, join } from "node:path";
import { loadComponent } from "../../web/src/fmu.js";
import { runClosedLoop, setValues } from "../../web/src/loop.js";

const plan = JSON.parse(readFileSync(process.argv[2], "utf8"));

async function load(module) {
  const directory = dirname(module);
  return loadComponent(pathToFileURL(module).href, {
    compile: (name) => WebAssembly.compile(readFileSync(join(directory, name))),
    log: (instance, status, category, message) =>
      process.stderr.write(`[${instance}] ${status} ${category}: ${message}\n`),
  });
}

const bits = new DataView(new ArrayBuffer(8));
function hex(value) {
  bits.setFloat64(0, value);
  return bits.getBigUint64(0).toString(16).padStart(16, "0");
}

function pairLoop(plant, controller, { step, stop }) {
  const vr = (side, name) => new Uint32Array([side.variables[name].vr]);
  const measured = (side) => new Uint32Array(["theta", "omega"].map((n) => side.variables[n].vr));
  const points = Math.round(stop / step) + 1;
  const lines = [];
  for (const side of [plant, controller]) {
    side.instance.call("enterInitializationMode", undefined, 0, stop);
    side.instance.call("exitInitializationMode");
  }
  for (let k = 0; k < points; k++) {
    const t = k * step;
    const state = plant.instance.call("getFloat64", measured(plant));
    const sigma = plant.instance.call("getInt32", vr(plant, "sigma"));
    controller.instance.call("setFloat64", measured(controller), state);
    controller.instance.call("setInt32", vr(controller, "sigma"), sigma);
    const u = controller.instance.call("getFloat64", vr(controller, "u"));
    lines.push(`${hex(state[0])} ${hex(u[0])}`);
    if (k + 1 === points) break;
    plant.instance.call("setFloat64", vr(plant, "u"), u);
    controller.instance.call("doStep", t, step, true);
    plant.instance.call("doStep", t, step, true);
  }
  for (const side of [plant, controller]) {
    side.instance.call("terminate");
    side.instance.free();
  }
  return lines;
}

/**
 * Forward Euler through Model Exchange, the same arithmetic as the Python twin in
 * tests/fmpy/wasm/test_component.py: each step ends at t + step or at the next time event,
 * whichever comes first; an event (a time event reached, or an event indicator changing
 * sign) is handled by Event Mode and the event iteration, and the time and theta are
 * recorded after it.
 */
function modelExchangeLoop(instance, variables, { step, stop }) {
  const theta = new Uint32Array([variables["plant.theta"].vr]);
  const lines = [];
  let next;
  const iterate = () => {
    let info;
    do {
      info = instance.call("updateDiscreteStates");
    } while (info.newDiscreteStatesNeeded);
    next = info.nextEventTimeDefined ? info.nextEventTime : Infinity;
  };
  instance.call("enterInitializationMode", undefined, 0, stop);
  instance.call("exitInitializationMode");
  iterate();
  instance.call("enterContinuousTimeMode");
  let t = 0;
  let x = instance.call("getContinuousStates");
  let z = instance.call("getEventIndicators");
  while (t < stop) {
    const end = Math.min(t + step, next, stop);
    const dx = instance.call("getContinuousStateDerivatives");
    const h = end - t;
    x = x.map((value, i) => value + h * dx[i]);
    t = end;
    instance.call("setTime", t);
    instance.call("setContinuousStates", x);
    instance.call("completedIntegratorStep", true);
    const after = instance.call("getEventIndicators");
    const crossed = after.some((value, i) => (value > 0) !== (z[i] > 0));
    if (t === next || crossed) {
      instance.call("enterEventMode");
      iterate();
      instance.call("enterContinuousTimeMode");
      x = instance.call("getContinuousStates");
      lines.push(`${hex(t)} ${hex(instance.call("getFloat64", theta)[0])}`);
    }
    z = instance.call("getEventIndicators");
  }
  instance.call("terminate");
  instance.free();
  return lines;
}

const began = performance.now();
if (plan.loop === "model-exchange") {
  const component = await load(plan.module);
  const instance = component.instantiateModelExchange("ClosedLoop", plan.token);
  setValues(instance, plan.variables, plan.values ?? {});
  const lines = modelExchangeLoop(instance, plan.variables, plan);
  const seconds = (performance.now() - began) / 1000;
  process.stdout.write(lines.join("\n") + "\n" + JSON.stringify({ seconds }) + "\n");
} else if (plan.loop === "closed") {
  const component = await load(plan.module);
  const run = runClosedLoop(component, plan.token, plan.variables, plan);
  const lines = [];
  for (let k = 0; k < run.time.length; k++) {
    lines.push(`${hex(run.signals.theta[k])} ${hex(run.signals.u[k])}`);
  }
  const measures = Object.fromEntries(Object.entries(run.measures).map(([n, v]) => [n, hex(v)]));
  process.stdout.write(lines.join("\n") + "\n" + JSON.stringify({ measures, seconds: run.seconds }) + "\n");
} else {
  const sides = {};
  for (const name of ["plant", "controller"]) {
    const side = plan[name];
    const component = await load(side.module);
    const instance = component.instantiate(name, side.token);
    setValues(instance, side.variables, side.values ?? {});
    sides[name] = { instance, variables: side.variables };
  }
  const lines = pairLoop(sides.plant, sides.controller, plan);
  const seconds = (performance.now() - began) / 1000;
  process.stdout.write(lines.join("\n") + "\n" + JSON.stringify({ seconds }) + "\n");
}
