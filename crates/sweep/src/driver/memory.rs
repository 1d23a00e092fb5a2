//! Memory predicted before a run, and the budget it must fit.
//!
//! [`estimate`] adds up, from each cell's [`CellMemory`], what the
//! scheduler ([`schedule`](super::schedule)) can hold at once: one chunk
//! being computed per thread, at most [`window`] chunks' statistics, one
//! running total per item in progress (a block of a split cell keeps all
//! its chunks), the Q tables kept for `--save-q`, and at the end one cell's
//! total with one part being read. [`Budget::detect`] reads what the
//! process may use: the memory the system says is available, a cgroup's
//! limit and the address-space and data limits (`ulimit -v`, `-d`); a
//! `--max-memory` replaces it.

use std::fmt;

use crate::config::Experiment;
use crate::output::parts::WorkItem;
use rec_lambda::experiment::{CHUNK_RUNS, CellMemory};

/// The most chunks whose statistics are in memory at once, for `threads`
/// threads: each thread's chunk and one more per thread waiting to be
/// folded. The scheduler ([`schedule`](super::schedule)) holds to it.
pub(super) fn window(threads: usize) -> usize {
    2 * threads
}

/// What every process needs besides its cells: the program, the allocator's
/// slack, thread stacks, and the tasks' own data (a model, a map).
pub const BASE_BYTES: u64 = 64 << 20;

/// The predicted peak memory of a run, and what drives it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MemoryEstimate {
    /// The peak, in bytes, [`BASE_BYTES`] included.
    pub bytes: u64,
    /// The threads it was predicted for.
    pub threads: usize,
    /// The cell with the most states, `key = value, …`.
    pub largest_cell: String,
    /// That cell's memory.
    pub largest: CellMemory,
}

impl fmt::Display for MemoryEstimate {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let cell = &self.largest;
        write!(
            f,
            "about {} on {} thread(s); its largest cell ({}) has {} states × {} actions: {} per chunk being computed \
             (Q table, traces, per-state controls), {} per set of per-state statistics",
            Bytes(self.bytes),
            self.threads,
            self.largest_cell,
            cell.states,
            cell.actions,
            Bytes(cell.chunk),
            Bytes(cell.stats)
        )
    }
}

/// `bytes` in KiB, MiB, GiB or TiB, as people read them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bytes(pub u64);

impl fmt::Display for Bytes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const UNITS: [&str; 5] = ["bytes", "KiB", "MiB", "GiB", "TiB"];
        let mut value = self.0 as f64;
        let mut unit = 0;
        while value >= 1024.0 && unit + 1 < UNITS.len() {
            value /= 1024.0;
            unit += 1;
        }
        if unit == 0 { write!(f, "{} bytes", self.0) } else { write!(f, "{value:.1} {}", UNITS[unit]) }
    }
}

/// Predicts the peak memory of computing `items` of `experiment` on
/// `threads` threads (keeping Q tables if `save_q`) and writing the result
/// files after: per thread a chunk being computed, the statistics of the
/// chunks and items the scheduler holds, the tables kept for `save_q`, or,
/// if larger, one cell's total being written.
///
/// # Errors
/// A user's task that cannot be built to count its states, as a message.
pub fn estimate(
    experiment: &Experiment,
    items: &[WorkItem],
    threads: usize,
    save_q: bool,
) -> Result<MemoryEstimate, rec_lambda::settings::SettingError> {
    let cells: Vec<CellMemory> = experiment.cells.iter().map(|c| c.spec.memory()).collect::<Result<_, _>>()?;
    // Per item: its running total (or a split block's chunks), and its
    // tables while they are collected.
    let held = |item: &WorkItem| {
        let cell = &cells[item.cell];
        let chunks = item.chunks.len() as u64;
        let runs = item.runs(experiment.runs).count() as u64;
        let sets = if item.is_whole_cell(experiment.runs) { cell.stats } else { chunks * cell.stats };
        let totals = sets.saturating_add(runs.saturating_mul(cell.per_run));
        // A table's values, then its CSV text (a row is about 48 bytes).
        let tables = if save_q { runs * cell.table * 7 } else { 0 };
        totals.saturating_add(tables)
    };
    let window = window(threads) as u64;
    let max = |f: &dyn Fn(&CellMemory) -> u64| cells.iter().map(f).max().unwrap_or(0);
    let mut per_item: Vec<u64> = items.iter().map(held).collect();
    per_item.sort_unstable_by(|a, b| b.cmp(a));
    let items_held: u64 = per_item.iter().take(window as usize).fold(0, |a, &b| a.saturating_add(b));
    // A chunk's statistics keep its runs' summary metrics too.
    let chunk_stats = |c: &CellMemory| c.stats.saturating_add(CHUNK_RUNS.saturating_mul(c.per_run));
    let computing = (threads as u64).saturating_mul(max(&|c| c.chunk.saturating_add(chunk_stats(c))));
    let waiting = window.saturating_mul(max(&chunk_stats));
    let compute = computing.saturating_add(waiting).saturating_add(items_held);
    // Writing the results: a cell's total and the part being read (a split
    // block's chunks).
    let largest_item = per_item.first().copied().unwrap_or(0);
    let assemble = largest_item.saturating_mul(2);
    let (index, largest) = cells.iter().copied().enumerate().max_by_key(|(_, c)| c.states).unwrap_or_default();
    // An experiment read from a file has cells; one built by hand may not.
    let largest_cell = if cells.is_empty() { String::new() } else { experiment.describe_cell(index) };
    Ok(MemoryEstimate { bytes: compute.max(assemble).saturating_add(BASE_BYTES), threads, largest_cell, largest })
}

