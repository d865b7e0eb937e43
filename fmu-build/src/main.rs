//! fmu-build: builds the release cdylib once per platform and packages one `.fmu` per model and
//! standard: FMI 2.0 into `dist/` (`binaries/linux64`, `binaries/win64`), FMI 3.0 into
//! `dist/fmi3/` (`binaries/x86_64-linux`, `binaries/aarch64-linux`, `binaries/x86_64-windows`).
//!
//! The library is found from cargo's JSON artifact messages, not by guessing paths. The XML
//! is generated from the Rust variable tables and must equal the committed
//! `modelDescription/<id>.xml` and `modelDescription/fmi3/<id>.xml` (`--write-xml` updates them). Archives are reproducible: fixed
//! entry order, timestamps and permissions, so two builds of one commit are byte-identical.
use odin_fmu::fmi2::xml;
use odin_fmu::fmi3::xml as xml3;
use odin_fmu::fmu::ModelInfo;
use odin_fmu::models;
use std::fs;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

mod docs;
mod toolchain;
mod win64;

type Result<T> = std::result::Result<T, String>;

/// The workspace root (the parent of this crate).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

/// The glibc the portable binary is linked against (Rust's own minimum on x86_64 Linux).
const PORTABLE_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// The Rust target of the aarch64 Linux binary (FMI 3.0 only: FMI 2.0 has no platform for it).
const AARCH64_TARGET: &str = "aarch64-unknown-linux-gnu";

/// `cargo-zigbuild` on PATH or in the project's `.venv` (scripts/setup installs it from PyPI
/// with the `ziglang` toolchain it uses).
fn zigbuild(root: &Path) -> Option<PathBuf> {
    let venv = root.join(".venv/bin/cargo-zigbuild");
    if venv.exists() {
        return Some(venv);
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("cargo-zigbuild"))
        .find(|p| p.exists())
}

/// Builds the x86_64 Linux cdylib in release mode and returns its path: with `cargo zigbuild`
/// against glibc 2.17 (portable), or with the host toolchain when `native` (needs this
/// machine's glibc).
fn build_library(root: &Path, native: bool) -> Result<PathBuf> {
    let cmd = if native {
        let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
        c.arg("build");
        c
    } else {
        zigbuild_command(root, PORTABLE_TARGET).ok_or("cargo-zigbuild not found (run scripts/setup, or pass --native for a binary that needs this machine's glibc)")?
    };
    build_cdylib(root, cmd, ".so")
}

/// The `cargo zigbuild` command for `target` (`build_cdylib` adds the common arguments), or
/// `None` without cargo-zigbuild.
fn zigbuild_command(root: &Path, target: &str) -> Option<Command> {
    let mut c = Command::new(zigbuild(root)?);
    c.arg("zigbuild").args(["--target", target]);
    // cargo-zigbuild finds zig as `python3 -m ziglang`: the venv's python has it.
    if let Some(path) = std::env::var_os("PATH") {
        let mut dirs = vec![root.join(".venv/bin")];
        dirs.extend(std::env::split_paths(&path));
        c.env("PATH", std::env::join_paths(dirs).ok()?);
    }
    Some(c)
}

/// The aarch64 Linux library (FMI 3.0's `binaries/aarch64-linux`): the same cdylib, linked by
/// zig against glibc 2.17 like the x86_64 one; `Err(why)` when this machine cannot build it.
fn build_aarch64(root: &Path) -> Result<PathBuf> {
    toolchain::rust_target(AARCH64_TARGET)?;
    let target = format!("{AARCH64_TARGET}.2.17");
    let cmd = zigbuild_command(root, &target)
        .ok_or("cargo-zigbuild not found (scripts/setup installs it into .venv)")?;
    build_cdylib(root, cmd, ".so")
}

