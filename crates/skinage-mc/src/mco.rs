//! Writer of MCML 1.2's text output (`.mco`), so CONV and other MCML tools read skinage runs.
//!
//! Layout, section names, units (cm) and number formats are those MCML 1.2's `WriteResult`
//! produces [WJ92 ch. 9.3, sample output `example.mco` of lhvwang/MCML]: a version line "A1",
//! comments, then InParm, RAT, A_l, A_z, Rd_r, Rd_a, Tt_r, Tt_a, A_rz, Rd_ra, Tt_ra.
//!
//! Two differences of meaning are resolved here so the file means what MCML's means:
//! - MCML has no overflow bins: a photon escaping beyond nr·dr counts in the last ring of
//!   Rd_r/Tt_r (and Rd_ra/Tt_ra), one absorbed below nz·dz in the last bin of A_z (and
//!   A_rz) [WJZ95 §4.1]. skinage keeps those fractions apart; this writer folds them back into
//!   the last bin, scaled by that bin's MCML area or width, so Σ Rd_r·2π(ir+½)dr² = Rd again.
//! - MCML derives A_l from the A_z bins (by bin centre); skinage's A_l is exact per layer.
//!
//! Both are said in comment lines at the end of the file, after Tt_ra, with skinage's version,
//! the seed and the standard errors (which MCML does not write). The header up to InParm is MCML
//! 1.2.2's, line for line (`WriteVersion`, then `WriteResult`'s one time-report line, mcmlio.c),
//! because readers find data at fixed lines (Prahl's mcmlpy reads the photon count on line 14);
//! MCML's readers read exactly nr·na numbers of Tt_ra and stop (CONV's `ReadTt_ra`), so comment
//! lines after it are never read as data. A standard error needs two photons: with fewer, the
//! line says `undefined` where the numbers would be.
//!
//! References: [WJ92] the MCML manual (Wang & Jacques 1992); [WJZ95] Wang, Jacques & Zheng
//! (1995), Comput. Methods Programs Biomed. 47:131.

use std::f64::consts::PI;
use std::fmt::{self, Write as _};
use std::io::{self, Write};

use crate::error::InputError;
use crate::mci::{self, McmlRun, MM_PER_CM};
use crate::result::RunResult;

/// What the header says about the run besides the results: wall time and seed.
#[derive(Clone, Copy, Debug)]
pub struct RunInfo {
    /// Wall-clock seconds the run took.
    pub seconds: f64,
    /// Seed of the run.
    pub seed: u64,
}

/// Writes one run as an MCML 1.2 `.mco` file. `result` must come from `run`'s stack and grid
/// with `record_2d` on; arrays of other sizes are refused (`InvalidInput`) before anything is written.
pub fn write_mco<W: Write>(out: &mut W, run: &McmlRun, result: &RunResult, info: RunInfo) -> io::Result<()> {
    check_sizes(run, result)?;
    write_header(out, info)?;
    write_in_parm(out, run)?;
    write_rat(out, result)?;
    let tallies = CmTallies::new(run, result);
    write_column(out, "A_l #Absorption as a function of layer. [-]", &result.a_layer, |x| format!("{:>12}", c_g(x, 4)))?;
    write_column(out, "A_z #A[0], [1],..A[nz-1]. [1/cm]", &tallies.a_z, e12)?;
    write_column(out, "Rd_r #Rd[0], [1],..Rd[nr-1]. [1/cm2]", &tallies.rd_r, e12)?;
    write_column(out, "Rd_a #Rd[0], [1],..Rd[na-1]. [sr-1]", &result.rd_a_per_sr, e12)?;
    write_column(out, "Tt_r #Tt[0], [1],..Tt[nr-1]. [1/cm2]", &tallies.tt_r, e12)?;
    write_column(out, "Tt_a #Tt[0], [1],..Tt[na-1]. [sr-1]", &result.tt_a_per_sr, e12)?;
    write_matrix(out, "A_rz", "A", "[1/cm3]", "z", "nz", &tallies.a_rz)?;
    write_matrix(out, "Rd_ra", "Rd", "[1/(cm2sr)].", "angle", "na", &tallies.rd_ra)?;
    write_matrix(out, "Tt_ra", "Tt", "[1/(cm2sr)].", "angle", "na", &tallies.tt_ra)?;
    write_trailer(out, result, info)
}

