//! Where a sensitivity run's files are, the random reference's overrides,
//! and what the run did (`plan.json`).

use std::path::PathBuf;

use rec_lambda::experiment::PolicyKind;

use super::variants::{BASELINE, Profile, Variant};
use crate::paper::Paper;

/// Where a sensitivity run's files are, under its root directory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Layout {
    /// The sensitivity directory (`<OUT>/sensitivity`).
    pub root: PathBuf,
}

impl Layout {
    /// The layout under `root`.
    pub fn new(root: impl Into<PathBuf>) -> Self {
        Self { root: root.into() }
    }

    /// A variant's directory for `paper`.
    pub fn variant_dir(&self, paper: Paper, variant: &Variant) -> PathBuf {
        self.root.join(paper.name()).join(&variant.name)
    }

    /// The REC experiment's results.
    pub fn rec_dir(&self, paper: Paper, variant: &Variant) -> PathBuf {
        self.variant_dir(paper, variant).join("rec")
    }

    /// The directory holding the fixed sweeps and the random reference a
    /// variant uses: its own, or the baseline's when it
    /// [shares](Variant::shares_fixed) them.
    pub fn fixed_base(&self, paper: Paper, variant: &Variant) -> PathBuf {
        if variant.shares_fixed(paper) {
            self.root.join(paper.name()).join(BASELINE)
        } else {
            self.variant_dir(paper, variant)
        }
    }

    /// The fixed sweeps a variant uses, one per policy.
    pub fn fixed_dirs(&self, paper: Paper, variant: &Variant) -> Vec<(PolicyKind, PathBuf)> {
        let base = self.fixed_base(paper, variant);
        PolicyKind::ALL.into_iter().map(|p| (p, base.join(format!("fixed-{}", p.name())))).collect()
    }

    /// The uniformly random policy's results a variant uses.
    pub fn random_dir(&self, paper: Paper, variant: &Variant) -> PathBuf {
        self.fixed_base(paper, variant).join("random")
    }

    /// The robot's replayed steps ([`Diagnosis`](super::Diagnosis) list, JSON).
    pub fn diagnosis_file(&self) -> PathBuf {
        self.root.join(Paper::Figure2.name()).join(BASELINE).join("diagnosis.json")
    }
}

/// The overrides that make `paper`'s experiment a uniformly random policy:
/// ε-Greedy with a fixed ε = 1 at λ = 0 (α and λ then change nothing the
/// policy does), one α.
pub fn random_overrides(paper: Paper) -> Vec<String> {
    let alpha = match paper {
        Paper::Figure2 => "0.1",
        Paper::Figure3 => "0.5",
    };
    ["exploration.policy=egreedy", "exploration.control=fixed", "exploration.value=1", "agent.lambda=0"]
        .into_iter()
        .map(str::to_string)
        .chain([format!("agent.alpha={alpha}")])
        .collect()
}

/// What a sensitivity run did: the report's provenance, kept in `plan.json`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Plan {
    /// The profile.
    pub profile: Profile,
    /// The command that made the directory.
    pub command: String,
    /// The variants run, the baseline first.
    pub variants: Vec<Variant>,
    /// Worker threads.
    pub threads: usize,
    /// Wall time of this invocation, in seconds.
    pub wall_seconds: f64,
    /// Invocations of the same profile that have written into the
    /// directory, this one included (an interrupted run resumes).
    pub invocations: u32,
    /// Their summed wall time, in seconds: for a run that was never
    /// interrupted, the first invocation's is what computing every result
    /// took.
    pub total_wall_seconds: f64,
    /// Variants whose results were all read back from an earlier invocation.
    pub resumed: Vec<String>,
}
