//! Raw weight sums of one photon batch, folded batch by batch in a fixed order, and their scaling
//! to per-photon quantities [WJZ95].
//!
//! [WJZ95] Wang, Jacques & Zheng (1995), MCML; MCML 1.2.2 Drop(), RecordR/T(), ScaleRdTt(),
//!         ScaleA() (bin indices ir = ⌊r/dr⌋, iz = ⌊z/dz⌋,
//!         ia = ⌊α/da⌋, and the bin-centre areas, volumes and solid angles used to scale them).

use std::f64::consts::PI;

use rayon::prelude::*;

use crate::config::{Grid, MAX_BINS, MAX_BINS_2D};
use crate::result::{Exits, RunResult};
use crate::simd::L;

const _: () = assert!(MAX_BINS <= i32::MAX as usize, "bin indices are converted through i32");
const _: () = assert!(MAX_BINS_2D + MAX_BINS <= u32::MAX as usize, "A(r, z) cells (nr · (nz + 1)) are indexed in u32");

/// Asks for the cache line of `v[i]` ahead of its use: no effect on any value, and none at all
/// where the instruction set has no prefetch (on x86-64 it is in the baseline, SSE).
#[inline(always)]
fn prefetch(v: &[f64], i: usize) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        // SAFETY: SSE is in every x86-64 processor (the target's baseline), and a prefetch of any
        // address is harmless (it never faults or changes memory), so no bounds check.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(v.as_ptr().wrapping_add(i).cast()) };
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (v, i);
}

/// ⌊v⌋ for v ≥ 0, capped at `cap` (NaN gives 0; caps are grid sizes, at most `MAX_BINS`).
#[inline(always)]
fn bin(v: f64, cap: usize) -> usize {
    debug_assert!(cap <= MAX_BINS);
    let v = v.max(0.0).min(cap.min(MAX_BINS) as f64);
    // SAFETY: v is finite and in [0, MAX_BINS] after the clamp, so the truncation fits an i32 (a
    // conversion that vectorises, unlike the one to a 64-bit integer without AVX-512).
    unsafe { v.to_int_unchecked::<i32>() as usize }
}

/// `n` zeros, written into the allocation. `vec![0.0; n]` of a large array maps its pages lazily
/// to the kernel's shared zero page: the first addition into a cell then faults twice (the read
/// maps the zero page, the write copies it) and the copy-on-write fault flushes the old mapping
/// from every other processor running the process, an inter-processor interrupt, costly in a
/// virtual machine. Written zeros fault each page once, with no flush. (`black_box` keeps the
/// compiler from turning the written zeros back into a zeroed allocation.)
fn written_zeros(n: usize) -> Vec<f64> {
    let mut v = Vec::with_capacity(n);
    v.resize(n, std::hint::black_box(0.0));
    v
}

/// Per-photon sums and their squares, for the means and standard errors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Moments {
    sum: f64,
    sum_sq: f64,
}

impl Moments {
    fn add(&mut self, x: f64) {
        self.sum += x;
        self.sum_sq += x * x;
    }

    fn fold(&mut self, o: &Moments) {
        self.sum += o.sum;
        self.sum_sq += o.sum_sq;
    }

    /// (mean, standard error of the mean) over `n` photons.
    fn mean_stderr(&self, n: u64) -> (f64, f64) {
        let nf = n as f64;
        let mean = self.sum / nf;
        if n < 2 {
            return (mean, f64::NAN);
        }
        let var = ((self.sum_sq / nf - mean * mean) * nf / (nf - 1.0)).max(0.0);
        (mean, (var / nf).sqrt())
    }
}

/// What one packet has contributed so far; the packet carries it and hands it to
/// [`Tally::close_photon`] when it ends.
#[derive(Clone, Debug, Default)]
pub struct PhotonSums {
    reflected: f64,
    transmitted: f64,
    absorbed: f64,
    roulette: f64,
    /// Path length (mm) per layer; empty unless exit records are kept.
    path_mm: Vec<f64>,
}

impl PhotonSums {
    /// Zero sums for a new packet; `n_path_layers` is 0 when paths are not recorded.
    pub fn new(n_path_layers: usize) -> Self {
        Self { path_mm: vec![0.0; n_path_layers], ..Self::default() }
    }

