//! fmu-build: builds the release cdylib once and packages one `.fmu` per model into `dist/`.
//!
//! The library is found from cargo's JSON artifact messages, not by guessing paths. The XML
//! is generated from the Rust variable tables and must equal the committed
//! `modelDescription/<id>.xml` (`--write-xml` updates them). Archives are reproducible: fixed
//! entry order, timestamps and permissions, so two builds of one commit are byte-identical.
use odin_fmu::fmi::{ModelInfo, xml};
use odin_fmu::models;
use std::fs;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

mod docs;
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

/// Builds the cdylib in release mode and returns its path: with `cargo zigbuild` against
/// glibc 2.17 (portable), or with the host toolchain when `native` (needs this machine's glibc).
fn build_library(root: &Path, native: bool) -> Result<PathBuf> {
    build_cdylib(root, linux_command(root, native)?, ".so")
}

/// The cargo command for the linux64 library (`build_cdylib` adds the common arguments).
fn linux_command(root: &Path, native: bool) -> Result<Command> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let cmd = if native {
        let mut c = Command::new(cargo);
        c.arg("build");
        c
    } else {
        let zb = zigbuild(root).ok_or("cargo-zigbuild not found (run scripts/setup, or pass --native for a binary that needs this machine's glibc)")?;
        let mut c = Command::new(zb);
        c.arg("zigbuild").args(["--target", PORTABLE_TARGET]);
        // cargo-zigbuild finds zig as `python3 -m ziglang`: the venv's python has it.
        if let Some(path) = std::env::var_os("PATH") {
            let mut dirs = vec![root.join(".venv/bin")];
            dirs.extend(std::env::split_paths(&path));
            c.env(
                "PATH",
                std::env::join_paths(dirs).map_err(|e| e.to_string())?,
            );
        }
        c
    };
    Ok(cmd)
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

/// Checks (or with `write`, updates) `modelDescription/<id>.xml` against the generated XML.
fn check_xml(root: &Path, info: &ModelInfo, write: bool) -> Result<String> {
    let generated = xml::model_description(info);
    let path = root
        .join("modelDescription")
        .join(format!("{}.xml", info.identifier));
    let committed = fs::read_to_string(&path).unwrap_or_default();
    if committed != generated {
        if !write {
            return Err(format!(
                "{} differs from the XML generated from the Rust variable table; run `cargo run -p fmu-build --release -- --write-xml` and commit it",
                path.display()
            ));
        }
        fs::write(&path, &generated).map_err(|e| format!("{}: {e}", path.display()))?;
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
            docs::index_html(info).into_bytes(),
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

fn run() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let write_xml = args.iter().any(|a| a == "--write-xml");
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("dist"));
    if args.iter().any(|a| a == "--help" || a == "-h") {
        println!("usage: fmu-build [--out DIR] [--write-xml] [--native]");
        println!(
            "  --native  link with the host toolchain (the binary then needs this machine's glibc)"
        );
        println!(
            "binaries/win64 too when the Rust target {} and its mingw-w64 linker are installed",
            win64::TARGET
        );
        return Ok(());
    }
    let native = args.iter().any(|a| a == "--native");
    let root = root();
    let xmls = models()
        .iter()
        .map(|m| check_xml(&root, m, write_xml))
        .collect::<Result<Vec<_>>>()?;
    let read = |p: &Path| fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let lib = build_library(&root, native)?;
    let mut binaries = vec![Binary {
        platform: "linux64",
        ext: "so",
        bytes: read(&lib)?,
    }];
    match win64::available() {
        Ok(()) => {
            let dll = build_cdylib(&root, win64::command(), ".dll")?;
            binaries.push(Binary {
                platform: "win64",
                ext: "dll",
                bytes: read(&dll)?,
            });
        }
        Err(why) => eprintln!("fmu-build: win64 NOT built: {why}; packaging linux64 only"),
    }
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    for (info, xml) in models().iter().zip(&xmls) {
        let path = package(&out, info, xml, &binaries)?;
        println!("fmu-build: {}", path.display());
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-build: error: {e}");
        std::process::exit(1);
    }
}
