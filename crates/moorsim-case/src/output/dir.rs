//! The output directory of a run, and the promise that moorsim never deletes
//! or moves anything it did not write.
//!
//! * Every folder moorsim writes holds a marker file ([`MARKER_FILE`]) with
//!   the version that wrote it; an existing `--out` is replaced only when it
//!   holds that marker (or is an empty directory). Anything else — a folder
//!   of the user's, a file, a symbolic link, the working directory or a
//!   folder that holds the case file — is refused *before* any computing.
//! * Results are written to `.NAME.tmp-PID` beside the target and put in
//!   place when the whole run succeeded: on Linux by an atomic exchange
//!   (`renameat2(RENAME_EXCHANGE)`), elsewhere by a recoverable sequence
//!   (old aside to `.NAME.old-PID`, new in, old removed).
//! * A lock file `.NAME.lock` beside the target makes a second run to the
//!   same `--out` fail at once, naming the process that holds it.
//! * The temporary folder is removed on failure, on SIGINT, SIGTERM and
//!   SIGHUP ([`super::signals`]), and — after an abort or a kill — by the
//!   next run to the same target, once its process is gone.

use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use super::signals;

/// The marker file in every folder moorsim writes.
pub const MARKER_FILE: &str = ".moorsim-output";

/// The first line of the marker file.
const MARKER_HEADER: &str = "moorsim output folder";

fn marker_text() -> String {
    format!(
        "{MARKER_HEADER}\nwritten by moorsim {}\nmoorsim replaces this folder when a run names it as --out.\n",
        env!("CARGO_PKG_VERSION")
    )
}

/// True when `dir` holds a moorsim marker file.
pub fn is_marked(dir: &Path) -> bool {
    let mut text = String::new();
    File::open(dir.join(MARKER_FILE))
        .and_then(|f| f.take(4096).read_to_string(&mut text))
        .is_ok()
        && text.starts_with(MARKER_HEADER)
}

/// An output directory being written.
#[derive(Debug)]
pub struct OutputDir {
    final_path: PathBuf,
    tmp_path: PathBuf,
    _lock: OutputLock,
    committed: bool,
}

impl OutputDir {
    /// Check that `final_path` may be written (see the module doc), take its
    /// lock, remove stale temporary folders of dead runs and start writing.
    /// `protect` lists files that must survive the run (the case file).
    pub fn create(final_path: &Path, protect: &[&Path]) -> Result<OutputDir> {
        let (parent, name) = split_target(final_path)?;
        check_replaceable(final_path, protect)?;
        std::fs::create_dir_all(&parent)
            .with_context(|| format!("cannot create the output's parent folder {}", parent.display()))?;
        let lock = OutputLock::acquire(&parent, &name, final_path)?;
        remove_stale(&parent, &name);
        let tmp_path = parent.join(format!(".{name}.tmp-{}", std::process::id()));
        if tmp_path.exists() && is_marked(&tmp_path) {
            std::fs::remove_dir_all(&tmp_path).ok();
        }
        // Registered for the clean-up before it is created, so that a signal
        // right after the creation cannot leave it behind; a folder of that
        // name that is still there is not this run's (unmarked): no register.
        if tmp_path.exists() {
            bail!(
                "cannot create the temporary output folder {}: a folder of that name exists and was not written by moorsim",
                tmp_path.display()
            );
        }
        signals::register(&tmp_path);
        if let Err(e) = std::fs::create_dir(&tmp_path) {
            signals::unregister(&tmp_path);
            return Err(e).with_context(|| {
                format!("cannot create the temporary output folder {}", tmp_path.display())
            });
        }
        std::fs::write(tmp_path.join(MARKER_FILE), marker_text())
            .with_context(|| format!("cannot write {}", tmp_path.join(MARKER_FILE).display()))?;
        Ok(OutputDir {
            final_path: final_path.to_path_buf(),
            tmp_path,
            _lock: lock,
            committed: false,
        })
    }

    /// Where files go while the run is in progress.
    pub fn path(&self) -> &Path {
        &self.tmp_path
    }

    /// A subdirectory (created) for one load case.
    pub fn subdir(&self, name: &str) -> Result<PathBuf> {
        let dir = self.tmp_path.join(name);
        std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
        Ok(dir)
    }

