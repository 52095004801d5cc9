//! `skinage._core` render functions: arrays in, arrays out, around skinage-render (no physics here).
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use skinage_render::kernel::RadialKernel;
use skinage_render::light::{self, Light, Lighting};
use skinage_render::octree::Octree;
use skinage_render::{optics, with_threads, Vec3};

/// (kind "directional" | "point", vector, rgb): see skinage_render::light::Light.
type LightTuple = (String, Vec3, Vec3);
/// Two flat float64 arrays.
type ArrayPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

fn vec3s(a: &PyReadonlyArray2<f64>) -> PyResult<Vec<Vec3>> {
    let s = a.as_slice().map_err(|_| PyValueError::new_err("expected a C-contiguous (n, 3) float64 array"))?;
    if a.shape()[1] != 3 {
        return Err(PyValueError::new_err("expected an (n, 3) array"));
    }
    Ok(s.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
}

fn flat<'py>(py: Python<'py>, v: Vec<Vec3>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v.into_iter().flatten().collect())
}

fn lighting(lights: Vec<LightTuple>, sky_rgb: Vec3, up: Vec3, eta: f64) -> PyResult<Lighting> {
    let lights = lights
        .into_iter()
        .map(|(kind, v, rgb)| match kind.as_str() {
            "directional" => Ok(Light::Directional { toward: v, rgb }),
            "point" => Ok(Light::Point { position_mm: v, rgb }),
            _ => Err(PyValueError::new_err(format!("unknown light kind {kind:?}"))),
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(Lighting::new(lights, sky_rgb, up, eta))
}

fn visibility(vis: &PyReadonlyArray2<bool>) -> PyResult<Vec<bool>> {
    Ok(vis.as_slice().map_err(|_| PyValueError::new_err("expected a C-contiguous bool array"))?.to_vec())
}

/// Transmitted irradiance at points (flat n*3); `vis` is (lights, n), `sky_view` (n,).
#[pyfunction]
#[pyo3(signature = (pos, nrm, lights, vis, sky_rgb, up, eta, sky_view, threads))]
#[allow(clippy::too_many_arguments)]
fn render_transmitted<'py>(py: Python<'py>, pos: PyReadonlyArray2<f64>, nrm: PyReadonlyArray2<f64>,
                           lights: Vec<LightTuple>, vis: PyReadonlyArray2<bool>, sky_rgb: Vec3, up: Vec3, eta: f64,
                           sky_view: PyReadonlyArray1<f64>, threads: Option<usize>) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (p, n, v, l) = (vec3s(&pos)?, vec3s(&nrm)?, visibility(&vis)?, lighting(lights, sky_rgb, up, eta)?);
    let sky: Vec<f64> = sky_view.as_slice().map_err(|_| PyValueError::new_err("expected a C-contiguous sky_view"))?.to_vec();
    if sky.len() != p.len() {
        return Err(PyValueError::new_err("sky_view must hold one value per point"));
    }
    let out = py.detach(|| with_threads(threads, || light::transmitted_many(&l, &p, &n, &v, &sky)));
    Ok(flat(py, out))
}

/// Specular radiance toward the eye (flat n*3) and the diffuse exit factor (n).
#[pyfunction]
#[pyo3(signature = (pos, nrm, eye_mm, alpha, lights, vis, eta, threads))]
#[allow(clippy::too_many_arguments)]
fn render_specular<'py>(py: Python<'py>, pos: PyReadonlyArray2<f64>, nrm: PyReadonlyArray2<f64>, eye_mm: Vec3,
                        alpha: f64, lights: Vec<LightTuple>, vis: PyReadonlyArray2<bool>, eta: f64,
                        threads: Option<usize>) -> PyResult<ArrayPair<'py>> {
    let (p, n, v, l) = (vec3s(&pos)?, vec3s(&nrm)?, visibility(&vis)?, lighting(lights, [0.0; 3], [0.0, 0.0, 1.0], eta)?);
    let (spec, exit) = py.detach(|| with_threads(threads, || {
        (light::specular_many(&l, &p, &n, eye_mm, alpha, &v), light::exit_factor_many(&p, &n, eye_mm, eta))
    }));
    Ok((flat(py, spec), PyArray1::from_vec(py, exit)))
}

/// Torrance-Sparrow BRDF values (sr^-1) for normal +z, unit `wo`, `wi` (n, 3) each.
#[pyfunction]
fn torrance_sparrow<'py>(py: Python<'py>, wo: PyReadonlyArray2<f64>, wi: PyReadonlyArray2<f64>, alpha: f64, eta: f64,
                         fresnel: bool) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (o, i) = (vec3s(&wo)?, vec3s(&wi)?);
    let f = o.iter().zip(&i).map(|(&o, &i)| optics::torrance_sparrow([0.0, 0.0, 1.0], o, i, alpha, eta, fresnel));
    Ok(PyArray1::from_vec(py, f.collect()))
}

/// External Fresnel reflectance F(cos_i) and its diffuse average F_dr.
#[pyfunction]
fn fresnel<'py>(py: Python<'py>, cos_i: PyReadonlyArray1<f64>, eta: f64) -> PyResult<(Bound<'py, PyArray1<f64>>, f64)> {
    let f = cos_i.as_array().iter().map(|&c| optics::fresnel(c, eta)).collect();
    Ok((PyArray1::from_vec(py, f), optics::fresnel_diffuse(eta)))
}

/// The octree of irradiance samples ([JB02]); `eval` gives the diffuse exitance B(x) (flat n*3).
#[pyclass(name = "Octree", module = "skinage._core")]
struct PyOctree {
    inner: Octree,
}

#[pymethods]
impl PyOctree {
    #[new]
    fn new(py: Python<'_>, pos: PyReadonlyArray2<f64>, power: PyReadonlyArray2<f64>, area_mm2: PyReadonlyArray1<f64>)
           -> PyResult<Self> {
        let (p, e) = (vec3s(&pos)?, vec3s(&power)?);
        let a = area_mm2.as_slice().map_err(|_| PyValueError::new_err("expected a contiguous area array"))?.to_vec();
        if p.len() != e.len() || p.len() != a.len() {
            return Err(PyValueError::new_err("pos, power and area_mm2 differ in length"));
        }
        Ok(Self { inner: py.detach(|| Octree::build(p, e, &a)) })
    }

    #[getter]
    fn n_nodes(&self) -> usize {
        self.inner.len()
    }

    /// B at `xs` with the kernel Rd on rings of `dr_mm` (`table` (k, 3), mm^-2); epsilon None: brute force.
    #[pyo3(signature = (xs, dr_mm, table, epsilon, threads))]
    fn eval<'py>(&self, py: Python<'py>, xs: PyReadonlyArray2<f64>, dr_mm: f64, table: PyReadonlyArray2<f64>,
                 epsilon: Option<f64>, threads: Option<usize>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (x, kernel) = (vec3s(&xs)?, RadialKernel { dr_mm, values: vec3s(&table)? });
        let out = py.detach(|| with_threads(threads, || self.inner.eval_many(&x, &kernel, epsilon)));
        Ok(flat(py, out))
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyOctree>()?;
    m.add_function(wrap_pyfunction!(render_transmitted, m)?)?;
    m.add_function(wrap_pyfunction!(render_specular, m)?)?;
    m.add_function(wrap_pyfunction!(torrance_sparrow, m)?)?;
    m.add_function(wrap_pyfunction!(fresnel, m)?)
}
