//! Loads the packaged FMUs (`dist/*.fmu`) through third-party Rust FMI 2.0 importers and runs
//! them with one importer-independent master, so that the importers can be compared with each
//! other and with the in-process simulation ([`odin_fmu::plant::Plant`]).
//!
//! - [`Slave`]: what the master needs from a Co-Simulation instance;
//! - [`fmi_crate::FmiCrateSlave`]: the `fmi` crate (jondo2010/rust-fmi);
//! - [`fmi_rs::FmiRsSlave`]: the `fmi-rs` crate (CATIA-Systems);
//! - [`open_loop`] and [`closed_loop`]: the masters; [`Trajectory`] records the plant's `eta`
//!   at every communication point so that runs can be compared bitwise ([`first_difference`]);
//! - [`reference`](mod@reference): the same runs in-process, and a stand-in controller.
//!
//! The wiring and the master algorithm are those of `docs/interface.md`.
pub mod fmi_crate;
pub mod fmi_rs;
pub mod reference;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// File name of the plant FMU in `dist/`.
pub const PLANT_FMU: &str = "OdinAuv.fmu";
/// File name of the controller FMU in `dist/`.
pub const CONTROLLER_FMU: &str = "RegionTrackingController.fmu";
/// Set to `1` to make a missing controller FMU a test failure instead of a note.
pub const REQUIRE_CONTROLLER_VAR: &str = "ODIN_REQUIRE_CONTROLLER";
/// When set, the closed-loop tests write their trajectories as CSV files into this folder.
pub const TRAJECTORY_DIR_VAR: &str = "ODIN_TRAJECTORY_DIR";
/// When set, the FMUs are taken from this folder instead of `<workspace>/dist` (as the Python
/// side does, `odin_fmu.paths`).
pub const DIST_VAR: &str = "ODIN_DIST";

/// Default experiment of `docs/interface.md`: communication step, s.
pub const H: f64 = 0.01;
/// Default experiment of `docs/interface.md`: number of communication steps (100 s).
pub const STEPS: usize = 10_000;

/// The workspace root (`CARGO_MANIFEST_DIR/..`).
pub fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

/// Where the FMUs are: `$ODIN_DIST`, else `<workspace>/dist`.
pub fn dist_dir() -> PathBuf {
    std::env::var_os(DIST_VAR)
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("dist"))
}

/// `<dist>/<file>`, if it exists.
pub fn dist_fmu(file: &str) -> Option<PathBuf> {
    let p = dist_dir().join(file);
    p.is_file().then_some(p)
}

/// `dist/OdinAuv.fmu`; panics with the command that builds it when it is missing.
pub fn plant_fmu() -> PathBuf {
    dist_fmu(PLANT_FMU).unwrap_or_else(|| {
        panic!(
            "{} not found: build the FMUs first with `cargo run -p fmu-build` \
             in the workspace root {}",
            dist_dir().join(PLANT_FMU).display(),
            workspace_root().display()
        )
    })
}

/// `dist/RegionTrackingController.fmu`, or `None` with a note on stderr when it is missing.
/// Panics instead when `ODIN_REQUIRE_CONTROLLER=1`.
pub fn controller_fmu_or_note(test: &str) -> Option<PathBuf> {
    if let Some(p) = dist_fmu(CONTROLLER_FMU) {
        return Some(p);
    }
    let msg = format!(
        "{} not found; build it with `cargo run -p fmu-build`",
        dist_dir().join(CONTROLLER_FMU).display()
    );
    if std::env::var(REQUIRE_CONTROLLER_VAR).as_deref() == Ok("1") {
        panic!("{msg} ({REQUIRE_CONTROLLER_VAR}=1 requires it)");
    }
    // Written past the test harness's capture so that the skip is visible in a normal run.
    use std::io::Write as _;
    let _ = writeln!(
        std::io::stderr(),
        "note: {test}: skipped, {msg} (set {REQUIRE_CONTROLLER_VAR}=1 to make this a failure)"
    );
    None
}

