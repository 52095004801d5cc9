//! Photon lanes: `W` packets of one batch stepped together, in structure-of-arrays form and
//! without branches on the common path, so that the compiler vectorises it (AVX-512 or AVX2
//! chosen at run time) and no unpredictable branch is taken per step.
//!
//! [WJ92] MCML manual (Wang & Jacques), ch. 3 (hop, drop, spin, boundaries, roulette).
//!
//! One step of every lane computes, with selects instead of branches: the free path (drawn when
//! the last one was used up), the distances to the two surfaces of the lane's layer (a plane by
//! MCML's formula, a sinusoid by the joint root search of interface.rs), the absorption along the
//! segment (weight, deposit site), the move, the new direction after scattering, and the Fresnel
//! choice with the local normal. The physics is that of photon.rs; only rare events (a change of
//! layer, an escape, the end of a packet) are then handled lane by lane. A step whose interface
//! search does not settle within a few iterations (a near-tangent ray), or that has no end, is
//! traced by the scalar [`crate::photon::step`] instead, on the same random stream.
//!
//! Precision: positions, directions, weights, the Fresnel choice, the interface search and every
//! tally are f64. The elementary functions of a step (the free-path logarithm, 1 − e^(−μa d), the
//! deposit-site logarithm, the azimuth's cosine and sine) are evaluated in single precision, to a
//! few 1e-7 relative (fastmath.rs tests; a free path is exact to 6e-8 absolute, i.e. 1e-8 mm at
//! μs = 6 mm^-1): they move any tally by about that fraction, far below its statistical error,
//! and the energy bookkeeping stays exact (the weight tallied as absorbed is the weight the packet
//! loses). Directions after a Henyey–Greenstein rotation are renormalised.
//!
//! Determinism: the lanes of a batch are stepped in a fixed order, lane j draws only from stream
//! (seed, k·W + j), and the elementary functions are exact-operation polynomials (fastmath.rs),
//! so a batch gives the same bits on any thread and with any of the vector instruction sets.

// Index loops over the lanes are the form the compiler maps onto single vector instructions.
#![allow(clippy::needless_range_loop)]

use crate::fastmath::{cos_sin_turn, ln, ln_1p, ln_1p_near_zero, one_minus_exp_neg, LN_1P_NEAR_ZERO_MIN};
use crate::fresnel::reflectance_cos;
#[cfg(target_arch = "x86_64")]
use crate::avx512::{ZMask, Z8};
use crate::interface::{Search, Sheet, Surface};
use crate::medium::Medium;
use crate::photon::{step, Photon, Roulette, MAX_SEGMENTS};
use crate::rng::{next, stream_state, unit, PhotonRng};
use crate::simd::{Real, F8, M8, S8, U8, W};
use crate::tally::{PhotonSums, Tally};

/// Iterations of the lanes' joint interface search; a lane not settled by then (a near-tangent ray)
/// finishes its step in the scalar tracer, so the other lanes do not wait for it. 16 rather than
/// fewer: a scalar step costs more than the extra vector iterations (issue-3 corrugated benchmark).
/// (0 hands every step near a sinusoid to the scalar tracer: the cross-check in the tests.)
const LANE_SEARCH_ITERATIONS: usize = 16;
/// |g| below which scattering is isotropic (as in phase.rs).
const G_ISOTROPIC: f64 = 1e-6;
/// 1 − |uz| below which the direction is taken as along ±z in the rotation (as in phase.rs).
const ONE_MINUS_COSZERO: f64 = 1e-12;

