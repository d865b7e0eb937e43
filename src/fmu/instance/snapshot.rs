//! FMU states: in-memory snapshots (`Get/Set/FreeFMUstate` of both standards) and their serialized form, a
//! checksummed, size-limited encoding that carries the GUID, so that garbage or another FMU's
//! state is rejected with an error before anything is used.
use super::clock;
use super::{CallResult, Core, Failure, Instance, Model, Phase, Status, Value};
use crate::fmu::encoding::{decode, encode};
use serde::{Deserialize, Serialize};

/// A saved FMU state (`fmi2FMUstate`, `fmi3FMUState`).
pub struct Snapshot {
    core: Core,
    model: Box<dyn Model>,
}

/// The serialized form of a [`Snapshot`].
#[derive(Serialize, Deserialize)]
struct SerialSnapshot {
    guid: String,
    core: Core,
    model: Vec<u8>,
}

/// FNV-1a, a checksum over a serialized state.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

// 02: the instance time is a clock (base, step, count), not one number.
// 03: the parameters are in the variables only (the controller's and the guidance's model
// bytes carried a second copy); every field is validated before a state is taken.
const STATE_MAGIC: &[u8; 8] = b"ODINST03";

#[allow(
    clippy::not_unsafe_ptr_arg_deref,
    reason = "a host's pointer is dereferenced only after `owns` found it among the live \
              snapshots this instance made: a stale or foreign one is an error, never a read"
)]
impl Instance {
    fn snapshot(&self) -> Snapshot {
        Snapshot {
            core: self.core.clone(),
            model: self.model.boxed_clone(),
        }
    }

    /// Whether `ptr` is a live FMU state issued by this instance.
    pub fn owns(&self, ptr: *mut Snapshot) -> bool {
        !ptr.is_null() && self.snapshots.contains(&(ptr as usize))
    }

    /// `GetFMUstate`: a new state, or `existing` overwritten.
    pub fn get_fmu_state(&mut self, existing: *mut Snapshot) -> Result<*mut Snapshot, Failure> {
        if existing.is_null() {
            let ptr = Box::into_raw(Box::new(self.snapshot()));
            self.snapshots.insert(ptr as usize);
            return Ok(ptr);
        }
        if !self.owns(existing) {
            return Err(Failure::error(
                "the FMU state to overwrite was not made by this instance",
            ));
        }
        // SAFETY: `existing` is a live snapshot of ours (checked above).
        unsafe { *existing = self.snapshot() };
        Ok(existing)
    }

    /// `SetFMUstate`.
    pub fn set_fmu_state(&mut self, ptr: *mut Snapshot) -> CallResult {
        if !self.owns(ptr) {
            return Err(Failure::error(
                "unknown FMU state (not made by this instance, or freed)",
            ));
        }
        // SAFETY: a live snapshot of ours.
        let snap = unsafe { &*ptr };
        self.core = snap.core.clone();
        self.model = snap.model.boxed_clone();
        Ok(Status::Ok)
    }

    /// `FreeFMUstate`.
    pub fn free_fmu_state(&mut self, ptr: *mut Snapshot) -> CallResult {
        if ptr.is_null() {
            return Ok(Status::Ok);
        }
        if !self.owns(ptr) {
            return Err(Failure::error(
                "unknown FMU state (not made by this instance, or freed twice)",
            ));
        }
        self.snapshots.remove(&(ptr as usize));
        // SAFETY: made by Box::into_raw in get_fmu_state/deserialize and removed from the set.
        drop(unsafe { Box::from_raw(ptr) });
        Ok(Status::Ok)
    }

    /// The bytes of a saved state: magic, length, payload, checksum.
    pub fn serialize(&self, ptr: *mut Snapshot) -> Result<Vec<u8>, Failure> {
        if !self.owns(ptr) {
            return Err(Failure::error("unknown FMU state"));
        }
        // SAFETY: a live snapshot of ours.
        let snap = unsafe { &*ptr };
        let model = if snap.core.params_dirty {
            Vec::new()
        } else {
            snap.model.save()
        };
        // The outputs are computed again after a restore (they are not trusted), so the
        // bytes always say so: a state deserialized and serialized again is the same bytes.
        let core = Core {
            outputs_dirty: true,
            ..snap.core.clone()
        };
        let payload = encode(&SerialSnapshot {
            guid: self.info.guid.to_string(),
            core,
            model,
        });
        let mut out = Vec::with_capacity(payload.len() + 24);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        out.extend_from_slice(&fnv1a(&payload).to_le_bytes());
        Ok(out)
    }

