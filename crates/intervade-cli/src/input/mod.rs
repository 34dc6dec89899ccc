//! Reading JSON input files with field paths in every error.

mod object;
mod read_json;
mod scalar;

pub(crate) use object::objects_only;
pub use object::{deserialize_object, FromFields};
pub use read_json::read_json_file;
pub use scalar::{Scalar, Vec3Input};