/// What a lane needs of its current layer: optics, the indices beyond, and its two surfaces (a
/// plane's depth, or a sinusoid's parameters).
#[derive(Clone, Copy, Debug)]
struct LayerConsts {
    mu_a: f64,
    inv_mu_a: f64,
    mu_s: f64,
    inv_mu_s: f64,
    g: f64,
    /// η = n_layer / n_beyond at the top and at the bottom.
    eta_up: f64,
    eta_down: f64,
    z_top: f64,
    z_bot: f64,
    top_sinusoid: bool,
    bot_sinusoid: bool,
    top_sheet: Sheet<f64>,
    bot_sheet: Sheet<f64>,
    /// Crossing the top (bottom) surface of this layer leaves the tissue.
    top_exit: bool,
    bot_exit: bool,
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

fn layer_consts(m: &Medium) -> Vec<LayerConsts> {
    let n = m.n_layers();
    (0..n)
        .map(|l| {
            let (top, bot, lay) = (&m.surfaces[l], &m.surfaces[l + 1], &m.layers[l]);
            LayerConsts {
                mu_a: lay.mu_a,
                inv_mu_a: if lay.mu_a > 0.0 { 1.0 / lay.mu_a } else { 0.0 },
                mu_s: lay.mu_s,
                inv_mu_s: lay.inv_mu_s,
                g: lay.phase.g(),
                eta_up: lay.eta / if l == 0 { m.eta_above } else { m.layers[l - 1].eta },
                eta_down: lay.eta / if l + 1 == n { m.eta_below } else { m.layers[l + 1].eta },
                z_top: top.band().0,
                z_bot: bot.band().0,
                top_sinusoid: matches!(top, Surface::Sinusoid { .. }),
                bot_sinusoid: matches!(bot, Surface::Sinusoid { .. }),
                top_sheet: sheet(top),
                bot_sheet: sheet(bot),
                top_exit: l == 0,
                bot_exit: l + 1 == n,
            }
        })
        .collect()
}

/// Per-lane outcome of the vector part of a step.
struct Outcome {
    d: F8,
    cos_t: F8,
    dw: F8,
    site: [F8; 3],
    roulette: F8,
    up: M8,
    scalar: M8,
    transmit: M8,
    /// Lanes that lost (won) Russian roulette this step.
    dies: M8,
    revived: M8,
    /// Lanes whose segment deposits absorbed weight (live, absorbing layer).
    deposit: M8,
    /// Lanes needing a look one by one: scalar steps, crossings, roulette, the segment limit.
    rare: M8,
}

/// The packets of one batch in flight, one per lane, with their layers' constants per lane.
struct Lanes<'m> {
    m: &'m Medium,
    consts: Vec<LayerConsts>,
    roulette: Roulette,
    /// Every layer scatters isotropically (the spin needs no rotation).
    isotropic: bool,
    pos: [F8; 3],
    u: [F8; 3],
    w: F8,
    free_path: F8,
    mu_a: F8,
    inv_mu_a: F8,
    mu_s: F8,
    inv_mu_s: F8,
    g: F8,
    eta_up: F8,
    eta_down: F8,
    z_top: F8,
    z_bot: F8,
    top_sinusoid: M8,
    bot_sinusoid: M8,
    top_sheet: Sheet<F8>,
    bot_sheet: Sheet<F8>,
    top_exit: M8,
    bot_exit: M8,
    /// Rounds of the vector interface search before a lane goes scalar.
    search_iterations: usize,
    layer: [usize; W],
    /// Segments travelled (whole numbers, exact in f64) and weight absorbed by each packet, in
    /// all and in its current layer (handed to the tally when it leaves the layer).
    segments: F8,
    absorbed: F8,
    absorbed_in_layer: F8,
    active: M8,
    records_paths: bool,
    rng: [U8; 4],
    sums: Vec<PhotonSums>,
}

impl<'m> Lanes<'m> {
    /// The lanes of batch `batch`: lane j draws from stream batch·W + j.
    fn new(m: &'m Medium, roulette: Roulette, seed: u64, batch: u64, search_iterations: usize, tally: &Tally) -> Self {
        let mut rng = [U8([0; W]); 4];
        for j in 0..W {
            let s = stream_state(seed, batch * W as u64 + j as u64);
            for k in 0..4 {
                rng[k].0[j] = s[k];
            }
        }
        let z = F8::splat(0.0);
        let no = M8([0; W]);
        Self {
            m,
            consts: layer_consts(m),
            roulette,
            isotropic: m.layers.iter().all(|l| l.phase.g().abs() < G_ISOTROPIC),
            pos: [z; 3],
            u: [z; 3],
            w: z,
            free_path: z,
            mu_a: z,
            inv_mu_a: z,
            mu_s: z,
            inv_mu_s: z,
            g: z,
            eta_up: F8::splat(1.0),
            eta_down: F8::splat(1.0),
            z_top: z,
            z_bot: z,
            top_sinusoid: no,
            bot_sinusoid: no,
            top_sheet: Sheet { z_mean: z, amplitude: z, kx: z, ky: z, phase_x: z, phase_y: z },
            bot_sheet: Sheet { z_mean: z, amplitude: z, kx: z, ky: z, phase_x: z, phase_y: z },
            top_exit: no,
            bot_exit: no,
            search_iterations,
            layer: [0; W],
            segments: z,
            absorbed: z,
            absorbed_in_layer: z,
            active: no,
            records_paths: !tally.new_photon(m.n_layers()).path_is_empty(),
            rng,
            sums: (0..W).map(|_| tally.new_photon(m.n_layers())).collect(),
        }
    }

    /// Starts a packet in lane `j` [WJ92 ch. 3, "launching"].
    #[inline(always)]
    fn launch(&mut self, j: usize) {
        let mut sums = std::mem::take(&mut self.sums[j]);
        sums.reset();
        let p = Photon::launch(self.m, sums);
        self.set_layer(j, p.layer);
        self.store(j, p);
        self.active.0[j] = u64::MAX;
    }