/// `["eta[1]", .., "eta[6]"]` for `indexed("eta", 6)`.
pub fn indexed(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

/// One message an FMU sent to the importer's logger.
#[derive(Clone, Debug, PartialEq)]
pub struct LogEntry {
    /// The FMI status of the message as the importer reports it (`OK`, `Warning`, `Error`, ...).
    pub status: String,
    /// The log category (empty where the importer does not pass it on).
    pub category: String,
    /// The text.
    pub message: String,
}

impl LogEntry {
    /// Whether the message reports a warning or worse.
    pub fn is_complaint(&self) -> bool {
        !matches!(self.status.as_str(), "OK" | "Info" | "Debug" | "Trace")
    }

    /// Whether the message reports worse than a warning (discard, error, fatal).
    pub fn is_error(&self) -> bool {
        self.is_complaint() && self.status != "Warning"
    }
}

/// Formats log entries one per line.
pub fn format_log(entries: &[LogEntry]) -> String {
    let mut s = String::new();
    for e in entries {
        let _ = writeln!(s, "  [{}] [{}] {}", e.status, e.category, e.message);
    }
    s
}

/// Values set before `fmi2EnterInitializationMode` and the experiment.
#[derive(Clone, Debug)]
pub struct Setup {
    /// `startTime` of `fmi2SetupExperiment`.
    pub start_time: f64,
    /// `stopTime` (defined) of `fmi2SetupExperiment`, if any.
    pub stop_time: Option<f64>,
    /// `loggingOn` of `fmi2Instantiate`.
    pub logging_on: bool,
    /// Reals set after instantiation, before initialization.
    pub reals: Vec<(String, f64)>,
    /// Integers likewise.
    pub integers: Vec<(String, i32)>,
    /// Booleans likewise.
    pub booleans: Vec<(String, bool)>,
}

impl Default for Setup {
    /// the `docs/interface.md` default experiment, start values unchanged, debug logging off.
    fn default() -> Self {
        Self {
            start_time: 0.0,
            stop_time: Some(STEPS as f64 * H),
            logging_on: false,
            reals: vec![],
            integers: vec![],
            booleans: vec![],
        }
    }
}

/// What the masters need from one initialized Co-Simulation instance (in step-complete state).
/// Every error string names the FMI function. `fmi2Warning` counts as success (the standard lets
/// the simulation go on); such calls are listed by [`Slave::warning_calls`].
pub trait Slave {
    /// Which importer this is (for messages).
    fn importer(&self) -> &'static str;
    /// Value references of the named variables, from the importer's own model-description parser.
    fn value_references(&self, names: &[String]) -> Result<Vec<u32>, String>;
    /// `fmi2SetReal`.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String>;
    /// `fmi2GetReal`.
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String>;
    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
    /// Everything the FMU has logged so far.
    fn messages(&self) -> Vec<LogEntry>;
    /// The calls that returned `fmi2Warning`, e.g. `"fmi2DoStep(t = 1.83)"`.
    fn warning_calls(&self) -> Vec<String> {
        vec![]
    }
}

/// One start value of a [`Setup`], as [`Initialize::set_start`] receives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StartValue {
    /// `fmi2SetReal`.
    Real(f64),
    /// `fmi2SetInteger`.
    Integer(i32),
    /// `fmi2SetBoolean`.
    Boolean(bool),
}

/// The initialization calls as one importer makes them; [`apply_setup`] orders them. Each
/// returns `Err` with the failed call's message.
pub trait Initialize: Slave {
    /// Sets one start value; `call` names the call for the message (e.g. `"fmi2SetReal(k1)"`).
    fn set_start(&mut self, vrs: &[u32], value: StartValue, call: &str) -> Result<(), String>;
    /// `fmi2SetupExperiment(tolerance undefined, start, stop)`.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String>;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Result<(), String>;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> Result<(), String>;

    /// Sets the start values of `setup`, then setup experiment, enter and exit initialization
    /// ([`apply_setup`]).
    fn initialize(&mut self, setup: &Setup) -> Result<(), String> {
        apply_setup(self, setup)
    }
}

/// `slave` as instantiated, unless `fmi2Instantiate` logged a complaint (a warning or worse).
pub fn without_complaints<S: Slave>(slave: S) -> Result<S, String> {
    if slave.messages().iter().any(LogEntry::is_complaint) {
        return Err(format!(
            "fmi2Instantiate logged complaints:\n{}",
            format_log(&slave.messages())
        ));
    }
    Ok(slave)
}

/// Sets the start values of `setup` (Reals, then Integers, then Booleans, each looked up by the
/// importer's own model-description parser), then setup experiment, enter and exit
/// initialization: the one sequence every adapter runs.
pub fn apply_setup<S: Initialize + ?Sized>(slave: &mut S, setup: &Setup) -> Result<(), String> {
    let starts = (setup.reals.iter())
        .map(|(n, v)| (n, StartValue::Real(*v), "fmi2SetReal"))
        .chain((setup.integers.iter()).map(|(n, v)| (n, StartValue::Integer(*v), "fmi2SetInteger")))
        .chain(
            (setup.booleans.iter()).map(|(n, v)| (n, StartValue::Boolean(*v), "fmi2SetBoolean")),
        );
    for (n, value, call) in starts {
        let vr = slave.value_references(std::slice::from_ref(n))?;
        slave.set_start(&vr, value, &format!("{call}({n})"))?;
    }
    slave.setup_experiment(setup.start_time, setup.stop_time)?;
    slave.enter_initialization_mode()?;
    slave.exit_initialization_mode()
}

