//! The variable table: one [`VariableSpec`] per FMI scalar variable. The same table drives
//! value-reference lookup, the set/get rules of the layer, FMU-state snapshots and the
//! `<ModelVariables>` part of `modelDescription.xml` (FMI 2.0.5, section 2.2.7).

use std::collections::HashMap;
use std::fmt;

use crate::description::Standard;
use crate::machine::Function;

/// Where in the FMI life cycle a set call happens; the layer has already checked that the
/// variable may be set in it ([`VariableSpec::check_settable`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After `fmi2Instantiate` / `fmi2Reset`, before `fmi2EnterInitializationMode`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// Between communication steps (inputs and tunable parameters only).
    Step,
}

/// An FMI 2.0 value reference. Unique per base type (a Real and an Integer may share one).
pub type ValueRef = u32;

/// The FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    /// The element name in `modelDescription.xml`.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// `causality` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// `variability` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// A `start` value in the table (static, so that the table can be a `const`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

impl Start {
    pub fn var_type(self) -> VarType {
        match self {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
        }
    }
}

/// A variable value at run time (FMU-state snapshots).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }

    /// Equality that distinguishes every bit of a Real (NaN equals itself, 0 != -0).
    pub fn same_bits(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
            _ => self == other,
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x:e}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => write!(f, "{s:?}"),
        }
    }
}

