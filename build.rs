//! Link flags for the FMU cdylib.
fn main() {
    // fmpy dlcloses the library in fmi2FreeInstance; keep it mapped so that no code or
    // thread-local destructor of ours can be called after the unmap (`docs/fmi.md`).
    println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    println!("cargo:rerun-if-changed=build.rs");
}
