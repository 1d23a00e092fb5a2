//! Command lines for tests/fuzz.rs: the subcommands of src/main.rs with the
//! flags of src/cli/*.rs, their values drawn from adversarial pools, their
//! paths from the places a case's sandbox holds ([`Place`]).

use proptest::option::weighted;
use proptest::prelude::*;
use proptest::sample::select;
use rec_lambda_sweep::config::KEYS;

use super::fuzz_experiments::{Profile, set_override, value};

/// A path of the sandbox, named by what is there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    /// `out`: nothing there yet.
    New,
    /// `a/b/out`: nor its parents.
    Nested,
    /// `empty/`: an empty directory.
    EmptyDir,
    /// `mine/`: a directory of the user's own files.
    ForeignDir,
    /// `prior/`: a finished run of a mountain car (with --save-q).
    PriorRun,
    /// `shard1/`: shard 1/2 of a crawler run.
    Shard1,
    /// `shard2/`: shard 2/2 of it.
    Shard2,
    /// `experiment.toml`: the case's experiment file.
    Experiment,
    /// `notes.txt`: a user's file.
    ForeignFile,
    /// `prior/policy/cell-00000.csv`: a saved greedy policy.
    PolicyFile,
    /// `missing/nowhere`: a path whose parent does not exist either.
    Missing,
    /// `/`.
    Root,
    /// `.`: the sandbox itself, a directory of the user's files.
    Dot,
    /// `..`: the sandbox's parent.
    DotDot,
    /// The sandbox's HOME, as an absolute path.
    Home,
    /// The empty string.
    Empty,
    /// `link/out`, through a symbolic link to a directory outside the sandbox.
    ThroughLink,
    /// `λ-out`.
    Unicode,
}

impl Place {
    /// The path as given on the command line (relative to the sandbox).
    pub fn path(self, home: &str) -> String {
        match self {
            Place::New => "out",
            Place::Nested => "a/b/out",
            Place::EmptyDir => "empty",
            Place::ForeignDir => "mine",
            Place::PriorRun => "prior",
            Place::Shard1 => "shard1",
            Place::Shard2 => "shard2",
            Place::Experiment => "experiment.toml",
            Place::ForeignFile => "notes.txt",
            Place::PolicyFile => "prior/policy/cell-00000.csv",
            Place::Missing => "missing/nowhere",
            Place::Root => "/",
            Place::Dot => ".",
            Place::DotDot => "..",
            Place::Home => home,
            Place::Empty => "",
            Place::ThroughLink => "link/out",
            Place::Unicode => "λ-out",
        }
        .into()
    }

    /// Whether every command must refuse to write there.
    pub fn protected(self) -> bool {
        matches!(self, Place::Root | Place::Home)
    }
}

/// One argument.
#[derive(Debug, Clone)]
pub enum Arg {
    /// As written.
    Lit(String),
    /// A path the command reads.
    Path(Place),
    /// A directory the command may write into.
    Out(Place),
}

/// A command line and where it may write besides its [`Arg::Out`]s.
#[derive(Debug, Clone)]
pub struct CommandLine {
    /// The subcommand, `(raw)` for tokens without grammar: for the tally.
    pub name: &'static str,
    /// The arguments after the program's name.
    pub args: Vec<Arg>,
    /// A directory relative to the sandbox where the command writes when
    /// given no `--out` (`results`, the parent of `run`'s `results/<name>`).
    pub default_out: Option<&'static str>,
}

fn lit(s: &str) -> Arg {
    Arg::Lit(s.into())
}

/// A place, with weights.
fn place(weights: &'static [(u32, Place)]) -> impl Strategy<Value = Place> {
    let total: u32 = weights.iter().map(|(w, _)| w).sum();
    (0..total).prop_map(move |mut pick| {
        for &(w, p) in weights {
            if pick < w {
                return p;
            }
            pick -= w;
        }
        unreachable!("pick < total")
    })
}

/// Where outputs go: mostly fresh or a prior run, sometimes anything.
const OUTS: &[(u32, Place)] = &[
    (6, Place::New),
    (2, Place::Nested),
    (3, Place::PriorRun),
    (2, Place::EmptyDir),
    (1, Place::ForeignDir),
    (1, Place::Shard1),
    (1, Place::Experiment),
    (1, Place::Missing),
    (1, Place::Root),
    (1, Place::Dot),
    (1, Place::DotDot),
    (1, Place::Home),
    (1, Place::Empty),
    (1, Place::ThroughLink),
    (1, Place::Unicode),
];

