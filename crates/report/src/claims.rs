//! The paper's claims (MODEL.md §6), each turned into a test stated in advance
//! and checked against a results table.
//!
//! A claim gets one of three verdicts: it **agrees** when the numbers show
//! the claimed effect beyond chance, **disagrees** when they show the
//! opposite (or a stated criterion fails), and is **not resolved** when the
//! difference is within noise at this sample size. "Beyond chance" is a
//! two-sided z-test at the 5% level on differences of means with their
//! standard errors over runs (no correction for multiple comparisons).
//!
//! ```
//! use rec_lambda_report::claims::{Point, Verdict, compare};
//! let better = Point { mean: 2.0, sem: 0.1 };
//! let worse = Point { mean: 1.0, sem: 0.1 };
//! assert_eq!(compare(better, worse).verdict(), Verdict::Agrees);
//! assert_eq!(compare(worse, better).verdict(), Verdict::Disagrees);
//! assert_eq!(compare(Point { mean: 1.05, sem: 0.1 }, worse).verdict(), Verdict::NotResolved);
//! ```

use std::collections::HashMap;
use std::fmt;

use rec_lambda::experiment::PolicyKind;
use rec_lambda_sweep::schema::{MEAN, Notation, sem_column};

use crate::results::{ResultsError, ResultsTable};

/// Two-sided 5% critical value of the normal distribution.
pub const Z_CRITICAL: f64 = 1.959_963_984_540_054;

/// A claim's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The numbers show the claimed effect beyond chance.
    Agrees,
    /// The numbers show the opposite, beyond chance.
    Disagrees,
    /// Within noise at this sample size.
    NotResolved,
}

impl Verdict {
    /// All parts must agree for the whole to agree; any disagreement makes
    /// it disagree; otherwise it is not resolved.
    pub fn all(verdicts: impl IntoIterator<Item = Verdict>) -> Verdict {
        let mut result = Verdict::Agrees;
        for v in verdicts {
            match v {
                Verdict::Disagrees => return Verdict::Disagrees,
                Verdict::NotResolved => result = Verdict::NotResolved,
                Verdict::Agrees => {}
            }
        }
        result
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Verdict::Agrees => "agrees",
            Verdict::Disagrees => "disagrees",
            Verdict::NotResolved => "not resolved at this sample size",
        })
    }
}

/// A mean over runs with its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// The mean.
    pub mean: f64,
    /// Its standard error.
    pub sem: f64,
}

impl Point {
    /// The average of several points (their errors combined as independent).
    pub fn average(points: &[Point]) -> Point {
        let n = points.len() as f64;
        let mean = points.iter().map(|p| p.mean).sum::<f64>() / n;
        let sem = points.iter().map(|p| p.sem * p.sem).sum::<f64>().sqrt() / n;
        Point { mean, sem }
    }
}

impl fmt::Display for Point {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ± {}", significant(self.mean), significant(self.sem))
    }
}

/// `x` to three significant digits, for evidence text.
fn significant(x: f64) -> String {
    rec_lambda_sweep::schema::significant(x, Notation::Fixed)
}

/// The difference `a − b` of two independent means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Difference {
    /// `a − b`.
    pub delta: f64,
    /// Its standard error.
    pub sem: f64,
}

/// `a − b`, for testing whether `a` is larger.
pub fn compare(a: Point, b: Point) -> Difference {
    Difference { delta: a.mean - b.mean, sem: (a.sem * a.sem + b.sem * b.sem).sqrt() }
}

impl Difference {
    /// z-score of the difference.
    pub fn z(&self) -> f64 {
        self.delta / self.sem
    }

    /// Agrees if `a` is larger beyond chance, disagrees if smaller.
    pub fn verdict(&self) -> Verdict {
        let z = self.z();
        if z > Z_CRITICAL {
            Verdict::Agrees
        } else if z < -Z_CRITICAL {
            Verdict::Disagrees
        } else {
            Verdict::NotResolved
        }
    }
}

