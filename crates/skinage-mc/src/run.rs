//! Running photons: fixed-size batches, traced in parallel and folded in batch order; every photon
//! draws from its own random stream, keyed by (seed, photon index) (rng.rs), so the same seed gives
//! the same bits at any thread count and any chunking of the batches.

use std::sync::atomic::AtomicBool;
use std::sync::Mutex;

use rayon::prelude::*;

use crate::config::RunConfig;
use crate::error::InputError;
use crate::medium::Medium;
use crate::lanes;
use crate::photon::Roulette;
use crate::result::RunResult;
use crate::stack::Stack;
use crate::tally::Tally;

/// Photons per batch. The last batch of a run may be smaller.
pub const BATCH_PHOTONS: u64 = 10_000;
/// Memory allowed for the tallies of batches traced at the same time (bytes).
const GROUP_MEMORY_BYTES: usize = 256 << 20;
/// Batches in flight per thread when memory allows (evens out unequal batch times).
const BATCHES_PER_THREAD: usize = 4;

/// A run in progress: trace batches in chunks with [`Accumulator::run_batches`] and read the
/// result of the finished batches at any time with [`Accumulator::result`].
pub struct Accumulator {
    medium: Medium,
    cfg: RunConfig,
    total: Tally,
    batches_done: u64,
    pool: Option<rayon::ThreadPool>,
    tracer: lanes::Tracer,
    /// Tallies of folded batches, zeroed and reused by later ones (`Tally::reset`).
    spare: Mutex<Vec<Tally>>,
}

impl Accumulator {
    /// Validates the configuration and prepares the stack. The tracer is `cfg.tracer`; where that is
    /// `Auto`, the one the environment variable `SKINAGE_TRACER` names ([`lanes::Tracer::from_env`];
    /// for benchmarks), else the processor's widest lane tracer.
    pub fn new(stack: &Stack, cfg: &RunConfig) -> Result<Self, InputError> {
        cfg.validate()?;
        let tracer = if cfg.tracer == lanes::Tracer::Auto { lanes::Tracer::from_env()? } else { cfg.tracer };
        let medium = Medium::new(stack)?;
        let pool = match cfg.threads {
            None => None,
            Some(n) => Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .build()
                    .map_err(|e| InputError::out_of_range("threads", n, format!("a count the system can start ({e})")))?,
            ),
        };
        let total = Tally::new(cfg.grid, medium.n_layers(), cfg.record_2d, cfg.record_exits);
        Ok(Self { medium, cfg: cfg.clone(), total, batches_done: 0, pool, tracer, spare: Mutex::new(Vec::new()) })
    }

    /// Number of batches of the whole run: ⌈photons / BATCH_PHOTONS⌉.
    pub fn n_batches(&self) -> u64 {
        self.cfg.photons.div_ceil(BATCH_PHOTONS)
    }

    /// Batches finished so far (always the first ones).
    pub fn batches_done(&self) -> u64 {
        self.batches_done
    }

    /// Traces batches `first .. first + n` and folds them in. `first` must be the number of
    /// batches already done (batches are folded in index order). Setting `stop` (from any thread)
    /// interrupts the work within milliseconds: the batches in flight are dropped, those folded
    /// before stay, and the call returns `Ok(false)`; `Ok(true)` when all n batches are folded.
    pub fn run_batches(&mut self, first: u64, n: u64, stop: &AtomicBool) -> Result<bool, InputError> {
        if first != self.batches_done {
            return Err(InputError::out_of_range("first", first, format!("{} (the next batch to run)", self.batches_done)));
        }
        let end = first.checked_add(n).filter(|&e| e <= self.n_batches());
        let Some(end) = end else {
            return Err(InputError::out_of_range("n", n, format!("[0, {}] (batches left)", self.n_batches() - first)));
        };
        let threads = self.pool.as_ref().map_or_else(rayon::current_num_threads, |p| p.current_num_threads());
        let per_batch = self.total.bytes().max(1);
        let group = (threads * BATCHES_PER_THREAD).min(GROUP_MEMORY_BYTES / per_batch).max(1) as u64;
        let mut k = first;
        while k < end {
            let hi = (k + group).min(end);
            let Some(tallies) = self.trace_group(k, hi, stop) else {
                return Ok(false);
            };
            // Folded in batch order, the cells shared among the run's threads (`Tally::fold_all`).
            let (total, pool) = (&mut self.total, &self.pool);
            match pool {
                Some(pool) => pool.install(|| total.fold_all(&tallies)),
                None => total.fold_all(&tallies),
            }
            self.spare.lock().unwrap_or_else(|e| e.into_inner()).extend(tallies);
            self.batches_done = hi;
            k = hi;
        }
        Ok(true)
    }

    /// Per-photon result of the batches done so far.
    pub fn result(&self) -> RunResult {
        self.total.to_result(self.medium.r_specular)
    }

    /// The tallies of batches lo .. hi, or None when `stop` interrupted any of them.
    fn trace_group(&self, lo: u64, hi: u64, stop: &AtomicBool) -> Option<Vec<Tally>> {
        let work = || (lo..hi).into_par_iter().map(|k| self.trace_batch(k, stop)).collect();
        match &self.pool {
            Some(pool) => pool.install(work),
            None => work(),
        }
    }

    /// Traces batch `k`, photons k·BATCH_PHOTONS onwards, through the photon lanes (lanes.rs):
    /// photon i draws from stream (seed, i), so the batch's result depends on (seed, k) only.
    fn trace_batch(&self, k: u64, stop: &AtomicBool) -> Option<Tally> {
        let cfg = &self.cfg;
        let photons = BATCH_PHOTONS.min(cfg.photons - k * BATCH_PHOTONS);
        let roulette = Roulette { weight_threshold: cfg.weight_threshold, chance: cfg.roulette_chance };
        let spare = self.spare.lock().unwrap_or_else(|e| e.into_inner()).pop();
        let mut tally = match spare {
            Some(mut t) => {
                t.reset();
                t
            }
            None => Tally::new(cfg.grid, self.medium.n_layers(), cfg.record_2d, cfg.record_exits),
        };
        lanes::trace_batch_with(self.tracer, &self.medium, roulette, cfg.seed, k * BATCH_PHOTONS, photons, &mut tally, stop).then_some(tally)
    }
}

/// Traces `cfg.photons` photons through `stack` and returns the per-photon tallies.
pub fn run(stack: &Stack, cfg: &RunConfig) -> Result<RunResult, InputError> {
    let mut acc = Accumulator::new(stack, cfg)?;
    acc.run_batches(0, acc.n_batches(), &AtomicBool::new(false))?;
    Ok(acc.result())
}
