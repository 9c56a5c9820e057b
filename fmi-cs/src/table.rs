//! The building blocks of a model's one variable table, shared by every FMU of the workspace:
//! a row ([`TableVar`]) binds a [`VariableSpec`] (what the model descriptions say) to where
//! the model keeps the value (its own binding type, e.g. a parameter, an input, an output).
//! Value references are the table positions ([`numbered`]); the specs alone ([`specs`]) are
//! what [`crate::CoSimModel::variables`] returns. The lookups and the get/set rules that do
//! not depend on the model are here too: the row of a value reference and type, the start
//! values, outputs are read from the model and never set.

use crate::variables::Value;
use crate::{Causality, ModelError, Start, ValueRef, VarType, VariableSpec};

/// One row of a variable table: the FMI variable and where its value lives (`B`, the model's
/// binding type).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableVar<B> {
    pub spec: VariableSpec,
    pub bind: B,
}

impl<B: Copy> TableVar<B> {
    /// A Real variable with a unit and a start value: a fixed parameter
    /// (`causality` = [`Causality::Parameter`]) or an input (any other causality; continuous).
    /// The value reference is 0 until [`numbered`].
    pub const fn real(
        causality: Causality,
        name: &'static str,
        unit: &'static str,
        start: f64,
        description: &'static str,
        bind: B,
    ) -> Self {
        let spec = VariableSpec::real(0, name, description);
        let spec = match causality {
            Causality::Parameter => spec.parameter(),
            _ => spec.input(),
        };
        TableVar {
            spec: spec.start_real(start).unit(unit),
            bind,
        }
    }

    /// A Real output with a unit.
    pub const fn real_output(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        bind: B,
    ) -> Self {
        let spec = VariableSpec::real(0, name, description).output();
        TableVar {
            spec: spec.unit(unit),
            bind,
        }
    }

    /// A Boolean output.
    pub const fn boolean_output(name: &'static str, description: &'static str, bind: B) -> Self {
        let spec = VariableSpec::boolean(0, name, description).output();
        TableVar { spec, bind }
    }

    /// An Integer output without a unit (states and counts).
    pub const fn integer_output(name: &'static str, description: &'static str, bind: B) -> Self {
        let spec = VariableSpec::integer(0, name, description).output();
        TableVar { spec, bind }
    }

    /// The spec's lower bound (in its unit).
    pub const fn min(mut self, x: f64) -> Self {
        self.spec = self.spec.min(x);
        self
    }

    /// The spec's upper bound (in its unit).
    pub const fn max(mut self, x: f64) -> Self {
        self.spec = self.spec.max(x);
        self
    }

    /// The spec's display unit.
    pub const fn display_unit(mut self, u: &'static str) -> Self {
        self.spec = self.spec.display_unit(u);
        self
    }

    /// variability = tunable: may be set between communication steps.
    pub const fn tunable(mut self) -> Self {
        self.spec = self.spec.tunable();
        self
    }
}

/// What the framework needs to know of a model's binding: whether the row is an output (its
/// value is the model's, read after each step, never set) and which one.
pub trait Binding: Copy {
    /// The model's output selector.
    type Output: Copy;
    /// The output this binding reads, if it is one.
    fn output(self) -> Option<Self::Output>;
}

/// Assigns value reference = table position.
pub const fn numbered<B: Copy, const N: usize>(mut vars: [TableVar<B>; N]) -> [TableVar<B>; N] {
    let mut i = 0;
    while i < N {
        vars[i].spec.vr = i as u32;
        i += 1;
    }
    vars
}

/// The specs alone, in table order.
pub const fn specs<B: Copy, const N: usize>(vars: [TableVar<B>; N]) -> [VariableSpec; N] {
    let mut out = [vars[0].spec; N];
    let mut i = 0;
    while i < N {
        out[i] = vars[i].spec;
        i += 1;
    }
    out
}

/// The value a variable holds before anything is set: its start value, or the type's zero
/// (0.0, 0, false, "").
pub fn start_value(spec: &VariableSpec) -> Value {
    match spec.start {
        Some(Start::Real(x)) => Value::Real(x),
        Some(Start::Integer(i)) => Value::Integer(i),
        Some(Start::Boolean(b)) => Value::Boolean(b),
        Some(Start::String(s)) => Value::String(s.to_string()),
        None => match spec.var_type {
            VarType::Real => Value::Real(0.0),
            VarType::Integer => Value::Integer(0),
            VarType::Boolean => Value::Boolean(false),
            VarType::String => Value::String(String::new()),
        },
    }
}

/// The start values of a whole table, index = value reference.
pub fn start_values<B>(table: &[TableVar<B>]) -> Vec<Value> {
    table.iter().map(|v| start_value(&v.spec)).collect()
}

/// A stored Real value (NaN for a value of another type).
pub fn real_of(v: &Value) -> f64 {
    match v {
        Value::Real(x) => *x,
        _ => f64::NAN,
    }
}

