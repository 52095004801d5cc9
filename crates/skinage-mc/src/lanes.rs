//! Photon lanes: `L` = 16 packets of one batch stepped together, in structure-of-arrays form and
//! without branches on the common path, so that the compiler vectorises it (AVX-512 or AVX2
//! chosen at run time) and no unpredictable branch is taken per step.
//!
//! [WJ92] MCML manual (Wang & Jacques), ch. 3 (hop, drop, spin, boundaries, roulette).
//!
//! One step of every lane computes, with selects instead of branches: from the free path (drawn
//! at launch and after each scattering), the distances to the two surfaces of the lane's layer (a
//! plane by MCML's formula, a sinusoid by the root search of interface.rs, made for eight packets at a time
//! through the search queue described at [`Lanes`]), the absorption along the
//! segment (weight, deposit site), the move, the new direction after scattering, and the Fresnel
//! choice with the local normal; a packet transmitted into the next layer takes that layer's index
//! (every coefficient is read per step from tables by layer). Every rule is the function the
//! scalar tracer (photon.rs) applies to one packet in double precision (rules.rs, phase.rs,
//! fresnel.rs, interface.rs), here applied to the kernel's sixteen lanes; only rare events (an
//! escape, roulette, the end of a packet) are then handled lane by lane. A step whose interface
//! search does not settle within a few iterations (a near-tangent ray), or that has no end, is
//! traced by the scalar [`crate::photon::step`] instead, on the packet's own random stream.
//!
//! Precision. Double (f64): positions, weights and every weight sum, the interface search and the
//! length of a step that ends on a sinusoid, the deposit sites, every tally. Single (f32, one
//! 512-bit vector for all 16 lanes): directions, free paths, the distance to a plane, the layer's
//! coefficients, the elementary functions (free-path logarithm, 1 − e^(−μa d), the deposit-site
//! logarithm, the azimuth's cosine and sine), the spin and the Fresnel choice. These carry
//! relative errors of a few 1e-7 (fastmath.rs tests): they move any tally by about that fraction,
//! far below its statistical error, while positions do not drift (each move is made in f64), a
//! packet reaching a plane is put exactly on it, and the energy bookkeeping stays exact (the
//! weight tallied as absorbed is the weight the packet loses, both f64). Directions are
//! renormalised after a Henyey–Greenstein rotation, which uses sin θ = √(ux² + uy²) rather than
//! √(1 − uz²) (accurate near ±z in single precision; phase.rs). Uniforms have 23 random bits; the free path
//! −ln(1 − ξ) is therefore at most 15.9 mean free paths (a tail of probability 1.2e-7 per step).
//!
//! Determinism: every photon draws from its own stream (seed, photon index) (rng.rs), whose state
//! a lane holds while it holds the packet and a parked packet keeps in its slot; each step takes
//! one block of six uniforms from it, however the step is scheduled (the block is drawn after the
//! search queue has parked packets and refilled their lanes, so a parked packet draws it where it
//! resumes).
//! The lanes of a batch are stepped in a fixed order, the search queue's order is fixed, and the
//! elementary functions are exact-operation polynomials (fastmath.rs), so a batch gives the same
//! bits on any thread and with any of the vector instruction sets.

// Index loops over the lanes are the form the compiler maps onto single vector instructions.
#![allow(clippy::needless_range_loop)]

use crate::fresnel::{reflectance_cos, turn};
#[cfg(target_arch = "x86_64")]
use crate::avx2::{YMask, YMask16, Y16, Y8};
#[cfg(target_arch = "x86_64")]
use crate::avx512::{ZMask, ZMask16, Z16, Z8};
use crate::interface::{plane_distance, Search, Sheet, Surface};
use crate::medium::Medium;
use crate::phase::{spin, spin_isotropic, G_ISOTROPIC};
use crate::photon::{step, Photon, Roulette, MAX_SEGMENTS};
use crate::rng::{next, stream_state, unit, PhotonRng, BLOCK};
use crate::rules::{absorption, distance_to_scatter, free_path, free_path_left, roulette};
use crate::simd::{Real, D16, F8, L, M8, N16, S16, U8, V16, W};
use crate::tally::{PhotonSums, Tally};
use std::sync::atomic::{AtomicBool, Ordering};

/// Iterations of the queue's joint interface search; a packet not settled by then (a near-tangent
/// ray) finishes its step in the scalar tracer, so the other packets do not wait for it. 16 rather
/// than fewer: a scalar step costs more than the extra vector iterations (issue-3 corrugated
/// benchmark, measured when each step searched in place).
/// (0 hands every step near a sinusoid to the scalar tracer: the cross-check in the tests.)
const LANE_SEARCH_ITERATIONS: usize = 16;

/// The layers' coefficients and surfaces as tables by layer, which every step reads per lane
/// (a lane's layer is all that changes when it crosses an interface). Single-precision tables are
/// padded to at least `L` entries (for a look-up by permutation when there are at most `L` layers).
struct LayerTable {
    n: usize,
    mu_a: Vec<f32>,
    inv_mu_a: Vec<f32>,
    mu_s: Vec<f32>,
    inv_mu_s: Vec<f32>,
    g: Vec<f32>,
    /// η = n_layer / n_beyond at the top and at the bottom.
    eta_up: Vec<f32>,
    eta_down: Vec<f32>,
    /// 1 where the top (bottom) surface of the layer is a sinusoid, else 0.
    top_sinusoid: Vec<f32>,
    bot_sinusoid: Vec<f32>,
    /// Depth range [z̄ − A, z̄ + A] (mm) of the surface at the top (bottom) of each layer, lower and
    /// upper end, for the test of which steps may meet a sinusoid.
    top_band: [Vec<f32>; 2],
    bot_band: [Vec<f32>; 2],
    /// Depth (mm) of each surface's plane (surface l is the top of layer l and the bottom of
    /// layer l − 1), for the plane ahead of a lane: entry layer + 1 going down, else entry layer.
    z_surface: Vec<f64>,
    /// The surfaces as sheets (a plane as a sheet of zero amplitude, never searched): surface l is
    /// the top of layer l and the bottom of layer l − 1.
    sheet: Sheet<Vec<f64>>,
    /// The only sinusoid, when there is one (then every lane that searches searches it).
    sole_sinusoid: Option<Sheet<f64>>,
    /// Whether any surface is a sinusoid (else no step is ever parked).
    any_sinusoid: bool,
}

impl LayerTable {
    fn new(m: &Medium) -> Self {
        let n = m.n_layers();
        let pad = |v: Vec<f64>| padded(v.iter().map(|&x| x as f32).collect());
        let per_layer = |f: &dyn Fn(usize) -> f64| (0..n).map(f).collect::<Vec<f64>>();
        let layer = |l: usize| &m.layers[l];
        let sinusoid = |s: usize| if matches!(m.surfaces[s], Surface::Sinusoid { .. }) { 1.0 } else { 0.0 };
        let sheets: Vec<Sheet<f64>> = m.surfaces.iter().map(sheet).collect();
        let field = |f: fn(&Sheet<f64>) -> f64| padded(sheets.iter().map(f).collect::<Vec<f64>>());
        let sinusoids: Vec<Sheet<f64>> = m.surfaces.iter().filter(|s| matches!(s, Surface::Sinusoid { .. })).map(sheet).collect();
        LayerTable {
            n,
            mu_a: pad(per_layer(&|l| layer(l).mu_a)),
            inv_mu_a: pad(per_layer(&|l| layer(l).inv_mu_a)),
            mu_s: pad(per_layer(&|l| layer(l).mu_s)),
            inv_mu_s: pad(per_layer(&|l| layer(l).inv_mu_s)),
            g: pad(per_layer(&|l| layer(l).phase.g())),
            eta_up: pad(per_layer(&|l| layer(l).eta / m.eta_beyond(l, m.boundaries(l)[0]))),
            eta_down: pad(per_layer(&|l| layer(l).eta / m.eta_beyond(l, m.boundaries(l)[1]))),
            top_sinusoid: pad(per_layer(&sinusoid)),
            bot_sinusoid: pad(per_layer(&|l| sinusoid(l + 1))),
            top_band: [pad(per_layer(&|l| m.surfaces[l].band().0)), pad(per_layer(&|l| m.surfaces[l].band().1))],
            bot_band: [pad(per_layer(&|l| m.surfaces[l + 1].band().0)), pad(per_layer(&|l| m.surfaces[l + 1].band().1))],
            z_surface: padded(m.surfaces.iter().map(|s| s.band().0).collect()),
            sheet: Sheet {
                z_mean: field(|s| s.z_mean),
                amplitude: field(|s| s.amplitude),
                kx: field(|s| s.kx),
                ky: field(|s| s.ky),
                phase_x: field(|s| s.phase_x),
                phase_y: field(|s| s.phase_y),
            },
            sole_sinusoid: if sinusoids.len() == 1 { Some(sinusoids[0]) } else { None },
            any_sinusoid: !sinusoids.is_empty(),
        }
    }
}

/// `v` padded with zeros to `W` = 8 entries when it has at most eight (a table the register
/// kernels look up with one permutation per register), else to at least `L` = 16.
fn padded<T: Copy + Default>(mut v: Vec<T>) -> Vec<T> {
    v.resize(if v.len() <= W { W } else { v.len().max(L) }, T::default());
    v
}

/// A surface as a sheet (a plane as a sheet of zero amplitude, never searched).
fn sheet(s: &Surface) -> Sheet<f64> {
    match *s {
        Surface::Plane { z_mm } => Sheet { z_mean: z_mm, amplitude: 0.0, kx: 0.0, ky: 0.0, phase_x: 0.0, phase_y: 0.0 },
        Surface::Sinusoid { z_mean_mm, amplitude_mm, kx, ky, phase_x, phase_y } => {
            Sheet { z_mean: z_mean_mm, amplitude: amplitude_mm, kx, ky, phase_x, phase_y }
        }
    }
}

/// Per half of the lanes, the sheets of surfaces `surface` (one index per lane; read only where
/// that surface is a sinusoid).
#[inline(always)]
unsafe fn lookup_sheets<K: Kernel>(t: &LayerTable, surface: &V16) -> [Sheet<F8>; 2] {
    if let Some(s) = t.sole_sinusoid {
        let c = F8::splat;
        return [Sheet { z_mean: c(s.z_mean), amplitude: c(s.amplitude), kx: c(s.kx), ky: c(s.ky), phase_x: c(s.phase_x), phase_y: c(s.phase_y) }; 2];
    }
    let f = |v: &[f64]| unsafe { K::lookup_wide(v, surface) };
    let (z, a, kx, ky, px, py) = (f(&t.sheet.z_mean), f(&t.sheet.amplitude), f(&t.sheet.kx), f(&t.sheet.ky), f(&t.sheet.phase_x), f(&t.sheet.phase_y));
    [0, 1].map(|h| Sheet { z_mean: z.half(h), amplitude: a.half(h), kx: kx.half(h), ky: ky.half(h), phase_x: px.half(h), phase_y: py.half(h) })
}

/// Per-lane outcome of the vector part of a step.
struct Outcome {
    /// Length of the step (mm).
    d: D16,
    cos_t: S16,
    /// The uniform of the roulette, for the lanes below the threshold.
    xi_roulette: S16,
    up: N16,
    scalar: N16,
    /// Lanes that leave the tissue this step.
    escapes: N16,
    /// Lanes (bit j for lane j) that entered the next layer this step, and every lane's layer
    /// during the step.
    crossed: u32,
    left: V16,
    /// Lanes below the roulette threshold (not escaping).
    low: N16,
    /// Lanes (bit j for lane j) whose segment deposits absorbed weight (live, absorbing layer).
    deposit: u32,
    /// Lanes (bit j for lane j) needing a look one by one: scalar steps, crossings, roulette, the
    /// segment limit.
    rare: u32,
}

