//! Outward-rounded interval arithmetic (semantics: `docs/intervals.md`).

mod ibox3;
mod inclusion_value;
#[allow(clippy::module_inception)]
mod interval;
mod sin_cos_memo;
mod trig;

pub use ibox3::IBox3;
pub use inclusion_value::Inclusion;
pub use interval::Interval;
pub(crate) use interval::{down, up};
pub(crate) use sin_cos_memo::SinCosMemo;
