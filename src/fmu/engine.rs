//! The time simulation behind the FMU. PLACEHOLDER until `crate::dynamics` lands on main:
//! rigid kinematics only, with the API of `dynamics::Simulation`, so that the FMI side can be
//! built and tested. Replaced by `pub use crate::dynamics::{Outputs, Simulation};`.

use crate::config::Drive;
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Outputs {
    pub time_s: f64,
    pub mesh_force_n: [f64; 2],
    pub transmission_error_m: [f64; 2],
    pub mesh_stiffness_n_per_m: [f64; 2],
    pub bearing_force_n: [[f64; 2]; 6],
    pub bearing_acceleration_m_s2: [[f64; 2]; 6],
    pub shaft_speed_rad_s: [f64; 3],
    pub shaft_angle_rad: [f64; 3],
    pub input_torque_n_m: f64,
    pub contact_loss: bool,
}

#[derive(Debug, Clone)]
pub struct Simulation {
    drive: Drive,
    dt: f64,
    ratios: [f64; 3],
    speed: f64,
    torque: f64,
    load: f64,
    steps: u64,
    t_base: f64,
    angle: f64,
    out: Outputs,
}

impl Simulation {
    pub fn new(gearbox: &Gearbox) -> Result<Simulation> {
        let c = &gearbox.config;
        let speed = c.load.input_speed_rpm * std::f64::consts::PI / 30.0;
        let ratio = c.overall_ratio();
        let mut s = Simulation {
            drive: c.simulation.drive,
            dt: c.simulation.time_step_s,
            ratios: gearbox.shaft_speed_ratios(),
            speed,
            torque: c.load.output_torque_n_m / ratio,
            load: c.load.output_torque_n_m,
            steps: 0,
            t_base: 0.0,
            angle: 0.0,
            out: Outputs::default(),
        };
        s.update();
        Ok(s)
    }
    pub fn set_input_speed(&mut self, rad_s: f64) {
        if self.drive == Drive::Speed {
            self.speed = rad_s;
        }
    }
    pub fn set_input_torque(&mut self, n_m: f64) {
        self.torque = n_m;
    }
    pub fn set_load_torque(&mut self, n_m: f64) {
        self.load = n_m;
    }
    pub fn advance(&mut self, h: f64) -> Result<()> {
        if !(h > 0.0) {
            return Err(Error::Numerical(format!("h must be > 0, got {h}")));
        }
        let n = (h / self.dt - 1e-9).ceil().max(1.0) as u64;
        let t0 = self.time();
        for i in 1..=n {
            let t = if i == n { t0 + h } else { t0 + i as f64 * self.dt };
            let dt = t - self.time();
            self.angle += self.speed * dt;
            self.steps += 1;
            if i == n {
                self.t_base = t0 + h;
                self.steps = 0;
            }
        }
        self.update();
        Ok(())
    }
    pub fn time(&self) -> f64 {
        self.t_base + self.steps as f64 * self.dt
    }
    fn update(&mut self) {
        self.out.time_s = self.time();
        self.out.shaft_speed_rad_s = self.ratios.map(|r| r * self.speed);
        self.out.shaft_angle_rad = self.ratios.map(|r| r * self.angle);
        self.out.input_torque_n_m = match self.drive {
            Drive::Speed => self.load * self.ratios[2],
            Drive::Torque => self.torque,
        };
        self.out.mesh_force_n = [self.load * self.angle.sin(), self.load];
    }
    pub fn outputs(&self) -> &Outputs {
        &self.out
    }
    pub fn save_state(&self) -> Vec<u8> {
        let mut b = Vec::new();
        for x in [self.speed, self.torque, self.load, self.t_base, self.angle] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b.extend_from_slice(&self.steps.to_le_bytes());
        b
    }
    pub fn restore_state(&mut self, b: &[u8]) -> Result<()> {
        if b.len() != 48 {
            return Err(Error::Numerical(format!("state of {} bytes, need 48", b.len())));
        }
        let f = |i: usize| f64::from_le_bytes(b[8 * i..8 * i + 8].try_into().unwrap());
        (self.speed, self.torque, self.load, self.t_base, self.angle) = (f(0), f(1), f(2), f(3), f(4));
        self.steps = u64::from_le_bytes(b[40..48].try_into().unwrap());
        self.update();
        Ok(())
    }
}