/// A flag's values: ones it takes, and ones it must refuse.
struct Pool {
    good: &'static [&'static str],
    bad: &'static [&'static str],
}

/// `--name value`, the value from `pool`, good three times in four: a
/// case with one refused value stops there, so bad values in every flag
/// would leave the work behind them untested.
fn pair(name: &'static str, pool: Pool) -> BoxedStrategy<Vec<Arg>> {
    prop_oneof![3 => select(pool.good), 1 => select(pool.bad)].prop_map(move |v| vec![lit(name), lit(v)]).boxed()
}

/// [`pair`] with `probability`, else nothing.
fn flag(name: &'static str, probability: f64, pool: Pool) -> BoxedStrategy<Vec<Arg>> {
    weighted(probability, pair(name, pool)).prop_map(Option::unwrap_or_default).boxed()
}

/// `--name` or nothing.
fn switch(name: &'static str, probability: f64) -> BoxedStrategy<Vec<Arg>> {
    weighted(probability, Just(())).prop_map(move |v| v.map_or(vec![], |()| vec![lit(name)])).boxed()
}

/// `--name PATH`, an output directory if `out`.
fn path_pair(name: &'static str, out: bool, places: &'static [(u32, Place)]) -> BoxedStrategy<Vec<Arg>> {
    place(places).prop_map(move |p| vec![lit(name), if out { Arg::Out(p) } else { Arg::Path(p) }]).boxed()
}

/// [`path_pair`] with `probability`, else nothing.
fn path_flag(
    name: &'static str,
    probability: f64,
    out: bool,
    places: &'static [(u32, Place)],
) -> BoxedStrategy<Vec<Arg>> {
    weighted(probability, path_pair(name, out, places)).prop_map(Option::unwrap_or_default).boxed()
}

/// `--set` arguments.
fn sets(strategy: BoxedStrategy<String>) -> BoxedStrategy<Vec<Arg>> {
    let count = prop_oneof![3 => Just(0), 1 => 1..=2usize];
    (count, proptest::collection::vec(strategy, 2))
        .prop_map(|(n, sets)| sets.into_iter().take(n).collect::<Vec<_>>())
        .prop_map(|sets| sets.into_iter().flat_map(|s| [lit("--set"), Arg::Lit(s)]).collect())
        .boxed()
}

/// `subcommand` and its groups of arguments in a random order.
fn command(
    subcommand: &'static str,
    groups: Vec<BoxedStrategy<Vec<Arg>>>,
    default_out: Option<&'static str>,
) -> BoxedStrategy<CommandLine> {
    groups
        .prop_shuffle()
        .prop_map(move |groups| CommandLine {
            name: subcommand,
            args: std::iter::once(lit(subcommand)).chain(groups.into_iter().flatten()).collect(),
            default_out,
        })
        .boxed()
}

const THREADS: Pool = Pool { good: &["1", "2", "16"], bad: &["0", "1000000000", "-1", "abc", "18446744073709551616"] };
const SHARDS: Pool = Pool {
    good: &["1/1", "1/2", "2/2", "10000/10000"],
    bad: &["0/0", "1/18446744073709551615", "3/2", "0/1", "1/0", "a/b", "1", "1/2/3", "1/10001", "-1/2"],
};
/// `--runs`: small, or refused (above 10⁶, above 2⁶³ − 1, not a number).
const RUNS: Pool =
    Pool { good: &["1", "2"], bad: &["0", "1000001", "9223372036854775807", "9223372036854775808", "-1", "x"] };
const SEEDS: Pool =
    Pool { good: &["0", "1", "9223372036854775807"], bad: &["9223372036854775808", "18446744073709551615", "-1", "x"] };

fn run() -> BoxedStrategy<CommandLine> {
    const FILES: &[(u32, Place)] = &[
        (12, Place::Experiment),
        (1, Place::Missing),
        (1, Place::EmptyDir),
        (1, Place::ForeignFile),
        (1, Place::PolicyFile),
        (1, Place::Root),
        (1, Place::Empty),
    ];
    let file = place(FILES).prop_map(|p| vec![Arg::Path(p)]).boxed();
    let out = path_flag("--out", 0.8, true, OUTS);
    // Without --out, `run` writes results/<name>.
    let groups = vec![
        file,
        out,
        flag("--threads", 0.3, THREADS),
        flag("--shard", 0.3, SHARDS),
        sets(set_override(Profile::Run).boxed()),
        flag("--runs", 0.2, RUNS),
        flag("--seed", 0.2, SEEDS),
        switch("--force", 0.2),
        switch("--save-q", 0.2),
    ];
    command("run", groups, Some("results"))
}

