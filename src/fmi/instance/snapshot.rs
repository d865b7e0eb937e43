//! FMU states: in-memory snapshots (`fmi2Get/Set/FreeFMUstate`) and their serialized form, a
//! checksummed, size-limited encoding that carries the GUID, so that garbage or another FMU's
//! state is rejected with an error before anything is used.
use super::{CallResult, Core, Failure, Instance, Model, Status, Value};
use crate::fmi::encoding::{decode, encode};
use serde::{Deserialize, Serialize};

/// A saved FMU state (`fmi2FMUstate`).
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
const STATE_MAGIC: &[u8; 8] = b"ODINST02";

// Raw pointers from the host are dereferenced only after `owns` found them among the live
// snapshots this instance made, so a stale or foreign pointer is an error, never a read.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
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

    /// `fmi2GetFMUstate`: a new state, or `existing` overwritten.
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

    /// `fmi2SetFMUstate`.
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

    /// `fmi2FreeFMUstate`.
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
        let payload = encode(&SerialSnapshot {
            guid: self.info.guid.to_string(),
            core: snap.core.clone(),
            model,
        });
        let mut out = Vec::with_capacity(payload.len() + 24);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        out.extend_from_slice(&fnv1a(&payload).to_le_bytes());
        Ok(out)
    }

    /// `fmi2DeSerializeFMUstate`: checks magic, length, checksum and GUID before using anything.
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
        let mut model = (self.info.new)();
        if !s.core.params_dirty {
            model
                .initialize(&s.core.store, s.core.start_time)
                .map_err(|e| bad(&e))?;
            model.restore(&s.model).map_err(|e| bad(&e))?;
        }
        let snap = Snapshot {
            core: s.core,
            model,
        };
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
