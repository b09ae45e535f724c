//! FollowController's discrete state beyond the named rows: the obstacle memory and the
//! person's trail, one block of generated rows each (`memory_K_x`, `memory_K_y`,
//! `memory_K_seen`, then `trail_K_x`, `trail_K_y`, K from 1), and their copies between the
//! store and [`Discrete`]. The names are written out because the variable table holds
//! `&'static str`; a test checks them against the capacities.

use crate::control::follow::Discrete;
use crate::control::memory::{MEMORY_CAPACITY, Remembered};
use crate::control::trail::TRAIL_CAPACITY;
use crate::model::{Real, Variable};

const MEMORY_X: [&str; MEMORY_CAPACITY] = ["memory_1_x", "memory_2_x", "memory_3_x", "memory_4_x", "memory_5_x", "memory_6_x", "memory_7_x", "memory_8_x", "memory_9_x", "memory_10_x", "memory_11_x", "memory_12_x", "memory_13_x", "memory_14_x", "memory_15_x", "memory_16_x", "memory_17_x", "memory_18_x", "memory_19_x", "memory_20_x", "memory_21_x", "memory_22_x", "memory_23_x", "memory_24_x", "memory_25_x", "memory_26_x", "memory_27_x", "memory_28_x", "memory_29_x", "memory_30_x", "memory_31_x", "memory_32_x", "memory_33_x", "memory_34_x", "memory_35_x", "memory_36_x", "memory_37_x", "memory_38_x", "memory_39_x", "memory_40_x", "memory_41_x", "memory_42_x", "memory_43_x", "memory_44_x", "memory_45_x", "memory_46_x", "memory_47_x", "memory_48_x", "memory_49_x", "memory_50_x", "memory_51_x", "memory_52_x", "memory_53_x", "memory_54_x", "memory_55_x", "memory_56_x", "memory_57_x", "memory_58_x", "memory_59_x", "memory_60_x", "memory_61_x", "memory_62_x", "memory_63_x", "memory_64_x"];
const MEMORY_Y: [&str; MEMORY_CAPACITY] = ["memory_1_y", "memory_2_y", "memory_3_y", "memory_4_y", "memory_5_y", "memory_6_y", "memory_7_y", "memory_8_y", "memory_9_y", "memory_10_y", "memory_11_y", "memory_12_y", "memory_13_y", "memory_14_y", "memory_15_y", "memory_16_y", "memory_17_y", "memory_18_y", "memory_19_y", "memory_20_y", "memory_21_y", "memory_22_y", "memory_23_y", "memory_24_y", "memory_25_y", "memory_26_y", "memory_27_y", "memory_28_y", "memory_29_y", "memory_30_y", "memory_31_y", "memory_32_y", "memory_33_y", "memory_34_y", "memory_35_y", "memory_36_y", "memory_37_y", "memory_38_y", "memory_39_y", "memory_40_y", "memory_41_y", "memory_42_y", "memory_43_y", "memory_44_y", "memory_45_y", "memory_46_y", "memory_47_y", "memory_48_y", "memory_49_y", "memory_50_y", "memory_51_y", "memory_52_y", "memory_53_y", "memory_54_y", "memory_55_y", "memory_56_y", "memory_57_y", "memory_58_y", "memory_59_y", "memory_60_y", "memory_61_y", "memory_62_y", "memory_63_y", "memory_64_y"];
const MEMORY_SEEN: [&str; MEMORY_CAPACITY] = ["memory_1_seen", "memory_2_seen", "memory_3_seen", "memory_4_seen", "memory_5_seen", "memory_6_seen", "memory_7_seen", "memory_8_seen", "memory_9_seen", "memory_10_seen", "memory_11_seen", "memory_12_seen", "memory_13_seen", "memory_14_seen", "memory_15_seen", "memory_16_seen", "memory_17_seen", "memory_18_seen", "memory_19_seen", "memory_20_seen", "memory_21_seen", "memory_22_seen", "memory_23_seen", "memory_24_seen", "memory_25_seen", "memory_26_seen", "memory_27_seen", "memory_28_seen", "memory_29_seen", "memory_30_seen", "memory_31_seen", "memory_32_seen", "memory_33_seen", "memory_34_seen", "memory_35_seen", "memory_36_seen", "memory_37_seen", "memory_38_seen", "memory_39_seen", "memory_40_seen", "memory_41_seen", "memory_42_seen", "memory_43_seen", "memory_44_seen", "memory_45_seen", "memory_46_seen", "memory_47_seen", "memory_48_seen", "memory_49_seen", "memory_50_seen", "memory_51_seen", "memory_52_seen", "memory_53_seen", "memory_54_seen", "memory_55_seen", "memory_56_seen", "memory_57_seen", "memory_58_seen", "memory_59_seen", "memory_60_seen", "memory_61_seen", "memory_62_seen", "memory_63_seen", "memory_64_seen"];
const TRAIL_X: [&str; TRAIL_CAPACITY] = ["trail_1_x", "trail_2_x", "trail_3_x", "trail_4_x", "trail_5_x", "trail_6_x", "trail_7_x", "trail_8_x", "trail_9_x", "trail_10_x", "trail_11_x", "trail_12_x", "trail_13_x", "trail_14_x", "trail_15_x", "trail_16_x", "trail_17_x", "trail_18_x", "trail_19_x", "trail_20_x", "trail_21_x", "trail_22_x", "trail_23_x", "trail_24_x", "trail_25_x", "trail_26_x", "trail_27_x", "trail_28_x", "trail_29_x", "trail_30_x", "trail_31_x", "trail_32_x", "trail_33_x", "trail_34_x", "trail_35_x", "trail_36_x", "trail_37_x", "trail_38_x", "trail_39_x", "trail_40_x", "trail_41_x", "trail_42_x", "trail_43_x", "trail_44_x", "trail_45_x", "trail_46_x", "trail_47_x", "trail_48_x", "trail_49_x", "trail_50_x", "trail_51_x", "trail_52_x", "trail_53_x", "trail_54_x", "trail_55_x", "trail_56_x", "trail_57_x", "trail_58_x", "trail_59_x", "trail_60_x", "trail_61_x", "trail_62_x", "trail_63_x", "trail_64_x", "trail_65_x", "trail_66_x", "trail_67_x", "trail_68_x", "trail_69_x", "trail_70_x", "trail_71_x", "trail_72_x", "trail_73_x", "trail_74_x", "trail_75_x", "trail_76_x", "trail_77_x", "trail_78_x", "trail_79_x", "trail_80_x", "trail_81_x", "trail_82_x", "trail_83_x", "trail_84_x", "trail_85_x", "trail_86_x", "trail_87_x", "trail_88_x", "trail_89_x", "trail_90_x", "trail_91_x", "trail_92_x", "trail_93_x", "trail_94_x", "trail_95_x", "trail_96_x", "trail_97_x", "trail_98_x", "trail_99_x", "trail_100_x", "trail_101_x", "trail_102_x", "trail_103_x", "trail_104_x", "trail_105_x", "trail_106_x", "trail_107_x", "trail_108_x", "trail_109_x", "trail_110_x", "trail_111_x", "trail_112_x", "trail_113_x", "trail_114_x", "trail_115_x", "trail_116_x", "trail_117_x", "trail_118_x", "trail_119_x", "trail_120_x", "trail_121_x", "trail_122_x", "trail_123_x", "trail_124_x", "trail_125_x", "trail_126_x", "trail_127_x", "trail_128_x"];
const TRAIL_Y: [&str; TRAIL_CAPACITY] = ["trail_1_y", "trail_2_y", "trail_3_y", "trail_4_y", "trail_5_y", "trail_6_y", "trail_7_y", "trail_8_y", "trail_9_y", "trail_10_y", "trail_11_y", "trail_12_y", "trail_13_y", "trail_14_y", "trail_15_y", "trail_16_y", "trail_17_y", "trail_18_y", "trail_19_y", "trail_20_y", "trail_21_y", "trail_22_y", "trail_23_y", "trail_24_y", "trail_25_y", "trail_26_y", "trail_27_y", "trail_28_y", "trail_29_y", "trail_30_y", "trail_31_y", "trail_32_y", "trail_33_y", "trail_34_y", "trail_35_y", "trail_36_y", "trail_37_y", "trail_38_y", "trail_39_y", "trail_40_y", "trail_41_y", "trail_42_y", "trail_43_y", "trail_44_y", "trail_45_y", "trail_46_y", "trail_47_y", "trail_48_y", "trail_49_y", "trail_50_y", "trail_51_y", "trail_52_y", "trail_53_y", "trail_54_y", "trail_55_y", "trail_56_y", "trail_57_y", "trail_58_y", "trail_59_y", "trail_60_y", "trail_61_y", "trail_62_y", "trail_63_y", "trail_64_y", "trail_65_y", "trail_66_y", "trail_67_y", "trail_68_y", "trail_69_y", "trail_70_y", "trail_71_y", "trail_72_y", "trail_73_y", "trail_74_y", "trail_75_y", "trail_76_y", "trail_77_y", "trail_78_y", "trail_79_y", "trail_80_y", "trail_81_y", "trail_82_y", "trail_83_y", "trail_84_y", "trail_85_y", "trail_86_y", "trail_87_y", "trail_88_y", "trail_89_y", "trail_90_y", "trail_91_y", "trail_92_y", "trail_93_y", "trail_94_y", "trail_95_y", "trail_96_y", "trail_97_y", "trail_98_y", "trail_99_y", "trail_100_y", "trail_101_y", "trail_102_y", "trail_103_y", "trail_104_y", "trail_105_y", "trail_106_y", "trail_107_y", "trail_108_y", "trail_109_y", "trail_110_y", "trail_111_y", "trail_112_y", "trail_113_y", "trail_114_y", "trail_115_y", "trail_116_y", "trail_117_y", "trail_118_y", "trail_119_y", "trail_120_y", "trail_121_y", "trail_122_y", "trail_123_y", "trail_124_y", "trail_125_y", "trail_126_y", "trail_127_y", "trail_128_y"];

