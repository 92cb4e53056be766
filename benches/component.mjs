// The Node side of benches/component.py: ClosedLoop's fmi-ls-wasm component, transpiled by
// jco, run in V8 as the page runs it. Prints JSON: the seconds of each one-step run (the
// 20 s in one do-step, 20,000 internal steps of 1 ms) and of each 1 ms loop (a do-step and
// the signals' get-float64 at each of the 20,001 points, web/src/loop.js).
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { pathToFileURL } from "node:url";
import { loadComponent } from "../web/src/fmu.js";
import { runClosedLoop } from "../web/src/loop.js";

const [module, token, variablesFile, repeats] = process.argv.slice(2);
const variables = JSON.parse(readFileSync(variablesFile, "utf8"));
const component = await loadComponent(pathToFileURL(module).href, {
  compile: (name) => WebAssembly.compile(readFileSync(join(dirname(module), name))),
});

function oneStep() {
  const instance = component.instantiate("bench", token);
  instance.call("enterInitializationMode", undefined, 0, 20);
  instance.call("exitInitializationMode");
  const began = performance.now();
  instance.call("doStep", 0, 20, true);
  const seconds = (performance.now() - began) / 1000;
  instance.free();
  return seconds;
}

const result = { one_step: [], loop: [] };
for (let i = 0; i < Number(repeats); i++) {
  result.one_step.push(oneStep());
  result.loop.push(runClosedLoop(component, token, variables, {}).seconds);
}
process.stdout.write(JSON.stringify(result) + "\n");
