//! Link flags for the FMU cdylib, per target OS (cargo gives build scripts the target's, not
//! the host's, in `CARGO_CFG_TARGET_OS`).
fn main() {
    match std::env::var("CARGO_CFG_TARGET_OS").as_deref() {
        Ok("linux") => {
            // fmpy dlcloses the library in fmi2FreeInstance; keep it mapped so that no code or
            // thread-local destructor of ours can be called after the unmap (`docs/fmi.md`).
            // ELF only: the PE linkers (mingw's ld, lld) reject `-z`.
            println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
        }
        Ok("windows") => {
            // GNU ld writes the link time into the PE header by default: without this two
            // builds of one commit would give different DLLs and so different .fmu files.
            println!("cargo:rustc-cdylib-link-arg=-Wl,--no-insert-timestamp");
        }
        _ => {}
    }
    println!("cargo:rerun-if-changed=build.rs");
}