    /// Whether these sums keep no path lengths (exit records off).
    pub fn path_is_empty(&self) -> bool {
        self.path_mm.is_empty()
    }

    /// Zeroes the sums for the next packet, keeping the path buffer.
    pub fn reset(&mut self) {
        let path = std::mem::take(&mut self.path_mm);
        *self = Self { path_mm: path, ..Self::default() };
        self.path_mm.iter_mut().for_each(|p| *p = 0.0);
    }

    /// Weight absorbed by the packet, tallied elsewhere.
    #[inline]
    pub fn add_absorbed(&mut self, dw: f64) {
        self.absorbed += dw;
    }

    /// Russian roulette changed the packet's weight by `dw` (−w if it died, w(1/m − 1) if it lived).
    #[inline]
    pub fn add_roulette(&mut self, dw: f64) {
        self.roulette += dw;
    }

    /// Adds a path length (mm) travelled in `layer`, when paths are recorded.
    #[inline]
    pub fn add_path(&mut self, layer: usize, length_mm: f64) {
        if let Some(p) = self.path_mm.get_mut(layer) {
            *p += length_mm;
        }
    }
}

/// Raw (unscaled) weight sums.
#[derive(Clone, Debug)]
pub struct Tally {
    grid: Grid,
    inv_dz: f64,
    inv_dr: f64,
    inv_da: f64,
    record_2d: bool,
    photons: u64,
    a_layer: Vec<f64>,
    /// A(z): nz bins then the overflow; summed here only without the 2-D arrays (with them, A(z)
    /// is A(r, z) summed over the rings, [`Tally::a_z`]).
    a_z: Vec<f64>,
    rd_r: Vec<f64>, // nr rings then the overflow
    tt_r: Vec<f64>,
    rd_a: Vec<f64>,
    tt_a: Vec<f64>,
    /// A(r, z): nr rings of nz + 1 depth bins each, the last for the depths beyond the grid (folded
    /// into bin nz − 1 in the result, as MCML does).
    a_rz: Vec<f64>,
    rd_ra: Vec<f64>,
    tt_ra: Vec<f64>,
    reflected: Moments,
    transmitted: Moments,
    absorbed: Moments,
    roulette: Moments,
    lost: f64,
    exits: Option<Exits>,
}

impl Tally {
    pub fn new(grid: Grid, n_layers: usize, record_2d: bool, record_exits: bool) -> Self {
        let (nz, nr, na) = (grid.nz, grid.nr, grid.na);
        let two_d = |n: usize| if record_2d { written_zeros(n) } else { Vec::new() };
        Self {
            grid,
            inv_dz: 1.0 / grid.dz_mm,
            inv_dr: 1.0 / grid.dr_mm,
            inv_da: 1.0 / grid.da_rad(),
            record_2d,
            photons: 0,
            a_layer: vec![0.0; n_layers],
            a_z: vec![0.0; nz + 1],
            rd_r: vec![0.0; nr + 1],
            tt_r: vec![0.0; nr + 1],
            rd_a: vec![0.0; na],
            tt_a: vec![0.0; na],
            a_rz: two_d(nr * (nz + 1)),
            rd_ra: two_d(nr * na),
            tt_ra: two_d(nr * na),
            reflected: Moments::default(),
            transmitted: Moments::default(),
            absorbed: Moments::default(),
            roulette: Moments::default(),
            lost: 0.0,
            exits: record_exits.then(Exits::default),
        }
    }

    /// Zero sums for a new packet, sized for path recording when exit records are kept.
    pub fn new_photon(&self, n_layers: usize) -> PhotonSums {
        PhotonSums::new(if self.exits.is_some() { n_layers } else { 0 })
    }

    /// Closes a packet: its contributions enter the per-photon moments.
    pub fn close_photon(&mut self, s: &PhotonSums) {
        self.photons += 1;
        self.reflected.add(s.reflected);
        self.transmitted.add(s.transmitted);
        self.absorbed.add(s.absorbed);
        self.roulette.add(s.roulette);
    }

    /// Absorbed weight `dw` in `layer` at depth `z_mm` and radius `r_mm` (r only used for A(r,z)).
    #[inline]
    pub fn absorb(&mut self, s: &mut PhotonSums, layer: usize, dw: f64, z_mm: f64, r_mm: impl FnOnce() -> f64) {
        s.absorbed += dw;
        self.deposit(layer, dw, z_mm, r_mm);
    }