    /// Put the finished directory in place, replacing an older moorsim output.
    pub fn commit(mut self) -> Result<PathBuf> {
        // The target was checked before computing; check again, since the
        // user may have put something there during a long run.
        check_replaceable(&self.final_path, &[])?;
        if std::fs::symlink_metadata(&self.final_path).is_ok() {
            replace(&self.tmp_path, &self.final_path)?;
        } else {
            std::fs::rename(&self.tmp_path, &self.final_path)
                .with_context(|| format!("cannot rename the output into {}", self.final_path.display()))?;
        }
        signals::unregister(&self.tmp_path);
        self.committed = true;
        Ok(self.final_path.clone())
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed {
            std::fs::remove_dir_all(&self.tmp_path).ok();
            signals::unregister(&self.tmp_path);
        }
    }
}

/// The parent folder and the file name of an output target.
fn split_target(final_path: &Path) -> Result<(PathBuf, String)> {
    let Some(name) = final_path.file_name() else {
        bail!(
            "--out {}: name a folder for moorsim to create (or to replace, if an earlier run wrote it), \
             not `.`, `..` or a root",
            final_path.display()
        );
    };
    let parent = final_path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    Ok((parent, name.to_string_lossy().into_owned()))
}

/// Refuse a target that moorsim did not write, or that holds the working
/// directory or a protected file.
fn check_replaceable(final_path: &Path, protect: &[&Path]) -> Result<()> {
    let shown = final_path.display();
    let Ok(meta) = std::fs::symlink_metadata(final_path) else {
        return Ok(());
    };
    if meta.file_type().is_symlink() {
        bail!(
            "--out {shown} is a symbolic link: moorsim replaces only folders it wrote itself; \
             name the folder itself or another --out"
        );
    }
    if !meta.is_dir() {
        bail!("--out {shown} exists and is a file, not a moorsim output folder: choose another --out");
    }
    let target =
        std::fs::canonicalize(final_path).with_context(|| format!("cannot resolve --out {shown}"))?;
    if let Ok(cwd) = std::env::current_dir().and_then(std::fs::canonicalize)
        && cwd.starts_with(&target)
    {
        bail!("--out {shown} is (or holds) the working folder: choose a folder of its own for the results");
    }
    for file in protect {
        if let Ok(file) = std::fs::canonicalize(file)
            && file.starts_with(&target)
        {
            bail!(
                "--out {shown} holds {}: replacing it would delete the case; choose another --out",
                file.display()
            );
        }
    }
    let empty = std::fs::read_dir(final_path)
        .map(|mut d| d.next().is_none())
        .unwrap_or(false);
    if !empty && !is_marked(final_path) {
        bail!(
            "--out {shown} exists and was not written by moorsim (it has no {MARKER_FILE} file): \
             moorsim will not replace it; choose another --out, or move that folder away yourself"
        );
    }
    Ok(())
}

/// Replace the existing `target` by `new`: an atomic exchange where the OS
/// has one, else old aside, new in, old removed (each step undone on failure).
fn replace(new: &Path, target: &Path) -> Result<()> {
    if exchange(new, target) {
        // `new` now names the old results.
        std::fs::remove_dir_all(new).ok();
        return Ok(());
    }
    replace_by_renames(new, target)
}

/// The replacement where there is no atomic exchange: the old results
/// aside to `.NAME.old-PID`, the new in (the old put back if that fails),
/// the old removed; a run killed in between leaves `.NAME.old-PID`, which
/// the next run removes.
fn replace_by_renames(new: &Path, target: &Path) -> Result<()> {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let old = target.with_file_name(format!(".{name}.old-{}", std::process::id()));
    std::fs::rename(target, &old)
        .with_context(|| format!("cannot move the previous {} aside", target.display()))?;
    if let Err(e) = std::fs::rename(new, target) {
        std::fs::rename(&old, target).ok();
        return Err(e).with_context(|| format!("cannot rename the output into {}", target.display()));
    }
    std::fs::remove_dir_all(&old).ok();
    Ok(())
}

