//! The schema: every setting an experiment file may contain, read from the
//! declarations of the concepts (the core's [`experiment`](rec_lambda::experiment)
//! module) plus the experiment's own (`name`, `run.runs`, `run.seed`).

use rec_lambda::experiment::{ENVIRONMENT_KIND, HORIZON_SETTINGS, META_SECTION, Registry, cell_settings};
use rec_lambda::settings::{Setting, SettingType};

/// `run.seed` when the file gives none.
pub const DEFAULT_SEED: u64 = 1;

/// `name`.
pub const NAME: Setting = Setting {
    path: "name",
    ty: SettingType::Text,
    sweepable: false,
    default: "required",
    doc: "Experiment name: letters, digits, -, _ and . (not first); the default output directory is results/<name>/.",
    read_by: "",
};

/// `run.runs`.
pub const RUNS: Setting = Setting {
    path: "run.runs",
    ty: SettingType::Count,
    sweepable: false,
    default: "required",
    doc: "Independent runs per cell; at most 10^6: the statistics of every 8 runs are kept in memory while the cell runs.",
    read_by: "",
};

/// The most runs a cell may have (`run.runs`). A cell's runs are computed
/// in chunks of [`CHUNK_RUNS`](rec_lambda::experiment::CHUNK_RUNS), and
/// every chunk's statistics are held in memory until the cell is folded
/// (and a cell split across shards stores each chunk's in its part): at a
/// kilobyte or more a chunk even for the smallest task, 10⁶ runs make
/// 125 000 chunks, over 100 MB for one cell, where 10¹² runs would take
/// terabytes before the first run. 10⁶ runs already put the standard
/// error of a mean a thousand times below the spread of one run.
pub const MAX_RUNS: u64 = 1_000_000;

/// `run.seed`.
pub const SEED: Setting = Setting {
    path: "run.seed",
    ty: SettingType::Seed,
    sweepable: false,
    default: "1",
    doc: "Experiment seed; a run's stream depends on it, the cell's settings and the run index only.",
    read_by: "",
};

/// Every setting of the built-in concepts, in sweep order (earlier keys
/// vary slower): `name`, the cells' settings, `run.runs`, `run.seed`, the
/// run's length.
pub static KEYS: std::sync::LazyLock<Vec<&'static Setting>> = std::sync::LazyLock::new(|| keys(&Registry::new()));

/// Every setting with `registry`'s tasks: theirs come after the built-in
/// tasks' settings.
pub fn keys(registry: &Registry) -> Vec<&'static Setting> {
    let cell = cell_settings();
    let environment_end = cell.iter().rposition(|s| s.path.starts_with("environment.")).map_or(0, |i| i + 1);
    let mut all = vec![&NAME];
    all.extend(&cell[..environment_end]);
    all.extend(registry.custom_settings());
    all.extend(&cell[environment_end..]);
    all.extend([&RUNS, &SEED]);
    all.extend(HORIZON_SETTINGS);
    all
}

/// The schema entry at `path`.
pub(super) fn find(keys: &[&'static Setting], path: &str) -> Option<&'static Setting> {
    keys.iter().copied().find(|k| k.path == path)
}

/// Whether `path` is a section: a prefix of some setting's path
/// (`rec.softmax` is one, of `rec.softmax.theta_max`).
pub(super) fn is_section(keys: &[&'static Setting], path: &str) -> bool {
    keys.iter().any(|k| k.path.strip_prefix(path).is_some_and(|rest| rest.starts_with('.')))
}

/// The top-level sections, in schema order.
fn sections(keys: &[&'static Setting]) -> Vec<&'static str> {
    let mut sections: Vec<&'static str> = Vec::new();
    for (section, _) in keys.iter().filter_map(|k| k.path.split_once('.')) {
        if !sections.contains(&section) {
            sections.push(section);
        }
    }
    sections
}

/// What may stand inside `section` ("" for the top level), for error messages.
pub(super) fn allowed_in(keys: &[&'static Setting], section: &str) -> String {
    let names: Vec<&str> = if section.is_empty() {
        keys.iter().filter(|k| !k.path.contains('.')).map(|k| k.path).chain(sections(keys)).collect()
    } else if is_section(keys, section) {
        let mut names: Vec<&str> = Vec::new();
        for name in keys.iter().filter_map(|k| k.path.strip_prefix(section)?.strip_prefix('.')) {
            // A subsection once (`softmax`), not each of its settings.
            let name = name.split('.').next().unwrap_or(name);
            if !names.contains(&name) {
                names.push(name);
            }
        }
        names
    } else {
        return format!("`{section}` is not a section; sections are {}", sections(keys).join(", "));
    };
    let place = if section.is_empty() { "at the top level".to_string() } else { format!("in [{section}]") };
    format!("allowed {place}: {}", names.join(", "))
}

/// The output-column name of a setting: its last path component, `env` for
/// the task, `<parameter>_<key>` for a learnable parameter's slot.
pub(super) fn column_name(path: &str) -> String {
    if path == ENVIRONMENT_KIND.path {
        "env".into()
    } else if let Some(slot) = path.strip_prefix(META_SECTION) {
        // `meta.lambda.control` ↦ `lambda_control`: the slot's settings share
        // their last component with `exploration.control` and `rec.*`.
        slot.replace('.', "_")
    } else {
        path.rsplit('.').next().unwrap_or(path).into()
    }
}

/// What a missing setting is, from the schema: `: required (Discount γ ∈ (0, 1])`.
pub(super) fn missing_hint(keys: &[&'static Setting], path: &str) -> String {
    find(keys, path).map_or_else(String::new, |k| format!(": {} ({})", k.default, k.doc.trim_end_matches('.')))
}

/// Why nothing reads `setting`.
pub(super) fn unused_reason(setting: &Setting) -> String {
    if setting.read_by.is_empty() { "no cell of this experiment reads it".into() } else { setting.read_by.into() }
}

/// The configuration reference as a Markdown table (`rec-lambda keys`):
/// every setting of the built-in tasks, policies and controls.
pub fn reference_markdown() -> String {
    reference_markdown_with(&Registry::new())
}

/// The configuration reference with the settings of `registry`'s tasks.
pub fn reference_markdown_with(registry: &Registry) -> String {
    let mut text = String::from("| key | type | sweepable | default | meaning |\n|---|---|---|---|---|\n");
    for k in keys(registry) {
        let sweep = if k.sweepable { "yes" } else { "no" };
        let ty = if *k == ENVIRONMENT_KIND {
            format!("one of {}", registry.environment_names().join(", "))
        } else {
            k.ty.describe()
        };
        text += &format!("| `{}` | {ty} | {sweep} | {} | {} |\n", k.path, k.default, k.doc);
    }
    text
}
