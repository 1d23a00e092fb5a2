//! Fuzzing the inputs a user controls (issue 28 item 5): experiment files
//! with `--set` overrides, parsed in process, and whole command lines, run
//! as the binary in a sandbox.
//!
//! Both draw from grammars over the real schema and the real subcommands
//! (tests/common/fuzz_experiments.rs, tests/common/fuzz_argv.rs) with a
//! fixed proptest seed, so CI is reproducible: `REC_LAMBDA_FUZZ_SEED=N`
//! explores another sequence, `REC_LAMBDA_FUZZ_SECONDS=S` (default 30) sets
//! the command lines' time budget. A failure prints its case, shrunk, so it
//! can be replayed by hand.

// Only this target uses the generators: tests/common/mod.rs, which every
// test target compiles, does not declare them.
#[path = "common/fuzz_argv.rs"]
mod fuzz_argv;
#[path = "common/fuzz_experiments.rs"]
mod fuzz_experiments;

use std::panic::{AssertUnwindSafe, catch_unwind};

use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use rec_lambda_sweep::config::{Experiment, Override};

use fuzz_experiments::{Profile, experiment, set_override};

/// The seed when `REC_LAMBDA_FUZZ_SEED` is not set: issue 28.
const DEFAULT_SEED: u64 = 28;

/// Experiment files parsed per `cargo test`: a parse takes well under a millisecond.
const EXPERIMENT_CASES: u32 = 2000;

/// `REC_LAMBDA_FUZZ_SEED`, or [`DEFAULT_SEED`].
fn seed() -> u64 {
    std::env::var("REC_LAMBDA_FUZZ_SEED")
        .ok()
        .map_or(DEFAULT_SEED, |s| s.parse().unwrap_or_else(|_| panic!("REC_LAMBDA_FUZZ_SEED={s:?}: give an integer")))
}

/// A proptest configuration with the fuzz seed and no failure files: a
/// failure is replayed from its printed case and the seed, and the
/// regressions it finds become regular tests.
fn config(cases: u32, max_shrink_iters: u32) -> Config {
    Config { cases, failure_persistence: None, rng_seed: RngSeed::Fixed(seed()), max_shrink_iters, ..Config::default() }
}

/// Reads `text` with `sets` as `rec-lambda run` does: an error must say
/// something, nothing may panic, an experiment has cells. `Ok(true)`: an
/// experiment; `Ok(false)`: refused.
fn check_parse(text: &str, sets: &[String]) -> Result<bool, String> {
    let mut overrides = Vec::new();
    for set in sets {
        match catch_unwind(|| Override::parse(set)) {
            Err(_) => return Err(format!("Override::parse({set:?}) panicked")),
            Ok(Err(e)) if e.to_string().trim().is_empty() => {
                return Err(format!("Override::parse({set:?}) failed with an empty message"));
            }
            Ok(Err(_)) => {}
            Ok(Ok(o)) => overrides.push(o),
        }
    }
    let case = || format!("--set {sets:?} and the file:\n{text}");
    match catch_unwind(AssertUnwindSafe(|| Experiment::from_toml(text, &overrides))) {
        Err(_) => Err(format!("Experiment::from_toml panicked on {}", case())),
        Ok(Err(e)) if e.to_string().trim().is_empty() => Err(format!("an error with an empty message on {}", case())),
        Ok(Ok(experiment)) if experiment.cells.is_empty() => Err(format!("an experiment of no cells from {}", case())),
        Ok(parsed) => Ok(parsed.is_ok()),
    }
}

#[test]
fn experiment_files_never_panic_and_their_errors_say_something() {
    let strategy = (experiment(Profile::Parse, 5), proptest::collection::vec(set_override(Profile::Parse), 0..=2));
    let mut runner = TestRunner::new(config(EXPERIMENT_CASES, 1024));
    // How many parsed: the generator must reach past the first error.
    let valid = std::cell::Cell::new(0);
    let result = runner.run(&strategy, |(text, sets)| {
        valid.set(valid.get() + u32::from(check_parse(&text, &sets).map_err(TestCaseError::fail)?));
        Ok(())
    });
    if let Err(e) = result {
        panic!("seed {}: {e}", seed());
    }
    println!("{EXPERIMENT_CASES} experiment files, {} of them valid (seed {})", valid.get(), seed());
}