/// Runs `f` on `slave`; fails with the slave's log when it returns an error.
pub fn checked<S: Slave + ?Sized, T>(
    slave: &mut S,
    what: &str,
    f: impl FnOnce(&mut S) -> Result<T, String>,
) -> T {
    match f(slave) {
        Ok(v) => v,
        Err(e) => panic!(
            "{}: {what}: {e}\nFMU log:\n{}",
            slave.importer(),
            format_log(&slave.messages())
        ),
    }
}

/// The plant's `eta` at `t_k = k h`, `k = 0..=n`, and the thrusts `u` applied on `[t_k, t_k+1)`,
/// `k = 0..n`.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// Communication step, s.
    pub h: f64,
    /// `eta(t_k)`, `n + 1` rows.
    pub eta: Vec<[f64; 6]>,
    /// `u_k`, `n` rows.
    pub u: Vec<[f64; 8]>,
}

impl Trajectory {
    /// Writes `t,eta[1..6],u[1..8]` with Rust's shortest round-trip formatting (so that parsing
    /// the text gives back the same bits); the last row has empty `u` cells.
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        let mut s = String::from("t");
        for n in indexed("eta", 6).iter().chain(&indexed("u", 8)) {
            s.push(',');
            s.push_str(n);
        }
        s.push('\n');
        for (k, eta) in self.eta.iter().enumerate() {
            let _ = write!(s, "{:?}", k as f64 * self.h);
            for v in eta {
                let _ = write!(s, ",{v:?}");
            }
            match self.u.get(k) {
                Some(u) => u.iter().for_each(|v| {
                    let _ = write!(s, ",{v:?}");
                }),
                None => s.push_str(&",".repeat(8)),
            }
            s.push('\n');
        }
        std::fs::write(path, s)
    }

    /// Writes the CSV to `$ODIN_TRAJECTORY_DIR/<name>.csv` when that variable is set.
    pub fn write_if_requested(&self, name: &str) {
        if let Some(dir) = std::env::var_os(TRAJECTORY_DIR_VAR) {
            let dir = PathBuf::from(dir);
            std::fs::create_dir_all(&dir).expect("create the trajectory folder");
            let p = dir.join(format!("{name}.csv"));
            self.write_csv(&p)
                .unwrap_or_else(|e| panic!("write {}: {e}", p.display()));
        }
    }
}

/// Where two runs first differ in any bit.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// `"eta"`, `"u"` or `"length"`.
    pub signal: &'static str,
    /// Communication point index `k` (or the lengths, for `"length"`).
    pub k: usize,
    /// 1-based component.
    pub component: usize,
    /// The two values.
    pub values: (f64, f64),
}

impl std::fmt::Display for Difference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (a, b) = self.values;
        if self.signal == "length" {
            return write!(f, "lengths differ: {a} vs {b} rows");
        }
        write!(
            f,
            "{}[{}] at k = {} differs: {a:e} (0x{:016x}) vs {b:e} (0x{:016x}), diff {:e}",
            self.signal,
            self.component,
            self.k,
            a.to_bits(),
            b.to_bits(),
            a - b
        )
    }
}

/// The first bitwise difference of two trajectories (lengths, then `eta` and `u` row by row).
pub fn first_difference(a: &Trajectory, b: &Trajectory) -> Option<Difference> {
    if a.eta.len() != b.eta.len() || a.u.len() != b.u.len() {
        return Some(Difference {
            signal: "length",
            k: 0,
            component: 0,
            values: (a.eta.len() as f64, b.eta.len() as f64),
        });
    }
    for k in 0..a.eta.len() {
        if let Some(i) = (0..6).find(|&i| a.eta[k][i].to_bits() != b.eta[k][i].to_bits()) {
            return Some(Difference {
                signal: "eta",
                k,
                component: i + 1,
                values: (a.eta[k][i], b.eta[k][i]),
            });
        }
        if let (Some(ua), Some(ub)) = (a.u.get(k), b.u.get(k))
            && let Some(i) = (0..8).find(|&i| ua[i].to_bits() != ub[i].to_bits())
        {
            return Some(Difference {
                signal: "u",
                k,
                component: i + 1,
                values: (ua[i], ub[i]),
            });
        }
    }
    None
}