/// Spearman's rank correlation of `ys` with their order (ties get average ranks).
pub fn spearman(ys: &[f64]) -> f64 {
    let ranks = |values: &[f64]| -> Vec<f64> {
        let mut order: Vec<usize> = (0..values.len()).collect();
        order.sort_by(|&i, &j| values[i].total_cmp(&values[j]));
        let mut ranks = vec![0.0; values.len()];
        let mut i = 0;
        while i < order.len() {
            let mut j = i;
            while j + 1 < order.len() && values[order[j + 1]] == values[order[i]] {
                j += 1;
            }
            for &k in &order[i..=j] {
                ranks[k] = (i + j) as f64 / 2.0;
            }
            i = j + 1;
        }
        ranks
    };
    let xs: Vec<f64> = (0..ys.len()).map(|i| i as f64).collect();
    let (rx, ry) = (ranks(&xs), ranks(ys));
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (mx, my) = (mean(&rx), mean(&ry));
    let cov: f64 = rx.iter().zip(&ry).map(|(a, b)| (a - mx) * (b - my)).sum();
    let var = |v: &[f64], m: f64| v.iter().map(|a| (a - m) * (a - m)).sum::<f64>();
    cov / (var(&rx, mx) * var(&ry, my)).sqrt()
}

/// One metric of a summary, by policy and α, each a curve over λ.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// `(policy, alpha) ↦ [(λ, point)]`, λ ascending.
    pub curves: HashMap<(PolicyKind, String), Vec<(f64, Point)>>,
    /// Policies in first-appearance order.
    pub policies: Vec<PolicyKind>,
}

impl Sweep {
    /// Reads `metric` (and its standard error, [`sem_column`]) from a summary.
    ///
    /// # Errors
    ///
    /// The summary lacks the `policy`, `alpha` or `lambda` column, `metric`
    /// or its standard-error column; a cell of those that should be a number
    /// is not; a `policy` cell names no policy ([`ResultsError::UnknownPolicy`]).
    pub fn from_summary(table: &ResultsTable, metric: &str) -> Result<Self, ResultsError> {
        let sem_column = sem_column(metric);
        let mut curves: HashMap<(PolicyKind, String), Vec<(f64, Point)>> = HashMap::new();
        for row in 0..table.len() {
            let key = (table.policy(row)?, table.text(row, "alpha")?.to_string());
            let point = Point { mean: table.number(row, metric)?, sem: table.number(row, &sem_column)? };
            curves.entry(key).or_default().push((table.number(row, "lambda")?, point));
        }
        for curve in curves.values_mut() {
            curve.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        Ok(Self { curves, policies: table.policies()? })
    }

    /// The curve of `policy` at `alpha`.
    pub fn curve(&self, policy: PolicyKind, alpha: &str) -> Option<&[(f64, Point)]> {
        self.curves.get(&(policy, alpha.to_string())).map(Vec::as_slice)
    }

    /// The point at λ = `lambda`.
    pub fn at(&self, policy: PolicyKind, alpha: &str, lambda: f64) -> Option<Point> {
        self.curve(policy, alpha)?.iter().find(|(l, _)| *l == lambda).map(|&(_, p)| p)
    }

    /// The λ-averaged point of a curve.
    pub fn average(&self, policy: PolicyKind, alpha: &str) -> Option<Point> {
        let points: Vec<Point> = self.curve(policy, alpha)?.iter().map(|&(_, p)| p).collect();
        Some(Point::average(&points))
    }
}

/// One checked claim.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// Short id, e.g. `fig2-alpha-0.1-lambda`.
    pub id: &'static str,
    /// The paper's claim, in MODEL.md §6's words.
    pub statement: &'static str,
    /// The test it was turned into.
    pub criterion: &'static str,
    /// The numbers behind the verdict.
    pub evidence: Vec<String>,
    /// The verdict.
    pub verdict: Verdict,
}

fn missing(id: &'static str, statement: &'static str, criterion: &'static str, what: &str) -> Claim {
    Claim { id, statement, criterion, evidence: vec![format!("no data: {what}")], verdict: Verdict::NotResolved }
}

