//! One gearbox time simulation: excitation state, Newmark stepper, outputs.
//!
//! DOFs are those of the assembled system. In the speed drive they are deviations from the
//! nominal rigid rotation at the prescribed input speed (the paper's formulation: mesh and
//! bearing positions follow the nominal angles). In the torque drive the torsional DOFs are
//! the absolute rotations (the rigid rotation is integrated) and the positions follow the
//! computed angles; the mass-proportional Rayleigh term is projected off the rigid rotation
//! so that damping does not brake the free rotation.
//!
//! Springs passed to the stepper, in order: one per mesh (u along the line of action), then
//! v and w of every bearing, then the back flanks, then the couplings that would widen the
//! band (constant). The meshes' and bearings' stiffnesses are evaluated at t_{n+1} for
//! every step; the transmission error enters as the force k(t) e(t) sigma u.
//!
//! Integrators ([`Integrator`]): the default is the banded fast path ([`BandedStepper`]): the
//! constant part is the shafts, each bearing's stiffness beyond its mean radial stiffness
//! and its dampers, and the couplings inside the band (banded in the natural DOF order,
//! `constant_part`); the full mesh stiffnesses, the bearings' radial stiffnesses and the
//! couplings outside the band are the low-rank part, Rayleigh damping beta k_mean u u^T of
//! each mesh a constant dashpot along u. The dense path ([`NewmarkStepper`], K0 with the mean meshes,
//! deviations per step) is kept as the reference; `simulation.reduction = "modal"` steps a
//! modal reduction ([`ReducedStepper`]). The physics is the same in all three.
//!
//! The parts, one module each: `build` (the constructor: settings checked, parts built and
//! put together, the start at t = 0), `meshes`, `bearings` and `reactions` (what it
//! builds), `engine` (the three integrators behind one enum), `load` (excitation and load
//! of a step), `step` (the time step and the communication step), `outputs`,
//! `energy_terms` (what the energy accounting reads), `state` (save and restore),
//! `tunables` (parameters that may change between steps).

use super::contact::{ContactLaw, ContactModel, ContactState, ContactStats};
use super::energy::{Energies, EnergyAccount};
use super::growth::GrowthMonitor;
use crate::config::{Drive, Reduction};
use crate::error::Result;
use crate::gearbox::Gearbox;

mod bearings;
mod build;
mod constant_part;
mod energy_terms;
mod engine;
mod load;
mod meshes;
mod outputs;
mod reactions;
mod state;
mod step;
mod tunables;

/// The accepted range of an explicit Newmark time step, checked with the rest of the
/// simulation settings ([`crate::config::Config::validate_simulation`]).
pub use crate::config::validate::{check_time_step_range, MAX_TIME_STEP_S, MIN_TIME_STEP_S};
use bearings::BearingRuntime;
use engine::Engine;
use load::Excitation;
use meshes::MeshRuntime;
pub use outputs::Outputs;
use reactions::ReactionRow;
use step::EndPoint;
pub use tunables::Tunables;

/// A mesh deflection beyond this (m) means the integration diverged ([`Simulation::check_state`]):
/// the teeth are a few millimetres high.
pub const ABSURD_MESH_DEFLECTION_M: f64 = 0.1;

/// Which integrator a [`Simulation`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// Banded Cholesky of shafts + bearings, full spring stiffnesses in the Woodbury part
    /// (the fast path; default).
    Banded,
    /// Dense Cholesky of K0 + M/(beta dt^2) + gamma/(beta dt) C with the mean meshes, spring
    /// deviations in the Woodbury part (the original reference path).
    Dense,
    /// Modal truncation with static correction: this many modes plus one static shape per
    /// spring (`simulation.reduction = "modal"`).
    Modal(usize),
}