/// Swap two paths atomically (Linux `renameat2(RENAME_EXCHANGE)`); false
/// where the OS or the file system cannot.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> bool {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let (Ok(a), Ok(b)) = (
        CString::new(a.as_os_str().as_bytes()),
        CString::new(b.as_os_str().as_bytes()),
    ) else {
        return false;
    };
    // SAFETY: two valid NUL-terminated paths; renameat2 only reads them.
    let rc = unsafe {
        libc::renameat2(
            libc::AT_FDCWD,
            a.as_ptr(),
            libc::AT_FDCWD,
            b.as_ptr(),
            libc::RENAME_EXCHANGE,
        )
    };
    rc == 0
}

#[cfg(not(target_os = "linux"))]
fn exchange(_a: &Path, _b: &Path) -> bool {
    false
}

/// Remove `.NAME.tmp-PID` and `.NAME.old-PID` folders (marked by moorsim)
/// whose process is gone: what an aborted or killed run left behind.
fn remove_stale(parent: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file_name = entry.file_name().to_string_lossy().into_owned();
        let Some(rest) = file_name.strip_prefix(&format!(".{name}.")) else {
            continue;
        };
        let pid = rest.strip_prefix("tmp-").or_else(|| rest.strip_prefix("old-"));
        let Some(pid) = pid.and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        let path = entry.path();
        if pid != std::process::id()
            && !process_alive(pid)
            && is_marked(&path)
            && std::fs::remove_dir_all(&path).is_ok()
        {
            eprintln!(
                "removed {}, left by an interrupted run (process {pid})",
                path.display()
            );
        }
    }
}

/// Whether process `pid` exists.
#[cfg(unix)]
fn process_alive(pid: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(pid) else {
        return false;
    };
    // SAFETY: signal 0 only checks that the process exists.
    let rc = unsafe { libc::kill(pid, 0) };
    rc == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
}

#[cfg(not(unix))]
fn process_alive(_pid: u32) -> bool {
    true
}

/// An exclusive lock on an output target, held while the run lasts.
#[derive(Debug)]
struct OutputLock {
    file: File,
    path: PathBuf,
}

impl OutputLock {
    fn acquire(parent: &Path, name: &str, final_path: &Path) -> Result<OutputLock> {
        let path = parent.join(format!(".{name}.lock"));
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .with_context(|| format!("cannot create the lock file {}", path.display()))?;
        match file.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                let mut holder = String::new();
                file.read_to_string(&mut holder).ok();
                let holder = holder.trim();
                let who = if holder.is_empty() {
                    "another moorsim run".to_string()
                } else {
                    format!("another moorsim run (process {holder})")
                };
                bail!(
                    "--out {}: {who} is writing this output now; wait for it to finish or choose another --out",
                    final_path.display()
                );
            }
            Err(std::fs::TryLockError::Error(e)) => {
                return Err(e).with_context(|| format!("cannot lock {}", path.display()));
            }
        }
        file.set_len(0).ok();
        file.rewind().ok();
        write!(file, "{}", std::process::id()).ok();
        file.flush().ok();
        signals::register(&path);
        Ok(OutputLock { file, path })
    }
}

