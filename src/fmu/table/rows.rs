//! The row builders of the generated variable table ([`Rows`]): one method per kind of row
//! (Real with a unit, ratio, count, flag, choice parameters bound to a configuration key,
//! array elements; inputs; outputs). A parameter's start value is the value at its key in the
//! system's configuration, so the table states the file's values. Names, keys and
//! descriptions are stored once per text ([`super::intern::intern`]).

use super::intern::intern;
use super::{Bind, Input, Output, Var};
use crate::error::{Error, Result};
use crate::fmi::{Causality, VariableSpec};
use toml::Value;

/// The rows of a table being generated, and the configuration they read start values from.
pub(super) struct Rows<'t> {
    /// The system's configuration as a TOML tree (every key present).
    tree: &'t Value,
    /// The rows so far, in value-reference order.
    pub(super) vars: Vec<Var>,
}

impl<'t> Rows<'t> {
    pub(super) fn new(tree: &'t Value) -> Rows<'t> {
        Rows {
            tree,
            vars: Vec::new(),
        }
    }

    pub(super) fn push(&mut self, v: Var) {
        self.vars.push(v);
    }

    /// The value at dotted `key` of the configuration; a part of the key may name an item of
    /// an array of tables by its `name` (`meshes.NAME.field`) or an element of an array by its
    /// 0-based index (`shafts.NAME.sections[0].length_m`), as `--set` addresses them.
    fn at(&self, key: &str) -> Result<&'t Value> {
        self.find(key).ok_or_else(|| {
            Error::Config(format!(
                "the FMU's variable table binds {key}, which the configuration does not have"
            ))
        })
    }

