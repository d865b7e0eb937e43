//! The win64 binary: the same cdylib for `x86_64-pc-windows-gnu`, linked by Debian's mingw-w64
//! GCC (the linker rustc's `-gnu` Windows target is made for), packaged as
//! `binaries/win64/<id>.dll`.
//!
//! Why not `cargo zigbuild` as for linux64: zig 0.17.1's linker (measured) ignores the `.def`
//! file rustc writes, so the DLL exported about 2,100 symbols instead of the `fmi2*` and `fmi3*`
//! functions, stamped the link time into the PE header, and linked the UCRT instead of
//! `msvcrt.dll`, which Rust's `-gnu` target expects. With mingw's ld and `--no-insert-timestamp`
//! (build.rs) the DLL exports exactly those functions and is byte-identical from build to build.
//!
//! When the Rust target or the mingw linker is missing, fmu-build packages without it and names
//! it in its one line of left-out platforms (the win64 tests then fail, naming what is missing).
use crate::toolchain;
use std::process::Command;

pub const TARGET: &str = "x86_64-pc-windows-gnu";

/// The linker cargo will use: its own setting if given, else rustc's default for the target.
fn linker() -> String {
    std::env::var("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER")
        .unwrap_or_else(|_| "x86_64-w64-mingw32-gcc".into())
}

/// `Err(why)` when this machine cannot build the win64 binary.
pub fn available() -> std::result::Result<(), String> {
    toolchain::rust_target(TARGET)?;
    let linker = linker();
    if !toolchain::on_path(&linker) {
        return Err(format!(
            "no mingw-w64 linker {linker}, Debian's gcc-mingw-w64-x86-64"
        ));
    }
    Ok(())
}

/// The cargo command that builds the DLL (fmu-build adds the common arguments).
pub fn command() -> Command {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut c = Command::new(cargo);
    c.args(["build", "--target", TARGET]);
    c
}