/// What the interface search found for a packet: the exact distances (mm) to the top and bottom
/// surfaces of its layer (the plane's distance, or infinity, where a surface was not crossed), the
/// unit normal at each crossing oriented along the travel and its cosine of incidence (top,
/// bottom; [`Sheet::normal_from_trig`]), and whether the search did not settle (the step then goes
/// to the scalar tracer).
#[derive(Default)]
struct Found {
    top: f64,
    bot: f64,
    normal: [[f64; 3]; 2],
    cos: [f64; 2],
    unsettled: bool,
}

/// A packet taken out of its lane because its step may meet a sinusoid: its state, the step's
/// distances as the lanes computed them (single precision: to the scattering site and to the
/// planes, infinite toward a sinusoid), and, once searched, what the search found. (In a free
/// slot, `sums` is a spare buffer.)
#[derive(Default)]
struct Parked {
    pos: [f64; 3],
    u: [f32; 3],
    w: f64,
    /// The step's free path (the search is made for it).
    free_path: f32,
    layer: u32,
    segments: u32,
    absorbed: f64,
    absorbed_in_layer: f64,
    sums: PhotonSums,
    /// The packet's generator state (its step's block is drawn when it resumes).
    rng: [u64; 4],
    to_scatter: f32,
    to_top: f32,
    to_bot: f32,
    found: Found,
}

/// The packets of one batch in flight, one per lane, with their layers' constants per lane.
///
/// The search queue. A step that may meet a sinusoid needs the root search of interface.rs,
/// whose rounds are a chain of dependent operations: an eight-lane search costs about as much as
/// a one-lane one. Searched where they arise, steps near the junction filled the eight lanes of a
/// search call with fewer than two packets on average (docs/transport.md). So such a packet is
/// parked (`waiting`) before its step, its lane takes another packet, and the waiting packets are
/// searched eight at a time; they are then `ready` and take the next free lanes, where their step
/// completes with what the search found. A free lane takes a ready packet first, then a new
/// photon; when neither is left the waiting packets are searched however few. The result for
/// each packet is the same as searching it in place: its generator state goes with it, and the
/// step's block of uniforms is drawn after the parking, from the stream of the packet each lane
/// then holds.
struct Lanes<'m> {
    m: &'m Medium,
    table: LayerTable,
    roulette: Roulette,
    /// Every layer scatters isotropically (the spin needs no rotation).
    isotropic: bool,
    pos: [D16; 3],
    u: [S16; 3],
    w: D16,
    free_path: S16,
    /// Rounds of the vector interface search before a lane goes scalar.
    search_iterations: usize,
    /// Each lane's layer.
    layer: V16,
    /// Segments travelled, and weight absorbed by each packet, in all and in its current layer
    /// (handed to the tally when it leaves the layer).
    segments: V16,
    absorbed: D16,
    absorbed_in_layer: D16,
    active: N16,
    /// Lanes holding a packet back from the search queue, and what its search found.
    searched: N16,
    found_top: D16,
    found_bot: D16,
    found_normal: [[D16; 3]; 2],
    found_cos: [D16; 2],
    found_unsettled: N16,
    /// Lanes whose packet met the sole sinusoid in its last step and sits on it, and the
    /// surface's slopes ∂z/∂x, ∂z/∂y there (for [`k_leaving`]).
    on_sheet: N16,
    sheet_slope: [S16; 2],
    /// Parked packets in place: `waiting` lists the slots of those not yet searched (fewer than
    /// `W`), `ready` of those searched and waiting for a lane, `free` the empty ones.
    slots: Vec<Parked>,
    waiting: Vec<usize>,
    ready: Vec<usize>,
    free: Vec<usize>,
    records_paths: bool,
    /// The run's seed and the index of the batch's first photon (rng.rs: photon streams).
    seed: u64,
    first_photon: u64,
    /// Generator states of the packets in lanes 0–7 and 8–15.
    rng: [[U8; 4]; 2],
    sums: Vec<PhotonSums>,
}

impl<'m> Lanes<'m> {
    /// The lanes of a batch whose first photon is photon `first_photon` of the run.
    fn new(m: &'m Medium, roulette: Roulette, seed: u64, first_photon: u64, search_iterations: usize, tally: &Tally) -> Self {
        let rng = [[U8([0; W]); 4]; 2]; // each packet's own, set at launch
        let (z, zd) = (S16::splat(0.0), D16::splat(0.0));
        let no = N16([0; L]);
        Self {
            m,
            table: LayerTable::new(m),
            roulette,
            isotropic: m.layers.iter().all(|l| l.phase.g().abs() < G_ISOTROPIC),
            pos: [zd; 3],
            u: [z; 3],
            w: zd,
            free_path: z,
            search_iterations,
            layer: V16([0; L]),
            segments: V16([0; L]),
            absorbed: zd,
            absorbed_in_layer: zd,
            active: no,
            searched: no,
            found_top: zd,
            found_bot: zd,
            found_normal: [[zd; 3]; 2],
            found_cos: [zd; 2],
            found_unsettled: no,
            on_sheet: no,
            sheet_slope: [z; 2],
            slots: Vec::new(),
            waiting: Vec::with_capacity(W),
            ready: Vec::new(),
            free: Vec::new(),
            records_paths: !tally.new_photon(m.n_layers()).path_is_empty(),
            seed,
            first_photon,
            rng,
            sums: (0..L).map(|_| tally.new_photon(m.n_layers())).collect(),
        }
    }

    /// Starts photon `n` of the batch in lane `j`, with its own stream [WJ92 ch. 3, "launching"].
    #[inline(always)]
    fn launch(&mut self, j: usize, n: u64) {
        if self.records_paths && self.sums[j].path_is_empty() {
            // The lane's buffer went to a new parking slot.
            self.sums[j] = PhotonSums::new(self.m.n_layers());
        }
        let mut sums = std::mem::take(&mut self.sums[j]);
        sums.reset();
        let mut p = Photon::launch(self.m, sums);
        self.set_rng(j, stream_state(self.seed, self.first_photon + n));
        // The first free path now, from the photon's own stream (each lane holds its packet's free
        // path before the step: the search queue parks a packet by it).
        p.free_path = self.with_rng(j, |_, rng| rng.free_path());
        self.store(j, p);
        self.active.0[j] = u32::MAX;
    }

    /// Ends the packet in lane j: its sums go to the tally, and the lane falls idle.
    #[inline(always)]
    fn close(&mut self, j: usize, tally: &mut Tally) {
        self.leave_layer(j, tally);
        self.sums[j].add_absorbed(self.absorbed.0[j]);
        self.absorbed.0[j] = 0.0;
        tally.close_photon(&self.sums[j]);
        self.active.0[j] = 0;
    }

    /// Lane j (idle, or its packet just parked) takes its next packet: a ready one, else a new
    /// photon while any of the batch's `photons` is left (`launched` counts them), else, when
    /// packets are waiting, those are searched now and the lane takes one; else it stays idle.
    /// Returns a ready packet's step (free path, distances to the scattering site, top and bottom
    /// surfaces), else `None`.
    ///
    /// # Safety
    /// The processor must have the instruction set that `K` uses.
    #[inline(always)]
    unsafe fn refill<K: Kernel>(&mut self, j: usize, photons: u64, launched: &mut u64) -> Option<[f32; 4]> {
        if self.ready.is_empty() && *launched == photons && !self.waiting.is_empty() {
            // SAFETY: the caller guarantees K's instruction set.
            unsafe { self.search_waiting::<K>() };
        }
        if let Some(i) = self.ready.pop() {
            return Some(self.unpark(j, i));
        }
        if *launched < photons {
            self.launch(j, *launched);
            *launched += 1;
        }
        None
    }

    /// Parks the packet of lane j before its step, with the step's free path and distances
    /// (module docs of [`Lanes`]); eight waiting are searched at once. The lane is left empty.
    ///
    /// # Safety
    /// The processor must have the instruction set that `K` uses.
    #[inline(always)]
    unsafe fn park<K: Kernel>(&mut self, j: usize, free_path: f32, to_scatter: f32, to_top: f32, to_bot: f32) {
        let i = self.free.pop().unwrap_or_else(|| {
            self.slots.push(Parked::default());
            self.slots.len() - 1
        });
        let q = &mut self.slots[i];
        q.pos = [self.pos[0].0[j], self.pos[1].0[j], self.pos[2].0[j]];
        q.u = [self.u[0].0[j], self.u[1].0[j], self.u[2].0[j]];
        (q.w, q.free_path, q.layer, q.segments) = (self.w.0[j], free_path, self.layer.0[j], self.segments.0[j]);
        (q.absorbed, q.absorbed_in_layer) = (self.absorbed.0[j], self.absorbed_in_layer.0[j]);
        (q.to_scatter, q.to_top, q.to_bot) = (to_scatter, to_top, to_bot);
        q.rng = std::array::from_fn(|k| self.rng[j / W][k].0[j % W]);
        std::mem::swap(&mut q.sums, &mut self.sums[j]);
        (self.absorbed.0[j], self.absorbed_in_layer.0[j]) = (0.0, 0.0);
        self.active.0[j] = 0;
        self.waiting.push(i);
        if self.waiting.len() == W {
            // SAFETY: the caller guarantees K's instruction set.
            unsafe { self.search_waiting::<K>() };
        }
    }

    /// The searched packet of slot i into lane j, with what its search found; returns its step as
    /// [`Lanes::refill`] does.
    #[inline(always)]
    fn unpark(&mut self, j: usize, i: usize) -> [f32; 4] {
        let q = &mut self.slots[i];
        for k in 0..3 {
            self.pos[k].0[j] = q.pos[k];
            self.u[k].0[j] = q.u[k];
        }
        (self.w.0[j], self.free_path.0[j], self.layer.0[j], self.segments.0[j]) = (q.w, q.free_path, q.layer, q.segments);
        (self.absorbed.0[j], self.absorbed_in_layer.0[j]) = (q.absorbed, q.absorbed_in_layer);
        std::mem::swap(&mut q.sums, &mut self.sums[j]);
        let state = q.rng;
        let f = &q.found;
        (self.found_top.0[j], self.found_bot.0[j]) = (f.top, f.bot);
        for s in 0..2 {
            for k in 0..3 {
                self.found_normal[s][k].0[j] = f.normal[s][k];
            }
            self.found_cos[s].0[j] = f.cos[s];
        }
        self.found_unsettled.0[j] = if f.unsettled { u32::MAX } else { 0 };
        self.on_sheet.0[j] = 0;
        self.searched.0[j] = u32::MAX;
        self.active.0[j] = u32::MAX;
        self.set_rng(j, state);
        self.free.push(i);
        let q = &self.slots[i];
        [q.free_path, q.to_scatter, q.to_top, q.to_bot]
    }