/// The command lines, as processes: unix only, for the signal that ended
/// one and the symbolic link in the sandbox.
#[cfg(unix)]
mod command_lines {
    use std::cell::RefCell;
    use std::collections::{BTreeMap, BTreeSet};
    use std::fs;
    use std::hash::{DefaultHasher, Hasher};
    use std::os::unix::process::ExitStatusExt;
    use std::path::{Path, PathBuf};
    use std::process::{Command, ExitStatus, Stdio};
    use std::time::{Duration, Instant, SystemTime};

    use proptest::strategy::Strategy;
    use proptest::test_runner::{TestCaseError, TestRunner};
    use tempfile::TempDir;

    use super::fuzz_argv::{Arg, CommandLine, command_line};
    use super::fuzz_experiments::{Profile, experiment};
    use super::{config, seed};

    /// A process still running after this long has hung.
    const HANG_BOUND: Duration = Duration::from_secs(30);

    /// The bound for `reproduce --quick`, which takes 10 to 20 s of the
    /// debug build on a loaded machine.
    const REPRODUCE_HANG_BOUND: Duration = Duration::from_secs(120);

    /// The time budget when `REC_LAMBDA_FUZZ_SECONDS` is not set.
    const DEFAULT_SECONDS: u64 = 30;

    /// Command lines run however short the budget.
    const MIN_CASES: u32 = 20;

    /// `REC_LAMBDA_FUZZ_SECONDS`, or [`DEFAULT_SECONDS`].
    fn budget() -> Duration {
        Duration::from_secs(std::env::var("REC_LAMBDA_FUZZ_SECONDS").ok().map_or(DEFAULT_SECONDS, |s| {
            s.parse().unwrap_or_else(|_| panic!("REC_LAMBDA_FUZZ_SECONDS={s:?}: give a number of seconds"))
        }))
    }

    /// Output directories of real runs, made once and copied into every
    /// sandbox: the prior run `trace --from`, `plot` and a resumed `run`
    /// read, and the two shards `merge` combines.
    struct Fixtures {
        dir: TempDir,
    }

    const PRIOR: &str = r#"
name = "prior"
[environment]
kind = "mountain-car"
[agent]
alpha = 0.5
gamma = 0.9
lambda = 0.5
[exploration]
policy = "egreedy"
control = "fixed"
value = 0.1
[run]
runs = 2
episodes = 2
max_episode_steps = 50
"#;

    const SHARDED: &str = r#"
name = "sharded"
[environment]
kind = "crawler"
[agent]
alpha = [0.1, 1.0]
gamma = 0.9
lambda = 0.5
[exploration]
policy = "egreedy"
control = "rec-local"
[run]
runs = 2
steps = 100
"#;

    impl Fixtures {
        fn new() -> Self {
            let dir = TempDir::new().unwrap();
            let run = |text: &str, out: &str, extra: &[&str]| {
                let file = dir.path().join(format!("{out}.toml"));
                fs::write(&file, text).unwrap();
                let status = Command::new(env!("CARGO_BIN_EXE_rec-lambda"))
                    .arg("run")
                    .arg(&file)
                    .arg("--out")
                    .arg(dir.path().join(out))
                    .args(extra)
                    .stdout(Stdio::null())
                    .status()
                    .unwrap();
                assert!(status.success(), "the fixture {out}");
            };
            run(PRIOR, "prior", &["--save-q"]);
            run(SHARDED, "shard1", &["--shard", "1/2"]);
            run(SHARDED, "shard2", &["--shard", "2/2"]);
            Self { dir }
        }
    }

    /// The rec-lambda outputs a sandbox holds (copies of the fixtures).
    const REC_LAMBDA_DIRS: [&str; 3] = ["prior", "shard1", "shard2"];

    /// A case's world: `root/` holds `outside/` (a user's directory, where
    /// `link` points) and `sandbox/`, the working directory, which holds the
    /// experiment file, the user's files (`notes.txt`, `mine/`), an empty
    /// directory, copies of the fixtures, `home/` (HOME) and `tmp/` (TMPDIR).
    /// `..` from the sandbox is still inside `root/`, which is snapshotted.
    struct Sandbox {
        _dir: TempDir,
        root: PathBuf,
        sandbox: PathBuf,
        home: PathBuf,
        io: PathBuf,
    }