fn check_sizes(run: &McmlRun, r: &RunResult) -> io::Result<()> {
    let (nz, nr, na) = (run.nz, run.nr, run.na);
    let sizes = [
        ("a_layer", r.a_layer.len(), run.layers.len()),
        ("a_z_per_mm", r.a_z_per_mm.len(), nz),
        ("rd_r_per_mm2", r.rd_r_per_mm2.len(), nr),
        ("tt_r_per_mm2", r.tt_r_per_mm2.len(), nr),
        ("rd_a_per_sr", r.rd_a_per_sr.len(), na),
        ("tt_a_per_sr", r.tt_a_per_sr.len(), na),
        ("a_rz_per_mm3", r.a_rz_per_mm3.len(), nr * nz),
        ("rd_ra_per_mm2_sr", r.rd_ra_per_mm2_sr.len(), nr * na),
        ("tt_ra_per_mm2_sr", r.tt_ra_per_mm2_sr.len(), nr * na),
    ];
    match sizes.iter().find(|(_, got, want)| got != want) {
        None => Ok(()),
        Some((name, got, want)) => Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("{name} has {got} values, the run's grid needs {want} (a result of this run with record_2d on)"),
        )),
    }
}

/// An MCML 1.x `.mco` file as MCML's readers see it, in its units (cm, sr): the run it echoes
/// (InParm), the RAT totals and every array (2-D arrays row-major, `[ir * n2 + i2]`).
#[derive(Clone, Debug, PartialEq)]
pub struct McoFile {
    pub run: McmlRun,
    pub r_specular: f64,
    pub r_diffuse: f64,
    pub a_total: f64,
    pub t_total: f64,
    pub a_l: Vec<f64>,
    pub a_z_per_cm: Vec<f64>,
    pub rd_r_per_cm2: Vec<f64>,
    pub rd_a_per_sr: Vec<f64>,
    pub tt_r_per_cm2: Vec<f64>,
    pub tt_a_per_sr: Vec<f64>,
    pub a_rz_per_cm3: Vec<f64>,
    pub rd_ra_per_cm2_sr: Vec<f64>,
    pub tt_ra_per_cm2_sr: Vec<f64>,
}