    /// Ends the packet in lane j: its sums go to the tally; the lane takes the next photon if
    /// `more`, else falls idle.
    #[inline(always)]
    fn close(&mut self, j: usize, more: bool, tally: &mut Tally) {
        self.leave_layer(j, tally);
        self.sums[j].add_absorbed(self.absorbed.0[j]);
        self.absorbed.0[j] = 0.0;
        tally.close_photon(&self.sums[j]);
        self.active.0[j] = 0;
        if more {
            self.launch(j);
        }
    }

    /// Lane j's absorption in its layer goes to the tally.
    #[inline(always)]
    fn leave_layer(&mut self, j: usize, tally: &mut Tally) {
        tally.absorb_in_layer(self.layer[j], self.absorbed_in_layer.0[j]);
        self.absorbed_in_layer.0[j] = 0.0;
    }

    /// Lane j enters `layer`.
    #[inline(always)]
    fn set_layer(&mut self, j: usize, layer: usize) {
        let c = self.consts[layer];
        self.layer[j] = layer;
        self.mu_a.0[j] = c.mu_a;
        self.inv_mu_a.0[j] = c.inv_mu_a;
        self.mu_s.0[j] = c.mu_s;
        self.inv_mu_s.0[j] = c.inv_mu_s;
        self.g.0[j] = c.g;
        self.eta_up.0[j] = c.eta_up;
        self.eta_down.0[j] = c.eta_down;
        self.z_top.0[j] = c.z_top;
        self.z_bot.0[j] = c.z_bot;
        let flag = |on: bool| if on { u64::MAX } else { 0 };
        self.top_sinusoid.0[j] = flag(c.top_sinusoid);
        self.bot_sinusoid.0[j] = flag(c.bot_sinusoid);
        // A sheet is read only in lanes whose layer has that sinusoid, so a plane's stays unset.
        for (lane, one, on) in [(&mut self.top_sheet, c.top_sheet, c.top_sinusoid), (&mut self.bot_sheet, c.bot_sheet, c.bot_sinusoid)] {
            if !on {
                continue;
            }
            lane.z_mean.0[j] = one.z_mean;
            lane.amplitude.0[j] = one.amplitude;
            lane.kx.0[j] = one.kx;
            lane.ky.0[j] = one.ky;
            lane.phase_x.0[j] = one.phase_x;
            lane.phase_y.0[j] = one.phase_y;
        }
        self.top_exit.0[j] = flag(c.top_exit);
        self.bot_exit.0[j] = flag(c.bot_exit);
    }

    /// Lane j as a scalar packet (its sums moved out) and back.
    fn load(&mut self, j: usize) -> Photon {
        Photon {
            pos: self.pos.map(|v| v.0[j]),
            u: self.u.map(|v| v.0[j]),
            w: self.w.0[j],
            layer: self.layer[j],
            free_path: self.free_path.0[j],
            segments: self.segments.0[j] as u64,
            sums: std::mem::take(&mut self.sums[j]),
        }
    }

    fn store(&mut self, j: usize, p: Photon) {
        for k in 0..3 {
            self.pos[k].0[j] = p.pos[k];
            self.u[k].0[j] = p.u[k];
        }
        self.w.0[j] = p.w;
        self.free_path.0[j] = p.free_path;
        self.segments.0[j] = p.segments as f64;
        self.sums[j] = p.sums;
        if p.layer != self.layer[j] {
            self.set_layer(j, p.layer);
        }
    }

    /// One step of lane j by the scalar tracer, on the lane's own stream. Returns whether the
    /// packet lives on.
    fn step_scalar(&mut self, j: usize, tally: &mut Tally) -> bool {
        let mut p = self.load(j);
        let mut rng = PhotonRng(self.rng.map(|s| s.0[j]));
        self.leave_layer(j, tally);
        let alive = step(self.m, self.roulette, &mut p, &mut rng, tally);
        for k in 0..4 {
            self.rng[k].0[j] = rng.0[k];
        }
        self.store(j, p);
        alive
    }

    /// The absorbed weight of every lane that deposited some, into the depth bins (the sums per
    /// layer are handed over by [`Lanes::leave_layer`]).
    #[inline(always)]
    fn deposit(&self, o: &Outcome, tally: &mut Tally) {
        tally.deposit_lanes(o.deposit.bits(), &o.dw.0, [&o.site[0].0, &o.site[1].0, &o.site[2].0]);
    }

    /// The per-lane part of a step: deposits, paths, then the lanes with rare events one by one;
    /// a lane whose packet ended takes the next photon of the batch while any is left.
    #[inline(always)]
    fn finish_lanes(&mut self, o: &Outcome, photons: u64, launched: &mut u64, tally: &mut Tally) {
        self.deposit(o, tally);
        if self.records_paths {
            for j in 0..W {
                if self.active.get(j) && !o.scalar.get(j) {
                    self.sums[j].add_path(self.layer[j], o.d.0[j]);
                }
            }
        }
        let mut rare = o.rare.bits();
        while rare != 0 {
            let j = rare.trailing_zeros() as usize;
            rare &= rare - 1;
            let alive = if o.scalar.get(j) { self.step_scalar(j, tally) } else { self.finish_rare(j, o, tally) };
            if !alive {
                let more = *launched < photons;
                self.close(j, more, tally);
                *launched += u64::from(more);
            }
        }
    }