    /// The value at `key` ([`Self::at`]), `None` where the configuration does not write it.
    fn find(&self, key: &str) -> Option<&'t Value> {
        let mut v = self.tree;
        for part in key.split('.') {
            let (field, index) = match part.strip_suffix(']').and_then(|p| p.split_once('[')) {
                Some((f, i)) => (f, Some(i.parse::<usize>().ok()?)),
                None => (part, None),
            };
            let item = match v {
                Value::Array(items) => items
                    .iter()
                    .find(|i| i.get("name").and_then(Value::as_str) == Some(field)),
                _ => None,
            };
            v = item.or_else(|| v.get(field))?;
            if let Some(i) = index {
                v = v.as_array()?.get(i)?;
            }
        }
        Some(v)
    }

    /// Whether the configuration writes `key`.
    pub(super) fn has(&self, key: &str) -> bool {
        self.find(key).is_some()
    }

    fn number(&self, key: &str, v: &Value) -> Result<f64> {
        match v {
            Value::Float(x) => Ok(*x),
            Value::Integer(i) => Ok(*i as f64),
            other => Err(Error::Config(format!(
                "{key}: a number expected for the FMU's table, the configuration has {other}"
            ))),
        }
    }

    fn real_start(&self, key: &str) -> Result<f64> {
        self.number(key, self.at(key)?)
    }

    /// Element `i` of the array at `key`; 0 beyond its end (unused harmonics).
    fn element(&self, key: &str, i: usize) -> Result<f64> {
        match self.at(key)? {
            Value::Array(a) => a.get(i).map_or(Ok(0.0), |v| self.number(key, v)),
            other => Err(Error::Config(format!(
                "{key}: an array expected for the FMU's table, the configuration has {other}"
            ))),
        }
    }

    fn integer(&self, key: &str, v: &Value) -> Result<i32> {
        match v {
            Value::Integer(i) => i32::try_from(*i).map_err(|_| {
                Error::invalid(
                    key,
                    i,
                    "must fit an FMI Integer (at most 2147483647) in an FMU",
                )
            }),
            other => Err(Error::Config(format!(
                "{key}: an integer expected for the FMU's table, the configuration has {other}"
            ))),
        }
    }

    /// Fixed Real parameter with a unit, bound to configuration key `key`.
    pub(super) fn real(&self, name: &str, key: &str, unit: &str, d: &str) -> Result<Var> {
        Ok(Var::real(
            Causality::Parameter,
            intern(name),
            intern(unit),
            self.real_start(key)?,
            intern(d),
            Bind::Config(intern(key)),
        ))
    }

    /// Fixed Real parameter with a unit at a key the file may leave out, whose value is then
    /// `default` (a zero the file does not write: a profile shift, an inner diameter).
    pub(super) fn real_or(
        &self,
        name: &str,
        key: &str,
        unit: &str,
        default: f64,
        d: &str,
    ) -> Result<Var> {
        let start = match self.find(key) {
            Some(v) => self.number(key, v)?,
            None => default,
        };
        Ok(Var::real(
            Causality::Parameter,
            intern(name),
            intern(unit),
            start,
            intern(d),
            Bind::Config(intern(key)),
        ))
    }

    /// Fixed dimensionless Real parameter at a key the file may leave out ([`Self::real_or`]).
    pub(super) fn ratio_or(&self, name: &str, key: &str, default: f64, d: &str) -> Result<Var> {
        let start = match self.find(key) {
            Some(v) => self.number(key, v)?,
            None => default,
        };
        Ok(Var {
            spec: VariableSpec::real(0, intern(name), intern(d))
                .parameter()
                .start_real(start),
            bind: Bind::Config(intern(key)),
        })
    }

    /// Fixed Real parameter with a unit at a key the file may leave out for the build to
    /// derive (a gear's mass from its disc, the ISO backlash of a pair): the file's value when
    /// written, else `derived`, then bound with [`Bind::ConfigDerived`] (written onto the key
    /// only when set to another value).
    pub(super) fn derived(
        &self,
        name: &str,
        key: &str,
        unit: &str,
        derived: f64,
        d: &str,
    ) -> Result<Var> {
        if self.has(key) {
            return self.real(name, key, unit, d);
        }
        Ok(Var::real(
            Causality::Parameter,
            intern(name),
            intern(unit),
            derived,
            intern(d),
            Bind::ConfigDerived(intern(key)),
        ))
    }

    /// Fixed dimensionless Real parameter.
    pub(super) fn ratio(&self, name: &str, key: &str, d: &str) -> Result<Var> {
        Ok(Var {
            spec: VariableSpec::real(0, intern(name), intern(d))
                .parameter()
                .start_real(self.real_start(key)?),
            bind: Bind::Config(intern(key)),
        })
    }

    /// Fixed Integer parameter (counts and node numbers).
    pub(super) fn count(&self, name: &str, key: &str, d: &str) -> Result<Var> {
        let start = self.integer(key, self.at(key)?)?;
        Ok(Var {
            spec: VariableSpec::integer(0, intern(name), intern(d))
                .parameter()
                .start_integer(start),
            bind: Bind::Config(intern(key)),
        })
    }

    /// Fixed Integer parameter that is element `i` of the array at `key`.
    pub(super) fn count_at(&self, name: &str, key: &str, i: usize, d: &str) -> Result<Var> {
        let start = match self.at(key)? {
            Value::Array(a) => match a.get(i) {
                Some(v) => self.integer(key, v)?,
                None => 0,
            },
            other => {
                return Err(Error::Config(format!(
                    "{key}: an array expected for the FMU's table, the configuration has {other}"
                )))
            }
        };
        Ok(Var {
            spec: VariableSpec::integer(0, intern(name), intern(d))
                .parameter()
                .start_integer(start),
            bind: Bind::ConfigArray(intern(key), i),
        })
    }

    /// Fixed Real parameter that is element `i` of the array at `key`.
    pub(super) fn real_at(
        &self,
        name: &str,
        key: &str,
        i: usize,
        unit: &str,
        d: &str,
    ) -> Result<Var> {
        Ok(Var::real(
            Causality::Parameter,
            intern(name),
            intern(unit),
            self.element(key, i)?,
            intern(d),
            Bind::ConfigArray(intern(key), i),
        ))
    }

    /// Fixed Boolean parameter.
    pub(super) fn flag(&self, name: &str, key: &str, d: &str) -> Result<Var> {
        let start = match self.at(key)? {
            Value::Boolean(b) => *b,
            other => {
                return Err(Error::Config(format!(
                    "{key}: a boolean expected for the FMU's table, the configuration has {other}"
                )))
            }
        };
        Ok(Var {
            spec: VariableSpec::boolean(0, intern(name), intern(d))
                .parameter()
                .start_boolean(start),
            bind: Bind::Config(intern(key)),
        })
    }

    /// Fixed String parameter (a choice or a file name).
    pub(super) fn choice(&self, name: &str, key: &str, d: &str) -> Result<Var> {
        let start = match self.at(key)? {
            Value::String(s) => intern(s),
            other => {
                return Err(Error::Config(format!(
                    "{key}: a string expected for the FMU's table, the configuration has {other}"
                )))
            }
        };
        Ok(Var {
            spec: VariableSpec::string(0, intern(name), intern(d))
                .parameter()
                .start_string(start),
            bind: Bind::Config(intern(key)),
        })
    }
}