    /// The waiting packets (at most `W`) searched in one vector search; they become ready.
    ///
    /// # Safety
    /// The processor must have the instruction set that `K` uses.
    #[inline(always)]
    unsafe fn search_waiting<K: Kernel>(&mut self) {
        let zero = F8::splat(0.0);
        let (mut p, mut u, mut ts, mut top, mut bot) = ([zero; 3], [zero; 3], zero, zero, zero);
        let (mut on_top, mut on_bot) = (M8([0; W]), M8([0; W]));
        let mut layer = V16([0; L]);
        let flag = |b: bool| if b { u64::MAX } else { 0 };
        for (n, &i) in self.waiting.iter().enumerate() {
            let q = &self.slots[i];
            for k in 0..3 {
                p[k].0[n] = q.pos[k];
                u[k].0[n] = f64::from(q.u[k]);
            }
            (ts.0[n], top.0[n], bot.0[n]) = (f64::from(q.to_scatter), f64::from(q.to_top), f64::from(q.to_bot));
            layer.0[n] = q.layer;
            let l = q.layer as usize;
            (on_top.0[n], on_bot.0[n]) = (flag(self.table.top_sinusoid[l] > 0.5), flag(self.table.bot_sinusoid[l] > 0.5));
        }
        // SAFETY: the caller guarantees K's instruction set.
        let f = unsafe {
            let (top_sheet, bot_sheet) = (lookup_sheets::<K>(&self.table, &layer), lookup_sheets::<K>(&self.table, &layer.wrapping_add(V16([1; L]))));
            search::<K>([&top_sheet[0], &bot_sheet[0]], p, u, ts, [top, bot], [on_top, on_bot], self.search_iterations)
        };
        for (n, &i) in self.waiting.iter().enumerate() {
            let q = &mut self.slots[i].found;
            (q.top, q.bot, q.unsettled) = (f.top.0[n], f.bot.0[n], f.unsettled.get(n));
            for s in 0..2 {
                for k in 0..3 {
                    q.normal[s][k] = f.normal[s][k].0[n];
                }
                q.cos[s] = f.cos[s].0[n];
            }
        }
        self.ready.extend_from_slice(&self.waiting);
        self.waiting.clear();
    }

    /// Lane j's absorption in its layer goes to the tally.
    #[inline(always)]
    fn leave_layer(&mut self, j: usize, tally: &mut Tally) {
        tally.absorb_in_layer(self.layer.0[j] as usize, self.absorbed_in_layer.0[j]);
        self.absorbed_in_layer.0[j] = 0.0;
    }

    /// Lane j as a scalar packet (its sums moved out) and back.
    fn load(&mut self, j: usize) -> Photon {
        Photon {
            pos: self.pos.map(|v| v.0[j]),
            u: self.u.map(|v| f64::from(v.0[j])),
            w: self.w.0[j],
            layer: self.layer.0[j] as usize,
            free_path: f64::from(self.free_path.0[j]),
            segments: u64::from(self.segments.0[j]),
            sums: std::mem::take(&mut self.sums[j]),
        }
    }

    fn store(&mut self, j: usize, p: Photon) {
        for k in 0..3 {
            self.pos[k].0[j] = p.pos[k];
            self.u[k].0[j] = p.u[k] as f32;
        }
        self.w.0[j] = p.w;
        self.free_path.0[j] = p.free_path as f32;
        self.segments.0[j] = p.segments.min(u64::from(u32::MAX)) as u32;
        self.sums[j] = p.sums;
        self.layer.0[j] = p.layer as u32;
        self.on_sheet.0[j] = 0;
    }

    /// One step of lane j by the scalar tracer, on the packet's own stream; a packet that
    /// scattered draws its next free path, as the lanes do. Returns whether the packet lives on.
    fn step_scalar(&mut self, j: usize, tally: &mut Tally) -> bool {
        self.leave_layer(j, tally);
        let mut p = self.load(j);
        let alive = self.with_rng(j, |l, rng| {
            let alive = step(l.m, l.roulette, &mut p, rng, tally);
            if alive && p.free_path == 0.0 {
                p.free_path = rng.free_path();
            }
            alive
        });
        self.store(j, p);
        alive
    }

    /// Lane j's generator state set to `state`.
    #[inline(always)]
    fn set_rng(&mut self, j: usize, state: [u64; 4]) {
        for k in 0..4 {
            self.rng[j / W][k].0[j % W] = state[k];
        }
    }

    /// `f` with lane j's random stream as a scalar generator, which then goes back to the lane.
    #[inline(always)]
    fn with_rng<T>(&mut self, j: usize, f: impl FnOnce(&mut Self, &mut PhotonRng) -> T) -> T {
        let (h, i) = (j / W, j % W);
        let mut rng = PhotonRng(self.rng[h].map(|s| s.0[i]));
        let out = f(self, &mut rng);
        for k in 0..4 {
            self.rng[h][k].0[i] = rng.0[k];
        }
        out
    }

    /// The per-lane part of a step after its deposits ([`k_step`]): paths, then the lanes with
    /// rare events one by one; a lane whose packet ended takes the next packet ([`Lanes::refill`]).
    ///
    /// # Safety
    /// The processor must have the instruction set that `K` uses.
    #[inline(always)]
    unsafe fn finish_lanes<K: Kernel>(&mut self, o: &Outcome, photons: u64, launched: &mut u64, tally: &mut Tally) {
        if self.records_paths {
            for j in 0..L {
                if self.active.get(j) && !o.scalar.get(j) {
                    self.sums[j].add_path(o.left.0[j] as usize, o.d.0[j]);
                }
            }
        }
        // Packets that entered another layer hand over what they absorbed in the one they left.
        let mut crossed = o.crossed;
        while crossed != 0 {
            let j = crossed.trailing_zeros() as usize;
            crossed &= crossed - 1;
            tally.absorb_in_layer(o.left.0[j] as usize, self.absorbed_in_layer.0[j]);
            self.absorbed_in_layer.0[j] = 0.0;
        }
        let mut rare = o.rare;
        while rare != 0 {
            let j = rare.trailing_zeros() as usize;
            rare &= rare - 1;
            let alive = if o.scalar.get(j) { self.step_scalar(j, tally) } else { self.finish_rare(j, o, tally) };
            if !alive {
                self.close(j, tally);
                // SAFETY: the caller guarantees K's instruction set.
                unsafe { self.refill::<K>(j, photons, launched) };
            }
        }
    }

    /// The rare events of a lane whose step the vector part completed: an escape, roulette, the
    /// segment limit. Returns whether the packet lives on.
    #[inline(always)]
    fn finish_rare(&mut self, j: usize, o: &Outcome, tally: &mut Tally) -> bool {
        if o.escapes.get(j) {
            let (x, y, w, cos_t) = (self.pos[0].0[j], self.pos[1].0[j], self.w.0[j], f64::from(o.cos_t.0[j]));
            if o.up.get(j) {
                tally.reflect(&mut self.sums[j], x, y, cos_t, w);
            } else {
                tally.transmit(&mut self.sums[j], x, y, cos_t, w);
            }
            return false;
        }
        if o.low.get(j) {
            let (lives, change, w) = roulette(self.w.0[j], f64::from(o.xi_roulette.0[j]), self.roulette.chance);
            self.sums[j].add_roulette(change);
            if !lives {
                return false;
            }
            self.w.0[j] = w;
        }
        if u64::from(self.segments.0[j]) > MAX_SEGMENTS {
            tally.lose(self.w.0[j]);
            return false;
        }
        true
    }
}

/// Where the step of each lane ends: its free path and length (in single precision, and in
/// double precision for the move: exact where a sinusoid is hit); whether it reaches a surface,
/// the top one (`up`) or the bottom one, and whether that is a sinusoid; the depth of the plane
/// hit; and whether the scalar tracer must take the step.
struct Geometry {
    fp: S16,
    d: S16,
    d_wide: D16,
    plane: D16,
    hit: N16,
    up: N16,
    sinusoid: N16,
    scalar: N16,
    /// Where a sinusoid is hit (in any lane): the unit normal there oriented along the travel and
    /// the cosine of incidence (interface.rs).
    normal: Option<([S16; 3], S16)>,
}

/// Absorption along the segment: the weight lost, its deposit site and the weight left.
struct Absorption {
    dw: D16,
    site: [D16; 3],
    w: D16,
}

/// Direction after the step and the Fresnel outcome at the plane.
struct Turn {
    u: [S16; 3],
    cos_t: S16,
    transmit: N16,
}

/// Six uniforms per lane, one per use (the free path after a scattering, absorption site, cos θ,
/// azimuth, Fresnel, roulette), each lane from its packet's stream: [`PhotonRng::block`] for
/// sixteen lanes at once (the two 32-bit halves of three draws), drawn every step, used or not.
#[inline(always)]
fn k_draw(rng: &mut [[U8; 4]; 2]) -> [S16; BLOCK] {
    let mut xi = [S16::splat(0.0); BLOCK];
    for k in 0..3 {
        let [lo, hi] = [next(&mut rng[0]), next(&mut rng[1])];
        xi[2 * k] = unit::<S16>(V16::from_words(lo, hi, false));
        xi[2 * k + 1] = unit::<S16>(V16::from_words(lo, hi, true));
    }
    xi
}

/// The flags of a kernel's single-precision lanes.
type Flags<K> = <<K as Kernel>::R as Real>::Mask;

/// The step before any interface search [WJ92 ch. 3, "step size", "hit boundary"]: the free path,
/// the distance to the scattering site, to the plane ahead (infinite toward a sinusoid or away from
/// the plane), the depth of the plane ahead, which surfaces of each lane's layer are sinusoids, and the lanes
/// to park (bit j for lane j): those whose step may meet a sinusoid and have not been searched.
struct Path<R: Real> {
    fp: R,
    to_scatter: R,
    to_top: R,
    to_bot: R,
    z_plane: D16,
    top_sin: R::Mask,
    bot_sin: R::Mask,
    park: u32,
}

/// [`Path`] of every lane (each holds its free path: drawn at launch and after each scattering).
#[inline(always)]
unsafe fn k_path<K: Kernel>(l: &Lanes) -> Path<K::R> {
    let c = |x: f64| unsafe { K::splat(x) };
    let inf = c(f64::INFINITY);
    let t = &l.table;
    let uz = K::load(&l.u[2]);
    let searched = K::mask(l.searched);
    let fp = K::load(&l.free_path);
    let to_scatter = distance_to_scatter(fp, K::lookup(&t.mu_s, &l.layer), K::lookup(&t.inv_mu_s, &l.layer));
    let (up, down) = (uz.lt(c(0.0)), c(0.0).lt(uz));
    // The plane ahead (the top one when going up), one division for both.
    let (z_plane, top_sin, bot_sin) = k_surfaces::<K>(l, uz);
    let dz = z_plane - l.pos[2];
    let to_plane = plane_distance(K::narrow(&dz), uz);
    let to_top = K::R::select(up & !top_sin, to_plane, inf);
    let to_bot = K::R::select(down & !bot_sin, to_plane, inf);
    if !t.any_sinusoid {
        return Path { fp, to_scatter, to_top, to_bot, z_plane, top_sin, bot_sin, park: 0 };
    }
    // Steps that may meet a sinusoid's band [z̄ − A, z̄ + A] before the scattering site or the
    // plane: the step's depth range in single precision, widened by a margin far above its
    // rounding (1e-5 mm plus 1e-6 of the depths), so that a step said to miss the band certainly
    // does and its search would find no crossing. A NaN (a horizontal ray without end) meets it.
    let z0 = K::narrow(&l.pos[2]);
    let z1 = z0 + uz * to_scatter.min(to_top.min(to_bot));
    let margin = c(1e-5) + c(1e-6) * (z0.abs() + z1.abs());
    let (lo0, hi0, lo1, hi1) = (z0 - margin, z0 + margin, z1 - margin, z1 + margin);
    // (Written out twice: a closure here would be compiled without the tracer's instruction set.)
    let (lo, hi) = (K::lookup(&t.top_band[0], &l.layer), K::lookup(&t.top_band[1], &l.layer));
    let meets_top = !((hi0.lt(lo) & hi1.lt(lo)) | (hi.lt(lo0) & hi.lt(lo1)));
    let (lo, hi) = (K::lookup(&t.bot_band[0], &l.layer), K::lookup(&t.bot_band[1], &l.layer));
    let meets_bot = !((hi0.lt(lo) & hi1.lt(lo)) | (hi.lt(lo0) & hi.lt(lo1)));
    let park = K::mask(l.active) & !searched & ((top_sin & meets_top) | (bot_sin & meets_bot));
    Path { fp, to_scatter, to_top, to_bot, z_plane, top_sin, bot_sin, park: K::bits(park) }
}

