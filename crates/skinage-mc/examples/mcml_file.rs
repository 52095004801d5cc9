//! `skinage mcml` without Python (the same `mcml::run_file`): runs every run of an MCML input file
//! and writes each `.mco`, for timing against MCML itself (bench/bench_mcml.py):
//! `cargo run --release -p skinage-mc --example mcml_file -- FILE.mci OUT_DIR [THREADS] [SEED]`.
//! Prints the wall time of the whole call (parse, runs, files) and each run's Rd.
use std::ops::ControlFlow;
use std::path::Path;
use std::sync::atomic::AtomicBool;

use skinage_mc::mcml::{run_file, Event};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (input, out_dir) = (Path::new(&a[1]), Path::new(&a[2]));
    let threads: usize = a.get(3).map_or(1, |s| s.parse().unwrap());
    let seed: u64 = a.get(4).map_or(1, |s| s.parse().unwrap());
    let mut rd = Vec::new();
    let mut on_event = |e: Event<'_>| {
        if let Event::Finished { result, .. } = e {
            rd.push(result.r_diffuse);
        }
        ControlFlow::Continue(())
    };
    let t = std::time::Instant::now();
    run_file(input, Some(out_dir), Some(threads), seed, &AtomicBool::new(false), &mut on_event).unwrap();
    let s = t.elapsed().as_secs_f64();
    println!("{s:.4} s  Rd {}", rd.iter().map(|r| format!("{r:.9}")).collect::<Vec<_>>().join(" "));
}