/// "The higher λ, the better" for one curve: λ_max beats λ_min beyond chance
/// and the curve rises overall (Spearman ρ ≥ 0.7); the opposite beyond chance,
/// or ρ ≤ 0, disagrees.
fn rises(curve: &[(f64, Point)]) -> (Verdict, String) {
    let (first, last) = (curve[0], curve[curve.len() - 1]);
    let diff = compare(last.1, first.1);
    let rho = spearman(&curve.iter().map(|(_, p)| p.mean).collect::<Vec<_>>());
    let verdict = match diff.verdict() {
        Verdict::Disagrees => Verdict::Disagrees,
        Verdict::Agrees | Verdict::NotResolved if rho <= 0.0 => Verdict::Disagrees,
        Verdict::Agrees if rho >= 0.7 => Verdict::Agrees,
        Verdict::Agrees | Verdict::NotResolved => Verdict::NotResolved,
    };
    let peak = curve.iter().max_by(|a, b| a.1.mean.total_cmp(&b.1.mean)).expect("a curve has points");
    let text = format!(
        "λ = {} {} vs λ = {} {} (z = {:.1}), Spearman ρ over λ = {:.2}, highest at λ = {} ({})",
        last.0,
        last.1,
        first.0,
        first.1,
        diff.z(),
        rho,
        peak.0,
        peak.1
    );
    (verdict, text)
}

/// The claims about Figure 2 (the robot) from a REC-local summary.
///
/// # Errors
///
/// As [`Sweep::from_summary`] for `mean`.
pub fn figure2(summary: &ResultsTable) -> Result<Vec<Claim>, ResultsError> {
    let sweep = Sweep::from_summary(summary, MEAN)?;
    let (low, high) = ("0.1", "1");
    let mut claims = Vec::new();

    let (id, statement, criterion) = (
        "fig2-low-alpha-lambda",
        "Robot, α = 0.1: the higher λ, the better, for every policy.",
        "For every policy at α = 0.1: the largest λ beats the smallest beyond chance and the mean rises with λ (Spearman ρ ≥ 0.7).",
    );
    claims.push(per_policy(&sweep, id, statement, criterion, |p| sweep.curve(p, low).map(rises)));

    let (id, statement, criterion) = (
        "fig2-high-alpha-better",
        "Robot, α = 1.0: better than α = 0.1 overall.",
        "For every policy: the λ-averaged mean at α = 1 exceeds that at α = 0.1 beyond chance.",
    );
    claims.push(per_policy(&sweep, id, statement, criterion, |p| {
        let (a, b) = (sweep.average(p, high)?, sweep.average(p, low)?);
        let d = compare(a, b);
        Some((d.verdict(), format!("α = 1: {a} vs α = 0.1: {b} (z = {:.1})", d.z())))
    }));

    let (id, statement, criterion) = (
        "fig2-high-alpha-lambda-matters-little",
        "Robot, α = 1.0: λ matters little.",
        "For every policy: the spread of the mean over λ (max − min) at α = 1 is below half its spread at α = 0.1 (agrees); at least as large for some policy (disagrees); otherwise not resolved.",
    );
    claims.push(per_policy(&sweep, id, statement, criterion, |p| {
        let spread = |alpha: &str| -> Option<f64> {
            let means: Vec<f64> = sweep.curve(p, alpha)?.iter().map(|(_, q)| q.mean).collect();
            Some(spread(&means))
        };
        let (at_high, at_low) = (spread(high)?, spread(low)?);
        let verdict = if at_high < at_low / 2.0 {
            Verdict::Agrees
        } else if at_high >= at_low {
            Verdict::Disagrees
        } else {
            Verdict::NotResolved
        };
        Some((
            verdict,
            format!("spread over λ: {} at α = 1 vs {} at α = 0.1", significant(at_high), significant(at_low)),
        ))
    }));

    let (id, statement, criterion) = (
        "fig2-vdbe-best",
        "Robot, α = 1.0: VDBE-Softmax is a bit better than the others.",
        "At α = 1, VDBE-Softmax's λ-averaged mean exceeds each other policy's beyond chance.",
    );
    let vdbe_softmax = PolicyKind::VdbeSoftmax;
    let others: Vec<PolicyKind> = sweep.policies.iter().copied().filter(|&p| p != vdbe_softmax).collect();
    match sweep.average(vdbe_softmax, high) {
        Some(vdbe) if !others.is_empty() => {
            let mut evidence = vec![format!("{}: {vdbe}", vdbe_softmax.name())];
            let mut verdicts = Vec::new();
            for &other in &others {
                if let Some(point) = sweep.average(other, high) {
                    let d = compare(vdbe, point);
                    verdicts.push(d.verdict());
                    evidence.push(format!("vs {}: {point} (z = {:.1})", other.name(), d.z()));
                }
            }
            claims.push(Claim { id, statement, criterion, evidence, verdict: Verdict::all(verdicts) });
        }
        _ => {
            let what = format!("{} and another policy at α = 1", vdbe_softmax.name());
            claims.push(missing(id, statement, criterion, &what));
        }
    }
    Ok(claims)
}

