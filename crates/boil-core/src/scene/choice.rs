//! The scene's choice keys: words from a fixed list, kept with the text
//! keys in [`super::TEXT_KEYS`] (their help lists the allowed words).

use serde::{Deserialize, Serialize};

/// The model a scene runs: key `model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// Water with a temperature, a boiling curve at the floor, vapour from
    /// latent heat, condensation, rise by drag and a circulating plume.
    #[default]
    Calibrated,
    /// The paper's model, bit for bit.
    Paper,
}

impl Model {
    /// The word a scene writes.
    pub const fn name(self) -> &'static str {
        match self {
            Model::Calibrated => "calibrated",
            Model::Paper => "paper",
        }
    }
}

/// The pot floor's material: key `material` (calibrated model). It sets
/// Rohsenow's surface factor C_sf of the boiling curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Material {
    /// Ordinary (mechanically polished) stainless steel.
    #[default]
    Steel,
    /// Ground and polished stainless steel.
    PolishedSteel,
    /// Aluminium.
    Aluminium,
    /// Copper.
    Copper,
    /// Vitreous enamel on steel.
    Enamel,
}

impl Material {
    /// The boiling curve's surface.
    pub fn surface(self) -> crate::physics::boiling_curve::Surface {
        use crate::physics::boiling_curve::Surface as S;
        match self {
            Material::Steel => S::Steel,
            Material::PolishedSteel => S::PolishedSteel,
            Material::Aluminium => S::Aluminium,
            Material::Copper => S::Copper,
            Material::Enamel => S::Enamel,
        }
    }

    /// Rohsenow's surface factor C_sf.
    pub fn c_sf(self) -> f64 {
        self.surface().c_sf()
    }

    /// The word a scene writes.
    pub fn name(self) -> &'static str {
        self.surface().name()
    }
}

/// The pot's shape: key `shape`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum PotShape {
    /// A cylinder of diameter `container.width` (`container.length` the same).
    #[default]
    Round,
    /// A rectangular box of `container.width` × `container.length`.
    Box,
}

impl PotShape {
    /// The word a scene writes.
    pub const fn name(self) -> &'static str {
        match self {
            PotShape::Round => "round",
            PotShape::Box => "box",
        }
    }
}
