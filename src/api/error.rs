//! The one error type of the library facade: bad input or a failed analysis, with the whole
//! message (file, line and problem) as the command line prints it.

use std::fmt;

/// Why a facade call failed.
///
/// [`Error::Input`] is bad input — a file that cannot be read, a malformed `.tir`, a vehicle
/// file with a negative mass, an override of a key that does not exist, a setting out of
/// range — what the command line ends with exit code 2. [`Error::Analysis`] is an analysis
/// that did not succeed on good input — no trim at the speed, no steady turn, no speed of a
/// sweep analysed — exit code 1. Both carry the message with its context chain (`{}` prints
/// it whole, as `error: …` on the command line does).
#[derive(Debug)]
pub enum Error {
    /// Bad input: files, values, settings.
    Input(anyhow::Error),
    /// The analysis did not succeed.
    Analysis(anyhow::Error),
}

impl Error {
    /// Bad input with this error as its message.
    pub fn input(error: impl Into<anyhow::Error>) -> Self {
        Error::Input(error.into())
    }

    /// A failed analysis with this error as its message.
    pub fn analysis(error: impl Into<anyhow::Error>) -> Self {
        Error::Analysis(error.into())
    }

    /// True for bad input ([`Error::Input`]).
    pub fn is_input(&self) -> bool {
        matches!(self, Error::Input(_))
    }

    /// The message with its context chain, as `error: …` prints it.
    pub fn message(&self) -> String {
        self.to_string()
    }

    /// The error with `context` said before its message, of the same kind.
    pub fn context(self, context: String) -> Self {
        match self {
            Error::Input(e) => Error::Input(e.context(context)),
            Error::Analysis(e) => Error::Analysis(e.context(context)),
        }
    }

    /// The underlying error (for its chain of causes).
    pub fn inner(&self) -> &anyhow::Error {
        match self {
            Error::Input(e) | Error::Analysis(e) => e,
        }
    }

    /// The underlying error, consumed.
    pub fn into_inner(self) -> anyhow::Error {
        match self {
            Error::Input(e) | Error::Analysis(e) => e,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:#}", self.inner())
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.inner().source()
    }
}