/// Runs a cargo build of the release cdylib and returns the artifact whose name ends in `ext`.
fn build_cdylib(root: &Path, mut cmd: Command, ext: &str) -> Result<PathBuf> {
    let mut child = cmd
        .current_dir(root)
        .args([
            "--release",
            "--locked",
            "--lib",
            "-p",
            "odin-fmu",
            // The shipped library without the in-process harness (src/harness).
            "--no-default-features",
            "--message-format=json-render-diagnostics",
        ])
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let mut found = None;
    let stdout = child.stdout.take().ok_or("no cargo output")?;
    for line in BufReader::new(stdout).lines().map_while(|l| l.ok()) {
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(&line) else {
            continue;
        };
        if msg["reason"] != "compiler-artifact" || msg["target"]["name"] != "odin_fmu" {
            continue;
        }
        let files = msg["filenames"].as_array().cloned().unwrap_or_default();
        if let Some(so) = files
            .iter()
            .filter_map(|f| f.as_str())
            .find(|f| f.ends_with(ext))
        {
            found = Some(PathBuf::from(so));
        }
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if !status.success() {
        return Err(format!("cargo build failed: {status}"));
    }
    found.ok_or_else(|| "cargo reported no cdylib for odin_fmu".into())
}

/// Checks (or with `write`, updates) a committed model description against the generated one.
fn check_xml(path: &Path, generated: String, write: bool) -> Result<String> {
    let committed = fs::read_to_string(path).unwrap_or_default();
    if committed != generated {
        if !write {
            return Err(format!(
                "{} differs from the XML generated from the Rust variable table; run `cargo run -p fmu-build -- --write-xml` and commit it",
                path.display()
            ));
        }
        if let Some(dir) = path.parent() {
            fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        fs::write(path, &generated).map_err(|e| format!("{}: {e}", path.display()))?;
        eprintln!("fmu-build: wrote {}", path.display());
    }
    Ok(generated)
}

/// One platform's library: `binaries/<platform>/<id>.<ext>` in each archive.
struct Binary {
    platform: &'static str,
    ext: &'static str,
    bytes: Vec<u8>,
}

/// Writes `<out>/<id>.fmu`.
fn package(
    out: &Path,
    info: &ModelInfo,
    model_description: &str,
    binaries: &[Binary],
    fmi3: bool,
) -> Result<PathBuf> {
    use zip::write::SimpleFileOptions;
    let path = out.join(format!("{}.fmu", info.identifier));
    let mut buffer = std::io::Cursor::new(Vec::new());
    {
        let mut zip = zip::ZipWriter::new(&mut buffer);
        let options = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .compression_level(Some(6))
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(0o644);
        let mut entries: Vec<(String, Vec<u8>)> = vec![(
            "modelDescription.xml".into(),
            model_description.as_bytes().to_vec(),
        )];
        for b in binaries {
            entries.push((
                format!("binaries/{}/{}.{}", b.platform, info.identifier, b.ext),
                b.bytes.clone(),
            ));
        }
        entries.push((
            "documentation/index.html".into(),
            docs::index_html(info, fmi3).into_bytes(),
        ));
        for (name, data) in entries {
            zip.start_file(name.as_str(), options)
                .map_err(|e| e.to_string())?;
            zip.write_all(&data).map_err(|e| e.to_string())?;
        }
        zip.finish().map_err(|e| e.to_string())?;
    }
    fs::write(&path, buffer.into_inner()).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Which standards to package (`--fmi 2`, `--fmi 3`, both by default).
fn standards(args: &[String]) -> Result<(bool, bool)> {
    match args
        .iter()
        .position(|a| a == "--fmi")
        .map(|i| args.get(i + 1))
    {
        None => Ok((true, true)),
        Some(Some(v)) if v == "2" => Ok((true, false)),
        Some(Some(v)) if v == "3" => Ok((false, true)),
        Some(v) => Err(format!("--fmi takes 2 or 3, not {v:?}")),
    }
}

fn run() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let write_xml = args.iter().any(|a| a == "--write-xml");
    // `--root DIR`: another checkout of this workspace (the reproducibility test builds a clone
    // with this binary instead of building fmu-build there too).
    let root = args
        .iter()
        .position(|a| a == "--root")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(root);
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("dist"));
    if args.iter().any(|a| a == "--help" || a == "-h") {
        println!(
            "usage: fmu-build [--fmi 2|3] [--root DIR] [--out DIR] [--write-xml] [--native] [--host-only]"
        );
        println!(
            "  --fmi 2   only DIR/<id>.fmu (FMI 2.0); --fmi 3: only DIR/fmi3/<id>.fmu; default both"
        );
        println!(
            "  --native  link with the host toolchain (the binary then needs this machine's glibc)"
        );
        println!(
            "  --root DIR  build the checkout DIR (default: the one fmu-build was built from)"
        );
        println!(
            "  --host-only  the x86_64 Linux binary only (no win64 / aarch64-linux cross build)"
        );
        println!(
            "win64 / x86_64-windows when the Rust target {} and its mingw-w64 linker are installed;",
            win64::TARGET
        );
        println!("aarch64-linux (FMI 3.0) when the Rust target {AARCH64_TARGET} is installed");
        return Ok(());
    }
    let (fmi2, fmi3) = standards(&args)?;
    let native = args.iter().any(|a| a == "--native");
    let md = root.join("modelDescription");
    let xmls2 = models()
        .iter()
        .map(|m| {
            check_xml(
                &md.join(format!("{}.xml", m.identifier)),
                xml::model_description(m),
                write_xml,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let xmls3 = models()
        .iter()
        .map(|m| {
            check_xml(
                &md.join("fmi3").join(format!("{}.xml", m.identifier)),
                xml3::model_description(m),
                write_xml,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let read = |p: &Path| fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    // One library serves both models and both standards (src/lib.rs): each platform is built once.
    let linux = read(&build_library(&root, native)?)?;
    // Every platform whose toolchain is here; the others are named in one line at the end.
    let mut left_out: Vec<String> = Vec::new();
    let host_only = args.iter().any(|a| a == "--host-only");
    let windows = match win64::available() {
        _ if host_only => {
            left_out.push("win64/x86_64-windows".into());
            None
        }
        Ok(()) => Some(read(&build_cdylib(&root, win64::command(), ".dll")?)?),
        Err(why) => {
            left_out.push(format!("win64/x86_64-windows ({why})"));
            None
        }
    };
    let aarch64 = if fmi3 && host_only {
        left_out.push("aarch64-linux".into());
        None
    } else if fmi3 {
        match build_aarch64(&root) {
            Ok(so) => Some(read(&so)?),
            Err(why) => {
                left_out.push(format!("aarch64-linux ({why})"));
                None
            }
        }
    } else {
        None
    };
    let binary = |platform, ext, bytes: &Option<Vec<u8>>| {
        bytes.as_ref().map(|b| Binary {
            platform,
            ext,
            bytes: b.clone(),
        })
    };
    let linux = Some(linux);
    if fmi2 {
        let binaries: Vec<Binary> = [
            binary("linux64", "so", &linux),
            binary("win64", "dll", &windows),
        ]
        .into_iter()
        .flatten()
        .collect();
        fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        for (info, xml) in models().iter().zip(&xmls2) {
            println!(
                "fmu-build: {}",
                package(&out, info, xml, &binaries, false)?.display()
            );
        }
    }
    if fmi3 {
        let binaries: Vec<Binary> = [
            binary("aarch64-linux", "so", &aarch64),
            binary("x86_64-linux", "so", &linux),
            binary("x86_64-windows", "dll", &windows),
        ]
        .into_iter()
        .flatten()
        .collect();
        let out = out.join("fmi3");
        fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        for (info, xml) in models().iter().zip(&xmls3) {
            println!(
                "fmu-build: {}",
                package(&out, info, xml, &binaries, true)?.display()
            );
        }
    }
    if !left_out.is_empty() {
        eprintln!("{}", left_out_line(&left_out, host_only));
    }
    Ok(())
}

/// The one line that names the platforms left out, why, and the command that adds them.
fn left_out_line(left_out: &[String], host_only: bool) -> String {
    if host_only {
        return format!("fmu-build: left out {} (--host-only)", left_out.join(", "));
    }
    format!(
        "fmu-build: left out {}; `scripts/setup --all` adds their toolchains",
        left_out.join(", ")
    )
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-build: error: {e}");
        std::process::exit(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_left_out_platforms_are_one_line_with_the_command_that_adds_them() {
        let line = left_out_line(
            &[
                "win64/x86_64-windows (no Rust target x86_64-pc-windows-gnu)".into(),
                "aarch64-linux (no Rust target aarch64-unknown-linux-gnu)".into(),
            ],
            false,
        );
        assert_eq!(line.lines().count(), 1);
        assert!(line.contains("win64/x86_64-windows") && line.contains("aarch64-linux"));
        assert!(line.ends_with("`scripts/setup --all` adds their toolchains"));
        let line = left_out_line(&["aarch64-linux".into()], true);
        assert_eq!(line, "fmu-build: left out aarch64-linux (--host-only)");
    }
}
