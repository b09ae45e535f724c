//! FollowController's inputs from the DepthSections FMU (seed 004's six image sections and the
//! camera's azimuth), named as DepthSections' outputs so a wiring connects them by name.

use crate::control::section_avoidance::SectionInputs;
use crate::model::Variable;
use crate::sensing::depth_camera::Section;

/// The rows: min_depth_I .. VI, occupied_I .. VI, camera_azimuth.
pub const SECTION_INPUTS: usize = 13;

/// The input rows, with the defaults of [`SectionInputs::FREE`] (nothing seen).
pub fn section_inputs() -> [Variable; SECTION_INPUTS] {
    let free = SectionInputs::FREE;
    std::array::from_fn(|k| {
        match k {
        0..6 => {
            let name = Section::ALL[k].name();
            Variable::input(
                format!("min_depth_{name}"),
                free.min_depth[k],
                "m",
                format!(
                    "avoidance = fuzzy-sections: DepthSections.min_depth_{name}, the least depth in section {name}; no return reads DepthSections' range_max (default 8 m). Updated as DepthSections updates it (every evaluation, or held for its update_period)"
                ),
            )
        }
        6..12 => {
            let name = Section::ALL[k - 6].name();
            Variable::input(
                format!("occupied_{name}"),
                free.occupied[k - 6],
                "1",
                format!(
                    "avoidance = fuzzy-sections: DepthSections.occupied_{name}, the fraction of section {name}'s rays returning closer than its occupancy_distance (0 = free; no return counts as free); at most 0.05 reads as free"
                ),
            )
        }
        _ => Variable::input(
            "camera_azimuth",
            free.azimuth,
            "rad",
            "avoidance = fuzzy-sections: DepthSections.camera_azimuth, the optical axis' azimuth (counter-clockwise from east): the roll correction acts across it",
        )
        .display("deg"),
    }
    })
}

/// Where the section inputs start in a table.
#[derive(Clone, Copy, Debug)]
pub struct SectionSlots(pub usize);

impl SectionSlots {
    /// The readings from the values `v`.
    pub fn read<T: Copy>(self, v: &[T]) -> SectionInputs<T> {
        let at = self.0;
        SectionInputs {
            min_depth: std::array::from_fn(|k| v[at + k]),
            occupied: std::array::from_fn(|k| v[at + 6 + k]),
            azimuth: v[at + 12],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rows_are_depth_sections_outputs_by_name() {
        let ours: Vec<String> = section_inputs().iter().map(|v| v.name.to_string()).collect();
        let theirs: Vec<String> = <crate::fmus::depth_sections::DepthSections as crate::model::Model>::variables()
            .iter()
            .map(|v| v.name.to_string())
            .collect();
        for name in &ours {
            assert!(theirs.contains(name), "{name} is not a DepthSections variable");
        }
        let starts: Vec<f64> = section_inputs()
            .iter()
            .map(|v| v.real_start().unwrap_or(f64::NAN))
            .collect();
        let read = SectionSlots(0).read(&starts);
        assert_eq!(read.min_depth, SectionInputs::FREE.min_depth);
        assert_eq!(read.occupied, SectionInputs::FREE.occupied);
    }
}