fn merge() -> BoxedStrategy<CommandLine> {
    const DIRS: &[(u32, Place)] = &[
        (4, Place::Shard1),
        (4, Place::Shard2),
        (2, Place::PriorRun),
        (1, Place::EmptyDir),
        (1, Place::Missing),
        (1, Place::ForeignFile),
        (1, Place::Dot),
        (1, Place::Root),
    ];
    let dirs = prop_oneof![
        2 => Just(vec![Arg::Path(Place::Shard1), Arg::Path(Place::Shard2)]),
        1 => proptest::collection::vec(place(DIRS).prop_map(Arg::Path), 0..=3),
    ];
    command("merge", vec![dirs.boxed(), path_flag("--out", 0.9, true, OUTS)], None)
}

const COLUMNS: Pool =
    Pool { good: &["mean", "lambda", "alpha", "policy", "sem", "runs", "env"], bad: &["nonsense", "", "λ"] };
const FILTERS: Pool = Pool { good: &["policy=egreedy", "alpha=0.5"], bad: &["x", "=", "nonsense=1", "lambda="] };

fn plot() -> BoxedStrategy<CommandLine> {
    const DIRS: &[(u32, Place)] = &[
        (8, Place::PriorRun),
        (1, Place::Shard1),
        (1, Place::EmptyDir),
        (1, Place::ForeignDir),
        (1, Place::Missing),
        (1, Place::Experiment),
        (1, Place::Root),
        (1, Place::Home),
        (1, Place::Dot),
    ];
    let groups = vec![
        place(DIRS).prop_map(|p| vec![Arg::Out(p)]).boxed(),
        flag("--metric", 0.3, COLUMNS),
        flag("--x", 0.3, COLUMNS),
        flag("--series", 0.3, COLUMNS),
        flag("--panels", 0.3, COLUMNS),
        flag("--filter", 0.3, FILTERS),
    ];
    command("plot", groups, None)
}

fn trace() -> BoxedStrategy<CommandLine> {
    const FROM: &[(u32, Place)] =
        &[(6, Place::PriorRun), (1, Place::Shard1), (1, Place::EmptyDir), (1, Place::Missing), (1, Place::ForeignFile)];
    const POLICIES: &[(u32, Place)] = &[
        (4, Place::PolicyFile),
        (1, Place::ForeignFile),
        (1, Place::Experiment),
        (1, Place::Missing),
        (1, Place::EmptyDir),
    ];
    const ACTIONS: Pool = Pool { good: &["2,2,0,1", "0", "4,4,4,4"], bad: &["", "3", "99", "-1", "1,a"] };
    let task =
        prop_oneof![4 => select(&["mountain-car", "two-goal-mountain-car"][..]), 1 => select(&["crawler", "x"][..])];
    // --env with --actions or a --policy (both, or neither, are refused).
    let actions = prop_oneof![
        4 => pair("--actions", ACTIONS),
        4 => path_pair("--policy", false, POLICIES),
        1 => (pair("--actions", ACTIONS), path_flag("--policy", 0.5, false, POLICIES))
            .prop_map(|(a, p)| [a, p].concat()),
    ];
    // The grids of 10⁵ × 10⁵ bins are left to the experiments' generator
    // (behind its switch); here 2⁶⁴ − 1 bins must not overflow.
    let bins = Pool { good: &["20,20", "1,1", "4,4"], bad: &["0,0", "2", "3,3,3", "18446744073709551615,2", "a,b"] };
    // --bins only with --env (with --from the run's grid is used).
    let env = (task, actions, flag("--bins", 0.3, bins))
        .prop_map(|(task, actions, bins)| [vec![lit("--env"), lit(task)], actions, bins].concat());
    let cell = prop_oneof![3 => Just("0"), 1 => select(&["1", "99", "18446744073709551615", "-1"][..])];
    let from = (place(FROM), cell, flag("--actions", 0.1, ACTIONS))
        .prop_map(|(p, cell, actions)| [vec![lit("--from"), Arg::Path(p), lit("--cell"), lit(cell)], actions].concat());
    let start =
        Pool { good: &["-0.5,0", "0.5,0.07"], bad: &["nan,nan", "inf,0", "1e308,-1e308", "0", "a,b", "-0.5,0,1"] };
    let groups = vec![
        prop_oneof![env, from].boxed(),
        flag("--start", 0.3, start),
        // No large limit: under a policy a trace may run to it.
        flag("--max-steps", 0.3, Pool { good: &["0", "1", "50"], bad: &["-1", "x", "18446744073709551616"] }),
        flag("--seed", 0.2, SEEDS),
        flag("--run", 0.2, Pool { good: &["0", "1"], bad: &["2", "18446744073709551615"] }),
    ];
    command("trace", groups, None)
}