    /// The binned part of [`Tally::absorb`].
    #[inline]
    fn deposit(&mut self, layer: usize, dw: f64, z_mm: f64, r_mm: impl FnOnce() -> f64) {
        self.absorb_in_layer(layer, dw);
        let iz = bin(z_mm * self.inv_dz, self.grid.nz); // ⌊z/dz⌋ [WJZ95, Drop()], nz for the overflow
        self.deposit_in_bin(iz, dw, r_mm);
    }

    /// Absorbed weight `dw` in `layer`, without a site (the photon lanes sum a packet's deposits
    /// per layer and hand them over when it leaves the layer).
    #[inline]
    pub fn absorb_in_layer(&mut self, layer: usize, dw: f64) {
        self.a_layer[layer] += dw;
    }

    /// The cells of deposits at the sites `site` (x, y, z in mm) of the sixteen photon lanes: each
    /// lane's depth bin, or with the 2-D arrays its A(r, z) cell, computed for all lanes together
    /// (the depth bins, the radii's square roots and the conversions as vector operations), the
    /// cells of [`Tally::deposit`]. Each cell's cache line is requested at once, so that it has
    /// arrived when [`Tally::add_deposits`] adds to it at the end of the step.
    #[inline(always)]
    pub fn deposit_cells(&self, site: [&[f64; L]; 3]) -> [u32; L] {
        let (nz, inv_dz) = (self.grid.nz, self.inv_dz);
        let iz = site[2].map(|z| bin(z * inv_dz, nz) as u32);
        let (nr, inv_dr) = (self.grid.nr, self.inv_dr);
        let (cells, sums) = if self.record_2d {
            // ⌊r/dr⌋ capped at nr − 1 (as `deposit_in_bin`), times nz + 1, plus the depth bin (nz
            // for the overflow): below MAX_BINS_2D + MAX_BINS, so u32 arithmetic, which vectorises.
            let cells = std::array::from_fn(|j| {
                let (x, y) = (site[0][j], site[1][j]);
                bin((x * x + y * y).sqrt() * inv_dr, nr - 1) as u32 * (nz as u32 + 1) + iz[j]
            });
            (cells, &self.a_rz)
        } else {
            (iz, &self.a_z)
        };
        for &c in &cells {
            prefetch(sums, c as usize);
        }
        cells
    }

    /// The depth-binned part of the deposits of the photon lanes in `lanes` (bit j for lane j):
    /// weight dw[j] into `cells[j]` ([`Tally::deposit_cells`]), as [`Tally::deposit`] without the
    /// layer sum: the same cells and the same order of additions.
    #[inline(always)]
    pub fn add_deposits(&mut self, lanes: u32, cells: &[u32; L], dw: &[f64; L]) {
        let sums = if self.record_2d { &mut self.a_rz } else { &mut self.a_z };
        let mut rest = lanes;
        while rest != 0 {
            let j = rest.trailing_zeros() as usize;
            rest &= rest - 1;
            sums[cells[j] as usize] += dw[j];
        }
    }

    /// Weight `dw` into depth bin `iz` (nz for the overflow): of A(r, z) when recorded (A(z) is
    /// then its sum over the rings), else of A(z).
    #[inline(always)]
    fn deposit_in_bin(&mut self, iz: usize, dw: f64, r_mm: impl FnOnce() -> f64) {
        if self.record_2d {
            let ir = ((r_mm() * self.inv_dr) as usize).min(self.grid.nr - 1);
            self.a_rz[ir * (self.grid.nz + 1) + iz] += dw;
        } else {
            self.a_z[iz] += dw;
        }
    }

    /// A(z), nz bins then the overflow: with the 2-D arrays, A(r, z) summed over the rings
    /// [WJZ95, Sum2DA()], else the depth bins summed directly.
    fn a_z(&self) -> Vec<f64> {
        if !self.record_2d {
            return self.a_z.clone();
        }
        let mut a_z = vec![0.0; self.grid.nz + 1];
        for ring in self.a_rz.chunks_exact(self.grid.nz + 1) {
            a_z.iter_mut().zip(ring).for_each(|(a, x)| *a += x);
        }
        a_z
    }

