#!/usr/bin/env python3
"""Every path and Rust module that README.md and docs/*.md name must exist.

    python3 scripts/check_doc_paths.py [FILE.md ...]      (default: README.md docs/*.md)

Run by `make test` (scripts/test.sh) and `make lint`. What it checks, in `code spans` and in
Markdown links `[text](target)` of each file:

- a path that starts with a top-level entry of the repository (`crates/`, `src/`, `prolog/`,
  `tests/`, `docs/`, `scripts/`, `bench/`, `fuzz/`, `owl/`, `examples/`, `.ci/`, `Makefile`,
  `Cargo.toml`, ...) or with `../shared/`: the file or directory exists. `*` and `<name>` are
  wildcards (`crates/*/tests`, `fuzz/corpus/<target>/`); a trailing `:LINE` is dropped;
- a Rust path `crate::module::Item` whose first segment names one of the workspace's crates
  (`howmodels`, `howmodels_core`, `howmodels-kb`, ... or the short `core::`, `io::`, `kb::`,
  `sparql::`, `synth::`, `plot::`, `cli::` that the docs use for the crates): each module
  segment is a file `name.rs` or `name/mod.rs` under that crate's `src/`, and the last segment
  is a module, or an item that the module defines (`fn`, `struct`, `enum`, `const`, `static`,
  `type`, `trait`, `mod`, `macro_rules!`) or re-exports (`pub use`).

Paths that the project writes (`out/...`, `$HOME/...`, `/tmp/...`) start with none of these and
are not checked. Prints each missing path with its file and line; exits 1 when one is missing.
"""
import glob
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared"))

TOP = sorted(e for e in os.listdir(ROOT) if not e.startswith(".") and e not in ("target", "out"))
TOP.append(".ci")

# What the project's commands write inside the repository (not committed, so not checked).
GENERATED = ("fuzz/artifacts",)

# crate name (as written in docs) -> its src directory
CRATES = {"howmodels": "src"}
for d in sorted(glob.glob(os.path.join(ROOT, "crates", "*", "Cargo.toml"))):
    short = os.path.basename(os.path.dirname(d))
    src = os.path.join("crates", short, "src")
    CRATES["howmodels_" + short] = src
    CRATES["howmodels-" + short] = src
    CRATES[short] = src

SPAN = re.compile(r"`([^`\n]+)`")
LINK = re.compile(r"\]\(([^)\s]+)\)")
PATHLIKE = re.compile(r"[A-Za-z0-9_.*<>{}/$-]+")
RUSTPATH = re.compile(r"\b([a-z_][a-z0-9_-]*)((?:::[A-Za-z_][A-Za-z0-9_]*)+)")
ITEM = r"(?:pub(?:\([a-z]+\))?\s+)?(?:unsafe\s+)?(?:async\s+)?(?:const\s+)?(?:fn|struct|enum|const|static|type|trait|mod|union)\s+{name}\b"



def candidates(text):
    """(token, is_link) of a line: the words of its code spans, and its link targets."""
    for m in SPAN.finditer(text):
        span = m.group(1)
        for tok in re.split(r"[\s,;()=\"']+", span):
            yield tok, False
    for m in LINK.finditer(text):
        yield m.group(1), True


def is_repo_path(tok):
    if tok.startswith("../shared/") or tok == "../shared":
        return True
    first = tok.split("/", 1)[0]
    if "/" not in tok:
        return tok in TOP and os.path.isfile(os.path.join(ROOT, tok))
    return first in TOP


def path_exists(tok, md_dir):
    if tok.rstrip("/").startswith(GENERATED):
        return True
    tok = re.sub(r":\d+(-\d+)?$", "", tok)
    tok = tok.split("#", 1)[0]
    if not tok:
        return True
    pattern = re.sub(r"<[^>]*>", "*", tok)
    pattern = re.sub(r"\{[^}]*\}", "*", pattern)
    for base in (ROOT, md_dir):
        full = os.path.normpath(os.path.join(base, pattern))
        if glob.glob(full) or os.path.exists(full):
            return True
    return False


