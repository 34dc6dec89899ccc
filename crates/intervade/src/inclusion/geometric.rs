//! The seed report's geometric inclusion test (placeholder until implemented).

use crate::error::Error;
use crate::interval::Inclusion;
use crate::model::Sector;

/// The report's test of sector `secondary` against sector `primary`.
pub fn test_sector_sector(_primary: &Sector, _secondary: &Sector) -> Result<Inclusion, Error> {
    Err(Error::new("sector", "geometric test not implemented yet"))
}