/// Reads the text of an MCML 1.x ASCII `.mco` file (MCML's own or this writer's) by the rules of
/// MCML's reader CONV [WJ92 ch. 10]: blank lines and text after '#' are skipped; the version "A1";
/// the InParm section, which repeats the run's `.mci` lines and is read by the `.mci` parser
/// (mci.rs, so with its checks); then each section's numbers after its key line (RAT, A_l, A_z,
/// Rd_r, Rd_a, Tt_r, Tt_a, A_rz, Rd_ra, Tt_ra), as many as the grid says. Errors name the line.
pub fn read(text: &str) -> Result<McoFile, InputError> {
    let error = |line: usize, field: &str, got: &str, accepted: &str| InputError::out_of_range(format!("line {line}: {field}"), got, accepted);
    // (line number, fields before any '#') of every data line.
    let data: Vec<(usize, Vec<&str>)> = text
        .lines()
        .enumerate()
        .filter_map(|(i, l)| {
            let fields: Vec<&str> = l.split('#').next().unwrap_or("").split_whitespace().collect();
            (!fields.is_empty()).then_some((i + 1, fields))
        })
        .collect();
    match data.first() {
        Some((_, f)) if f[0] == "A1" => {}
        Some((n, f)) => return Err(error(*n, "file version", f[0], "A1 (MCML 1.x ASCII output)")),
        None => return Err(error(1, "file version", "(end of file)", "A1 (MCML 1.x ASCII output)")),
    }
    let key_at = |key: &str, from: usize| {
        let last = data.last().map_or(1, |(n, _)| *n);
        (from..data.len()).find(|&i| data[i].1[0] == key).ok_or_else(|| error(last, &format!("section {key}"), "(end of file)", &format!("a line starting with {key}")))
    };
    let in_parm = key_at("InParm", 1)?;
    let rat = key_at("RAT", in_parm + 1)?;
    // The InParm lines as a one-run .mci text, on their own line numbers: the header's first
    // two lines become the .mci's version and run count, everything else outside InParm blank.
    let (first_parm, rat_line) = (data[in_parm].0 + 1, data[rat].0);
    if data[in_parm].0 < 3 {
        return Err(error(data[in_parm].0, "InParm", "InParm", "a section after MCML's header (line 12 in MCML's files)"));
    }
    let mci_text: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| match i + 1 {
            1 => "1.0",
            2 => "1",
            n if (first_parm..rat_line).contains(&n) => l,
            _ => "",
        })
        .fold(String::new(), |mut t, l| {
            t.push_str(l);
            t.push('\n');
            t
        });
    let run = mci::parse(&mci_text)?.remove(0);

    // The numbers after each key, in file order.
    let mut at = rat;
    let mut section = |key: &str, n: usize| -> Result<Vec<f64>, InputError> {
        at = key_at(key, at)?;
        let mut values = Vec::with_capacity(n);
        let mut i = at + 1;
        while values.len() < n {
            let Some((line, fields)) = data.get(i) else {
                return Err(error(data[at].0, key, &format!("{} values", values.len()), &format!("{n} values")));
            };
            for f in fields.iter().take(n - values.len()) {
                values.push(f.parse::<f64>().map_err(|_| error(*line, &format!("{key} value"), f, "a number"))?);
            }
            i += 1;
        }
        at = i - 1;
        Ok(values)
    };
    let (nz, nr, na, nl) = (run.nz, run.nr, run.na, run.layers.len());
    let [r_specular, r_diffuse, a_total, t_total] = section("RAT", 4)?[..] else { unreachable!("four values read") };
    Ok(McoFile {
        r_specular,
        r_diffuse,
        a_total,
        t_total,
        a_l: section("A_l", nl)?,
        a_z_per_cm: section("A_z", nz)?,
        rd_r_per_cm2: section("Rd_r", nr)?,
        rd_a_per_sr: section("Rd_a", na)?,
        tt_r_per_cm2: section("Tt_r", nr)?,
        tt_a_per_sr: section("Tt_a", na)?,
        a_rz_per_cm3: section("A_rz", nr * nz)?,
        rd_ra_per_cm2_sr: section("Rd_ra", nr * na)?,
        tt_ra_per_cm2_sr: section("Tt_ra", nr * na)?,
        run,
    })
}

/// Area of MCML's ring ir, 2π(ir+½)·dr² (bin-centre convention, MCML `ScaleRdTt`) [WJZ95 §4.1].
fn ring_area(ir: usize, dr: f64) -> f64 {
    2.0 * PI * (ir as f64 + 0.5) * dr * dr
}

/// The resolved tallies in MCML's units (cm), with skinage's overflow folded into the last bin.
struct CmTallies {
    a_z: Vec<f64>,
    rd_r: Vec<f64>,
    tt_r: Vec<f64>,
    a_rz: Vec<f64>,
    rd_ra: Vec<f64>,
    tt_ra: Vec<f64>,
}

impl CmTallies {
    fn new(run: &McmlRun, res: &RunResult) -> Self {
        let (dz_mm, dr_mm) = (run.dz_cm * MM_PER_CM, run.dr_cm * MM_PER_CM);
        let last_ring = ring_area(run.nr.saturating_sub(1), dr_mm);
        let (per_cm, per_cm2, per_cm3) = (MM_PER_CM, MM_PER_CM.powi(2), MM_PER_CM.powi(3));
        Self {
            a_z: folded(&res.a_z_per_mm, res.a_z_overflow / dz_mm, per_cm),
            rd_r: folded(&res.rd_r_per_mm2, res.rd_r_overflow / last_ring, per_cm2),
            tt_r: folded(&res.tt_r_per_mm2, res.tt_r_overflow / last_ring, per_cm2),
            // The engine folds the 2-D arrays' overflow itself, as MCML does (see RunResult).
            a_rz: folded(&res.a_rz_per_mm3, 0.0, per_cm3),
            rd_ra: folded(&res.rd_ra_per_mm2_sr, 0.0, per_cm2),
            tt_ra: folded(&res.tt_ra_per_mm2_sr, 0.0, per_cm2),
        }
    }
}