/// The number of generated rows.
pub const ROWS: usize = 3 * MEMORY_CAPACITY + 2 * TRAIL_CAPACITY;

/// The generated rows, in slot order: memory point by point, then trail crumb by crumb.
pub fn rows() -> Vec<Variable> {
    let mut rows = Vec::with_capacity(ROWS);
    for k in 0..MEMORY_CAPACITY {
        rows.push(Variable::discrete_local(MEMORY_X[k], "m", "Obstacle memory: a remembered hit point, world x (live when its index <= memory_count)"));
        rows.push(Variable::discrete_local(MEMORY_Y[k], "m", "Obstacle memory: a remembered hit point, world y"));
        rows.push(Variable::discrete_local(MEMORY_SEEN[k], "s", "Obstacle memory: the time the point was last detected"));
    }
    for k in 0..TRAIL_CAPACITY {
        rows.push(Variable::discrete_local(TRAIL_X[k], "m", "Person's trail: a crumb (ring slot; the newest is trail_head), world x"));
        rows.push(Variable::discrete_local(TRAIL_Y[k], "m", "Person's trail: a crumb, world y"));
    }
    rows
}

/// Reads the memory's live points and the trail from the generated rows starting at `base`
/// (counts and the trail's head already set in `d`).
pub fn read<T: Real>(reals: &[T], base: usize, d: &mut Discrete) {
    let count = d.memory_count.min(MEMORY_CAPACITY);
    for (k, point) in d.memory.iter_mut().enumerate().take(count) {
        let slot = base + 3 * k;
        *point = Remembered {
            x: reals[slot].re(),
            y: reals[slot + 1].re(),
            seen: reals[slot + 2].re(),
        };
    }
    let trail = base + 3 * MEMORY_CAPACITY;
    for (k, crumb) in d.trail.iter_mut().enumerate().take(d.trail_count.min(TRAIL_CAPACITY)) {
        *crumb = [reals[trail + 2 * k].re(), reals[trail + 2 * k + 1].re()];
    }
}

