//! `moorsim.waves`: wave spectra and seeded long-crested synthesis
//! (moorsim-waves). Spectra remember how they were made, so that they (and
//! the seas synthesised from them) pickle as their recipe.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::convert::vec1;
use crate::error::{IntoPy, invalid};
use moorsim_core::SpectralDensity;
use moorsim_waves::{
    Jonswap, OchiHubble, OchiHubbleComponent, PiersonMoskowitz, Spectrum, SynthesisOptions, SynthesisedSea,
    TabulatedSpectrum, WavePeriod,
};

/// How a spectrum was made: its constructor and arguments.
#[derive(Clone, Debug)]
struct Recipe {
    kind: String,
    period: Option<String>,
    params: Vec<f64>,
    table: Option<(Vec<f64>, Vec<f64>)>,
}

fn period_of(tp_s: Option<f64>, t1_s: Option<f64>, tz_s: Option<f64>) -> PyResult<(String, f64)> {
    match (tp_s, t1_s, tz_s) {
        (Some(t), None, None) => Ok(("tp_s".into(), t)),
        (None, Some(t), None) => Ok(("t1_s".into(), t)),
        (None, None, Some(t)) => Ok(("tz_s".into(), t)),
        _ => Err(invalid("period", "give exactly one of tp_s, t1_s, tz_s")),
    }
}

fn wave_period(tag: Option<&str>, t: f64) -> PyResult<WavePeriod> {
    match tag {
        Some("tp_s") => Ok(WavePeriod::Peak(t)),
        Some("t1_s") => Ok(WavePeriod::Mean(t)),
        Some("tz_s") => Ok(WavePeriod::ZeroUpCrossing(t)),
        other => Err(invalid("period", format!("unknown period {other:?}"))),
    }
}

fn param(r: &Recipe, n: usize) -> PyResult<&[f64]> {
    if r.params.len() == n {
        Ok(&r.params)
    } else {
        Err(invalid(
            &r.kind,
            format!("needs {n} parameters, got {}", r.params.len()),
        ))
    }
}

fn build(r: &Recipe) -> PyResult<Spectrum> {
    let s: Spectrum = match r.kind.as_str() {
        "pierson_moskowitz" => {
            let p = param(r, 2)?;
            PiersonMoskowitz::new(p[0], wave_period(r.period.as_deref(), p[1])?)
                .py_err()?
                .into()
        }
        "jonswap" => {
            let p = param(r, 5)?;
            Jonswap::with_sigmas(p[0], wave_period(r.period.as_deref(), p[1])?, p[2], p[3], p[4])
                .py_err()?
                .into()
        }
        "ochi_hubble" => {
            let p = param(r, 6)?;
            let c = |k: usize| OchiHubbleComponent {
                hs_m: p[3 * k],
                omega_p_rad_s: p[3 * k + 1],
                lambda: p[3 * k + 2],
            };
            OchiHubble::new(c(0), c(1)).py_err()?.into()
        }
        "tabulated" => {
            let (w, s) = r
                .table
                .clone()
                .ok_or_else(|| invalid("tabulated", "needs omega_rad_s and density_m2_s"))?;
            TabulatedSpectrum::new(w, s, "tabulated spectrum")
                .py_err()?
                .into()
        }
        other => return Err(invalid("spectrum", format!("unknown kind `{other}`"))),
    };
    Ok(s)
}

/// A one-sided wave spectrum S(ω), m²·s/rad, with S(ω)Δω = ½ζ_a². Made by
/// `pierson_moskowitz`, `jonswap`, `ochi_hubble` or `tabulated`.
#[pyclass(module = "moorsim._moorsim", name = "Spectrum", frozen)]
#[derive(Clone)]
pub struct PySpectrum {
    inner: Spectrum,
    recipe: Recipe,
}

impl PySpectrum {
    fn from_recipe(recipe: Recipe) -> PyResult<Self> {
        Ok(PySpectrum {
            inner: build(&recipe)?,
            recipe,
        })
    }
}

#[pymethods]
impl PySpectrum {
    /// Pierson–Moskowitz (ISSC) spectrum of significant height `hs_m` and
    /// one of the periods `tp_s` (peak), `t1_s` (mean), `tz_s` (zero up-crossing).
    #[staticmethod]
    #[pyo3(signature = (hs_m, *, tp_s=None, t1_s=None, tz_s=None))]
    fn pierson_moskowitz(
        hs_m: f64,
        tp_s: Option<f64>,
        t1_s: Option<f64>,
        tz_s: Option<f64>,
    ) -> PyResult<Self> {
        let (tag, t) = period_of(tp_s, t1_s, tz_s)?;
        Self::from_recipe(Recipe {
            kind: "pierson_moskowitz".into(),
            period: Some(tag),
            params: vec![hs_m, t],
            table: None,
        })
    }