/// `path` without the lanes to park that [`k_leaving`] clears. (Apart from [`k_path`]: there its
/// code made the planar steps 5–8 % slower, though they never reach it.)
#[inline(always)]
unsafe fn k_leave<K: Kernel>(l: &Lanes, mut path: Path<K::R>) -> Path<K::R> {
    // (With no vector search rounds every such step goes to the scalar tracer, this one too.)
    if let (Some(sheet), true) = (&l.table.sole_sinusoid, l.search_iterations > 0) {
        let on = path.park & K::bits(K::mask(l.on_sheet));
        if on != 0 {
            let (z0, uz, s) = (K::narrow(&l.pos[2]), K::load(&l.u[2]), path.to_scatter.min(path.to_top.min(path.to_bot)));
            path.park &= !(on & K::bits(k_leaving::<K>(l, sheet, z0, uz, s, path.top_sin)));
        }
    }
    path
}

/// Lanes on the sole sinusoid (`sheet`, taken in single precision: they met it in their last step
/// and were refracted or reflected there) whose step, of length `s` (mm) from depth `z0`, moves away from
/// it and certainly does not meet it again: they need no search, which would find nothing. The
/// clearance h (interface.rs; the sinusoid at the top of a lane's layer where `top`, else at its
/// bottom) is 0 at the start, to the search's 1e-10 mm; its slope there, h' = σ(∂z/∂x ux + ∂z/∂y uy
/// − uz), comes from the surface's slopes at the crossing (`sheet_slope`), and |h''| ≤ M = A(α² + β²)
/// [Surface::first_crossing], so h(t) ≥ h't − Mt²/2 − 1e-10 up to where the step leaves the band
/// [z̄ − A, z̄ + A] (widened by 1e-5 mm). That bound is below the margin only for t < t* ≤
/// 2·margin/h', where the slope h'(t) ≥ h' − Mt is still positive when h'² > 4M·margin, and a
/// crossing needs a negative slope; it is above the margin from t* to the end (concave) if it is
/// there. The margin (1e-6 mm, 1e-6 of the depths and 1e-5 of the bound's terms) covers single
/// precision with a wide factor, and the 1e-10 mm; the slope's own allowance (1e-6 plus 1e-5 of
/// its terms) is taken off it where it must be positive. A NaN clears nothing.
#[inline(always)]
unsafe fn k_leaving<K: Kernel>(l: &Lanes, sheet: &Sheet<f64>, z0: K::R, uz: K::R, s: K::R, top: Flags<K>) -> Flags<K> {
    let c = |x: f64| unsafe { K::splat(x) };
    let (a, kx, ky, z_mean) = (c(sheet.amplitude), c(sheet.kx), c(sheet.ky), c(sheet.z_mean));
    let (ux, uy) = (K::load(&l.u[0]), K::load(&l.u[1]));
    let (gx, gy) = (K::load(&l.sheet_slope[0]), K::load(&l.sheet_slope[1]));
    let sigma = K::R::select(top, c(-1.0), c(1.0));
    let dh = sigma * (gx.mul_add(ux, gy * uy) - uz);
    let (alpha, beta) = (kx * ux, ky * uy);
    let m = a * (alpha * alpha + beta * beta);
    let edge = K::R::select(uz.lt(c(0.0)), z_mean - a - c(1e-5), z_mean + a + c(1e-5));
    let w = ((edge - z0) / uz).min(s);
    let curve = c(0.5) * m * w * w;
    let end = dh * w - curve;
    let scale = (gx * ux).abs() + (gy * uy).abs() + uz.abs();
    let margin = c(1e-6) + c(1e-6) * (z0.abs() + c(sheet.z_mean.abs() + sheet.amplitude)) + c(1e-5) * (scale * w + curve);
    // The slope's own allowance, taken off where the slope must stay positive.
    let slope_margin = c(1e-6) + c(1e-5) * scale;
    let dh_low = dh - slope_margin;
    c(0.0).lt(dh_low) & margin.lt(end) & (c(4.0) * m * margin).lt(dh_low * dh_low)
}

/// Per lane, the depth (mm) of the plane ahead for direction cosine `uz` (the top plane of its
/// layer going up, else the bottom one), and whether the top and bottom surfaces are sinusoids
/// (no lane's, without sinusoids: no look-up).
#[inline(always)]
unsafe fn k_surfaces<K: Kernel>(l: &Lanes, uz: K::R) -> (D16, Flags<K>, Flags<K>) {
    let (t, c) = (&l.table, |x: f64| unsafe { K::splat(x) });
    let down = V16(K::flags(uz.lt(c(0.0))).0.map(|m| !m & 1));
    let z_plane = K::lookup_wide(&t.z_surface, &l.layer.wrapping_add(down));
    if !t.any_sinusoid {
        let none = c(1.0).lt(c(0.0));
        return (z_plane, none, none);
    }
    (z_plane, c(0.5).lt(K::lookup(&t.top_sinusoid, &l.layer)), c(0.5).lt(K::lookup(&t.bot_sinusoid, &l.layer)))
}

/// [`Path`] when no lane needs parking and every lane's free path and distances are known
/// (`step`: as in [`Lanes::refill`]).
#[inline(always)]
unsafe fn k_path_of<K: Kernel>(l: &Lanes, step: &[S16; 4]) -> Path<K::R> {
    let (z_plane, top_sin, bot_sin) = k_surfaces::<K>(l, K::load(&l.u[2]));
    Path { fp: K::load(&step[0]), to_scatter: K::load(&step[1]), to_top: K::load(&step[2]), to_bot: K::load(&step[3]), z_plane, top_sin, bot_sin, park: 0 }
}

/// Where the step of each lane ends, from its [`Path`] and, for a lane back from the search
/// queue, what the search found; a search that did not settle, or a step without end, goes scalar.
#[inline(always)]
unsafe fn k_geometry<K: Kernel>(l: &Lanes, path: &Path<K::R>) -> Geometry {
    let c = |x: f64| unsafe { K::splat(x) };
    let inf = c(f64::INFINITY);
    let (fp, to_scatter, to_top, to_bot, top_sin, bot_sin) = (path.fp, path.to_scatter, path.to_top, path.to_bot, path.top_sin, path.bot_sin);
    let searched = K::mask(l.searched);
    let (hit_top, hit_bot, d, sinusoid, d_wide, normal, open);
    if K::R::any(searched) {
        let exact = [K::select_wide(searched, &l.found_top, &K::widen(to_top)), K::select_wide(searched, &l.found_bot, &K::widen(to_bot))];
        (hit_top, hit_bot, d, sinusoid) = nearest(K::narrow(&exact[0]), K::narrow(&exact[1]), to_scatter, top_sin, bot_sin);
        // The move in double precision: a sinusoid's crossing exactly as searched; and the local
        // normal there as the search found it.
        d_wide = K::select_wide(hit_top, &exact[0], &K::select_wide(hit_bot, &exact[1], &K::widen(d)));
        normal = if K::R::any(sinusoid) {
            // (Written out: a closure called three times would be compiled out of line.)
            let ([nt, nb], [ct, cb]) = (&l.found_normal, &l.found_cos);
            let (x, y, z) = (K::select_wide(hit_top, &nt[0], &nb[0]), K::select_wide(hit_top, &nt[1], &nb[1]), K::select_wide(hit_top, &nt[2], &nb[2]));
            let cos = K::select_wide(hit_top, ct, cb);
            Some(([K::store(K::narrow(&x)), K::store(K::narrow(&y)), K::store(K::narrow(&z))], K::store(K::narrow(&cos))))
        } else {
            None
        };
        open = searched & K::mask(l.found_unsettled);
    } else {
        (hit_top, hit_bot, d, sinusoid) = nearest(to_top, to_bot, to_scatter, top_sin, bot_sin);
        d_wide = K::widen(d);
        normal = None;
        open = K::splat(1.0).lt(K::splat(0.0)); // no lane
    }
    let scalar = open | d.eq(inf);
    // The plane hit is the one ahead (a plane is hit only toward it).
    let plane = path.z_plane;
    Geometry {
        fp: K::store(fp),
        d: K::store(d),
        d_wide,
        plane,
        hit: K::flags(hit_top | hit_bot),
        up: K::flags(hit_top),
        sinusoid: K::flags(sinusoid),
        scalar: K::flags(scalar),
        normal,
    }
}

/// The nearest event of a step: the top surface (ties with the bottom one go up), the bottom one,
/// or the scattering site; the distance to it; and whether the surface hit is a sinusoid. (A
/// function, not a closure: closures called twice are compiled out of line, and the register
/// kernels' operations are then calls.)
#[inline(always)]
fn nearest<R: Real>(to_top: R, to_bot: R, to_scatter: R, top_sin: R::Mask, bot_sin: R::Mask) -> (R::Mask, R::Mask, R, R::Mask) {
    let hit_top = to_top.lt(to_scatter) & to_top.le(to_bot);
    let hit_bot = to_bot.lt(to_scatter) & to_bot.lt(to_top);
    let d = R::select(hit_top, to_top, R::select(hit_bot, to_bot, to_scatter));
    (hit_top, hit_bot, d, (hit_top & top_sin) | (hit_bot & bot_sin))
}

/// What [`search`] found for up to eight packets (see [`Found`]).
struct Found8 {
    top: F8,
    bot: F8,
    normal: [[F8; 3]; 2],
    cos: [F8; 2],
    unsettled: M8,
}

/// The interface searches of up to eight packets (interface.rs): from p along u, below the top
/// surface (`sheets[0]`, σ = −1) where `on[0]`, above the bottom one (`sheets[1]`, σ = +1) where
/// `on[1]`, up to the scattering site `ts` or the plane on the other side (`planes`: the distances to the
/// top and bottom planes, infinite toward a sinusoid), all in mm.
#[inline(always)]
unsafe fn search<K: Kernel>(sheets: [&Sheet<F8>; 2], p: [F8; 3], u: [F8; 3], ts: F8, planes: [F8; 2], on: [M8; 2], iterations: usize) -> Found8 {
    let [mut top, mut bot] = planes;
    let [on_top, on_bot] = on;
    if F8::any(on_top & on_bot) {
        // Some layer between two sinusoids: the top one first, then the bottom one up to it.
        let a = K::first_crossing(sheets[0], p, u, F8::splat(-1.0), ts, on_top, iterations);
        top = F8::select(a.hit, a.t, top);
        let b = K::first_crossing(sheets[1], p, u, F8::splat(1.0), ts.min(top), on_bot, iterations);
        bot = F8::select(b.hit, b.t, bot);
        let ((na, ca), (nb, cb)) = (K::normal_from_trig(sheets[0], a.trig, u), K::normal_from_trig(sheets[1], b.trig, u));
        Found8 { top, bot, normal: [na, nb], cos: [ca, cb], unsettled: a.unresolved | b.unresolved }
    } else {
        // At most one sinusoid per packet: one search of each packet's own, up to the plane on the
        // other side (or the scattering site), so packets above and below it search together.
        let s = pick_sheet(on_top, sheets[0], sheets[1]);
        let sigma = F8::select(on_top, F8::splat(-1.0), F8::splat(1.0));
        let found = K::first_crossing(&s, p, u, sigma, ts.min(top.min(bot)), on_top | on_bot, iterations);
        top = F8::select(found.hit & on_top, found.t, top);
        bot = F8::select(found.hit & !on_top, found.t, bot);
        let (n, c) = K::normal_from_trig(&s, found.trig, u);
        Found8 { top, bot, normal: [n, n], cos: [c, c], unsettled: found.unresolved }
    }
}

