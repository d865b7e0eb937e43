//! A forger's view of a serialized FMU state: the layout decoded field by field (magic,
//! length, the payload of GUID, phase, clock, times, variables, flags and model bytes, an
//! FNV-1a checksum), changed, and encoded again with a recomputed checksum, as someone who
//! edits a state file would.

/// One variable's value in the state.
#[derive(Clone, Debug, PartialEq)]
pub enum Val {
    Real(f64),
    Integer(i32),
    Boolean(u8),
    Text(String),
}

/// A decoded serialized state.
#[derive(Clone, Debug, PartialEq)]
pub struct Forged {
    pub magic: [u8; 8],
    pub guid: String,
    pub phase: u32,
    pub base: f64,
    pub h: f64,
    pub n: u64,
    pub start: f64,
    pub stop: Option<f64>,
    pub store: Vec<Val>,
    pub params_dirty: u8,
    pub outputs_dirty: u8,
    pub model: Vec<u8>,
}

struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn take(&mut self, n: usize) -> &[u8] {
        let (a, b) = self.0.split_at(n);
        self.0 = b;
        a
    }
    fn u8(&mut self) -> u8 {
        self.take(1)[0]
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take(4).try_into().unwrap())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take(8).try_into().unwrap())
    }
    fn f64(&mut self) -> f64 {
        f64::from_bits(self.u64())
    }
    fn bytes(&mut self) -> Vec<u8> {
        let n = self.u64() as usize;
        self.take(n).to_vec()
    }
}

pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

impl Forged {
    pub fn decode(bytes: &[u8]) -> Self {
        let magic = bytes[..8].try_into().unwrap();
        let len = u64::from_le_bytes(bytes[8..16].try_into().unwrap()) as usize;
        let payload = &bytes[16..16 + len];
        let sum = u64::from_le_bytes(bytes[16 + len..].try_into().unwrap());
        assert_eq!(sum, fnv1a(payload), "a real state has a valid checksum");
        let mut r = Reader(payload);
        let guid = String::from_utf8(r.bytes()).unwrap();
        let phase = r.u32();
        let (base, h, n) = (r.f64(), r.f64(), r.u64());
        let start = r.f64();
        let stop = (r.u8() == 1).then(|| r.f64());
        let count = r.u64();
        let store = (0..count)
            .map(|_| match r.u32() {
                0 => Val::Real(r.f64()),
                1 => Val::Integer(r.u32() as i32),
                2 => Val::Boolean(r.u8()),
                _ => Val::Text(String::from_utf8(r.bytes()).unwrap()),
            })
            .collect();
        let params_dirty = r.u8();
        let outputs_dirty = r.u8();
        let model = r.bytes();
        assert!(r.0.is_empty(), "the whole payload is read");
        Self {
            magic,
            guid,
            phase,
            base,
            h,
            n,
            start,
            stop,
            store,
            params_dirty,
            outputs_dirty,
            model,
        }
    }

    pub fn encode(&self) -> Vec<u8> {
        let mut p = Vec::new();
        let bytes = |p: &mut Vec<u8>, b: &[u8]| {
            p.extend((b.len() as u64).to_le_bytes());
            p.extend(b);
        };
        bytes(&mut p, self.guid.as_bytes());
        p.extend(self.phase.to_le_bytes());
        p.extend(self.base.to_le_bytes());
        p.extend(self.h.to_le_bytes());
        p.extend(self.n.to_le_bytes());
        p.extend(self.start.to_le_bytes());
        match self.stop {
            None => p.push(0),
            Some(s) => {
                p.push(1);
                p.extend(s.to_le_bytes());
            }
        }
        p.extend((self.store.len() as u64).to_le_bytes());
        for v in &self.store {
            match v {
                Val::Real(x) => {
                    p.extend(0u32.to_le_bytes());
                    p.extend(x.to_le_bytes());
                }
                Val::Integer(x) => {
                    p.extend(1u32.to_le_bytes());
                    p.extend(x.to_le_bytes());
                }
                Val::Boolean(x) => {
                    p.extend(2u32.to_le_bytes());
                    p.push(*x);
                }
                Val::Text(s) => {
                    p.extend(3u32.to_le_bytes());
                    bytes(&mut p, s.as_bytes());
                }
            }
        }
        p.push(self.params_dirty);
        p.push(self.outputs_dirty);
        bytes(&mut p, &self.model);
        let mut out = self.magic.to_vec();
        out.extend((p.len() as u64).to_le_bytes());
        out.extend(&p);
        out.extend(fnv1a(&p).to_le_bytes());
        out
    }

    /// Writes `x` at byte `at` of the model bytes.
    pub fn model_f64(&mut self, at: usize, x: f64) {
        self.model[at..at + 8].copy_from_slice(&x.to_le_bytes());
    }

    pub fn model_u64(&mut self, at: usize, x: u64) {
        self.model[at..at + 8].copy_from_slice(&x.to_le_bytes());
    }

    /// Sets the variable at value reference `vr`.
    pub fn set_real(&mut self, vr: u32, x: f64) {
        self.store[vr as usize] = Val::Real(x);
    }
}

/// Byte offsets in the plant's model bytes (`PlantState`: `x`, the current's `k, v, psi,
/// rng`, the noise's `k, n, rng`, `time`).
pub mod plant {
    pub const X: usize = 0;
    pub const CURRENT_K: usize = 96;
    pub const CURRENT_V: usize = 104;
    pub const CURRENT_RNG: usize = 120;
    pub const NOISE_K: usize = 152;
    pub const NOISE_N: usize = 160;
    pub const NOISE_RNG: usize = 256;
    pub const TIME: usize = 288;
    pub const LEN: usize = 296;
}

/// Byte offsets in the controller's model bytes (filter 1 `x, w`, filter 2 `x, w`,
/// compensators, observer, `c`, `alpha_prev`, `t_prev`, `adapt`, two flags).
pub mod controller {
    pub const FILTER1_X: usize = 0;
    pub const FILTER2_W: usize = 144;
    pub const OBSERVER_S1: usize = 336;
    pub const T_PREV: usize = 480;
    pub const SEEDED: usize = 536;
    pub const LEN: usize = 538;
}