/// The claim "REC-local is robust" from the REC summary and one fixed-control
/// summary per policy (each with a `value` column).
///
/// # Errors
///
/// As [`Sweep::from_summary`] for `mean` on `rec`; a fixed summary lacks the
/// `policy`, `alpha`, `lambda`, `value` or `mean` column, has a `mean` that
/// is not a number or a `policy` that names no policy.
///
/// # Panics
///
/// If a fixed summary has no rows.
pub fn robustness(rec: &ResultsTable, fixed: &[ResultsTable]) -> Result<Claim, ResultsError> {
    let (id, statement, criterion) = (
        "fig2-rec-robust",
        "REC-local is robust: results depend little on which policy it adapts.",
        "At each α, over the λ values both sweeps share: the spread of REC-local's λ-averaged mean across policies is smaller than the spread across fixed parameter values of every single policy.",
    );
    if fixed.is_empty() {
        return Ok(missing(id, statement, criterion, "the fixed-parameter sweeps"));
    }
    let rec_sweep = Sweep::from_summary(rec, MEAN)?;
    let mut verdicts = Vec::new();
    let mut evidence = Vec::new();
    for alpha in rec.distinct("alpha")? {
        let lambdas: Vec<String> = fixed[0].distinct("lambda")?;
        let shared = |table: &ResultsTable, policy: PolicyKind, value: Option<&str>| -> Result<f64, ResultsError> {
            let mut rows = table.filter("policy", policy.name())?.filter("alpha", &alpha)?;
            if let Some(v) = value {
                rows = rows.filter("value", v)?;
            }
            let mut sum = 0.0;
            let mut n = 0.0;
            for l in &lambdas {
                let at = rows.filter("lambda", l)?;
                if !at.is_empty() {
                    sum += at.number(0, MEAN)?;
                    n += 1.0;
                }
            }
            Ok(sum / n)
        };
        let rec_means: Vec<f64> = rec_sweep.policies.iter().map(|&p| shared(rec, p, None)).collect::<Result<_, _>>()?;
        let rec_spread = spread(&rec_means);
        let mut fixed_spreads = Vec::new();
        for table in fixed {
            let policy = table.policy(0)?;
            let means: Vec<f64> =
                table.distinct("value")?.iter().map(|v| shared(table, policy, Some(v))).collect::<Result<_, _>>()?;
            fixed_spreads.push((policy, spread(&means)));
        }
        let smallest = fixed_spreads.iter().map(|(_, s)| *s).fold(f64::INFINITY, f64::min);
        verdicts.push(if rec_spread < smallest { Verdict::Agrees } else { Verdict::Disagrees });
        let fixed_text: Vec<String> =
            fixed_spreads.iter().map(|(p, s)| format!("{} {}", p.name(), significant(*s))).collect();
        evidence.push(format!(
            "α = {alpha}: REC spread across policies {} vs fixed-value spread {}",
            significant(rec_spread),
            fixed_text.join(", ")
        ));
    }
    Ok(Claim { id, statement, criterion, evidence, verdict: Verdict::all(verdicts) })
}

fn spread(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::NEG_INFINITY, f64::max) - values.iter().copied().fold(f64::INFINITY, f64::min)
}

