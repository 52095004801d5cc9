//! Lights, the irradiance transmitted into the skin at surface points, and the specular radiance.
//!
//! Irradiance is per unit area (arbitrary radiometric unit per mm^2, the light's own unit); a light's
//! visibility from each point (its shadow ray) is computed by the caller (Embree) and passed in.

use crate::optics::{fresnel, fresnel_diffuse, torrance_sparrow};
use crate::{dot, norm, normalize, sub, Vec3};
use rayon::prelude::*;
use std::f64::consts::PI;

/// A light: directional (parallel rays from `vector`, a unit vector toward the light, with irradiance
/// `rgb` on a surface facing it) or point (at `vector`, mm, with intensity `rgb` per sr, so
/// E = rgb cos(theta) / d^2 with d in mm).
#[derive(Clone, Copy, Debug)]
pub enum Light {
    Directional { toward: Vec3, rgb: Vec3 },
    Point { position_mm: Vec3, rgb: Vec3 },
}

impl Light {
    /// Unit direction toward the light from `p` and the irradiance it gives a surface facing it.
    fn incident(&self, p: Vec3) -> (Vec3, Vec3) {
        match *self {
            Light::Directional { toward, rgb } => (toward, rgb),
            Light::Point { position_mm, rgb } => {
                let d = sub(position_mm, p);
                let r2 = dot(d, d);
                (normalize(d), [rgb[0] / r2, rgb[1] / r2, rgb[2] / r2])
            }
        }
    }
}

/// The lighting of a scene: lights, and a uniform sky of radiance `sky_rgb` over the hemisphere
/// around `up`. A point receives E = pi L V from the sky, V its sky view: the cosine-weighted fraction
/// of the hemisphere around its normal that sees the sky, which the caller measures with shadow rays
/// (an unoccluded tilted plane has V = (1 + n.up) / 2, the view factor of a uniform hemisphere,
/// Siegel & Howell, Thermal Radiation Heat Transfer, view factor of a tilted plane).
#[derive(Clone, Debug)]
pub struct Lighting {
    pub lights: Vec<Light>,
    pub sky_rgb: Vec3,
    pub up: Vec3,
    /// Refractive index of the stratum corneum (1.53, [IG15] Table 1).
    pub eta: f64,
    /// F_dr at `eta` ([`fresnel_diffuse`]), computed once by [`Lighting::new`].
    fdr: f64,
}

impl Lighting {
    pub fn new(lights: Vec<Light>, sky_rgb: Vec3, up: Vec3, eta: f64) -> Lighting {
        Lighting { lights, sky_rgb, up, eta, fdr: fresnel_diffuse(eta) }
    }

    /// Irradiance transmitted into the skin at `p` with normal `n`, normalised so that light at normal
    /// incidence counts 1: sum over lights of vis E cos(theta_i) (1 - F(theta_i)) / (1 - F(0)), plus the
    /// sky with the diffuse-incidence transmittance (1 - F_dr) / (1 - F(0)). The division by 1 - F(0)
    /// is there because the transport's Rd is per incident photon at normal incidence with the
    /// specular part already removed ([WJZ95] section 3.1), so E(p) times the profile gives the exitance.
    /// `vis[l]` is 1 where light `l` is unoccluded; `sky_view` is the point's V (above).
    pub fn transmitted(&self, p: Vec3, n: Vec3, vis: impl Fn(usize) -> bool, sky_view: f64) -> Vec3 {
        let t0 = 1.0 - fresnel(1.0, self.eta);
        let mut e = [0.0; 3];
        for (l, light) in self.lights.iter().enumerate() {
            let (wi, rgb) = light.incident(p);
            let c = dot(n, wi);
            if c <= 0.0 || !vis(l) {
                continue;
            }
            let w = c * (1.0 - fresnel(c, self.eta)) / t0;
            for k in 0..3 {
                e[k] += w * rgb[k];
            }
        }
        let sky = PI * sky_view * (1.0 - self.fdr) / t0;
        for (ek, lk) in e.iter_mut().zip(self.sky_rgb) {
            *ek += sky * lk;
        }
        e
    }

    /// Specular radiance toward `wo` (unit, from `p` to the eye): sum over lights of
    /// vis f_TS(wo, wi) E cos(theta_i) with the Torrance-Sparrow BRDF of roughness `alpha` (rad).
    /// The sky's specular reflection is not included.
    pub fn specular(&self, p: Vec3, n: Vec3, wo: Vec3, alpha: f64, vis: impl Fn(usize) -> bool) -> Vec3 {
        let mut s = [0.0; 3];
        for (l, light) in self.lights.iter().enumerate() {
            let (wi, rgb) = light.incident(p);
            let c = dot(n, wi);
            if c <= 0.0 || !vis(l) {
                continue;
            }
            let f = torrance_sparrow(n, wo, wi, alpha, self.eta, true) * c;
            for k in 0..3 {
                s[k] += f * rgb[k];
            }
        }
        s
    }
}

