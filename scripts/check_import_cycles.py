#!/usr/bin/env python3
"""No import circle between the files of a crate: the layers of the knowledge base and of the
Prolog layer point one way.

    python3 scripts/check_import_cycles.py [SRC_DIR ...]     (default: crates/kb/src src)

Run by `make lint` and `make test` (scripts/test.sh), after a self-test that proves it finds
circles. Each SRC_DIR is a crate's `src/` (`lib.rs` its root). A file is a module: `lib.rs` is
`crate`, `a.rs` and `a/mod.rs` are `crate::a`, `a/b.rs` is `crate::a::b`. File A depends on file
B when A

- declares B (`mod b;`): a parent module depends on its children;
- names B in a `use` line (`use crate::a::b::Item;`, `use super::{b, c::D};`, `pub use ...`);
- or names it in a path in its code (`crate::a::b::f()`, `super::b::C`), comments and strings
  left out.

A path names the deepest module of it that is a file (`crate::names::Names` -> `names.rs`,
`crate::Result` -> `lib.rs`). `super` and `self` are read where they stand: in an inline module
(`mod tests { use super::*; }`) `super` is the file itself, which is no dependency. A circle is a
set of two or more files each reachable from the others (a strongly connected component of the
graph); each is printed with the lines that close it. Exit status 1 when there is one.

So a child module never names its parent (a layer's `mod.rs` or the crate's `lib.rs`, which only
declare and re-export): shared types live in a file of their own below both.
"""
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
DEFAULT_DIRS = ["crates/kb/src", "src"]

IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
PATH = re.compile(r"(?<![A-Za-z0-9_:])((?:crate|super|self)(?:\s*::\s*" + IDENT + r")+)")
MOD_DECL = re.compile(r"^\s*(?:pub(?:\s*\([^)]*\))?\s+)?mod\s+(" + IDENT + r")\s*;")
USE = re.compile(r"(?:^|[\s;{}])(?:pub(?:\s*\([^)]*\))?\s+)?use\s+([^;]*);", re.S)