/// Real input with a unit and a start value.
pub(super) fn input(name: &str, which: Input, unit: &str, start: f64, d: &str) -> Var {
    Var::real(
        Causality::Input,
        intern(name),
        intern(unit),
        start,
        intern(d),
        Bind::Input(which),
    )
}

/// Integer output without a unit (states and counts).
pub(super) fn output_integer(name: &str, which: Output, d: &str) -> Var {
    Var::integer_output(intern(name), intern(d), Bind::Output(which))
}

/// Real output with a unit.
pub(super) fn output(name: &str, which: Output, unit: &str, d: &str) -> Var {
    Var::real_output(intern(name), intern(unit), intern(d), Bind::Output(which))
}

/// Boolean output.
pub(super) fn output_boolean(name: &str, which: Output, d: &str) -> Var {
    Var {
        spec: VariableSpec::boolean(0, intern(name), intern(d)).output(),
        bind: Bind::Output(which),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Keys reach table fields and items of arrays of tables by name.
    #[test]
    fn keys_reach_fields_and_named_items() {
        let tree: Value = toml::from_str(
            "[load]\nx = 2.5\n[[meshes]]\nname = \"a\"\nk = 1.0\n[[meshes]]\nname = \"b\"\nk = 3\n",
        )
        .unwrap();
        let r = Rows::new(&tree);
        assert_eq!(r.real_start("load.x").unwrap(), 2.5);
        assert_eq!(r.real_start("meshes.b.k").unwrap(), 3.0);
        let e = r.real_start("meshes.c.k").unwrap_err().to_string();
        assert!(e.contains("meshes.c.k"), "{e}");
        let tree: Value =
            toml::from_str("[[shafts]]\nname = \"s\"\nsections = [{ l = 1.0 }, { l = 2.5 }]\n")
                .unwrap();
        let r = Rows::new(&tree);
        assert_eq!(r.real_start("shafts.s.sections[1].l").unwrap(), 2.5);
        assert!(!r.has("shafts.s.sections[2].l") && !r.has("shafts.s.sections[x].l"));
        let v = r
            .derived("a", "shafts.s.sections[0].m", "kg", 3.0, "")
            .unwrap();
        assert_eq!(v.bind, Bind::ConfigDerived("shafts.s.sections[0].m"));
        let v = r
            .derived("a", "shafts.s.sections[0].l", "m", 3.0, "")
            .unwrap();
        assert_eq!(v.bind, Bind::Config("shafts.s.sections[0].l"));
        assert_eq!(v.spec.start, Some(crate::fmi::Start::Real(1.0)));
    }
}