    /// The rare events of a lane whose step the vector part completed: a crossing (escape or a
    /// change of layer), roulette, the segment limit. Returns whether the packet lives on.
    #[inline(always)]
    fn finish_rare(&mut self, j: usize, o: &Outcome, tally: &mut Tally) -> bool {
        let layer = self.layer[j];
        if o.transmit.get(j) {
            let (x, y, w, cos_t) = (self.pos[0].0[j], self.pos[1].0[j], self.w.0[j], o.cos_t.0[j]);
            match (o.up.get(j), layer) {
                (true, 0) => {
                    tally.reflect(&mut self.sums[j], x, y, cos_t, w);
                    return false;
                }
                (false, l) if l + 1 == self.m.n_layers() => {
                    tally.transmit(&mut self.sums[j], x, y, cos_t, w);
                    return false;
                }
                (true, l) => {
                    self.leave_layer(j, tally);
                    self.set_layer(j, l - 1)
                }
                (false, l) => {
                    self.leave_layer(j, tally);
                    self.set_layer(j, l + 1)
                }
            }
        }
        if o.dies.get(j) || o.revived.get(j) {
            self.sums[j].add_roulette(o.roulette.0[j]);
            if o.dies.get(j) {
                return false;
            }
            self.w.0[j] /= self.roulette.chance; // the survivor's weight, w/m [WJ92 ch. 3]
        }
        if self.segments.0[j] > MAX_SEGMENTS as f64 {
            tally.lose(self.w.0[j]);
            return false;
        }
        true
    }
}

/// Where the step of each lane ends: its free path and length; whether it reaches a surface,
/// the top one (`up`) or the bottom one, and whether that is a sinusoid; the depth of the plane
/// hit; and whether the scalar tracer must take the step.
struct Geometry {
    fp: F8,
    d: F8,
    plane: F8,
    hit: M8,
    up: M8,
    sinusoid: M8,
    scalar: M8,
    /// Where a sinusoid is hit: (sin P, cos P, sin Q, cos Q) of its phases there (interface.rs).
    trig: [F8; 4],
}

/// Absorption along the segment: the weight lost, its deposit site and the weight left.
struct Absorption {
    dw: F8,
    site: [F8; 3],
    w: F8,
}

/// Direction after the step and the Fresnel outcome at the plane.
struct Turn {
    u: [F8; 3],
    cos_t: F8,
    transmit: M8,
}

/// Six uniforms per lane, one per use (free path, absorption site, cos θ, azimuth, Fresnel,
/// roulette), each lane from its own stream; all are drawn every step, used or not. The free
/// path and roulette get 52 random bits each; site, cos θ, azimuth and the Fresnel choice get
/// the two 32-bit halves of one draw each (resolution 2^−32, finer than the single precision
/// in which site and azimuth are evaluated).
#[inline(always)]
fn k_draw(rng: &mut [U8; 4]) -> [F8; 6] {
    let mut xi = [F8::splat(0.0); 6];
    for x in xi.iter_mut() {
        *x = unit::<F8>(next(rng));
    }
    xi
}