    /// A packet of weight `w` leaves through the top at (x, y) with exit-angle cosine `cos_exit`
    /// (in the ambient medium).
    #[inline]
    pub fn reflect(&mut self, s: &mut PhotonSums, x: f64, y: f64, cos_exit: f64, w: f64) {
        let r = (x * x + y * y).sqrt();
        s.reflected += w;
        let ia = self.angle_bin(cos_exit);
        let ir = self.radius_bin(r);
        self.rd_r[ir] += w;
        self.rd_a[ia] += w;
        if self.record_2d {
            self.rd_ra[ir.min(self.grid.nr - 1) * self.grid.na + ia] += w;
        }
        self.record_exit(true, r, w, s);
    }

    /// A packet of weight `w` leaves through the bottom.
    #[inline]
    pub fn transmit(&mut self, s: &mut PhotonSums, x: f64, y: f64, cos_exit: f64, w: f64) {
        let r = (x * x + y * y).sqrt();
        s.transmitted += w;
        let ia = self.angle_bin(cos_exit);
        let ir = self.radius_bin(r);
        self.tt_r[ir] += w;
        self.tt_a[ia] += w;
        if self.record_2d {
            self.tt_ra[ir.min(self.grid.nr - 1) * self.grid.na + ia] += w;
        }
        self.record_exit(false, r, w, s);
    }

    /// The exit record of a packet leaving through the top (`top`) or the bottom at radius `r_mm`
    /// with weight `w`, when exit records are kept.
    #[inline]
    fn record_exit(&mut self, top: bool, r_mm: f64, w: f64, s: &PhotonSums) {
        if let Some(e) = self.exits.as_mut() {
            e.top.push(top);
            e.radius_mm.push(r_mm);
            e.weight.push(w);
            e.path_mm.extend_from_slice(&s.path_mm);
        }
    }

    /// A packet of weight `w` was stopped without an outcome.
    pub fn lose(&mut self, w: f64) {
        self.lost += w;
    }

    /// ⌊r/dr⌋, or nr for the overflow [WJZ95, RecordR()].
    #[inline]
    fn radius_bin(&self, r: f64) -> usize {
        ((r * self.inv_dr) as usize).min(self.grid.nr)
    }

    /// ⌊α/da⌋ clamped to the last bin, α = acos(cos_exit) in [0, π/2] [WJZ95, RecordR()].
    #[inline]
    fn angle_bin(&self, cos_exit: f64) -> usize {
        if self.grid.na == 1 {
            return 0; // one bin: no angle to compute
        }
        ((cos_exit.clamp(0.0, 1.0).acos() * self.inv_da) as usize).min(self.grid.na - 1)
    }

    /// Every sum back to zero, the arrays kept (a finished batch's tally is reused for a later
    /// batch: no allocation, page faults or unmapping of the 2-D arrays per batch).
    pub fn reset(&mut self) {
        for v in [&mut self.a_layer, &mut self.a_z, &mut self.rd_r, &mut self.tt_r, &mut self.rd_a, &mut self.tt_a, &mut self.a_rz, &mut self.rd_ra, &mut self.tt_ra] {
            v.fill(0.0);
        }
        self.photons = 0;
        (self.reflected, self.transmitted, self.absorbed, self.roulette) = Default::default();
        self.lost = 0.0;
        if let Some(e) = self.exits.as_mut() {
            *e = Exits::default();
        }
    }

    /// Adds the sums of a later batch. Folding batches in index order makes results independent
    /// of how batches were spread over threads.
    pub fn fold(&mut self, o: Tally) {
        self.fold_all(std::slice::from_ref(&o));
    }