/// `values` with `extra` added to the last bin, times `to_cm` (mm-based unit -> cm-based).
fn folded(values: &[f64], extra: f64, to_cm: f64) -> Vec<f64> {
    let last = values.len().saturating_sub(1);
    values.iter().enumerate().map(|(i, &x)| (if i == last { x + extra } else { x }) * to_cm).collect()
}

/// MCML 1.2.2's header (mcmlio.c `WriteVersion`, then `WriteResult`'s "# %s" of the time report
/// of mcmlmain.c `PunchTime`, "User time: %8.0lf sec = %8.2lf hr.  %s" with the message
/// " Simulation time of this run."), with wall-clock time in place of user time: 11 lines.
fn write_header<W: Write>(out: &mut W, info: RunInfo) -> io::Result<()> {
    writeln!(out, "A1 \t# Version number of the file format.\n")?;
    writeln!(out, "####\n# Data categories include: \n# InParm, RAT, \n# A_l, A_z, Rd_r, Rd_a, Tt_r, Tt_a, \n# A_rz, Rd_ra, Tt_ra \n####\n")?;
    writeln!(out, "# Wall time: {:8.0} sec = {:8.2} hr.   Simulation time of this run.\n", info.seconds, info.seconds / 3600.0)
}

/// skinage's own lines, after the last section: version, seed, standard errors (`undefined`
/// with fewer than two photons) and the light beyond the grid.
fn write_trailer<W: Write>(out: &mut W, res: &RunResult, info: RunInfo) -> io::Result<()> {
    writeln!(out, "\n# Written by skinage {} (MCML 1.2 physics and layout), seed {}.", env!("CARGO_PKG_VERSION"), info.seed)?;
    if res.stderr_defined() {
        writeln!(out, "# Standard errors of the mean: Rd {}, A {}, Tt {}.", c_e(res.r_diffuse_stderr, 2), c_e(res.a_total_stderr, 2), c_e(res.t_total_stderr, 2))?;
    } else {
        writeln!(out, "# Standard errors of the mean: Rd undefined, A undefined, Tt undefined (they need at least 2 photons).")?;
    }
    writeln!(out, "# Beyond the grid, folded into the last bin as MCML does: Rd {} (r >= nr*dr), Tt {} (r >= nr*dr), A {} (z >= nz*dz).", c_e(res.rd_r_overflow, 4), c_e(res.tt_r_overflow, 4), c_e(res.a_z_overflow, 4))?;
    writeln!(out, "# A_l is exact per layer (MCML sums A_z bins by bin centre).")
}

fn write_in_parm<W: Write>(out: &mut W, run: &McmlRun) -> io::Result<()> {
    writeln!(out, "InParm \t\t\t# Input parameters. cm is used.")?;
    writeln!(out, "{} \tA\t\t# output file name, ASCII.", run.output_file_name())?;
    writeln!(out, "{} \t\t\t# No. of photons", run.photons)?;
    writeln!(out, "{}\t{}\t\t# dz, dr [cm]", c_g(run.dz_cm, 6), c_g(run.dr_cm, 6))?;
    writeln!(out, "{}\t{}\t{}\t# No. of dz, dr, da.\n", run.nz, run.nr, run.na)?;
    writeln!(out, "{}\t\t\t\t\t# Number of layers", run.layers.len())?;
    writeln!(out, "#n\tmua\tmus\tg\td\t# One line for each layer")?;
    writeln!(out, "{}\t\t\t\t\t# n for medium above", c_g(run.n_above, 6))?;
    for (i, l) in run.layers.iter().enumerate() {
        let fields = [l.n, l.mua_per_cm, l.mus_per_cm, l.g, l.d_cm].map(|x| c_g(x, 6));
        writeln!(out, "{}\t# layer {}", fields.join("\t"), i + 1)?;
    }
    writeln!(out, "{}\t\t\t\t\t# n for medium below\n", c_g(run.n_below, 6))
}

