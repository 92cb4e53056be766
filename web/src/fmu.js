// An fmi-ls-wasm importer for JavaScript, in the browser and in Node: loads a component that
// `jco transpile --instantiation async` made from an FMU's binaries/wasm32-wasip2 binary,
// gives it the host's log callback, and wraps its co-simulation and Model Exchange resources
// so that a call that fails throws an FmiError naming the call and the status, with the FMU's
// own log line.

/** A call that returned a status other than ok or warning. */
export class FmiError extends Error {
  constructor(call, status, logged) {
    const why = logged.length ? `: ${logged.join("; ")}` : "";
    super(`${call} returned ${status}${why}`);
    this.call = call;
    this.status = status;
  }
}

/**
 * The component of the transpiled module at `moduleUrl`.
 *
 * - `compile(name)`: the compiled core module of that file name beside the transpiled
 *   module (Node reads the file; the default fetches it);
 * - `log(instanceName, status, category, message)`: every line the FMU logs.
 */
export async function loadComponent(moduleUrl, { compile, log = () => {} } = {}) {
  const { instantiate } = await import(moduleUrl);
  // compiled from the bytes, not streamed: a static server that does not know the
  // application/wasm type of .wasm files serves the page as well
  const compileCore =
    compile ??
    (async (name) => {
      const response = await fetch(new URL(name, moduleUrl));
      if (!response.ok) throw new Error(`${name}: ${response.status} ${response.statusText}`);
      return WebAssembly.compile(await response.arrayBuffer());
    });
  const pending = [];
  const callbacks = {
    logMessage(instanceName, status, category, message) {
      pending.push(`${category}: ${message}`);
      log(instanceName, status, category, message);
    },
    // the imported callbacks interface has these too; only Scheduled Execution and clocked
    // FMUs call them
    clockUpdate() {},
    lockPreemption() {},
    unlockPreemption() {},
  };
  // the transpiled module asks for the interfaces without their version; a host that
  // resolves them with it finds them too
  const imports = {
    "fmi:fmi3/callbacks": callbacks,
    "fmi:fmi3/callbacks@3.0.0": callbacks,
    "fmi:fmi3/types": {},
    "fmi:fmi3/types@3.0.0": {},
  };
  const exports = await instantiate(compileCore, imports);
  const coSimulation = exports.coSimulation ?? exports["fmi:fmi3/co-simulation@3.0.0"];
  const modelExchange = exports.modelExchange ?? exports["fmi:fmi3/model-exchange@3.0.0"];
  const common = exports.common ?? exports["fmi:fmi3/common@3.0.0"];
  return new Component(coSimulation, modelExchange, common, pending);
}

class Component {
  constructor(coSimulation, modelExchange, common, pending) {
    this.coSimulation = coSimulation;
    this.modelExchange = modelExchange;
    this.common = common;
    this.pending = pending;
  }

  version() {
    return this.common.getVersion();
  }

  /** A co-simulation instance; throws FmiError, with the FMU's reason, when it refuses. */
  instantiate(instanceName, token, { loggingOn = false, eventModeUsed = false } = {}) {
    this.pending.length = 0;
    const raw = this.coSimulation.CoSimulationInstance.instantiateCoSimulation(
      instanceName, token, "", false, loggingOn, eventModeUsed, false, new Uint32Array(0));
    return this.checked("instantiate-co-simulation", raw);
  }

  /** A Model Exchange instance, likewise; the component must export that interface. */
  instantiateModelExchange(instanceName, token, { loggingOn = false } = {}) {
    if (!this.modelExchange) throw new Error("this component exports no model-exchange interface");
    this.pending.length = 0;
    const raw = this.modelExchange.ModelExchangeInstance.instantiateModelExchange(
      instanceName, token, "", false, loggingOn);
    return this.checked("instantiate-model-exchange", raw);
  }

  checked(call, raw) {
    if (raw === undefined) throw new FmiError(call, "none", this.pending.splice(0));
    return new Instance(raw, this.pending);
  }
}

const FAILED = new Set(["discard", "error", "fatal"]);

/** One instance: each method is the WIT method of that name, checked. */
export class Instance {
  constructor(raw, pending) {
    this.raw = raw;
    this.pending = pending;
  }

  /** Calls WIT method `name`; a failed status, returned or thrown, becomes an FmiError. */
  call(name, ...args) {
    this.pending.length = 0;
    let result;
    try {
      result = this.raw[name](...args);
    } catch (error) {
      if (error?.payload !== undefined) throw new FmiError(name, error.payload, this.pending.splice(0));
      throw error;
    }
    if (typeof result === "string" && FAILED.has(result)) {
      throw new FmiError(name, result, this.pending.splice(0));
    }
    return result;
  }

  /** The status or the value the WIT method returns, without the check. */
  unchecked(name, ...args) {
    this.pending.length = 0;
    try {
      return { value: this.raw[name](...args), logged: this.pending.splice(0) };
    } catch (error) {
      if (error?.payload === undefined) throw error;
      return { status: error.payload, logged: this.pending.splice(0) };
    }
  }

  /** Frees the instance (fmi3FreeInstance): the resource is dropped. */
  free() {
    this.raw[Symbol.dispose]();
  }
}