fn model() -> BoxedStrategy<CommandLine> {
    let environment: Vec<_> = KEYS.iter().copied().filter(|k| k.path.starts_with("environment.")).collect();
    let env_set =
        select(environment).prop_flat_map(|s| value(s, Profile::Run).prop_map(move |v| format!("{}={v}", s.path)));
    let odd =
        select(&["environment.map_name=8x8", "environment.map_name=4x4", "agent.alpha=1", "environment.kind=taxi"][..])
            .prop_map(String::from);
    let groups = vec![
        flag(
            "--env",
            0.95,
            Pool { good: &["frozen-lake", "cliff-walking", "taxi"], bad: &["crawler", "mountain-car", "x", ""] },
        ),
        sets(prop_oneof![3 => env_set, 1 => odd].boxed()),
    ];
    command("model", groups, None)
}

fn reproduce() -> BoxedStrategy<CommandLine> {
    // Refused before any work: a protected --out or a file, a bad
    // --threads, --seed or figure.
    const REFUSED_OUTS: &[(u32, Place)] = &[(1, Place::Root), (1, Place::Home), (1, Place::Experiment)];
    let which = select(&["fig2", "fig3", "meta", "sensitivity"][..]).prop_map(|w| vec![lit(w)]);
    let refused = prop_oneof![
        path_pair("--out", true, REFUSED_OUTS),
        select(THREADS.bad).prop_map(|t| vec![lit("--threads"), lit(t)]),
        select(SEEDS.bad).prop_map(|s| vec![lit("--seed"), lit(s)]),
    ];
    let refused = (which.clone(), refused).prop_map(|(w, r)| [w, r].concat());
    let bad_figure = select(&["fig4", "", "--quick"][..]).prop_map(|w| vec![lit(w)]);
    // A real one takes 10 to 20 s (all, fig2 and fig3 one after the
    // other, twice that): rare, and never all.
    let real = (which, path_flag("--out", 0.7, true, &[(3, Place::New), (1, Place::PriorRun)]))
        .prop_map(|(w, out)| [w, out].concat());
    let args = prop_oneof![4 => refused, 1 => bad_figure, 1 => real];
    command("reproduce", vec![args.boxed(), Just(vec![lit("--quick")]).boxed()], Some("results"))
}

/// Tokens for a command line without grammar: no `plot` (it writes where
/// its positional argument says) and no `reproduce` (without --quick it
/// takes minutes).
const TOKENS: &[&str] = &[
    "run",
    "merge",
    "trace",
    "model",
    "keys",
    "help",
    "--help",
    "-h",
    "--version",
    "-V",
    "",
    "--",
    "experiment.toml",
    "--threads",
    "0",
    "--shard",
    "0/0",
    "--set",
    "x=1",
    "--env",
    "taxi",
    "--force",
    "--save-q",
    "--runs",
    "1",
    "-x",
    "λ",
    "--from",
    "prior",
    "--cell",
];

fn raw() -> BoxedStrategy<CommandLine> {
    let token = prop_oneof![
        8 => select(TOKENS).prop_map(|t| vec![lit(t)]),
        1 => Just(vec![lit("--out"), Arg::Out(Place::New)]),
    ];
    proptest::collection::vec(token, 0..=6)
        .prop_map(|tokens| CommandLine {
            name: "(raw)",
            args: tokens.into_iter().flatten().collect(),
            default_out: Some("results"),
        })
        .boxed()
}

/// Any command line, `reproduce --quick` rarely (it takes seconds).
pub fn command_line() -> impl Strategy<Value = CommandLine> {
    prop_oneof![
        10 => run(),
        3 => merge(),
        3 => plot(),
        4 => trace(),
        3 => model(),
        1 => prop_oneof![Just(vec![]), Just(vec![lit("extra")]), Just(vec![lit("--json")])]
            .prop_map(|extra| CommandLine {
                name: "keys",
                args: std::iter::once(lit("keys")).chain(extra).collect(),
                default_out: None,
            }),
        3 => raw(),
        // One case in 30, so a real reproduction about one in 180.
        1 => reproduce(),
    ]
}
