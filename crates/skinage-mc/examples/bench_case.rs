//! The five-layer benchmark case (skin5) (profiling aid for perf/callgrind, no Python in the way):
//! `cargo run --release -p skinage-mc --example bench_case -- [photons] [corrugated 0/1] [threads] [case] [2d]`.
//! `case` is `skin5` (the default) or `skin400`: the model's default subject (docs/science-notes.md §9b) at
//! 400 nm as `skinage.pipeline.profile` builds it, where photons die near the junction and its
//! cost is highest (docs/transport.md); its phases are left at zero, which the cost does not
//! depend on. A `case` ending in `.mci` runs every run of that MCML file, `photons` shared among
//! them, with the junction of the model's default subject (A `SUBJECT_DEJ_AMPLITUDE_MM`, Λ 0.15 mm) below layer 2
//! when corrugated: with the file of `skinage mci --depth-bins 20`, the whole profile's workload.
//! `2d` records MCML's 2-D arrays as well (A_rz, Rd_ra, Tt_ra). The line printed ends with a digest
//! of every tally's bits (FNV-1a), so two builds or tracers can be compared bit for bit
//! (scripts/check_native_bits.sh).
use skinage_mc::config::{Grid, RunConfig};
use skinage_mc::mci;
use skinage_mc::RunResult;
use skinage_mc::stack::{Interface, Layer, Stack};

/// The DEJ amplitude of the model's default subject (docs/science-notes.md §9b), mm.
const SUBJECT_DEJ_AMPLITUDE_MM: f64 = 0.0417;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let photons: u64 = a.get(1).map_or(200_000, |s| s.parse().unwrap());
    let corrugated = a.get(2).is_some_and(|s| s == "1");
    let threads: usize = a.get(3).map_or(1, |s| s.parse().unwrap());
    let case = a.get(4).map_or("skin5", String::as_str);
    let two_d = a.get(5).is_some_and(|s| s == "2d");
    if case.ends_with(".mci") {
        return run_file(case, photons, corrugated, threads, two_d);
    }
    let l = |eta, mu_a_per_mm, mu_s_per_mm, thickness_mm| Layer { eta, mu_a_per_mm, mu_s_per_mm, g: 0.0, thickness_mm };
    let (layers, amplitude_mm) = match case {
        "skin5" => (vec![l(1.53, 0.2, 6.0, 0.02), l(1.34, 0.8, 6.0, 0.08), l(1.395, 0.25, 3.5, 0.18), l(1.39, 0.15, 3.0, 1.82), l(1.44, 0.03, 1.5, 5.9)], 0.04),
        "skin400" => (vec![l(1.53, 0.2253, 10.245, 0.02), l(1.34, 5.359, 10.245, 0.08), l(1.395, 3.542, 8.386, 0.18), l(1.39, 1.714, 7.296, 1.82), l(1.44, 2.118, 1.787, 5.9)], SUBJECT_DEJ_AMPLITUDE_MM),
        other => panic!("case {other:?}: expected skin5 or skin400"),
    };
    let dej = if corrugated {
        Interface::Sinusoidal { amplitude_mm, period_x_mm: 0.15, period_y_mm: 0.15, phase_x: 0.0, phase_y: 0.0 }
    } else {
        Interface::Planar
    };
    let stack = Stack::new(layers, 1.0, 1.0, vec![Interface::Planar, dej, Interface::Planar, Interface::Planar]).unwrap();
    let grid = Grid { dz_mm: 0.01, nz: 800, dr_mm: 0.01, nr: 200, na: 1 };
    let mut cfg = RunConfig::new(photons, 1, grid);
    cfg.threads = Some(threads);
    cfg.record_2d = two_d;
    let t = std::time::Instant::now();
    let r = skinage_mc::run(&stack, &cfg).unwrap();
    let s = t.elapsed().as_secs_f64();
    println!("{:.3e} photons/s  Rd {:.6} T {:.6} A {:.6}  digest {:016x}", photons as f64 / s, r.r_diffuse, r.t_total, r.a_total, digest(&r));
}

/// FNV-1a over the bits of every tally of `r`.
fn digest(r: &RunResult) -> u64 {
    let scalars = [r.r_specular, r.r_diffuse, r.r_diffuse_stderr, r.t_total, r.t_total_stderr, r.a_total, r.a_total_stderr, r.a_z_overflow, r.rd_r_overflow, r.tt_r_overflow, r.roulette_gain, r.lost_weight];
    let arrays = [&r.a_layer, &r.a_z_per_mm, &r.rd_r_per_mm2, &r.tt_r_per_mm2, &r.rd_a_per_sr, &r.tt_a_per_sr, &r.a_rz_per_mm3, &r.rd_ra_per_mm2_sr, &r.tt_ra_per_mm2_sr];
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    for x in scalars.iter().chain(arrays.into_iter().flatten()) {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    h
}

fn run_file(path: &str, photons: u64, corrugated: bool, threads: usize, two_d: bool) {
    let runs = mci::parse(&std::fs::read_to_string(path).unwrap()).unwrap();
    let dej = Interface::Sinusoidal { amplitude_mm: SUBJECT_DEJ_AMPLITUDE_MM, period_x_mm: 0.15, period_y_mm: 0.15, phase_x: 0.0, phase_y: 0.0 };
    let (mut seconds, mut rd) = (0.0, 0.0);
    for run in &runs {
        let (planar, grid) = run.to_mm().unwrap();
        let mut interfaces = planar.interfaces().to_vec();
        if corrugated {
            interfaces[1] = dej;
        }
        let stack = Stack::new(planar.layers().to_vec(), planar.eta_above(), planar.eta_below(), interfaces).unwrap();
        let mut cfg = RunConfig::new(photons / runs.len() as u64, 1, grid);
        cfg.threads = Some(threads);
        cfg.record_2d = two_d;
        let t = std::time::Instant::now();
        rd += skinage_mc::run(&stack, &cfg).unwrap().r_diffuse;
        seconds += t.elapsed().as_secs_f64();
    }
    println!("{:.3e} photons/s  {} runs, sum of Rd {:.9}", photons as f64 / seconds, runs.len(), rd);
}