/// Per lane, sheet `a` where `first`, else sheet `b`.
#[inline(always)]
fn pick_sheet(first: M8, a: &Sheet<F8>, b: &Sheet<F8>) -> Sheet<F8> {
    let pick = |x: F8, y: F8| F8::select(first, x, y);
    Sheet {
        z_mean: pick(a.z_mean, b.z_mean),
        amplitude: pick(a.amplitude, b.amplitude),
        kx: pick(a.kx, b.kx),
        ky: pick(a.ky, b.ky),
        phase_x: pick(a.phase_x, b.phase_x),
        phase_y: pick(a.phase_y, b.phase_y),
    }
}

/// Absorption along the segment ([`absorption`]) and its deposit site p + t u, with the weight in
/// double precision (module docs).
#[inline(always)]
unsafe fn k_absorb<K: Kernel>(l: &Lanes, d: &S16, xi_site: &S16) -> Absorption {
    let (mu_a, inv_mu_a) = (K::lookup(&l.table.mu_a, &l.layer), K::lookup(&l.table.inv_mu_a, &l.layer));
    let (one_minus_att, t) = absorption(mu_a, inv_mu_a, K::load(d), K::load(xi_site));
    let dw = l.w * K::widen(one_minus_att);
    let site = [0, 1, 2].map(|k| l.pos[k] + K::widen(K::load(&l.u[k]) * t));
    Absorption { dw, site, w: l.w - dw }
}

/// New direction after scattering [WJ92 ch. 3, "scattering"]: [`spin`] in each lane's layer.
#[inline(always)]
unsafe fn k_spin<K: Kernel>(l: &Lanes, xi_cos: &S16, xi_azimuth: &S16) -> [S16; 3] {
    let (g, u) = (K::lookup(&l.table.g, &l.layer), [K::load(&l.u[0]), K::load(&l.u[1]), K::load(&l.u[2])]);
    let v = spin(u, g, K::load(xi_cos), K::load(xi_azimuth));
    [K::store(v[0]), K::store(v[1]), K::store(v[2])]
}

/// New direction after isotropic scattering ([`spin_isotropic`]), where every layer scatters so.
#[inline(always)]
unsafe fn k_spin_isotropic<K: Kernel>(xi_cos: &S16, xi_azimuth: &S16) -> [S16; 3] {
    let v = spin_isotropic(K::load(xi_cos), K::load(xi_azimuth));
    [K::store(v[0]), K::store(v[1]), K::store(v[2])]
}

/// The Fresnel choice at the surface hit, "all or none" [WJ92 ch. 3, "reflection or
/// transmission"], with the local normal n oriented along the travel (±z for a plane), and the
/// direction after the step: spun, or reflected or refracted by [`turn`].
#[inline(always)]
unsafe fn k_boundary<K: Kernel>(l: &Lanes, g: &Geometry, spun: &[S16; 3], xi_fresnel: &S16) -> Turn {
    let c = |x: f64| unsafe { K::splat(x) };
    let hit = K::mask(g.hit);
    if !K::R::any(hit) {
        // No lane reaches a surface: every lane scatters (the selects below would pick `spun`).
        return Turn { u: *spun, cos_t: S16::splat(0.0), transmit: g.hit };
    }
    let u = [K::load(&l.u[0]), K::load(&l.u[1]), K::load(&l.u[2])];
    let mut n = [c(0.0), c(0.0), K::R::select(u[2].lt(c(0.0)), c(-1.0), c(1.0))];
    let mut cos_i = u[2].abs();
    if let Some((ns, cs)) = &g.normal {
        let sinusoid = K::mask(g.sinusoid);
        for k in 0..3 {
            n[k] = K::R::select(sinusoid, K::load(&ns[k]), n[k]);
        }
        cos_i = K::R::select(sinusoid, K::load(cs), cos_i);
    }
    let eta = K::R::select(K::mask(g.up), K::lookup(&l.table.eta_up, &l.layer), K::lookup(&l.table.eta_down, &l.layer));
    let (r, cos_t) = reflectance_cos(eta, cos_i);
    let reflect = K::load(xi_fresnel).lt(r);
    let v = turn(u, n, cos_i, eta, cos_t, reflect);
    let turned = [
        K::store(K::R::select(hit, v[0], K::load(&spun[0]))),
        K::store(K::R::select(hit, v[1], K::load(&spun[1]))),
        K::store(K::R::select(hit, v[2], K::load(&spun[2]))),
    ];
    Turn { u: turned, cos_t: K::store(cos_t), transmit: K::flags(hit & !reflect) }
}

/// The lanes below the roulette threshold (they play it one by one, [`Lanes::finish_rare`]), then
/// the write-back (selects: a scalar lane keeps its state and the free path drawn).
#[inline(always)]
unsafe fn k_commit<K: Kernel>(l: &mut Lanes, g: &Geometry, a: &Absorption, t: &Turn, xi_roulette: &S16, next_free_path: K::R) -> Outcome {
    let c = |x: f64| unsafe { K::splat(x) };
    let w = a.w;
    let (transmit, up, hit, scalar) = (K::mask(t.transmit), K::mask(g.up), K::mask(g.hit), K::mask(g.scalar));
    let active = K::mask(l.active);
    let (top_exit, bot_exit) = (K::mask(l.layer.eq(V16([0; L]))), K::mask(l.layer.eq(V16([l.table.n as u32 - 1; L]))));
    // A packet leaving the tissue is tallied with its weight; the others below the threshold play
    // roulette (rare: lane by lane).
    let escapes = transmit & ((up & top_exit) | (!up & bot_exit));
    let zero = D16::splat(0.0);
    let low: Flags<K> = K::lt_wide(&w, &D16::splat(l.roulette.weight_threshold)) & !escapes;
    // The move, in double precision; a packet reaching a plane is put exactly on it. Scalar lanes
    // keep their state (the scalar tracer takes it from there): every lane is written and the rare
    // scalar ones are put back one by one, because a blend stored over its own source is compiled
    // into masked stores, which are slow on some processors (AMD Zen 3, the AVX2 tracer).
    let keep = K::bits(scalar);
    let kept = if keep != 0 { Some((l.pos, l.u, l.w)) } else { None };
    let on_plane = hit & !K::mask(g.sinusoid);
    macro_rules! commit {
        ($($k:literal)*) => {$(
            let mut moved = l.pos[$k] + K::widen(K::load(&l.u[$k])) * g.d_wide;
            if $k == 2 {
                moved = K::select_wide(on_plane, &g.plane, &moved);
            }
            l.pos[$k] = moved;
            l.u[$k] = t.u[$k];
        )*};
    }
    commit!(0 1 2);
    l.w = w;
    if let Some((pos, u, w)) = kept {
        let mut rest = keep;
        while rest != 0 {
            let j = rest.trailing_zeros() as usize;
            rest &= rest - 1;
            for k in 0..3 {
                (l.pos[k].0[j], l.u[k].0[j]) = (pos[k].0[j], u[k].0[j]);
            }
            l.w.0[j] = w.0[j];
        }
    }
    let (fp, d) = (K::load(&g.fp), K::load(&g.d));
    let carried = free_path_left(fp, d, K::lookup(&l.table.mu_s, &l.layer));
    l.free_path = K::store(K::R::select(scalar, fp, K::R::select(hit, carried, next_free_path)));
    let live = active & !scalar;
    // Packets that met the sole sinusoid sit on it: its slopes there, −nx/nz and −ny/nz of the
    // normal (whichever way it points), for the next step's k_leaving.
    if l.table.sole_sinusoid.is_some() {
        l.on_sheet = N16([0; L]);
        if let Some((ns, _)) = &g.normal {
            l.on_sheet = K::flags(live & K::mask(g.sinusoid));
            let inv = c(-1.0) / K::load(&ns[2]);
            l.sheet_slope = [K::store(K::load(&ns[0]) * inv), K::store(K::load(&ns[1]) * inv)];
        }
    }
    let absorbed = K::select_wide(live, &a.dw, &zero);
    l.absorbed = l.absorbed + absorbed;
    l.absorbed_in_layer = l.absorbed_in_layer + absorbed;
    l.segments = l.segments.wrapping_add(V16(K::flags(live).0.map(|m| m & 1)));
    let over = K::mask(V16([MAX_SEGMENTS as u32; L]).lt(l.segments));
    let rare = (live & (escapes | low | over)) | (active & scalar);
    let deposit = live & c(0.0).lt(K::lookup(&l.table.mu_a, &l.layer));
    // A packet transmitted into the next layer moves there (up: one layer less).
    let crossing = live & transmit & !escapes;
    let left = l.layer;
    let (minus_one, plus_one) = (K::flags(crossing & up), V16(K::flags(crossing & !up).0.map(|m| m & 1)));
    l.layer = l.layer.wrapping_add(V16(minus_one.0)).wrapping_add(plus_one);
    Outcome {
        d: g.d_wide,
        cos_t: t.cos_t,
        xi_roulette: *xi_roulette,
        up: g.up,
        scalar: g.scalar,
        escapes: K::flags(escapes),
        crossed: K::bits(crossing),
        left,
        low: K::flags(low),
        deposit: K::bits(deposit),
        rare: K::bits(rare),
    }
}

/// The vector part of one step (see the module docs): draw, geometry, absorption, spin, the
/// boundary and the write-back, inlined into one function per instruction set; then the absorbed
/// weight of every lane that deposited some goes into the depth bins (the sums per layer are
/// handed over when a packet leaves a layer), before any scalar step's deposits. The bins'
/// cells are found, and their cache lines requested, right after the absorption.
#[inline(always)]
unsafe fn k_step<K: Kernel>(l: &mut Lanes, photons: u64, launched: &mut u64, tally: &mut Tally) -> Outcome {
    let mut path = k_leave::<K>(l, k_path::<K>(l));
    // Packets whose step may meet a sinusoid go to the search queue and their lanes take others
    // (the docs of `Lanes`); a new photon may need parking in turn.
    while path.park != 0 {
        let mut step = [K::store(path.fp), K::store(path.to_scatter), K::store(path.to_top), K::store(path.to_bot)];
        let (mut park, before) = (path.park, *launched);
        while park != 0 {
            let j = park.trailing_zeros() as usize;
            park &= park - 1;
            l.park::<K>(j, step[0].0[j], step[1].0[j], step[2].0[j], step[3].0[j]);
            if let Some(v) = l.refill::<K>(j, photons, launched) {
                for k in 0..4 {
                    step[k].0[j] = v[k];
                }
            }
        }
        // Lanes that took ready packets have their steps already (the same values k_path would
        // give); a new photon needs the whole computation, parking included.
        path = if *launched == before { k_path_of::<K>(l, &step) } else { k_leave::<K>(l, k_path::<K>(l)) };
    }
    // The step's block of uniforms, each lane's from the stream of the packet it now holds (a
    // packet parked before its step draws its block when it resumes, so that each step of a
    // packet takes one block whatever the schedule).
    let xi = K::draw(&mut l.rng);
    // The free path after a scattering, s = −ln ξ' with ξ' = 1 − ξ in [2^−23, 1] (module docs):
    // finite always.
    let next_free_path = free_path(K::load(&xi[0]));
    let g = k_geometry::<K>(l, &path);
    let a = k_absorb::<K>(l, &g.d, &xi[1]);
    let cells = tally.deposit_cells([&a.site[0].0, &a.site[1].0, &a.site[2].0]);
    let spun = if l.isotropic { k_spin_isotropic::<K>(&xi[2], &xi[3]) } else { k_spin::<K>(l, &xi[2], &xi[3]) };
    let t = k_boundary::<K>(l, &g, &spun, &xi[4]);
    let o = k_commit::<K>(l, &g, &a, &t, &xi[5], next_free_path);
    l.searched = N16([0; L]);
    tally.add_deposits(o.deposit, &cells, &a.dw.0);
    o
}