/// Free path, distances to the two surfaces of the layer and the nearest event [WJ92 ch. 3,
/// "step size", "hit boundary"]: a plane by MCML's formula, a sinusoid by the lanes' joint root
/// search (interface.rs). A search that stops early, or a step without end, goes scalar.
#[inline(always)]
unsafe fn k_geometry<K: SearchKernel>(l: &Lanes, xi_path: &F8) -> Geometry {
    let c = F8::splat;
    let (z, uz) = (l.pos[2], l.u[2]);
    // s = −ln ξ' with ξ' = 1 − ξ in [2^−52, 1], in single precision (module docs): finite always.
    let fresh = -ln(S8::from_f8(c(1.0) - *xi_path)).to_f8();
    let fp = F8::select(l.free_path.eq(c(0.0)), fresh, l.free_path);
    let to_scatter = F8::select(l.mu_s.eq(c(0.0)), c(f64::INFINITY), fp * l.inv_mu_s); // clear layer: ∞
    let (up, down) = (uz.lt(c(0.0)), c(0.0).lt(uz));
    let inf = c(f64::INFINITY);
    // The plane ahead (the top one when going up), one division for both.
    let to_plane = ((F8::select(up, l.z_top, l.z_bot) - z) / uz).max(c(0.0));
    let mut to_top = F8::select(up & !l.top_sinusoid, to_plane, inf);
    let mut to_bot = F8::select(down & !l.bot_sinusoid, to_plane, inf);
    let mut unresolved = up & !up;
    let (mut trig_top, mut trig_bot) = ([c(0.0); 4], [c(0.0); 4]);
    let sinusoids = l.active & (l.top_sinusoid | l.bot_sinusoid);
    if F8::any(sinusoids) {
        // Below the top surface (σ = −1), above the bottom one (σ = +1).
        if F8::any(l.active & l.top_sinusoid & l.bot_sinusoid) {
            // Some layer between two sinusoids: the top one first, then the bottom one up to it.
            let top = K::first_crossing(&l.top_sheet, l.pos, l.u, c(-1.0), to_scatter, l.active & l.top_sinusoid, l.search_iterations);
            to_top = F8::select(top.hit, top.t, to_top);
            let bot = K::first_crossing(&l.bot_sheet, l.pos, l.u, c(1.0), to_scatter.min(to_top), l.active & l.bot_sinusoid, l.search_iterations);
            to_bot = F8::select(bot.hit, bot.t, to_bot);
            unresolved = top.unresolved | bot.unresolved;
            (trig_top, trig_bot) = (top.trig, bot.trig);
        } else {
            // At most one sinusoid per lane: one search of each lane's own, up to the plane on the
            // other side (or the scattering site), so lanes above and below it search together.
            let on_top = l.top_sinusoid;
            let s = pick_sheet(on_top, &l.top_sheet, &l.bot_sheet);
            let sigma = F8::select(on_top, c(-1.0), c(1.0));
            let found = K::first_crossing(&s, l.pos, l.u, sigma, to_scatter.min(to_top.min(to_bot)), sinusoids, l.search_iterations);
            to_top = F8::select(found.hit & on_top, found.t, to_top);
            to_bot = F8::select(found.hit & !on_top, found.t, to_bot);
            unresolved = found.unresolved;
            (trig_top, trig_bot) = (found.trig, found.trig);
        }
    }
    let hit_top = to_top.lt(to_scatter) & to_top.le(to_bot);
    let hit_bot = to_bot.lt(to_scatter) & to_bot.lt(to_top);
    let d = F8::select(hit_top, to_top, F8::select(hit_bot, to_bot, to_scatter));
    let sinusoid = (hit_top & l.top_sinusoid) | (hit_bot & l.bot_sinusoid);
    let trig = [0, 1, 2, 3].map(|k| F8::select(hit_top, trig_top[k], trig_bot[k]));
    let scalar = unresolved | d.eq(inf);
    Geometry { fp, d, plane: F8::select(hit_top, l.z_top, l.z_bot), hit: hit_top | hit_bot, up: hit_top, sinusoid, scalar, trig }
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

/// Absorption along the segment and its deposit site by inversion (see photon.rs, rng.rs).
#[inline(always)]
fn k_absorb(mu_a: &F8, inv_mu_a: &F8, d: &F8, w: &F8, xi_site: &F8, pos: &[F8; 3], u: &[F8; 3]) -> Absorption {
    let one_minus_att = one_minus_exp_neg(S8::from_f8(*mu_a * *d)).to_f8();
    let dw = *w * one_minus_att;
    // t = −ln(1 − ξ(1 − e^(−μa d)))/μa; when every lane's argument is near 1 (short or weakly
    // absorbing segments, the common case) the cheaper near-zero form serves all lanes.
    let y = S8::from_f8(-*xi_site * one_minus_att);
    let near = S8::splat(LN_1P_NEAR_ZERO_MIN).le(y);
    let ln_arg = if S8::all(near) { ln_1p_near_zero(y) } else { ln_1p(y) }.to_f8();
    let t = (-ln_arg * *inv_mu_a).min(*d); // μa = 0: y = 0 and t = 0
    Absorption { dw, site: [pos[0] + u[0] * t, pos[1] + u[1] * t, pos[2] + u[2] * t], w: *w - dw }
}

/// New direction after scattering [WJ92 ch. 3, "scattering"]: HG inversion and MCML's rotation
/// as in phase.rs (isotropic: uniform on the sphere; near ±z: the lab frame).
#[inline(always)]
fn k_spin(g: &F8, xi_cos: &F8, xi_azimuth: &F8, u: &[F8; 3]) -> [F8; 3] {
    let c = F8::splat;
    let (g, [ux, uy, uz]) = (*g, *u);
    let iso = g.abs().lt(c(G_ISOTROPIC));
    let tmp = (c(1.0) - g * g) / (c(1.0) - g + c(2.0) * g * *xi_cos);
    let cos_hg = ((c(1.0) + g * g - tmp * tmp) / (c(2.0) * g)).max(c(-1.0)).min(c(1.0));
    let ct = F8::select(iso, c(2.0) * *xi_cos - c(1.0), cos_hg);
    let st = (c(1.0) - ct * ct).max(c(0.0)).sqrt();
    let (cp, sp) = azimuth(xi_azimuth);
    let temp = (c(1.0) - uz * uz).sqrt();
    let frame = c(ONE_MINUS_COSZERO).lt(c(1.0) - uz.abs());
    let plain = iso | !frame;
    let v = [
        F8::select(plain, st * cp, st * (ux * uz * cp - uy * sp) / temp + ux * ct),
        F8::select(plain, st * sp, st * (uy * uz * cp + ux * sp) / temp + uy * ct),
        F8::select(iso, ct, F8::select(frame, -st * cp * temp + uz * ct, F8::select(uz.lt(c(0.0)), -ct, ct))),
    ];
    // Rotations compound the single-precision error of (cos ψ, sin ψ): renormalise.
    let inv = c(1.0) / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] * inv, v[1] * inv, v[2] * inv]
}