/// How much memory a run may use, and where that figure comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Budget {
    /// Bytes.
    pub bytes: u64,
    /// Where it was read: "--max-memory", "MemAvailable in /proc/meminfo", ….
    pub source: String,
}

impl Budget {
    /// The smallest of what this process may use, on Linux: the system's
    /// available memory, its cgroup's limit less its use (v2, or v1), and
    /// its address-space and data limits less its size. `None` where none
    /// of them can be read (another system): no budget is enforced then.
    pub fn detect() -> Option<Self> {
        let mut found: Vec<Budget> = Vec::new();
        let read = |path: &str| std::fs::read_to_string(path).ok();
        if let Some(kib) = read("/proc/meminfo").and_then(|t| field_kib(&t, "MemAvailable:")) {
            found.push(Budget { bytes: kib << 10, source: "MemAvailable in /proc/meminfo".into() });
        }
        if let Some(cgroups) = read("/proc/self/cgroup") {
            found.extend(cgroup_budget(&cgroups, &read));
        }
        if let Some(limits) = read("/proc/self/limits") {
            let size = read("/proc/self/status").and_then(|t| field_kib(&t, "VmSize:")).map_or(0, |k| k << 10);
            for (name, what) in [("Max address space", "ulimit -v"), ("Max data size", "ulimit -d")] {
                if let Some(limit) = soft_limit(&limits, name) {
                    let bytes = limit.saturating_sub(size);
                    found.push(Budget { bytes, source: format!("the {what} limit less the process's size") });
                }
            }
        }
        found.into_iter().min_by_key(|b| b.bytes)
    }
}

/// `name`'s value in kB from a `/proc` file of `Name:  N kB` lines.
fn field_kib(text: &str, name: &str) -> Option<u64> {
    text.lines().find_map(|l| l.strip_prefix(name))?.split_whitespace().next()?.parse().ok()
}

/// The soft limit `name` in `/proc/self/limits` (`None` if unlimited).
fn soft_limit(limits: &str, name: &str) -> Option<u64> {
    limits.lines().find_map(|l| l.strip_prefix(name))?.split_whitespace().next()?.parse().ok()
}