def strip(text):
    """The code without comments, string and char literals (each kept as blanks, so that line
    numbers and offsets stay)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "r" and re.match(r'r#*"', text[i:]) and (i == 0 or not re.match(r"[A-Za-z0-9_]", text[i - 1])):
            hashes = re.match(r"r(#*)\"", text[i:]).group(1)
            end = text.find('"' + hashes, i + 2 + len(hashes))
            j = n if end < 0 else end + 1 + len(hashes)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "'" and re.match(r"'(\\.|[^\\'])'", text[i:]):
            j = i + len(re.match(r"'(\\.[^']*|[^\\'])'", text[i:]).group(0))
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def expand_use(tree):
    """The paths of a use tree: `a::{b, c::{d, e}}` -> `a::b`, `a::c::d`, `a::c::e` (`as`
    renames and a trailing `self` dropped)."""
    tree = re.sub(r"\s+as\s+" + IDENT, "", tree)
    tree = re.sub(r"\s+", "", tree)

    def parse(s, i):
        prefix = ""
        while i < len(s) and s[i] not in "{},":
            prefix += s[i]
            i += 1
        if i < len(s) and s[i] == "{":
            i += 1
            paths = []
            while i < len(s) and s[i] != "}":
                sub, i = parse(s, i)
                paths.extend(prefix + p for p in sub)
                if i < len(s) and s[i] == ",":
                    i += 1
            return paths, i + 1
        return [prefix], i

    return [re.sub(r"::self$", "", p.rstrip(":")) for p in parse(tree, 0)[0]]


def modules(src):
    """module path (tuple) -> file (relative to src) for every .rs file of the crate."""
    mods = {}
    for dirpath, _, files in os.walk(src):
        for f in files:
            if not f.endswith(".rs"):
                continue
            rel = os.path.relpath(os.path.join(dirpath, f), src)
            parts = rel[:-3].split(os.sep)
            if parts[-1] in ("lib", "main", "mod"):
                parts = parts[:-1]
            if parts and parts[0] == "bin":
                continue
            mods[tuple(parts)] = rel
    return mods


def inline_modules(code):
    """(start, end, names) of each inline `mod x { ... }` block of a file's code, `names` the
    inline modules it is nested in, outermost first."""
    blocks, stack, names = [], [], []
    for m in re.finditer(r"[{}]|(?:^|[\s;}])(?:pub(?:\s*\([^)]*\))?\s+)?mod\s+(" + IDENT + r")\s*\{", code):
        if m.group(1):
            names.append(m.group(1))
            stack.append(("mod", m.end()))
        elif m.group(0) == "{":
            stack.append((None, m.end()))
        elif stack:
            kind, start = stack.pop()
            if kind == "mod":
                blocks.append((start, m.start(), tuple(names)))
                names.pop()
    return blocks


def resolve(path, here, mods):
    """The file a path names (or None), from module `here`."""
    segs = [s for s in re.split(r"\s*::\s*", path) if s]
    if not segs:
        return None
    cur = list(here)
    if segs[0] == "crate":
        cur, segs = [], segs[1:]
    elif segs[0] in ("super", "self"):
        while segs and segs[0] in ("super", "self"):
            if segs[0] == "super":
                if not cur:
                    return None
                cur = cur[:-1]
            segs = segs[1:]
    else:
        return None
    # the deepest prefix that is a file (the rest names an item or an inline module)
    best = tuple(cur)
    while best not in mods and best:
        best = best[:-1]
    for s in segs:
        cur = cur + [s]
        if tuple(cur) in mods:
            best = tuple(cur)
    return mods.get(best)


def edges(src):
    """(from file, to file, line, text) of every dependency between files of the crate."""
    mods = modules(src)
    out = []
    for mpath, rel in sorted(mods.items(), key=lambda kv: kv[1]):
        with open(os.path.join(src, rel), encoding="utf-8") as fh:
            text = fh.read()
        code = strip(text)
        blocks = inline_modules(code)

        def module_at(pos):
            inner = ()
            for start, end, names in blocks:
                if start <= pos < end and len(names) > len(inner):
                    inner = names
            return tuple(mpath) + inner

        def line_of(pos):
            return code.count("\n", 0, pos) + 1

        used = []
        for m in USE.finditer(code):
            used.append((m.start(1), m.end(1)))
            for p in expand_use(m.group(1)):
                target = resolve(p, module_at(m.start(1)), mods)
                if target and target != rel:
                    out.append((rel, target, line_of(m.start(1)), "use " + p))
        for ln, line in enumerate(code.split("\n"), 1):
            d = MOD_DECL.match(line)
            if d:
                child = tuple(mpath) + (d.group(1),)
                if child in mods:
                    out.append((rel, mods[child], ln, "mod " + d.group(1)))
        for m in PATH.finditer(code):
            if any(a <= m.start() < b for a, b in used):
                continue
            target = resolve(m.group(1), module_at(m.start()), mods)
            if target and target != rel:
                out.append((rel, target, line_of(m.start()), re.sub(r"\s+", "", m.group(1))))
    return out


def circles(es):
    """Strongly connected components of two or more files (Tarjan)."""
    graph = {}
    for a, b, _, _ in es:
        graph.setdefault(a, set()).add(b)
        graph.setdefault(b, set())
    index, low, on, stack, comps = {}, {}, set(), [], []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                comps.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return comps


def check(src, label=None):
    """Prints each circle of the crate at `src`; the number of circles."""
    es = edges(src)
    comps = circles(es)
    for comp in comps:
        print(f"check_import_cycles: a circle between {len(comp)} files of {label or src}: {', '.join(comp)}")
        members = set(comp)
        seen = set()
        for a, b, ln, what in es:
            if a in members and b in members and (a, b) not in seen:
                seen.add((a, b))
                print(f"  {os.path.join(label or src, a)}:{ln}: {what}  ({a} -> {b})")
    return len(comps)


def self_test():
    """The checker finds the circles it should and passes a layered crate."""
    import tempfile

    def crate(files):
        d = tempfile.mkdtemp(prefix="cycles-")
        for rel, text in files.items():
            p = os.path.join(d, rel)
            os.makedirs(os.path.dirname(p), exist_ok=True)
            with open(p, "w", encoding="utf-8") as f:
                f.write(text)
        return d

    cases = [
        (
            "layered",
            {
                "lib.rs": "pub mod a;\npub mod store;\npub use store::Kb;\n",
                "a.rs": "use crate::store::{self, backend::Backend};\n/// see crate::lib and super::store\n"
                "fn f() { let s = \"crate::store::x\"; }\n#[cfg(test)]\nmod tests { use super::*; use crate::a::f; }\n",
                "store/mod.rs": "mod backend;\nmod mem;\npub use backend::Backend;\npub struct Kb(mem::Mem);\n",
                "store/backend.rs": "pub trait Backend {}\n",
                "store/mem.rs": "use super::backend::Backend;\npub struct Mem;\nimpl Backend for Mem {}\n",
            },
            [],
        ),
        (
            "use_circle",
            {
                "lib.rs": "mod a;\nmod b;\n",
                "a.rs": "use super::{b::{B, C}, b};\n",
                "b.rs": "pub(crate) use crate::a as other;\n",
            },
            [["a.rs", "b.rs"]],
        ),
        (
            "path_circle",
            {
                "lib.rs": "mod a;\nmod b;\nmod c;\n",
                "a.rs": "fn f() { crate::b::g() }\n",
                "b.rs": "fn g() { super::c::h() }\n",
                "c.rs": "fn h() { let _ = crate :: a :: f; }\n",
            },
            [["a.rs", "b.rs", "c.rs"]],
        ),
        (
            "child_names_parent",
            {
                "lib.rs": "mod store;\n",
                "store/mod.rs": "mod mem;\npub struct Changes;\n",
                "store/mem.rs": "use super::Changes;\n",
            },
            [["store/mem.rs", "store/mod.rs"]],
        ),
        (
            "root_reexport",
            {
                "lib.rs": "mod names;\npub use error::Result;\nmod error;\n",
                "error.rs": "pub type Result = ();\n",
                "names.rs": "fn f() -> crate::Result {}\n",
            },
            [["lib.rs", "names.rs"]],
        ),
    ]
    ok = True
    for name, files, want in cases:
        d = crate(files)
        try:
            got = circles(edges(d))
        finally:
            import shutil

            shutil.rmtree(d)
        if got != want:
            print(f"check_import_cycles: self-test {name} failed: found {got}, expected {want}")
            ok = False
    return ok


def main(argv):
    if not self_test():
        return 1
    dirs = argv or DEFAULT_DIRS
    n = 0
    for d in dirs:
        src = d if os.path.isabs(d) else os.path.join(ROOT, d)
        if not os.path.isdir(src):
            print(f"check_import_cycles: no such directory: {d}")
            return 1
        n += check(src, d)
    if n:
        print(f"check_import_cycles: {n} circle(s): move what the files share into a file below them")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
