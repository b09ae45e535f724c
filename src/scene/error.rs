//! Scene errors: every message names the file and the offending field.

/// A scene that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("{file}: cannot read the scene: {reason}")]
    Unreadable { file: String, reason: String },
    /// The JSON is malformed or does not fit the format (unknown field, wrong type, ...).
    #[error("{file}: line {line}, column {column}: {reason}")]
    Syntax {
        file: String,
        line: usize,
        column: usize,
        reason: String,
    },
    /// A value is out of its valid range.
    #[error("{file}: {field}: {reason}")]
    Invalid {
        file: String,
        field: String,
        reason: String,
    },
}
