//! FMU states: a snapshot of one instance (state-machine state, time, experiment, every
//! variable value, the model's own bytes) and its byte format, which is used both in memory
//! (`fmi2GetFMUstate`) and serialised (`fmi2SerializeFMUstate`), so both paths are the same.
//!
//! Layout (little endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `GBXFMI2S` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 8 | total size in bytes, checksum included |
//! | 4 + n | GUID of the model |
//! | 1 | state-machine state ([`MachineState::code`]) |
//! | 8 + 8 | time, last successful time (f64 bits) |
//! | 8 + 9 + 9 | start time; stop time and tolerance as (flag byte, f64) |
//! | 4 + ... | variable count, then per variable: type tag, vr, value |
//! | 8 + n | model bytes |
//! | 8 | FNV-1a 64 checksum of everything before |

use super::cosim::Experiment;
use super::machine::MachineState;
use super::variables::{Value, ValueRef};

pub const MAGIC: [u8; 8] = *b"GBXFMI2S";
pub const FORMAT_VERSION: u32 = 1;

/// What an FMU state holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub machine: MachineState,
    pub time: f64,
    pub last_successful_time: f64,
    pub experiment: Experiment,
    /// Every table variable, in table order.
    pub values: Vec<(ValueRef, Value)>,
    pub model: Vec<u8>,
}

/// The object behind an `fmi2FMUstate` pointer: an encoded [`Snapshot`].
#[derive(Clone, Debug, Default)]
pub struct FmuState {
    pub bytes: Vec<u8>,
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

impl Snapshot {
    pub fn encode(&self, guid: &str) -> Vec<u8> {
        let mut w = Vec::with_capacity(128 + self.model.len() + 16 * self.values.len());
        w.extend_from_slice(&MAGIC);
        w.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        w.extend_from_slice(&0u64.to_le_bytes()); // total size, patched below
        put_bytes(&mut w, guid.as_bytes());
        w.push(self.machine.code());
        w.extend_from_slice(&self.time.to_le_bytes());
        w.extend_from_slice(&self.last_successful_time.to_le_bytes());
        w.extend_from_slice(&self.experiment.start_time.to_le_bytes());
        put_opt(&mut w, self.experiment.stop_time);
        put_opt(&mut w, self.experiment.tolerance);
        w.extend_from_slice(&(self.values.len() as u32).to_le_bytes());
        for (vr, value) in &self.values {
            let tag = match value {
                Value::Real(_) => 0u8,
                Value::Integer(_) => 1,
                Value::Boolean(_) => 2,
                Value::String(_) => 3,
            };
            w.push(tag);
            w.extend_from_slice(&vr.to_le_bytes());
            match value {
                Value::Real(x) => w.extend_from_slice(&x.to_le_bytes()),
                Value::Integer(i) => w.extend_from_slice(&i.to_le_bytes()),
                Value::Boolean(b) => w.push(u8::from(*b)),
                Value::String(s) => put_bytes(&mut w, s.as_bytes()),
            }
        }
        w.extend_from_slice(&(self.model.len() as u64).to_le_bytes());
        w.extend_from_slice(&self.model);
        let total = (w.len() + 8) as u64;
        w[12..20].copy_from_slice(&total.to_le_bytes());
        let sum = fnv1a(&w);
        w.extend_from_slice(&sum.to_le_bytes());
        w
    }