/// The row of value reference `vr` when it has type `ty`; otherwise the error an importer
/// gets for an unknown value reference of that type.
pub fn entry<B>(
    table: &'static [TableVar<B>],
    ty: VarType,
    vr: ValueRef,
) -> Result<&'static TableVar<B>, ModelError> {
    by_vr(table, vr)
        .filter(|v| v.spec.var_type == ty)
        .ok_or_else(|| ModelError::unknown_vr(ty, vr))
}

/// Refuses to set an output (naming it).
pub fn settable<B: Binding>(var: &TableVar<B>) -> Result<(), ModelError> {
    match var.bind.output() {
        Some(_) => Err(ModelError::new(format!(
            "{} is an output",
            var.spec.label()
        ))),
        None => Ok(()),
    }
}

/// The Real value of `vr`: the model's `output` for an output row, the stored value
/// otherwise.
pub fn get_real<B: Binding>(
    table: &'static [TableVar<B>],
    values: &[Value],
    vr: ValueRef,
    output: impl FnOnce(B::Output) -> f64,
) -> Result<f64, ModelError> {
    let var = entry(table, VarType::Real, vr)?;
    Ok(match var.bind.output() {
        Some(o) => output(o),
        None => real_of(&values[vr as usize]),
    })
}

/// The Boolean value of `vr`: the model's `output` (!= 0) for an output row, the stored value
/// otherwise.
pub fn get_boolean<B: Binding>(
    table: &'static [TableVar<B>],
    values: &[Value],
    vr: ValueRef,
    output: impl FnOnce(B::Output) -> f64,
) -> Result<bool, ModelError> {
    let var = entry(table, VarType::Boolean, vr)?;
    Ok(match (var.bind.output(), &values[vr as usize]) {
        (Some(o), _) => output(o) != 0.0,
        (None, Value::Boolean(b)) => *b,
        _ => return Err(ModelError::unknown_vr(VarType::Boolean, vr)),
    })
}

/// The row of value reference `vr`.
pub fn by_vr<B>(table: &[TableVar<B>], vr: ValueRef) -> Option<&TableVar<B>> {
    table.get(vr as usize)
}

/// The row named `name`.
pub fn by_name<'t, B>(table: &'t [TableVar<B>], name: &str) -> Option<&'t TableVar<B>> {
    table.iter().find(|v| v.spec.name == name)
}

/// The rules every model's table keeps, for its unit test: the specs pass the description
/// rules ([`crate::variables::validate_table`]), value references are the table positions,
/// `specs` is the table's specs in order, every variable has a description, and a row is bound
/// to a model output (`is_output`) exactly when its causality is output. The first broken
/// rule, naming the variable.
pub fn check_rows<B>(
    table: &[TableVar<B>],
    specs: &[VariableSpec],
    is_output: impl Fn(&B) -> bool,
) -> Result<(), String> {
    crate::variables::validate_table(specs)?;
    if table.len() != specs.len() {
        return Err(format!("{} rows but {} specs", table.len(), specs.len()));
    }
    for (i, (v, s)) in table.iter().zip(specs).enumerate() {
        let name = v.spec.name;
        if v.spec.vr as usize != i {
            return Err(format!("{name}: value reference {} at row {i}", v.spec.vr));
        }
        if v.spec != *s {
            return Err(format!("{name}: row {i} differs from the spec list"));
        }
        if v.spec.description.is_empty() {
            return Err(format!("{name}: no description"));
        }
        if is_output(&v.bind) != (v.spec.causality == Causality::Output) {
            return Err(format!(
                "{name}: causality {:?} but bound {} a model output",
                v.spec.causality,
                if is_output(&v.bind) { "to" } else { "not to" }
            ));
        }
    }
    Ok(())
}

/// Counts by causality: (parameters, inputs, outputs).
pub fn counts<B>(table: &[TableVar<B>]) -> (usize, usize, usize) {
    let n = |c| table.iter().filter(|v| v.spec.causality == c).count();
    (
        n(Causality::Parameter),
        n(Causality::Input),
        n(Causality::Output),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, Copy, PartialEq)]
    enum Bind {
        In,
        Out,
    }

    fn table() -> [TableVar<Bind>; 2] {
        numbered([
            TableVar::real(Causality::Input, "u", "N", 0.0, "input", Bind::In),
            TableVar::real_output("y", "m", "output", Bind::Out),
        ])
    }

    #[test]
    fn check_rows_names_the_broken_rule_and_variable() {
        let is_out = |b: &Bind| *b == Bind::Out;
        let t = table();
        assert_eq!(check_rows(&t, &specs(t), is_out), Ok(()));
        let mut wrong_bind = table();
        wrong_bind[1].bind = Bind::In;
        let e = check_rows(&wrong_bind, &specs(wrong_bind), is_out).unwrap_err();
        assert!(e.starts_with("y: causality Output but bound not to"), "{e}");
        let mut renumbered = table();
        renumbered[0].spec.vr = 5;
        let e = check_rows(&renumbered, &specs(table()), is_out).unwrap_err();
        assert!(e.contains("u: value reference 5 at row 0"), "{e}");
        let e = check_rows(&t, &specs(t)[..1], is_out).unwrap_err();
        assert_eq!(e, "2 rows but 1 specs");
    }
}
