//! The registry: the tasks an experiment may name, the built-in ones and a
//! program's own, each with its runner monomorphised when it is registered.

use std::fmt;

use super::environments::{
    CustomEntry, CustomEnvironment, CustomSpec, ENVIRONMENT_KIND, EnvironmentDecl, EnvironmentKind, EnvironmentSpec,
};
use super::job::Job;
use super::numerical::NumericalError;
use super::record::CellStats;
use crate::settings::{Lookup, Setting, SettingError, Values};

/// Task `G`'s [`ChunkRunner`](super::job::ChunkRunner): builds it and runs
/// the chunk on it, the step loop compiled for `G`.
fn run_custom<G: CustomEnvironment>(job: &Job<'_>, values: &Values) -> Result<CellStats, NumericalError> {
    job.on_env(G::build(values).expect("the cell's settings were checked when it was built"))
}

/// Builds task `G` from a cell's settings, to check them, and returns its
/// numbers of states and actions.
fn check_custom<G: CustomEnvironment>(values: &Values) -> Result<(usize, usize), SettingError> {
    let env = G::build(values)?;
    // The metrics are named from the declaration and recorded from the
    // task's goal indices: they must agree, or columns would shift.
    if env.goal_names() != G::DECL.goal_names {
        return Err(SettingError::Conflict {
            setting: &ENVIRONMENT_KIND,
            value: format!("{:?}", G::DECL.name),
            allowed: format!(
                "a task whose goal_names() {:?} equal its declaration's goal_names {:?}",
                env.goal_names(),
                G::DECL.goal_names
            ),
        });
    }
    Ok((env.num_states(), env.num_actions()))
}

/// A task named in an experiment: built in, or registered.
#[derive(Debug, Clone, Copy)]
pub enum EnvironmentChoice {
    /// One of the built-in tasks.
    Builtin(EnvironmentKind),
    /// A user's task.
    Custom(&'static CustomEntry),
}

impl EnvironmentChoice {
    /// The task's declaration.
    pub fn decl(&self) -> &'static EnvironmentDecl {
        match self {
            EnvironmentChoice::Builtin(kind) => kind.decl(),
            EnvironmentChoice::Custom(entry) => entry.decl,
        }
    }

    /// Builds the task's spec from a cell's settings, validated.
    ///
    /// # Errors
    /// A setting out of its range, or one the task's builder refuses.
    pub fn build(&self, lookup: &dyn Lookup) -> Result<EnvironmentSpec, SettingError> {
        match self {
            EnvironmentChoice::Builtin(kind) => kind.build(lookup),
            EnvironmentChoice::Custom(entry) => {
                let values =
                    Values::new(entry.decl.settings.iter().filter_map(|s| lookup.get(s).map(|value| (s.path, value))));
                (entry.check)(&values)?;
                Ok(EnvironmentSpec::Custom(CustomSpec { entry, values }))
            }
        }
    }
}

/// A registration the registry refuses.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RegistryError {
    /// The name is a built-in task's or already registered.
    #[error("an environment named {0:?} is already registered; give the new one another name")]
    NameTaken(&'static str),
    /// A setting outside `[environment]`.
    #[error(
        "setting `{path}` of environment {name:?} is outside [environment]; its path must start with `environment.`"
    )]
    OutsideSection {
        /// The task.
        name: &'static str,
        /// The setting's path.
        path: &'static str,
    },
    /// A setting path that a built-in task declares with another meaning.
    #[error(
        "setting `{path}` of environment {name:?} is a built-in task's setting; declare it under another name, or \
         reuse the built-in declaration itself"
    )]
    SettingTaken {
        /// The task.
        name: &'static str,
        /// The setting's path.
        path: &'static str,
    },
}

/// The tasks an experiment may name: the built-in ones and those a program
/// registered. A value, not global state: build one and hand it to the
/// experiment reader.
///
/// ```
/// use rec_lambda::experiment::{EnvironmentChoice, Registry};
/// let registry = Registry::new();
/// assert!(matches!(registry.environment("crawler"), Some(EnvironmentChoice::Builtin(_))));
/// assert!(registry.environment("gridworld").is_none());
/// ```
#[derive(Default)]
pub struct Registry {
    custom: Vec<&'static CustomEntry>,
}

impl fmt::Debug for Registry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Registry")
            .field("custom", &self.custom.iter().map(|e| e.decl.name).collect::<Vec<_>>())
            .finish()
    }
}

impl Registry {
    /// The built-in tasks only.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds task `G`. Its entry lives as long as the program (one small
    /// allocation per registered type), so cells can refer to it.
    ///
    /// # Errors
    /// A name already taken, or a setting outside `[environment]` or equal
    /// to a built-in task's setting path (with a different declaration).
    pub fn register<G: CustomEnvironment>(&mut self) -> Result<&mut Self, RegistryError> {
        let name = G::DECL.name;
        if self.environment(name).is_some() {
            return Err(RegistryError::NameTaken(name));
        }
        let builtin = EnvironmentKind::all_settings();
        for setting in G::DECL.settings {
            if !setting.path.starts_with("environment.") {
                return Err(RegistryError::OutsideSection { name, path: setting.path });
            }
            if builtin.iter().any(|b| b.path == setting.path && *b != *setting) {
                return Err(RegistryError::SettingTaken { name, path: setting.path });
            }
        }
        // Leaked only once accepted: a refused registration keeps nothing.
        let decl: &'static EnvironmentDecl = Box::leak(Box::new(G::DECL));
        let entry = CustomEntry { decl, run: run_custom::<G>, check: check_custom::<G> };
        self.custom.push(Box::leak(Box::new(entry)));
        Ok(self)
    }

    /// The task named `name`.
    pub fn environment(&self, name: &str) -> Option<EnvironmentChoice> {
        EnvironmentKind::from_name(name)
            .map(EnvironmentChoice::Builtin)
            .or_else(|| self.custom.iter().find(|e| e.decl.name == name).map(|e| EnvironmentChoice::Custom(e)))
    }

    /// Every task's name: the built-in ones, then the registered ones.
    pub fn environment_names(&self) -> Vec<&'static str> {
        EnvironmentKind::NAMES.iter().copied().chain(self.custom.iter().map(|e| e.decl.name)).collect()
    }

    /// The registered tasks' settings that no built-in task declares, in
    /// registration order.
    pub fn custom_settings(&self) -> Vec<&'static Setting> {
        let mut settings: Vec<&'static Setting> = Vec::new();
        let builtin = EnvironmentKind::all_settings();
        for setting in self.custom.iter().flat_map(|e| e.decl.settings.iter().copied()) {
            if !builtin.iter().chain(&settings).any(|s| s.path == setting.path) {
                settings.push(setting);
            }
        }
        settings
    }
}