/// One scalar variable: everything `modelDescription.xml` says about it.
///
/// Build it with the `const` builders, e.g.
/// `VariableSpec::real(0, "input.torque", "Input torque").input().start_real(0.0).unit("N.m")`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VariableSpec {
    /// Structured name, e.g. `stage1.meshForce` or `bearing[3].force.y`.
    pub name: &'static str,
    pub vr: ValueRef,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: the attribute is omitted (the spec default applies, see [`Self::effective_initial`]).
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    pub description: &'static str,
    /// `declaredType` (a `SimpleType` name in `TypeDefinitions`).
    pub declared_type: Option<&'static str>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// Inclusive bounds (Real and Integer). Values set from outside are checked against them.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl VariableSpec {
    const fn base(
        vr: ValueRef,
        name: &'static str,
        description: &'static str,
        ty: VarType,
    ) -> Self {
        VariableSpec {
            name,
            vr,
            var_type: ty,
            causality: Causality::Local,
            variability: match ty {
                VarType::Real => Variability::Continuous,
                _ => Variability::Discrete,
            },
            initial: None,
            start: None,
            description,
            declared_type: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
        }
    }

    /// A Real local, continuous variable (change with the builders below).
    pub const fn real(vr: ValueRef, name: &'static str, description: &'static str) -> Self {
        Self::base(vr, name, description, VarType::Real)
    }
    /// An Integer local, discrete variable.
    pub const fn integer(vr: ValueRef, name: &'static str, description: &'static str) -> Self {
        Self::base(vr, name, description, VarType::Integer)
    }
    /// A Boolean local, discrete variable.
    pub const fn boolean(vr: ValueRef, name: &'static str, description: &'static str) -> Self {
        Self::base(vr, name, description, VarType::Boolean)
    }
    /// A String local, discrete variable.
    pub const fn string(vr: ValueRef, name: &'static str, description: &'static str) -> Self {
        Self::base(vr, name, description, VarType::String)
    }

    /// causality = input (variability stays continuous for Real, discrete otherwise).
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self
    }
    /// causality = output.
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self
    }
    /// causality = parameter, variability = fixed (set before initialisation only).
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self
    }
    /// causality = calculatedParameter, variability = fixed.
    pub const fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self
    }
    /// variability = tunable (use after [`Self::parameter`]).
    pub const fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }
    /// variability = discrete.
    pub const fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    /// variability = constant.
    pub const fn constant(mut self) -> Self {
        self.variability = Variability::Constant;
        self
    }
    /// causality = independent (the time variable; Real only, no start).
    pub const fn independent(mut self) -> Self {
        self.causality = Causality::Independent;
        self.variability = Variability::Continuous;
        self
    }
    pub const fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }
    pub const fn start(mut self, start: Start) -> Self {
        self.start = Some(start);
        self
    }
    pub const fn start_real(self, x: f64) -> Self {
        self.start(Start::Real(x))
    }
    pub const fn start_integer(self, i: i32) -> Self {
        self.start(Start::Integer(i))
    }
    pub const fn start_boolean(self, b: bool) -> Self {
        self.start(Start::Boolean(b))
    }
    pub const fn start_string(self, s: &'static str) -> Self {
        self.start(Start::String(s))
    }
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    pub const fn display_unit(mut self, unit: &'static str) -> Self {
        self.display_unit = Some(unit);
        self
    }
    pub const fn declared_type(mut self, name: &'static str) -> Self {
        self.declared_type = Some(name);
        self
    }
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    /// `'name' (Real vr 3)`, for messages.
    pub fn label(&self) -> String {
        format!("'{}' ({} vr {})", self.name, self.var_type.name(), self.vr)
    }

    /// The `initial` that applies: the explicit one, else the spec default for the
    /// (causality, variability) pair; `None` where `initial` is not allowed (inputs, independent).
    pub fn effective_initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        match (self.causality, self.variability) {
            (Causality::Input, _) | (Causality::Independent, _) => None,
            (_, Variability::Constant) | (Causality::Parameter, _) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        }
    }

    /// Checks this entry against the rules of FMI 2.0.5 section 2.2.7: legal
    /// (causality, variability, initial) combination, start present exactly where required and of
    /// the right type, continuous only for Real, min <= start <= max.
    pub fn validate(&self) -> Result<(), String> {
        use Causality as C;
        use Variability as V;
        let who = self.label();
        let legal = match self.variability {
            V::Constant => matches!(self.causality, C::Output | C::Local),
            V::Fixed | V::Tunable => matches!(
                self.causality,
                C::Parameter | C::CalculatedParameter | C::Local
            ),
            V::Discrete => matches!(self.causality, C::Input | C::Output | C::Local),
            V::Continuous => matches!(
                self.causality,
                C::Input | C::Output | C::Local | C::Independent
            ),
        };
        if !legal {
            return Err(format!(
                "{who}: causality {} with variability {} is not a legal combination (FMI 2.0 table 2.2.7)",
                self.causality.name(),
                self.variability.name()
            ));
        }
        if self.variability == V::Continuous && self.var_type != VarType::Real {
            return Err(format!("{who}: only Real variables may be continuous"));
        }
        // Allowed `initial` values per combination (cases A..G of the spec).
        let allowed: &[Initial] = match (self.causality, self.variability) {
            (_, V::Constant) | (C::Parameter, _) => &[Initial::Exact],
            (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => {
                &[Initial::Calculated, Initial::Approx]
            }
            (C::Input, _) | (C::Independent, _) => &[],
            _ => &[Initial::Calculated, Initial::Exact, Initial::Approx],
        };
        if let Some(i) = self.initial {
            if !allowed.contains(&i) {
                return Err(format!(
                    "{who}: initial = {} is not allowed for causality {} / variability {}",
                    i.name(),
                    self.causality.name(),
                    self.variability.name()
                ));
            }
        }
        let needs_start = self.causality == C::Input
            || matches!(
                self.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            );
        match (needs_start, self.start) {
            (true, None) => {
                return Err(format!(
                    "{who}: a start value is required (input, or initial exact/approx)"
                ))
            }
            (false, Some(_)) => {
                return Err(format!(
                    "{who}: a start value is not allowed (initial calculated, or independent)"
                ))
            }
            _ => {}
        }
        if let Some(start) = self.start {
            if start.var_type() != self.var_type {
                return Err(format!(
                    "{who}: start value is of type {}",
                    start.var_type().name()
                ));
            }
        }
        if (self.min.is_some() || self.max.is_some())
            && !matches!(self.var_type, VarType::Real | VarType::Integer)
        {
            return Err(format!("{who}: min/max apply to Real and Integer only"));
        }
        if let (Some(lo), Some(hi)) = (self.min, self.max) {
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(format!(
                    "{who}: requires min <= max, got min = {lo}, max = {hi}"
                ));
            }
        }
        let start_number = match self.start {
            Some(Start::Real(x)) => Some(x),
            Some(Start::Integer(i)) => Some(f64::from(i)),
            _ => None,
        };
        if let Some(x) = start_number {
            if !x.is_finite() {
                return Err(format!("{who}: start value must be finite, got {x}"));
            }
            self.check_range(x)
                .map_err(|rule| format!("{who}: start value {rule}"))?;
        }
        if self.unit.is_some() && self.var_type != VarType::Real {
            return Err(format!("{who}: unit applies to Real only"));
        }
        if self.display_unit.is_some() && self.unit.is_none() {
            return Err(format!("{who}: displayUnit requires a unit"));
        }
        Ok(())
    }

    /// `Err(rule)` when `x` lies outside `[min, max]`.
    pub fn check_range(&self, x: f64) -> Result<(), String> {
        if let Some(lo) = self.min {
            if x < lo {
                return Err(format!("{x} is below min = {lo}"));
            }
        }
        if let Some(hi) = self.max {
            if x > hi {
                return Err(format!("{x} is above max = {hi}"));
            }
        }
        Ok(())
    }

    /// Whether fmi2Set* may change this variable in `phase` (FMI 2.0.5 section 2.2.7,
    /// "fmi2SetXXX can be called on ..."). `Err` states the rule, naming the functions in the
    /// words of `standard` (`fmi3ExitInitializationMode` through FMI 3).
    ///
    /// Inputs are also accepted before initialisation (as FMI 3 states explicitly and most
    /// importers assume).
    pub fn check_settable(&self, phase: Phase, standard: Standard) -> Result<(), String> {
        if self.variability == Variability::Constant {
            return Err("a constant cannot be set".into());
        }
        if self.causality == Causality::Input {
            return Ok(());
        }
        let initial = self.effective_initial();
        match phase {
            Phase::Instantiated => {
                if matches!(initial, Some(Initial::Exact | Initial::Approx)) {
                    Ok(())
                } else {
                    Err(format!(
                        "a {} {} with initial = calculated cannot be set",
                        self.variability.name(),
                        self.causality.name()
                    ))
                }
            }
            Phase::Initialization => {
                if initial == Some(Initial::Exact) {
                    Ok(())
                } else {
                    Err(format!(
                        "only inputs and variables with initial = exact can be set in initialization mode \
                         (this is a {} {})",
                        self.variability.name(),
                        self.causality.name()
                    ))
                }
            }
            Phase::Step => {
                if self.causality == Causality::Parameter
                    && self.variability == Variability::Tunable
                {
                    Ok(())
                } else if self.causality == Causality::Parameter {
                    Err(format!(
                        "a fixed parameter can only be set before {}",
                        Function::ExitInitializationMode.name_in(standard)
                    ))
                } else {
                    Err(format!(
                        "only inputs and tunable parameters can be set after initialization (this is a {} {})",
                        self.variability.name(),
                        self.causality.name()
                    ))
                }
            }
        }
    }
}