    impl Sandbox {
        fn new(fixtures: &Fixtures, experiment: &str) -> Self {
            let dir = TempDir::new().unwrap();
            let base = dir.path().canonicalize().unwrap();
            let (root, io) = (base.join("root"), base.join("io"));
            let sandbox = root.join("sandbox");
            let home = sandbox.join("home");
            let mut files = vec![
                (root.join("outside/keep.txt"), "a user's file outside the sandbox\n"),
                (home.join(".profile"), "# a user's profile\n"),
                (sandbox.join("experiment.toml"), experiment),
                (sandbox.join("notes.txt"), "a user's notes\n"),
                (sandbox.join("mine/notes.txt"), "a user's notes\n"),
                (sandbox.join("mine/data/x.csv"), "x\n1\n"),
            ];
            // Names rec-lambda writes, in a directory it did not write.
            files.push((sandbox.join("mine/summary.csv"), "a user's table\n"));
            files.push((sandbox.join("mine/parts/notes.txt"), "a user's notes\n"));
            for (path, text) in files {
                fs::create_dir_all(path.parent().unwrap()).unwrap();
                fs::write(path, text).unwrap();
            }
            for empty in [sandbox.join("empty"), sandbox.join("tmp"), io.clone()] {
                fs::create_dir_all(empty).unwrap();
            }
            for name in REC_LAMBDA_DIRS {
                copy_tree(&fixtures.dir.path().join(name), &sandbox.join(name));
            }
            std::os::unix::fs::symlink("../outside", sandbox.join("link")).unwrap();
            Self { _dir: dir, root, sandbox, home, io }
        }

        fn argv(&self, command: &CommandLine) -> Vec<String> {
            let home = self.home.to_str().unwrap();
            command
                .args
                .iter()
                .map(|a| match a {
                    Arg::Lit(s) => s.clone(),
                    Arg::Path(p) | Arg::Out(p) => p.path(home),
                })
                .collect()
        }

        /// Runs the binary with `argv` in the sandbox, killed at `bound`.
        fn run(&self, argv: &[String], bound: Duration) -> Outcome {
            let (out, err) = (self.io.join("stdout"), self.io.join("stderr"));
            let started = Instant::now();
            let mut child = Command::new(env!("CARGO_BIN_EXE_rec-lambda"))
                .args(argv)
                .current_dir(&self.sandbox)
                .env("HOME", &self.home)
                .env("TMPDIR", self.sandbox.join("tmp"))
                .stdin(Stdio::null())
                .stdout(fs::File::create(&out).unwrap())
                .stderr(fs::File::create(&err).unwrap())
                .spawn()
                .unwrap();
            let status = loop {
                if let Some(status) = child.try_wait().unwrap() {
                    break Some(status);
                }
                if started.elapsed() > bound {
                    child.kill().unwrap();
                    child.wait().unwrap();
                    break None;
                }
                std::thread::sleep(Duration::from_millis(5));
            };
            let stderr = String::from_utf8_lossy(&fs::read(err).unwrap()).into_owned();
            Outcome { status, stderr, seconds: started.elapsed().as_secs_f64() }
        }

        /// Where `command` may write: its output directories, resolved as
        /// the binary resolves them (through the link), except the
        /// protected ones, and its default one.
        fn allowed(&self, command: &CommandLine) -> Vec<PathBuf> {
            let home = self.home.to_str().unwrap();
            let outs = command.args.iter().filter_map(|a| match a {
                Arg::Out(p) if !p.protected() => Some(self.sandbox.join(p.path(home))),
                _ => None,
            });
            outs.chain(command.default_out.map(|d| self.sandbox.join(d))).map(|p| resolve(&p)).collect()
        }
    }

    fn copy_tree(from: &Path, to: &Path) {
        fs::create_dir_all(to).unwrap();
        for entry in fs::read_dir(from).unwrap() {
            let entry = entry.unwrap();
            let target = to.join(entry.file_name());
            if entry.file_type().unwrap().is_dir() {
                copy_tree(&entry.path(), &target);
            } else {
                fs::copy(entry.path(), target).unwrap();
            }
        }
    }

    /// `path` with its longest existing prefix canonicalized.
    fn resolve(path: &Path) -> PathBuf {
        let mut tail = Vec::new();
        let mut head = path;
        loop {
            if let Ok(real) = head.canonicalize() {
                return tail.iter().rev().fold(real, |p, c| p.join(c));
            }
            match (head.file_name(), head.parent()) {
                (Some(name), Some(parent)) => {
                    tail.push(name.to_owned());
                    head = parent;
                }
                _ => return path.to_path_buf(),
            }
        }
    }