def module_file(src, segs):
    """The file of module `segs` under `src`, or None."""
    if not segs:
        for f in ("lib.rs", "main.rs"):
            if os.path.isfile(os.path.join(ROOT, src, f)):
                return os.path.join(src, f)
        return None
    base = os.path.join(src, *segs)
    for f in (base + ".rs", os.path.join(base, "mod.rs")):
        if os.path.isfile(os.path.join(ROOT, f)):
            return f
    return None


def defines(path, name):
    text = open(os.path.join(ROOT, path), encoding="utf-8").read()
    if re.search(ITEM.format(name=re.escape(name)), text):
        return True
    if re.search(r"macro_rules!\s*" + re.escape(name) + r"\b", text):
        return True
    # re-exports: `pub use a::b::Name;`, `pub use a::{B, Name}`, `pub use x as Name`
    for m in re.finditer(r"pub(?:\([a-z]+\))?\s+use\s+([^;]+);", text, re.S):
        body = m.group(1)
        if re.search(r"(?:^|[\s{,:])" + re.escape(name) + r"\s*(?:[,}]|$)", body) or re.search(
            r"\bas\s+" + re.escape(name) + r"\b", body
        ):
            return True
        if body.strip().endswith("::*"):
            return True  # a glob re-export: not followed
    return False


def rust_path_ok(crate, rest):
    src = CRATES[crate]
    segs = rest.strip(":").split("::")
    mods = []
    for i, seg in enumerate(segs):
        if module_file(src, mods + [seg]) is not None:
            mods.append(seg)
            continue
        here = module_file(src, mods)
        if here is None:
            return False
        # an item of the current module; what follows it (Type::method, Enum::Variant) is not
        # followed further
        return defines(here, seg)
    return True


def check(md):
    missing = []
    md_dir = os.path.dirname(os.path.abspath(md))
    lines = open(md, encoding="utf-8").read().split("\n")
    in_fence = False
    for no, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            in_fence = not in_fence
            continue
        if in_fence:
            continue
        for tok, is_link in candidates(line):
            if is_link:
                # a link is relative to the page that holds it
                if "://" in tok or tok.startswith(("#", "mailto:")):
                    continue
                target = os.path.join(md_dir, tok.split("#", 1)[0])
                if not os.path.exists(target):
                    missing.append((no, tok, "no such file or directory"))
                continue
            tok = tok.strip(".:")
            if not tok or "://" in tok:
                continue
            m = RUSTPATH.fullmatch(tok) or (RUSTPATH.match(tok) if "::" in tok else None)
            if m and m.group(1) in CRATES:
                if not rust_path_ok(m.group(1), m.group(2)):
                    missing.append((no, tok, "no such module or item"))
                continue
            if PATHLIKE.fullmatch(tok) and is_repo_path(tok) and not path_exists(tok, md_dir):
                missing.append((no, tok, "no such file or directory"))
    return missing


def self_test():
    """The checker finds what is missing and passes what exists (run before the docs)."""
    import tempfile

    text = (
        "`crates/core/src/metric.rs` `crates/*/tests` `fuzz/corpus/<target>/` [l](setup.md)\n"
        "`howmodels_core::ClusterModel` `howmodels_core::cluster::ClusterModel` `core::metric`\n"
        "```\n`crates/not/in/a/fence.rs`\n```\n"
        "`crates/core/src/no_such.rs` `howmodels::kb` `howmodels_core::NoSuchItem` [x](none.md)\n"
    )
    with tempfile.NamedTemporaryFile("w", suffix=".md", dir=os.path.join(ROOT, "docs"), delete=False) as f:
        f.write(text)
    try:
        found = sorted(tok for _, tok, _ in check(f.name))
    finally:
        os.unlink(f.name)
    want = sorted(["crates/core/src/no_such.rs", "howmodels::kb", "howmodels_core::NoSuchItem", "none.md"])
    if found != want:
        print(f"check_doc_paths: self-test failed: found {found}, expected {want}")
        return False
    return True


def main(argv):
    if not self_test():
        return 1
    files = argv or [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    bad = 0
    checked = 0
    for md in files:
        checked += 1
        for no, tok, why in check(md):
            print(f"{os.path.relpath(md, ROOT)}:{no}: `{tok}`: {why}")
            bad += 1
    if bad:
        print(f"check_doc_paths: {bad} missing in {checked} files")
        return 1
    print(f"check_doc_paths: every path and module named in {checked} files exists")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
