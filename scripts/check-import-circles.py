#!/usr/bin/env python3
"""Fails if files of a crate import each other, directly or around a longer circle.

    scripts/check-import-circles.py [CRATE_SRC_DIR ...]
    scripts/check-import-circles.py --self-test

Without arguments it checks every crate of the workspace. A file's imports
are its `use` declarations and the paths in its code that name a module of
its own crate (`crate::`, `super::`, `self::`, a child module); each resolves to the file of the longest module path
that exists. Re-exports (`pub use`, `pub(crate) use`) are a module's public
face, not something it uses, so they are not edges; nor are `mod` lines, and
nor is a `use` inside a `#[cfg(test)] mod tests` block, which only tests
call. Standard library and other crates' paths are ignored.
"""

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CRATES = ["src", "crates/core/src", "crates/sweep/src", "crates/report/src", "rec-lambda-py/src"]

USE = re.compile(r"^\s*use\s+([^;]+);", re.M | re.S)
REEXPORT = re.compile(r"^\s*pub(?:\([^)]*\))?\s+use\s+[^;]+;", re.M | re.S)
# A path written out in code, such as `super::meta::run(...)` or `shipped::experiment(...)`.
PATH = re.compile(r"(?<![\w:])(\w+(?:::\w+)+)")
COMMENT = re.compile(r"//.*$", re.M)
TESTS = re.compile(r"^#\[cfg\(test\)\]\s*\n\s*mod\s+tests\s*\{", re.M)


def module_files(src: Path) -> dict:
    """Module path (a tuple of names) -> its file, for every .rs file under src."""
    files = {}
    for path in src.rglob("*.rs"):
        parts = list(path.relative_to(src).with_suffix("").parts)
        if parts[-1] == "mod" or (len(parts) == 1 and parts[0] in ("lib", "main")):
            parts = parts[:-1]
        files[tuple(parts)] = path
    return files


def expand(tree: str) -> list:
    """`a::{b, c::{d, e}}` -> [a::b, a::c::d, a::c::e] (each as a list of names)."""
    tree = re.sub(r"\s+", "", tree)
    brace = tree.find("{")
    if brace < 0:
        return [[p for p in re.sub(r"\bas\b.*$", "", tree).split("::") if p]]
    prefix = [p for p in tree[:brace].split("::") if p]
    inner, depth, items, start = tree[brace + 1 : tree.rfind("}")], 0, [], 0
    for i, ch in enumerate(inner):
        depth += ch == "{"
        depth -= ch == "}"
        if ch == "," and depth == 0:
            items.append(inner[start:i])
            start = i + 1
    items.append(inner[start:])
    return [prefix + rest for item in items if item for rest in expand(item)]


def imports(path: Path, module: tuple, files: dict) -> set:
    """The files of this crate that `path` (module `module`) imports."""
    text = path.read_text()
    tests = TESTS.search(text)
    if tests:
        text = text[: tests.start()]
    text = COMMENT.sub("", text)
    found = set()
    text = REEXPORT.sub("", text)
    trees = [names for match in USE.finditer(text) for names in expand(match.group(1))]
    trees.extend(m.group(1).split("::") for m in PATH.finditer(USE.sub("", text)))
    for names in trees:
        if names[0] == "crate":
            target, names = [], names[1:]
        elif names[0] in ("self", "super"):
            # In a file `a/b.rs` (module a::b), `self` is a::b and `super` is a.
            target = list(module)
            while names and names[0] in ("self", "super"):
                if names[0] == "super":
                    target = target[:-1]
                names = names[1:]
        elif tuple(module) + (names[0],) in files:
            # A child module, named from its parent.
            target = list(module)
        else:
            continue
        full = tuple(target + names)
        while full and full not in files:
            full = full[:-1]
        if files.get(full) and files[full] != path:
            found.add(files[full])
    return found


def circles(src: Path) -> list:
    files = module_files(src)
    graph = {path: imports(path, module, files) for module, path in files.items()}
    found, state = [], {}

    def visit(node, stack):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                found.append(stack[stack.index(nxt) :] + [nxt])
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    return found


def self_test() -> int:
    """The checker finds a circle where there is one, and only there."""
    import tempfile

    crate = {
        "lib.rs": "mod a;\nmod b;\nmod c;\npub use a::A;\n",
        # a and b import each other: one by `use`, one by a path in code.
        "a.rs": "use crate::b::B;\npub struct A;\n",
        "b.rs": "pub struct B;\nfn f() { super::a::A; }\n",
        # c uses a, and re-exports b: neither closes a circle.
        "c.rs": "use super::a::A;\npub use super::b::B;\n// use super::c;\n",
        "d/mod.rs": "mod e;\npub use e::E;\npub struct D;\n",
        # A child that uses its parent, which only re-exports it: no circle.
        "d/e.rs": "use super::D;\npub struct E;\n",
    }
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp)
        for name, text in crate.items():
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            (src / name).write_text(text)
        found = [[p.relative_to(src).as_posix() for p in circle] for circle in circles(src)]
    if found != [["a.rs", "b.rs", "a.rs"]]:
        print(f"self-test failed: found {found}", file=sys.stderr)
        return 1
    print("self-test passed: one circle found, where there is one")
    return 0


def main() -> int:
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    dirs = [Path(d) for d in sys.argv[1:]] or [ROOT / c for c in CRATES]
    failed = False
    for src in dirs:
        for circle in circles(src):
            failed = True
            shown = [p.relative_to(ROOT) if p.is_relative_to(ROOT) else p for p in circle]
            print("import circle: " + " -> ".join(map(str, shown)), file=sys.stderr)
    if not failed:
        print(f"no import circles in {len(dirs)} crates")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