    /// Adds the sums of the later batches `later`, in their order, leaving them as they are (to
    /// be reset and reused): every sum gets their values one after the other, the bits of folding
    /// them one by one. The arrays' cells are shared out in blocks among the threads of the
    /// current rayon pool (each cell's additions still in batch order), and each block takes every
    /// batch's values while it is in cache.
    pub fn fold_all(&mut self, later: &[Tally]) {
        /// Cells per block (128 KB of f64).
        const BLOCK: usize = 1 << 14;
        fn arrays(t: &Tally) -> [&[f64]; 9] {
            [&t.a_layer, &t.a_z, &t.rd_r, &t.tt_r, &t.rd_a, &t.tt_a, &t.a_rz, &t.rd_ra, &t.tt_ra].map(Vec::as_slice)
        }
        let sums = [&mut self.a_layer, &mut self.a_z, &mut self.rd_r, &mut self.tt_r, &mut self.rd_a, &mut self.tt_a, &mut self.a_rz, &mut self.rd_ra, &mut self.tt_ra];
        let parts: Vec<_> = later.iter().map(arrays).collect();
        for (k, sum) in sums.into_iter().enumerate() {
            sum.par_chunks_mut(BLOCK).enumerate().for_each(|(b, block)| {
                let cells = b * BLOCK..b * BLOCK + block.len();
                for p in &parts {
                    block.iter_mut().zip(&p[k][cells.clone()]).for_each(|(x, y)| *x += y);
                }
            });
        }
        for o in later {
            self.photons += o.photons;
            self.reflected.fold(&o.reflected);
            self.transmitted.fold(&o.transmitted);
            self.absorbed.fold(&o.absorbed);
            self.roulette.fold(&o.roulette);
            self.lost += o.lost;
            if let (Some(e), Some(oe)) = (self.exits.as_mut(), o.exits.as_ref()) {
                e.top.extend_from_slice(&oe.top);
                e.radius_mm.extend_from_slice(&oe.radius_mm);
                e.weight.extend_from_slice(&oe.weight);
                e.path_mm.extend_from_slice(&oe.path_mm);
            }
        }
    }

    /// Approximate memory of this tally in bytes (for sizing groups of batches in flight).
    pub fn bytes(&self) -> usize {
        8 * (self.a_z.len() + self.rd_r.len() + self.tt_r.len() + 2 * self.rd_a.len() + self.a_rz.len() + self.rd_ra.len() + self.tt_ra.len())
    }