/// A gearbox time simulation. Build with [`Simulation::new`]; step with [`Simulation::step`]
/// or [`Simulation::advance`]; read [`Simulation::outputs`].
///
/// Every per-item buffer (per mesh, bearing, shaft) is a `Vec` sized from the train when the
/// simulation is built and reused: a step allocates nothing.
#[derive(Debug, Clone)]
pub struct Simulation {
    stepper: Engine,
    integrator: Integrator,
    /// stiffness already in the integrator's constant matrix, per spring (N/m): the
    /// integrator is given k_i(t) - base_i
    base: Vec<f64>,
    dt: f64,
    drive: Drive,
    meshes: Vec<MeshRuntime>,
    /// contact laws per mesh (copies of the meshes', for the state iteration)
    laws: Vec<ContactLaw>,
    /// dashpot along each spring that the integrator's constant part already holds (N s/m)
    dash_const: Vec<f64>,
    bearings: Vec<BearingRuntime>,
    /// the couplings' springs in the low-rank part (those that would widen the band)
    couplings: Vec<constant_part::CouplingSpring>,
    /// speed ratio of each shaft to the input (magnitude) and rotation sense
    ratio: Vec<f64>,
    sense: Vec<f64>,
    /// reduced torsion DOF used for each shaft's angle and speed (gear node), if free
    shaft_theta: Vec<Option<usize>>,
    /// shaft of the loaded end (the sense of the load torque)
    output_shaft: usize,
    /// reduced DOFs of the input and output end torsions (None when held)
    input_dof: Option<usize>,
    output_dof: Option<usize>,
    input_reaction: Option<ReactionRow>,
    /// nominal input angle at the start of the current step and input speed (speed drive)
    angle_in: f64,
    speed_in: f64,
    input_torque: f64,
    load_torque: f64,
    /// contact state of each mesh at the current time (the guess for the next step)
    contact: Vec<ContactState>,
    /// contact state whose dashpots the integrator currently holds, per mesh
    dash_state: Vec<ContactState>,
    /// shaft angles and length of the step being taken (state iteration)
    pending_angles: Vec<f64>,
    pending_h: f64,
    /// drive and back gaps per mesh at the current time (m), for impact speeds; a back gap
    /// the end point left NaN (open, see `mesh_end_with_deflection`) is its back deflection
    /// (m) minus the TE at its back-flank position (cycles) in `back_gap_parts`
    gaps: Vec<[f64; 2]>,
    back_gap_parts: Vec<(f64, f64)>,
    /// mesh advance per mesh of the last step (cycles): width of the stiffness cell mean
    last_ds: Vec<f64>,
    /// contact statistics since the start (or the last reset) and over the last
    /// communication step
    contact_total: Vec<ContactStats>,
    contact_window: Vec<ContactStats>,
    /// smallest and largest mesh force per mesh inside the last step, stiffness jumps and
    /// end points included (N)
    step_extremes: Vec<[f64; 2]>,
    growth: GrowthMonitor,
    /// mesh force per mesh at the current time (N) and the state the statistics use (the
    /// linear model: where single-flank teeth would be)
    forces: Vec<f64>,
    stat_state: Vec<ContactState>,
    /// the end points the state iteration evaluated for the step just taken (cleared by
    /// every step taken or undone) and the mesh deflections of the current time (m): the
    /// statistics and the outputs of a step read them instead of evaluating again
    end_cache: Vec<Option<EndPoint>>,
    end_deflection: Vec<f64>,
    force_range: Vec<[f64; 2]>,
    /// dashpot per spring of the last load (energy accounting, N s/m)
    spring_c: Vec<f64>,
    /// constant load in model DOFs, and in the integrator's coordinates
    f_base_full: Vec<f64>,
    f_base: Vec<f64>,
    d: Vec<f64>,
    f: Vec<f64>,
    exc: Excitation,
    out: Outputs,
    /// energy accounting (torque drive only), its per-spring buffers and the last energies
    energy: Option<Box<EnergyAccount>>,
    spring_k: Vec<f64>,
    spring_te: Vec<f64>,
    energies: Energies,
    step_window: StepWindow,
    /// mesh forces of the last internal step of the current communication step (N)
    window_last_n: Vec<f64>,
    /// the parameters that may change between steps, as applied
    tun: Tunables,
    /// r^T M r of the rigid-rotation projection of the mass-proportional damping (torque
    /// drive, when built), and each bearing's mean radial stiffness k_bs (N/m)
    rigid_rmr: Option<f64>,
    bearing_k: Vec<f64>,
    /// scratch of a step, per mesh and per shaft (reused)
    scratch: Scratch,
}

/// Per-step scratch buffers of a [`Simulation`], sized once.
#[derive(Debug, Clone, Default)]
struct Scratch {
    /// shaft angles now (rad), and for the outputs
    now: Vec<f64>,
    out: Vec<f64>,
    /// per mesh: what the step's start leaves for its end
    mesh: Vec<MeshScratch>,
    /// the contact states being tried, per mesh
    states: Vec<ContactState>,
}

/// What a step keeps of one mesh's start for its end: position (cycles), the stiffness jump
/// inside the step and the deflection (m) and rate (m/s) at the start where there is one,
/// the statistics state, force (N), gaps (m) and back-gap parts at the start.
#[derive(Debug, Clone, Copy)]
struct MeshScratch {
    s_old: f64,
    jump: Option<f64>,
    dq_old: (f64, f64),
    from: ContactState,
    f_old: f64,
    gaps_old: [f64; 2],
    parts_old: (f64, f64),
}