    struct Outcome {
        /// `None`: killed at the hang bound.
        status: Option<ExitStatus>,
        stderr: String,
        seconds: f64,
    }

    /// What a snapshot knows of a path. A directory's mtime is left out:
    /// it changes when a permitted directory is made inside it.
    #[derive(Debug, Clone, PartialEq)]
    enum Entry {
        Dir,
        File { len: u64, modified: SystemTime, hash: u64 },
        Link(PathBuf),
        Other,
    }

    /// Every path under `root` (links not followed).
    fn snapshot(root: &Path) -> BTreeMap<PathBuf, Entry> {
        let mut all = BTreeMap::new();
        let mut stack = vec![root.to_path_buf()];
        while let Some(dir) = stack.pop() {
            for entry in fs::read_dir(&dir).unwrap() {
                let path = entry.unwrap().path();
                let meta = fs::symlink_metadata(&path).unwrap();
                let kind = if meta.is_dir() {
                    stack.push(path.clone());
                    Entry::Dir
                } else if meta.is_symlink() {
                    Entry::Link(fs::read_link(&path).unwrap())
                } else if meta.is_file() {
                    let mut hasher = DefaultHasher::new();
                    hasher.write(&fs::read(&path).unwrap());
                    Entry::File { len: meta.len(), modified: meta.modified().unwrap(), hash: hasher.finish() }
                } else {
                    Entry::Other
                };
                all.insert(path, kind);
            }
        }
        all
    }

    /// The user's files: all files of the sandbox before the case except
    /// those of the fixtures' copies.
    fn foreign(sandbox: &Path, before: &BTreeMap<PathBuf, Entry>) -> BTreeSet<PathBuf> {
        let ours: Vec<PathBuf> = REC_LAMBDA_DIRS.iter().map(|d| sandbox.join(d)).collect();
        before
            .iter()
            .filter(|(p, e)| matches!(e, Entry::File { .. }) && !ours.iter().any(|o| p.starts_with(o)))
            .map(|(p, _)| p.clone())
            .collect()
    }

    /// What changed that may not: a user's file changed or deleted anywhere,
    /// anything created, changed or deleted outside `allowed` (but the
    /// directories made on the way to one of them).
    fn violations(
        before: &BTreeMap<PathBuf, Entry>,
        after: &BTreeMap<PathBuf, Entry>,
        allowed: &[PathBuf],
        foreign: &BTreeSet<PathBuf>,
    ) -> Vec<String> {
        let paths: BTreeSet<&PathBuf> = before.keys().chain(after.keys()).collect();
        let mut found = Vec::new();
        for path in paths {
            let (old, new) = (before.get(path), after.get(path));
            if old == new {
                continue;
            }
            let what = match (old, new) {
                (None, _) => "created",
                (_, None) => "deleted",
                _ => "changed",
            };
            let in_an_output = allowed.iter().any(|a| path.starts_with(a));
            let on_the_way = old.is_none() && new == Some(&Entry::Dir) && allowed.iter().any(|a| a.starts_with(path));
            if foreign.contains(path) {
                found.push(format!("the user's file {} was {what}", path.display()));
            } else if !(in_an_output || on_the_way) {
                found.push(format!("{} was {what}, outside the output directories {allowed:?}", path.display()));
            }
        }
        found
    }

    /// The output directories that held files before the case, none of
    /// them rec-lambda's.
    fn foreign_outs(sandbox: &Path, before: &BTreeMap<PathBuf, Entry>, allowed: &[PathBuf]) -> Vec<PathBuf> {
        let ours: Vec<PathBuf> = REC_LAMBDA_DIRS.iter().map(|d| sandbox.join(d)).collect();
        allowed
            .iter()
            .filter(|a| !ours.iter().any(|o| a.starts_with(o)))
            .filter(|a| before.keys().any(|p| p.starts_with(a) && p != *a))
            .cloned()
            .collect()
    }