    /// Per-photon quantities [WJZ95, ScaleRdTt(), ScaleA()]; `r_specular` from the medium.
    pub fn to_result(&self, r_specular: f64) -> RunResult {
        let n = self.photons;
        let nf = n.max(1) as f64;
        let Grid { dz_mm: dz, nz, dr_mm: dr, nr, na } = self.grid;
        let da = self.grid.da_rad();
        // Ring area 2π(ir + ½)dr² ; solid angle 2π sin((ia + ½)da) da [WJZ95, ScaleRdTt()].
        let ring = |ir: usize| 2.0 * PI * (ir as f64 + 0.5) * dr * dr;
        let cone = |ia: usize| 2.0 * PI * ((ia as f64 + 0.5) * da).sin() * da;
        // MCML's 2-D reflectance scale: 2π r dr cos α × 4π sin(da/2) sin α, i.e. 4π² dr² sin(da/2)
        // (ir + ½) sin(2α) with α at the bin centre [MCML 1.2 ScaleRdTt].
        let ring_cone = |ir: usize, ia: usize| 4.0 * PI * PI * dr * dr * (da / 2.0).sin() * (ir as f64 + 0.5) * (2.0 * (ia as f64 + 0.5) * da).sin();
        let per_ring = |v: &[f64]| (0..nr).map(|ir| v[ir] / (nf * ring(ir))).collect::<Vec<_>>();
        let per_cone = |v: &[f64]| (0..na).map(|ia| v[ia] / (nf * cone(ia))).collect::<Vec<_>>();
        let per_ring_cone = |v: &[f64]| {
            (0..v.len()).map(|k| v[k] / (nf * ring_cone(k / na, k % na))).collect::<Vec<_>>()
        };
        let (r_diffuse, r_diffuse_stderr) = self.reflected.mean_stderr(n);
        let (t_total, t_total_stderr) = self.transmitted.mean_stderr(n);
        let (a_total, a_total_stderr) = self.absorbed.mean_stderr(n);
        let (roulette_gain, roulette_gain_stderr) = self.roulette.mean_stderr(n);
        let a_z = self.a_z();
        // A(r, z) per ring cell, the depths beyond the grid folded into the last bin [WJZ95, Drop()].
        let a_rz = self.a_rz.chunks_exact(nz + 1).flat_map(|ring| (0..nz).map(move |iz| if iz == nz - 1 { ring[iz] + ring[nz] } else { ring[iz] }));
        RunResult {
            photons: n,
            r_specular,
            r_diffuse,
            r_diffuse_stderr,
            t_total,
            t_total_stderr,
            a_total,
            a_total_stderr,
            a_layer: self.a_layer.iter().map(|a| a / nf).collect(),
            a_z_per_mm: a_z[..nz].iter().map(|a| a / (nf * dz)).collect(),
            a_z_overflow: a_z[nz] / nf,
            rd_r_per_mm2: per_ring(&self.rd_r),
            rd_r_overflow: self.rd_r[nr] / nf,
            tt_r_per_mm2: per_ring(&self.tt_r),
            tt_r_overflow: self.tt_r[nr] / nf,
            rd_a_per_sr: per_cone(&self.rd_a),
            tt_a_per_sr: per_cone(&self.tt_a),
            // Volume of a ring cell 2π(ir + ½)dr²·dz [WJZ95, ScaleA()].
            a_rz_per_mm3: a_rz.enumerate().map(|(k, a)| a / (nf * ring(k / nz) * dz)).collect(),
            rd_ra_per_mm2_sr: per_ring_cone(&self.rd_ra),
            tt_ra_per_mm2_sr: per_ring_cone(&self.tt_ra),
            roulette_gain,
            roulette_gain_stderr,
            lost_weight: self.lost / nf,
            exits: self.exits.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> Grid {
        Grid { dz_mm: 0.01, nz: 7, dr_mm: 0.02, nr: 5, na: 3 }
    }

    /// Sites inside, on the edges of and beyond the grid (deeper, wider, negative z, NaN).
    fn sites(k: usize) -> [[f64; L]; 3] {
        let v = |j: usize, s: f64| ((j * 7 + k * 3) % 23) as f64 * s - 0.01;
        let mut site = [std::array::from_fn(|j| v(j, 0.009)), std::array::from_fn(|j| v(j + 5, 0.004)), std::array::from_fn(|j| v(j + 11, 0.005))];
        site[2][3] = f64::NAN;
        site[0][4] = 1e9;
        site[2][5] = 0.07; // exactly on the last depth edge
        site
    }

    #[test]
    fn lane_deposits_fill_the_cells_of_single_deposits() {
        // The lanes' A(r, z) cells, computed for all lanes together, are those of `deposit`, and
        // each cell receives the same additions in the same order: identical bits.
        let (mut lanes, mut single) = (Tally::new(grid(), 1, true, false), Tally::new(grid(), 1, true, false));
        for k in 0..40 {
            let site = sites(k);
            let dw: [f64; L] = std::array::from_fn(|j| 1.0 / (1 + j + k) as f64);
            let mask = (0x9e37_79b9_u32.rotate_left(k as u32)) & 0xffff;
            let cells = lanes.deposit_cells([&site[0], &site[1], &site[2]]);
            lanes.add_deposits(mask, &cells, &dw);
            for j in (0..L).filter(|j| mask >> j & 1 == 1) {
                let (x, y) = (site[0][j], site[1][j]);
                single.deposit(0, dw[j], site[2][j], || (x * x + y * y).sqrt());
            }
        }
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&lanes.a_rz), bits(&single.a_rz));
        assert_eq!(bits(&lanes.a_z()), bits(&single.a_z()));
        assert!(lanes.a_rz.iter().filter(|&&x| x > 0.0).count() > 10, "the sites cover many cells");
    }

    #[test]
    fn a_reset_tally_equals_a_new_one() {
        let mut t = Tally::new(grid(), 2, true, true);
        let mut s = t.new_photon(2);
        let site = sites(1);
        let cells = t.deposit_cells([&site[0], &site[1], &site[2]]);
        t.add_deposits(0xffff, &cells, &[0.5; L]);
        t.absorb(&mut s, 1, 0.25, 0.02, || 0.01);
        t.reflect(&mut s, 0.01, 0.0, 0.9, 0.1);
        t.transmit(&mut s, 0.0, 0.03, 0.5, 0.1);
        t.lose(0.01);
        t.close_photon(&s);
        t.reset();
        let fresh = Tally::new(grid(), 2, true, true);
        assert_eq!(format!("{t:?}"), format!("{fresh:?}"));
    }
}
