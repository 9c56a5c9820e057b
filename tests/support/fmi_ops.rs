//! Random FMI calls from bytes: [`decode`] turns arbitrary bytes into a sequence of [`Op`]s,
//! the standard-neutral operations that `tests/support/fmi_driver.rs` runs through either
//! standard (shared by the property test `tests/fmi_sequences.rs` and the fuzz target
//! `fuzz/fuzz_targets/fmi_calls.rs`).

use gearbox::fmi::{Causality, Start, VarType, LOG_CATEGORIES};

/// The rows of the instances' variable table (the system of `in_process::system`).
fn vars() -> &'static [gearbox::fmu::table::Var] {
    &super::in_process::system().table.vars
}

/// Reads numbers from the front of a byte string; zeros once it is used up.
pub struct Bytes<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(b: &'a [u8]) -> Self {
        Bytes { b, at: 0 }
    }
    pub fn done(&self) -> bool {
        self.at >= self.b.len()
    }
    pub fn u8(&mut self) -> u8 {
        let x = self.b.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        x
    }
    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    pub fn f64_raw(&mut self) -> f64 {
        let mut a = [0u8; 8];
        for x in &mut a {
            *x = self.u8();
        }
        f64::from_le_bytes(a)
    }
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
}

/// How many functions [`Op::NullComponent`] picks from (the driver's list per standard).
pub const NULL_COMPONENT_CALLS: usize = 12;

/// The type of a get/set call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
    String,
}

/// A value for a set call.
#[derive(Clone, Debug, PartialEq)]
pub enum Val {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// How `fmi2DoStep` picks its communication point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TimeArg {
    /// The FMU's own time.
    Exact,
    /// The FMU's time plus this offset, s.
    Offset(f64),
    /// This value, s.
    Absolute(f64),
}

/// The status queries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusFn {
    Status,
    Real,
    Integer,
    Boolean,
    String,
}

/// One FMI call with its arguments, in FMI 2.0 terms; the driver maps each onto FMI 3.0
/// (the experiment onto `fmi3EnterInitializationMode`, the status queries onto reading the
/// independent variable `time`, `fmi2CancelStep` onto `fmi3EnterEventMode`, which this FMU never
/// allows either).
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    SetDebugLogging {
        on: bool,
        categories: Vec<String>,
    },
    SetupExperiment {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInit,
    ExitInit,
    /// The call that moves the modelled state on: EnterInit, ExitInit, DoStep at the FMU
    /// time with this size, or Reset (from Terminated / Error).
    Next {
        h: f64,
    },
    Terminate,
    Reset,
    DoStep {
        t: TimeArg,
        h: f64,
    },
    /// `null`: pass NULL arrays with the count of `vrs`.
    Get {
        ty: Ty,
        vrs: Vec<u32>,
        null: bool,
    },
    Set {
        ty: Ty,
        vrs: Vec<u32>,
        values: Vec<Val>,
        null: bool,
    },
    GetState {
        slot: usize,
    },
    SetState {
        slot: usize,
    },
    FreeState {
        slot: usize,
    },
    /// Serialise slot `from`, optionally flip one byte (index, xor mask != 0) or cut the tail,
    /// and deserialise into slot `to`.
    RoundTrip {
        from: usize,
        to: usize,
        flip: Option<(usize, u8)>,
        cut: usize,
    },
    Status {
        which: StatusFn,
        kind: i32,
    },
    CancelStep,
    DirectionalDerivative,
    /// Function `i` of the driver's list for the standard, with a NULL instance.
    NullComponent(usize),
}

/// Number of FMU-state slots the driver keeps.
pub const SLOTS: usize = 3;

const REAL_SPECIALS: [f64; 8] = [
    0.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e-300,
    f64::MIN_POSITIVE,
];

fn pick_vr(r: &mut Bytes, ty: Ty) -> u32 {
    let sel = r.u8();
    match sel % 16 {
        // any entry of the table (maybe of another type)
        0 => u32::from(r.u8()) % vars().len() as u32,
        // a value reference that is not in the table
        1 => vars().len() as u32 + u32::from(r.u16()),
        2 => r.u32(),
        _ => {
            // an entry of the right type; for Real mostly the three inputs
            let want = match ty {
                Ty::Real => VarType::Real,
                Ty::Integer => VarType::Integer,
                Ty::Boolean => VarType::Boolean,
                Ty::String => VarType::String,
            };
            let of_type: Vec<&gearbox::fmu::table::Var> =
                vars().iter().filter(|v| v.spec.var_type == want).collect();
            if ty == Ty::Real && sel % 16 < 12 {
                let inputs: Vec<_> = of_type
                    .iter()
                    .filter(|v| v.spec.causality == Causality::Input)
                    .collect();
                inputs[usize::from(r.u8()) % inputs.len()].spec.vr
            } else {
                of_type[usize::from(r.u8()) % of_type.len()].spec.vr
            }
        }
    }
}