/// The factor turning diffuse exitance B (per mm^2) into radiance toward `wo`:
/// Ft(wo) / (pi (1 - F_dr)), with Ft = 1 - F the Fresnel transmittance of [JB02] Eq. 1. Its cosine-
/// weighted integral over the hemisphere is 1, so the exitance the transport measured (Rd per incident
/// photon, already the light that crossed the surface) is neither gained nor lost.
/// `fdr` is [`fresnel_diffuse`]`(eta)`.
pub fn exit_factor(n: Vec3, wo: Vec3, eta: f64, fdr: f64) -> f64 {
    let c = dot(n, wo);
    if c <= 0.0 {
        return 0.0;
    }
    (1.0 - fresnel(c, eta)) / (PI * (1.0 - fdr))
}

/// Transmitted irradiance at many points (`vis` is lights x points, row-major; `sky_view` one per
/// point), in parallel.
pub fn transmitted_many(lighting: &Lighting, p: &[Vec3], n: &[Vec3], vis: &[bool], sky_view: &[f64]) -> Vec<Vec3> {
    let np = p.len();
    assert_eq!(n.len(), np);
    assert_eq!(sky_view.len(), np);
    assert_eq!(vis.len(), lighting.lights.len() * np);
    (0..np).into_par_iter().map(|i| lighting.transmitted(p[i], n[i], |l| vis[l * np + i], sky_view[i])).collect()
}

/// Specular radiance at many points toward the eye at `eye_mm` (pinhole), in parallel.
pub fn specular_many(lighting: &Lighting, p: &[Vec3], n: &[Vec3], eye_mm: Vec3, alpha: f64, vis: &[bool]) -> Vec<Vec3> {
    let np = p.len();
    assert_eq!(n.len(), np);
    assert_eq!(vis.len(), lighting.lights.len() * np);
    (0..np)
        .into_par_iter()
        .map(|i| {
            let d = sub(eye_mm, p[i]);
            let wo = [d[0] / norm(d), d[1] / norm(d), d[2] / norm(d)];
            lighting.specular(p[i], n[i], wo, alpha, |l| vis[l * np + i])
        })
        .collect()
}

/// Exit factors (see [`exit_factor`]) at many points toward the eye at `eye_mm`.
pub fn exit_factor_many(p: &[Vec3], n: &[Vec3], eye_mm: Vec3, eta: f64) -> Vec<f64> {
    let fdr = fresnel_diffuse(eta);
    (0..p.len()).into_par_iter().map(|i| exit_factor(n[i], normalize(sub(eye_mm, p[i])), eta, fdr)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_factor_integrates_to_one() {
        let n = [0.0, 0.0, 1.0];
        let k = 20000;
        let h = (PI / 2.0) / k as f64;
        let total: f64 = (0..k).map(|j| {
            let t = (j as f64 + 0.5) * h;
            exit_factor(n, [t.sin(), 0.0, t.cos()], 1.53, fresnel_diffuse(1.53)) * t.cos() * t.sin() * 2.0 * PI * h
        }).sum();
        assert!((total - 1.0).abs() < 1e-4, "{total}");
    }

    #[test]
    fn normal_light_transmits_its_irradiance() {
        let lights = vec![Light::Directional { toward: [0.0, 0.0, 1.0], rgb: [2.0, 1.0, 0.5] }];
        let lighting = Lighting::new(lights, [0.0; 3], [0.0, 0.0, 1.0], 1.53);
        let e = lighting.transmitted([0.0; 3], [0.0, 0.0, 1.0], |_| true, 1.0);
        assert!((e[0] - 2.0).abs() < 1e-12 && (e[2] - 0.5).abs() < 1e-12);
        let shadowed = lighting.transmitted([0.0; 3], [0.0, 0.0, 1.0], |_| false, 1.0);
        assert_eq!(shadowed, [0.0; 3]);
    }

    #[test]
    fn point_light_falls_off_with_the_square_of_distance() {
        let lighting = Lighting::new(vec![Light::Point { position_mm: [0.0, 0.0, 10.0], rgb: [100.0; 3] }], [0.0; 3],
                                     [0.0, 0.0, 1.0], 1.0);
        let e = lighting.transmitted([0.0; 3], [0.0, 0.0, 1.0], |_| true, 1.0);
        assert!((e[1] - 1.0).abs() < 1e-12);
    }
}
