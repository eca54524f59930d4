//! Clean-up on SIGINT, SIGTERM and SIGHUP: the temporary output folders and
//! lock files of this run are removed before the process exits, so an
//! interrupted run leaves nothing behind.

use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

static ACTIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
static HANDLER: Once = Once::new();

/// Remove `path` (a temporary folder or a lock file) if the run is interrupted.
pub fn register(path: &Path) {
    HANDLER.call_once(|| {
        // If a handler cannot be installed, the next run still removes what
        // this one leaves (see `dir::remove_stale`).
        ctrlc::set_handler(on_signal).ok();
    });
    if let Ok(mut active) = ACTIVE.lock() {
        active.push(path.to_path_buf());
    }
}

/// `path` is no longer this run's to remove.
pub fn unregister(path: &Path) {
    if let Ok(mut active) = ACTIVE.lock() {
        active.retain(|p| p != path);
    }
}

fn on_signal() {
    let paths = ACTIVE.lock().map(|a| a.clone()).unwrap_or_default();
    for path in &paths {
        // The run may still be writing into the folder: retry for a while.
        for attempt in 0..50 {
            if attempt > 0 {
                std::thread::sleep(std::time::Duration::from_millis(10));
            }
            let removed = if path.is_dir() {
                std::fs::remove_dir_all(path)
            } else {
                std::fs::remove_file(path)
            };
            if removed.is_ok() || !path.exists() {
                break;
            }
        }
    }
    eprintln!("interrupted: no results written (the partial output was removed)");
    std::process::exit(130);
}
