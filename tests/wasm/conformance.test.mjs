// The conformance groups that apply through the fmi-ls-wasm WIT interface, on the ClosedLoop
// component: instantiation, the state machine, bad values, FMU state as bytes (round trips and
// corrupted states), the functions the FMU does not provide, and Model Exchange's own calls. Each refusal must come with
// the FMU's log line, and must lose nothing: the instance goes on as if the call had not been
// made. `node --test` runs it; the plan (SMC_WASM_PLAN, written by
// tests/fmpy/wasm/test_component.py) names the transpiled components, tokens and variables.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { pathToFileURL } from "node:url";
import { FmiError, loadComponent } from "../../web/src/fmu.js";

const plan = JSON.parse(readFileSync(process.env.SMC_WASM_PLAN, "utf8"));
const closed = plan.closed;
const lines = [];

async function load(module) {
  return loadComponent(pathToFileURL(module).href, {
    compile: (name) => WebAssembly.compile(readFileSync(join(dirname(module), name))),
    log: (instance, status, category, message) => lines.push({ instance, status, category, message }),
  });
}

const component = await load(closed.module);
const vr = (name) => new Uint32Array([closed.variables[name].vr]);
const THETA = vr("plant.theta");
const STEP = 1e-3;

function fresh() {
  return component.instantiate("conformance", closed.token);
}

function initialized(instance = fresh()) {
  instance.call("enterInitializationMode", undefined, 0, 20);
  instance.call("exitInitializationMode");
  return instance;
}

/** theta at the points from t_first to t_first + n h, stepping as the hosts do. */
function thetas(instance, first, n) {
  const out = new Float64Array(n + 1);
  for (let k = 0; k <= n; k++) {
    out[k] = instance.call("getFloat64", THETA)[0];
    if (k < n) instance.call("doStep", (first + k) * STEP, STEP, true);
  }
  return out;
}

const REFERENCE = (() => {
  const instance = initialized();
  const run = thetas(instance, 0, 2000);
  instance.free();
  return run;
})();

/** A refusal: status error, and one log line of the logStatusError category matching `why`. */
function refused(outcome, why) {
  const status = outcome.status ?? outcome.value;
  assert.equal(status, "error", `expected a refusal, got ${JSON.stringify(outcome)}`);
  assert.equal(outcome.logged.length, 1, `one log line, got ${JSON.stringify(outcome.logged)}`);
  assert.match(outcome.logged[0], /^logStatusError: /);
  assert.match(outcome.logged[0], why);
}

test("get-version is FMI 3.0's", () => {
  assert.equal(component.version(), "3.0");
});

