//! Link-time wiring of the native parts, so the binary runs with nothing exported:
//! - an rpath to the venv torch's lib folder and to libpython's folder;
//! - libtorch_cuda linked into the binary with --no-as-needed where torch has it, so that CUDA
//!   registers itself when the binary starts (the linker would otherwise drop it: no symbol is
//!   used);
//! - the venv path baked in as the default place to look at run time.
use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // A change of pins moves .venv to another cached venv: re-resolve the rpath then.
    println!("cargo:rerun-if-changed=tools/pins.sh");
    println!("cargo:rerun-if-env-changed=LIBTORCH");
    println!("cargo:rerun-if-env-changed=PYO3_PYTHON");

    let libtorch = std::env::var("LIBTORCH").unwrap_or_else(|_| {
        panic!("LIBTORCH is not set: run tools/setup (it makes .venv, which .cargo/config.toml points at)")
    });
    let libtorch = PathBuf::from(libtorch);
    // Resolve the .venv link: the rpath then names the pin-keyed cache, which stays valid
    // for every clone that shares it.
    let libtorch = std::fs::canonicalize(&libtorch)
        .unwrap_or_else(|_| panic!("no torch at {}: run tools/setup", libtorch.display()));
    let torch_lib = libtorch.join("lib");
    println!("cargo:rustc-link-arg=-Wl,-rpath,{}", torch_lib.display());
    // Only into the binary: the test binaries run on CPU, and loading libtorch_cuda costs each
    // of their processes about 0.15 s (nextest starts one per test).
    if torch_lib.join("libtorch_cuda.so").exists() {
        println!("cargo:rustc-link-arg-bins=-Wl,--no-as-needed");
        println!("cargo:rustc-link-arg-bins=-L{}", torch_lib.display());
        println!("cargo:rustc-link-arg-bins=-ltorch_cuda");
        println!("cargo:rustc-link-arg-bins=-Wl,--as-needed");
    }

    let python = std::env::var("PYO3_PYTHON").expect("PYO3_PYTHON is not set: run tools/setup");
    let libdir = python_query(
        Path::new(&python),
        "import sysconfig; print(sysconfig.get_config_var('LIBDIR'))",
    );
    println!("cargo:rustc-link-arg=-Wl,-rpath,{libdir}");

    // site-packages/torch -> the venv root.
    let venv = libtorch
        .ancestors()
        .nth(4)
        .map(Path::to_path_buf)
        .unwrap_or_else(|| panic!("unexpected torch location {}", libtorch.display()));
    println!("cargo:rustc-env=FLOWSIM_BUILD_VENV={}", venv.display());

    // The commit checked out, for `runtime::BUILD`: a resumed evaluation or collection refuses
    // another build's, whose native plans (or expert) may differ in the last bits. Rerun when
    // HEAD moves: its file, the branch's ref and the packed refs (only those that exist; a
    // missing one would rerun this script on every build).
    let commit = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_else(|| "unknown".to_owned());
    println!("cargo:rustc-env=FLOWSIM_BUILD_COMMIT={commit}");
    let mut watched = vec!["HEAD".to_owned(), "packed-refs".to_owned()];
    watched.extend(git(&["symbolic-ref", "-q", "HEAD"]));
    for name in watched {
        if let Some(path) =
            git(&["rev-parse", "--git-path", &name]).filter(|p| Path::new(p).exists())
        {
            println!("cargo:rerun-if-changed={path}");
        }
    }
}

/// `git ARGS`'s first line, where git runs and succeeds (a tarball has no repository).
fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    let line = String::from_utf8(out.stdout)
        .ok()?
        .lines()
        .next()?
        .trim()
        .to_owned();
    (out.status.success() && !line.is_empty()).then_some(line)
}

fn python_query(python: &Path, code: &str) -> String {
    let out = Command::new(python)
        .args(["-c", code])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}; run tools/setup", python.display()));
    assert!(
        out.status.success(),
        "{} failed: {}",
        python.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).trim().to_owned()
}