/// Checks a whole table: every entry ([`VariableSpec::validate`]), unique names, unique
/// (type, value reference) pairs (alias variables are not supported), structured names.
pub fn validate_table(vars: &[VariableSpec]) -> Result<(), String> {
    let mut names = HashMap::new();
    let mut refs = HashMap::new();
    for v in vars {
        v.validate()?;
        check_name(v.name).map_err(|rule| format!("variable name '{}': {rule}", v.name))?;
        if names.insert(v.name, v.vr).is_some() {
            return Err(format!("variable name '{}' appears twice", v.name));
        }
        if let Some(other) = refs.insert((v.var_type, v.vr), v.name) {
            return Err(format!(
                "{} value reference {} is used by both '{other}' and '{}'",
                v.var_type.name(),
                v.vr,
                v.name
            ));
        }
    }
    Ok(())
}

/// Structured naming (`variableNamingConvention="structured"`), restricted to plain
/// identifiers: `ident ('[' digits (',' digits)* ']')* ('.' ...)*`.
fn check_name(name: &str) -> Result<(), String> {
    if name.is_empty() {
        return Err("must not be empty".into());
    }
    for part in name.split('.') {
        let (ident, mut rest) = match part.find('[') {
            Some(i) => part.split_at(i),
            None => (part, ""),
        };
        let mut chars = ident.chars();
        match chars.next() {
            Some(c) if c.is_ascii_alphabetic() || c == '_' => {}
            _ => return Err(format!("segment '{part}' must start with a letter or '_'")),
        }
        if !chars.all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!(
                "segment '{part}' may contain only letters, digits and '_'"
            ));
        }
        while !rest.is_empty() {
            let close = rest
                .find(']')
                .ok_or_else(|| format!("segment '{part}' has an unclosed '['"))?;
            let inside = &rest[1..close];
            let ok = !inside.is_empty()
                && inside
                    .split(',')
                    .all(|i| !i.is_empty() && i.bytes().all(|b| b.is_ascii_digit()));
            if !ok || !rest.starts_with('[') {
                return Err(format!("segment '{part}' has a malformed index"));
            }
            rest = &rest[close + 1..];
        }
    }
    Ok(())
}

