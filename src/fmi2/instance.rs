//! One FMI 2.0 instance, a Co-Simulation slave or a Model Exchange model: its state in the
//! state machine around the shared instance core (values, checks, step, Model Exchange and
//! FMU state: [`crate::fmu::instance`]).

use super::logger::{Category, Logger};
use super::types::fmi2Status::{self, *};
use super::{allowed_states, set_rule, Func, Kind, State};
use crate::codec::CodecError;
use crate::fmu::instance::{
    Access, Core, EventInfo, Interface, StepEnd, StepError, FMI2_TYPE_NAMES,
};
use crate::model::ModelInfo;
use std::ffi::CString;
use std::path::PathBuf;

pub use crate::fmu::instance::STATE_MAGIC;

/// Result of an FMI call: Err carries the status (the message has been logged).
pub type FmiResult<T = ()> = Result<T, fmi2Status>;

fn status<T>(r: Result<T, crate::fmu::log::Status>) -> FmiResult<T> {
    r.map_err(fmi2Status::from)
}

pub struct Instance {
    /// Values, model, checks and FMU states, shared with the FMI 3.0 layer.
    pub core: Core<Logger>,
    pub state: State,
    /// The interface `fmi2Instantiate` was asked for.
    pub kind: Kind,
}

impl Instance {
    /// A new instance of `kind` (Model Exchange only for a model with `info.me`: the caller
    /// checks).
    pub fn new(
        info: &'static ModelInfo,
        guid: String,
        name: &str,
        logger: Logger,
        resource_dir: Option<PathBuf>,
        kind: Kind,
    ) -> Instance {
        let mut core = Core::new(info, guid, name, logger, resource_dir, FMI2_TYPE_NAMES);
        if kind == Kind::ModelExchange {
            core.set_model_exchange();
        }
        Instance {
            core,
            state: State::Instantiated,
            kind,
        }
    }

    fn interface(&self) -> Interface {
        match self.kind {
            Kind::CoSimulation => Interface::Fmi2CoSimulation,
            Kind::ModelExchange => Interface::Fmi2ModelExchange,
        }
    }

    pub fn name(&self) -> &str {
        &self.core.name
    }
    pub fn logger(&self) -> &Logger {
        &self.core.logger
    }

    /// Logs an error and returns `status`.
    pub fn fail<T>(&self, status: fmi2Status, message: String) -> FmiResult<T> {
        let cat = match status {
            fmi2Warning => Category::StatusWarning,
            fmi2Discard => Category::StatusDiscard,
            fmi2Fatal => Category::StatusFatal,
            _ => Category::StatusError,
        };
        self.core.logger.log(status, cat, &message);
        Err(status)
    }

    /// The state-machine check every entry point starts with.
    ///
    /// Inlined into every call's prologue; the refusal, which formats its message, is kept
    /// out of line.
    #[inline]
    pub fn check_state(&self, f: Func, fname: &str) -> FmiResult {
        if self.core.logger.is_enabled(Category::All) {
            self.core.logger.log(fmi2OK, Category::All, fname);
        }
        let allowed = allowed_states(f, self.kind);
        if allowed & self.state.bit() != 0 {
            return Ok(());
        }
        self.state_refused(allowed, fname)
    }

    /// The refusal of [`Self::check_state`]: `allowed` (the states the function is allowed
    /// in) does not hold the current state.
    #[cold]
    #[inline(never)]
    fn state_refused(&self, allowed: u16, fname: &str) -> FmiResult {
        if allowed == 0 {
            let (this, other) = self.kind.names();
            return self.fail(
                fmi2Error,
                format!(
                    "{fname}: a {other} function; instance '{}' was instantiated for {this}",
                    self.core.name
                ),
            );
        }
        if allowed & self.state.bit() == 0 {
            return self.fail(
                fmi2Error,
                format!(
                    "{fname}: not allowed in state {} of instance '{}'",
                    self.state.name(),
                    self.core.name
                ),
            );
        }
        Ok(())
    }

    fn access(&self, fname: &'static str) -> Access {
        Access {
            fname,
            rule: set_rule(self.state),
            state: self.state.name(),
        }
    }

