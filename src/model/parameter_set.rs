//! One declaration per parameter set: [`crate::parameter_set!`] emits the FMU rows, the
//! `Set<T>` struct and its reader, and the defaults (the rows' start values), so a gain is
//! written once, where its law is.

/// Declares a parameter set: `struct Name { field = Variable::parameter("field", ..), .. }`.
/// It emits `Name<T>` with one `T` per row (field name = variable name), `Name::ROWS`,
/// `Name::rows()` (a block for [`crate::variable_table!`]), `Name::read(v, at)` (the set from
/// the block starting at table index `at`) and `Name::defaults()` (the start values).
#[macro_export]
macro_rules! parameter_set {
    ($(#[$meta:meta])* $vis:vis struct $name:ident { $( $(#[$field_meta:meta])* $field:ident = $row:expr ),* $(,)? }) => {
        $(#[$meta])*
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug, PartialEq)]
        $vis struct $name<T> { $( $(#[$field_meta])* pub $field: T ),* }

        impl $name<f64> {
            /// The number of rows of the set.
            pub const ROWS: usize = [$(stringify!($field)),*].len();

            /// The variable names, in row order (the field names).
            pub const NAMES: [&'static str; Self::ROWS] = [$(stringify!($field)),*];

            /// The set's rows, in field order.
            pub fn rows() -> [$crate::model::Variable; Self::ROWS] {
                [$($row),*]
            }

            /// The start values of the rows.
            pub fn defaults() -> Self {
                let starts = Self::rows().map(|row| row.real_start().unwrap_or(f64::NAN));
                Self::read(&starts, 0)
            }
        }

        impl<T: Copy> $name<T> {
            /// The set, read from the block of rows starting at table index `at`.
            #[allow(unused_assignments, non_snake_case)]
            pub fn read(v: &[T], at: usize) -> Self {
                let mut k = at;
                $( let $field = v[k]; k += 1; )*
                Self { $($field),* }
            }
        }
    };
}