    /// JONSWAP spectrum: `hs_m`, one period, peak enhancement `gamma` and
    /// peak widths `sigma_a`, `sigma_b` (library defaults 0.07, 0.09).
    #[staticmethod]
    #[pyo3(signature = (hs_m, *, tp_s=None, t1_s=None, tz_s=None, gamma=3.3, sigma_a=Jonswap::SIGMA_A, sigma_b=Jonswap::SIGMA_B))]
    #[allow(clippy::too_many_arguments)]
    fn jonswap(
        hs_m: f64,
        tp_s: Option<f64>,
        t1_s: Option<f64>,
        tz_s: Option<f64>,
        gamma: f64,
        sigma_a: f64,
        sigma_b: f64,
    ) -> PyResult<Self> {
        let (tag, t) = period_of(tp_s, t1_s, tz_s)?;
        Self::from_recipe(Recipe {
            kind: "jonswap".into(),
            period: Some(tag),
            params: vec![hs_m, t, gamma, sigma_a, sigma_b],
            table: None,
        })
    }

    /// Ochi–Hubble six-parameter spectrum: per component (swell, wind sea)
    /// the significant height, peak frequency (rad/s) and shape λ.
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn ochi_hubble(
        hs1_m: f64,
        omega_p1_rad_s: f64,
        lambda1: f64,
        hs2_m: f64,
        omega_p2_rad_s: f64,
        lambda2: f64,
    ) -> PyResult<Self> {
        Self::from_recipe(Recipe {
            kind: "ochi_hubble".into(),
            period: None,
            params: vec![hs1_m, omega_p1_rad_s, lambda1, hs2_m, omega_p2_rad_s, lambda2],
            table: None,
        })
    }

    /// A tabulated spectrum S(ω) (ω increasing, rad/s; S in m²·s/rad).
    #[staticmethod]
    fn tabulated(
        omega_rad_s: PyReadonlyArray1<'_, f64>,
        density_m2_s: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        Self::from_recipe(Recipe {
            kind: "tabulated".into(),
            period: None,
            params: Vec::new(),
            table: Some((vec1(&omega_rad_s), vec1(&density_m2_s))),
        })
    }

    /// Rebuild from a recipe (pickling).
    #[staticmethod]
    fn _from_recipe(
        kind: String,
        period: Option<String>,
        params: Vec<f64>,
        table: Option<(Vec<f64>, Vec<f64>)>,
    ) -> PyResult<Self> {
        Self::from_recipe(Recipe {
            kind,
            period,
            params,
            table,
        })
    }

    /// The constructor's name ("jonswap", …).
    #[getter]
    fn kind(&self) -> &str {
        &self.recipe.kind
    }

    /// S(ω) at each of `omega_rad_s`, m²·s/rad.
    fn density<'py>(
        &self,
        py: Python<'py>,
        omega_rad_s: PyReadonlyArray1<'py, f64>,
    ) -> Bound<'py, PyArray1<f64>> {
        let w = omega_rad_s.as_array();
        let out: Vec<f64> = w.iter().map(|&x| self.inner.density(x)).collect();
        out.into_pyarray(py)
    }

    /// The band (ω_lo, ω_hi) outside which S is negligible, rad/s.
    fn band_rad_s(&self) -> (f64, f64) {
        self.inner.band_rad_s()
    }

    /// Spectral moments and derived values: `m_minus1`, `m0`, `m1`, `m2`,
    /// `hs_m` (4√m0), `t1_s`, `tz_s`, `tp_s`.
    fn moments<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = py.detach(|| self.inner.moments());
        let d = PyDict::new(py);
        d.set_item("m_minus1", m.m_minus1)?;
        d.set_item("m0", m.m0)?;
        d.set_item("m1", m.m1)?;
        d.set_item("m2", m.m2)?;
        d.set_item("hs_m", m.hs_m())?;
        d.set_item("t1_s", m.t1_s())?;
        d.set_item("tz_s", m.tz_s())?;
        d.set_item("tp_s", self.inner.tp_s())?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!("Spectrum.{}({:?})", self.recipe.kind, self.recipe.params)
    }

    /// Pickle as the recipe.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let r = &slf.get().recipe;
        let ctor = slf.get_type().getattr("_from_recipe")?;
        let args = (
            r.kind.clone(),
            r.period.clone(),
            r.params.clone(),
            r.table.clone(),
        );
        Ok((ctor, args.into_pyobject(py)?))
    }
}