/// (cos ψ, sin ψ) of the azimuth ψ = 2πξ, in single precision (module docs).
#[inline(always)]
fn azimuth(xi: &F8) -> (F8, F8) {
    let (c, s) = cos_sin_turn(S8::from_f8(*xi));
    (c.to_f8(), s.to_f8())
}

/// New direction after isotropic scattering: uniform on the sphere, cos θ = 2ξ − 1 (phase.rs).
#[inline(always)]
fn k_spin_isotropic(_g: &F8, xi_cos: &F8, xi_azimuth: &F8, _u: &[F8; 3]) -> [F8; 3] {
    let c = F8::splat;
    let ct = c(2.0) * *xi_cos - c(1.0);
    let st = (c(1.0) - ct * ct).max(c(0.0)).sqrt();
    let (cp, sp) = azimuth(xi_azimuth);
    [st * cp, st * sp, ct]
}

/// The Fresnel choice at the surface hit, "all or none" [WJ92 ch. 3, "reflection or
/// transmission"], with the local normal n oriented along the travel (±z for a plane), and the
/// direction after the step: spun, reflected (u − 2(u·n)n) or refracted (η u + (cos θt − η cos θi) n,
/// which for a plane is MCML's Snell in direction cosines) [BW99 §1.5.1].
#[inline(always)]
fn k_boundary(l: &Lanes, g: &Geometry, spun: &[F8; 3], xi_fresnel: &F8) -> Turn {
    let c = F8::splat;
    if !F8::any(g.hit) {
        // No lane reaches a surface: every lane scatters (the selects below would pick `spun`).
        return Turn { u: *spun, cos_t: c(0.0), transmit: g.hit };
    }
    let u = l.u;
    let mut n = [c(0.0), c(0.0), F8::select(u[2].lt(c(0.0)), c(-1.0), c(1.0))];
    let mut cos_i = u[2].abs();
    if F8::any(g.sinusoid) {
        let (ns, cs) = pick_sheet(g.up, &l.top_sheet, &l.bot_sheet).normal_from_trig(g.trig, u);
        n = [F8::select(g.sinusoid, ns[0], n[0]), F8::select(g.sinusoid, ns[1], n[1]), F8::select(g.sinusoid, ns[2], n[2])];
        cos_i = F8::select(g.sinusoid, cs, cos_i);
    }
    let eta = F8::select(g.up, l.eta_up, l.eta_down);
    let (r, cos_t) = reflectance_cos(eta, cos_i);
    let reflect = xi_fresnel.lt(r);
    let mut turned = *spun;
    for k in 0..3 {
        let reflected = u[k] - c(2.0) * cos_i * n[k];
        let refracted = eta * u[k] + (cos_t - eta * cos_i) * n[k];
        turned[k] = F8::select(g.hit, F8::select(reflect, reflected, refracted), spun[k]);
    }
    Turn { u: turned, cos_t, transmit: g.hit & !reflect }
}

/// Russian roulette below the threshold [WJ92 ch. 3, "photon termination"], then the write-back
/// (selects: a scalar lane keeps its state and the free path drawn).
#[inline(always)]
fn k_commit(l: &mut Lanes, g: &Geometry, a: &Absorption, t: &Turn, xi_roulette: &F8) -> Outcome {
    let c = F8::splat;
    let Roulette { weight_threshold, chance } = l.roulette;
    let w = a.w;
    // A packet leaving the tissue is tallied with its weight; the others play roulette.
    let escapes = t.transmit & ((g.up & l.top_exit) | (!g.up & l.bot_exit));
    let low = w.lt(c(weight_threshold)) & !escapes;
    let survives = c(0.0).lt(w) & xi_roulette.lt(c(chance));
    // A survivor's weight is divided by the chance in finish_rare (rare: no vector division).
    let roulette = F8::select(low, F8::select(survives, w * c(1.0 / chance - 1.0), -w), c(0.0));
    let [x, y, z] = l.pos;
    let [ux, uy, uz] = l.u;
    // A packet reaching a plane is put exactly on it.
    let moved = [x + ux * g.d, y + uy * g.d, F8::select(g.hit & !g.sinusoid, g.plane, z + uz * g.d)];
    for k in 0..3 {
        l.pos[k] = F8::select(g.scalar, l.pos[k], moved[k]);
        l.u[k] = F8::select(g.scalar, l.u[k], t.u[k]);
    }
    l.w = F8::select(g.scalar, l.w, w);
    let carried = (g.fp - g.d * l.mu_s).max(c(0.0));
    l.free_path = F8::select(g.scalar, g.fp, F8::select(g.hit, carried, c(0.0)));
    let live = l.active & !g.scalar;
    let absorbed = F8::select(live, a.dw, c(0.0));
    l.absorbed = l.absorbed + absorbed;
    l.absorbed_in_layer = l.absorbed_in_layer + absorbed;
    l.segments = l.segments + F8::select(live, c(1.0), c(0.0));
    let over = c(MAX_SEGMENTS as f64).lt(l.segments);
    let rare = (live & (t.transmit | low | over)) | (l.active & g.scalar);
    let deposit = live & c(0.0).lt(l.mu_a);
    Outcome { d: g.d, cos_t: t.cos_t, dw: a.dw, site: a.site, roulette, up: g.up, scalar: g.scalar, transmit: t.transmit, dies: low & !survives, revived: low & survives, deposit, rare }
}