/// Bitwise equality of two 6-vectors, with a message naming the first differing component.
pub fn bitwise_eq6(a: &[f64; 6], b: &[f64; 6]) -> Result<(), String> {
    match (0..6).find(|&i| a[i].to_bits() != b[i].to_bits()) {
        None => Ok(()),
        Some(i) => Err(format!(
            "eta[{}]: {:e} (0x{:016x}) vs {:e} (0x{:016x}), diff {:e}",
            i + 1,
            a[i],
            a[i].to_bits(),
            b[i],
            b[i].to_bits(),
            a[i] - b[i]
        )),
    }
}

/// Open loop: sets `u[1..8] = u` once, then `n` steps of `doStep(k h, h)`; returns `eta(t_n)`.
pub fn open_loop(
    plant: &mut dyn Slave,
    u: &[f64; 8],
    h: f64,
    n: usize,
) -> Result<[f64; 6], String> {
    let vr_u = plant.value_references(&indexed("u", 8))?;
    let vr_eta = plant.value_references(&indexed("eta", 6))?;
    plant.set_real(&vr_u, u)?;
    for k in 0..n {
        plant.do_step(k as f64 * h, h)?;
    }
    let mut eta = [0.0; 6];
    plant.get_real(&vr_eta, &mut eta)?;
    Ok(eta)
}

/// A closed-loop run that stopped at an FMI error: what was recorded up to it, and why.
#[derive(Clone, Debug)]
pub struct LoopFailure {
    /// `eta(t_0..=t_k)` and `u_0..=u_k` (or fewer) up to the failing call at step `k`.
    pub partial: Trajectory,
    /// The failing step `k` (`t_k = k h`).
    pub k: usize,
    /// Which FMU and call failed, and how.
    pub message: String,
}

impl std::fmt::Display for LoopFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "at step {} (t = {}): {}",
            self.k,
            self.k as f64 * self.partial.h,
            self.message
        )
    }
}

/// The closed loop of `docs/interface.md`, `n` communication steps of `h` from `t = 0`:
/// at each `t_k = k h` (computed, not accumulated) read the plant's `eta_meas`, `nu_meas`, set
/// them on the controller, read the controller's `u`, set it on the plant, then `doStep(t_k, h)`
/// on the plant and then the controller. Records the plant's `eta` at every `t_k` (`k = 0..=n`)
/// and each `u_k`. On an FMI error the record so far comes back in the [`LoopFailure`].
pub fn closed_loop(
    plant: &mut dyn Slave,
    ctrl: &mut dyn Slave,
    h: f64,
    n: usize,
) -> Result<Trajectory, LoopFailure> {
    let mut traj = Trajectory {
        h,
        eta: Vec::with_capacity(n + 1),
        u: Vec::with_capacity(n),
    };
    match closed_loop_into(plant, ctrl, n, &mut traj) {
        Ok(()) => Ok(traj),
        Err((k, message)) => Err(LoopFailure {
            partial: traj,
            k,
            message,
        }),
    }
}

fn at(k: usize, who: &'static str) -> impl FnOnce(String) -> (usize, String) {
    move |e| (k, format!("{who}: {e}"))
}

fn closed_loop_into(
    plant: &mut dyn Slave,
    ctrl: &mut dyn Slave,
    n: usize,
    traj: &mut Trajectory,
) -> Result<(), (usize, String)> {
    let h = traj.h;
    let meas_names = [indexed("eta_meas", 6), indexed("nu_meas", 6)].concat();
    let p_meas = plant
        .value_references(&meas_names)
        .map_err(at(0, "plant"))?;
    let p_u = plant
        .value_references(&indexed("u", 8))
        .map_err(at(0, "plant"))?;
    let p_eta = plant
        .value_references(&indexed("eta", 6))
        .map_err(at(0, "plant"))?;
    let c_meas = ctrl
        .value_references(&meas_names)
        .map_err(at(0, "controller"))?;
    let c_u = ctrl
        .value_references(&indexed("u", 8))
        .map_err(at(0, "controller"))?;

    let (mut meas, mut u, mut eta) = ([0.0; 12], [0.0; 8], [0.0; 6]);
    for k in 0..n {
        let t = k as f64 * h;
        plant.get_real(&p_meas, &mut meas).map_err(at(k, "plant"))?;
        ctrl.set_real(&c_meas, &meas).map_err(at(k, "controller"))?;
        ctrl.get_real(&c_u, &mut u).map_err(at(k, "controller"))?;
        plant.set_real(&p_u, &u).map_err(at(k, "plant"))?;
        plant.get_real(&p_eta, &mut eta).map_err(at(k, "plant"))?;
        traj.eta.push(eta);
        traj.u.push(u);
        plant.do_step(t, h).map_err(at(k, "plant"))?;
        ctrl.do_step(t, h).map_err(at(k, "controller"))?;
    }
    plant.get_real(&p_eta, &mut eta).map_err(at(n, "plant"))?;
    traj.eta.push(eta);
    Ok(())
}
