//! Reading JSON input files with field paths in every error.

mod read_json;
mod scalar;

pub use read_json::read_json_file;
pub use scalar::{Scalar, Vec3Input};