    /// `DeSerializeFMUstate`: checks magic, length, checksum and GUID before using anything.
    pub fn deserialize(
        &mut self,
        bytes: &[u8],
        existing: *mut Snapshot,
    ) -> Result<*mut Snapshot, Failure> {
        let bad = |why: &str| Failure::error(format!("not a serialized state of this FMU: {why}"));
        if bytes.len() < 24 || &bytes[..8] != STATE_MAGIC {
            return Err(bad("wrong header"));
        }
        let len = u64::from_le_bytes(bytes[8..16].try_into().unwrap_or_default()) as usize;
        if len != bytes.len() - 24 {
            return Err(bad("wrong length"));
        }
        let payload = &bytes[16..16 + len];
        let sum = u64::from_le_bytes(bytes[16 + len..].try_into().unwrap_or_default());
        if sum != fnv1a(payload) {
            return Err(bad("checksum mismatch"));
        }
        let s: SerialSnapshot = decode(payload).map_err(|e| bad(&e))?;
        if s.guid != self.info.guid {
            return Err(bad(&format!("it belongs to GUID {}", s.guid)));
        }
        if s.core.store.len() != self.info.variables.len() {
            return Err(bad("wrong number of variables"));
        }
        for (i, v) in self.info.variables.iter().enumerate() {
            if s.core.store.value(i as u32).map(Value::type_name) != Some(v.start.type_name()) {
                return Err(bad(&format!("variable {} has the wrong type", v.name)));
            }
        }
        let refused = |why: String| Failure::error(format!("the FMU state is refused: {why}"));
        self.check_core(&s.core).map_err(refused)?;
        let mut model = (self.info.new)();
        if self.model_exchange {
            model.enter_model_exchange();
        }
        if s.core.params_dirty {
            if !s.model.is_empty() {
                return Err(refused(
                    "it has model bytes although its parameters were never applied".into(),
                ));
            }
        } else {
            // Everything computed from the parameters is derived again from the variables;
            // the model bytes carry the time-varying state alone.
            model
                .initialize(&s.core.store, s.core.start_time)
                .map_err(refused)?;
            model
                .restore(&s.model, s.core.clock.now())
                .map_err(refused)?;
        }
        let mut core = s.core;
        // The outputs in the bytes are not trusted: they are computed again when read.
        core.outputs_dirty = true;
        let snap = Snapshot { core, model };
        if existing.is_null() {
            let ptr = Box::into_raw(Box::new(snap));
            self.snapshots.insert(ptr as usize);
            Ok(ptr)
        } else if self.owns(existing) {
            // SAFETY: a live snapshot of ours.
            unsafe { *existing = snap };
            Ok(existing)
        } else {
            Err(Failure::error(
                "the FMU state to overwrite was not made by this instance",
            ))
        }
    }
}

/// The largest time a restored state may have, s (about 32 years): far beyond any run, and
/// small enough that a step of a microsecond still moves the time.
pub const MAX_RESTORED_TIME: f64 = 1e9;

impl Instance {
    /// Checks the core's part of a decoded state before anything is used: the phase and its
    /// flags, the clock against the start and stop times, and every Real of the variables
    /// (inputs and parameters as a setter would have taken them). The error names the field.
    fn check_core(&self, c: &Core) -> Result<(), String> {
        let phase = (self.dialect.state_name)(c.state);
        if !self.restorable(c.state) {
            return Err(format!("its phase {phase} cannot be restored"));
        }
        let time = |name: &str, t: f64| {
            if t.is_finite() && t.abs() <= MAX_RESTORED_TIME {
                Ok(())
            } else {
                Err(format!(
                    "{name} = {t:e} s is not finite or beyond {MAX_RESTORED_TIME:e} s"
                ))
            }
        };
        time("startTime", c.start_time)?;
        super::stop_after_start(c.start_time, c.stop_time)?;
        c.clock
            .check(c.start_time)
            .map_err(|e| format!("clock: {e}"))?;
        let now = c.clock.now();
        time("the clock's time", now)?;
        if let Some(stop) = c.stop_time {
            if now > stop + clock::tolerance(stop) {
                return Err(format!(
                    "the clock's time {now:e} s is past stopTime = {stop:e}"
                ));
            }
        }
        if c.params_dirty {
            if !matches!(
                c.state,
                Phase::Instantiated | Phase::Initialization | Phase::Error
            ) {
                return Err(format!(
                    "its parameters are marked changed in phase {phase}, where they are fixed"
                ));
            }
            if !c.clock.is_at(c.start_time) {
                return Err(format!(
                    "its parameters are marked changed, but the clock ({now:e} s) has left the \
                     start time {:e} s",
                    c.start_time
                ));
            }
        } else if c.state == Phase::Instantiated {
            return Err(format!(
                "its parameters are marked applied in phase {phase}, before initialization"
            ));
        }
        for v in &self.info.variables {
            if let Some(Value::Real(x)) = c.store.value(v.vr) {
                if !x.is_finite() {
                    return Err(format!("{} = {x:e} is not finite", v.name));
                }
            }
        }
        Ok(())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // FMU states the host did not free die with their instance.
        for ptr in self.snapshots.drain() {
            // SAFETY: every entry came from Box::into_raw and is still live.
            drop(unsafe { Box::from_raw(ptr as *mut Snapshot) });
        }
        self.magic = 0;
    }
}