/// The tightest cgroup limit less use on the way from this process's cgroup
/// to the root: v2 (`0::/path`, `memory.max`) or v1 (`N:memory:/path`).
fn cgroup_budget(cgroups: &str, read: &dyn Fn(&str) -> Option<String>) -> Option<Budget> {
    let number = |path: String| read(&path).and_then(|t| t.trim().parse::<u64>().ok());
    let mut best: Option<Budget> = None;
    for line in cgroups.lines() {
        let mut fields = line.splitn(3, ':');
        let (_, controllers, path) = (fields.next()?, fields.next()?, fields.next()?);
        let (root, limit_file, usage_file) = match controllers {
            "" => ("/sys/fs/cgroup", "memory.max", "memory.current"),
            c if c.split(',').any(|c| c == "memory") => {
                ("/sys/fs/cgroup/memory", "memory.limit_in_bytes", "memory.usage_in_bytes")
            }
            _ => continue,
        };
        let root = std::path::Path::new(root);
        let mut dir = root.join(path.trim_start_matches('/'));
        loop {
            let at = |file: &str| dir.join(file).to_string_lossy().into_owned();
            // "max" (v2) does not parse: no limit at this level.
            if let Some(limit) = number(at(limit_file)) {
                let free = limit.saturating_sub(number(at(usage_file)).unwrap_or(0));
                if best.as_ref().is_none_or(|b| free < b.bytes) {
                    let source = format!("the cgroup limit {} less its use", at(limit_file));
                    best = Some(Budget { bytes: free, source });
                }
            }
            if dir == root || !dir.pop() || !dir.starts_with(root) {
                break;
            }
        }
    }
    best
}

/// Parses a `--max-memory` size: a number of bytes, or one with a unit K,
/// M, G or T (powers of 1024, with or without `iB`/`B`): `512M`, `1.5G`,
/// `2GiB`.
///
/// ```
/// use rec_lambda_sweep::driver::parse_size;
/// assert_eq!(parse_size("1.5G"), Ok(3 << 29));
/// assert_eq!(parse_size("512 MiB"), Ok(512 << 20));
/// assert_eq!(parse_size("1000"), Ok(1000));
/// assert!(parse_size("-1G").is_err() && parse_size("lots").is_err() && parse_size("1e30T").is_err());
/// ```
///
/// # Errors
/// A message saying what is allowed.
pub fn parse_size(text: &str) -> Result<u64, String> {
    let bad = || format!("`{text}`: use a size such as 512M, 4G or 1.5GiB (K, M, G, T are powers of 1024)");
    let trimmed = text.trim();
    let split = trimmed.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(trimmed.len());
    let (number, unit) = trimmed.split_at(split);
    let number: f64 = number.parse().map_err(|_| bad())?;
    let unit = unit.trim().to_ascii_uppercase();
    let unit = unit.strip_suffix("IB").or_else(|| unit.strip_suffix('B')).unwrap_or(&unit);
    let scale = match unit {
        "" => 1u64,
        "K" => 1 << 10,
        "M" => 1 << 20,
        "G" => 1 << 30,
        "T" => 1 << 40,
        _ => return Err(bad()),
    };
    let bytes = number * scale as f64;
    if bytes.is_finite() && (1.0..=u64::MAX as f64).contains(&bytes) { Ok(bytes as u64) } else { Err(bad()) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn proc_fields_and_limits_are_read() {
        let meminfo = "MemTotal:       24000000 kB\nMemAvailable:   2000000 kB\n";
        assert_eq!(field_kib(meminfo, "MemAvailable:"), Some(2_000_000));
        let limits = "Limit                     Soft Limit           Hard Limit           Units\n\
                      Max data size             unlimited            unlimited            bytes\n\
                      Max address space         2147483648           unlimited            bytes\n";
        assert_eq!(soft_limit(limits, "Max address space"), Some(2 << 30));
        assert_eq!(soft_limit(limits, "Max data size"), None);
    }

    #[test]
    fn the_tightest_cgroup_level_counts() {
        let files = |path: &str| -> Option<String> {
            match path {
                "/sys/fs/cgroup/a/b/memory.max" => Some("max\n".into()),
                "/sys/fs/cgroup/a/memory.max" => Some("1073741824\n".into()),
                "/sys/fs/cgroup/a/memory.current" => Some("73741824\n".into()),
                "/sys/fs/cgroup/memory.max" => None,
                _ => None,
            }
        };
        let budget = cgroup_budget("0::/a/b\n", &files).unwrap();
        assert_eq!(budget.bytes, 1_000_000_000); // 2^30 − 73 741 824
        assert!(budget.source.contains("/sys/fs/cgroup/a/memory.max"), "{}", budget.source);
        assert_eq!(cgroup_budget("0::/\n", &|_| None), None);
    }

    #[test]
    fn sizes_print_in_binary_units() {
        assert_eq!(Bytes(512).to_string(), "512 bytes");
        assert_eq!(Bytes(3 << 29).to_string(), "1.5 GiB");
    }
}