    // ---- experiment and initialization ---------------------------------------------

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        status(
            self.core
                .setup("fmi2SetupExperiment", tolerance, start, stop),
        )
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.state = State::InitializationMode;
        self.core.enter_initialization();
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        status(self.core.ensure_initialized("fmi2ExitInitializationMode"))?;
        self.state = match self.kind {
            Kind::CoSimulation => State::StepComplete,
            Kind::ModelExchange => {
                // Model Exchange: the initial event iteration follows, in Event Mode.
                self.core.me_enter_event_mode();
                State::EventMode
            }
        };
        Ok(())
    }

    pub fn terminate(&mut self) -> FmiResult {
        self.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> FmiResult {
        self.core.reset();
        self.state = State::Instantiated;
        Ok(())
    }

    // ---- getters and setters -------------------------------------------------------

    fn initializing(&self) -> bool {
        self.state == State::InitializationMode
    }

    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> FmiResult {
        let init = self.initializing();
        status(self.core.get_real("fmi2GetReal", init, vr, out))
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> FmiResult {
        let init = self.initializing();
        status(self.core.get_integer("fmi2GetInteger", init, vr, out))
    }

    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> FmiResult {
        let init = self.initializing();
        status(self.core.get_boolean("fmi2GetBoolean", init, vr, out))
    }

    /// Returns C strings owned by the instance, valid until the next call.
    pub fn get_string(&mut self, vr: &[u32]) -> FmiResult<&[CString]> {
        let init = self.initializing();
        status(self.core.get_string("fmi2GetString", init, vr))
    }

    pub fn set_real(&mut self, vr: &[u32], val: &[f64]) -> FmiResult {
        let at = self.access("fmi2SetReal");
        status(self.core.set_real(at, vr, val))
    }

    pub fn set_integer(&mut self, vr: &[u32], val: &[i32]) -> FmiResult {
        let at = self.access("fmi2SetInteger");
        status(self.core.set_integer(at, vr, val))
    }

    pub fn set_boolean(&mut self, vr: &[u32], val: &[bool]) -> FmiResult {
        let at = self.access("fmi2SetBoolean");
        status(self.core.set_boolean(at, vr, val))
    }

    pub fn set_string(&mut self, vr: &[u32], val: &[String]) -> FmiResult {
        let at = self.access("fmi2SetString");
        status(self.core.set_string(at, vr, val))
    }

    // ---- stepping ---------------------------------------------------------------------

    pub fn do_step(&mut self, cp: f64, h: f64) -> FmiResult {
        const F: &str = "fmi2DoStep";
        self.state = State::StepInProgress;
        let result = self.core.do_step(F, cp, h, false, false);
        match result {
            Ok(StepEnd::Completed | StepEnd::Early { .. } | StepEnd::Pending { .. }) => {
                self.state = State::StepComplete;
                Ok(())
            }
            Ok(StepEnd::Terminated { time }) => {
                self.state = State::StepFailed;
                self.fail(
                    fmi2Discard,
                    format!("{F}: the simulation ended at t = {time} s (terminated)"),
                )
            }
            Err(StepError::Arguments) => {
                self.state = State::StepComplete;
                Err(fmi2Error)
            }
            Err(StepError::Discard) => {
                self.state = State::StepFailed;
                Err(fmi2Discard)
            }
            Err(StepError::Failed) => {
                self.state = State::Error;
                Err(fmi2Error)
            }
        }
    }

    // ---- Model Exchange ---------------------------------------------------------------

    pub fn enter_event_mode(&mut self) -> FmiResult {
        self.core.me_enter_event_mode();
        self.state = State::EventMode;
        Ok(())
    }

    pub fn new_discrete_states(&mut self) -> FmiResult<EventInfo> {
        let info = status(self.core.me_update_discrete_states("fmi2NewDiscreteStates"))?;
        Ok(info)
    }

    pub fn enter_continuous_time_mode(&mut self) -> FmiResult {
        self.core.me_enter_continuous_time_mode();
        self.state = State::ContinuousTimeMode;
        Ok(())
    }

    /// (enterEventMode, terminateSimulation).
    pub fn completed_integrator_step(&mut self) -> FmiResult<(bool, bool)> {
        Ok(self.core.me_completed_integrator_step())
    }

    pub fn set_time(&mut self, t: f64) -> FmiResult {
        const F: &str = "fmi2SetTime";
        if self.state == State::EventMode && self.core.me_info().nx() > 0 {
            return self.fail(
                fmi2Error,
                format!(
                    "{F}: not allowed in state eventMode of instance '{}' (only for a pure discrete-time model; {} has continuous states)",
                    self.core.name, self.core.info.model_identifier
                ),
            );
        }
        status(self.core.me_set_time(F, t))
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult {
        status(self.core.me_set_states("fmi2SetContinuousStates", x))
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> FmiResult {
        let init = self.initializing();
        status(
            self.core
                .me_get_derivatives("fmi2GetDerivatives", init, out),
        )
    }

    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> FmiResult {
        let init = self.initializing();
        status(
            self.core
                .me_get_event_indicators("fmi2GetEventIndicators", init, out),
        )
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> FmiResult {
        let init = self.initializing();
        status(
            self.core
                .me_get_states("fmi2GetContinuousStates", init, out),
        )
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> FmiResult {
        status(
            self.core
                .me_get_nominals("fmi2GetNominalsOfContinuousStates", out),
        )
    }

    pub fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time
    }
    pub fn terminated(&self) -> bool {
        self.core.terminated
    }
    pub fn time(&self) -> f64 {
        self.core.time
    }

    // ---- FMU state -------------------------------------------------------------------

    /// The whole instance (but its name, logger, resources and issued states) as a byte
    /// string.
    pub fn serialize(&self) -> Vec<u8> {
        self.core
            .serialize(self.interface(), self.state as u8, |_| {})
    }

    /// Checks that `bytes` is a state this instance can restore, without restoring it.
    pub fn validate(&self, bytes: &[u8]) -> Result<(), CodecError> {
        self.parse(bytes).map(|_| ())
    }

    fn parse(&self, bytes: &[u8]) -> Result<crate::fmu::instance::ParsedState<()>, CodecError> {
        self.core.parse(
            bytes,
            self.interface(),
            |b| match State::from_u8(b) {
                None => Err("bad state".into()),
                Some(s @ (State::StepInProgress | State::Fatal)) => {
                    Err(format!("cannot restore state {}", s.name()))
                }
                Some(_) => Ok(()),
            },
            |_| Ok(()),
        )
    }

    /// Restores a state from `serialize`, of this model (checked by GUID). All or nothing:
    /// on error the instance is unchanged.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<(), CodecError> {
        let parsed = self.parse(bytes)?;
        let (state, ()) = self.core.apply(parsed);
        self.state = State::from_u8(state).expect("checked by parse");
        Ok(())
    }
}
