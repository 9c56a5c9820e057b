//! Unit tests of [`super`] (the variable table).

use super::*;

#[test]
fn defaults_follow_the_spec_table() {
    let p = VariableSpec::real(0, "k", "").parameter().start_real(1.0);
    assert_eq!(p.effective_initial(), Some(Initial::Exact));
    let o = VariableSpec::real(1, "y", "").output();
    assert_eq!(o.effective_initial(), Some(Initial::Calculated));
    let u = VariableSpec::real(2, "u", "").input().start_real(0.0);
    assert_eq!(u.effective_initial(), None);
    assert!(p.validate().is_ok() && o.validate().is_ok() && u.validate().is_ok());
}

#[test]
fn illegal_combinations_are_named() {
    let e = VariableSpec::real(0, "k", "")
        .input()
        .constant()
        .start_real(1.0)
        .validate()
        .unwrap_err();
    assert!(
        e.contains("'k'") && e.contains("input") && e.contains("constant"),
        "{e}"
    );
    let e = VariableSpec::real(0, "k", "")
        .parameter()
        .validate()
        .unwrap_err();
    assert!(e.contains("start value is required"), "{e}");
    let e = VariableSpec::real(0, "y", "")
        .output()
        .start_real(0.0)
        .validate()
        .unwrap_err();
    assert!(e.contains("not allowed"), "{e}");
    let e = VariableSpec::integer(0, "n", "")
        .input()
        .start_integer(0)
        .independent()
        .validate()
        .unwrap_err();
    assert!(e.contains("only Real"), "{e}");
    let e = VariableSpec::real(0, "k", "")
        .parameter()
        .start_real(-1.0)
        .min(0.0)
        .validate()
        .unwrap_err();
    assert!(e.contains("below min"), "{e}");
    let e = VariableSpec::real(0, "k", "")
        .parameter()
        .start_real(1.0)
        .initial(Initial::Calculated);
    assert!(e.validate().is_err());
}

#[test]
fn settable_by_phase() {
    let fixed = VariableSpec::real(0, "k", "").parameter().start_real(1.0);
    let tunable = fixed.tunable();
    let input = VariableSpec::real(1, "u", "").input().start_real(0.0);
    let output = VariableSpec::real(2, "y", "").output();
    for std in [Standard::Fmi2, Standard::Fmi3] {
        for ph in [Phase::Instantiated, Phase::Initialization] {
            assert!(fixed.check_settable(ph, std).is_ok());
            assert!(output.check_settable(ph, std).is_err());
        }
        assert!(tunable.check_settable(Phase::Step, std).is_ok());
        assert!(
            input.check_settable(Phase::Step, std).is_ok()
                && input.check_settable(Phase::Instantiated, std).is_ok()
        );
        assert!(output.check_settable(Phase::Step, std).is_err());
    }
    // the rule names the exit of initialisation in the words of the standard in use
    for (std, exit) in [
        (Standard::Fmi2, "fmi2ExitInitializationMode"),
        (Standard::Fmi3, "fmi3ExitInitializationMode"),
    ] {
        assert_eq!(
            fixed.check_settable(Phase::Step, std).unwrap_err(),
            format!("a fixed parameter can only be set before {exit}")
        );
    }
}

#[test]
fn table_checks_names_and_references() {
    static OK: [VariableSpec; 3] = [
        VariableSpec::real(0, "stage1.meshForce", "").output(),
        VariableSpec::integer(0, "bearing[3].count", "").output(),
        VariableSpec::real(1, "_x.y[1,2]", "").output(),
    ];
    assert!(validate_table(&OK).is_ok());
    let dup = [
        VariableSpec::real(0, "a", "").output(),
        VariableSpec::real(0, "b", "").output(),
    ];
    assert!(validate_table(&dup)
        .unwrap_err()
        .contains("value reference 0"));
    for bad in ["1a", "a..b", "a[", "a[x]", "a b", "a[1]b"] {
        let t = [VariableSpec::real(0, bad, "").output()];
        assert!(validate_table(&t).is_err(), "{bad}");
    }
}

#[test]
fn lookup_names_the_wrong_type() {
    static T: [VariableSpec; 2] = [
        VariableSpec::real(0, "x", "").output(),
        VariableSpec::integer(5, "n", "").output(),
    ];
    let idx = VariableIndex::new(&T);
    assert_eq!(idx.lookup(VarType::Real, 0).unwrap().name, "x");
    let e = idx.lookup(VarType::Real, 5).unwrap_err();
    assert!(e.contains("value reference 5") && e.contains("'n'"), "{e}");
    let e = idx.lookup(VarType::Real, 9).unwrap_err();
    assert!(e.contains("unknown value reference 9"), "{e}");
}
