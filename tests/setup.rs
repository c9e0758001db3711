//! `scripts/setup.sh`: it checks what the build really needs (issue: a machine image whose only
//! libclang-named library is libclang-cpp passed the old check and failed the build), installs
//! only in install mode, and the pack build (`make setup` with PACKSODIR) never runs apt-get.
//!
//! The system is never touched: a fake `apt-get` and `sudo` first on the PATH record their
//! calls, and LIBCLANG_PATH points clang-sys's search (and the script's) at a directory
//! holding only libclang-cpp.

use std::os::unix::fs::PermissionsExt;
use std::path::PathBuf;
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

struct Fake {
    dir: tempfile::TempDir,
}

impl Fake {
    /// A bin directory with recording `apt-get` and `sudo`, and a libclang directory holding
    /// only a link to the C++ library libclang-cpp (or, if the machine has none, an empty file
    /// of that name).
    fn new() -> Fake {
        let dir = tempfile::tempdir().unwrap();
        let bin = dir.path().join("bin");
        std::fs::create_dir(&bin).unwrap();
        for tool in ["apt-get", "sudo"] {
            let p = bin.join(tool);
            let log = dir.path().join("calls.log");
            std::fs::write(&p, format!("#!/bin/sh\necho \"{tool} $*\" >> '{}'\n", log.display())).unwrap();
            std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
        }
        let lib = dir.path().join("libclang");
        std::fs::create_dir(&lib).unwrap();
        let cpp = glob_first("/usr/lib/llvm-14/lib", "libclang-cpp.so");
        match cpp {
            Some(c) => std::os::unix::fs::symlink(c, lib.join("libclang-cpp.so.14")).unwrap(),
            None => std::fs::write(lib.join("libclang-cpp.so.14"), b"clang_createIndex").unwrap(),
        }
        Fake { dir }
    }

    fn run(&self, args: &[&str]) -> Output {
        let path = format!("{}:{}", self.dir.path().join("bin").display(), std::env::var("PATH").unwrap());
        Command::new(args[0])
            .args(&args[1..])
            .current_dir(root())
            .env("PATH", path)
            .env("LIBCLANG_PATH", self.dir.path().join("libclang"))
            .output()
            .unwrap()
    }

    fn calls(&self) -> String {
        std::fs::read_to_string(self.dir.path().join("calls.log")).unwrap_or_default()
    }
}

fn glob_first(dir: &str, prefix: &str) -> Option<PathBuf> {
    std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .map(|e| e.path())
        .find(|p| p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with(prefix)))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn libclang_cpp_alone_is_not_libclang_and_check_mode_installs_nothing() {
    let f = Fake::new();
    let o = f.run(&["bash", "scripts/setup.sh", "--check"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "setup.sh --check must fail without libclang: {err}");
    assert!(err.contains("no libclang shared library that clang-sys accepts"), "{err}");
    assert!(err.contains("libclang1-"), "the message names the package to install: {err}");
    assert!(err.contains("install them first"), "{err}");
    assert_eq!(f.calls(), "", "--check ran apt-get or sudo");
}

#[test]
fn the_pack_build_stops_with_a_message_and_never_runs_apt_get() {
    let f = Fake::new();
    let packso = f.dir.path().join("packso");
    let o = f.run(&["make", "-s", "setup", &format!("PACKSODIR={}", packso.display())]);
    let err = stderr(&o);
    assert!(!o.status.success(), "make setup in a pack build must fail without libclang: {err}");
    assert!(err.contains("libclang1-") && err.contains("install them first"), "{err}");
    assert_eq!(f.calls(), "", "the pack build ran apt-get or sudo");
}

#[test]
fn install_mode_installs_the_missing_package_and_rechecks() {
    let f = Fake::new();
    let o = f.run(&["bash", "scripts/setup.sh"]);
    let err = stderr(&o);
    let calls = f.calls();
    // Waiting for dpkg's lock rather than failing when another install holds it.
    assert!(
        calls.contains("apt-get -o DPkg::Lock::Timeout=600 install -y -qq libclang1-"),
        "apt-get was not asked for libclang (waiting for dpkg's lock): {calls}\n{err}"
    );
    // The fake installed nothing, so the re-check must still fail, and say so.
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("still missing after the install"), "{err}");
}

#[test]
fn this_machine_has_what_the_build_needs() {
    // The build that runs these tests needed all of it; the check must agree.
    let o = Command::new("bash").args(["scripts/setup.sh", "--check"]).current_dir(root()).output().unwrap();
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("setup: ok: SWI-Prolog"), "{err}");
    assert!(!err.contains("libclang-cpp"), "the C++ library was taken for libclang: {err}");
}
