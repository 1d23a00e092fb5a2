//! A results file read back: `summary.csv` or `curves.csv` as a table of
//! strings with typed access by column name.
//!
//! The table knows nothing about which columns a file has: the same code reads
//! the crawler's results and episodic results with extra metric columns
//! (`right_goal_rate, right_goal_rate_sem`, …). Numbers parse with Rust's
//! `f64` parser, which reads back the exact bits [`output`](rec_lambda_sweep::output)
//! wrote, and reads `NaN` and `inf`.

use std::fs::File;
use std::path::{Path, PathBuf};

use rec_lambda::experiment::PolicyKind;
use rec_lambda_sweep::output::{CURVES_FILE, SUMMARY_FILE};

/// The settings column that names a cell's policy (the key
/// `exploration.policy`).
const POLICY: &str = "policy";

/// A problem reading a results file or looking something up in it. Every
/// variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum ResultsError {
    /// The file could not be opened or is not well-formed CSV (a row of the
    /// wrong length, for instance).
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: csv::Error,
    },
    /// A column that the caller asked for is not in the file's header.
    #[error("{path} has no column `{column}` (its columns: {available})")]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The column asked for.
        column: String,
        /// The header, comma-separated.
        available: String,
    },
    /// A cell that should hold a number does not.
    #[error("{path}, row {row}, column `{column}`: `{value}` is not a number")]
    NotANumber {
        /// The file.
        path: PathBuf,
        /// The column.
        column: String,
        /// The data row (0 is the first row after the header).
        row: usize,
        /// The cell's text.
        value: String,
    },
    /// A results file with a header and no data rows: no cell of its
    /// experiment finished, or the file was cut short.
    #[error(
        "{path} has a header and no rows: no cell of its experiment has finished; rerun `rec-lambda run` (or \
         `rec-lambda reproduce`) into its directory to write the results"
    )]
    NoRows {
        /// The file.
        path: PathBuf,
    },
    /// A data row asked for that the table does not have (a lookup in a
    /// table with fewer rows than the caller expected).
    #[error("{path} has {rows} data rows, not the row {row} asked for")]
    MissingRow {
        /// The file.
        path: PathBuf,
        /// The data row asked for (0 is the first row after the header).
        row: usize,
        /// The rows the table has.
        rows: usize,
    },
    /// A cell of the `policy` column that names no policy.
    #[error("{path}, row {row}, column `policy`: `{value}` is not a policy (the policies: {})", policy_names())]
    UnknownPolicy {
        /// The file.
        path: PathBuf,
        /// The data row (0 is the first row after the header).
        row: usize,
        /// The cell's text.
        value: String,
    },
}

/// The names of all policies, comma-separated, for error messages.
fn policy_names() -> String {
    PolicyKind::ALL.map(PolicyKind::name).join(", ")
}

