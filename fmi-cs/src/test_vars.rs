//! A small variable table for the unit tests of the description writers ([`crate::xml`],
//! [`crate::xml3`]): one input, a bounded parameter, a Real output, an Integer output with an
//! exact start value, a String parameter (value references 0-4).

use crate::variables::{Initial, VariableSpec};

pub(crate) static TEST_VARS: [VariableSpec; 5] = [
    VariableSpec::real(0, "input.speed", "Input speed <rad/s>")
        .input()
        .start_real(0.1)
        .unit("rad/s")
        .display_unit("rpm"),
    VariableSpec::real(1, "k", "Stiffness")
        .parameter()
        .start_real(1e-9)
        .min(0.0),
    VariableSpec::real(2, "out.force", "").output().unit("N"),
    VariableSpec::integer(3, "out.count", "")
        .output()
        .initial(Initial::Exact)
        .start_integer(3)
        .max(10.0),
    VariableSpec::string(4, "drive", "Mode")
        .parameter()
        .start_string("speed"),
];