impl Default for MeshScratch {
    fn default() -> Self {
        MeshScratch {
            s_old: 0.0,
            jump: None,
            dq_old: (0.0, 0.0),
            from: ContactState::Drive,
            f_old: 0.0,
            gaps_old: [0.0; 2],
            parts_old: (f64::NAN, f64::NAN),
        }
    }
}

/// Mesh-force statistics over the internal steps of the last [`Simulation::advance`] (one
/// communication step): what sampling at the communication points alone would miss.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepWindow {
    /// Largest mesh force per mesh at the internal steps (N).
    pub max_n: Vec<f64>,
    /// Smallest mesh force per mesh at the internal steps (N).
    pub min_n: Vec<f64>,
    /// Time mean per mesh over the window, trapezoidal over the internal steps (N).
    pub mean_n: Vec<f64>,
    /// Length of the window (s).
    pub duration_s: f64,
}

impl Simulation {
    /// Builds the simulation of `gb` with `gb.config.simulation` (drive, dt, Newmark) and
    /// `gb.config.load` (speed, torque), starting at t = 0 from the static solution with the
    /// stiffness of the initial positions (speed drive) or from the static deflection
    /// spinning at the initial speed (torque drive).
    pub fn new(gb: &Gearbox) -> Result<Simulation> {
        let integrator = match gb.config.simulation.reduction {
            Reduction::None => Integrator::Banded,
            Reduction::Modal => Integrator::Modal(gb.config.simulation.reduction_modes),
        };
        Self::with_integrator(gb, integrator)
    }

    /// Mesh-force statistics over the internal steps of the last [`Self::advance`].
    pub fn step_window(&self) -> &StepWindow {
        &self.step_window
    }

    /// Contact statistics per mesh since the start or the last
    /// [`Self::reset_contact_statistics`].
    pub fn contact_statistics(&self) -> &[ContactStats] {
        &self.contact_total
    }

    /// Contact statistics per mesh over the last [`Self::advance`] (one communication
    /// step).
    pub fn contact_statistics_window(&self) -> &[ContactStats] {
        &self.contact_window
    }

    /// Starts the contact statistics and the force range afresh (e.g. after a discarded
    /// transient).
    pub fn reset_contact_statistics(&mut self) {
        self.contact_total.fill(ContactStats::default());
        self.force_range.fill([f64::INFINITY, f64::NEG_INFINITY]);
    }

    /// Smallest and largest mesh force per mesh since the start or the last
    /// [`Self::reset_contact_statistics`], inside the steps included (N); [inf, -inf]
    /// before the first step.
    pub fn force_range(&self) -> &[[f64; 2]] {
        &self.force_range
    }

    /// Smallest and largest mesh force per mesh inside the last internal step, the
    /// stiffness jumps it crossed included (N).
    pub fn step_extremes(&self) -> &[[f64; 2]] {
        &self.step_extremes
    }

    /// Contact model of each mesh.
    pub fn contact_models(&self) -> Vec<ContactModel> {
        self.laws.iter().map(|l| l.model).collect()
    }

    /// Number of meshes.
    pub fn meshes(&self) -> usize {
        self.meshes.len()
    }

    /// Sets the nominal input speed (rad/s), speed drive; held until changed.
    pub fn set_input_speed(&mut self, rad_s: f64) {
        self.speed_in = rad_s;
        self.compute_outputs();
    }

    /// Sets the input torque (N m) at the input end, where it is torsionally free.
    pub fn set_input_torque(&mut self, n_m: f64) {
        self.input_torque = n_m;
        self.update_base_load();
        self.compute_outputs();
    }

    /// Sets the output load torque (N m), acting against the output rotation where the
    /// output end is torsionally free.
    pub fn set_load_torque(&mut self, n_m: f64) {
        self.load_torque = n_m;
        self.update_base_load();
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.stepper.time()
    }

    /// Internal steps taken since the start.
    pub fn steps(&self) -> u64 {
        self.stepper.steps()
    }

    /// Factorisations of the effective matrix so far.
    pub fn factorisations(&self) -> u64 {
        self.stepper.factorisations()
    }

    /// The integrator in use.
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }

    /// Internal time step (s).
    pub fn time_step(&self) -> f64 {
        self.dt
    }

    /// Size of the integrator's state: the number of DOFs, or the modal dimension of a
    /// reduction.
    pub fn state_dim(&self) -> usize {
        self.stepper.dim()
    }

    /// Displacements of the reduced DOFs (m, rad).
    pub fn q(&self) -> &[f64] {
        self.stepper.q()
    }
}