/// The rows of one results file, as strings, with the header's column names.
///
/// ```
/// use rec_lambda_report::results::ResultsTable;
///
/// let table = ResultsTable::parse("summary.csv", "policy,alpha,mean\nsoftmax,0.1,0.5\nmbe,0.1,NaN\n")?;
/// assert_eq!(table.len(), 2);
/// assert_eq!(table.text(0, "policy")?, "softmax");
/// assert_eq!(table.number(0, "mean")?, 0.5);
/// assert!(table.number(1, "mean")?.is_nan());
/// # Ok::<(), rec_lambda_report::results::ResultsError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ResultsTable {
    path: PathBuf,
    columns: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl ResultsTable {
    /// Reads the CSV file at `path` (header first).
    ///
    /// # Errors
    ///
    /// [`ResultsError::Read`]: the file cannot be opened or read, or is not
    /// well-formed CSV (a row of the wrong length, for instance).
    ///
    /// ```
    /// use rec_lambda_report::results::{ResultsError, ResultsTable};
    ///
    /// let path = std::env::temp_dir().join("rec-lambda-results-read-doc.csv");
    /// std::fs::write(&path, "lambda,mean\n0,1.5\n").unwrap();
    /// let table = ResultsTable::read(&path)?;
    /// assert_eq!(table.columns(), ["lambda", "mean"]);
    /// assert_eq!(table.path(), path);
    ///
    /// let missing = ResultsTable::read(std::env::temp_dir().join("rec-lambda-no-such-file.csv"));
    /// assert!(matches!(missing, Err(ResultsError::Read { .. })));
    /// # Ok::<(), ResultsError>(())
    /// ```
    pub fn read(path: impl AsRef<Path>) -> Result<Self, ResultsError> {
        let path = path.as_ref();
        let error = |source| ResultsError::Read { path: path.into(), source };
        let file = File::open(path).map_err(|e| error(e.into()))?;
        Self::from_reader(path, file)
    }

    /// Reads `summary.csv` from the results directory `dir`. A summary has
    /// a row per finished cell, so one without rows is refused: every
    /// report reads its first row, and none can say anything about it.
    ///
    /// # Errors
    ///
    /// As [`read`](Self::read); [`ResultsError::NoRows`]: the file has a
    /// header and no rows.
    ///
    /// ```
    /// use rec_lambda_report::results::{ResultsError, ResultsTable};
    ///
    /// let dir = std::env::temp_dir().join("rec-lambda-results-summary-doc");
    /// std::fs::create_dir_all(&dir).unwrap();
    /// std::fs::write(dir.join("summary.csv"), "policy,mean\n").unwrap();
    /// let error = ResultsTable::summary(&dir).unwrap_err();
    /// assert!(matches!(error, ResultsError::NoRows { .. }));
    /// assert!(error.to_string().contains("rerun `rec-lambda run`"));
    /// ```
    pub fn summary(dir: impl AsRef<Path>) -> Result<Self, ResultsError> {
        let table = Self::read(dir.as_ref().join(SUMMARY_FILE))?;
        if table.is_empty() {
            return Err(ResultsError::NoRows { path: table.path });
        }
        Ok(table)
    }

    /// Reads `curves.csv` from the results directory `dir`.
    ///
    /// # Errors
    ///
    /// As [`read`](Self::read).
    pub fn curves(dir: impl AsRef<Path>) -> Result<Self, ResultsError> {
        Self::read(dir.as_ref().join(CURVES_FILE))
    }

    /// Parses CSV text; `path` is only the name errors give.
    ///
    /// # Errors
    ///
    /// [`ResultsError::Read`]: the text is not well-formed CSV.
    pub fn parse(path: impl Into<PathBuf>, text: &str) -> Result<Self, ResultsError> {
        Self::from_reader(&path.into(), text.as_bytes())
    }

    fn from_reader(path: &Path, reader: impl std::io::Read) -> Result<Self, ResultsError> {
        let error = |source| ResultsError::Read { path: path.into(), source };
        let mut csv = csv::Reader::from_reader(reader);
        let columns = csv.headers().map_err(error)?.iter().map(String::from).collect();
        let rows = csv
            .records()
            .map(|record| record.map(|r| r.iter().map(String::from).collect()))
            .collect::<Result<_, _>>()
            .map_err(error)?;
        Ok(Self { path: path.into(), columns, rows })
    }

    /// The file the table was read from (or the name given to [`parse`](Self::parse)).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The header's column names, in file order.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// Whether the header has `column`.
    pub fn has_column(&self, column: &str) -> bool {
        self.columns.iter().any(|c| c == column)
    }

    /// The position of `column` in the header.
    ///
    /// # Errors
    ///
    /// [`ResultsError::MissingColumn`]: the header has no `column`.
    ///
    /// ```
    /// use rec_lambda_report::results::{ResultsError, ResultsTable};
    ///
    /// let table = ResultsTable::parse("summary.csv", "policy,mean\n")?;
    /// assert_eq!(table.column_index("mean")?, 1);
    /// let error = table.column_index("median").unwrap_err();
    /// assert!(matches!(error, ResultsError::MissingColumn { .. }));
    /// assert!(error.to_string().contains("summary.csv") && error.to_string().contains("median"));
    /// # Ok::<(), ResultsError>(())
    /// ```
    pub fn column_index(&self, column: &str) -> Result<usize, ResultsError> {
        self.columns.iter().position(|c| c == column).ok_or_else(|| ResultsError::MissingColumn {
            path: self.path.clone(),
            column: column.into(),
            available: self.columns.join(","),
        })
    }

    /// The number of data rows (the header not counted).
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether the file has no data rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// All cells of data row `row`, in column order.
    ///
    /// # Panics
    ///
    /// If `row >= self.len()`, like slice indexing.
    pub fn row(&self, row: usize) -> &[String] {
        &self.rows[row]
    }

    /// The text of `column` in data row `row`.
    ///
    /// # Errors
    ///
    /// [`ResultsError::MissingColumn`]: the header has no `column`;
    /// [`ResultsError::MissingRow`]: the table has no row `row` (a results
    /// file cut short is bad input, not a bug, so it is an error here
    /// rather than a panic).
    ///
    /// ```
    /// use rec_lambda_report::results::{ResultsError, ResultsTable};
    ///
    /// let table = ResultsTable::parse("s.csv", "policy,mean\n")?;
    /// let error = table.text(0, "mean").unwrap_err();
    /// assert!(matches!(error, ResultsError::MissingRow { row: 0, rows: 0, .. }));
    /// # Ok::<(), ResultsError>(())
    /// ```
    pub fn text(&self, row: usize, column: &str) -> Result<&str, ResultsError> {
        let index = self.column_index(column)?;
        let cells = self.rows.get(row).ok_or_else(|| ResultsError::MissingRow {
            path: self.path.clone(),
            row,
            rows: self.rows.len(),
        })?;
        Ok(&cells[index])
    }

    /// The number in `column` of data row `row` (`NaN` and `inf` are numbers).
    ///
    /// # Errors
    ///
    /// As [`text`](Self::text); [`ResultsError::NotANumber`]: the cell is
    /// not a number.
    ///
    /// ```
    /// use rec_lambda_report::results::{ResultsError, ResultsTable};
    ///
    /// let table = ResultsTable::parse("s.csv", "policy,mean\nmbe,-0.25\n")?;
    /// assert_eq!(table.number(0, "mean")?, -0.25);
    /// assert!(matches!(table.number(0, "policy"), Err(ResultsError::NotANumber { row: 0, .. })));
    /// # Ok::<(), ResultsError>(())
    /// ```
    pub fn number(&self, row: usize, column: &str) -> Result<f64, ResultsError> {
        let value = self.text(row, column)?;
        value.trim().parse().map_err(|_| ResultsError::NotANumber {
            path: self.path.clone(),
            column: column.into(),
            row,
            value: value.into(),
        })
    }

    /// The policy named in the `policy` column of data row `row`.
    ///
    /// # Errors
    ///
    /// The table has no `policy` column ([`ResultsError::MissingColumn`]), or
    /// the cell names no policy ([`ResultsError::UnknownPolicy`]); as
    /// [`text`](Self::text) for a missing row.
    ///
    /// ```
    /// use rec_lambda::experiment::PolicyKind;
    /// use rec_lambda_report::results::{ResultsError, ResultsTable};
    ///
    /// let table = ResultsTable::parse("s.csv", "policy,mean\nvdbe-softmax,0.5\ngreedy,0.7\n")?;
    /// assert_eq!(table.policy(0)?, PolicyKind::VdbeSoftmax);
    /// let error = table.policy(1).unwrap_err();
    /// assert!(matches!(error, ResultsError::UnknownPolicy { row: 1, .. }));
    /// assert!(error.to_string().contains("`greedy` is not a policy"));
    /// # Ok::<(), ResultsError>(())
    /// ```
    pub fn policy(&self, row: usize) -> Result<PolicyKind, ResultsError> {
        let value = self.text(row, POLICY)?;
        PolicyKind::from_name(value).ok_or_else(|| ResultsError::UnknownPolicy {
            path: self.path.clone(),
            row,
            value: value.into(),
        })
    }

    /// The distinct policies of the `policy` column, in order of first
    /// appearance.
    ///
    /// # Errors
    ///
    /// As [`policy`](Self::policy), for the first row that fails.
    pub fn policies(&self) -> Result<Vec<PolicyKind>, ResultsError> {
        self.column_index(POLICY)?;
        let mut policies = Vec::new();
        for row in 0..self.len() {
            let policy = self.policy(row)?;
            if !policies.contains(&policy) {
                policies.push(policy);
            }
        }
        Ok(policies)
    }

    /// The distinct values of `column`, in order of first appearance.
    ///
    /// # Errors
    ///
    /// [`ResultsError::MissingColumn`]: the header has no `column`.
    ///
    /// ```
    /// use rec_lambda_report::results::ResultsTable;
    ///
    /// let table = ResultsTable::parse("s.csv", "policy,alpha\nmbe,1\nsoftmax,0.1\nmbe,0.1\n")?;
    /// assert_eq!(table.distinct("policy")?, ["mbe", "softmax"]);
    /// assert_eq!(table.distinct("alpha")?, ["1", "0.1"]);
    /// # Ok::<(), rec_lambda_report::results::ResultsError>(())
    /// ```
    pub fn distinct(&self, column: &str) -> Result<Vec<String>, ResultsError> {
        let index = self.column_index(column)?;
        let mut values: Vec<String> = Vec::new();
        for row in &self.rows {
            if !values.contains(&row[index]) {
                values.push(row[index].clone());
            }
        }
        Ok(values)
    }

    /// The rows whose `column` equals `value`, as a new table with the same
    /// header and file name. Cells match when the text is equal or when both
    /// read as the same number, so `"1.0"` selects a cell written `1`.
    ///
    /// # Errors
    ///
    /// [`ResultsError::MissingColumn`]: the header has no `column`.
    ///
    /// ```
    /// use rec_lambda_report::results::ResultsTable;
    ///
    /// let table = ResultsTable::parse("s.csv", "policy,lambda,mean\nmbe,0.9,1\nmbe,1,2\nsoftmax,1,3\n")?;
    /// let at_one = table.filter("lambda", "1.0")?;
    /// assert_eq!(at_one.len(), 2);
    /// assert_eq!(at_one.filter("policy", "softmax")?.number(0, "mean")?, 3.0);
    /// # Ok::<(), rec_lambda_report::results::ResultsError>(())
    /// ```
    pub fn filter(&self, column: &str, value: &str) -> Result<Self, ResultsError> {
        let index = self.column_index(column)?;
        let rows = self.rows.iter().filter(|row| same_value(&row[index], value)).cloned().collect();
        Ok(Self { path: self.path.clone(), columns: self.columns.clone(), rows })
    }
}

/// Equal text, or both numbers and numerically equal: how
/// [`ResultsTable::filter`] matches a cell.
pub(crate) fn same_value(cell: &str, value: &str) -> bool {
    cell == value || matches!((cell.trim().parse::<f64>(), value.trim().parse::<f64>()), (Ok(a), Ok(b)) if a == b)
}