    /// `argv` as a shell command line.
    fn shell(argv: &[String]) -> String {
        let quote = |a: &String| {
            if !a.is_empty() && a.chars().all(|c| c.is_ascii_alphanumeric() || "_./=,:-".contains(c)) {
                a.clone()
            } else {
                format!("'{}'", a.replace('\'', r"'\''"))
            }
        };
        std::iter::once("rec-lambda".to_string()).chain(argv.iter().map(quote)).collect::<Vec<_>>().join(" ")
    }

    /// Runs one case: `Err` says what went wrong and how to replay it.
    fn check(fixtures: &Fixtures, text: &str, command: &CommandLine, tally: &RefCell<Tally>) -> Result<(), String> {
        let sandbox = Sandbox::new(fixtures, text);
        let before = snapshot(&sandbox.root);
        let argv = sandbox.argv(command);
        let bound = if command.name == "reproduce" { REPRODUCE_HANG_BOUND } else { HANG_BOUND };
        let outcome = sandbox.run(&argv, bound);
        let after = snapshot(&sandbox.root);
        let allowed = sandbox.allowed(command);
        let mut problems = violations(&before, &after, &allowed, &foreign(&sandbox.sandbox, &before));
        let code = outcome.status.and_then(|s| s.code());
        match outcome.status {
            None => problems.push(format!("hang: still running after {bound:?}, killed")),
            Some(status) if status.signal().is_some() => {
                problems.push(format!("killed by signal {:?}", status.signal()))
            }
            Some(_) if !matches!(code, Some(0..=2)) => problems.push(format!("exit code {code:?}, not 0, 1 or 2")),
            Some(_) => {}
        }
        for sign in ["panicked", "memory allocation of"] {
            if outcome.stderr.contains(sign) {
                problems.push(format!("stderr says {sign:?}"));
            }
        }
        for out in foreign_outs(&sandbox.sandbox, &before, &allowed) {
            let touched = after.iter().filter(|(p, _)| p.starts_with(&out)).any(|(p, e)| before.get(p) != Some(e));
            if code == Some(0) || touched {
                problems.push(format!("wrote into {}, which holds files rec-lambda did not write", out.display()));
            }
        }
        tally.borrow_mut().add(command.name, code, outcome.seconds);
        if problems.is_empty() {
            return Ok(());
        }
        Err(format!(
            "{}\n\n$ {}\nin a sandbox as tests/fuzz.rs's Sandbox::new makes it (HOME={}), after {:.1} s: {:?}\n\
             stderr:\n{}\nexperiment.toml:\n{text}",
            problems.join("\n"),
            shell(&argv),
            sandbox.home.display(),
            outcome.seconds,
            outcome.status,
            outcome.stderr.chars().take(4000).collect::<String>(),
        ))
    }

    /// How the cases ended, by subcommand and exit code.
    #[derive(Default)]
    struct Tally {
        ends: BTreeMap<(&'static str, Option<i32>), u32>,
        slowest: f64,
    }

    impl Tally {
        fn add(&mut self, name: &'static str, code: Option<i32>, seconds: f64) {
            *self.ends.entry((name, code)).or_default() += 1;
            self.slowest = self.slowest.max(seconds);
        }
    }

    #[test]
    fn command_lines_end_cleanly_in_bounded_time_and_write_only_where_told() {
        let fixtures = Fixtures::new();
        let strategy = (experiment(Profile::Run, 3), command_line());
        // Shrinking runs a process per step; a handful of steps already
        // drops the arguments that do not matter.
        let mut runner = TestRunner::new(config(1, 64));
        let tally = RefCell::new(Tally::default());
        let (started, budget) = (Instant::now(), budget());
        let mut cases = 0;
        while cases < MIN_CASES || started.elapsed() < budget {
            let case = strategy.new_tree(&mut runner).expect("the strategies reject nothing");
            let result = runner.run_one(case, |(text, command)| {
                check(&fixtures, &text, &command, &tally).map_err(TestCaseError::fail)
            });
            if let Err(e) = result {
                panic!("seed {}, case {cases}: {e}", seed());
            }
            cases += 1;
        }
        let tally = tally.into_inner();
        let ends: Vec<String> = tally.ends.iter().map(|((name, code), n)| format!("{name} {code:?}: {n}")).collect();
        println!(
            "{cases} command lines in {:.1} s (seed {}, slowest {:.1} s); exit codes: {}",
            started.elapsed().as_secs_f64(),
            seed(),
            tally.slowest,
            ends.join(", ")
        );
    }
}