fn write_rat<W: Write>(out: &mut W, res: &RunResult) -> io::Result<()> {
    writeln!(out, "RAT #Reflectance, absorption, transmission. ")?;
    for (value, what) in [
        (res.r_specular, "Specular reflectance"),
        (res.r_diffuse, "Diffuse reflectance"),
        (res.a_total, "Absorbed fraction"),
        (res.t_total, "Transmittance"),
    ] {
        writeln!(out, "{:<14} \t#{what} [-]", c_g(value, 6))?;
    }
    writeln!(out)
}

/// A 1-D section: key line, one number a line, blank line.
fn write_column<W: Write>(out: &mut W, key_line: &str, values: &[f64], fmt: impl Fn(f64) -> String) -> io::Result<()> {
    writeln!(out, "{key_line}")?;
    for &v in values {
        writeln!(out, "{}", fmt(v))?;
    }
    writeln!(out)
}

/// A 2-D section [ir][i2], row-major: five comment lines, the key, then five numbers a line
/// ("%12.4E " each), then a newline.
fn write_matrix<W: Write>(out: &mut W, key: &str, sym: &str, unit: &str, axis: &str, n2: &str, values: &[f64]) -> io::Result<()> {
    writeln!(out, "# {sym}[r][{axis}]. {unit}")?;
    writeln!(out, "# {sym}[0][0], [0][1],..[0][{n2}-1]")?;
    writeln!(out, "# {sym}[1][0], [1][1],..[1][{n2}-1]")?;
    writeln!(out, "# ...")?;
    writeln!(out, "# {sym}[nr-1][0], [nr-1][1],..[nr-1][{n2}-1]")?;
    writeln!(out, "{key}")?;
    let mut number = Stack::default();
    for (i, &v) in values.iter().enumerate() {
        // "%12.4E ": right-aligned in twelve characters, then a space.
        number.len = 0;
        number.push_c_e(v, 4).map_err(|_| io::Error::other("a number too long to format"))?;
        out.write_all(&b"            "[..12usize.saturating_sub(number.len)])?;
        out.write_all(number.bytes())?;
        out.write_all(b" ")?;
        if (i + 1) % 5 == 0 {
            writeln!(out)?;
        }
    }
    writeln!(out)
}

/// C's "%12.4E": MCML's format for array values.
fn e12(x: f64) -> String {
    format!("{:>12}", c_e(x, 4))
}

/// C's `printf("%.{prec}E", x)`: mantissa with `prec` decimals, exponent with a sign and at
/// least two digits (C11 §7.21.6.1).
pub fn c_e(x: f64, prec: usize) -> String {
    let mut s = Stack::default();
    // (Text beyond the buffer's 48 bytes would be cut; %E of an f64 with a few decimals is short.)
    let _ = s.push_c_e(x, prec);
    String::from_utf8_lossy(s.bytes()).into_owned()
}

/// A short text built on the stack (`fmt::Write`; longer text is an error), so that the 2-D
/// arrays' hundreds of thousands of values are formatted without an allocation each.
struct Stack {
    bytes: [u8; 48],
    len: usize,
}

impl Default for Stack {
    fn default() -> Self {
        Self { bytes: [0; 48], len: 0 }
    }
}

impl Stack {
    fn bytes(&self) -> &[u8] {
        &self.bytes[..self.len]
    }

    fn push(&mut self, b: &[u8]) -> fmt::Result {
        let end = self.len + b.len();
        self.bytes.get_mut(self.len..end).ok_or(fmt::Error)?.copy_from_slice(b);
        self.len = end;
        Ok(())
    }

    /// Appends [`c_e`] of `x`: Rust's `{:.prec$e}` (the correctly rounded digits C's printf gives
    /// too) with its exponent written C's way, "e-5" as "E-05".
    fn push_c_e(&mut self, x: f64, prec: usize) -> fmt::Result {
        let mut rust = Stack::default();
        write!(rust, "{:.*e}", prec, x)?;
        let text = rust.bytes();
        let (mantissa, exp) = match text.iter().position(|&b| b == b'e') {
            Some(i) => (&text[..i], &text[i + 1..]),
            None => (text, &b"0"[..]), // inf, NaN
        };
        let (sign, digits) = match exp.split_first() {
            Some((b'-', digits)) => (b'-', digits),
            _ => (b'+', exp),
        };
        self.push(mantissa)?;
        self.push(&[b'E', sign])?;
        if digits.len() < 2 {
            self.push(b"0")?;
        }
        self.push(digits)
    }
}

