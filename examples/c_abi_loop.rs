//! The closed loop as a host drives it, for profilers: both FMUs through their exported `fmi2*`
//! functions (the wiring of `benches/c_abi.rs`), Case 1 or Case 2, 100 s at 10 ms, `runs` times.
//!
//! ```sh
//! cargo build --profile profiling --example c_abi_loop
//! valgrind --tool=callgrind target/profiling/examples/c_abi_loop 1 1
//! target/profiling/examples/c_abi_loop 1 1 trace.bin   # every exchanged value, for comparisons
//! ```
//!
//! Arguments: case (1 or 2, or `case:method` for another law, e.g. `2:3`), runs (1), and
//! optionally a file to which the exchanged values of the first run are written (12
//! measurements and 8 commands per step, little-endian f64). It prints the thread's CPU time
//! per run (least and median), which on a shared machine varies far less than wall time, and
//! the median time stamp counter cycles of one exchange, one plant and one controller
//! `fmi2DoStep` (a median over every step of every run: a preempted call does not move it).
use odin_fmu::controller::ControllerParams;
use std::io::Write;

#[path = "../benches/host/mod.rs"]
mod host;
use host::{Loop, STEPS, parameter_edits};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let which = args.get(1).map_or("1", String::as_str);
    let (case, method) = which.split_once(':').unwrap_or((which, "1"));
    let runs: usize = args.get(2).map_or(1, |a| a.parse().expect("runs"));
    let params = match case {
        "1" => ControllerParams::case1(),
        "2" => ControllerParams::case2(),
        _ => panic!("case 1 or 2"),
    };
    let params = ControllerParams {
        method: method.parse().expect("method 1..4"),
        ..params
    };
    let edits = parameter_edits(&params);
    let mut trace = Vec::new();
    let mut last = [0.0; 8];
    let mut times = Vec::new();
    let mut cycles: [Vec<u64>; 3] = Default::default();
    for run in 0..runs {
        let start = cpu_time();
        let mut l = Loop::new(&edits);
        for k in 0..STEPS {
            let t = k as f64 * host::H;
            let c0 = tsc();
            l.exchange();
            let c1 = tsc();
            l.plant.do_step(t);
            let c2 = tsc();
            l.ctrl.do_step(t);
            let c3 = tsc();
            for (v, d) in cycles.iter_mut().zip([c1 - c0, c2 - c1, c3 - c2]) {
                v.push(d);
            }
            if run == 0 && args.len() > 3 {
                for x in l.meas.iter().chain(&l.u) {
                    trace.extend_from_slice(&x.to_le_bytes());
                }
            }
        }
        last = l.u;
        drop(l);
        times.push(cpu_time() - start);
    }
    if let Some(path) = args.get(3) {
        std::fs::File::create(path)
            .and_then(|mut f| f.write_all(&trace))
            .expect("write the trace");
    }
    times.sort_by(f64::total_cmp);
    let median = |v: &mut Vec<u64>| {
        v.sort_unstable();
        v[v.len() / 2]
    };
    let [ex, plant, ctrl] = cycles.map(|mut v| median(&mut v));
    println!(
        "case {which}, {runs} run(s): CPU time per run {:.2} ms least, {:.2} ms median; \
         TSC cycles per step: exchange {ex}, plant {plant}, controller {ctrl}; u(100 s) = {last:?}",
        1e3 * times[0],
        1e3 * times[times.len() / 2]
    );
}

/// The time stamp counter (constant rate on this machine's CPUs), or 0 elsewhere.
fn tsc() -> u64 {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: rdtsc has no preconditions.
        unsafe { std::arch::x86_64::_rdtsc() }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        0
    }
}

/// The calling thread's CPU time, s (`clock_gettime(CLOCK_THREAD_CPUTIME_ID)`; Linux).
fn cpu_time() -> f64 {
    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }
    unsafe extern "C" {
        fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut ts = Timespec { sec: 0, nsec: 0 };
    // SAFETY: a valid pointer to a timespec.
    assert_eq!(
        unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) },
        0
    );
    ts.sec as f64 + 1e-9 * ts.nsec as f64
}