/// Writes the memory and the trail into the generated rows starting at `base`.
pub fn write(reals: &mut [f64], base: usize, d: &Discrete) {
    for (k, point) in d.memory.iter().enumerate() {
        let slot = base + 3 * k;
        reals[slot] = point.x;
        reals[slot + 1] = point.y;
        reals[slot + 2] = point.seen;
    }
    let trail = base + 3 * MEMORY_CAPACITY;
    for (k, crumb) in d.trail.iter().enumerate() {
        reals[trail + 2 * k] = crumb[0];
        reals[trail + 2 * k + 1] = crumb[1];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_names_count_from_one_in_slot_order() {
        let rows = rows();
        assert_eq!(rows.len(), ROWS);
        assert_eq!(rows[3 * (MEMORY_CAPACITY - 1)].name, format!("memory_{MEMORY_CAPACITY}_x"));
        assert_eq!(rows[3 * MEMORY_CAPACITY + 1].name, "trail_1_y");
        assert_eq!(rows[ROWS - 2].name, format!("trail_{TRAIL_CAPACITY}_x"));
        for (k, row) in rows.iter().enumerate() {
            let (index, part) = if k < 3 * MEMORY_CAPACITY {
                (k / 3 + 1, ["x", "y", "seen"][k % 3])
            } else {
                ((k - 3 * MEMORY_CAPACITY) / 2 + 1, ["x", "y"][k % 2])
            };
            assert!(row.name.ends_with(&format!("_{index}_{part}")), "{}", row.name);
        }
    }
}