/// The vector part of one step (see the module docs): draw, geometry, absorption, spin, the
/// boundary and the write-back, inlined into one function per instruction set.
#[inline(always)]
unsafe fn k_step<K: SearchKernel>(l: &mut Lanes) -> Outcome {
    let xi = k_draw(&mut l.rng);
    let g = k_geometry::<K>(l, &xi[0]);
    let a = k_absorb(&l.mu_a, &l.inv_mu_a, &g.d, &l.w, &xi[1], &l.pos, &l.u);
    let spun = if l.isotropic { k_spin_isotropic(&l.g, &xi[2], &xi[3], &l.u) } else { k_spin(&l.g, &xi[2], &xi[3], &l.u) };
    let t = k_boundary(l, &g, &spun, &xi[4]);
    k_commit(l, &g, &a, &t, &xi[5])
}

/// Stamps out the batch tracer for one instruction set: the lane loop, its vector step and the
/// per-lane work, all compiled for that set (every operation is exact, so all give the same bits).
macro_rules! tracer_for {
    ($name:ident, $search:ty $(, $features:literal)?) => {
        mod $name {
            use super::*;
            $(#[target_feature(enable = $features)])?
            #[inline(never)]
            pub(super) unsafe fn trace(m: &Medium, roulette: Roulette, seed: u64, batch: u64, photons: u64, search_iterations: usize, tally: &mut Tally) {
                // SAFETY: the caller guarantees this tracer's features, which include $search's.
                unsafe { trace_lanes::<$search>(m, roulette, seed, batch, photons, search_iterations, tally) }
            }
        }
    };
}

#[cfg(target_arch = "x86_64")]
tracer_for!(avx512, RegisterSearch, "avx512f,avx512dq,avx512vl,avx2");
#[cfg(target_arch = "x86_64")]
tracer_for!(avx2, ArraySearch, "avx2");
tracer_for!(portable, ArraySearch);

/// How a tracer runs the lanes' interface root search ([`Sheet::first_crossing`]).
trait SearchKernel {
    /// # Safety
    /// The processor must have the instruction set the kernel uses.
    unsafe fn first_crossing(s: &Sheet<F8>, p: [F8; 3], u: [F8; 3], sigma: F8, t_max: F8, search: M8, iterations: usize) -> Search<F8>;
}

/// The search on the array form `F8`, for any instruction set.
struct ArraySearch;

impl SearchKernel for ArraySearch {
    #[inline(always)]
    unsafe fn first_crossing(s: &Sheet<F8>, p: [F8; 3], u: [F8; 3], sigma: F8, t_max: F8, search: M8, iterations: usize) -> Search<F8> {
        s.first_crossing(p, u, sigma, t_max, search, iterations)
    }
}

/// The same search, with the same operations, on AVX-512 registers (avx512.rs): the array form's
/// search loop is compiled into mixed 128/256/512-bit code, this one into 512-bit code only.
#[cfg(target_arch = "x86_64")]
struct RegisterSearch;

#[cfg(target_arch = "x86_64")]
impl SearchKernel for RegisterSearch {
    #[inline(always)]
    unsafe fn first_crossing(s: &Sheet<F8>, p: [F8; 3], u: [F8; 3], sigma: F8, t_max: F8, search: M8, iterations: usize) -> Search<F8> {
        // SAFETY: the caller guarantees AVX-512F/DQ (this kernel runs in the AVX-512 tracer only).
        let z = |x: F8| unsafe { Z8::load(&x) };
        let sheet = Sheet { z_mean: z(s.z_mean), amplitude: z(s.amplitude), kx: z(s.kx), ky: z(s.ky), phase_x: z(s.phase_x), phase_y: z(s.phase_y) };
        let r = sheet.first_crossing(p.map(z), u.map(z), z(sigma), z(t_max), ZMask::from_m8(search), iterations);
        Search { t: r.t.store(), hit: r.hit.to_m8(), unresolved: r.unresolved.to_m8(), trig: r.trig.map(Z8::store) }
    }
}

/// Traces `photons` photons of batch `batch` through the lanes, into `tally`, with the widest
/// instruction set the processor has.
pub fn trace_batch(m: &Medium, roulette: Roulette, seed: u64, batch: u64, photons: u64, tally: &mut Tally) {
    trace_batch_searching(m, roulette, seed, batch, photons, LANE_SEARCH_ITERATIONS, tally)
}

/// [`trace_batch`] with `search_iterations` rounds of the vector interface search.
fn trace_batch_searching(m: &Medium, roulette: Roulette, seed: u64, batch: u64, photons: u64, search_iterations: usize, tally: &mut Tally) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::is_x86_feature_detected as has;
        // SAFETY: each tracer runs only where the processor has the features it was compiled for.
        if has!("avx512f") && has!("avx512dq") && has!("avx512vl") {
            return unsafe { avx512::trace(m, roulette, seed, batch, photons, search_iterations, tally) };
        }
        if has!("avx2") {
            return unsafe { avx2::trace(m, roulette, seed, batch, photons, search_iterations, tally) };
        }
    }
    // SAFETY: the portable tracer needs no extra features.
    unsafe { portable::trace(m, roulette, seed, batch, photons, search_iterations, tally) }
}