/// Stamps out the batch tracer for one instruction set: the lane loop, its vector step and the
/// per-lane work, all compiled for that set (every operation is exact, so all give the same bits).
macro_rules! tracer_for {
    ($name:ident, $search:ty $(, $features:literal)?) => {
        mod $name {
            use super::*;
            $(#[target_feature(enable = $features)])?
            #[inline(never)]
            #[allow(clippy::too_many_arguments)]
            pub(super) unsafe fn trace(m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, search_iterations: usize, tally: &mut Tally, stop: &AtomicBool) -> bool {
                // SAFETY: the caller guarantees this tracer's features, which include $search's.
                unsafe { trace_lanes::<$search>(m, roulette, seed, first_photon, photons, search_iterations, tally, stop) }
            }
        }
    };
}

#[cfg(target_arch = "x86_64")]
tracer_for!(avx512, RegisterKernel, "avx512f,avx512dq,avx512vl,avx2,fma");
#[cfg(target_arch = "x86_64")]
tracer_for!(avx2, PairKernel, "avx2,fma");
tracer_for!(portable, ArrayKernel);

/// How a tracer computes: its single-precision lanes `R` (the step's elementary functions, spin
/// and Fresnel formulas run on them) and the lanes' interface root search ([`Sheet::first_crossing`]).
trait Kernel {
    type R: Real;
    /// # Safety (all methods)
    /// The processor must have the instruction set the kernel uses.
    unsafe fn load(x: &S16) -> Self::R;
    unsafe fn store(x: Self::R) -> S16;
    /// Every lane `x` (rounded to single precision).
    #[inline(always)]
    unsafe fn splat(x: f64) -> Self::R {
        unsafe { Self::load(&S16::splat(x)) }
    }
    unsafe fn mask(m: N16) -> <Self::R as Real>::Mask;
    unsafe fn flags(m: <Self::R as Real>::Mask) -> N16;
    /// The flags as the low 16 bits of an integer (lane i is bit i).
    unsafe fn bits(m: <Self::R as Real>::Mask) -> u32;
    /// Per lane, entry `index` of `table` (at least `L` entries; indices in range).
    unsafe fn lookup(table: &[f32], index: &V16) -> Self::R;
    unsafe fn lookup_wide(table: &[f64], index: &V16) -> D16;
    /// Lanes widened to f64 (exactly), and f64 lanes rounded to f32.
    unsafe fn widen(x: Self::R) -> D16;
    unsafe fn narrow(x: &D16) -> Self::R;
    /// Per lane `a` where `m`, else `b`; and the lanes where a < b (f64 lanes).
    unsafe fn select_wide(m: <Self::R as Real>::Mask, a: &D16, b: &D16) -> D16;
    unsafe fn lt_wide(a: &D16, b: &D16) -> <Self::R as Real>::Mask;
    unsafe fn first_crossing(s: &Sheet<F8>, p: [F8; 3], u: [F8; 3], sigma: F8, t_max: F8, search: M8, iterations: usize) -> Search<F8>;
    /// [`Sheet::normal_from_trig`] for eight lanes.
    #[inline(always)]
    unsafe fn normal_from_trig(s: &Sheet<F8>, trig: [F8; 4], u: [F8; 3]) -> ([F8; 3], F8) {
        s.normal_from_trig(trig, u)
    }
    /// The six uniforms per lane of a step ([`k_draw`], the same bits).
    #[inline(always)]
    unsafe fn draw(rng: &mut [[U8; 4]; 2]) -> [S16; 6] {
        k_draw(rng)
    }
}

/// The array forms `S16` and `F8`, for any instruction set.
struct ArrayKernel;

impl Kernel for ArrayKernel {
    type R = S16;
    #[inline(always)]
    unsafe fn load(x: &S16) -> S16 {
        *x
    }
    #[inline(always)]
    unsafe fn store(x: S16) -> S16 {
        x
    }
    #[inline(always)]
    unsafe fn mask(m: N16) -> N16 {
        m
    }
    #[inline(always)]
    unsafe fn flags(m: N16) -> N16 {
        m
    }
    #[inline(always)]
    unsafe fn bits(m: N16) -> u32 {
        m.bits()
    }
    #[inline(always)]
    unsafe fn lookup(table: &[f32], index: &V16) -> S16 {
        S16(index.0.map(|i| table[i as usize]))
    }
    #[inline(always)]
    unsafe fn lookup_wide(table: &[f64], index: &V16) -> D16 {
        D16(index.0.map(|i| table[i as usize]))
    }
    #[inline(always)]
    unsafe fn widen(x: S16) -> D16 {
        D16::widen(x)
    }
    #[inline(always)]
    unsafe fn narrow(x: &D16) -> S16 {
        x.narrow()
    }
    #[inline(always)]
    unsafe fn select_wide(m: N16, a: &D16, b: &D16) -> D16 {
        D16::select(m, *a, *b)
    }
    #[inline(always)]
    unsafe fn lt_wide(a: &D16, b: &D16) -> N16 {
        a.lt(*b)
    }
    #[inline(always)]
    unsafe fn first_crossing(s: &Sheet<F8>, p: [F8; 3], u: [F8; 3], sigma: F8, t_max: F8, search: M8, iterations: usize) -> Search<F8> {
        s.first_crossing(p, u, sigma, t_max, search, iterations)
    }
}

/// The same operations on registers: the array forms of these formulas are compiled into code
/// split into narrower pieces, these into whole-register code. One kernel per register set:
/// `$z16`/`$z8` lanes of f32/f64 with flags `$m16`/`$m8` (avx512.rs, avx2.rs).
macro_rules! register_kernel {
    ($(#[$doc:meta])* $kernel:ident, $z16:ident, $z8:ident, $m16:ident, $m8:ident $(, draw = $draw:path)?) => {
        $(#[$doc])*
        #[cfg(target_arch = "x86_64")]
        struct $kernel;

        #[cfg(target_arch = "x86_64")]
        impl $kernel {
            /// A sheet's eight lanes in registers.
            #[inline(always)]
            unsafe fn sheet(s: &Sheet<F8>) -> Sheet<$z8> {
                let z = |x: F8| unsafe { $z8::load(&x) };
                Sheet { z_mean: z(s.z_mean), amplitude: z(s.amplitude), kx: z(s.kx), ky: z(s.ky), phase_x: z(s.phase_x), phase_y: z(s.phase_y) }
            }
        }

        #[cfg(target_arch = "x86_64")]
        impl Kernel for $kernel {
            type R = $z16;
            // SAFETY (all): the caller guarantees the kernel's instruction set (it runs in its tracer only).
            #[inline(always)]
            unsafe fn load(x: &S16) -> $z16 {
                unsafe { $z16::load(x) }
            }
            #[inline(always)]
            unsafe fn store(x: $z16) -> S16 {
                x.store()
            }
            #[inline(always)]
            unsafe fn mask(m: N16) -> $m16 {
                unsafe { $m16::from_flags(m) }
            }
            #[inline(always)]
            unsafe fn flags(m: $m16) -> N16 {
                m.to_flags()
            }
            #[inline(always)]
            unsafe fn bits(m: $m16) -> u32 {
                m.bits()
            }
            #[inline(always)]
            unsafe fn lookup(table: &[f32], index: &V16) -> $z16 {
                // Eight or sixteen entries: in-register permutation; more: element by element.
                if let Ok(t) = <&[f32; W]>::try_from(table) {
                    unsafe { $z16::permute8(t, index) }
                } else if let Ok(t) = <&[f32; L]>::try_from(table) {
                    unsafe { $z16::permute(t, index) }
                } else {
                    unsafe { $z16::load(&ArrayKernel::lookup(table, index)) }
                }
            }
            #[inline(always)]
            unsafe fn lookup_wide(table: &[f64], index: &V16) -> D16 {
                if let Ok(t) = <&[f64; W]>::try_from(table) {
                    unsafe { $z8::permute8(t, index) }
                } else if let Ok(t) = <&[f64; L]>::try_from(table) {
                    unsafe { $z8::permute(t, index) }
                } else {
                    unsafe { ArrayKernel::lookup_wide(table, index) }
                }
            }
            #[inline(always)]
            unsafe fn widen(x: $z16) -> D16 {
                let [lo, hi] = x.widen();
                D16::from_halves(lo.store(), hi.store())
            }
            #[inline(always)]
            unsafe fn narrow(x: &D16) -> $z16 {
                unsafe { $z16::narrow($z8::load(&x.half(0)), $z8::load(&x.half(1))) }
            }
            #[inline(always)]
            unsafe fn select_wide(m: $m16, a: &D16, b: &D16) -> D16 {
                let [lo, hi] = m.halves();
                let z = |x: &F8| unsafe { $z8::load(x) };
                D16::from_halves($z8::select(lo, z(&a.half(0)), z(&b.half(0))).store(), $z8::select(hi, z(&a.half(1)), z(&b.half(1))).store())
            }
            #[inline(always)]
            unsafe fn lt_wide(a: &D16, b: &D16) -> $m16 {
                let z = |x: &F8| unsafe { $z8::load(x) };
                $m16::join(z(&a.half(0)).lt(z(&b.half(0))), z(&a.half(1)).lt(z(&b.half(1))))
            }
            #[inline(always)]
            unsafe fn first_crossing(s: &Sheet<F8>, p: [F8; 3], u: [F8; 3], sigma: F8, t_max: F8, search: M8, iterations: usize) -> Search<F8> {
                let z = |x: F8| unsafe { $z8::load(&x) };
                let (p, u) = ([z(p[0]), z(p[1]), z(p[2])], [z(u[0]), z(u[1]), z(u[2])]);
                let r = unsafe { Self::sheet(s).first_crossing(p, u, z(sigma), z(t_max), $m8::from_flags(search), iterations) };
                let trig = [r.trig[0].store(), r.trig[1].store(), r.trig[2].store(), r.trig[3].store()];
                Search { t: r.t.store(), hit: r.hit.to_flags(), unresolved: r.unresolved.to_flags(), trig }
            }
            #[inline(always)]
            unsafe fn normal_from_trig(s: &Sheet<F8>, trig: [F8; 4], u: [F8; 3]) -> ([F8; 3], F8) {
                let z = |x: F8| unsafe { $z8::load(&x) };
                let ([nx, ny, nz], c) = unsafe { Self::sheet(s) }.normal_from_trig([z(trig[0]), z(trig[1]), z(trig[2]), z(trig[3])], [z(u[0]), z(u[1]), z(u[2])]);
                ([nx.store(), ny.store(), nz.store()], c.store())
            }
            $(
                #[inline(always)]
                unsafe fn draw(rng: &mut [[U8; 4]; 2]) -> [S16; 6] {
                    unsafe { $draw(rng) }
                }
            )?
        }
    };
}

register_kernel!(
    /// AVX-512 registers (avx512.rs): sixteen f32 lanes in one register, flags in mask registers.
    RegisterKernel, Z16, Z8, ZMask16, ZMask
);
register_kernel!(
    /// Pairs of AVX2 registers (avx2.rs): sixteen f32 lanes in two, flags as all-ones lanes.
    /// Its random numbers too (the array form's rotations were compiled into scalar code).
    PairKernel, Y16, Y8, YMask16, YMask, draw = crate::avx2::draw
);

/// Which tracer runs a batch. [`Tracer::Auto`] (the default) is the widest lane tracer the
/// processor has; the others are for benchmarks and tests (`RunConfig::tracer`, `SKINAGE_TRACER`,
/// [`Tracer::from_env`]).
/// The lane tracers give the same bits; [`Tracer::Scalar`] (photon.rs alone, one photon at a
/// time, double precision) draws its numbers differently and gives other bits, with the same
/// expectations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Tracer {
    #[default]
    Auto,
    Scalar,
    Portable,
    Avx2,
    Avx512,
}

impl Tracer {
    /// Every tracer by name, as `SKINAGE_TRACER` spells it.
    pub const NAMES: [(&'static str, Tracer); 5] =
        [("auto", Tracer::Auto), ("scalar", Tracer::Scalar), ("portable", Tracer::Portable), ("avx2", Tracer::Avx2), ("avx512", Tracer::Avx512)];

    /// The tracer named by the environment variable `SKINAGE_TRACER` (`auto`, `scalar`,
    /// `portable`, `avx2`, `avx512`), `Auto` when it is unset; an unknown name, or an instruction
    /// set this processor lacks, is an error naming the accepted values.
    pub fn from_env() -> Result<Tracer, crate::error::InputError> {
        let Ok(name) = std::env::var("SKINAGE_TRACER") else { return Ok(Tracer::Auto) };
        Tracer::named("SKINAGE_TRACER", &name)
    }

    /// The tracer called `name` (one of [`Tracer::NAMES`]) if this processor has it; otherwise an
    /// error that names `parameter`, the value and the tracers this processor has.
    pub fn named(parameter: &str, name: &str) -> Result<Tracer, crate::error::InputError> {
        let accepted = || Tracer::NAMES.iter().filter(|(_, t)| t.is_available()).map(|(n, _)| *n).collect::<Vec<_>>().join(", ");
        match Tracer::NAMES.iter().find(|(n, _)| *n == name) {
            Some(&(_, t)) if t.is_available() => Ok(t),
            _ => Err(crate::error::InputError::out_of_range(parameter, name, format!("one of {} on this processor", accepted()))),
        }
    }

    /// Whether this processor can run the tracer.
    pub fn is_available(self) -> bool {
        match self {
            Tracer::Auto | Tracer::Scalar | Tracer::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Tracer::Avx2 => std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma"),
            #[cfg(target_arch = "x86_64")]
            Tracer::Avx512 => has_avx512(),
            #[cfg(not(target_arch = "x86_64"))]
            Tracer::Avx2 | Tracer::Avx512 => false,
        }
    }

    /// The lane tracer `Auto` stands for on this processor (others are themselves).
    pub fn resolved(self) -> Tracer {
        if self != Tracer::Auto {
            return self;
        }
        if Tracer::Avx512.is_available() {
            Tracer::Avx512
        } else if Tracer::Avx2.is_available() {
            Tracer::Avx2
        } else {
            Tracer::Portable
        }
    }
}

/// Whether the processor has what the AVX-512 tracer uses.
#[cfg(target_arch = "x86_64")]
fn has_avx512() -> bool {
    use std::arch::is_x86_feature_detected as has;
    has!("avx512f") && has!("avx512dq") && has!("avx512vl") && has!("avx2") && has!("fma")
}

/// Traces photons `first_photon .. first_photon + photons` of the run through the lanes, into
/// `tally`, with the widest instruction set the processor has. Returns false, with `tally`
/// incomplete, when `stop` was set before the batch finished.
pub fn trace_batch(m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, tally: &mut Tally, stop: &AtomicBool) -> bool {
    trace_batch_searching(m, roulette, seed, first_photon, photons, LANE_SEARCH_ITERATIONS, tally, stop)
}

/// [`trace_batch`] with the given tracer. A tracer the processor lacks falls back to `Auto`'s
/// (`Tracer::from_env` refuses such a name before a run).
#[allow(clippy::too_many_arguments)]
pub fn trace_batch_with(tracer: Tracer, m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, tally: &mut Tally, stop: &AtomicBool) -> bool {
    let tracer = if tracer.is_available() { tracer.resolved() } else { Tracer::Auto.resolved() };
    let it = LANE_SEARCH_ITERATIONS;
    // SAFETY: each lane tracer runs only where the processor has its features (is_available).
    match tracer {
        Tracer::Scalar => trace_batch_scalar(m, roulette, seed, first_photon, photons, tally, stop),
        #[cfg(target_arch = "x86_64")]
        Tracer::Avx512 => unsafe { avx512::trace(m, roulette, seed, first_photon, photons, it, tally, stop) },
        #[cfg(target_arch = "x86_64")]
        Tracer::Avx2 => unsafe { avx2::trace(m, roulette, seed, first_photon, photons, it, tally, stop) },
        _ => unsafe { portable::trace(m, roulette, seed, first_photon, photons, it, tally, stop) },
    }
}

/// The scalar tracer alone (photon.rs), photon after photon, each on its own stream (its first
/// free path drawn at launch as in the lanes, then photon.rs's own draws): the reference form of
/// the physics, timed against the lanes by `bench/bench_tracers.py`. Compiled twice: with FMA
/// where the processor has it (the rules' fused multiply-adds in one instruction each, not the
/// software routine of the x86-64 baseline), else for the baseline; the same bits either way.
pub fn trace_batch_scalar(m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, tally: &mut Tally, stop: &AtomicBool) -> bool {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the processor has FMA, the only feature this instance was compiled for.
        return unsafe { scalar_fma::trace(m, roulette, seed, first_photon, photons, tally, stop) };
    }
    trace_photons(m, roulette, seed, first_photon, photons, tally, stop)
}

/// The body of [`trace_batch_scalar`], compiled into each of its instances.
#[inline(always)]
fn trace_photons(m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, tally: &mut Tally, stop: &AtomicBool) -> bool {
    for n in 0..photons {
        if stop.load(Ordering::Relaxed) {
            return false;
        }
        let mut p = Photon::launch(m, tally.new_photon(m.n_layers()));
        let mut rng = PhotonRng(stream_state(seed, first_photon + n));
        p.free_path = rng.free_path();
        while step(m, roulette, &mut p, &mut rng, tally) {}
        tally.close_photon(&p.sums);
    }
    true
}

#[cfg(target_arch = "x86_64")]
mod scalar_fma {
    use super::*;
    /// # Safety
    /// The processor must have FMA.
    #[target_feature(enable = "fma")]
    #[inline(never)]
    pub(super) unsafe fn trace(m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, tally: &mut Tally, stop: &AtomicBool) -> bool {
        trace_photons(m, roulette, seed, first_photon, photons, tally, stop)
    }
}

/// [`trace_batch`] with `search_iterations` rounds of the vector interface search.
#[allow(clippy::too_many_arguments)]
fn trace_batch_searching(m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, search_iterations: usize, tally: &mut Tally, stop: &AtomicBool) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::is_x86_feature_detected as has;
        // SAFETY: each tracer runs only where the processor has the features it was compiled for.
        if has_avx512() {
            return unsafe { avx512::trace(m, roulette, seed, first_photon, photons, search_iterations, tally, stop) };
        }
        if has!("avx2") && has!("fma") {
            return unsafe { avx2::trace(m, roulette, seed, first_photon, photons, search_iterations, tally, stop) };
        }
    }
    // SAFETY: the portable tracer needs no extra features.
    unsafe { portable::trace(m, roulette, seed, first_photon, photons, search_iterations, tally, stop) }
}

/// The batch loop: full lanes while photons are left (a finished lane takes the next photon),
/// each step vector first, then the per-lane work.
#[inline(always)]
///
/// # Safety
/// The processor must have the instruction set that `K` uses.
#[allow(clippy::too_many_arguments)]
unsafe fn trace_lanes<K: Kernel>(m: &Medium, roulette: Roulette, seed: u64, first_photon: u64, photons: u64, search_iterations: usize, tally: &mut Tally, stop: &AtomicBool) -> bool {
    let mut lanes = Lanes::new(m, roulette, seed, first_photon, search_iterations, tally);
    let mut launched = 0;
    for j in 0..L {
        if launched < photons {
            lanes.launch(j, launched);
            launched += 1;
        }
    }
    while S16::any(lanes.active) {
        // Polled every step (one relaxed load, a few hundred nanoseconds apart), so a run stops
        // within milliseconds of the request; the batch's tally is then incomplete and dropped.
        if stop.load(Ordering::Relaxed) {
            return false;
        }
        // SAFETY: the caller guarantees K's instruction set.
        let o = unsafe { k_step::<K>(&mut lanes, photons, &mut launched, tally) };
        // SAFETY: as above.
        unsafe { lanes.finish_lanes::<K>(&o, photons, &mut launched, tally) };
    }
    debug_assert!(lanes.waiting.is_empty() && lanes.ready.is_empty());
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Grid;
    use crate::stack::{Interface, Layer, Stack};

    const ROULETTE: Roulette = Roulette { weight_threshold: 1e-4, chance: 0.1 };
    const GRID: Grid = Grid { dz_mm: 0.01, nz: 100, dr_mm: 0.01, nr: 100, na: 5 };

    /// The five-layer benchmark skin stack with its corrugated junction (A 0.04 mm, period 0.15 mm).
    /// The five-layer benchmark's layers (SC, LE, PD, RD, HD).
    fn skin_layers() -> Vec<Layer> {
        let l = |eta, mu_a_per_mm, mu_s_per_mm, thickness_mm| Layer { eta, mu_a_per_mm, mu_s_per_mm, g: 0.0, thickness_mm };
        vec![l(1.53, 0.2, 6.0, 0.02), l(1.34, 0.8, 6.0, 0.08), l(1.395, 0.25, 3.5, 0.18), l(1.39, 0.15, 3.0, 1.82), l(1.44, 0.03, 1.5, 5.9)]
    }

    fn skin_with_junction() -> Medium {
        let layers = skin_layers();
        let dej = Interface::Sinusoidal { amplitude_mm: 0.04, period_x_mm: 0.15, period_y_mm: 0.15, phase_x: 0.3, phase_y: 1.1 };
        let stack = Stack::new(layers, 1.0, 1.0, vec![Interface::Planar, dej, Interface::Planar, Interface::Planar]).unwrap();
        Medium::new(&stack).unwrap()
    }

    /// Rd, Tt, A with their standard errors over `batches` batches of [`skin_with_junction`].
    fn skin_totals(search_iterations: usize, seed: u64, batches: u64) -> [(f64, f64); 3] {
        let (m, grid) = (skin_with_junction(), GRID);
        let mut total = Tally::new(grid, m.n_layers(), false, false);
        for k in 0..batches {
            let mut t = Tally::new(grid, m.n_layers(), false, false);
            assert!(trace_batch_searching(&m, ROULETTE, seed, k * 10_000, 10_000, search_iterations, &mut t, &AtomicBool::new(false)));
            total.fold(t);
        }
        let r = total.to_result(m.r_specular);
        [(r.r_diffuse, r.r_diffuse_stderr), (r.t_total, r.t_total_stderr), (r.a_total, r.a_total_stderr)]
    }

    /// Small enough for Miri (`cargo +nightly miri test -p skinage-mc --lib few_photons`), which
    /// checks the portable and scalar paths for undefined behaviour: a few photons of the
    /// corrugated skin stack with every tally on, through the portable lanes and the scalar tracer.
    #[test]
    fn few_photons_through_the_portable_and_scalar_tracers() {
        let m = skin_with_junction();
        let photons = if cfg!(miri) { 24 } else { 2000 };
        for tracer in [crate::lanes::Tracer::Portable, crate::lanes::Tracer::Scalar] {
            let mut t = Tally::new(GRID, m.n_layers(), true, true);
            assert!(trace_batch_with(tracer, &m, ROULETTE, 9, 0, photons, &mut t, &AtomicBool::new(false)));
            let r = t.to_result(m.r_specular);
            let total = r.r_specular + r.r_diffuse + r.a_total + r.t_total - r.roulette_gain + r.lost_weight;
            assert!((total - 1.0).abs() < 1e-9, "{tracer:?}: energy {total}");
        }
    }

    #[test]
    fn the_scalar_tracer_alone_agrees_with_the_lanes() {
        // Pick::Scalar (benchmarks) draws differently, so only the expectations agree: 1e5
        // photons each, independent seeds, within 4 combined s.e.
        type Pick = crate::lanes::Tracer;
        let (m, grid) = (skin_with_junction(), GRID);
        let totals = |tracer: Pick, seed: u64| {
            let mut total = Tally::new(grid, m.n_layers(), false, false);
            for k in 0..10 {
                let mut t = Tally::new(grid, m.n_layers(), false, false);
                assert!(trace_batch_with(tracer, &m, ROULETTE, seed, k * 10_000, 10_000, &mut t, &AtomicBool::new(false)));
                total.fold(t);
            }
            let r = total.to_result(m.r_specular);
            [(r.r_diffuse, r.r_diffuse_stderr), (r.t_total, r.t_total_stderr), (r.a_total, r.a_total_stderr)]
        };
        let (lanes, scalar) = (totals(Pick::Auto, 6), totals(Pick::Scalar, 7));
        for (name, ((a, sa), (b, sb))) in ["Rd", "Tt", "A"].iter().zip(lanes.iter().zip(&scalar)) {
            let se = (sa * sa + sb * sb).sqrt();
            assert!((a - b).abs() <= 4.0 * se, "{name}: lanes {a} vs scalar {b} ({:.1} s.e.)", (a - b).abs() / se);
        }
        assert_ne!(Pick::Auto.resolved(), Pick::Auto);
        assert!(Pick::Scalar.is_available() && Pick::Portable.is_available());
    }

    #[test]
    fn the_scalar_tracers_two_instances_give_the_same_bits() {
        // The FMA instance (chosen where the processor has FMA) and the baseline one, every tally
        // compared bit for bit on the corrugated stack with the 2-D arrays on (on a processor
        // without FMA both runs take the baseline instance).
        let m = skin_with_junction();
        let run = |fma: bool| {
            let (mut t, stop) = (Tally::new(GRID, m.n_layers(), true, false), AtomicBool::new(false));
            let done = if fma { trace_batch_scalar(&m, ROULETTE, 8, 0, 3000, &mut t, &stop) } else { trace_photons(&m, ROULETTE, 8, 0, 3000, &mut t, &stop) };
            assert!(done);
            t.to_result(m.r_specular)
        };
        assert_eq!(run(true), run(false));
    }

    #[test]
    fn vector_interface_search_agrees_with_the_scalar_tracer() {
        // The lanes' root search against the scalar tracer's (every step near the junction taken
        // one by one), on the stack where a miscompiled search was seen (docs/transport.md):
        // independent seeds, 2e5 photons each, within 4 combined s.e.
        let vector = skin_totals(LANE_SEARCH_ITERATIONS, 3, 20);
        let scalar = skin_totals(0, 4, 20);
        for (name, ((a, sa), (b, sb))) in ["Rd", "Tt", "A"].iter().zip(vector.iter().zip(&scalar)) {
            let se = (sa * sa + sb * sb).sqrt();
            assert!((a - b).abs() <= 4.0 * se, "{name}: vector {a} vs scalar {b} ({:.1} s.e.)", (a - b).abs() / se);
        }
    }

    #[test]
    fn a_step_cleared_as_leaving_the_junction_does_not_meet_it_again() {
        // k_leaving against the clearance sampled densely along the step (independent of the root
        // search): packets on the junction, on either side, moving away from it, steps up to
        // 0.3 mm. Every step it clears must stay clear of the surface, and it must clear a fair
        // share of them (else this test would test nothing).
        let m = skin_with_junction();
        let dej = m.surfaces[2]; // the top of layer 2 (PD), the bottom of layer 1 (LE)
        let mut l = Lanes::new(&m, ROULETTE, 1, 0, LANE_SEARCH_ITERATIONS, &Tally::new(GRID, m.n_layers(), false, false));
        let sheet = l.table.sole_sinusoid.expect("one sinusoid");
        let mut rng = PhotonRng(stream_state(7, 0));
        let (mut cleared, mut total) = (0, 0);
        for _ in 0..1000 {
            let (mut step, mut below) = (S16::splat(0.0), N16([0; L]));
            for j in 0..L {
                let (x, y) = (2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0);
                let under = rng.uniform() < 0.5;
                let (ct, phi) = (2.0 * rng.uniform() - 1.0, std::f64::consts::TAU * rng.uniform());
                let st = (1.0 - ct * ct).sqrt();
                let mut u = [st * phi.cos(), st * phi.sin(), ct];
                let ((gx, gy), sigma) = (dej.gradient(x, y), if under { -1.0 } else { 1.0 });
                if sigma * (gx * u[0] + gy * u[1] - u[2]) < 0.0 {
                    u = u.map(|c| -c); // away from the surface
                }
                for k in 0..3 {
                    l.pos[k].0[j] = [x, y, dej.height(x, y)][k];
                    l.u[k].0[j] = u[k] as f32;
                }
                (l.sheet_slope[0].0[j], l.sheet_slope[1].0[j]) = (gx as f32, gy as f32);
                below.0[j] = if under { u32::MAX } else { 0 };
                step.0[j] = (0.3 * rng.uniform()) as f32;
            }
            // SAFETY: the array kernel needs no extra instruction set.
            let clear = unsafe { k_leaving::<ArrayKernel>(&l, &sheet, l.pos[2].narrow(), l.u[2], step, below) };
            for j in 0..L {
                total += 1;
                if !clear.get(j) {
                    continue;
                }
                cleared += 1;
                let sigma = if below.get(j) { -1.0 } else { 1.0 };
                let (p, u, s) = ([0, 1, 2].map(|k| l.pos[k].0[j]), [0, 1, 2].map(|k| f64::from(l.u[k].0[j])), f64::from(step.0[j]));
                for i in 1..=4000 {
                    let t = s * f64::from(i) / 4000.0;
                    let h = sigma * (dej.height(p[0] + u[0] * t, p[1] + u[1] * t) - (p[2] + u[2] * t));
                    assert!(h > 0.0, "lane {j}: cleared, yet the clearance is {h} mm at t = {t} of {s} mm");
                }
            }
        }
        assert!(cleared * 5 >= total, "cleared {cleared} of {total}");
    }

    /// A batch tracer of this module (one per instruction set).
    type Tracer = unsafe fn(&Medium, Roulette, u64, u64, u64, usize, &mut Tally, &AtomicBool) -> bool;

    /// The module's determinism contract, on the corrugated stack (planes, the array-form and the
    /// register-form root search, the scalar tracer): one batch through `tracer` and through the
    /// portable one, every tally compared bit for bit. A build that miscompiles one of them
    /// (docs/transport.md, build note) fails here. Twice: the five-layer skin (eight-entry layer
    /// tables, one sinusoid) and the same skin with every layer split in two and a second
    /// sinusoid (sixteen-entry tables, the sheets looked up per lane).
    ///
    /// # Safety
    /// The processor must have `tracer`'s instruction set.
    unsafe fn assert_portable_bits(tracer: Tracer, name: &str) {
        let halves = |l: Layer| [Layer { thickness_mm: l.thickness_mm / 2.0, ..l }; 2];
        let split: Vec<Layer> = skin_layers().into_iter().flat_map(halves).collect();
        let wave = |amplitude_mm, period_mm| Interface::Sinusoidal { amplitude_mm, period_x_mm: period_mm, period_y_mm: period_mm, phase_x: 0.3, phase_y: 1.1 };
        let mut interfaces = vec![Interface::Planar; 9];
        (interfaces[3], interfaces[5]) = (wave(0.03, 0.15), wave(0.05, 0.2));
        let ten = Medium::new(&Stack::new(split, 1.0, 1.0, interfaces).unwrap()).unwrap();
        for m in [skin_with_junction(), ten] {
            let run = |trace: Tracer| {
                let mut t = Tally::new(GRID, m.n_layers(), true, false);
                // SAFETY: the caller guarantees the tracer's instruction set.
                assert!(unsafe { trace(&m, ROULETTE, 5, 0, 20_000, LANE_SEARCH_ITERATIONS, &mut t, &AtomicBool::new(false)) });
                t.to_result(m.r_specular)
            };
            let reference = run(portable::trace);
            assert!(reference.r_diffuse > 0.25 && reference.photons == 20_000);
            assert_eq!(run(tracer), reference, "{name} tracer, {} layers", m.n_layers());
        }
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    #[cfg_attr(not(host_avx2), ignore = "skipped: no AVX2 with FMA on this CPU")]
    fn avx2_tracer_gives_the_portable_bits() {
        use std::arch::is_x86_feature_detected as has;
        assert!(has!("avx2") && has!("fma"), "this CPU has no AVX2 with FMA (the tests were built on another): rebuild them here");
        // SAFETY: AVX2 and FMA were detected above.
        unsafe { assert_portable_bits(avx2::trace, "AVX2") }
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    #[cfg_attr(not(host_avx512), ignore = "skipped: no AVX-512 (F, DQ, VL) with FMA on this CPU")]
    fn avx512_tracer_gives_the_portable_bits() {
        use std::arch::is_x86_feature_detected as has;
        let avx512 = has!("avx512f") && has!("avx512dq") && has!("avx512vl") && has!("fma");
        assert!(avx512, "this CPU has no AVX-512 with FMA (the tests were built on another): rebuild them here");
        // SAFETY: AVX-512 F/DQ/VL and FMA were detected above.
        unsafe { assert_portable_bits(avx512::trace, "AVX-512") }
    }

    /// Sixteen photons' generator states in lane form, and as scalar generators.
    fn sixteen_streams() -> ([[U8; 4]; 2], Vec<PhotonRng>) {
        let scalar: Vec<PhotonRng> = (0..L as u64).map(|i| PhotonRng::for_stream(3, 100 + i)).collect();
        let mut lanes = [[U8([0; W]); 4]; 2];
        for (j, r) in scalar.iter().enumerate() {
            for k in 0..4 {
                lanes[j / W][k].0[j % W] = r.0[k];
            }
        }
        (lanes, scalar)
    }

    /// `draw` (a kernel's vector draw) gives each lane its stream's [`PhotonRng::block`], three
    /// steps running, and leaves each lane's state where the scalar generator's is.
    fn assert_draw_is_the_block(draw: unsafe fn(&mut [[U8; 4]; 2]) -> [S16; BLOCK], name: &str) {
        let (mut lanes, mut scalar) = sixteen_streams();
        for _ in 0..3 {
            // SAFETY: the callers pass a kernel the processor has.
            let xi = unsafe { draw(&mut lanes) };
            for (j, r) in scalar.iter_mut().enumerate() {
                let b = r.block();
                for k in 0..BLOCK {
                    assert_eq!(xi[k].0[j].to_bits(), b[k].to_bits(), "{name}: lane {j}, uniform {k}");
                }
                assert_eq!(std::array::from_fn::<u64, 4, _>(|k| lanes[j / W][k].0[j % W]), r.0, "{name}: lane {j}'s state");
            }
        }
    }

    #[test]
    fn the_lanes_draw_each_photons_block() {
        // SAFETY: the array kernel needs no extra instruction set.
        assert_draw_is_the_block(|r| unsafe { ArrayKernel::draw(r) }, "array");
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: AVX2 and FMA were detected.
            assert_draw_is_the_block(|r| unsafe { PairKernel::draw(r) }, "AVX2");
        }
    }

    #[test]
    fn a_stop_request_ends_a_batch_unfinished() {
        // A batch asked to stop before its first step reports that it did not finish.
        let m = skin_with_junction();
        let mut t = Tally::new(GRID, m.n_layers(), false, false);
        assert!(!trace_batch(&m, ROULETTE, 1, 0, 10_000, &mut t, &AtomicBool::new(true)));
    }
}