impl Drop for OutputLock {
    fn drop(&mut self) {
        // Remove the file while still holding the lock; a run that opened it
        // meanwhile locks an unlinked file and proceeds, which the atomic
        // commit makes harmless.
        std::fs::remove_file(&self.path).ok();
        signals::unregister(&self.path);
        self.file.unlock().ok();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh directory, removed when the guard drops (also when the test
    /// fails); `name` only labels it.
    fn scratch(name: &str) -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix(&format!("moorsim-out-{name}-"))
            .tempdir()
            .unwrap()
    }

    #[test]
    fn nothing_is_left_behind_without_commit_and_a_marked_folder_is_replaced() {
        let tmp = scratch("commit");
        let base = tmp.path().to_path_buf();
        let target = base.join("result");
        {
            let out = OutputDir::create(&target, &[]).unwrap();
            std::fs::write(out.path().join("a.txt"), "x").unwrap();
        }
        assert!(!target.exists());
        assert_eq!(std::fs::read_dir(&base).unwrap().count(), 0);
        let out = OutputDir::create(&target, &[]).unwrap();
        std::fs::write(out.path().join("a.txt"), "x").unwrap();
        out.commit().unwrap();
        assert!(target.join("a.txt").exists() && is_marked(&target));
        // A second run replaces the first (atomic exchange on Linux).
        let out = OutputDir::create(&target, &[]).unwrap();
        std::fs::write(out.path().join("b.txt"), "y").unwrap();
        out.commit().unwrap();
        assert!(!target.join("a.txt").exists() && target.join("b.txt").exists());
        // Nothing but the result is left beside it: no lock, no old copy.
        let names: Vec<_> = std::fs::read_dir(&base)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("result")]);
    }

    #[test]
    fn the_fallback_replacement_keeps_the_new_results() {
        let tmp = scratch("fallback");
        let base = tmp.path().to_path_buf();
        let target = base.join("result");
        let out = OutputDir::create(&target, &[]).unwrap();
        out.commit().unwrap();
        std::fs::write(target.join("old.txt"), "old").unwrap();
        let new = base.join(".result.tmp-test");
        std::fs::create_dir(&new).unwrap();
        std::fs::write(new.join("new.txt"), "new").unwrap();
        replace_by_renames(&new, &target).unwrap();
        assert!(target.join("new.txt").exists() && !target.join("old.txt").exists());
        assert!(!new.exists());
        assert_eq!(
            std::fs::read_dir(&base).unwrap().count(),
            1,
            "no .result.old-PID is left"
        );
    }

    #[test]
    fn folders_and_files_moorsim_did_not_write_are_refused_untouched() {
        let tmp = scratch("refuse");
        let base = tmp.path().to_path_buf();
        let user = base.join("project");
        std::fs::create_dir(&user).unwrap();
        std::fs::write(user.join("notes.txt"), "mine").unwrap();
        let e = OutputDir::create(&user, &[]).unwrap_err().to_string();
        assert!(e.contains("was not written by moorsim"), "{e}");
        assert!(user.join("notes.txt").exists());
        let file = base.join("file.txt");
        std::fs::write(&file, "mine").unwrap();
        let e = OutputDir::create(&file, &[]).unwrap_err().to_string();
        assert!(e.contains("is a file"), "{e}");
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "mine");
        let e = OutputDir::create(Path::new("."), &[]).unwrap_err().to_string();
        assert!(e.contains("not `.`"), "{e}");
        // A marked folder that holds the case file is refused too.
        let marked = base.join("marked");
        OutputDir::create(&marked, &[]).unwrap().commit().unwrap();
        let case = marked.join("case.toml");
        std::fs::write(&case, "").unwrap();
        let e = OutputDir::create(&marked, &[&case]).unwrap_err().to_string();
        assert!(e.contains("would delete the case"), "{e}");
        // Only the refused targets are there: nothing was created beside them.
        let mut names: Vec<_> = std::fs::read_dir(&base)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["file.txt", "marked", "project"]);
    }

    #[test]
    fn a_second_run_to_the_same_output_fails_fast_naming_the_first() {
        let tmp = scratch("lock");
        let base = tmp.path().to_path_buf();
        let target = base.join("result");
        let first = OutputDir::create(&target, &[]).unwrap();
        let e = OutputDir::create(&target, &[]).unwrap_err().to_string();
        assert!(
            e.contains(&format!("process {}", std::process::id())) && e.contains("is writing this output"),
            "{e}"
        );
        drop(first);
        OutputDir::create(&target, &[]).unwrap().commit().unwrap();
    }

    #[test]
    fn stale_temporary_folders_of_dead_runs_are_removed() {
        let tmp = scratch("stale");
        let base = tmp.path().to_path_buf();
        // A PID beyond the kernel's pid_max is never alive.
        let dead = base.join(".result.tmp-999999999");
        std::fs::create_dir(&dead).unwrap();
        std::fs::write(dead.join(MARKER_FILE), marker_text()).unwrap();
        // A folder of the user's with a similar name but no marker stays.
        let foreign = base.join(".result.tmp-999999998");
        std::fs::create_dir(&foreign).unwrap();
        OutputDir::create(&base.join("result"), &[])
            .unwrap()
            .commit()
            .unwrap();
        assert!(!dead.exists());
        assert!(foreign.exists());
    }
}