test("instantiation refuses a token of no model, an empty name and Event Mode, with the reason", () => {
  for (const [name, token, options, why] of [
    ["x", "{not-a-token}", {}, /instantiationToken \{not-a-token\} matches none of the models in this binary \(ClosedLoop \{/],
    ["", closed.token, {}, /instanceName is NULL, empty or not UTF-8/],
    ["x", closed.token, { eventModeUsed: true }, /eventModeUsed = true, but this FMU has no Event Mode/],
  ]) {
    assert.throws(() => component.instantiate(name, token, options), (error) => {
      assert.ok(error instanceof FmiError);
      assert.match(error.message, why);
      return true;
    });
  }
  // each model of the binary answers its own token
  for (const side of [plan.plant, plan.controller]) {
    component.instantiate("other", side.token).free();
  }
});

test("the state machine refuses calls out of their state, and the instance goes on", () => {
  const instance = fresh();
  refused(instance.unchecked("doStep", 0, STEP, true), /fmi3DoStep: illegal call sequence: not allowed in state Instantiated/);
  refused(instance.unchecked("exitInitializationMode"), /fmi3ExitInitializationMode: illegal call sequence/);
  refused(instance.unchecked("enterStepMode"), /fmi3EnterStepMode: illegal call sequence: this FMU has no Event Mode/);
  initialized(instance);
  refused(instance.unchecked("enterInitializationMode", undefined, 0, 20), /fmi3EnterInitializationMode: illegal call sequence/);
  refused(instance.unchecked("setFloat64", vr("controller.k1"), new Float64Array([1])),
    /cannot set controller\.k1 .* in state Step Mode: it is a fixed parameter/);
  refused(instance.unchecked("updateDiscreteStates"),
    /instantiated for co-simulation, where fmi3UpdateDiscreteStates is not supported/);
  assert.deepEqual(thetas(instance, 0, 2000), REFERENCE);
  instance.call("terminate");
  refused(instance.unchecked("doStep", 2, STEP, true), /fmi3DoStep: illegal call sequence: not allowed in state Terminated/);
  // a reset instance runs as a new one
  instance.call("reset");
  initialized(instance);
  assert.deepEqual(thetas(instance, 0, 2000), REFERENCE);
  instance.free();
});

test("bad values are refused with the reason and lose nothing", () => {
  const instance = fresh();
  const c = vr("controller.c");
  refused(instance.unchecked("setFloat64", new Uint32Array([c[0], c[0]]), new Float64Array([1])),
    /1 values for 2 value references/);
  refused(instance.unchecked("setFloat64", new Uint32Array([99999]), new Float64Array([1])),
    /99999 is not the value reference of a Float64 variable of ClosedLoop/);
  refused(instance.unchecked("setFloat64", vr("controller.u"), new Float64Array([1])),
    /cannot set controller\.u .*: it is an output/);
  refused(instance.unchecked("getInt32", c), /it is controller\.c, a Float64 variable: use fmi3GetFloat64/);
  refused(instance.unchecked("getFloat32", c), /not the value reference of a Float32 variable/);
  refused(instance.unchecked("setInt64", vr("controller.reaching_law"), new BigInt64Array([9n])),
    /controller\.reaching_law = 9 is outside its declared range \[1, 5\]/);
  // a value out of its declared range is refused when initialization ends, and a valid one
  // then lets it end
  instance.call("setFloat64", c, new Float64Array([-1]));
  instance.call("enterInitializationMode", undefined, 0, 20);
  refused(instance.unchecked("exitInitializationMode"), /controller\.c = -1\.0 is outside its declared range/);
  instance.call("setFloat64", c, new Float64Array([2.5]));
  instance.call("exitInitializationMode");
  assert.deepEqual(thetas(instance, 0, 2000), REFERENCE);
  // a non-finite input during the run is refused and the run goes on unchanged
  const after = initialized();
  thetas(after, 0, 1000);
  refused(after.unchecked("setFloat64", vr("controller.r"), new Float64Array([NaN])),
    /controller\.r = NaN is not a finite number; controller\.r keeps its value/);
  assert.deepEqual(thetas(after, 1000, 1000), REFERENCE.slice(1000));
  instance.free();
  after.free();
});

test("FMU state as bytes: a round trip restores the run bit for bit", () => {
  const instance = initialized();
  thetas(instance, 0, 1000);
  const state = instance.call("getFmuState");
  assert.ok(state instanceof Uint8Array && state.length > 0);
  const first = thetas(instance, 1000, 1000);
  assert.equal(instance.call("setFmuState", state), "ok");
  assert.deepEqual(thetas(instance, 1000, 1000), first);
  assert.deepEqual(first, REFERENCE.slice(1000));
  // into another instance of the same model too
  const other = initialized();
  assert.equal(other.call("setFmuState", state), "ok");
  assert.deepEqual(thetas(other, 1000, 1000), first);
  instance.free();
  other.free();
});

test("a corrupted, truncated or foreign FMU state is refused and changes nothing", () => {
  const instance = initialized();
  thetas(instance, 0, 1000);
  const state = instance.call("getFmuState");
  const flipped = new Uint8Array(state);
  flipped[Math.floor(flipped.length / 2)] ^= 0x5a;
  const controller = component.instantiate("controller", plan.controller.token);
  controller.call("enterInitializationMode", undefined, 0, 20);
  controller.call("exitInitializationMode");
  const foreign = controller.call("getFmuState");
  controller.free();
  for (const [bytes, why] of [
    [flipped, /fmi3DeserializeFMUState: refused the serialized state: its checksum does not match/],
    [state.slice(0, 10), /fmi3DeserializeFMUState: refused the serialized state: it is truncated/],
    [new Uint8Array(0), /fmi3DeserializeFMUState: refused the serialized state: it is empty/],
    [foreign, /refused the serialized state: it was saved by another model, .* not by ClosedLoop/],
  ]) {
    refused(instance.unchecked("setFmuState", bytes), why);
  }
  assert.deepEqual(thetas(instance, 1000, 1000), REFERENCE.slice(1000));
  instance.free();
});

/** Initialized Model Exchange instance, in Continuous-Time Mode at t = 0. */
function continuous(instance = component.instantiateModelExchange("conformance", closed.token)) {
  instance.call("enterInitializationMode", undefined, 0, 20);
  instance.call("exitInitializationMode");
  let info;
  do info = instance.call("updateDiscreteStates"); while (info.newDiscreteStatesNeeded);
  instance.call("enterContinuousTimeMode");
  return instance;
}

test("functions the FMU does not provide refuse with the reason, through both resources", () => {
  const none = new Uint32Array(0);
  const fraction = [{ counter: 1n, resolution: 1000n }];
  const unsupported = [
    ["getDirectionalDerivative", [THETA, vr("controller.c"), new Float64Array([1])], /providesDirectionalDerivatives="false"/],
    ["getAdjointDerivative", [THETA, vr("controller.c"), new Float64Array([1])], /providesAdjointDerivatives="false"/],
    ["getIntervalDecimal", [none], /this FMU has no clocks/],
    ["getIntervalFraction", [none], /this FMU has no clocks/],
    ["getShiftDecimal", [none], /this FMU has no clocks/],
    ["getShiftFraction", [none], /this FMU has no clocks/],
    ["setIntervalDecimal", [none, new Float64Array(0)], /this FMU has no clocks/],
    ["setIntervalFraction", [none, fraction], /this FMU has no clocks/],
    ["setShiftDecimal", [none, new Float64Array(0)], /this FMU has no clocks/],
    ["setShiftFraction", [none, fraction], /this FMU has no clocks/],
    ["evaluateDiscreteStates", [], /providesEvaluateDiscreteStates="false"/],
    ["enterConfigurationMode", [], /this FMU has no structural parameters/],
    ["exitConfigurationMode", [], /this FMU has no structural parameters/],
    ["getOutputDerivatives", [[[THETA[0], 1]]], /maxOutputDerivativeOrder="0"/],
    ["getVariableDependencies", [THETA[0]], /providesPerElementDependencies="false"/],
    ["getNumberOfVariableDependencies", [THETA[0]], /providesPerElementDependencies="false"/],
  ];
  const coSimulation = initialized();
  for (const [name, args, why] of [
    ...unsupported,
    ["setInputDerivatives", [[[THETA[0], 1]], new Float64Array([1])], /no input of this FMU has a derivative variable/],
    ["enterStepMode", [], /this FMU has no Event Mode \(hasEventMode="false"\), so fmi3ExitInitializationMode enters Step Mode/],
  ]) {
    refused(coSimulation.unchecked(name, ...args), why);
  }
  assert.deepEqual(thetas(coSimulation, 0, 2000), REFERENCE);
  coSimulation.free();
  const modelExchange = continuous();
  const before = modelExchange.call("getContinuousStateDerivatives");
  for (const [name, args, why] of [
    ...unsupported,
    ["enterStepMode", [], /Step Mode is co-simulation's; a Model Exchange instance leaves Event Mode by fmi3EnterContinuousTimeMode/],
  ]) {
    refused(modelExchange.unchecked(name, ...args), why);
  }
  assert.deepEqual(modelExchange.call("getContinuousStateDerivatives"), before);
  modelExchange.free();
});

test("logging: logCalls traces each call through the host's callback, and turns off", () => {
  const instance = fresh();
  const before = lines.length;
  assert.equal(instance.call("setDebugLogging", true, ["logCalls"]), "ok");
  instance.call("enterInitializationMode", undefined, 0, 20);
  const traced = lines.slice(before).filter((line) => line.category === "logCalls");
  assert.ok(traced.some((line) => /fmi3EnterInitializationMode\(startTime = 0/.test(line.message)), JSON.stringify(traced));
  assert.ok(traced.every((line) => line.instance === "conformance" && line.status === "ok"));
  instance.call("setDebugLogging", false, ["logCalls"]);
  const quiet = lines.length;
  instance.call("exitInitializationMode");
  assert.equal(lines.length, quiet);
  refused(instance.unchecked("setDebugLogging", true, ["noSuchCategory"]), /noSuchCategory/);
  instance.free();
});

test("Model Exchange through WIT: its counts, its state machine, refusals that change nothing", () => {
  const instance = component.instantiateModelExchange("conformance", closed.token);
  assert.equal(instance.call("getNumberOfContinuousStates"), BigInt(closed.states));
  assert.equal(instance.call("getNumberOfEventIndicators"), BigInt(closed.indicators));
  refused(instance.unchecked("setTime", 0.5), /fmi3SetTime: illegal call sequence/);
  refused(instance.unchecked("getContinuousStateDerivatives"),
    /fmi3GetContinuousStateDerivatives: illegal call sequence/);
  continuous(instance);
  const untouched = continuous();
  /** Everything the integrator reads: the states, their derivatives and the indicators. */
  const seen = (of) => ["getContinuousStates", "getContinuousStateDerivatives", "getEventIndicators"]
    .map((name) => of.call(name));
  assert.deepEqual(seen(instance), seen(untouched));
  refused(instance.unchecked("setContinuousStates", new Float64Array(closed.states - 1)),
    new RegExp(`nContinuousStates = ${closed.states - 1}, but ClosedLoop has ${closed.states} continuous states`));
  refused(instance.unchecked("setContinuousStates", new Float64Array(closed.states).fill(NaN)),
    /state plant\.theta = NaN is not finite; the states keep their values/);
  assert.deepEqual(seen(instance), seen(untouched), "the refusals changed nothing");
  // a restored state brings back the time as well as the states
  const state = instance.call("getFmuState");
  instance.call("setTime", 1e-4);
  instance.call("setContinuousStates", new Float64Array(closed.states).fill(0.25));
  assert.notDeepEqual(seen(instance), seen(untouched));
  assert.equal(instance.call("setFmuState", state), "ok");
  assert.deepEqual(seen(instance), seen(untouched));
  assert.deepEqual(instance.call("completedIntegratorStep", true),
    { enterEventMode: false, terminateSimulation: false });
  // a co-simulation state is refused by a Model Exchange instance of the same model
  const coSimulation = initialized();
  refused(instance.unchecked("setFmuState", coSimulation.call("getFmuState")),
    /taken by a co-simulation instance and this one is Model Exchange/);
  assert.deepEqual(seen(instance), seen(untouched));
  coSimulation.free();
  untouched.free();
  instance.free();
});