impl fmt::Write for Stack {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.push(s.as_bytes())
    }
}

/// C's `printf("%.{prec}G", x)` (C11 §7.21.6.1): with P = prec (0 counts as 1) and X the
/// decimal exponent of x rounded to P digits, fixed notation with P-1-X decimals when
/// P > X >= -4, else `%E` with P-1 decimals; trailing zeros and a bare point removed.
pub fn c_g(x: f64, prec: usize) -> String {
    if !x.is_finite() {
        return if x.is_nan() { "NAN".into() } else if x > 0.0 { "INF".into() } else { "-INF".into() };
    }
    let p = prec.max(1);
    let e_form = format!("{:.*e}", p - 1, x);
    let exp: i32 = e_form.split_once('e').and_then(|(_, e)| e.parse().ok()).unwrap_or(0);
    if exp >= -4 && exp < p as i32 {
        let fixed = format!("{:.*}", (p as i32 - 1 - exp) as usize, x);
        strip_zeros(&fixed).to_string()
    } else {
        let e = c_e(x, p - 1);
        let (mantissa, exponent) = e.split_once('E').unwrap_or((&e, "+00"));
        format!("{}E{exponent}", strip_zeros(mantissa))
    }
}

/// Removes trailing zeros of a fraction, then a trailing decimal point.
fn strip_zeros(s: &str) -> &str {
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { s }
}

#[cfg(test)]
mod tests {
    use super::{c_e, c_g};

    /// (x, "%.4E", "%.6G", "%.4G") as C's printf gives them (generated with Python's
    /// printf-style `%` operator, which follows C99 §7.19.6.1, not with this code).
    const PRINTF: &[(f64, &str, &str, &str)] = &[
        (0.0, "0.0000E+00", "0", "0"),
        (0.0243729, "2.4373E-02", "0.0243729", "0.02437"),
        (0.237544, "2.3754E-01", "0.237544", "0.2375"),
        (0.641594, "6.4159E-01", "0.641594", "0.6416"),
        (0.0964896, "9.6490E-02", "0.0964896", "0.09649"),
        (2.799, "2.7990E+00", "2.799", "2.799"),
        (0.00012345678, "1.2346E-04", "0.000123457", "0.0001235"),
        (1e-05, "1.0000E-05", "1E-05", "1E-05"),
        (123456.7, "1.2346E+05", "123457", "1.235E+05"),
        (1234567.0, "1.2346E+06", "1.23457E+06", "1.235E+06"),
        (999999.5, "1.0000E+06", "1E+06", "1E+06"),
        (0.99999951, "1.0000E+00", "1", "1"),
        (100000000.0, "1.0000E+08", "1E+08", "1E+08"),
        (0.002, "2.0000E-03", "0.002", "0.002"),
        (1.37, "1.3700E+00", "1.37", "1.37"),
        (100.0, "1.0000E+02", "100", "100"),
        (0.5, "5.0000E-01", "0.5", "0.5"),
        (9.5e-05, "9.5000E-05", "9.5E-05", "9.5E-05"),
        (3.14159265e-300, "3.1416E-300", "3.14159E-300", "3.142E-300"),
        (6.02214076e+23, "6.0221E+23", "6.02214E+23", "6.022E+23"),
        (9.9999e-05, "9.9999E-05", "9.9999E-05", "0.0001"),
    ];

    #[test]
    fn number_formats_match_c_printf() {
        for &(x, e4, g6, g4) in PRINTF {
            assert_eq!(c_e(x, 4), e4, "%.4E of {x}");
            assert_eq!(c_g(x, 6), g6, "%.6G of {x}");
            assert_eq!(c_g(x, 4), g4, "%.4G of {x}");
        }
    }
}