    /// Parses and checks bytes from [`Self::encode`]: magic, version, size, checksum, GUID.
    /// Every failure is an `Err` describing the mismatch; nothing panics.
    pub fn decode(bytes: &[u8], guid: &str) -> Result<Snapshot, String> {
        const HEADER: usize = 20;
        if bytes.len() < HEADER + 8 {
            return Err(format!(
                "{} bytes are too few for an FMU state (header alone is {HEADER})",
                bytes.len()
            ));
        }
        if bytes[..8] != MAGIC {
            return Err("not an FMU state of this layer (wrong magic)".into());
        }
        let mut r = Reader { bytes, pos: 8 };
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "FMU state format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let total = r.u64()?;
        if total != bytes.len() as u64 {
            return Err(format!(
                "FMU state says it is {total} bytes long, but {} bytes were given",
                bytes.len()
            ));
        }
        let body = &bytes[..bytes.len() - 8];
        let stored = u64::from_le_bytes(bytes[bytes.len() - 8..].try_into().expect("8 bytes"));
        if fnv1a(body) != stored {
            return Err("FMU state is corrupted (checksum mismatch)".into());
        }
        let mut r = Reader {
            bytes: body,
            pos: HEADER,
        };
        let their_guid = r.bytes()?;
        if their_guid != guid.as_bytes() {
            return Err(format!(
                "FMU state belongs to GUID {:?}, this FMU is {guid:?}",
                String::from_utf8_lossy(their_guid)
            ));
        }
        let code = r.u8()?;
        let machine = MachineState::from_code(code)
            .ok_or_else(|| format!("unknown state-machine code {code}"))?;
        let time = r.f64()?;
        let last_successful_time = r.f64()?;
        let start_time = r.f64()?;
        let stop_time = r.opt()?;
        let tolerance = r.opt()?;
        let n = r.u32()? as usize;
        let mut values = Vec::with_capacity(n.min(body.len()));
        for _ in 0..n {
            let tag = r.u8()?;
            let vr = r.u32()?;
            let value = match tag {
                0 => Value::Real(r.f64()?),
                1 => Value::Integer(r.u32()? as i32),
                2 => Value::Boolean(r.u8()? != 0),
                3 => Value::String(
                    String::from_utf8(r.bytes()?.to_vec())
                        .map_err(|_| "string value is not UTF-8".to_string())?,
                ),
                t => return Err(format!("unknown value type tag {t}")),
            };
            values.push((vr, value));
        }
        let model = r.bytes_u64()?.to_vec();
        if r.pos != body.len() {
            return Err(format!(
                "{} unexpected bytes after the model data",
                body.len() - r.pos
            ));
        }
        Ok(Snapshot {
            machine,
            time,
            last_successful_time,
            experiment: Experiment {
                start_time,
                stop_time,
                tolerance,
            },
            values,
            model,
        })
    }
}

fn put_bytes(w: &mut Vec<u8>, b: &[u8]) {
    w.extend_from_slice(&(b.len() as u32).to_le_bytes());
    w.extend_from_slice(b);
}

fn put_opt(w: &mut Vec<u8>, x: Option<f64>) {
    w.push(u8::from(x.is_some()));
    w.extend_from_slice(&x.unwrap_or(0.0).to_le_bytes());
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| {
            format!(
                "FMU state truncated: {n} bytes wanted at offset {}",
                self.pos
            )
        })?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn opt(&mut self) -> Result<Option<f64>, String> {
        let flag = self.u8()?;
        let x = self.f64()?;
        Ok((flag != 0).then_some(x))
    }
    fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u32()? as usize;
        self.take(n)
    }
    fn bytes_u64(&mut self) -> Result<&'a [u8], String> {
        let n =
            usize::try_from(self.u64()?).map_err(|_| "model data length overflows".to_string())?;
        self.take(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot {
            machine: MachineState::StepComplete,
            time: 0.30000000000000004,
            last_successful_time: 0.30000000000000004,
            experiment: Experiment {
                start_time: 0.0,
                stop_time: Some(1.0),
                tolerance: None,
            },
            values: vec![
                (0, Value::Real(-0.0)),
                (1, Value::Integer(-7)),
                (0, Value::Boolean(true)),
                (0, Value::String("a%b".into())),
            ],
            model: vec![1, 2, 3],
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let bytes = s.encode("{guid}");
        assert_eq!(Snapshot::decode(&bytes, "{guid}").unwrap(), s);
    }

    #[test]
    fn every_kind_of_damage_is_rejected() {
        let bytes = sample().encode("{guid}");
        assert!(Snapshot::decode(&bytes, "{other}")
            .unwrap_err()
            .contains("GUID"));
        assert!(Snapshot::decode(&bytes[..bytes.len() - 1], "{guid}")
            .unwrap_err()
            .contains("bytes"));
        assert!(Snapshot::decode(&bytes[..10], "{guid}").is_err());
        assert!(Snapshot::decode(&[], "{guid}").is_err());
        let mut v = bytes.clone();
        v[0] ^= 1;
        assert!(Snapshot::decode(&v, "{guid}")
            .unwrap_err()
            .contains("magic"));
        let mut v = bytes.clone();
        v[8] = 9;
        assert!(Snapshot::decode(&v, "{guid}")
            .unwrap_err()
            .contains("version"));
        // Flip each byte of the body in turn: always an error, never a panic.
        for i in 20..bytes.len() {
            let mut v = bytes.clone();
            v[i] ^= 0x5a;
            assert!(Snapshot::decode(&v, "{guid}").is_err(), "byte {i}");
        }
    }
}