/// A seeded long-crested sea: wave components on an exact harmonic grid,
/// the same for the same spectrum, options and seed on every machine.
#[pyclass(module = "moorsim._moorsim", name = "Sea", frozen)]
pub struct PySea {
    inner: SynthesisedSea,
    spectrum: PySpectrum,
    options: SynthesisOptions,
}

#[pymethods]
impl PySea {
    /// Synthesise `n_components` components from `spectrum` for a record of
    /// `duration_s` that does not repeat within it, from `seed`; optional
    /// repeat period and band (rad/s), library defaults otherwise.
    #[staticmethod]
    #[pyo3(signature = (spectrum, n_components, duration_s, seed, repeat_period_s=None, band_rad_s=None))]
    fn long_crested(
        py: Python<'_>,
        spectrum: PyRef<'_, PySpectrum>,
        n_components: usize,
        duration_s: f64,
        seed: u64,
        repeat_period_s: Option<f64>,
        band_rad_s: Option<(f64, f64)>,
    ) -> PyResult<Self> {
        let options = SynthesisOptions {
            repeat_period_s,
            band_rad_s,
            ..SynthesisOptions::new(n_components, duration_s, seed)
        };
        let spectrum = (*spectrum).clone();
        let inner = py
            .detach(|| SynthesisedSea::long_crested(&spectrum.inner, &options))
            .py_err()?;
        Ok(PySea {
            inner,
            spectrum,
            options,
        })
    }

    /// Component amplitudes ζ_i, m.
    #[getter]
    fn amplitude_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let c = &self.inner.components().components;
        c.iter()
            .map(|c| c.amplitude_m)
            .collect::<Vec<_>>()
            .into_pyarray(py)
    }

    /// Component frequencies ω_i, rad/s.
    #[getter]
    fn omega_rad_s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let c = &self.inner.components().components;
        c.iter()
            .map(|c| c.omega_rad_s)
            .collect::<Vec<_>>()
            .into_pyarray(py)
    }

    /// Component phases ε_i, rad (elevation Σ ζ_i cos(ω_i t + ε_i)).
    #[getter]
    fn phase_rad<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let c = &self.inner.components().components;
        c.iter().map(|c| c.phase_rad).collect::<Vec<_>>().into_pyarray(py)
    }

    #[getter]
    fn repeat_period_s(&self) -> f64 {
        self.inner.repeat_period_s()
    }

    #[getter]
    fn seed(&self) -> Option<u64> {
        self.inner.seed()
    }

    /// The spectrum the sea was made from.
    #[getter]
    fn spectrum(&self) -> PySpectrum {
        self.spectrum.clone()
    }

    /// Variance of the elevation Σ ζ_i²/2, m².
    fn variance_m2(&self) -> f64 {
        self.inner.variance_m2()
    }

    /// Elevation at the times `t_s`, m.
    fn elevation_m<'py>(
        &self,
        py: Python<'py>,
        t_s: PyReadonlyArray1<'py, f64>,
    ) -> Bound<'py, PyArray1<f64>> {
        let t = vec1(&t_s);
        let out: Vec<f64> = py.detach(|| t.iter().map(|&x| self.inner.elevation_m(x)).collect());
        out.into_pyarray(py)
    }

    /// Elevation at `n_samples` times t0 + k·dt, m (FFT when it is exact).
    fn elevation_series_m<'py>(
        &self,
        py: Python<'py>,
        t0_s: f64,
        dt_s: f64,
        n_samples: usize,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let out = py
            .detach(|| self.inner.elevation_series_m(t0_s, dt_s, n_samples))
            .py_err()?;
        Ok(out.into_pyarray(py))
    }

    fn __repr__(&self) -> String {
        format!(
            "Sea({} components, seed {:?}, from {})",
            self.inner.components().len(),
            self.inner.seed(),
            self.spectrum.__repr__()
        )
    }

    /// Pickle as the synthesis call (deterministic in the seed).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let me = slf.get();
        let o = &me.options;
        let ctor = slf.get_type().getattr("long_crested")?;
        let args = (
            me.spectrum.clone(),
            o.n_components,
            o.duration_s,
            o.seed,
            o.repeat_period_s,
            o.band_rad_s,
        );
        Ok((ctor, args.into_pyobject(py)?))
    }
}
