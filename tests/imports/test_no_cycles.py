"""No import circles: within each Rust crate of the workspace and within the Python package,
no module imports another that, directly or through others, imports it back.

The Python graph is ruff's (`ruff analyze graph`, which counts every import statement, those
inside functions too). The Rust graph is read here from the sources: a file imports the
module a path in it names (`use crate::a::b`, `super::c`, `use b::c` for a child `b`, or such
a path inline in code), resolved to the deepest module that exists, the file's own inline
modules (`mod tests {}`) being part of it. Declaring a child (`mod b;`) is containment, not an
import; a re-export (`pub use b::X`) is one. Code a build script generates is not read: the
models' generated routing names only sibling glue modules, as their hand-written glue does.
The circles are the strongly connected components of more than one module."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# every crate of the workspace whose modules import one another
CRATES = [
    ".",
    "fmi-cosim",
    "fmi-cosim/conformance",
    "fmi-cosim/headers",
    "fmi-cosim/tests/first-order-lag",
    "fmi-description",
    "fmu-package",
]

Graph = dict[str, set[str]]


def circles(graph: Graph) -> list[list[str]]:
    """The strongly connected components of more than one node (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in sorted(graph.get(node, ())):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    sys.setrecursionlimit(max(10_000, sys.getrecursionlimit()))
    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def without_comments_and_strings(text: str) -> str:
    """Rust source with comments, strings and character literals blanked, so that only code
    is read for paths and braces."""
    pattern = re.compile(
        r"//[^\n]*|/\*.*?\*/|r(#*)\".*?\"\1|b?\"(?:\\.|[^\"\\])*\"|b?'(?:\\.|[^'\\])'",
        re.S,
    )
    return pattern.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


def rust_modules(source: Path) -> dict[tuple[str, ...], Path]:
    """Module path -> file, for the files under `source` (lib.rs or main.rs is the root)."""
    modules = {}
    for path in source.rglob("*.rs"):
        parts = path.relative_to(source).with_suffix("").parts
        if parts[-1] == "mod":
            parts = parts[:-1]
        if parts in (("lib",), ("main",)):
            parts = ()
        modules[parts] = path
    return modules


PATH = re.compile(r"(?<![\w:$])(crate|super|self)((?:\s*::\s*\w+)+)")
USE_GROUP = re.compile(r"\buse\s+(crate|super|self)((?:\s*::\s*\w+)*)\s*::\s*\{([^;]*)\}\s*;")
# `use child::...`, relative to the module, as the 2018 edition allows
RELATIVE_USE = re.compile(r"\buse\s+(?!crate\b|super\b|self\b)([A-Za-z_]\w*)((?:\s*::\s*\w+)*)")
INLINE_MOD = re.compile(r"\bmod\s+(\w+)\s*\{")


def inline_module_at(text: str, position: int) -> tuple[str, ...]:
    """The inline modules (`mod name { ... }`) around `position`, outermost first."""
    depth = 0
    opened: list[tuple[str | None, int]] = []
    inline = {m.end() - 1: m.group(1) for m in INLINE_MOD.finditer(text)}
    for i, char in enumerate(text[:position]):
        if char == "{":
            opened.append((inline.get(i), depth))
            depth += 1
        elif char == "}":
            depth -= 1
            if opened:
                opened.pop()
    return tuple(name for name, _ in opened if name is not None)


def rust_graph(crate: Path) -> Graph:
    """Module -> the modules of the same crate it imports."""
    modules = rust_modules(crate / "src")
    graph: Graph = {"::".join(m) or "crate": set() for m in modules}

    def resolve(here: tuple[str, ...], anchor: str, segments: list[str]) -> tuple[str, ...] | None:
        if anchor == "crate":
            base: tuple[str, ...] = ()
        elif anchor == "self":
            base = here
        else:
            base = here[:-1]
        while segments and segments[0] == "super":
            base = base[:-1]
            segments = segments[1:]
        target = base + tuple(segments)
        # the deepest existing module: the rest names an item in it
        while target not in modules and target:
            target = target[:-1]
        return target if target in modules else None

    for module, path in modules.items():
        text = without_comments_and_strings(path.read_text())
        paths: list[tuple[int, str, list[str]]] = []
        for m in USE_GROUP.finditer(text):
            prefix = [s.strip() for s in m.group(2).split("::") if s.strip()]
            for item in m.group(3).split(","):
                head = [s.strip() for s in item.split("::") if s.strip() and s.strip() != "*"]
                head = [s.split(" as ")[0].strip() for s in head]
                paths.append((m.start(), m.group(1), prefix + [s for s in head if s.isidentifier()]))
        for m in PATH.finditer(text):
            segments = [s.strip() for s in m.group(2).split("::") if s.strip()]
            paths.append((m.start(), m.group(1), segments))
        for m in RELATIVE_USE.finditer(text):
            here = module + inline_module_at(text, m.start())
            if here + (m.group(1),) in modules:
                rest = [s.strip() for s in m.group(2).split("::") if s.strip()]
                paths.append((m.start(), "self", [m.group(1), *rest]))
        for position, anchor, segments in paths:
            here = module + inline_module_at(text, position)
            target = resolve(here, anchor, segments)
            source = "::".join(module) or "crate"
            if target is None or target[: len(module)] == module:
                # an item of this file, its inline modules or its children
                if target is not None and target != module and len(target) > len(module):
                    graph[source].add("::".join(target))
                continue
            graph[source].add("::".join(target) or "crate")
    return graph


def python_graph(package: str) -> Graph:
    result = subprocess.run(
        [sys.executable, "-m", "ruff", "analyze", "graph", package],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    return {file: set(imported) for file, imported in json.loads(result.stdout).items()}


@pytest.mark.parametrize("crate", CRATES)
def test_no_rust_module_imports_itself_back(crate):
    graph = rust_graph(ROOT / crate)
    assert len(graph) > 1 or crate == "fmi-cosim/headers"
    assert circles(graph) == [], f"{crate}: import circles"


def test_no_python_module_imports_itself_back_or_the_tests():
    graph = python_graph("smc_cosim")
    assert len(graph) > 5
    assert circles(graph) == []
    assert [(module, sorted(imported)) for module, imported in graph.items()
            if any(not i.startswith("smc_cosim/") for i in imported)] == []


def test_the_checks_find_a_circle_where_there_is_one(tmp_path):
    """The readers see what they should: a planted circle in a crate, through a grouped use
    and an inline path, and one in a package."""
    source = tmp_path / "src"
    (source / "a").mkdir(parents=True)
    (source / "lib.rs").write_text("mod a;\nmod b;\npub use a::c::f;\n")
    (source / "a" / "mod.rs").write_text("mod c;\nuse crate::{b::thing, x};\n")
    (source / "a" / "c.rs").write_text("pub fn f() {}\n")
    (source / "b.rs").write_text(
        "// crate::a::c is only a comment\npub fn thing() { super::a::c::f() }\n"
        "#[cfg(test)]\nmod tests { use super::*; }\n"
    )
    graph = rust_graph(tmp_path)
    assert graph["crate"] == {"a::c"} and graph["a::c"] == set()
    assert graph["a"] == {"b", "crate"} and graph["b"] == {"a::c"}
    assert circles(graph) == []
    (source / "a" / "c.rs").write_text("use crate::b;\npub fn f() { b::thing() }\n")
    assert circles(rust_graph(tmp_path)) == [["a::c", "b"]]
    assert circles({"p/x.py": {"p/y.py"}, "p/y.py": {"p/z.py"}, "p/z.py": {"p/x.py"}}) == [
        ["p/x.py", "p/y.py", "p/z.py"]
    ]
