//! `moorsim.Error`: the library's errors as one Python exception type.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    moorsim,
    Error,
    PyValueError,
    "An input moorsim refuses or a computation that failed; the message names \
     the quantity, file and line at fault (the same text as the command line)."
);

/// The library error as `moorsim.Error`, with its located message.
pub(crate) fn to_py(e: moorsim_core::Error) -> PyErr {
    Error::new_err(e.to_string())
}

/// `Result` of the library mapped onto `PyResult`.
pub(crate) trait IntoPy<T> {
    fn py_err(self) -> PyResult<T>;
}

impl<T> IntoPy<T> for moorsim_core::Result<T> {
    fn py_err(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}

/// A `moorsim.Error` for an argument the bindings check themselves.
pub(crate) fn invalid(what: &str, reason: impl std::fmt::Display) -> PyErr {
    Error::new_err(format!("{what}: {reason}"))
}
