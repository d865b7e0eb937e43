//! The observer forms in the harness closed loop (native, fast): for each `observer_form`,
//! Case 1 with the default disturbances and with every disturbance off (noise, current, fault),
//! the proposed method, R28 and R31, over the given seeds; one Markdown row per combination
//! with the SCIS total (N), the SSCS (1e7 N^2), the worst `max |e|/rho` and the funnel exits.
//!
//! ```sh
//! cargo run --release --example observer_forms -- 1 2
//! ```
//!
//! R28 adapts instead of observing, so its rows are the same for every form (a check).
use odin_fmu::controller::ControllerParams;
use odin_fmu::harness::closed_loop::run;
use odin_fmu::plant::PlantParams;

fn main() {
    let seeds: Vec<i32> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a seed"))
        .collect();
    let seeds = if seeds.is_empty() { vec![1, 2] } else { seeds };
    println!(
        "| form | disturbances | method | seed | SCIS total (N) | SSCS (1e7 N^2) | max abs(e)/rho | exit |"
    );
    println!("|---|---|---|---|---:|---:|---:|---|");
    let names = ["proposed", "R28", "R31"];
    for form in 0..=3 {
        for quiet in [false, true] {
            for (m, method) in [1, 2, 3].into_iter().enumerate() {
                for &seed in &seeds {
                    let p = ControllerParams {
                        method,
                        observer_form: form,
                        ..ControllerParams::case1()
                    };
                    let pp = PlantParams {
                        seed,
                        noise_enabled: !quiet,
                        current_enabled: !quiet,
                        fault_enabled: !quiet,
                        ..PlantParams::default()
                    };
                    let tr = run(&pp, &p, 100.0, 0.01).unwrap();
                    let x = &tr.metrics;
                    let exit = match (&tr.stopped, x.first_exit) {
                        (Some((t, _)), _) => format!("stopped {t:.2} s"),
                        (None, Some(t)) => format!("{t:.2} s"),
                        (None, None) => "-".into(),
                    };
                    println!(
                        "| {form} | {} | {} | {seed} | {:.0} | {:.3} | {:.3} | {exit} |",
                        if quiet { "off" } else { "default" },
                        names[m],
                        x.scis.iter().sum::<f64>(),
                        x.sscs / 1e7,
                        x.max_ratio,
                    );
                }
            }
        }
    }
}
