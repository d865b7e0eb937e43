//! [`Slave`] through the `fmi` crate (jondo2010/rust-fmi), FMI 2.0 Co-Simulation.
//!
//! The crate routes the FMU's log messages to the `log` facade (target = instance name, module
//! path `"logger"`, level from the status; the category is dropped). A capturing logger is
//! installed once per process and each instance gets a unique name, so messages are kept per
//! instance.
use crate::{Initialize, LogEntry, Setup, Slave, StartValue};
use fmi::fmi2::Fmi2Res;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, Once};

/// Messages the FMUs sent, keyed by instance name.
struct Capture {
    entries: Mutex<Vec<(String, LogEntry)>>,
}

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        // The fmi crate's FMU-logger callback builds its records with module path "logger".
        if record.module_path() != Some("logger") {
            return;
        }
        let status = match record.level() {
            log::Level::Info => "OK",
            log::Level::Warn => "Warning",
            log::Level::Error => "Error/Fatal",
            log::Level::Trace => "Discard",
            log::Level::Debug => "Debug",
        };
        let entry = LogEntry {
            status: status.into(),
            category: String::new(),
            message: record.args().to_string(),
        };
        self.entries
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push((record.target().to_owned(), entry));
    }

    fn flush(&self) {}
}

static CAPTURE: Capture = Capture {
    entries: Mutex::new(Vec::new()),
};

fn install_logger() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // Fails only when another logger is already installed; then messages go there.
        let _ = log::set_logger(&CAPTURE);
    });
}

/// fmi2OK and fmi2Warning are success; a warning is noted in `warned`.
fn check(
    warned: &mut Vec<String>,
    r: Result<Fmi2Res, fmi::fmi2::Fmi2Error>,
    call: &str,
) -> Result<(), String> {
    match r {
        Ok(Fmi2Res::OK) => Ok(()),
        Ok(Fmi2Res::Warning) => {
            warned.push(call.to_owned());
            Ok(())
        }
        Ok(other) => Err(format!("{call} returned {other:?}")),
        Err(e) => Err(format!("{call} failed: {e} ({e:?})")),
    }
}

/// One Co-Simulation instance loaded with the `fmi` crate.
pub struct FmiCrateSlave {
    // Field order is drop order: free the instance before the extracted folder goes.
    instance: InstanceCS,
    import: Fmi2Import,
    name: String,
    warned: Vec<String>,
}

impl FmiCrateSlave {
    /// Unzips `fmu`, instantiates it as Co-Simulation (`visible = false`), sets the start values
    /// of `setup`, calls `fmi2SetupExperiment`, `fmi2EnterInitializationMode` and
    /// `fmi2ExitInitializationMode`.
    pub fn load(fmu: &Path, instance_name: &str, setup: &Setup) -> Result<Self, String> {
        let mut s = Self::instantiate(fmu, instance_name, setup.logging_on)?;
        s.initialize(setup)?;
        Ok(s)
    }

    /// Unzips and instantiates only (state "instantiated").
    pub fn instantiate(fmu: &Path, instance_name: &str, logging_on: bool) -> Result<Self, String> {
        install_logger();
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let name = format!("{instance_name}#{}", COUNT.fetch_add(1, Ordering::Relaxed));
        let import: Fmi2Import = fmi::import::from_path(fmu)
            .map_err(|e| format!("fmi::import::from_path({}): {e} ({e:?})", fmu.display()))?;
        let instance = import
            .instantiate_cs(&name, false, logging_on)
            .map_err(|e| format!("fmi2Instantiate({name}): {e} ({e:?})"))?;
        let s = Self {
            instance,
            import,
            name,
            warned: vec![],
        };
        crate::without_complaints(s)
    }

    /// The instance, for calls the [`Slave`] trait does not cover.
    pub fn instance(&self) -> &InstanceCS {
        &self.instance
    }

    /// The instance, mutably.
    pub fn instance_mut(&mut self) -> &mut InstanceCS {
        &mut self.instance
    }

    /// The model description as this crate parsed it.
    pub fn model_description(&self) -> &fmi::fmi2::schema::Fmi2ModelDescription {
        self.import.model_description()
    }

    /// The unique instance name passed to `fmi2Instantiate`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// `fmi2Reset` (back to "instantiated"; [`Self::initialize`] again before stepping).
    pub fn reset(&mut self) -> Result<(), String> {
        check(
            &mut self.warned,
            Common::reset(&mut self.instance),
            "fmi2Reset",
        )
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), String> {
        check(
            &mut self.warned,
            Common::terminate(&mut self.instance),
            "fmi2Terminate",
        )
    }
}

impl Slave for FmiCrateSlave {
    fn importer(&self) -> &'static str {
        "fmi crate"
    }

    fn value_references(&self, names: &[String]) -> Result<Vec<u32>, String> {
        let md = self.import.model_description();
        names
            .iter()
            .map(|n| {
                md.model_variable_by_name(n)
                    .map(|v| v.value_reference)
                    .map_err(|e| format!("{n}: {e}"))
            })
            .collect()
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        check(
            &mut self.warned,
            self.instance.set_real(vrs, values),
            "fmi2SetReal",
        )
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        check(
            &mut self.warned,
            self.instance.get_real(vrs, values),
            "fmi2GetReal",
        )
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        check(
            &mut self.warned,
            self.instance.do_step(t, h, true),
            &format!("fmi2DoStep(t = {t}, h = {h})"),
        )
    }

    fn warning_calls(&self) -> Vec<String> {
        self.warned.clone()
    }

    fn messages(&self) -> Vec<LogEntry> {
        let all = CAPTURE.entries.lock().unwrap_or_else(|e| e.into_inner());
        all.iter()
            .filter(|(n, _)| *n == self.name)
            .map(|(_, e)| e.clone())
            .collect()
    }
}

impl Initialize for FmiCrateSlave {
    fn set_start(&mut self, vrs: &[u32], value: StartValue, call: &str) -> Result<(), String> {
        let status = match value {
            StartValue::Real(v) => self.instance.set_real(vrs, &[v]),
            StartValue::Integer(v) => self.instance.set_integer(vrs, &[v]),
            StartValue::Boolean(v) => self.instance.set_boolean(vrs, &[v as i32]),
        };
        check(&mut self.warned, status, call)
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        let status = Common::setup_experiment(&mut self.instance, None, start, stop);
        check(&mut self.warned, status, "fmi2SetupExperiment")
    }

    fn enter_initialization_mode(&mut self) -> Result<(), String> {
        let status = Common::enter_initialization_mode(&mut self.instance);
        check(&mut self.warned, status, "fmi2EnterInitializationMode")
    }

    fn exit_initialization_mode(&mut self) -> Result<(), String> {
        let status = Common::exit_initialization_mode(&mut self.instance);
        check(&mut self.warned, status, "fmi2ExitInitializationMode")
    }
}
