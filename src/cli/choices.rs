//! The library's enums as command-line values: clap stays in `cli`, and each value is spelt as
//! the enum's serde name, so a flag reads as the files write it.
use crate::model::solver::Solver;
use crate::model::train::Bf16;
use crate::model::{DeviceChoice, InferencePath};
use crate::planner::DriverKind;
use crate::protocol::Preset;
use crate::scenario::{Category, Split};
use crate::vehicle::VehicleKind;

/// Each enum's command-line values are its names (`names!`: `ALL` and `as_str`).
macro_rules! values {
    ($($t:ty),+ $(,)?) => {
        $(
            impl clap::ValueEnum for $t {
                fn value_variants<'a>() -> &'a [Self] {
                    &<$t>::ALL
                }

                fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
                    Some(clap::builder::PossibleValue::new(self.as_str()))
                }
            }
        )+
    };
}

values!(
    Solver,
    Preset,
    DriverKind,
    Split,
    Category,
    DeviceChoice,
    VehicleKind,
    InferencePath,
    Bf16
);

#[cfg(test)]
mod tests {
    use super::*;
    use clap::ValueEnum;

    /// Each value on the command line is the enum's serde name, and parses back.
    fn same_names<T: ValueEnum + serde::Serialize + PartialEq + std::fmt::Debug>() {
        for v in T::value_variants() {
            let name = v.to_possible_value().expect("named").get_name().to_owned();
            assert_eq!(
                serde_json::to_string(v).ok(),
                Some(format!("\"{name}\"")),
                "{v:?}"
            );
            assert_eq!(<T as ValueEnum>::from_str(&name, false).as_ref(), Ok(v));
        }
    }

    #[test]
    fn command_line_values_are_the_serde_names() {
        same_names::<Solver>();
        same_names::<InferencePath>();
        same_names::<Preset>();
        same_names::<Split>();
        same_names::<Category>();
        same_names::<DriverKind>();
        same_names::<DeviceChoice>();
        same_names::<VehicleKind>();
        same_names::<Bf16>();
    }
}
