//! [`check_out`]: output directories rec-lambda refuses to write into.

use std::path::{Component, Path, PathBuf};

use super::error::DriverError;

/// Refuses an output directory that is the root directory, the home
/// directory (`$HOME`) or the root of a rec-lambda checkout (a directory
/// holding both `Cargo.toml` and `experiments/`): results and `parts/`
/// written there would mix with the user's own files, and replacing them
/// later (`--force`) could not be told apart from them. Paths are compared
/// resolved ([`resolve`]), so `/tmp/..` or a symbolic link to `$HOME` is
/// caught too.
///
/// The checkout is recognised by its contents rather than by where the
/// binary was built or by the working directory's git root: an installed
/// binary, a copy of the repository or a git worktree are caught alike, and
/// nothing outside `out` is consulted.
///
/// # Errors
/// [`DriverError::ProtectedOut`], naming the directory and what it is.
pub fn check_out(out: &Path) -> Result<(), DriverError> {
    let resolved = resolve(out);
    let home = std::env::var_os("HOME").filter(|h| !h.is_empty()).map(|h| resolve(Path::new(&h)));
    let what = if resolved.parent().is_none() {
        "the root directory"
    } else if home.as_deref() == Some(resolved.as_path()) {
        "the home directory"
    } else if resolved.join("Cargo.toml").is_file() && resolved.join("experiments").is_dir() {
        "the root of the rec-lambda project"
    } else {
        return Ok(());
    };
    Err(DriverError::ProtectedOut { out: out.into(), resolved, what })
}

/// `path` made absolute (against the working directory) with `.`, `..` and
/// symbolic links resolved as far as it exists; the rest, which does not
/// exist yet, is joined as written, its `..` applied.
pub fn resolve(path: &Path) -> PathBuf {
    let absolute = std::env::current_dir().map_or_else(|_| path.to_path_buf(), |cwd| cwd.join(path));
    let mut resolved = PathBuf::new();
    for component in absolute.components() {
        match component {
            Component::CurDir => {}
            Component::ParentDir => {
                resolved.pop();
            }
            other => {
                resolved.push(other);
                if let Ok(real) = std::fs::canonicalize(&resolved) {
                    resolved = real;
                }
            }
        }
    }
    resolved
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_dot_and_missing_tails_resolve() {
        let tmp = std::fs::canonicalize(std::env::temp_dir()).unwrap();
        assert_eq!(resolve(&tmp.join("..")), tmp.parent().unwrap());
        assert_eq!(resolve(&tmp.join("no-such-dir/../..")), tmp.parent().unwrap());
        assert_eq!(resolve(&tmp.join("no-such-dir/x")), tmp.join("no-such-dir/x"));
    }
}
