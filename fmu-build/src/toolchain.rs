//! What a cross build needs from this machine: the Rust target's standard library and a
//! program on PATH. fmu-build asks before it builds, so that a missing piece is named plainly.
use std::path::{Path, PathBuf};
use std::process::Command;

/// Whether `program` (a name on PATH, or a path) exists.
pub fn on_path(program: &str) -> bool {
    let p = Path::new(program);
    if p.components().count() > 1 {
        return p.is_file();
    }
    std::env::var_os("PATH")
        .map(|path| std::env::split_paths(&path).any(|d| d.join(program).is_file()))
        .unwrap_or(false)
}

/// `Err(why)` when the Rust target `target` is not installed.
pub fn rust_target(target: &str) -> Result<(), String> {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let sysroot = Command::new(&rustc)
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    let installed = sysroot
        .map(|s| s.join("lib/rustlib").join(target).join("lib").is_dir())
        .unwrap_or(false);
    if installed {
        Ok(())
    } else {
        Err(format!("no Rust target {target}"))
    }
}