/// The batch loop: full lanes while photons are left (a finished lane takes the next photon),
/// each step vector first, then the per-lane work.
#[inline(always)]
///
/// # Safety
/// The processor must have the instruction set that `K` uses.
unsafe fn trace_lanes<K: SearchKernel>(m: &Medium, roulette: Roulette, seed: u64, batch: u64, photons: u64, search_iterations: usize, tally: &mut Tally) {
    let mut lanes = Lanes::new(m, roulette, seed, batch, search_iterations, tally);
    let mut launched = 0;
    for j in 0..W {
        if launched < photons {
            lanes.launch(j);
            launched += 1;
        }
    }
    while lanes.active.bits() != 0 {
        // SAFETY: the caller guarantees K's instruction set.
        let o = unsafe { k_step::<K>(&mut lanes) };
        lanes.finish_lanes(&o, photons, &mut launched, tally);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Grid;
    use crate::stack::{Interface, Layer, Stack};

    const ROULETTE: Roulette = Roulette { weight_threshold: 1e-4, chance: 0.1 };
    const GRID: Grid = Grid { dz_mm: 0.01, nz: 100, dr_mm: 0.01, nr: 100, na: 5 };

    /// The issue-3 five-layer skin stack with its corrugated junction (A 0.04 mm, period 0.15 mm).
    fn skin_with_junction() -> Medium {
        let l = |eta, mu_a_per_mm, mu_s_per_mm, thickness_mm| Layer { eta, mu_a_per_mm, mu_s_per_mm, g: 0.0, thickness_mm };
        let layers = vec![l(1.53, 0.2, 6.0, 0.02), l(1.34, 0.8, 6.0, 0.08), l(1.395, 0.25, 3.5, 0.18), l(1.39, 0.15, 3.0, 1.82), l(1.44, 0.03, 1.5, 5.9)];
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
            trace_batch_searching(&m, ROULETTE, seed, k, 10_000, search_iterations, &mut t);
            total.fold(t);
        }
        let r = total.to_result(m.r_specular);
        [(r.r_diffuse, r.r_diffuse_stderr), (r.t_total, r.t_total_stderr), (r.a_total, r.a_total_stderr)]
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
    fn every_instruction_set_gives_the_same_bits() {
        // The module's determinism contract, on the corrugated stack (planes, the array-form and
        // the register-form root search, the scalar tracer): one batch through each tracer this
        // processor can run, every tally compared bit for bit. A build that miscompiles one of
        // them (docs/transport.md, build note) fails here.
        let m = skin_with_junction();
        let run = |trace: unsafe fn(&Medium, Roulette, u64, u64, u64, usize, &mut Tally)| {
            let mut t = Tally::new(GRID, m.n_layers(), true, false);
            // SAFETY: each tracer is called below only where the processor has its features.
            unsafe { trace(&m, ROULETTE, 5, 0, 20_000, LANE_SEARCH_ITERATIONS, &mut t) };
            t.to_result(m.r_specular)
        };
        let reference = run(portable::trace);
        assert!(reference.r_diffuse > 0.25 && reference.photons == 20_000);
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx2") {
                assert_eq!(run(avx2::trace), reference, "AVX2 tracer");
            }
            if has!("avx512f") && has!("avx512dq") && has!("avx512vl") {
                assert_eq!(run(avx512::trace), reference, "AVX-512 tracer");
            }
        }
    }
}