/// The claims about Figure 3 (two-goal mountain car) from a REC-global summary.
///
/// # Errors
///
/// As [`Sweep::from_summary`] for `mean` and `left_goal_rate`.
pub fn figure3(summary: &ResultsTable) -> Result<Vec<Claim>, ResultsError> {
    let returns = Sweep::from_summary(summary, MEAN)?;
    let left = Sweep::from_summary(summary, "left_goal_rate")?;
    let alpha = summary.distinct("alpha")?.into_iter().next().unwrap_or_default();
    let mut claims = Vec::new();

    let (id, statement, criterion) = (
        "fig3-lambda-left-goal",
        "Mountain car: the higher λ, the more greedy the behaviour and the more episodes end at the left goal.",
        "For every policy: the left-goal rate at the largest λ beats the smallest beyond chance and rises with λ (Spearman ρ ≥ 0.7). (Greediness itself is not measured.)",
    );
    claims.push(per_policy(&left, id, statement, criterion, |p| left.curve(p, &alpha).map(rises)));

    let (id, statement, criterion) = (
        "fig3-mbe-traces-hurt",
        "Mountain car: for MBE traces hurt.",
        "MBE's mean return at λ = 0 exceeds its average over all λ > 0 beyond chance.",
    );
    let mbe = returns.curve(PolicyKind::Mbe, &alpha).filter(|c| c.len() > 1 && c[0].0 == 0.0);
    let without = mbe.map(|c| ("λ = 0".to_string(), c[0].1));
    let with = mbe
        .map(|c| ("λ > 0 averaged".to_string(), Point::average(&c[1..].iter().map(|&(_, p)| p).collect::<Vec<_>>())));
    claims.push(exceeds(id, statement, criterion, without, with));

    let vdbe = |lambda: f64| returns.at(PolicyKind::VdbeSoftmax, &alpha, lambda).map(|p| (format!("λ = {lambda}"), p));
    let (id, statement, criterion) = (
        "fig3-vdbe-middle-lambda",
        "Mountain car: VDBE-Softmax improves for 0.3 < λ < 0.5.",
        "VDBE-Softmax's mean return at λ = 0.4 exceeds its return at λ = 0 beyond chance.",
    );
    claims.push(exceeds(id, statement, criterion, vdbe(0.4), vdbe(0.0)));

    let (id, statement, criterion) = (
        "fig3-vdbe-degrades",
        "Mountain car: VDBE-Softmax degrades as λ → 1.",
        "VDBE-Softmax's mean return at λ = 1 is below its return at λ = 0.4 beyond chance.",
    );
    claims.push(exceeds(id, statement, criterion, vdbe(0.4), vdbe(1.0)));
    Ok(claims)
}

/// A claim that the labelled point `high` exceeds `low` beyond chance.
fn exceeds(
    id: &'static str,
    statement: &'static str,
    criterion: &'static str,
    high: Option<(String, Point)>,
    low: Option<(String, Point)>,
) -> Claim {
    match (high, low) {
        (Some((high_label, high)), Some((low_label, low))) => {
            let d = compare(high, low);
            let evidence = vec![format!("{high_label}: {high} vs {low_label}: {low} (z = {:.1})", d.z())];
            Claim { id, statement, criterion, evidence, verdict: d.verdict() }
        }
        _ => missing(id, statement, criterion, "the λ values the test compares"),
    }
}

/// A claim that must hold for every policy: `check(policy)` gives each
/// policy's verdict and evidence (`None`: no data for it).
fn per_policy(
    sweep: &Sweep,
    id: &'static str,
    statement: &'static str,
    criterion: &'static str,
    check: impl Fn(PolicyKind) -> Option<(Verdict, String)>,
) -> Claim {
    let mut verdicts = Vec::new();
    let mut evidence = Vec::new();
    for &policy in &sweep.policies {
        let name = policy.name();
        match check(policy) {
            Some((verdict, text)) => {
                verdicts.push(verdict);
                evidence.push(format!("{name}: {text} → {verdict}"));
            }
            None => {
                verdicts.push(Verdict::NotResolved);
                evidence.push(format!("{name}: no data"));
            }
        }
    }
    if verdicts.is_empty() {
        return missing(id, statement, criterion, "no policies");
    }
    Claim { id, statement, criterion, evidence, verdict: Verdict::all(verdicts) }
}
