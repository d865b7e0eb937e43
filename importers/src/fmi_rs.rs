//! [`Slave`] through the `fmi-rs` crate (CATIA-Systems), FMI 2.0 Co-Simulation.
//!
//! fmi-rs passes the FMU's messages to a [`Logger`] of ours through `componentEnvironment`, so
//! each instance has its own message list.
use crate::{Initialize, LogEntry, Setup, Slave, StartValue};
use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::{fmi2Boolean, fmi2Status};
use fmi_rs::fmi2::{CS, FMU2};
use fmi_rs::model_description::ValidationError;
use fmi_rs::model_description::fmi2::ModelDescription;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// Collects what the FMU logs.
#[derive(Default)]
struct Collect {
    entries: Mutex<Vec<LogEntry>>,
}

fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2Status::Ok => "OK",
        fmi2Status::Warning => "Warning",
        fmi2Status::Discard => "Discard",
        fmi2Status::Error => "Error",
        fmi2Status::Fatal => "Fatal",
        fmi2Status::Pending => "Pending",
    }
}

impl Logger for Collect {
    fn log_call(&self, _status: fmi2Status, _message: &str) {}

    fn log_message(&self, status: fmi2Status, category: &str, message: &str) {
        let e = LogEntry {
            status: status_name(status).into(),
            category: category.into(),
            message: message.into(),
        };
        self.entries
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(e);
    }
}

/// fmi2OK and fmi2Warning are success; a warning is noted in `warned`.
fn check(warned: &Mutex<Vec<String>>, s: fmi2Status, call: &str) -> Result<(), String> {
    match s {
        fmi2Status::Ok => Ok(()),
        fmi2Status::Warning => {
            warned
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .push(call.to_owned());
            Ok(())
        }
        _ => Err(format!("{call} returned {s:?}")),
    }
}

/// One Co-Simulation instance loaded with `fmi-rs`.
pub struct FmiRsSlave {
    // Field order is drop order: free the instance (and unload) before the folder goes.
    fmu: Arc<FMU2<CS>>,
    log: Arc<Collect>,
    md: ModelDescription,
    warned: Mutex<Vec<String>>,
    _dir: tempfile::TempDir,
}

impl FmiRsSlave {
    /// Unzips `fmu`, instantiates it as Co-Simulation (`visible = false`, memory functions
    /// provided unless the FMU declares `canNotUseMemoryManagementFunctions`), sets the start
    /// values of `setup`, calls `fmi2SetupExperiment`, `fmi2EnterInitializationMode` and
    /// `fmi2ExitInitializationMode`.
    pub fn load(fmu: &Path, instance_name: &str, setup: &Setup) -> Result<Self, String> {
        let mut s = Self::instantiate(fmu, instance_name, setup.logging_on)?;
        s.initialize(setup)?;
        Ok(s)
    }

    /// Unzips, parses the model description and instantiates only (state "instantiated").
    pub fn instantiate(fmu: &Path, instance_name: &str, logging_on: bool) -> Result<Self, String> {
        let dir = tempfile::Builder::new()
            .prefix("odin-fmi-rs")
            .tempdir()
            .map_err(|e| format!("tempdir: {e}"))?;
        fmi_rs::zip::extract_zip_archive(fmu, dir.path())
            .map_err(|e| format!("extract_zip_archive({}): {e} ({e:?})", fmu.display()))?;
        let md = ModelDescription::from_path(&dir.path().join("modelDescription.xml"))
            .map_err(|e| format!("ModelDescription::from_path: {e} ({e:?})"))?;
        let cs = md
            .coSimulation
            .as_ref()
            .ok_or("the model description has no <CoSimulation>")?;
        let log = Arc::new(Collect::default());
        let logger: Arc<dyn Logger> = log.clone();
        let fmu2 = FMU2::<CS>::new(
            dir.path(),
            &cs.modelIdentifier,
            instance_name,
            &md.guid,
            false,
            logging_on,
            false,
            logger,
            !cs.canNotUseMemoryManagementFunctions,
        )
        .map_err(|e| {
            let msgs = crate::format_log(&log.entries.lock().unwrap_or_else(|e| e.into_inner()));
            format!("FMU2::<CS>::new: {e} ({e:?})\nFMU log:\n{msgs}")
        })?;
        let s = Self {
            fmu: fmu2,
            log,
            md,
            warned: Mutex::new(vec![]),
            _dir: dir,
        };
        crate::without_complaints(s)
    }

    /// The instance, for calls the [`Slave`] trait does not cover.
    pub fn fmu(&self) -> &FMU2<CS> {
        &self.fmu
    }

    /// The model description as fmi-rs parsed it.
    pub fn model_description(&self) -> &ModelDescription {
        &self.md
    }

    /// fmi-rs's semantic checks of the model description (empty: no problem found).
    pub fn validation_problems(&self) -> Vec<ValidationError> {
        self.md.validate()
    }

    /// `fmi2Reset` (back to "instantiated"; [`Self::initialize`] again before stepping).
    pub fn reset(&self) -> Result<(), String> {
        check(&self.warned, self.fmu.reset(), "fmi2Reset")
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> Result<(), String> {
        check(&self.warned, self.fmu.terminate(), "fmi2Terminate")
    }
}

impl Slave for FmiRsSlave {
    fn importer(&self) -> &'static str {
        "fmi-rs"
    }

    fn value_references(&self, names: &[String]) -> Result<Vec<u32>, String> {
        names
            .iter()
            .map(|n| {
                self.md
                    .variable_by_name(n)
                    .map(|v| v.valueReference)
                    .map_err(|e| format!("{n}: {e}"))
            })
            .collect()
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        check(&self.warned, self.fmu.setReal(vrs, values), "fmi2SetReal")
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        check(&self.warned, self.fmu.getReal(vrs, values), "fmi2GetReal")
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        check(
            &self.warned,
            self.fmu.doStep(t, h, 1),
            &format!("fmi2DoStep(t = {t}, h = {h})"),
        )
    }

    fn warning_calls(&self) -> Vec<String> {
        self.warned
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    fn messages(&self) -> Vec<LogEntry> {
        self.log
            .entries
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }
}

impl Initialize for FmiRsSlave {
    fn set_start(&mut self, vrs: &[u32], value: StartValue, call: &str) -> Result<(), String> {
        let status = match value {
            StartValue::Real(v) => self.fmu.setReal(vrs, &[v]),
            StartValue::Integer(v) => self.fmu.setInteger(vrs, &[v]),
            StartValue::Boolean(v) => self.fmu.setBoolean(vrs, &[v as fmi2Boolean]),
        };
        check(&self.warned, status, call)
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        let status = self.fmu.setupExperiment(None, start, stop);
        check(&self.warned, status, "fmi2SetupExperiment")
    }

    fn enter_initialization_mode(&mut self) -> Result<(), String> {
        let status = self.fmu.enterInitializationMode();
        check(&self.warned, status, "fmi2EnterInitializationMode")
    }

    fn exit_initialization_mode(&mut self) -> Result<(), String> {
        let status = self.fmu.exitInitializationMode();
        check(&self.warned, status, "fmi2ExitInitializationMode")
    }
}