fn pick_value(r: &mut Bytes, ty: Ty, vr: u32) -> Val {
    let start = vars().get(vr as usize).and_then(|v| v.spec.start);
    let sel = r.u8();
    match ty {
        Ty::Real => {
            let s = match start {
                Some(Start::Real(x)) => x,
                _ => 1.0,
            };
            Val::Real(match sel % 16 {
                0..=7 => s * (0.5 + f64::from(r.u8()) / 128.0),
                8 => s,
                9..=13 => REAL_SPECIALS[usize::from(r.u8()) % REAL_SPECIALS.len()],
                14 => -s,
                _ => r.f64_raw(),
            })
        }
        Ty::Integer => {
            let s = match start {
                Some(Start::Integer(i)) => i,
                _ => 1,
            };
            Val::Integer(match sel % 12 {
                0..=6 => s,
                7 => s + 1,
                8 => s - 1,
                9 => 0,
                10 => [i32::MIN, i32::MAX, -1, 2 * s][usize::from(r.u8()) % 4],
                _ => r.u32() as i32,
            })
        }
        Ty::Boolean => Val::Boolean(sel & 1 == 1),
        Ty::String => {
            const WORDS: [&str; 14] = [
                "speed",
                "torque",
                "auto",
                "free",
                "inertias",
                "input_held",
                "output_held",
                "paper",
                "timoshenko",
                "constant",
                "rectangular",
                "",
                "no such choice",
                "ratios",
            ];
            Val::String(match (sel % 4, start) {
                (0 | 1, Some(Start::String(s))) => s.to_string(),
                _ => WORDS[usize::from(r.u8()) % WORDS.len()].to_string(),
            })
        }
    }
}

fn pick_ty(r: &mut Bytes) -> Ty {
    match r.u8() % 8 {
        0..=4 => Ty::Real,
        5 => Ty::Integer,
        6 => Ty::Boolean,
        _ => Ty::String,
    }
}

fn pick_h(r: &mut Bytes) -> f64 {
    match r.u8() % 16 {
        0 => 0.0,
        1 => -1e-4,
        2 => [f64::NAN, f64::INFINITY, f64::NEG_INFINITY][usize::from(r.u8()) % 3],
        3 => 3.3e-5,
        4 => 1e-7,
        _ => f64::from(1 + r.u8() % 10) * 1e-5,
    }
}

/// One operation from the bytes; `None` when they are used up.
pub fn decode_one(r: &mut Bytes) -> Option<Op> {
    if r.done() {
        return None;
    }
    let code = r.u8();
    Some(match code % 32 {
        0 => Op::SetDebugLogging {
            on: r.bool(),
            categories: (0..r.u8() % 3)
                .map(|_| {
                    let i = usize::from(r.u8());
                    LOG_CATEGORIES
                        .get(i % 6)
                        .map(|c| c.name.to_string())
                        .unwrap_or_else(|| "logNothing".to_string())
                })
                .collect(),
        },
        1 => {
            let flags = r.u8();
            let start = if flags & 4 != 0 {
                REAL_SPECIALS[usize::from(r.u8()) % REAL_SPECIALS.len()]
            } else {
                f64::from(r.u8() % 4) * 0.5
            };
            Op::SetupExperiment {
                tolerance: (flags & 1 != 0)
                    .then(|| [1e-6, 0.0, -1.0, f64::NAN][usize::from(r.u8()) % 4]),
                start,
                stop: (flags & 2 != 0)
                    .then(|| start + [1.0, -1.0, f64::INFINITY, 0.0][usize::from(r.u8()) % 4]),
            }
        }
        2 => Op::EnterInit,
        3 => Op::ExitInit,
        4..=7 => Op::Next { h: pick_h(r) },
        8 => Op::Terminate,
        9 | 10 => Op::Reset,
        11..=18 => {
            let sel = r.u8();
            let t = match sel % 8 {
                0 => TimeArg::Offset([1.0, -1e-3, 1e-15, f64::NAN][usize::from(r.u8()) % 4]),
                1 => TimeArg::Absolute(r.f64_raw()),
                _ => TimeArg::Exact,
            };
            Op::DoStep { t, h: pick_h(r) }
        }
        19 | 20 => {
            let ty = pick_ty(r);
            let n = usize::from(r.u8() % 4);
            Op::Get {
                ty,
                vrs: (0..n).map(|_| pick_vr(r, ty)).collect(),
                null: r.u8() % 8 == 0,
            }
        }
        21 | 22 => {
            let ty = pick_ty(r);
            let n = usize::from(r.u8() % 3);
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(r, ty)).collect();
            let values = vrs.iter().map(|&vr| pick_value(r, ty, vr)).collect();
            Op::Set {
                ty,
                vrs,
                values,
                null: r.u8() % 8 == 0,
            }
        }
        23 | 24 => Op::GetState {
            slot: usize::from(r.u8()) % SLOTS,
        },
        25 => Op::SetState {
            slot: usize::from(r.u8()) % SLOTS,
        },
        26 => Op::FreeState {
            slot: usize::from(r.u8()) % SLOTS,
        },
        27 => {
            let from = usize::from(r.u8()) % SLOTS;
            let to = usize::from(r.u8()) % SLOTS;
            let sel = r.u8();
            let flip = (sel % 4 == 0).then(|| (usize::from(r.u16()), r.u8() | 1));
            let cut = if sel % 4 == 1 {
                1 + usize::from(r.u8())
            } else {
                0
            };
            Op::RoundTrip {
                from,
                to,
                flip,
                cut,
            }
        }
        28 => Op::Status {
            which: [
                StatusFn::Status,
                StatusFn::Real,
                StatusFn::Integer,
                StatusFn::Boolean,
                StatusFn::String,
            ][usize::from(r.u8()) % 5],
            kind: match r.u8() % 6 {
                4 => -1,
                5 => r.u32() as i32,
                k => i32::from(k),
            },
        },
        29 => Op::CancelStep,
        30 => Op::DirectionalDerivative,
        _ => Op::NullComponent(usize::from(r.u8()) % NULL_COMPONENT_CALLS),
    })
}

/// At most `max_ops` operations from the bytes.
pub fn decode(bytes: &[u8], max_ops: usize) -> Vec<Op> {
    let mut r = Bytes::new(bytes);
    let mut ops = Vec::new();
    while ops.len() < max_ops {
        match decode_one(&mut r) {
            Some(op) => ops.push(op),
            None => break,
        }
    }
    ops
}