/// Lookup from (type, value reference) to the table entry.
#[derive(Clone, Debug)]
pub struct VariableIndex {
    vars: &'static [VariableSpec],
    map: HashMap<(VarType, ValueRef), usize>,
}

impl VariableIndex {
    pub fn new(vars: &'static [VariableSpec]) -> Self {
        let map = vars
            .iter()
            .enumerate()
            .map(|(i, v)| ((v.var_type, v.vr), i))
            .collect();
        VariableIndex { vars, map }
    }

    pub fn vars(&self) -> &'static [VariableSpec] {
        self.vars
    }

    /// The entry for `vr` of type `ty`; the error names the vr and, when it belongs to a
    /// variable of another type, that variable.
    pub fn lookup(&self, ty: VarType, vr: ValueRef) -> Result<&'static VariableSpec, String> {
        if let Some(&i) = self.map.get(&(ty, vr)) {
            return Ok(&self.vars[i]);
        }
        let others: Vec<String> = self
            .vars
            .iter()
            .filter(|v| v.vr == vr)
            .map(|v| v.label())
            .collect();
        if others.is_empty() {
            Err(format!(
                "unknown value reference {vr} (no {} variable has it)",
                ty.name()
            ))
        } else {
            Err(format!(
                "value reference {vr} is not of type {} (it is {})",
                ty.name(),
                others.join(", ")
            ))
        }
    }
}

/// FNV-1a 64 over what identifies an FMU's interface: the names, value references, types,
/// causalities and variabilities of its variables, in table order. A model keeps the
/// fingerprint its GUID (FMI 2) / instantiation token (FMI 3) was made for beside the GUID, and
/// a test compares the two, so that a changed table cannot keep its old GUID.
pub fn table_fingerprint<'a>(specs: impl IntoIterator<Item = &'a VariableSpec>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for s in specs {
        eat(s.name.as_bytes());
        eat(&s.vr.to_le_bytes());
        eat(s.var_type.name().as_bytes());
        eat(s.causality.name().as_bytes());
        eat(s.variability.name().as_bytes());
        eat(b";");
    }
    h
}

#[cfg(test)]
#[path = "variables_tests.rs"]
mod tests;
